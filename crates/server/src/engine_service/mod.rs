//! [`EngineService`]: the [`CellService`] of a real cell, over the long-lived
//! [`semcell_recon::Engine`] (models loaded once; the cell store on disk).
//!
//! - Perception ([`PerceptionChoice`]): the default detector (yolov12n, plus DeepLabV3
//!   when on the models path) when installed, else the synthetic work cell with oracle
//!   perception, the rule of `semcell demo`; [`CellInfo`] says which and why.
//! - Frames: the synthetic cell's views, a few frames of each dataset under the data
//!   roots, and uploads (kept in `CELL/uploads/`); see [`frames`].
//! - Labels: the engine's static classes (`surface` included) and dynamic classes.
//! - Jobs report the engine's own progress, scaled into the job's span, plus the
//!   adapter's steps (reading the frame, drawing overlays, the static 3D scene).
//!
//! ```no_run
//! use semcell_server::engine_service::{EngineService, EngineServiceConfig, PerceptionChoice};
//! let service = EngineService::open(&EngineServiceConfig {
//!     cell_dir: "cells/demo".into(),
//!     perception: PerceptionChoice::Synthetic(1),
//!     ..EngineServiceConfig::default()
//! })?;
//! # Ok::<(), semcell_server::ServiceError>(())
//! ```

mod convert;
pub mod frames;
mod images;
mod live;
mod setup;
mod upload;

use std::path::PathBuf;

use semcell_perception::backend::BackendOptions;
use semcell_perception::ModelDirs;
use semcell_recon::config::StageConfig;
use semcell_recon::{Engine, OnlineRequest};
use serde::{Deserialize, Serialize};

pub use convert::{answer, recon_error};
pub use frames::Camera;
pub use setup::{PerceptionChoice, SYNTHETIC_FRAMES};

use semcell_ontology::Relation;

use crate::dto::{CellInfo, FrameOption, Labels, LiveSnapshot, OnlineResult, SurveyResult};
use crate::error::ServiceError;
use crate::service::{CellService, FrameSource, Progress};

/// What an [`EngineService`] opens. The default works: the cell `./cell`, automatic
/// perception, the default models path, tract, the default stage configs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EngineServiceConfig {
    /// The cell directory (created when missing).
    pub cell_dir: PathBuf,
    /// Directories holding datasets whose frames the page offers.
    pub data_roots: Vec<PathBuf>,
    /// Models or the synthetic cell.
    pub perception: PerceptionChoice,
    /// Models directories searched before the defaults.
    pub model_dirs: Vec<PathBuf>,
    /// Inference backend and threads.
    pub backend: BackendOptions,
    /// The offline and online stages' configs.
    pub stages: StageConfig,
}

impl Default for EngineServiceConfig {
    fn default() -> Self {
        Self {
            cell_dir: PathBuf::from("cell"),
            data_roots: Vec::new(),
            perception: PerceptionChoice::default(),
            model_dirs: Vec::new(),
            backend: BackendOptions::default(),
            stages: StageConfig::default(),
        }
    }
}

/// A real cell behind the HTTP server.
pub struct EngineService {
    engine: Engine,
    live: live::LiveCache,
    frames: frames::Frames,
    info: CellInfo,
    background: Vec<String>,
}

impl EngineService {
    /// Opens the cell store (creating it), chooses and loads the perception once, and
    /// lists the frames on offer.
    pub fn open(config: &EngineServiceConfig) -> Result<Self, ServiceError> {
        let store = semcell_recon::store::CellStore::open_or_create(&config.cell_dir)
            .map_err(recon_error)?;
        let dirs = ModelDirs::discover(&config.model_dirs);
        let mut stages = config.stages.clone();
        let chosen = setup::choose(
            config.perception,
            &dirs,
            &config.backend,
            &store,
            &mut stages,
        )?;
        let engine = Engine::open(
            store.dir(),
            chosen.perceiver.clone(),
            chosen.perceiver.clone(),
            stages,
        )
        .map_err(recon_error)?;
        // A stored survey that is corrupt or of another version is refused now, naming
        // the file, rather than when the page first asks for it.
        engine.stored_survey().map_err(recon_error)?;
        let frames = frames::Frames::new(
            store.dir(),
            chosen.synthetic_dir.as_deref(),
            &config.data_roots,
        );
        let info = CellInfo {
            cell: store.dir().display().to_string(),
            perception: chosen.perceiver.describe(),
            data: match chosen.data {
                Some(what) => format!("{what}: {}", frames.describe()),
                None => frames.describe(),
            },
            note: chosen.note,
        };
        tracing::info!(
            "cell {}: perception {}; frames from {}",
            info.cell,
            info.perception,
            info.data
        );
        let live = live::LiveCache::new(&engine.store().dir().join("live"));
        Ok(Self {
            engine,
            live,
            frames,
            info,
            background: chosen.background,
        })
    }

