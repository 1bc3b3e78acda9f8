//! The live map's stability on a real posed sequence (the "real sequences"
//! figures): the number of live instances per frame and its range after the first
//! 20 % of the frames, the share of labelled leaves whose label changes from one
//! frame to the next, and the RMS jitter of the centroid of each instance observed in
//! `min_jitter_frames` frames or more (the map's instance centroid, over its fused
//! leaves, [`semcell_live::Instance::centroid_world`]).
//!
//! # Units
//! Metres; shares in `[0, 1]`.

use std::collections::{BTreeMap, HashMap};

use semcell_core::glam::DVec3;
use semcell_core::{RgbdFrame, SegmentedObject};
use semcell_live::{LiveConfig, LiveError, LiveMap};
use serde::Serialize;

/// One instance's centroid jitter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Jitter {
    /// Instance id.
    pub id: u32,
    /// Its class at the end.
    pub class: String,
    /// Frames that observed it while live.
    pub frames: usize,
    /// RMS distance of its centroid from the mean centroid over those frames, metres.
    pub rms_m: f64,
    /// `(frame, centroid)` of each of those frames (world frame, metres): where it
    /// jumped.
    pub centroids: Vec<(usize, [f64; 3])>,
}

/// One instance's life in a run: when it was first observed, the frames it was live.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lifetime {
    /// Instance id.
    pub id: u32,
    /// Its class at the end (or when it left the map).
    pub class: String,
    /// Frame of its first observation.
    pub first_seen: usize,
    /// First and last frame it was live (confirmed or moved).
    pub live: (usize, usize),
    /// Its observations by the end (or when it left the map).
    pub observations: u32,
    /// The first frame whose view holds its last centroid (inside the image, not
    /// hidden: the measured depth there at most [`IN_VIEW_TOLERANCE_M`] in front of
    /// the centroid's depth): when it could first have been seen.
    pub in_view_from: Option<usize>,
    /// Its centroid when last live, the map's world frame
    /// ([`LiveMap::world_from_poses`]), metres.
    pub centroid_world: [f64; 3],
}

/// How far in front of a centroid the measured surface may lie with the centroid still
/// in view ([`Lifetime::in_view_from`]), metres: about half an object's depth.
pub const IN_VIEW_TOLERANCE_M: f64 = 0.1;

/// True when `p` (the frame of `frame`'s pose) projects into `frame` and is not
/// hidden there.
fn in_view(frame: &RgbdFrame, p: DVec3) -> bool {
    let Some(pose) = frame.world_from_camera else {
        return false;
    };
    let c = pose.inverse() * p;
    let Some((u, v)) = frame.intrinsics.project(c) else {
        return false;
    };
    let (w, h) = frame.depth.size();
    if u < 0.0 || v < 0.0 || u >= f64::from(w) || v >= f64::from(h) {
        return false;
    }
    frame
        .depth_m(u as u32, v as u32)
        .is_some_and(|d| f64::from(d) >= c.z - IN_VIEW_TOLERANCE_M)
}

/// The stability figures of one run over a sequence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stability {
    /// Frames fused.
    pub frames: usize,
    /// Live instances (confirmed or moved) after each frame.
    pub live_counts: Vec<usize>,
    /// The first frame of the stable stretch (the first 20 % of frames skipped).
    pub stable_from: usize,
    /// Fewest and most live instances from `stable_from` on.
    pub count_range: (usize, usize),
    /// Per frame pair: of the occupied labelled leaves in both, the share whose label
    /// changed.
    pub label_change: Vec<f64>,
    /// Mean of `label_change`.
    pub label_change_mean: f64,
    /// Largest of `label_change`.
    pub label_change_max: f64,
    /// Per frame pair: of the leaves occupied in both and labelled in either, the
    /// share whose label changed, unlabelled counted as a label of its own (a leaf
    /// losing or gaining its class changes; `label_change` counts neither).
    pub either_change: Vec<f64>,
    /// Mean of `either_change`.
    pub either_change_mean: f64,
    /// Largest of `either_change`.
    pub either_change_max: f64,
    /// Instances observed in `min_jitter_frames` frames or more, by id.
    pub jitter: Vec<Jitter>,
    /// The largest of their RMS jitters in leaves (`None` without such instances).
    pub worst_jitter_voxels: Option<f64>,
    /// Every instance that was ever live, by id: what made the live count change.
    pub lifetimes: Vec<Lifetime>,
}

