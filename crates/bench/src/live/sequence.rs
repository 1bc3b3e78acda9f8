//! The live map's figures on one synthetic sequence and one perceiver, measured
//! against the sequence's exact truth (`semcell_synth::Sequence`): the steady tools'
//! instances (one each, no id switch, centroid error), the removed tool (absent after
//! how many frames of its place in view, its leaves free 10 frames later), the moved
//! tool (reported, its new place), the added tool (confirmed after how many frames),
//! the occluded tool (kept) and the person (no instance, no occupied leaf).

use std::collections::BTreeMap;

use semcell_core::glam::DVec3;
use semcell_core::Aabb;
use semcell_live::{FrameCost, InstanceState, LiveConfig, LiveError, LiveMap};
use semcell_recon::Perceiver;
use semcell_synth::{EventKind, Sequence};
use serde::Serialize;

mod bounds;
pub use bounds::{assert_figures, failures};

/// The map's leaf size in these runs, metres.
pub const RES: f64 = 0.02;

/// The live instance of `class` nearest to `p` within `reach` metres.
fn nearest(map: &LiveMap, class: &str, p: DVec3, reach: f64) -> Option<u32> {
    map.instances()
        .iter()
        .filter(|i| i.class == class && i.state.is_live())
        .map(|i| (i.id, (i.centroid_world - p).length()))
        .filter(|&(_, d)| d <= reach)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(id, _)| id)
}

/// A steady tool's centroid error at the end of a run.
#[derive(Debug, Default, Clone, Serialize)]
pub struct CentroidError {
    /// The tool's class.
    pub class: String,
    /// Distance of its instance's centroid from its true (volume) centroid, metres.
    pub error_m: f64,
    /// Instance centroid minus true centroid, world frame, metres.
    pub offset_world: [f64; 3],
    /// The tool's true AABB centre minus its true centroid (how far a thin part pulls
    /// the box from the mass), world frame, metres.
    pub aabb_centre_offset_world: [f64; 3],
}

/// What the perceiver saw of one steady tool over a whole-frame run: how often it was
/// in view and how often a perceived object's box covered it (IoU >= 0.5), with its
/// class or another.
#[derive(Debug, Default, Clone, Serialize)]
pub struct ToolSeen {
    /// The tool's class.
    pub class: String,
    /// Frames showing at least [`MIN_VISIBLE_PX`] of its pixels.
    pub visible: usize,
    /// Of those, frames with an object of its class over it.
    pub detected: usize,
    /// Of those, frames with only objects of other classes over it.
    pub other_class: usize,
    /// The mean score of the objects of its class over it.
    pub mean_score: f64,
}

/// Pixels a tool must show for [`ToolSeen::visible`].
pub const MIN_VISIBLE_PX: usize = 100;

