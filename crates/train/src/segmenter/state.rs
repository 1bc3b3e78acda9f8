//! A segmenter run's checkpoints, for `--resume`: the classifier and AdamW's moments
//! after every epoch (`OUT/train/last.safetensors`), the best epoch's classifier
//! (`best.safetensors`), both through [`crate::checkpoint::save_vars`], and the run's
//! state as JSON (`seg_state.json`), each written under a temporary name and renamed.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::SegEpoch;
use crate::{Result, TrainError};

/// Where a segmenter run is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegState {
    /// Epochs done.
    pub epochs_done: usize,
    /// The best epoch so far (1-based; 0 before any).
    pub best_epoch: usize,
    /// Its grid mIoU.
    pub best_miou: f64,
    /// AdamW steps taken.
    pub step: u64,
    /// The crops' classes the classifier was made for.
    pub classes: Vec<String>,
    /// Every epoch so far.
    pub history: Vec<SegEpoch>,
}

/// `(last, best, state)` checkpoint files of a run folder.
pub fn paths(run: &Path) -> (PathBuf, PathBuf, PathBuf) {
    (
        run.join("last.safetensors"),
        run.join("best.safetensors"),
        run.join("seg_state.json"),
    )
}

/// Writes the state.
pub fn save(state: &SegState, path: &Path) -> Result<()> {
    let text = serde_json::to_string_pretty(state).expect("plain data");
    Ok(semcell_io::atomic_write(path, |w| {
        std::io::Write::write_all(w, text.as_bytes())
    })?)
}

/// Reads the state of a run to resume, made for `classes`.
pub fn load(path: &Path, classes: &[String]) -> Result<SegState> {
    let bad = |reason: String| TrainError::Checkpoint {
        path: path.to_path_buf(),
        reason,
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| bad(format!("cannot read the run state to resume: {e}")))?;
    let state: SegState =
        serde_json::from_str(&text).map_err(|e| bad(format!("not a segmenter run state: {e}")))?;
    if state.classes != classes {
        return Err(bad(format!(
            "made for classes {:?}, the crops have {classes:?}",
            state.classes
        )));
    }
    Ok(state)
}
