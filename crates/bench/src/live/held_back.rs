//! Held-back frames: does the map predict a view's labels as well as the previous
//! view does? Every `every`-th frame (from frame `every` on) is kept out of the fusion;
//! at it, the map built from the frames before it is rendered into its pose
//! ([`semcell_map::fusion::render_expected`]: each occupied leaf's winning class,
//! nearest leaf first) and compared with the frame's own perception; the baseline is
//! the previous frame's perception warped into it by its depth and the relative pose.
//!
//! Both labelings are compared on the render's sample grid (pixel `(i s, j s)` for
//! cell `(i, j)`, stride `s`), at the cells where the held-back frame measures depth
//! within the fusion's range. The frame's own labels and the previous frame's are the
//! live map's fused labels ([`semcell_live::fused_labels`]: masks cut to their depth
//! band, labels scored under the fusion's `min_score` unlabelled, people unlabelled).
//!
//! - Warp (Eq. H.1): a pixel `(x, y)` of the previous frame with depth `z` goes to
//!   `p = camera_from_world_i * world_from_camera_{i-1} * K^-1 (x, y, z)`, projected
//!   by `K` to `(u, v)` and the grid cell `(round(u / s), round(v / s))`; the nearest
//!   `p.z` per cell wins (every pixel with depth takes part, unlabelled ones too, so
//!   that what is in front hides what is behind).
//! - Map by ray casting (Eq. H.3): the ray of the cell's pixel, `pose * K^-1 (x, y, z)`
//!   for `z` in steps of half a leaf from half a leaf to the fusion's range, stops at
//!   the first occupied leaf and takes its winning class (none when unlabelled): the
//!   map's own first surface, where the splatted render
//!   ([`semcell_map::fusion::render_expected`], each leaf a square of its projected
//!   size at its centre's depth) lets a leaf near the camera cover its neighbours'
//!   pixels on grazing surfaces. Both are reported.
//! - Map at the measured surface (Eq. H.4): the cell's measured point, `pose * K^-1
//!   (x, y, z)` with the held-back frame's own depth `z`, takes the winning class of
//!   the leaf holding it when that leaf is occupied, else of the occupied neighbour
//!   (26-neighbourhood) whose centre lies nearest the point, else none. It asks only
//!   whether the map's labels are right where the frame sees a surface (as the live
//!   map labels a frame it does not perceive, whose depth it has); Eq. H.3 also asks
//!   whether the map's first surface is the frame's, which 2 cm leaves of surfaces
//!   0.2-0.4 m from the camera (a leaf 30-60 pixels wide) often are not.
//! - Agreement (Eq. H.2): with `o` the frame's own label and `q` the prediction at a
//!   cell, `A = |{o = q != none}| / |{o != none or q != none}|` (an IoU of the labelled
//!   cells: a wrong label, a missing one and a spurious one all count against it);
//!   `recall = |{o = q != none}| / |{o != none}|`.

mod predict;
pub mod split;

use semcell_core::{ClassTable, Image, LabelImage, RgbdFrame, SegmentedObject, LABEL_NONE};
use semcell_live::{fused_labels, LiveConfig, LiveError, LiveMap};
use semcell_map::fusion::render_expected;
use serde::Serialize;

use predict::{at_surface, ray_cast, warp};
use split::HeldBackSplit;

/// One held-back frame's figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeldBackFrame {
    /// Frame index.
    pub frame: usize,
    /// Grid cells compared (measured depth in range).
    pub cells: usize,
    /// Cells the frame's own perception labels.
    pub own_labelled: usize,
    /// Eq. H.2 for the map rendered into the frame.
    pub map_agreement: f64,
    /// Eq. H.2 for the previous frame's perception warped into it.
    pub warp_agreement: f64,
    /// Recall of the map's labels.
    pub map_recall: f64,
    /// Eq. H.2 for the map ray cast into the frame (Eq. H.3).
    pub cast_agreement: f64,
    /// Recall of the ray-cast map's labels.
    pub cast_recall: f64,
    /// Recall of the warped labels.
    pub warp_recall: f64,
    /// Eq. H.2 for the map's labels at the frame's measured surface (Eq. H.4).
    pub surface_agreement: f64,
    /// Recall of the map's labels at the measured surface.
    pub surface_recall: f64,
    /// The ray-cast map's disagreements with the frame, by kind ([`split`]).
    pub split: HeldBackSplit,
    /// The compared grids (row-major, [`HeldBack::stride`] pixels apart, `LABEL_NONE`
    /// outside the compared cells): the frame's own labels, the splatted map's and
    /// the warped previous frame's.
    #[serde(skip)]
    pub grids: Grids,
}

