//! The server's job bodies (`semcell_server::api::body::read_job`, what `POST
//! /api/survey` and `/api/reconstruct` run first): JSON (`{"frame": ..., "object": ...}`)
//! and multipart uploads (`color`, `depth`, `intrinsics`, `depth_scale`, `object`).
//!
//! Input: one byte choosing the content type (bits 0-1: JSON, none, multipart with
//! boundary `semcellfuzz`, or the text before the first NUL) and whether `object` is
//! allowed (bit 2), then the body (`semcell_server::api::body::FuzzJob::decode`, which
//! the corpus replay test in `crates/server/tests/api_security.rs` shares). Paths resolve against a scratch cell folder with
//! `rgb.png`, `depth.png` and `k.json` in it. The service behind the app is a stub: body
//! parsing never calls it.
#![no_main]
use std::sync::{Arc, OnceLock};

use axum::body::Body;
use axum::http::header::CONTENT_TYPE;
use libfuzzer_sys::fuzz_target;
use semcell_ontology::Relation;
use semcell_server::api::body::FuzzJob;
use semcell_server::dto::{CellInfo, FrameOption, Labels, OnlineResult, SurveyResult};
use semcell_server::{App, CellService, FrameSource, Progress, ServerConfig, ServiceError};

struct Stub;

impl CellService for Stub {
    fn info(&self) -> CellInfo {
        unreachable!("body parsing does not ask for the service's info")
    }
    fn labels(&self) -> Result<Labels, ServiceError> {
        Err(ServiceError::NoSurvey)
    }
    fn frames(&self) -> Result<Vec<FrameOption>, ServiceError> {
        Ok(Vec::new())
    }
    fn stored_survey(&self) -> Result<Option<SurveyResult>, ServiceError> {
        Ok(None)
    }
    fn ontology(&self) -> Result<Vec<Relation>, ServiceError> {
        Ok(Vec::new())
    }
    fn set_relation(&self, _: &Relation) -> Result<Vec<Relation>, ServiceError> {
        Err(ServiceError::NoSurvey)
    }
    fn remove_relation(&self, _: &str) -> Result<Vec<Relation>, ServiceError> {
        Err(ServiceError::NoSurvey)
    }
    fn survey(&self, _: &FrameSource, _: &Progress) -> Result<SurveyResult, ServiceError> {
        Err(ServiceError::NoSurvey)
    }
    fn reconstruct(
        &self,
        _: &FrameSource,
        _: Option<&str>,
        _: &Progress,
    ) -> Result<OnlineResult, ServiceError> {
        Err(ServiceError::NoSurvey)
    }
}

struct Setup {
    runtime: tokio::runtime::Runtime,
    app: Arc<App>,
}

fn setup() -> &'static Setup {
    static SETUP: OnceLock<Setup> = OnceLock::new();
    SETUP.get_or_init(|| {
        let cell = semcell_fuzz::scratch().join("cell");
        semcell_fuzz::write_tiny_frame(&cell.join("rgb.png"), &cell.join("depth.png"));
        semcell_io::write_intrinsics_json(
            cell.join("k.json"),
            &semcell_core::Intrinsics::new(500.0, 500.0, 2.0, 1.5, 4, 3),
        )
        .expect("writing scratch intrinsics");
        let config = ServerConfig {
            cell_dir: cell,
            // Small, so that the fuzzer reaches the size limit too.
            body_limit_bytes: 1 << 16,
            ..ServerConfig::default()
        };
        let app = App::new(Arc::new(Stub), config).expect("the stub has no stored survey");
        // Timers on: the server reads bodies under its body timeout.
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_time()
            .build()
            .expect("a current-thread runtime");
        Setup { runtime, app }
    })
}

fuzz_target!(|data: &[u8]| {
    let Some(job) = FuzzJob::decode(data) else {
        return;
    };
    let mut req = axum::http::Request::builder()
        .method("POST")
        .uri("/api/survey");
    if let Some(ct) = &job.content_type {
        if axum::http::HeaderValue::from_str(ct).is_err() {
            return;
        }
        req = req.header(CONTENT_TYPE, ct);
    }
    let Ok(req) = req.body(Body::from(job.body.to_vec())) else {
        return;
    };
    let s = setup();
    let _ = s.runtime.block_on(semcell_server::api::body::read_job(
        &s.app,
        req,
        job.with_object,
    ));
});
