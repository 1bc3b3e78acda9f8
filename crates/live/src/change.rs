//! The live map's instance life cycle: change tests against the measured depth,
//! confirmation, moves (an absence paired with a new instance of the same class and
//! size) and duplicate merging.

use semcell_core::LabelImage;
use semcell_core::RgbdFrame;
use semcell_map::fusion::clear_keys;
use semcell_map::octree::OcTreeKey;

use super::instance::{Instance, InstanceState};
use super::live_map::{FrameReport, LiveMap};
use super::project::depth_votes;

/// Fewest cells that must meet a measurement for a change test to count.
const MIN_TEST_CELLS: usize = 4;

/// Centroids nearer than this are one place (a new instance there is the absent one
/// again); farther, a new one of its class and size is it moved, metres. Larger objects
/// get half their largest side ([`same_place`]).
const SAME_PLACE_M: f64 = 0.1;

/// True when two instances stand at one place: their centroids within [`SAME_PLACE_M`]
/// or within half the larger's largest side, whichever is more. A partial view of a
/// large object (part of it out of the image, or hidden) has its centroid up to half
/// its length from the whole's: synthetic seed 21's keyboard (0.45 m long, taught
/// detector), missed for a few frames and found again from a view that cut it, was a
/// new instance 0.14 m from the absent one, and reported as that one moved.
fn same_place(a: &Instance, b: &Instance) -> bool {
    let reach = SAME_PLACE_M.max(0.5 * a.extent_m.max_element().max(b.extent_m.max_element()));
    (a.centroid_world - b.centroid_world).length() <= reach
}

/// How far apart two sizes of one object may be: a factor of 2 (one view of a tool
/// seen end on against one seen side on, or cut by the image border).
const SIZE_FACTOR: f64 = 2.0;

/// True when two instances describe objects of about one size: the most cells one
/// observation gave each ([`Instance::most_cells_per_view`], one view's share of the
/// surface) within [`SIZE_FACTOR`]. Not their extents: those are taken over the cells
/// of every observation and grow with the sides an object was seen from, so a tool
/// seen all round at its old place and from one side at its new one differs by more
/// than the factor (synthetic seed 9's screwdriver, its largest side 0.224 against
/// 0.109 m: a move not reported), while one view gives about as many cells at either
/// place. A view never sees more of an object than it holds, so a genuinely larger or
/// smaller object still differs in its best view. Instances loaded from a file
/// written before the counts were kept (0) compare by their largest extents.
fn similar_size(a: &Instance, b: &Instance) -> bool {
    let within = |x: f64, y: f64| x > 0.0 && y > 0.0 && x.max(y) <= SIZE_FACTOR * x.min(y);
    let (x, y) = (a.most_cells_per_view, b.most_cells_per_view);
    let similar = if x > 0 && y > 0 {
        within(x as f64, y as f64)
    } else {
        within(a.extent_m.max_element(), b.extent_m.max_element())
    };
    tracing::debug!(
        a = a.id,
        b = b.id,
        cells_per_view = ?(x, y),
        largest_extent_m = ?(a.extent_m.max_element(), b.extent_m.max_element()),
        similar,
        "size test"
    );
    similar
}

impl LiveMap {
    /// Tests the live instances this frame did not observe against its depth; marks
    /// absent (and clears) those found empty for `absent_frames` frames.
    pub(crate) fn change_tests(
        &mut self,
        frame: &RgbdFrame,
        labels: &LabelImage,
        excluded: &[u16],
        seen: &[bool],
        report: &mut FrameReport,
    ) {
        let coder = *self.tree.coder();
        let tol = self.config.surface_tolerance_m;
        let i = self.frames;
        let mut gone = Vec::new();
        for k in 0..self.instances.len() {
            if seen.get(k).copied().unwrap_or(false) || !self.instances[k].state.is_live() {
                continue;
            }
            let class_ids = self.instances[k].class_ids(&self.classes);
            let cells: Vec<OcTreeKey> = self.instances[k]
                .core_leaves
                .iter()
                .map(|&m| OcTreeKey::from_morton(m))
                .collect();
            let votes = depth_votes(frame, labels, &coder, &cells, &class_ids, excluded, tol);
            let inst = &mut self.instances[k];
            if votes.total() > 0 {
                inst.in_view_frame = i;
            }
            match votes.verdict(MIN_TEST_CELLS) {
                Some(true) => inst.absent_votes += 1,
                Some(false) => inst.absent_votes = 0,
                None => {}
            }
            tracing::debug!(frame = i, id = inst.id, class = %inst.class, ?votes, absent_votes = inst.absent_votes, "change test");
            if inst.absent_votes >= self.config.absent_frames {
                inst.state = InstanceState::Absent;
                inst.state_frame = i;
                // Its cells that still hold its class (the ones now showing what was
                // under it keep that).
                let still = inst.core_keys(&self.tree, &inst.class_ids(&self.classes));
                clear_keys(&mut self.tree, &still);
                report.absent.push(inst.id);
                gone.push(inst.id);
            }
        }
        for id in gone {
            self.pair_absence(id, report);
        }
    }