/// The figures of one run (see the "done when").
#[derive(Debug, Default, Clone, Serialize)]
pub struct Figures {
    /// Tools present in every frame.
    pub steady_total: usize,
    /// Of those, seen and made an instance near their truth.
    pub steady_tools: usize,
    /// Of those, the ones with exactly one live instance of their class near them at
    /// the end.
    pub steady_one_instance: usize,
    /// Changes of the instance nearest a steady tool's truth over the run.
    pub id_switches: usize,
    /// Per steady tool: its class and `(frame, instance id)` each time the live instance
    /// nearest its truth changed (the id switches, frame by frame).
    pub steady_id_history: Vec<(String, Vec<(usize, u32)>)>,
    /// The largest distance between a steady tool's instance centroid and its truth.
    pub worst_centroid_error_m: f64,
    /// Per steady tool with one instance: its centroid error.
    pub centroid_errors: Vec<CentroidError>,
    /// Each steady tool's class and whether a live instance of it was found near its
    /// truth.
    pub steady_found: Vec<(String, bool)>,
    /// Objects perceived per class over the run (whole-frame runs only): what the
    /// perceiver sees of the cell.
    pub detections: BTreeMap<String, usize>,
    /// Per steady tool, what the perceiver saw of it (whole-frame runs only).
    pub steady_seen: Vec<ToolSeen>,
    /// The sequence's scripted events (classes, frames, places).
    pub events: Vec<semcell_synth::ScriptedEvent>,
    /// The instance taken for the removed, moved and occluded tools (the live one
    /// nearest each the frame before its event), by event name.
    pub event_instances: Vec<(String, Option<u32>)>,
    /// Frames from the removed tool's place coming into view to its instance absent.
    pub removed_absent_after: Option<usize>,
    /// Leaves labelled as the removed tool before its removal.
    pub removed_leaves: usize,
    /// Of those, free or no longer of its class 10 frames after its place is in view.
    pub removed_gone_fraction: f64,
    /// Of those, the ones more than half a leaf above its support.
    pub removed_leaves_above: usize,
    /// Of those, free 10 frames after its place is in view.
    pub removed_free_fraction: Option<f64>,
    /// The moved tool's instance ends in state `moved`.
    pub moved_reported: bool,
    /// Its centroid's distance from the tool's new place.
    pub moved_error_m: f64,
    /// Moves reported of any other instance, `(frame, instance id)`: none moved.
    pub false_moves: Vec<(usize, u32)>,
    /// Frames from the added tool's place coming into view to a live instance there.
    pub added_confirmed_after: Option<usize>,
    /// The occluded tool's instance is live at the end.
    pub occluded_kept: bool,
    /// Frames the box covers it.
    pub occluded_frames: usize,
    /// Instances of class person, and live instances where the person walked.
    pub person_instances: usize,
    /// Occupied leaves inside the person's box, summed over the frames it walks.
    pub person_leaves: usize,
}

/// Runs a live map of `config` over `seq` with `perceiver` on every whole frame and
/// measures the figures; an error when `config` is not valid.
pub fn run_sequence(
    seq: &Sequence,
    perceiver: &dyn Perceiver,
    config: &LiveConfig,
) -> Result<Figures, LiveError> {
    Ok(run_with(seq, perceiver, config, false)?.0)
}

/// [`run_sequence`] with gated perception ([`LiveMap::step`]): also each frame's cost.
pub fn run_sequence_gated(
    seq: &Sequence,
    perceiver: &dyn Perceiver,
    config: &LiveConfig,
) -> Result<(Figures, Vec<FrameCost>), LiveError> {
    run_with(seq, perceiver, config, true)
}

