//! The training recipe and its defaults (`semcell train detector --help` prints them).

use serde::{Deserialize, Serialize};

use crate::augment::AugmentConfig;

/// The default recipe: frozen YOLOX-nano features (the stems' inputs) of each training
/// image and 2 augmented copies, the head trained from its stems on (stems and branch
/// convolutions from their pretrained weights at the head's rate, a new class conv)
/// 12 epochs (batch 16, AdamW lr 2e-3 with 1 epoch of warm-up then cosine to lr/20,
/// weight decay 5e-4), validation mAP@0.5 each epoch, stopping after 8 epochs without
/// a better one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainConfig {
    /// Epochs at most.
    pub epochs: usize,
    /// Images per step.
    pub batch: usize,
    /// Peak learning rate.
    pub lr: f64,
    /// AdamW's decoupled weight decay (weights only).
    pub weight_decay: f64,
    /// Epochs of linear warm-up.
    pub warmup_epochs: f64,
    /// Seed of augmentation, initialisation and batch order.
    pub seed: u64,
    /// Augmented copies per training image, besides the image itself.
    pub copies: usize,
    /// Stop after this many epochs without a better validation mAP@0.5.
    pub patience: usize,
    /// Classes with fewer validation objects are left out of the early-stopping mAP.
    pub min_instances: usize,
    /// Score threshold of the validation detections (low: mAP needs the whole curve).
    pub valid_score: f32,
    /// Threads of the backbone's runs and of candle (0: all cores).
    pub threads: usize,
    /// Also train the branch convolutions (`cls_convs`, `reg_convs`) from their
    /// pretrained weights, on the cached stem feature.
    pub branches: bool,
    /// Also train the 1x1 stems before the branches (implies `branches`), on the
    /// cached feature pyramid's outputs.
    pub stems: bool,
    /// The branch convolutions' learning rate as a fraction of `lr`.
    pub branch_lr: f64,
    /// The augmentation.
    pub augment: AugmentConfig,
}

impl TrainConfig {
    /// How far into the base network the run trains.
    pub fn depth(&self) -> Depth {
        match (self.stems, self.branches) {
            (true, _) => Depth::Stems,
            (false, true) => Depth::Branches,
            (false, false) => Depth::Head,
        }
    }
}

/// How far back from its predictions a run trains the base network, and so which of
/// its features are cached ([`crate::head_graph::HeadGraph::feature_names`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Depth {
    /// The 1x1 predictions only; cached: the two branch outputs of every stride.
    Head,
    /// The predictions and the branch convolutions; cached: the stem's output.
    Branches,
    /// The predictions, the branches and the 1x1 stem; cached: the stem's input (the
    /// feature pyramid's output of the stride).
    Stems,
}

impl Depth {
    /// Whether the branch convolutions are trained.
    pub fn branches(self) -> bool {
        self != Depth::Head
    }

    /// Whether the stems are trained.
    pub fn stems(self) -> bool {
        self == Depth::Stems
    }
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            epochs: 12,
            batch: 16,
            lr: 2e-3,
            weight_decay: 5e-4,
            warmup_epochs: 1.0,
            seed: 0,
            copies: 2,
            patience: 8,
            min_instances: 10,
            valid_score: 0.01,
            threads: 0,
            branches: true,
            stems: true,
            branch_lr: 1.0,
            augment: AugmentConfig::default(),
        }
    }
}
