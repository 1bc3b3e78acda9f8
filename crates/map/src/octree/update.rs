//! Occupancy updates: OctoMap's `updateNode` (log-odds update with clamping, early
//! abort on saturated cells, expansion of pruned nodes, pruning and inner-node
//! refresh on the way back up), applied to a whole scan at once.
//!
//! A scan's keys are visited in Morton order, so consecutive keys share the top of
//! their path: the walk keeps the path from the root on a stack and only descends from
//! the deepest common ancestor. A node is pruned or re-summarised once, when the walk
//! leaves its subtree, instead of after every single update as OctoMap does; the final
//! tree is the same (pruning then expanding a node restores the same leaves) but each
//! inner node is touched once per scan instead of once per update below it.

use super::key::{OcTreeKey, TREE_DEPTH};
use super::payload::{Hit, Payload};
use super::tree::{Octree, NONE};

/// Tag of a miss (free-space) update in the merged walk.
const MISS: u32 = NONE;

impl<P: Payload> Octree<P> {
    /// OctoMap `updateNode(key, occupied)`: one hit or miss for one cell.
    pub fn update_key(&mut self, key: OcTreeKey, occupied: bool) {
        let delta = if occupied {
            self.params().hit
        } else {
            self.params().miss
        };
        self.update_key_log_odds(key, delta);
    }

    /// OctoMap `updateNode(key, log_odds_update)`: adds `delta` to one cell, clamped.
    pub fn update_key_log_odds(&mut self, key: OcTreeKey, delta: f32) {
        self.walk(&[key.morton()], &[], &[], delta, 0.0, |_| false);
    }

    /// Applies one scan: a miss for every key in `free`, a hit plus its attributes for
    /// every key in `occupied`. A key in both counts as occupied (OctoMap makes the two
    /// sets disjoint the same way); repeated keys count once.
    pub fn apply_scan(&mut self, free: &[OcTreeKey], occupied: &[(OcTreeKey, P::Hit)]) {
        let mut free_m: Vec<u64> = free.iter().map(|k| k.morton()).collect();
        free_m.sort_unstable();
        free_m.dedup();
        let mut occ: Vec<(u64, u32)> = occupied
            .iter()
            .enumerate()
            .map(|(i, (k, _))| (k.morton(), i as u32))
            .collect();
        occ.sort_unstable();
        let hits: Vec<P::Hit> = occupied.iter().map(|(_, h)| h.clone()).collect();
        self.apply_sorted(&free_m, &occ, &hits);
    }

    /// [`Octree::apply_scan`] on Morton codes already sorted ascending (`free` without
    /// repeats); `occupied` pairs a code with an index into `hits`.
    pub(crate) fn apply_sorted(&mut self, free: &[u64], occupied: &[(u64, u32)], hits: &[P::Hit]) {
        let (miss, hit) = (self.params().miss, self.params().hit);
        self.walk(free, occupied, hits, miss, hit, |_| false);
    }

    /// [`Octree::apply_sorted`], also returning the codes (ascending) of the leaves
    /// that took a miss (free, not hit) and for which `watch` holds after it. Leaves
    /// of a pruned node the walk left alone (OctoMap's early abort) are not visited.
    pub(crate) fn apply_sorted_watched(
        &mut self,
        free: &[u64],
        occupied: &[(u64, u32)],
        hits: &[P::Hit],
        watch: impl Fn(&P) -> bool,
    ) -> Vec<u64> {
        let (miss, hit) = (self.params().miss, self.params().hit);
        self.walk(free, occupied, hits, miss, hit, watch)
    }

    /// The merged walk over free codes (update `miss_delta`) and occupied codes (update
    /// `hit_delta` plus attributes), both sorted; returns the missed leaves `watch`
    /// holds for after their update, in ascending order.
    fn walk(
        &mut self,
        free: &[u64],
        occupied: &[(u64, u32)],
        hits: &[P::Hit],
        miss_delta: f32,
        hit_delta: f32,
        watch: impl Fn(&P) -> bool,
    ) -> Vec<u64> {
        let mut watched = Vec::new();
        if free.is_empty() && occupied.is_empty() {
            return watched;
        }
        let depth_max = TREE_DEPTH as usize;
        let (root, root_new) = self.ensure_root();
        // path[d]: node at depth d on the current key's path; path[..valid] is current.
        let mut path = [NONE; TREE_DEPTH as usize + 1];
        let mut created = [false; TREE_DEPTH as usize + 1];
        path[0] = root;
        created[0] = root_new;
        let mut valid = 1usize;
        let mut prev: Option<u64> = None;
        let (mut i, mut j) = (0usize, 0usize);
        loop {
            // Next code in merged order; occupied wins over an equal free code.
            let (m, tag) = match (free.get(i), occupied.get(j)) {
                (Some(&f), Some(&(o, t))) if o <= f => {
                    j += 1;
                    if o == f {
                        i += 1;
                    }
                    (o, t)
                }
                (Some(&f), _) => {
                    i += 1;
                    (f, MISS)
                }
                (None, Some(&(o, t))) => {
                    j += 1;
                    (o, t)
                }
                (None, None) => break,
            };
            if prev == Some(m) {
                continue;
            }
            // Depth of the deepest node shared with the previous key's path.
            let keep = match prev {
                None => 1,
                Some(p) => {
                    let top_bit = 63 - (p ^ m).leading_zeros() as usize;
                    (depth_max - top_bit / 3).min(valid)
                }
            };
            for k in (keep..valid).rev() {
                self.finish_node(path[k]);
            }
            valid = keep;
            prev = Some(m);

            let (delta, hit) = if tag == MISS {
                (miss_delta, None)
            } else {
                (hit_delta, hits.get(tag as usize))
            };
            let hit_empty = hit.is_none_or(|h| h.is_empty());
            let key = OcTreeKey::from_morton(m);
            let mut depth = keep - 1;
            let mut aborted = false;
            while depth < depth_max {
                let node = path[depth];
                let ci = key.child_index(depth as u8);
                let next = if let Some(c) = self.child(node, ci) {
                    created[depth + 1] = false;
                    c
                } else if !self.has_children(node) && !created[depth] {
                    // A pruned node: OctoMap's early abort looks at it, else expand.
                    let lo = self.payload(node).log_odds();
                    if hit_empty && self.params().is_saturated(lo, delta) {
                        aborted = true;
                        break;
                    }
                    self.expand_node(node);
                    created[depth + 1] = false;
                    self.children(node)[ci]
                } else {
                    created[depth + 1] = true;
                    self.create_child(node, ci)
                };
                depth += 1;
                path[depth] = next;
                valid = depth + 1;
            }
            if aborted {
                continue;
            }
            let params = *self.params();
            let leaf = self.payload_mut(path[depth_max]);
            let lo = leaf.log_odds();
            if !params.is_saturated(lo, delta) {
                leaf.set_log_odds(params.apply(lo, delta));
            }
            if let Some(h) = hit {
                leaf.integrate_hit(h);
            } else if tag == MISS && watch(leaf) {
                watched.push(m);
            }
        }
        for k in (0..valid).rev() {
            self.finish_node(path[k]);
        }
        watched
    }
}