/// Fuses `frames` (each with its perceived objects, whole-frame perception) into a new
/// live map and measures [`Stability`]; instances need `min_jitter_frames`
/// observations for a jitter figure.
pub fn stability(
    frames: &[(RgbdFrame, Vec<SegmentedObject>)],
    config: &LiveConfig,
    min_jitter_frames: usize,
) -> Result<Stability, LiveError> {
    let mut map = LiveMap::new(config.clone())?;
    let mut live_counts = Vec::new();
    let mut label_change = Vec::new();
    let mut previous: HashMap<(u64, u8), u16> = HashMap::new();
    let mut either_change = Vec::new();
    let mut previous_labels: HashMap<(u64, u8), Option<u16>> = HashMap::new();
    let mut centroids: BTreeMap<u32, Vec<(usize, DVec3)>> = BTreeMap::new();
    let mut lifetimes: BTreeMap<u32, Lifetime> = BTreeMap::new();
    for (i, (frame, objects)) in frames.iter().enumerate() {
        map.process(frame, objects)?;
        for t in map.instances().iter().filter(|t| t.state.is_live()) {
            let l = lifetimes.entry(t.id).or_insert_with(|| Lifetime {
                id: t.id,
                class: String::new(),
                first_seen: t.first_seen_frame,
                live: (i, i),
                observations: 0,
                in_view_from: None,
                centroid_world: [0.0; 3],
            });
            l.centroid_world = t.centroid_world.to_array();
            l.class.clone_from(&t.class);
            l.observations = t.observations;
            l.live.1 = i;
        }
        live_counts.push(map.instances().iter().filter(|t| t.state.is_live()).count());
        let params = *map.tree().params();
        let now: HashMap<(u64, u8), u16> = map
            .tree()
            .leaves()
            .filter(|l| params.is_occupied(l.payload.log_odds))
            .filter_map(|l| Some(((l.key.morton(), l.depth), l.payload.label()?)))
            .collect();
        let both = now.keys().filter(|k| previous.contains_key(k)).count();
        let changed = now
            .iter()
            .filter(|(k, l)| previous.get(k).is_some_and(|p| p != *l))
            .count();
        if both > 0 {
            label_change.push(changed as f64 / both as f64);
        }
        previous = now;
        let labels: HashMap<(u64, u8), Option<u16>> = map
            .tree()
            .leaves()
            .filter(|l| params.is_occupied(l.payload.log_odds))
            .map(|l| ((l.key.morton(), l.depth), l.payload.label()))
            .collect();
        let (mut seen, mut flipped) = (0usize, 0usize);
        for (k, l) in &labels {
            if let Some(p) = previous_labels
                .get(k)
                .filter(|p| p.is_some() || l.is_some())
            {
                seen += 1;
                flipped += usize::from(p != l);
            }
        }
        if seen > 0 {
            either_change.push(flipped as f64 / seen as f64);
        }
        previous_labels = labels;
        for t in map.instances().iter().filter(|t| t.state.is_live()) {
            if t.last_seen_frame == i {
                centroids
                    .entry(t.id)
                    .or_default()
                    .push((i, t.centroid_world));
            }
        }
    }
    let poses_from_world = map.world_from_poses().inverse();
    let stable_from = frames.len() / 5;
    let after = live_counts.get(stable_from..).unwrap_or(&[]);
    let count_range = (
        after.iter().copied().min().unwrap_or(0),
        after.iter().copied().max().unwrap_or(0),
    );
    let jitter: Vec<Jitter> = centroids
        .iter()
        .filter(|(_, cs)| cs.len() >= min_jitter_frames.max(1))
        .map(|(&id, cs)| {
            let mean = cs.iter().map(|c| c.1).sum::<DVec3>() / cs.len() as f64;
            let ms = cs
                .iter()
                .map(|c| (c.1 - mean).length_squared())
                .sum::<f64>()
                / cs.len() as f64;
            Jitter {
                id,
                class: map
                    .instance(id)
                    .map(|t| t.class.clone())
                    .unwrap_or_default(),
                frames: cs.len(),
                rms_m: ms.sqrt(),
                centroids: cs.iter().map(|&(i, c)| (i, c.to_array())).collect(),
            }
        })
        .collect();
    let worst_jitter_voxels = jitter
        .iter()
        .map(|j| j.rms_m / config.resolution_m)
        .reduce(f64::max);
    let n = label_change.len().max(1) as f64;
    let n_observed = either_change.len().max(1) as f64;
    Ok(Stability {
        frames: frames.len(),
        stable_from,
        count_range,
        label_change_mean: label_change.iter().sum::<f64>() / n,
        label_change_max: label_change.iter().copied().fold(0.0, f64::max),
        label_change,
        either_change_mean: either_change.iter().sum::<f64>() / n_observed,
        either_change_max: either_change.iter().copied().fold(0.0, f64::max),
        either_change,
        live_counts,
        jitter,
        worst_jitter_voxels,
        lifetimes: lifetimes
            .into_values()
            .map(|mut l| {
                let c = poses_from_world * DVec3::from_array(l.centroid_world);
                l.in_view_from = frames.iter().position(|(f, _)| in_view(f, c));
                l
            })
            .collect(),
    })
}
