//! The shared server state ([`App`]) and the router; [`crate::listen::serve`] runs it.

use std::sync::{Arc, Mutex, MutexGuard, RwLock};

use axum::extract::DefaultBodyLimit;
use axum::routing::{delete, get, post};
use axum::Router;
use tokio::sync::watch;

use crate::api;
use crate::assets;
use crate::config::ServerConfig;
use crate::dto::{OnlineResult, SurveyResult};
use crate::error::{ApiError, ServiceError};
use crate::roots::Roots;
use crate::service::{CellService, Progress};
use crate::state::{JobKind, Machine};

/// The last results the server serves.
#[derive(Debug, Default, Clone)]
pub struct Results {
    /// The last survey (from this run or the cell store).
    pub survey: Option<Arc<SurveyResult>>,
    /// The last online reconstruction.
    pub online: Option<Arc<OnlineResult>>,
}

/// The job that runs now, or the last one.
#[derive(Debug, Clone)]
pub struct RunningJob {
    /// Survey or reconstruction.
    pub kind: JobKind,
    /// The object asked for.
    pub object: Option<String>,
    /// When it started.
    pub started: std::time::Instant,
    /// When it ended (well or not); `None` while it runs.
    pub ended: Option<std::time::Instant>,
    /// Its progress.
    pub progress: Progress,
}

impl RunningJob {
    /// Seconds it has run, or ran.
    pub fn elapsed_secs(&self) -> f64 {
        let end = self.ended.unwrap_or_else(std::time::Instant::now);
        end.duration_since(self.started).as_secs_f64()
    }
}

/// Everything a request handler sees. One per server.
pub struct App {
    service: Arc<dyn CellService>,
    config: ServerConfig,
    roots: Roots,
    machine: Mutex<Machine>,
    job: Mutex<Option<RunningJob>>,
    results: RwLock<Results>,
    /// Counts finished jobs; `?wait=true` requests wait on it.
    pub(crate) jobs_finished: watch::Sender<u64>,
}

impl App {
    /// Builds the server state; asks the service for a stored survey so that the state
    /// machine starts in `ready` when the cell has one.
    pub fn new(
        service: Arc<dyn CellService>,
        config: ServerConfig,
    ) -> Result<Arc<Self>, ServiceError> {
        let stored = service.stored_survey()?;
        let mut dirs = vec![config.cell_dir.clone()];
        dirs.extend(config.data_roots.iter().cloned());
        let roots = Roots::new(dirs);
        tracing::info!(
            "roots: {:?}; stored survey: {}",
            roots.dirs(),
            if stored.is_some() { "yes" } else { "no" }
        );
        Ok(Arc::new(Self {
            service,
            config,
            roots,
            machine: Mutex::new(Machine::new(stored.is_some())),
            job: Mutex::new(None),
            results: RwLock::new(Results {
                survey: stored.map(Arc::new),
                online: None,
            }),
            jobs_finished: watch::Sender::new(0),
        }))
    }

    /// The service.
    pub fn service(&self) -> &Arc<dyn CellService> {
        &self.service
    }

    /// The configuration.
    pub fn config(&self) -> &ServerConfig {
        &self.config
    }

    /// Runs `read` (reading a request body) under the body timeout
    /// ([`ServerConfig::body_timeout_secs`], counted from now): `BodyTimeout` (408) when
    /// the client has not sent the whole body by then.
    pub async fn read_deadline<T>(
        &self,
        read: impl std::future::Future<Output = Result<T, ApiError>>,
    ) -> Result<T, ApiError> {
        let limit = self.config.body_timeout();
        tokio::time::timeout(limit, read)
            .await
            .unwrap_or(Err(ApiError::BodyTimeout {
                secs: limit.as_secs_f64(),
            }))
    }

    /// The roots request paths must lie in.
    pub fn roots(&self) -> &Roots {
        &self.roots
    }

    /// The state machine (locked briefly; never held across an await).
    pub fn machine(&self) -> MutexGuard<'_, Machine> {
        self.machine.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The running job, if any.
    pub fn job(&self) -> MutexGuard<'_, Option<RunningJob>> {
        self.job.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// A copy of the last results.
    pub fn results(&self) -> Results {
        self.results
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    pub(crate) fn set_survey(&self, r: SurveyResult) {
        self.results
            .write()
            .unwrap_or_else(|e| e.into_inner())
            .survey = Some(Arc::new(r));
    }

    pub(crate) fn set_online(&self, r: OnlineResult) {
        self.results
            .write()
            .unwrap_or_else(|e| e.into_inner())
            .online = Some(Arc::new(r));
    }
}

/// Every route as `(method, path)`, exactly as `api/openapi.yaml` lists them (a test
/// checks both directions, and that each one is routed).
pub const ROUTES: [(&str, &str); 16] = [
    ("get", "/api/state"),
    ("get", "/api/cell"),
    ("post", "/api/survey"),
    ("post", "/api/reconstruct"),
    ("get", "/api/labels"),
    ("get", "/api/frames"),
    ("get", "/api/ontology"),
    ("put", "/api/ontology"),
    ("delete", "/api/ontology/{dynamic}"),
    ("get", "/api/results/{kind}"),
    ("get", "/api/results/{kind}/{file}"),
    ("get", "/api/live"),
    ("get", "/api/live/leaves.bin"),
    ("get", "/api/openapi.yaml"),
    ("get", "/"),
    ("get", "/assets/{file}"),
];

/// The full router: the JSON API under `/api`, the page at `/`.
pub fn router(app: Arc<App>) -> Router {
    let limit = app.config.body_limit_bytes;
    Router::new()
        .route("/api/state", get(api::jobs::state))
        .route("/api/cell", get(api::ontology::cell))
        .route("/api/survey", post(api::jobs::survey))
        .route("/api/reconstruct", post(api::jobs::reconstruct))
        .route("/api/labels", get(api::ontology::labels))
        .route("/api/frames", get(api::ontology::frames))
        .route(
            "/api/ontology",
            get(api::ontology::list).put(api::ontology::set),
        )
        .route("/api/ontology/{dynamic}", delete(api::ontology::remove))
        .route("/api/results/{kind}", get(api::results::json))
        .route("/api/results/{kind}/{file}", get(api::results::file))
        .route("/api/live", get(api::live::json))
        .route("/api/live/leaves.bin", get(api::live::leaves))
        .route("/api/openapi.yaml", get(assets::openapi))
        .route("/", get(assets::index))
        .route("/assets/{file}", get(assets::asset))
        .fallback(api::no_route)
        .layer(axum::middleware::map_response(api::json_errors))
        .layer(DefaultBodyLimit::max(limit))
        .with_state(app)
}
