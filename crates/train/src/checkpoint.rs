//! Checkpoints: the head's parameters and AdamW's moments in one safetensors file
//! (candle's writer; names `param.l0.reg_w`, `m.l0.reg_w`, `v.l0.reg_w`, ...) and the
//! run's state as JSON beside it. Each is written under a temporary name and renamed.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use candle_core::{Tensor, Var};
use serde::{Deserialize, Serialize};

use crate::head::Head;
use crate::optim::AdamW;
use crate::{Result, TrainError};

/// One epoch's numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpochRecord {
    /// 1-based epoch.
    pub epoch: usize,
    /// Mean batch loss (Eq. L.1) and its parts.
    pub loss: crate::loss::LossParts,
    /// Validation mAP@0.5 over the classes with enough instances.
    pub map50: f64,
    /// Validation mAP@[0.5:0.95] (COCO's AP) over all classes.
    pub map: f64,
    /// Learning rate at the epoch's last step.
    pub lr: f64,
    /// Wall time of the epoch's training steps and validation, seconds.
    pub seconds: f64,
}

/// Where a run is and what it has seen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunState {
    /// Epochs done.
    pub epochs_done: usize,
    /// The best epoch so far (1-based; 0 before any).
    pub best_epoch: usize,
    /// Its mAP@0.5.
    pub best_map50: f64,
    /// AdamW steps taken.
    pub step: u64,
    /// Class names the head was made for.
    pub classes: Vec<String>,
    /// Validation mAP@0.5 of the untrained head (epoch 0).
    pub initial_map50: f64,
    /// Every epoch so far.
    pub history: Vec<EpochRecord>,
}

/// The checkpoint files of a run folder.
pub fn paths(run: &Path) -> (PathBuf, PathBuf, PathBuf) {
    (
        run.join("last.safetensors"),
        run.join("best.safetensors"),
        run.join("state.json"),
    )
}

fn save_tensors(map: &HashMap<String, Tensor>, path: &Path) -> Result<()> {
    let tmp = path.with_extension(format!("safetensors.tmp-{}", std::process::id()));
    candle_core::safetensors::save(map, &tmp)?;
    std::fs::rename(&tmp, path).map_err(|e| TrainError::io(path, e))
}

/// Writes the head (and, with `opt`, AdamW's moments) to `path`.
pub fn save(head: &Head, opt: Option<&AdamW>, path: &Path) -> Result<()> {
    save_vars(&head.named_vars(), opt, path)
}

/// Writes named parameters (and, with `opt`, their AdamW moments) to `path`: the
/// detector's head and the segmenter's classifier alike.
pub fn save_vars(vars: &[(String, &Var)], opt: Option<&AdamW>, path: &Path) -> Result<()> {
    let mut map = HashMap::new();
    for (name, var) in vars {
        map.insert(format!("param.{name}"), var.as_tensor().clone());
        if let Some((m, v)) = opt.and_then(|o| o.moments.get(name)) {
            map.insert(format!("m.{name}"), m.clone());
            map.insert(format!("v.{name}"), v.clone());
        }
    }
    save_tensors(&map, path)
}

/// Writes the run state.
pub fn save_state(state: &RunState, path: &Path) -> Result<()> {
    let text = serde_json::to_string_pretty(state).expect("plain data");
    Ok(semcell_io::atomic_write(path, |w| {
        std::io::Write::write_all(w, text.as_bytes())
    })?)
}

/// Reads the run state.
pub fn load_state(path: &Path) -> Result<RunState> {
    let text = std::fs::read_to_string(path).map_err(|e| TrainError::Checkpoint {
        path: path.to_path_buf(),
        reason: format!("cannot read the run state to resume: {e}"),
    })?;
    serde_json::from_str(&text).map_err(|e| TrainError::Checkpoint {
        path: path.to_path_buf(),
        reason: format!("not a run state: {e}"),
    })
}

/// Loads parameters (and moments into `opt`) from `path` into `head`.
pub fn load(head: &Head, opt: Option<&mut AdamW>, path: &Path) -> Result<()> {
    load_vars(&head.named_vars(), opt, path)
}

/// Loads named parameters (and their moments into `opt`) from `path`; every parameter
/// must be there with its shape.
pub fn load_vars(vars: &[(String, &Var)], opt: Option<&mut AdamW>, path: &Path) -> Result<()> {
    let bad = |reason: String| TrainError::Checkpoint {
        path: path.to_path_buf(),
        reason,
    };
    let map = candle_core::safetensors::load(path, &candle_core::Device::Cpu)
        .map_err(|e| bad(e.to_string()))?;
    let mut moments = HashMap::new();
    for (name, var) in vars {
        let t = map
            .get(&format!("param.{name}"))
            .ok_or_else(|| bad(format!("no tensor param.{name}")))?;
        if t.dims() != var.as_tensor().dims() {
            return Err(bad(format!(
                "param.{name} has shape {:?}, the head {:?}",
                t.dims(),
                var.as_tensor().dims()
            )));
        }
        var.set(t)?;
        if let (Some(m), Some(v)) = (map.get(&format!("m.{name}")), map.get(&format!("v.{name}"))) {
            moments.insert(name.clone(), (m.clone(), v.clone()));
        }
    }
    if let Some(opt) = opt {
        if moments.len() != opt.moments.len() {
            return Err(bad("the checkpoint has no optimiser moments".into()));
        }
        opt.moments = moments;
    }
    Ok(())
}