fn run_with(
    seq: &Sequence,
    perceiver: &dyn Perceiver,
    config: &LiveConfig,
    gated: bool,
) -> Result<(Figures, Vec<FrameCost>), LiveError> {
    let seed = seq.config.cell.seed;
    let mut costs = Vec::new();
    let labels = perceiver.labels();
    let mut map = LiveMap::new(config.clone())?;
    let n = seq.cell.frames.len();
    let ev = |k| seq.event(k).unwrap().clone();
    let (removed, moved, added, hidden, person) = (
        ev(EventKind::Removed),
        ev(EventKind::Moved),
        ev(EventKind::Added),
        ev(EventKind::Occluded),
        ev(EventKind::Person),
    );
    let mut fig = Figures::default();
    let steady = seq.steady_tools();
    let mut steady_ids: Vec<Vec<u32>> = vec![Vec::new(); steady.len()];
    let mut steady_history: Vec<Vec<(usize, u32)>> = vec![Vec::new(); steady.len()];
    let mut removed_id = None;
    let mut removed_cells: Vec<(DVec3, bool)> = Vec::new();
    let removed_view =
        (removed.frame..n).find(|&f| seq.place_in_view(&removed.from_world.unwrap(), f));
    let added_view = (added.frame..n).find(|&f| seq.place_in_view(&added.to_world.unwrap(), f));
    let mut moved_id = None;
    let mut hidden_id = None;
    let mut seen: Vec<ToolSeen> = steady
        .iter()
        .map(|&id| ToolSeen {
            class: seq.truth[0]
                .get(id)
                .map(|t| t.class.clone())
                .unwrap_or_default(),
            ..ToolSeen::default()
        })
        .collect();
    let mut moves: Vec<(usize, u32)> = Vec::new();
    for (f, sf) in seq.cell.frames.iter().enumerate() {
        let report = if gated {
            let (report, cost) = map.step(&sf.frame, perceiver, &labels, &[]).unwrap();
            costs.push(cost);
            report
        } else {
            let objects = perceiver
                .perceive(&sf.frame, &labels, None)
                .unwrap()
                .objects;
            for o in &objects {
                *fig.detections.entry(o.detection.label.clone()).or_insert(0) += 1;
            }
            for (k, &id) in steady.iter().enumerate() {
                let Some(v) = sf.visible(id).filter(|v| v.pixels >= MIN_VISIBLE_PX) else {
                    continue;
                };
                let over: Vec<_> = objects
                    .iter()
                    .filter(|o| o.detection.bbox.iou(&v.bbox) >= 0.5)
                    .collect();
                let t = &mut seen[k];
                t.visible += 1;
                let best = over
                    .iter()
                    .filter(|o| o.detection.label == t.class)
                    .map(|o| f64::from(o.detection.score))
                    .reduce(f64::max);
                match best {
                    Some(score) => {
                        t.detected += 1;
                        t.mean_score += score;
                    }
                    None if !over.is_empty() => t.other_class += 1,
                    None => {}
                }
            }
            map.process(&sf.frame, &objects).unwrap()
        };
        moves.extend(report.moved.iter().map(|&id| (f, id)));
        let truth = &seq.truth[f];
        for (k, &id) in steady.iter().enumerate() {
            let t = truth.get(id).unwrap();
            if let Some(i) = nearest(&map, &t.class, t.centroid_world, 0.15) {
                if steady_ids[k].last() != Some(&i) {
                    steady_ids[k].push(i);
                    steady_history[k].push((f, i));
                }
            }
        }
        if f + 1 == removed.frame {
            let t = truth.get(removed.id).unwrap();
            removed_id = nearest(&map, &t.class, t.centroid_world, 0.15);
            // Its leaves: occupied with its class, inside its box, their centre more
            // than half a leaf above the support (the leaf straddling the support
            // stays occupied by it).
            let params = *map.tree().params();
            let b = t.aabb_world;
            let class = map.classes().id(&t.class);
            let g = Aabb::new(
                b.min - DVec3::splat(0.25 * RES),
                b.max + DVec3::splat(0.25 * RES),
            );
            removed_cells = map
                .tree()
                .leaves_in_box(&g)
                .filter(|l| params.is_occupied(l.payload.log_odds) && g.contains(l.center))
                .filter(|l| class.is_some() && l.payload.label() == class)
                .map(|l| (l.center, l.center.z > b.min.z + 0.5 * RES))
                .collect();
        }
        if f + 1 == moved.frame {
            let t = truth.get(moved.id).unwrap();
            moved_id = nearest(&map, &t.class, t.centroid_world, 0.15);
        }
        if f + 1 == hidden.frame {
            let t = truth.get(hidden.id).unwrap();
            hidden_id = nearest(&map, &t.class, t.centroid_world, 0.15);
        }
        if let (Some(id), Some(v), None) = (removed_id, removed_view, fig.removed_absent_after) {
            if f >= v
                && map
                    .instance(id)
                    .is_some_and(|i| i.state == InstanceState::Absent)
            {
                fig.removed_absent_after = Some(f - v);
            }
        }
        if let Some(v) = removed_view {
            if f == v + 10 {
                let params = *map.tree().params();
                let class = map.classes().id(&removed.class);
                let state = |c: DVec3| {
                    map.tree()
                        .search(c)
                        .map(|(p, _)| (params.is_occupied(p.log_odds), p.label()))
                };
                let gone = removed_cells
                    .iter()
                    .filter(|(c, _)| state(*c).is_none_or(|(occ, l)| !occ || l != class))
                    .count();
                let above: Vec<DVec3> = removed_cells.iter().filter(|c| c.1).map(|c| c.0).collect();
                let free = above
                    .iter()
                    .filter(|c| state(**c).is_none_or(|(occ, _)| !occ))
                    .count();
                fig.removed_leaves = removed_cells.len();
                fig.removed_gone_fraction = gone as f64 / removed_cells.len().max(1) as f64;
                fig.removed_leaves_above = above.len();
                fig.removed_free_fraction =
                    (!above.is_empty()).then(|| free as f64 / above.len() as f64);
            }
        }
        if let (Some(v), None) = (added_view, fig.added_confirmed_after) {
            let to = added.to_centroid_world.unwrap();
            if f >= v && nearest(&map, &added.class, to, 0.15).is_some() {
                fig.added_confirmed_after = Some(f - v);
            }
        }
        if (person.frame..person.until.unwrap()).contains(&f) {
            // No occupied leaf where the person stands, other objects aside.
            let params = *map.tree().params();
            let p = truth.get(person.id).unwrap().aabb_world;
            fig.person_leaves += map
                .tree()
                .leaves_in_box(&p)
                .filter(|l| params.is_occupied(l.payload.log_odds) && l.center.z > 0.05)
                .filter(|l| {
                    !truth.present.iter().any(|o| {
                        o.id != person.id
                            && Aabb::new(
                                o.aabb_world.min - DVec3::splat(RES),
                                o.aabb_world.max + DVec3::splat(RES),
                            )
                            .contains(l.center)
                    })
                })
                .count();
        }
        if f == person.until.unwrap() - 1 {
            fig.person_instances = map
                .instances()
                .iter()
                .filter(|i| i.class == "person")
                .count();
        }
    }
    for (k, ids) in steady_ids.iter().enumerate() {
        let t = seq.truth[n - 1].get(steady[k]).unwrap();
        fig.steady_found.push((t.class.clone(), !ids.is_empty()));
        fig.steady_id_history
            .push((t.class.clone(), steady_history[k].clone()));
        if ids.is_empty() {
            continue; // never confirmed near its truth: counted below as a miss
        }
        fig.steady_tools += 1;
        fig.id_switches += ids.len() - 1;
        let live_of_class: Vec<_> = map
            .instances()
            .iter()
            .filter(|i| i.class == t.class && i.state.is_live())
            .filter(|i| (i.centroid_world - t.centroid_world).length() < 0.3)
            .collect();
        if live_of_class.len() == 1 {
            fig.steady_one_instance += 1;
            let offset = live_of_class[0].centroid_world - t.centroid_world;
            let e = offset.length();
            fig.worst_centroid_error_m = fig.worst_centroid_error_m.max(e);
            fig.centroid_errors.push(CentroidError {
                class: t.class.clone(),
                error_m: e,
                offset_world: offset.to_array(),
                aabb_centre_offset_world: (t.aabb_world.center() - t.centroid_world).to_array(),
            });
        }
    }
    // The moved tool's instance may be gone (merged into another, dropped): not
    // reported moved.
    if let Some(i) = moved_id.and_then(|id| map.instance(id)) {
        fig.moved_reported = i.state == InstanceState::Moved;
        fig.moved_error_m = (i.centroid_world - moved.to_centroid_world.unwrap()).length();
    }
    fig.false_moves = moves
        .into_iter()
        .filter(|&(_, id)| Some(id) != moved_id)
        .collect();
    fig.events = seq.events.clone();
    fig.event_instances = vec![
        ("removed".into(), removed_id),
        ("moved".into(), moved_id),
        ("occluded".into(), hidden_id),
    ];
    fig.occluded_kept =
        hidden_id.is_some_and(|id| map.instance(id).is_some_and(|i| i.state.is_live()));
    fig.occluded_frames = hidden.until.unwrap() - hidden.frame;
    fig.steady_total = steady.len();
    for t in &mut seen {
        t.mean_score /= t.detected.max(1) as f64;
    }
    if !gated {
        fig.steady_seen = seen;
    }
    // No live instance where the person walked.
    fig.person_instances += map
        .instances()
        .iter()
        .filter(|i| i.state.is_live())
        .filter(|i| {
            (person.frame..person.until.unwrap()).any(|f| {
                seq.truth[f]
                    .get(person.id)
                    .is_some_and(|p| p.aabb_world.contains(i.centroid_world))
            })
        })
        .count();
    tracing::info!(seed, gated, ?fig, "live sequence figures");
    Ok((fig, costs))
}
