//! Building a [`TrialSetup`]: the frame, the modes' perceivers, the survey the regions
//! come from and the objects to request ([`build`]; `semcell bench trials` only parses
//! its arguments into a [`SetupRequest`]).
//!
//! The survey is read from a cell store ([`SetupRequest::cell`]) or made on the frame
//! with the regions mode's perceiver. The objects are [`SetupRequest::objects`]
//! (related as the known ontology says, else to [`SetupRequest::on`]), else the
//! synthetic truth's tools on their related static objects, else the cell ontology's
//! objects, else the classes the detector finds on the frame (best first, static
//! classes left out).

mod modes;
mod relations;

use std::path::PathBuf;
use std::sync::Arc;

use semcell_core::{LabelImage, RgbdFrame};
use semcell_ontology::Ontology;
use semcell_perception::backend::BackendOptions;
use semcell_perception::ModelDirs;
use semcell_recon::config::{OfflineConfig, StageConfig};
use semcell_recon::perceiver::Perceiver;
use semcell_recon::perception::{load_perception, SegmenterChoice};
use semcell_recon::records::Survey;
use semcell_recon::{OraclePerceiver, ReconError};
use semcell_synth::{SynthCell, SynthConfig};
use serde_json::json;
use thiserror::Error;

pub use modes::{model_modes, perceiver_modes};
pub use relations::{
    detected_classes, relations_for, synthetic_relations, MIN_VISIBLE_PX, TRIAL_TASK,
};

use super::{Machine, ModeSetup, TrialConfig, TrialReport, TrialResult, TrialSetup};

/// Where the trials' frame comes from.
#[derive(Debug, Clone)]
pub enum TrialInput {
    /// A synthetic cell of this seed, one 640x480 view rendered in memory.
    Synthetic(u64),
    /// A frame already read.
    Frame {
        /// The frame.
        frame: Box<RgbdFrame>,
        /// What it is, for the report (`{"input": ..., "frame": N}`).
        describe: serde_json::Value,
        /// The dataset folder it came from (a synthetic cell's, for the oracle).
        dataset: Option<PathBuf>,
    },
}

/// How the modes perceive.
#[derive(Debug, Clone)]
pub enum TrialPerception {
    /// The synthetic cell's truth labels: [`TrialInput::Synthetic`], or a dataset
    /// written by `semcell synth`.
    Oracle,
    /// A detector and segmenter from the models path.
    Models {
        /// The models search path.
        dirs: ModelDirs,
        /// The detector spec.
        detector: String,
        /// The segmenter.
        segmenter: SegmenterChoice,
        /// Backend and threads.
        backend: BackendOptions,
    },
}

/// What the trials run on, as chosen on the command line.
#[derive(Debug, Clone)]
pub struct SetupRequest {
    /// The frame.
    pub input: TrialInput,
    /// The perception.
    pub perception: TrialPerception,
    /// A cell store whose survey and ontology to use (else the frame is surveyed).
    pub cell: Option<PathBuf>,
    /// Objects to request, in order (trial `k` requests the first `k`); empty: chosen
    /// as the module docs say.
    pub objects: Vec<String>,
    /// The static class that `objects` and detected objects are related to.
    pub on: String,
    /// The stage config; `None`: the defaults, with a synthetic cell's depth range.
    pub stages: Option<StageConfig>,
}

/// A built setup with what the report says about it.
pub struct BuiltSetup {
    /// What the trials run on.
    pub setup: TrialSetup,
    /// The input, the objects (`chosen_by`, `relations`), the regions and the modes'
    /// perceivers, for the report.
    pub describe: serde_json::Value,
    /// The models' backend (`None` for the oracle).
    pub backend: Option<BackendOptions>,
}

