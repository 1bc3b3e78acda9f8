//! What a training run is asked ([`TrainRequest`]), shows while it runs ([`Progress`])
//! and gives back ([`TrainOutcome`]).

use std::path::PathBuf;

use semcell_perception::{BackendOptions, ResolvedModel};

use crate::checkpoint::EpochRecord;
use crate::config::TrainConfig;
use crate::data::DataSource;
use crate::export::Exported;
use crate::validate::Evaluation;

/// What to train.
#[derive(Debug, Clone)]
pub struct TrainRequest {
    /// Training images.
    pub train: DataSource,
    /// Validation images.
    pub valid: DataSource,
    /// The base detector (a YOLOX spec).
    pub base: ResolvedModel,
    /// Output folder.
    pub out: PathBuf,
    /// Name of the exported model.
    pub name: String,
    /// The recipe.
    pub config: TrainConfig,
    /// The backend running the frozen network.
    pub backend: BackendOptions,
    /// Go on from `OUT/train/last.safetensors`.
    pub resume: bool,
}

/// What the CLI shows while training.
pub trait Progress {
    /// A stage of `len` steps starts (`features train`, `epoch 3/30`, ...).
    fn start(&mut self, stage: &str, len: u64);
    /// One step done, with a short message (the running loss).
    fn step(&mut self, message: &str);
    /// The stage ended.
    fn finish(&mut self, summary: &str);
}

/// A [`Progress`] that shows nothing (the stages still go to `tracing` at `info`).
pub struct Quiet;

impl Progress for Quiet {
    fn start(&mut self, _: &str, _: u64) {}
    fn step(&mut self, _: &str) {}
    fn finish(&mut self, _: &str) {}
}

/// A [`Progress`] that panics when the stage `0` starts: a run killed there, for the
/// tests of `--resume` (the checkpoints of the epochs before it are on disk).
pub struct KillAt(pub &'static str);

impl Progress for KillAt {
    fn start(&mut self, stage: &str, _: u64) {
        assert_ne!(stage, self.0, "killed");
    }
    fn step(&mut self, _: &str) {}
    fn finish(&mut self, _: &str) {}
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct TrainOutcome {
    /// The exported model.
    pub exported: Exported,
    /// Every epoch.
    pub history: Vec<EpochRecord>,
    /// The best epoch (1-based) and the final evaluation of its head on the valid set.
    pub best_epoch: usize,
    /// The exported model's evaluation on the validation set (loaded and run by
    /// `semcell_perception::Detector`, score threshold `valid_score`).
    pub evaluation: Evaluation,
    /// Validation mAP@0.5 of the untrained head.
    pub initial_map50: f64,
    /// Seconds spent computing features, training (epochs), and in total.
    pub seconds: Timing,
    /// The backend that ran the frozen network.
    pub backend: String,
    /// Training samples (images x copies) and validation images.
    pub samples: (usize, usize),
}

/// Wall times in seconds.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct Timing {
    /// Feature extraction.
    pub features: f64,
    /// Epochs (training steps and validation).
    pub epochs: f64,
    /// Everything.
    pub total: f64,
}