    /// Counts a miss for each tentative instance this frame did not observe although
    /// its cells met the measured depth (a change test with a verdict: in view, not
    /// mostly occluded).
    pub(crate) fn tentative_misses(
        &mut self,
        frame: &RgbdFrame,
        labels: &LabelImage,
        excluded: &[u16],
        seen: &[bool],
    ) {
        let coder = *self.tree.coder();
        let tol = self.config.surface_tolerance_m;
        for k in 0..self.instances.len() {
            if seen.get(k).copied().unwrap_or(false)
                || self.instances[k].state != InstanceState::Tentative
            {
                continue;
            }
            let class_ids = self.instances[k].class_ids(&self.classes);
            let cells: Vec<OcTreeKey> = self.instances[k].leaf_keys().collect();
            let votes = depth_votes(frame, labels, &coder, &cells, &class_ids, excluded, tol);
            if votes.verdict(MIN_TEST_CELLS).is_some() {
                self.instances[k].misses += 1;
            }
        }
    }

    /// Confirms tentative instances that pass Eq. L.3: observed in `confirm_frames`
    /// frames, and in at least `confirm_hit_ratio` of the frames that had them in view
    /// (`h >= N` and `h >= r (h + m)`, `h` observations, `m` misses): an object is
    /// confirmed by a detector that sees it consistently, not by a few flickers over
    /// many views; and the map must hold one of its cells occupied with its class (the
    /// fused evidence agrees, Eq. F.1-F.4). A confirmed one that matches a recent absence becomes that instance,
    /// moved.
    pub(crate) fn confirm(&mut self, i: usize, report: &mut FrameReport) {
        let need = self.config.confirm_frames;
        let ratio = self.config.confirm_hit_ratio;
        let ready: Vec<u32> = self
            .instances
            .iter()
            .filter(|t| t.state == InstanceState::Tentative && t.observations >= need)
            .filter(|t| f64::from(t.observations) >= ratio * f64::from(t.observations + t.misses))
            .filter(|t| {
                !t.core_keys(&self.tree, &t.class_ids(&self.classes))
                    .is_empty()
            })
            .map(|t| t.id)
            .collect();
        for id in ready {
            let window = self.config.moved_window_frames as usize;
            let Some(new) = self.instance(id).cloned() else {
                continue;
            };
            // The absence was false (a detector that missed it for a few frames while
            // the support's mask covered its place): the instance confirmed at an
            // absent one's own place, of a class it was observed as, is that one again.
            let again = self
                .instances
                .iter()
                .filter(|a| a.state == InstanceState::Absent)
                .filter(|a| a.class_histogram.contains_key(&new.class))
                .filter(|a| i - a.state_frame <= window)
                .filter(|a| same_place(a, &new))
                .max_by_key(|a| a.state_frame)
                .map(|a| a.id);
            if let Some(old) = again {
                self.take_over(old, id, false, report);
                continue;
            }
            let old = self
                .instances
                .iter()
                .filter(|a| a.state == InstanceState::Absent && a.class == new.class)
                .filter(|a| i - a.state_frame <= window && similar_size(a, &new))
                .filter(|a| !same_place(a, &new))
                .max_by_key(|a| a.state_frame)
                .map(|a| a.id);
            match old {
                Some(old) => self.take_over(old, id, true, report),
                None => {
                    if let Some(t) = self.instances.iter_mut().find(|t| t.id == id) {
                        t.state = InstanceState::Confirmed;
                        t.state_frame = i;
                        report.confirmed.push(id);
                    }
                }
            }
        }
    }

    /// After `absent_id` went absent: a live instance of its class and size first seen
    /// after it was last seen (within the window) is it, moved.
    fn pair_absence(&mut self, absent_id: u32, report: &mut FrameReport) {
        let Some(old) = self.instance(absent_id).cloned() else {
            return;
        };
        let window = self.config.moved_window_frames as usize;
        let new = self
            .instances
            .iter()
            .filter(|n| {
                n.id != old.id && n.state == InstanceState::Confirmed && n.class == old.class
            })
            .filter(|n| n.first_seen_frame > old.last_seen_frame)
            .filter(|n| self.frames - n.first_seen_frame <= window && similar_size(&old, n))
            .filter(|n| !same_place(&old, n))
            .min_by_key(|n| n.first_seen_frame)
            .map(|n| n.id);
        if let Some(new) = new {
            self.take_over(absent_id, new, true, report);
        }
    }

