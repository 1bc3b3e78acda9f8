//! `GET /api/live` (JSON: the cell's live map, or `{"available": false}`) and
//! `GET /api/live/leaves.bin` (its occupied leaves, packed records as
//! [`crate::encode::leaf_records`] writes them).

use std::sync::Arc;

use axum::extract::State;
use axum::http::header::{CACHE_CONTROL, CONTENT_TYPE};
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde::Serialize;

use crate::api::jobs::blocking;
use crate::app::App;
use crate::dto::LiveSnapshot;
use crate::encode::leaf_records;
use crate::error::ApiError;

#[derive(Serialize)]
struct LiveJson<'a> {
    available: bool,
    #[serde(flatten)]
    snapshot: Option<&'a LiveSnapshot>,
    leaves_url: Option<&'static str>,
}

/// `GET /api/live`: 200 either way, so a page can poll a cell that has no live map yet.
pub async fn json(State(app): State<Arc<App>>) -> Result<Response, ApiError> {
    let svc = app.service().clone();
    let live = blocking(move || svc.live_map()).await?;
    Ok(Json(LiveJson {
        available: live.is_some(),
        snapshot: live.as_deref(),
        leaves_url: live.as_ref().map(|_| "/api/live/leaves.bin"),
    })
    .into_response())
}

/// `GET /api/live/leaves.bin`: 404 when the cell has no live map.
pub async fn leaves(State(app): State<Arc<App>>) -> Result<Response, ApiError> {
    let svc = app.service().clone();
    let live = blocking(move || svc.live_map())
        .await?
        .ok_or_else(|| ApiError::NoResult {
            what: "live map (run `semcell live --cell DIR ...` first)".into(),
        })?;
    let bytes = leaf_records(live.leaves.iter().map(|l| (l.center_m, l.size_m, l.label)));
    Ok((
        [
            (CONTENT_TYPE, "application/octet-stream"),
            (CACHE_CONTROL, "no-store"),
        ],
        bytes,
    )
        .into_response())
}