/// The label grids of one held-back frame ([`HeldBackFrame::grids`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Grids {
    /// Grid columns.
    pub width: u32,
    /// The frame's own labels.
    pub own: Vec<u16>,
    /// The map rendered into the frame.
    pub map: Vec<u16>,
    /// The previous frame warped into it.
    pub warp: Vec<u16>,
    /// The ray cast's first occupied leaf's depth minus the measured depth, metres
    /// (NaN where nothing was cast).
    pub cast_offset_m: Vec<f64>,
}

/// The held-back figures of one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeldBack {
    /// Every `every`-th frame was held back.
    pub every: usize,
    /// The render grid's stride, pixels.
    pub stride: u32,
    /// Per held-back frame.
    pub frames: Vec<HeldBackFrame>,
    /// Means over the held-back frames.
    pub map_agreement: f64,
    /// Mean warp agreement.
    pub warp_agreement: f64,
    /// Mean map recall.
    pub map_recall: f64,
    /// Mean agreement of the ray-cast map (Eq. H.3).
    pub cast_agreement: f64,
    /// Mean recall of the ray-cast map.
    pub cast_recall: f64,
    /// Mean warp recall.
    pub warp_recall: f64,
    /// Mean agreement of the map at the measured surface (Eq. H.4).
    pub surface_agreement: f64,
    /// Mean recall of the map at the measured surface.
    pub surface_recall: f64,
}

/// Labels at or above the fusion's `min_score`, people and unscored pixels unlabelled.
fn usable(labels: &LabelImage, scores: &Image<f32>, min_score: f32, people: &[u16]) -> Vec<u16> {
    labels
        .pixels()
        .iter()
        .zip(scores.pixels())
        .map(|(&l, &s)| {
            if l == LABEL_NONE || s < min_score || people.contains(&l) {
                LABEL_NONE
            } else {
                l
            }
        })
        .collect()
}

/// `labels` with the classes of `people` unlabelled (a prediction of people is none).
fn without_people(labels: impl IntoIterator<Item = u16>, people: &[u16]) -> Vec<u16> {
    labels
        .into_iter()
        .map(|l| if people.contains(&l) { LABEL_NONE } else { l })
        .collect()
}

/// Eq. H.2 over `cells`: `(agreement, recall)`.
fn agreement(own: &[u16], predicted: &[u16], cells: &[usize]) -> (f64, f64) {
    let (mut both, mut either, mut labelled) = (0usize, 0usize, 0usize);
    for &c in cells {
        let (o, q) = (own[c], predicted[c]);
        both += usize::from(o != LABEL_NONE && o == q);
        either += usize::from(o != LABEL_NONE || q != LABEL_NONE);
        labelled += usize::from(o != LABEL_NONE);
    }
    let ratio = |a: usize, b: usize| if b == 0 { 1.0 } else { a as f64 / b as f64 };
    (ratio(both, either), ratio(both, labelled))
}