    /// Instance `old` takes over `new` (its place now): reported moved when `moved`,
    /// else back in the live map in the state it had before its absence (confirmed, or
    /// moved if it had moved before), with its id.
    fn take_over(&mut self, old: u32, new: u32, moved: bool, report: &mut FrameReport) {
        let Some(pos) = self.instances.iter().position(|t| t.id == new) else {
            return;
        };
        let n = self.instances.remove(pos);
        let i = self.frames;
        if let Some(a) = self.instances.iter_mut().find(|t| t.id == old) {
            if moved {
                a.moved_from_world = Some(a.centroid_world);
            }
            a.leaves = n.leaves;
            a.most_cells_per_view = a.most_cells_per_view.max(n.most_cells_per_view);
            for (c, k) in n.class_histogram {
                *a.class_histogram.entry(c).or_insert(0) += k;
            }
            a.observations += n.observations;
            a.last_seen_frame = n.last_seen_frame;
            a.last_seen_s = n.last_seen_s;
            a.centroid_world = n.centroid_world;
            a.state = if a.moved_from_world.is_some() {
                InstanceState::Moved
            } else {
                InstanceState::Confirmed
            };
            a.state_frame = i;
            a.absent_votes = 0;
            a.misses = 0;
            a.recompute_class();
            let ids = a.class_ids(&self.classes);
            a.update_geometry(&self.tree, &ids);
            if moved {
                report.moved.push(old);
                tracing::info!(id = old, from = ?a.moved_from_world, to = ?a.centroid_world, "instance moved");
            } else {
                report.confirmed.push(old);
                tracing::debug!(
                    id = old,
                    folded = new,
                    "absent instance seen again at its place"
                );
            }
        }
    }

    /// Takes out of the live map the live instances the map no longer supports: none of
    /// their cells holds one of their classes, and none of the core cells they had when
    /// last observed is still occupied without a class (their cells were cleared, seen
    /// free, or their evidence went to other classes): the map is the memory, an
    /// instance is a view of it. A core cell occupied with no class left is a detector
    /// that stopped seeing the object (Eq. F.1's background evidence of the frames that
    /// missed it), not an object gone: the change tests decide that.
    pub(crate) fn drop_unsupported(&mut self, report: &mut FrameReport) {
        let tree = &self.tree;
        let classes = &self.classes;
        let params = *tree.params();
        self.instances.retain(|t| {
            if !t.state.is_live() {
                return true;
            }
            let keep = !t.core_keys(tree, &t.class_ids(classes)).is_empty()
                || t.core_leaves.iter().any(|&m| {
                    tree.search_key(OcTreeKey::from_morton(m))
                        .is_some_and(|(p, _)| params.is_occupied(p.log_odds) && p.label().is_none())
                });
            if !keep {
                report.dropped.push(t.id);
            }
            keep
        });
    }

