//! `GET /api/state`, `POST /api/survey`, `POST /api/reconstruct`.
//!
//! A job request is answered at once with 202 and the new state; the page then polls
//! `/api/state`. With `?wait=true` the response comes when the job has finished (200).
//! A request while a job runs is refused with 409 (not queued): the operator sees the
//! running job and asks again when it is done.

use std::sync::Arc;

use axum::extract::{Query, Request, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde::{Deserialize, Serialize};

use crate::api::body::read_job;
use crate::app::{App, RunningJob};
use crate::error::{ApiError, ServiceError};
use crate::service::{Progress, ProgressSnapshot};
use crate::state::{JobKind, Phase};

/// The JSON of `GET /api/state`.
#[derive(Debug, Clone, Serialize)]
pub struct StateView {
    /// The state machine's phase.
    pub phase: Phase,
    /// The last failure, while in `error`.
    pub message: Option<String>,
    /// A survey exists (reconstructions are possible when not busy).
    pub survey_available: bool,
    /// An online result exists.
    pub online_available: bool,
    /// A survey may start now.
    pub can_survey: bool,
    /// A reconstruction may start now.
    pub can_reconstruct: bool,
    /// The running job, or the last one.
    pub job: Option<JobView>,
    /// Jobs started since the server started.
    pub jobs_started: u64,
    /// Jobs finished (well or not) since the server started.
    pub jobs_finished: u64,
}

/// A job as `GET /api/state` shows it.
#[derive(Debug, Clone, Serialize)]
pub struct JobView {
    /// Survey or reconstruction.
    pub kind: JobKind,
    /// The object asked for.
    pub object: Option<String>,
    /// True while it runs.
    pub running: bool,
    /// Seconds it has run (once it ended: how long it ran).
    pub elapsed_secs: f64,
    /// Its progress.
    pub progress: ProgressSnapshot,
}

/// The `?wait=true` query of job requests.
#[derive(Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WaitQuery {
    /// Answer when the job has finished instead of at once.
    pub wait: bool,
}

/// The current state.
pub fn state_view(app: &App) -> StateView {
    let m = app.machine().clone();
    let job = app.job().as_ref().map(|j| JobView {
        kind: j.kind,
        object: j.object.clone(),
        running: m.busy(),
        elapsed_secs: j.elapsed_secs(),
        progress: j.progress.snapshot(),
    });
    StateView {
        phase: m.phase(),
        message: m.message().map(str::to_string),
        survey_available: m.survey_available(),
        online_available: app.results().online.is_some(),
        can_survey: m.allows(JobKind::Survey),
        can_reconstruct: m.allows(JobKind::Reconstruct),
        job,
        jobs_started: m.jobs_started(),
        jobs_finished: *app.jobs_finished.borrow(),
    }
}

/// `GET /api/state`.
pub async fn state(State(app): State<Arc<App>>) -> Json<StateView> {
    Json(state_view(&app))
}

/// `POST /api/survey`.
pub async fn survey(
    State(app): State<Arc<App>>,
    Query(q): Query<WaitQuery>,
    req: Request,
) -> Result<Response, ApiError> {
    start(app, JobKind::Survey, req, q.wait).await
}

/// `POST /api/reconstruct`.
pub async fn reconstruct(
    State(app): State<Arc<App>>,
    Query(q): Query<WaitQuery>,
    req: Request,
) -> Result<Response, ApiError> {
    start(app, JobKind::Reconstruct, req, q.wait).await
}

async fn start(
    app: Arc<App>,
    kind: JobKind,
    req: Request,
    wait: bool,
) -> Result<Response, ApiError> {
    // Refuse before reading a large upload when the answer is already known.
    if app.machine().busy() {
        return Err(ApiError::Busy {
            phase: app.machine().phase(),
        });
    }
    let body = read_job(&app, req, kind == JobKind::Reconstruct).await?;
    if let Some(object) = &body.object {
        let svc = app.service().clone();
        let labels = blocking(move || svc.labels()).await?;
        if !labels.dynamic_objects.iter().any(|l| l == object) {
            return Err(ServiceError::UnknownLabel {
                kind: "dynamic".into(),
                label: object.clone(),
            }
            .into());
        }
    }
    let progress = Progress::default();
    progress.report(0.0, "starting");
    let job_number = {
        let mut m = app.machine();
        m.start(kind)?;
        *app.job() = Some(RunningJob {
            kind,
            object: body.object.clone(),
            started: std::time::Instant::now(),
            ended: None,
            progress: progress.clone(),
        });
        m.jobs_started()
    };
    let mut finished = app.jobs_finished.subscribe();
    tokio::spawn(run(app.clone(), kind, body, progress));
    if wait {
        // The job always ends (the runner counts failures and panics too).
        let _ = finished.wait_for(|n| *n >= job_number).await;
        return Ok((StatusCode::OK, Json(state_view(&app))).into_response());
    }
    Ok((StatusCode::ACCEPTED, Json(state_view(&app))).into_response())
}

enum Done {
    Survey(Box<crate::dto::SurveyResult>),
    Online(Box<crate::dto::OnlineResult>),
}

async fn run(app: Arc<App>, kind: JobKind, body: crate::api::body::JobBody, progress: Progress) {
    let svc = app.service().clone();
    let p = progress.clone();
    let t0 = std::time::Instant::now();
    let outcome = tokio::task::spawn_blocking(move || match kind {
        JobKind::Survey => svc
            .survey(&body.frame, &p)
            .map(|r| Done::Survey(Box::new(r))),
        JobKind::Reconstruct => svc
            .reconstruct(&body.frame, body.object.as_deref(), &p)
            .map(|r| Done::Online(Box::new(r))),
    })
    .await;
    let secs = t0.elapsed().as_secs_f64();
    if let Some(j) = app.job().as_mut() {
        j.ended = Some(std::time::Instant::now());
    }
    let failure = match outcome {
        Ok(Ok(Done::Survey(r))) => {
            tracing::info!(
                "survey of {} done in {secs:.2} s: {} static objects",
                r.frame.name,
                r.objects.len()
            );
            app.set_survey(*r);
            None
        }
        Ok(Ok(Done::Online(r))) => {
            tracing::info!("reconstruction of {} done in {secs:.2} s", r.frame.name);
            app.set_online(*r);
            None
        }
        Ok(Err(e)) => Some(e.to_string()),
        Err(e) => Some(format!("internal error: the {kind:?} job stopped ({e})")),
    };
    match failure {
        None => {
            progress.report(1.0, "done");
            app.machine().finish_ok();
        }
        Some(message) => {
            tracing::warn!("{kind:?} failed after {secs:.2} s: {message}");
            progress.report(progress.snapshot().fraction, "failed");
            app.machine().finish_err(message);
        }
    }
    app.jobs_finished.send_modify(|n| *n += 1);
}

/// Runs a service call on a blocking thread; a panic becomes a 500.
pub async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, ServiceError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f)
        .await
        .map_err(|e| ServiceError::Failed(format!("internal error: {e}")))?
        .map_err(ApiError::from)
}
