//! The camera pose from `/tf` + `/tf_static` (`tf2_msgs/TFMessage`), bounded.
//!
//! Each `TransformStamped` is `parent_from_child` (`header.frame_id` the parent,
//! `child_frame_id` the child: tf2's convention, REP-105 frames such as
//! `map -> odom -> base_link -> camera_color_optical_frame`). The rules of the lookup
//! are the bag reader's ([`semcell_io::rosbag::TfBuffer`]: chains composed through the
//! common ancestor, a dynamic link interpolated between its two samples around the stamp,
//! each closer than the tolerance, a static link holding at every time); this store only
//! keeps what a running node may hold: the latest static transform per child, and the
//! last [`TfStore::per_link`] dynamic samples per child, for at most [`MAX_LINKS`]
//! children. Frame names are compared without a leading `/` (tf2 strips it).

use std::collections::{BTreeMap, VecDeque};

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::Pose;
use semcell_io::rosbag::{parts_from_transform, TfBuffer};
use semcell_msgs::types::tf2_msgs::TFMessage;

use super::{stamp_s, Assembler};

/// Most child frames held (a robot's tf tree has tens; this bounds a peer that sends
/// ever new frame names).
pub const MAX_LINKS: usize = 256;

/// One child frame's link to its parent.
#[derive(Debug, Clone)]
struct Link {
    parent: String,
    fixed: Option<(DVec3, DQuat)>,
    samples: VecDeque<(f64, DVec3, DQuat)>,
}

/// Transforms received so far, bounded.
#[derive(Debug, Clone)]
pub struct TfStore {
    per_link: usize,
    links: BTreeMap<String, Link>,
}

/// A frame name as tf2 compares it.
fn frame(name: &str) -> &str {
    name.trim_start_matches('/')
}

impl TfStore {
    /// An empty store keeping `per_link` dynamic samples per child frame.
    pub fn new(per_link: usize) -> Self {
        Self {
            per_link: per_link.max(2),
            links: BTreeMap::new(),
        }
    }

    /// Dynamic samples kept per child frame.
    pub fn per_link(&self) -> usize {
        self.per_link
    }

    /// Child frames held.
    pub fn len(&self) -> usize {
        self.links.len()
    }

    /// True when no transform was stored.
    pub fn is_empty(&self) -> bool {
        self.links.is_empty()
    }

    /// Adds `parent_from_child` at `t_s` (static: at every time). A child re-parented
    /// keeps only its new parent's samples, as tf2 does. Errs (nothing stored) on an
    /// empty or self-referencing name, or a new child beyond [`MAX_LINKS`].
    pub fn insert(
        &mut self,
        parent: &str,
        child: &str,
        t_s: f64,
        translation: DVec3,
        rotation: DQuat,
        is_static: bool,
    ) -> Result<(), String> {
        let (parent, child) = (frame(parent), frame(child));
        if parent.is_empty() || child.is_empty() || parent == child {
            return Err(format!(
                "transform {parent:?} -> {child:?}: bad frame names"
            ));
        }
        if !self.links.contains_key(child) && self.links.len() >= MAX_LINKS {
            return Err(format!(
                "transform {parent:?} -> {child:?}: more than {MAX_LINKS} child frames"
            ));
        }
        let link = self.links.entry(child.to_string()).or_insert_with(|| Link {
            parent: parent.to_string(),
            fixed: None,
            samples: VecDeque::new(),
        });
        if link.parent != parent {
            *link = Link {
                parent: parent.to_string(),
                fixed: None,
                samples: VecDeque::new(),
            };
        }
        if is_static {
            link.fixed = Some((translation, rotation));
        } else {
            while link.samples.len() >= self.per_link {
                link.samples.pop_front();
            }
            link.samples.push_back((t_s, translation, rotation));
        }
        Ok(())
    }