    /// Merges duplicates, the later into the earlier: two instances of one class whose
    /// core cells overlap by `merge_overlap` of the smaller core, or two of different
    /// instance classes (a detector that flips an object's class starts an instance per
    /// class) whose occupied cells overlap by `merge_overlap` of the larger set (both
    /// hold about the same cells). The kept one's class is the merged histogram's mode.
    pub(crate) fn merge_duplicates(&mut self, report: &mut FrameReport) {
        let params = *self.tree.params();
        loop {
            let cells: Vec<(Vec<u64>, Vec<u64>)> = self
                .instances
                .iter()
                .map(|t| {
                    if t.state == InstanceState::Absent {
                        return (Vec::new(), Vec::new());
                    }
                    let mut core: Vec<u64> = t
                        .core_keys(&self.tree, &t.class_ids(&self.classes))
                        .into_iter()
                        .map(OcTreeKey::morton)
                        .collect();
                    core.sort_unstable();
                    let occupied: Vec<u64> = t
                        .leaves
                        .iter()
                        .map(|l| l.code)
                        .filter(|&m| {
                            self.tree
                                .search_key(OcTreeKey::from_morton(m))
                                .is_some_and(|(p, _)| params.is_occupied(p.log_odds))
                        })
                        .collect();
                    (core, occupied)
                })
                .collect();
            let shared =
                |a: &[u64], b: &[u64]| a.iter().filter(|m| b.binary_search(m).is_ok()).count();
            let mut pair = None;
            'outer: for a in 0..self.instances.len() {
                for b in a + 1..self.instances.len() {
                    let (ta, tb) = (&self.instances[a], &self.instances[b]);
                    let duplicate = if ta.class == tb.class {
                        let (ca, cb) = (&cells[a].0, &cells[b].0);
                        let smaller = ca.len().min(cb.len());
                        smaller > 0
                            && shared(ca, cb) as f64 >= self.config.merge_overlap * smaller as f64
                    } else if self.is_instance_class(&ta.class) && self.is_instance_class(&tb.class)
                    {
                        let (oa, ob) = (&cells[a].1, &cells[b].1);
                        let larger = oa.len().max(ob.len());
                        !oa.is_empty()
                            && !ob.is_empty()
                            && shared(oa, ob) as f64 >= self.config.merge_overlap * larger as f64
                    } else {
                        false
                    };
                    if duplicate {
                        pair = Some((a, b));
                        break 'outer;
                    }
                }
            }
            let Some((a, b)) = pair else {
                return;
            };
            let (keep, drop) =
                if self.instances[a].first_seen_frame <= self.instances[b].first_seen_frame {
                    (a, b)
                } else {
                    (b, a)
                };
            let d = self.instances[drop].clone();
            let k = &mut self.instances[keep];
            k.merge_leaves(&d.leaves);
            k.most_cells_per_view = k.most_cells_per_view.max(d.most_cells_per_view);
            for (c, n) in d.class_histogram {
                *k.class_histogram.entry(c).or_insert(0) += n;
            }
            k.recompute_class();
            k.observations = k.observations.max(d.observations);
            k.first_seen_frame = k.first_seen_frame.min(d.first_seen_frame);
            k.last_seen_frame = k.last_seen_frame.max(d.last_seen_frame);
            if d.state.is_live() && k.state == InstanceState::Tentative {
                k.state = d.state;
            }
            let ids = k.class_ids(&self.classes);
            k.update_geometry(&self.tree, &ids);
            report.merged.push((k.id, d.id));
            self.instances.remove(drop);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_core::glam::DVec3;

    fn instance(id: u32, largest_side_m: f64, most_cells_per_view: usize) -> Instance {
        let mut t = Instance::new(id, "screwdriver", 0, None);
        t.extent_m = DVec3::new(largest_side_m, 0.04, 0.02);
        t.most_cells_per_view = most_cells_per_view;
        t
    }

    /// A keyboard's partial view 0.14 m from its whole is one place; a screwdriver's
    /// 0.14 m away is another (seed 21's false move, `same_place`).
    #[test]
    fn a_large_object_s_place_reaches_half_its_length() {
        let at = |t: &mut Instance, x: f64| t.centroid_world = DVec3::new(x, 0.0, 0.0);
        let (mut a, mut b) = (instance(1, 0.45, 40), instance(2, 0.30, 30));
        at(&mut a, 0.0);
        at(&mut b, 0.14);
        assert!(same_place(&a, &b) && same_place(&b, &a));
        let (mut c, mut d) = (instance(3, 0.2, 30), instance(4, 0.12, 20));
        at(&mut c, 0.0);
        at(&mut d, 0.14);
        assert!(!same_place(&c, &d));
        at(&mut d, 0.09);
        assert!(same_place(&c, &d));
    }

    /// Regression, synthetic seed 9's move not reported: the screwdriver seen all
    /// round at its old place (largest side 0.224 m, at most 34 cells in one view) and
    /// from one side at its new one (0.109 m, 29 cells; the figures of the gated run).
    /// By the largest extents (factor 2.06) they were two sizes.
    #[test]
    fn a_place_seen_from_one_side_is_the_same_size() {
        let (old, new) = (instance(1, 0.224, 34), instance(2, 0.109, 29));
        assert!(similar_size(&old, &new));
        assert!(similar_size(&new, &old));
    }

    /// One view of a genuinely smaller (or larger) object holds fewer (more) cells
    /// than a factor 2 allows, whatever the extents say; without counts (a file
    /// written before they were kept) the extents decide.
    #[test]
    fn another_size_differs_in_its_best_view() {
        assert!(!similar_size(&instance(1, 0.2, 34), &instance(2, 0.2, 16)));
        assert!(!similar_size(&instance(1, 0.2, 8), &instance(2, 0.2, 17)));
        assert!(similar_size(&instance(1, 0.2, 0), &instance(2, 0.11, 30)));
        assert!(!similar_size(
            &instance(1, 0.224, 0),
            &instance(2, 0.109, 30)
        ));
    }
}
