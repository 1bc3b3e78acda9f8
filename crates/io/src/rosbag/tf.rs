//! A transform buffer for poses from `/tf` + `/tf_static` or a `PoseStamped` topic.
//!
//! Each frame has one parent (tf2's tree). A dynamic edge's transform at time `t` is
//! interpolated (translation linearly, rotation by slerp) between its two samples around
//! `t`, or taken as the sample at exactly `t`, provided both neighbours are closer than
//! the tolerance: the same rule as the TUM groundtruth (`dataset/tum.rs`), so a bag made
//! from a TUM sequence gives the dataset's poses. A static edge holds at all times.

use std::collections::BTreeMap;

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::Pose;

/// Time-stamped samples `(t_s, translation, rotation)` of one `parent_from_child`.
#[derive(Debug, Clone, Default)]
pub struct Series {
    samples: Vec<(f64, DVec3, DQuat)>,
    sorted: bool,
}

impl Series {
    /// Adds a sample.
    pub fn push(&mut self, t: f64, translation: DVec3, rotation: DQuat) {
        self.sorted &= self.samples.last().is_none_or(|s| s.0 <= t);
        self.samples.push((t, translation, rotation));
    }

    /// Sorts the samples by time; call once after the last [`Series::push`].
    pub fn finish(&mut self) {
        if !self.sorted {
            self.samples.sort_by(|a, b| a.0.total_cmp(&b.0));
            self.sorted = true;
        }
    }

    /// The transform at `t`, or `None` when a neighbour is `max_dt_s` or more away.
    pub fn at(&self, t: f64, max_dt_s: f64) -> Option<Pose> {
        debug_assert!(self.sorted || self.samples.len() < 2);
        let s = &self.samples;
        let k = s.partition_point(|r| r.0 < t);
        if let Some(r) = s.get(k).filter(|r| r.0 == t) {
            return Some(Pose::from_quat_translation(r.2, r.1));
        }
        let (a, b) = (s.get(k.checked_sub(1)?)?, s.get(k)?);
        if t - a.0 >= max_dt_s || b.0 - t >= max_dt_s {
            return None;
        }
        let f = (t - a.0) / (b.0 - a.0);
        Some(Pose::from_quat_translation(
            a.2.slerp(b.2, f),
            a.1.lerp(b.1, f),
        ))
    }
}

/// One frame's link to its parent.
#[derive(Debug, Clone)]
struct Edge {
    parent: String,
    /// From `/tf_static`: the latest sample holds at every time.
    fixed: Option<Pose>,
    series: Series,
}

/// All transforms of a bag, by child frame.
#[derive(Debug, Clone, Default)]
pub struct TfBuffer {
    edges: BTreeMap<String, Edge>,
}

/// Longest parent chain followed (tf trees are shallow; this stops loops).
const MAX_DEPTH: usize = 64;

impl TfBuffer {
    /// Adds `parent_from_child` at `t` (static: at every time). A child re-parented later
    /// keeps its latest parent, as tf2 does.
    pub fn insert(
        &mut self,
        parent: &str,
        child: &str,
        t: f64,
        translation: DVec3,
        rotation: DQuat,
        is_static: bool,
    ) {
        let edge = self.edges.entry(child.to_string()).or_insert_with(|| Edge {
            parent: parent.to_string(),
            fixed: None,
            series: Series::default(),
        });
        if edge.parent != parent {
            edge.parent = parent.to_string();
            edge.fixed = None;
            edge.series = Series::default();
        }
        if is_static {
            edge.fixed = Some(Pose::from_quat_translation(rotation, translation));
        } else {
            edge.series.push(t, translation, rotation);
        }
    }

    /// Sorts the samples; call once after the last [`TfBuffer::insert`].
    pub fn finish(&mut self) {
        self.edges.values_mut().for_each(|e| e.series.finish());
    }

    /// `frame`'s ancestors with `ancestor_from_frame` at `t`, nearest first (`frame`
    /// itself with the identity first); stops where a link has no value at `t`.
    fn chain(&self, frame: &str, t: f64, max_dt_s: f64) -> Vec<(String, Pose, bool)> {
        let mut out = vec![(frame.to_string(), Pose::default(), true)];
        let mut cur = frame.to_string();
        for _ in 0..MAX_DEPTH {
            let Some(edge) = self.edges.get(&cur) else {
                break;
            };
            let link = edge.fixed.or_else(|| edge.series.at(t, max_dt_s));
            let Some(parent_from_cur) = link else {
                out.push((edge.parent.clone(), Pose::default(), false));
                break;
            };
            let anc_from_frame = parent_from_cur * out.last().map(|l| l.1).unwrap_or_default();
            out.push((edge.parent.clone(), anc_from_frame, true));
            cur = edge.parent.clone();
        }
        out
    }

    /// `target_from_source` at `t` through the tree, or `None` when the frames are not
    /// connected or a link on the way has no transform within `max_dt_s` of `t`.
    pub fn lookup(&self, target: &str, source: &str, t: f64, max_dt_s: f64) -> Option<Pose> {
        let up = self.chain(source, t, max_dt_s);
        let down = self.chain(target, t, max_dt_s);
        for (frame, anc_from_target, ok) in &down {
            if let Some((_, anc_from_source, ok_s)) = up.iter().find(|(f, _, _)| f == frame) {
                return (*ok && *ok_s).then(|| anc_from_target.inverse() * *anc_from_source);
            }
        }
        None
    }

    /// The frames that have a parent, with it (for error messages).
    pub fn links(&self) -> Vec<String> {
        self.edges
            .iter()
            .map(|(c, e)| format!("{} -> {c}", e.parent))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chains_compose_and_interpolate() {
        let mut tf = TfBuffer::default();
        let x = DVec3::X;
        tf.insert("map", "base", 0.0, x, DQuat::IDENTITY, false);
        tf.insert("map", "base", 1.0, 3.0 * x, DQuat::IDENTITY, false);
        let quarter = DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
        tf.insert("base", "camera", 0.0, DVec3::Y, quarter, true);
        tf.finish();
        // map_from_camera at 0.5: base at x = 2, camera 1 along base's y, turned 90°.
        let p = tf.lookup("map", "camera", 0.5, 2.0).unwrap();
        assert!((p.translation - DVec3::new(2.0, 1.0, 0.0)).length() < 1e-12);
        assert!((p * DVec3::X - DVec3::new(2.0, 2.0, 0.0)).length() < 1e-12);
        // The inverse direction and the tolerance.
        let q = tf.lookup("camera", "map", 0.5, 2.0).unwrap();
        assert!((q * p * DVec3::Z - DVec3::Z).length() < 1e-12);
        assert!(tf.lookup("map", "camera", 0.5, 0.4).is_none());
        assert!(tf.lookup("map", "camera", 1.5, 2.0).is_none());
        assert!(tf.lookup("map", "elsewhere", 0.5, 2.0).is_none());
    }
}