impl BuiltSetup {
    /// The report of `trials` run on this setup with `config` (`figures`: the files
    /// written; `semcell`: the version), with this machine's facts.
    pub fn report(
        &self,
        semcell: &str,
        config: TrialConfig,
        trials: Vec<TrialResult>,
        figures: Vec<PathBuf>,
    ) -> TrialReport {
        let backend = self.backend.map(|b| b.kind.name().to_string());
        let threads = self.backend.map(|b| b.effective_threads());
        TrialReport {
            semcell: semcell.to_string(),
            config,
            online: self.setup.online.clone(),
            input: self.describe.clone(),
            survey: self.setup.survey.objects.iter().map(|o| o.name()).collect(),
            machine: Machine::detect(backend, threads),
            trials,
            figures,
        }
    }

    /// `(static class, object)` of the relations among the first `objects` whose
    /// static class the survey lacks: the regions mode searches nothing for them.
    pub fn missing_statics(&self, objects: usize) -> Vec<(String, String)> {
        self.setup
            .relations
            .iter()
            .take(objects)
            .filter(|r| {
                self.setup
                    .survey
                    .with_label(&r.static_object)
                    .next()
                    .is_none()
            })
            .map(|r| (r.static_object.clone(), r.dynamic.clone()))
            .collect()
    }
}

/// Errors while building a setup.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SetupError {
    /// Oracle perception without a synthetic cell to read the truth of.
    #[error("oracle perception needs a synthetic cell (--synthetic SEED) or a --dataset written by `semcell synth`")]
    NoOracle,
    /// No object given and no detector to choose them with.
    #[error("no detector to choose the objects with; give --object")]
    NoDetector,
    /// The synthetic cell could not be generated.
    #[error("synthetic cell (seed {seed}): {message}")]
    Synthetic {
        /// Its seed.
        seed: u64,
        /// What failed.
        message: String,
    },
    /// Loading models, surveying or reading the cell failed.
    #[error(transparent)]
    Recon(#[from] ReconError),
    /// The detector failed on the frame.
    #[error(transparent)]
    Perception(#[from] semcell_perception::PerceptionError),
    /// A relation made up for an object is invalid.
    #[error("trial objects: {0}")]
    Ontology(#[from] semcell_ontology::Problem),
}

impl SetupError {
    /// True when the request is at fault (bad input), not the machine.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Self::NoOracle | Self::Synthetic { .. } | Self::Ontology(_) => true,
            Self::NoDetector => false,
            Self::Recon(e) => e.is_bad_input(),
            Self::Perception(e) => e.is_bad_input(),
        }
    }
}

