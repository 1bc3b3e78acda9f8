//! The live loop: frames from a source, gated perception on each ([`LiveMap::step`]),
//! fusion, and the map saved every N frames and at the end; the cost of every frame and
//! the mean cost per perception path.

use std::path::PathBuf;
use std::time::Instant;

use semcell_core::RgbdFrame;
use semcell_recon::Perceiver;
use serde::Serialize;

use super::step::{FrameCost, PerceptionPath};
use super::{FrameReport, LiveError, LiveMap};

/// How [`run`] runs.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Classes asked of the perceiver; empty = all it knows.
    pub classes: Vec<String>,
    /// Classes whose regions in the map are always perceived: the requested objects
    /// and the static objects they live on (from the ontology).
    pub requested: Vec<String>,
    /// Save every this many frames (0 = only at the end).
    pub save_every: usize,
    /// Where to save; `None` = nowhere.
    pub out_dir: Option<PathBuf>,
}

/// The frames of one perception path and their mean cost.
#[derive(Debug, Clone, Default, Serialize)]
pub struct PathCost {
    /// Frames that took the path.
    pub frames: usize,
    /// Mean time per frame, milliseconds (gate, perception and fusion).
    pub ms_per_frame: f64,
    /// Mean perception time per frame, milliseconds.
    pub perception_ms_per_frame: f64,
    /// Mean fraction of the frame's pixels perceived.
    pub perceived_fraction: f64,
}

impl PathCost {
    fn of(costs: &[FrameCost], path: PerceptionPath) -> Self {
        let c: Vec<&FrameCost> = costs.iter().filter(|c| c.path == path).collect();
        let n = c.len().max(1) as f64;
        Self {
            frames: c.len(),
            ms_per_frame: c.iter().map(|c| c.total_ms).sum::<f64>() / n,
            perception_ms_per_frame: c.iter().map(|c| c.perception_ms).sum::<f64>() / n,
            perceived_fraction: c
                .iter()
                .map(|c| c.perceived_px as f64 / c.frame_px.max(1) as f64)
                .sum::<f64>()
                / n,
        }
    }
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
    /// Frames perceived whole (keyframes, or most of the frame changed).
    pub whole: PathCost,
    /// Frames perceived in regions only.
    pub regions: PathCost,
    /// Frames with no perception (nothing changed): geometry only.
    pub geometry_only: PathCost,
    /// Mean cost of a geometry-only frame over that of a keyframe (`None` without
    /// both): the issue asks at most 0.2.
    pub unchanged_over_full: Option<f64>,
    /// Every frame's path and cost.
    pub costs: Vec<FrameCost>,
}

/// One frame done, as [`run`] hands it to its `on_frame` callback: the map just after
/// the frame was fused (a progress bar, a recorder of what the map publishes).
pub struct FrameDone<'a> {
    /// Frames processed in this run so far, this one included.
    pub done: usize,
    /// The frame.
    pub frame: &'a RgbdFrame,
    /// What fusing it did.
    pub report: &'a FrameReport,
    /// Its path and cost.
    pub cost: &'a FrameCost,
    /// The map with it fused.
    pub map: &'a LiveMap,
}

/// Processes `frames` into `map`, perceiving each with `perceiver` where the gate says
/// ([`LiveMap::step`]); `on_frame` after each frame is fused (before a save).
pub fn run(
    map: &mut LiveMap,
    frames: impl IntoIterator<Item = Result<RgbdFrame, LiveError>>,
    perceiver: &dyn Perceiver,
    options: &RunOptions,
    mut on_frame: impl FnMut(&FrameDone<'_>),
) -> Result<RunSummary, LiveError> {
    let classes = if options.classes.is_empty() {
        perceiver.labels()
    } else {
        options.classes.clone()
    };
    let start = Instant::now();
    let mut summary = RunSummary::default();
    for frame in frames {
        let frame = frame?;
        let (report, cost) = map.step(&frame, perceiver, &classes, &options.requested)?;
        summary.frames += 1;
        on_frame(&FrameDone {
            done: summary.frames,
            frame: &frame,
            report: &report,
            cost: &cost,
            map,
        });
        summary.costs.push(cost);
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
    summary.perception_ms_per_frame =
        summary.costs.iter().map(|c| c.perception_ms).sum::<f64>() / n;
    summary.whole = PathCost::of(&summary.costs, PerceptionPath::Whole);
    summary.regions = PathCost::of(&summary.costs, PerceptionPath::Regions);
    summary.geometry_only = PathCost::of(&summary.costs, PerceptionPath::GeometryOnly);
    summary.unchanged_over_full = (summary.whole.frames > 0 && summary.geometry_only.frames > 0)
        .then(|| summary.geometry_only.ms_per_frame / summary.whole.ms_per_frame);
    tracing::info!(
        frames = summary.frames,
        whole = summary.whole.frames,
        regions = summary.regions.frames,
        geometry_only = summary.geometry_only.frames,
        "live run done"
    );
    Ok(summary)
}