    /// The engine.
    pub fn engine(&self) -> &Engine {
        &self.engine
    }

    /// The camera assumed for frames sent without intrinsics or depth scale: the
    /// surveyed frame's, else the current frame's.
    pub fn camera(&self) -> Option<Camera> {
        let surveyed = self.engine.stored_survey().ok().flatten().map(|s| Camera {
            intrinsics: s.frame.intrinsics,
            depth_scale: s.frame.depth_scale,
        });
        surveyed.or_else(|| self.frames.current_camera())
    }
}

/// Reports `f` of the engine's progress as `start + span * f` of the job's.
fn scaled<'a>(progress: &'a Progress, start: f32, span: f32) -> impl Fn(f32, &str) + Sync + 'a {
    move |f, stage| progress.report(start + span * f, stage)
}

impl CellService for EngineService {
    fn info(&self) -> CellInfo {
        self.info.clone()
    }

    fn labels(&self) -> Result<Labels, ServiceError> {
        let (statics, dynamics) = self.engine.labels();
        let keep = |v: Vec<String>| -> Vec<String> {
            v.into_iter()
                .filter(|l| !self.background.contains(l))
                .collect()
        };
        Ok(Labels {
            static_objects: keep(statics),
            dynamic_objects: keep(dynamics),
        })
    }

    fn frames(&self) -> Result<Vec<FrameOption>, ServiceError> {
        Ok(self.frames.options())
    }

    fn live_map(&self) -> Result<Option<std::sync::Arc<LiveSnapshot>>, ServiceError> {
        self.live.get()
    }

    fn stored_survey(&self) -> Result<Option<SurveyResult>, ServiceError> {
        let Some(survey) = self.engine.stored_survey().map_err(recon_error)? else {
            return Ok(None);
        };
        convert::stored_survey_result(&survey, &self.engine.store().survey_dir()).map(Some)
    }

    fn ontology(&self) -> Result<Vec<Relation>, ServiceError> {
        let o = self.engine.ontology().map_err(recon_error)?;
        Ok(o.relations().to_vec())
    }

    fn set_relation(&self, relation: &Relation) -> Result<Vec<Relation>, ServiceError> {
        let (o, outcome) = self
            .engine
            .set_relation(relation.clone())
            .map_err(recon_error)?;
        tracing::info!("ontology: {outcome:?}");
        Ok(o.relations().to_vec())
    }

    fn remove_relation(&self, dynamic_object: &str) -> Result<Vec<Relation>, ServiceError> {
        let (o, removed) = self
            .engine
            .remove_relation(dynamic_object)
            .map_err(recon_error)?;
        if removed.is_none() {
            return Err(ServiceError::NotFound {
                what: format!("relation for {dynamic_object:?}"),
            });
        }
        Ok(o.relations().to_vec())
    }

    fn survey(
        &self,
        frame: &FrameSource,
        progress: &Progress,
    ) -> Result<SurveyResult, ServiceError> {
        progress.report(0.0, "reading the frame");
        let (frame, input) = self.frames.read(frame, || self.camera())?;
        let run = self
            .engine
            .survey(&frame, input, &scaled(progress, 0.05, 0.7))
            .map_err(recon_error)?;
        progress.report(0.75, "building the static scene in 3D");
        let s = &run.output.survey;
        let scene = images::static_scene(
            &frame,
            &run.output.labels,
            &s.classes,
            &self.engine.config().online,
        )?;
        progress.report(0.9, "drawing the overlays");
        convert::survey_result(&frame, &run, scene)
    }

    fn reconstruct(
        &self,
        frame: &FrameSource,
        object: Option<&str>,
        progress: &Progress,
    ) -> Result<OnlineResult, ServiceError> {
        progress.report(0.0, "reading the frame");
        let survey = self
            .engine
            .stored_survey()
            .map_err(recon_error)?
            .ok_or(ServiceError::NoSurvey)?;
        let (frame, input) = self.frames.read(frame, || self.camera())?;
        let request = OnlineRequest {
            object: object.map(str::to_string),
            fallback: false,
        };
        let run = self
            .engine
            .reconstruct(&frame, &request, input, &scaled(progress, 0.05, 0.85))
            .map_err(recon_error)?;
        progress.report(0.9, "drawing the overlays");
        convert::online_result(&frame, &survey, &run)
    }
}