    /// `target_from_source` at `t_s` through the tree, or `None` when the frames are not
    /// connected or a link on the way has no transform within `max_dt_s` of `t_s`.
    pub fn lookup(&self, target: &str, source: &str, t_s: f64, max_dt_s: f64) -> Option<Pose> {
        let mut tf = TfBuffer::default();
        for (child, link) in &self.links {
            for &(t, v, q) in &link.samples {
                tf.insert(&link.parent, child, t, v, q, false);
            }
            if let Some((v, q)) = link.fixed {
                tf.insert(&link.parent, child, 0.0, v, q, true);
            }
        }
        tf.finish();
        tf.lookup(frame(target), frame(source), t_s, max_dt_s)
    }
}

/// The frames of a pose taken from `/tf` + `/tf_static`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TfFrames {
    /// The map (world) frame: poses are `map_from_camera`.
    pub map_frame: String,
    /// The camera's optical frame; `None`: each colour image's `header.frame_id`.
    pub camera_frame: Option<String>,
}

impl Assembler {
    /// A `TFMessage` from `/tf` (`is_static` false) or `/tf_static` (true): each
    /// transform is `header.frame_id`_from_`child_frame_id`.
    pub fn on_tf(&mut self, msg: &TFMessage, is_static: bool) {
        for tr in &msg.transforms {
            let Some((v, q)) = parts_from_transform(&tr.transform) else {
                self.reject("transform", || {
                    format!(
                        "{} -> {}: zero or non-finite transform",
                        tr.header.frame_id, tr.child_frame_id
                    )
                });
                continue;
            };
            let t = stamp_s(&tr.header.stamp);
            let (parent, child) = (&tr.header.frame_id, &tr.child_frame_id);
            if let Err(e) = self.transforms.insert(parent, child, t, v, q, is_static) {
                self.reject("transform", || e);
            }
        }
        self.assemble();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// map -> odom static, odom -> camera dynamic: the composed pose at a sample's stamp
    /// and between two, and nothing where the dynamic link has no sample near.
    #[test]
    fn static_and_dynamic_links_compose() {
        let mut tf = TfStore::new(4);
        let quarter = DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
        tf.insert("map", "odom", 0.0, DVec3::new(1.0, 0.0, 0.0), quarter, true)
            .unwrap();
        for k in 0..3 {
            let t = k as f64;
            let v = DVec3::new(t, 0.0, 0.0);
            tf.insert("/odom", "camera", t, v, DQuat::IDENTITY, false)
                .unwrap();
        }
        // At t = 1: camera 1 m along odom's x, which is map's y; odom is 1 m along map's x.
        let p = tf.lookup("map", "/camera", 1.0, 0.5).unwrap();
        assert!((p.translation - DVec3::new(1.0, 1.0, 0.0)).length() < 1e-12);
        // Halfway between two samples (each 0.5 s away, tolerance 0.6).
        let p = tf.lookup("map", "camera", 1.5, 0.6).unwrap();
        assert!((p.translation - DVec3::new(1.0, 1.5, 0.0)).length() < 1e-12);
        assert!(tf.lookup("map", "camera", 1.5, 0.4).is_none());
        assert!(tf.lookup("map", "camera", 7.0, 0.5).is_none());
        assert!(tf.lookup("map", "nowhere", 1.0, 0.5).is_none());
    }

    /// The store stays bounded: old samples leave, new children beyond the cap are refused.
    #[test]
    fn bounded() {
        let mut tf = TfStore::new(3);
        for k in 0..10 {
            tf.insert(
                "odom",
                "camera",
                k as f64,
                DVec3::ZERO,
                DQuat::IDENTITY,
                false,
            )
            .unwrap();
        }
        assert!(tf.lookup("odom", "camera", 9.0, 0.1).is_some());
        assert!(tf.lookup("odom", "camera", 2.0, 0.1).is_none(), "evicted");
        for k in 1..MAX_LINKS {
            tf.insert(
                "odom",
                &format!("f{k}"),
                0.0,
                DVec3::ZERO,
                DQuat::IDENTITY,
                true,
            )
            .unwrap();
        }
        assert_eq!(tf.len(), MAX_LINKS);
        assert!(tf
            .insert("odom", "one_more", 0.0, DVec3::ZERO, DQuat::IDENTITY, true)
            .is_err());
        assert!(tf
            .insert("a", "a", 0.0, DVec3::ZERO, DQuat::IDENTITY, true)
            .is_err());
    }
}
