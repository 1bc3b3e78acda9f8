//! The whole story on built-in data: survey a cell, set an ontology, ask for a tool,
//! answer in 3D. What `semcell demo` runs.
//!
//! The data: the real TUM fr1/desk frame committed in `data/sample` (else the shared
//! copy of the sequence) with the real networks: the default detector when fetched,
//! else the committed YOLOX-nano, and the committed DeepLabV3. The synthetic cell with
//! oracle perception only when asked for (or when no real frame or detector is found).
//! [`DemoSource::describe`] says which, and why.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use semcell_ontology::{Ontology, Relation};
use semcell_perception::backend::BackendOptions;
use semcell_perception::ModelDirs;
use serde_json::json;

use crate::answer::Answer;
use crate::engine::Engine;
use crate::model_perceiver::{ModelPerceiver, DEFAULT_DETECTOR, EMBEDDED_DETECTOR};
use crate::perception::load_perception;
use crate::perception::SegmenterChoice;
use crate::{OnlineRequest, OraclePerceiver, ReconError, Result};
use semcell_synth::{SynthCell, SynthConfig};

/// The TUM sequence the real demo uses when the embedded sample is not there, under
/// the shared data folder.
pub const DEMO_TUM: &str = "data/rgbd/tum_fr1_desk";
/// The synthetic demo cell's seed.
pub const DEMO_SEED: u64 = 1;

/// Which data the demo runs on.
#[derive(Debug, Clone, PartialEq)]
pub enum DemoSource {
    /// A real TUM frame with real networks.
    Real {
        /// The TUM sequence (the embedded sample, or the shared copy).
        dataset: PathBuf,
        /// The detector spec it runs.
        detector: String,
    },
    /// The synthetic cell with oracle perception, and why the real data was not used.
    Synthetic {
        /// Why not the real data.
        reason: String,
    },
}

impl DemoSource {
    /// The real frame (the embedded sample, else the shared TUM sequence) with the
    /// default detector (else the embedded one) unless `synthetic`; the synthetic cell
    /// when asked for or when neither a frame nor a detector is found.
    pub fn choose(dirs: &ModelDirs, synthetic: bool) -> Self {
        if synthetic {
            return Self::Synthetic {
                reason: "asked for with --synthetic".into(),
            };
        }
        let dataset =
            semcell_io::shared::sample_dir().or_else(|| semcell_io::shared::shared_path(DEMO_TUM));
        let Some(dataset) = dataset else {
            return Self::Synthetic {
                reason: format!(
                    "neither the embedded sample ({}) nor the shared data ({DEMO_TUM}) is here",
                    semcell_io::shared::SAMPLE_DIR
                ),
            };
        };
        match ModelPerceiver::default_detector(dirs) {
            Some(detector) => Self::Real {
                dataset,
                detector: detector.to_string(),
            },
            None => Self::Synthetic {
                reason: format!(
                    "no detector is on the models path (neither {DEFAULT_DETECTOR}, fetched by \
                     `semcell models fetch`, nor the embedded {EMBEDDED_DETECTOR})"
                ),
            },
        }
    }

    /// One line for people.
    pub fn describe(&self) -> String {
        match self {
            Self::Real { dataset, detector } => format!(
                "real data: TUM fr1/desk frame 0 ({}) with the {detector} detector",
                dataset.display()
            ),
            Self::Synthetic { reason } => format!(
                "the synthetic work cell (seed {DEMO_SEED}) with oracle perception, because {reason}"
            ),
        }
    }
}

/// What the demo did and where it wrote it.
#[derive(Debug, Clone)]
pub struct DemoReport {
    /// The data it ran on.
    pub source: DemoSource,
    /// The models it ran (`"detector yolox-nano, segmenter deeplabv3 (...)"`); `None`
    /// for the oracle.
    pub perception: Option<String>,
    /// The cell store.
    pub cell: PathBuf,
    /// The survey folder.
    pub survey_dir: PathBuf,
    /// The online result folder.
    pub online_dir: PathBuf,
    /// Static objects surveyed (`"dining table #1"`).
    pub statics: Vec<String>,
    /// The ontology used.
    pub ontology: Ontology,
    /// The answers.
    pub answers: Vec<Answer>,
}

/// Runs the demo into `out` (created; a previous demo cell there is replaced). Real
/// perception runs on `backend`.
pub fn run_demo(
    out: &Path,
    source: DemoSource,
    dirs: &ModelDirs,
    backend: &BackendOptions,
) -> Result<DemoReport> {
    std::fs::create_dir_all(out).map_err(|e| ReconError::os(out, e))?;
    let cell = out.join("cell");
    if cell.join("cell-store.json").is_file() {
        std::fs::remove_dir_all(&cell).map_err(|e| ReconError::os(&cell, e))?;
    }
    let mut perception = None;
    let (frame, engine, ontology, request, input) = match &source {
        DemoSource::Real { dataset, detector } => {
            let ds = semcell_io::Dataset::open(dataset)?;
            let frame = ds.frame(0)?;
            let loaded = load_perception(
                dirs,
                detector,
                &SegmenterChoice::Default,
                backend,
                Default::default(),
            )?;
            perception = Some(loaded.describe());
            let model = Arc::new(loaded.perceiver);
            let engine = Engine::open(&cell, model.clone(), model, Default::default())?;
            let ontology = Ontology::from_relations([
                Relation::new("keyboard", "surface", "typing")?,
                Relation::new("mouse", "surface", "pointing")?,
            ])?;
            let request = OnlineRequest {
                object: Some("keyboard".into()),
                fallback: false,
            };
            let input = json!({"dataset": dataset, "frame": 0});
            (frame, engine, ontology, request, input)
        }
        DemoSource::Synthetic { .. } => {
            let config = SynthConfig {
                frames: 1,
                ..SynthConfig::with_seed(DEMO_SEED)
            };
            let synth = SynthCell::generate(&config).map_err(|e| ReconError::Frame {
                frame: "synthetic".into(),
                message: e.to_string(),
            })?;
            let synth_dir = out.join("synthetic-cell");
            synth
                .write(&synth_dir, true)
                .map_err(|e| ReconError::Store {
                    path: synth_dir.clone(),
                    message: e.to_string(),
                })?;
            let oracle = Arc::new(OraclePerceiver::from_cell(&synth));
            // Exact synthetic depth is good beyond Open3D's 3 m default truncation: the
            // shelf at the back of the room gets its 3D answer too.
            let mut stages = crate::config::StageConfig::default();
            stages.offline.geometry.max_depth_m = config.max_depth_m;
            stages.online.geometry.max_depth_m = config.max_depth_m;
            let engine = Engine::open(&cell, oracle.clone(), oracle, stages)?;
            let frame = synth.frames[0].frame.clone();
            let input = json!({"synthetic": synth_dir, "seed": DEMO_SEED, "frame": 0});
            (
                frame,
                engine,
                synth.ontology.clone(),
                OnlineRequest::default(),
                input,
            )
        }
    };
    let survey = engine.survey(&frame, input.clone(), &|_, _| {})?;
    engine.save_ontology(&ontology)?;
    let online = engine.reconstruct(&frame, &request, input, &|_, _| {})?;
    Ok(DemoReport {
        source,
        perception,
        cell,
        survey_dir: survey.dir,
        online_dir: online.dir,
        statics: survey
            .output
            .survey
            .objects
            .iter()
            .map(|o| o.name())
            .collect(),
        ontology,
        answers: online.output.record.answers,
    })
}