/// Builds the setup of `request` (see the module docs).
pub fn build(request: SetupRequest) -> Result<BuiltSetup, SetupError> {
    let (frame, input_describe, synth, dataset) = match request.input {
        TrialInput::Synthetic(seed) => {
            let config = SynthConfig {
                frames: 1,
                ..SynthConfig::with_seed(seed)
            };
            let cell = SynthCell::generate(&config).map_err(|e| SetupError::Synthetic {
                seed,
                message: e.to_string(),
            })?;
            let describe = json!({"synthetic": {"seed": seed, "config": config}, "frame": 0});
            (cell.frames[0].frame.clone(), describe, Some(cell), None)
        }
        TrialInput::Frame {
            frame,
            describe,
            dataset,
        } => (*frame, describe, None, dataset),
    };
    let mut stages = request.stages.clone().unwrap_or_default();
    if let Some(cell) = synth.as_ref().filter(|_| request.stages.is_none()) {
        // Exact synthetic depth is good beyond Open3D's 3 m default truncation.
        stages.online.geometry.max_depth_m = cell.config.max_depth_m;
        stages.offline.geometry.max_depth_m = cell.config.max_depth_m;
    }
    let (offline, online) = (stages.offline, stages.online);
    let (modes, model, backend) = perception(&request.perception, synth.as_ref(), &dataset)?;
    let static_perceiver: Arc<dyn Perceiver> = match (&model, modes.last()) {
        (Some(m), _) => m.clone(),
        (None, Some(m)) => m.perceiver.clone(),
        (None, None) => unreachable!("every perception sets up at least two modes"),
    };
    let (survey, static_labels, ontology) =
        survey(request.cell.as_ref(), &frame, static_perceiver, &offline)?;
    let known = ontology
        .clone()
        .or_else(|| synth.as_ref().map(|c| c.ontology.clone()));
    let (relations, chosen_by) = if !request.objects.is_empty() {
        let r = relations_for(&request.objects, &request.on, known.as_ref())?;
        (r, "--object")
    } else if let Some(cell) = &synth {
        (synthetic_relations(cell, 0), "the synthetic truth")
    } else if let Some(o) = &ontology {
        (o.relations().to_vec(), "the cell's ontology")
    } else {
        let Some(m) = &model else {
            return Err(SetupError::NoDetector);
        };
        let classes = detected_classes(m.detector(), &frame, &offline.static_classes)?;
        let r = relations_for(&classes, &request.on, None)?;
        (r, "the detector on the whole frame")
    };
    let view = semcell_recon::roi::view_of(&frame, &survey, &online.world_up);
    let regions: Vec<serde_json::Value> = survey
        .objects
        .iter()
        .filter(|o| relations.iter().any(|r| r.static_object == o.label))
        .filter_map(|o| {
            let b = semcell_recon::roi::region(o, &frame, &view, &online.roi)?;
            Some(json!({"static": o.name(), "bbox": [b.x0, b.y0, b.x1, b.y1]}))
        })
        .collect();
    let mut describe = input_describe;
    describe["objects"] = json!({"chosen_by": chosen_by, "relations": relations});
    describe["regions"] = json!(regions);
    describe["perception"] = json!(modes
        .iter()
        .map(|m| json!({"mode": m.mode, "perceiver": m.perceiver.describe()}))
        .collect::<Vec<_>>());
    Ok(BuiltSetup {
        setup: TrialSetup {
            frame,
            survey,
            static_labels,
            relations,
            modes,
            online,
        },
        describe,
        backend,
    })
}

type Perception = (
    Vec<ModeSetup>,
    Option<Arc<semcell_recon::ModelPerceiver>>,
    Option<BackendOptions>,
);

/// The modes' perceivers: the oracle, or the models loaded once.
fn perception(
    perception: &TrialPerception,
    synth: Option<&SynthCell>,
    dataset: &Option<PathBuf>,
) -> Result<Perception, SetupError> {
    match perception {
        TrialPerception::Oracle => {
            let oracle = match (synth, dataset) {
                (Some(cell), _) => OraclePerceiver::from_cell(cell),
                (None, Some(dir)) => OraclePerceiver::from_dir(dir)?,
                (None, None) => return Err(SetupError::NoOracle),
            };
            Ok((perceiver_modes(Arc::new(oracle)), None, None))
        }
        TrialPerception::Models {
            dirs,
            detector,
            segmenter,
            backend,
        } => {
            let loaded = load_perception(dirs, detector, segmenter, backend, Default::default())?;
            let (model, modes) = model_modes(loaded.perceiver);
            Ok((modes, Some(model), Some(*backend)))
        }
    }
}

/// The survey (from the cell store, else made on the frame), its label image, and the
/// cell's ontology when a cell is given.
fn survey(
    cell: Option<&PathBuf>,
    frame: &RgbdFrame,
    perceiver: Arc<dyn Perceiver>,
    offline: &OfflineConfig,
) -> Result<(Survey, Option<LabelImage>, Option<Ontology>), SetupError> {
    if let Some(dir) = cell {
        let store = semcell_recon::store::CellStore::open(dir)?;
        let survey = store.survey()?;
        let labels = store.static_labels().ok();
        let ontology = store.ontology()?;
        return Ok((survey, labels, Some(ontology)));
    }
    let out = semcell_recon::offline::survey(frame, perceiver.as_ref(), offline)?;
    Ok((out.survey, Some(out.labels), None))
}