/// Fuses `frames` (with their perceived objects) into a new live map, every `every`-th
/// one from frame `every` on held back and measured (module docs).
pub fn held_back(
    frames: &[(RgbdFrame, Vec<SegmentedObject>)],
    config: &LiveConfig,
    every: usize,
    stride: u32,
) -> Result<HeldBack, LiveError> {
    let every = every.max(2);
    let stride = stride.max(1);
    let mut map = LiveMap::new(config.clone())?;
    let mut out = Vec::new();
    let max_depth = config.fusion.cloud.max_depth_m;
    for (i, (frame, objects)) in frames.iter().enumerate() {
        if i < every || i % every != 0 {
            map.process(frame, objects)?;
            continue;
        }
        let Some(pose) = frame.world_from_camera else {
            continue;
        };
        let pose = map.world_from_poses() * pose;
        let mut classes: ClassTable = map.classes().clone();
        let people: Vec<u16> = config
            .person_classes
            .iter()
            .map(|c| classes.intern(c))
            .collect();
        let min_score = config.fusion.min_score;
        let (l, s) = fused_labels(frame, objects, &mut classes, config);
        let own_full = usable(&l, &s, min_score, &people);
        let (prev, prev_objects) = &frames[i - 1];
        let (pl, ps) = fused_labels(prev, prev_objects, &mut classes, config);
        let warped = warp(prev, &usable(&pl, &ps, min_score, &people), frame, stride);
        let view = render_expected(map.tree(), &frame.intrinsics, &pose, stride, max_depth);
        let (w, _) = frame.depth.size();
        let mut own = vec![LABEL_NONE; view.labels.len()];
        let mut cells = Vec::new();
        for j in 0..view.height {
            for gi in 0..view.width {
                let (x, y) = (gi * stride, j * stride);
                let c = (j * view.width + gi) as usize;
                if frame
                    .depth_m(x, y)
                    .is_some_and(|z| f64::from(z) < max_depth)
                {
                    cells.push(c);
                    own[c] = own_full[(y * w + x) as usize];
                }
            }
        }
        let map_labels = without_people(view.labels.iter().copied(), &people);
        let (map_agreement, map_recall) = agreement(&own, &map_labels, &cells);
        let leaves = ray_cast(
            map.tree(),
            frame,
            &pose,
            &cells,
            view.width,
            stride,
            max_depth,
        );
        let cast = without_people(
            leaves.iter().map(|leaf| {
                leaf.and_then(|leaf| leaf.payload.label())
                    .unwrap_or(LABEL_NONE)
            }),
            &people,
        );
        let (cast_agreement, cast_recall) = agreement(&own, &cast, &cells);
        let (warp_agreement, warp_recall) = agreement(&own, &warped, &cells);
        let surface = without_people(
            at_surface(map.tree(), frame, &pose, &cells, view.width, stride),
            &people,
        );
        let (surface_agreement, surface_recall) = agreement(&own, &surface, &cells);
        let mut split = HeldBackSplit::default();
        for &c in &cells {
            split.add(
                own[c],
                cast[c],
                warped[c],
                leaves[c],
                config.resolution_m,
                &classes,
            );
        }
        let mut grids = Grids {
            width: view.width,
            own: own.clone(),
            map: vec![LABEL_NONE; own.len()],
            warp: vec![LABEL_NONE; own.len()],
            cast_offset_m: leaves
                .iter()
                .map(|l| l.map_or(f64::NAN, |l| l.depth_offset_m))
                .collect(),
        };
        for &c in &cells {
            grids.map[c] = map_labels[c];
            grids.warp[c] = warped[c];
        }
        out.push(HeldBackFrame {
            frame: i,
            cells: cells.len(),
            own_labelled: cells.iter().filter(|&&c| own[c] != LABEL_NONE).count(),
            map_agreement,
            warp_agreement,
            map_recall,
            warp_recall,
            cast_agreement,
            cast_recall,
            surface_agreement,
            surface_recall,
            split,
            grids,
        });
    }
    let n = out.len().max(1) as f64;
    let mean = |f: fn(&HeldBackFrame) -> f64| out.iter().map(f).sum::<f64>() / n;
    Ok(HeldBack {
        every,
        stride,
        map_agreement: mean(|f| f.map_agreement),
        warp_agreement: mean(|f| f.warp_agreement),
        map_recall: mean(|f| f.map_recall),
        cast_agreement: mean(|f| f.cast_agreement),
        cast_recall: mean(|f| f.cast_recall),
        warp_recall: mean(|f| f.warp_recall),
        surface_agreement: mean(|f| f.surface_agreement),
        surface_recall: mean(|f| f.surface_recall),
        frames: out,
    })
}

#[cfg(test)]
mod tests;
