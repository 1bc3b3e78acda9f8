//! The live loop: frames from a source, perception on each, fusion, and the map saved
//! every N frames and at the end.

use std::path::PathBuf;
use std::time::Instant;

use semcell_core::RgbdFrame;
use semcell_recon::Perceiver;
use serde::Serialize;

use super::{LiveError, LiveMap};

/// How [`run`] runs.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Classes asked of the perceiver; empty = all it knows.
    pub classes: Vec<String>,
    /// Save every this many frames (0 = only at the end).
    pub save_every: usize,
    /// Where to save; `None` = nowhere.
    pub out_dir: Option<PathBuf>,
}

/// What a run did.
#[derive(Debug, Clone, Default, Serialize)]
pub struct RunSummary {
    /// Frames processed in this run.
    pub frames: usize,
    /// Mean time per frame, perception included, milliseconds.
    pub ms_per_frame: f64,
    /// Mean time per frame in perception, milliseconds.
    pub perception_ms_per_frame: f64,
    /// Saves written.
    pub saves: usize,
}

/// Processes `frames` into `map`, perceiving each with `perceiver`; `progress(done)`
/// after each frame.
pub fn run(
    map: &mut LiveMap,
    frames: impl IntoIterator<Item = Result<RgbdFrame, LiveError>>,
    perceiver: &dyn Perceiver,
    options: &RunOptions,
    mut progress: impl FnMut(usize),
) -> Result<RunSummary, LiveError> {
    let classes = if options.classes.is_empty() {
        perceiver.labels()
    } else {
        options.classes.clone()
    };
    let start = Instant::now();
    let mut perception_s = 0.0;
    let mut summary = RunSummary::default();
    for frame in frames {
        let frame = frame?;
        let t = Instant::now();
        let perception = perceiver.perceive(&frame, &classes, None)?;
        perception_s += t.elapsed().as_secs_f64();
        map.process(&frame, &perception.objects)?;
        summary.frames += 1;
        progress(summary.frames);
        if let Some(dir) = &options.out_dir {
            if options.save_every > 0 && summary.frames % options.save_every == 0 {
                map.save(dir)?;
                summary.saves += 1;
            }
        }
    }
    if let Some(dir) = &options.out_dir {
        map.save(dir)?;
        summary.saves += 1;
    }
    let n = summary.frames.max(1) as f64;
    summary.ms_per_frame = start.elapsed().as_secs_f64() * 1e3 / n;
    summary.perception_ms_per_frame = perception_s * 1e3 / n;
    tracing::info!(?summary, "live run done");
    Ok(summary)
}
