//! The live map: one fused octree plus the object instances, updated frame by frame.
//!
//! Per frame ([`LiveMap::process`]): the perception is painted into class and score
//! images and its instance-class objects back-projected ([`crate::observe`]); each
//! object is associated with the live or tentative instance of its class whose core
//! cells, projected into the view, overlap its mask most ([`crate::project`]); the
//! frame is fused into the map (people excluded); matched instances grow, unmatched
//! objects start tentative instances; live instances not seen are tested against the
//! depth (seen through, or another class at their surface, for `absent_frames`
//! frames = absent, their cells cleared; occluded = ignored); confirmations and
//! absences are paired into moves; duplicates are merged.

use std::borrow::Cow;

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::{ClassTable, Pose, RgbdFrame, SegmentedObject};
use semcell_map::fusion::{integrate_labelled_frame_skipping, FusedOctree, FusionConfig};
use semcell_map::integrate::InsertStats;
use serde::Serialize;

use super::instance::{Instance, InstanceState};
use super::observe::{prepare, with_background, Observation, Perceived};
use super::project::{overlap, overlap_of_larger, projected_mask};
use super::{LiveConfig, LiveError};

/// What one frame changed.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct FrameReport {
    /// Frame index in the run.
    pub frame: usize,
    /// Objects of instance classes perceived.
    pub observations: usize,
    /// Of those, joined to an existing instance.
    pub matched: usize,
    /// Instances started.
    pub created: Vec<u32>,
    /// Instances confirmed.
    pub confirmed: Vec<u32>,
    /// Instances found absent (cells cleared).
    pub absent: Vec<u32>,
    /// Instances found moved.
    pub moved: Vec<u32>,
    /// `(kept, merged into it)` duplicate pairs.
    pub merged: Vec<(u32, u32)>,
    /// Live instances the map no longer supports (none of their cells holds their
    /// class), taken out of the live map.
    pub dropped: Vec<u32>,
    /// The occupancy insertion.
    pub insert: InsertStats,
}

/// The fused map and its instances.
#[derive(Debug, Clone)]
pub struct LiveMap {
    pub(crate) config: LiveConfig,
    pub(crate) tree: FusedOctree,
    pub(crate) classes: ClassTable,
    pub(crate) instances: Vec<Instance>,
    pub(crate) next_id: u32,
    pub(crate) frames: usize,
}

impl LiveMap {
    /// An empty map.
    pub fn new(config: LiveConfig) -> Result<Self, LiveError> {
        config.validate().map_err(LiveError::Config)?;
        let tree =
            FusedOctree::new(config.resolution_m).map_err(|e| LiveError::Config(e.to_string()))?;
        Ok(Self {
            config,
            tree,
            classes: ClassTable::default(),
            instances: Vec::new(),
            next_id: 1,
            frames: 0,
        })
    }

    /// The fused octree.
    pub fn tree(&self) -> &FusedOctree {
        &self.tree
    }

    /// Class names and the ids the map's cells use.
    pub fn classes(&self) -> &ClassTable {
        &self.classes
    }

    /// Every instance, tentative and absent ones included, by id.
    pub fn instances(&self) -> &[Instance] {
        &self.instances
    }

    /// The instance with id `id`.
    pub fn instance(&self, id: u32) -> Option<&Instance> {
        self.instances.iter().find(|i| i.id == id)
    }

    /// Frames processed.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// The effective config.
    pub fn config(&self) -> &LiveConfig {
        &self.config
    }

    /// Changes the keyframe interval of the gate (a loaded map keeps its saved one
    /// otherwise); perception settings do not change the map already fused.
    pub fn set_keyframe_every(&mut self, k: u32) -> Result<(), LiveError> {
        let mut gate = self.config.gate.clone();
        gate.keyframe_every = k;
        gate.validate().map_err(LiveError::Config)?;
        self.config.gate = gate;
        Ok(())
    }

    /// The live instances of `class` (confirmed or moved), most recently seen first:
    /// "where is X" from the map alone.
    pub fn where_is(&self, class: &str) -> Vec<&Instance> {
        let mut v: Vec<&Instance> = self
            .instances
            .iter()
            .filter(|i| i.class == class && i.state.is_live())
            .collect();
        v.sort_by(|a, b| {
            b.last_seen_frame
                .cmp(&a.last_seen_frame)
                .then(a.id.cmp(&b.id))
        });
        v
    }

    /// The rotation from the input poses' frame to the map's world frame (Eq. L.0): the
    /// shortest one that takes `config.poses_up` to +z; the identity for z-up poses.
    /// Everything the map holds and reports (cells, centroids, boxes) is in its world
    /// frame; a point `p` of the poses' frame is `world_from_poses() * p` there.
    pub fn world_from_poses(&self) -> Pose {
        world_from_poses(self.config.poses_up)
    }

    /// `frame` with its pose taken to the map's world frame (`world_from_poses *
    /// world_from_camera`); `frame` itself when the two frames are one.
    pub fn in_world<'a>(&self, frame: &'a RgbdFrame) -> Cow<'a, RgbdFrame> {
        let turn = self.world_from_poses();
        match frame.world_from_camera {
            Some(pose) if !turn.is_identity() => {
                let mut f = frame.clone();
                f.world_from_camera = Some(turn * pose);
                Cow::Owned(f)
            }
            _ => Cow::Borrowed(frame),
        }
    }

    fn excluded(&mut self) -> Vec<u16> {
        let names = self.config.person_classes.clone();
        names.iter().map(|c| self.classes.intern(c)).collect()
    }

    /// Fuses one posed frame and its objects (masks in full-image pixels), perceived on
    /// the whole frame: where no object is, the frame is evidence for "other".
    pub fn process(
        &mut self,
        frame: &RgbdFrame,
        objects: &[SegmentedObject],
    ) -> Result<FrameReport, LiveError> {
        self.process_perceived(frame, objects, Perceived::Whole)
    }

    /// [`LiveMap::process`] for a frame perceived where `perceived` says only: the
    /// unlabelled pixels outside add occupancy and no class evidence.
    pub fn process_perceived(
        &mut self,
        frame: &RgbdFrame,
        objects: &[SegmentedObject],
        perceived: Perceived<'_>,
    ) -> Result<FrameReport, LiveError> {
        let frame = self.in_world(frame);
        self.fuse(&frame, objects, perceived, &[])
    }

    /// [`LiveMap::process_perceived`] of a frame posed in the map's world frame
    /// ([`LiveMap::in_world`]); the pixels set in `deferred` (row-major, empty = none;
    /// [`crate::gate::unexplained_mask`]) add nothing to the occupancy this frame, as if
    /// their depth were missing, while the change tests still see their depth.
    pub(crate) fn fuse(
        &mut self,
        frame: &RgbdFrame,
        objects: &[SegmentedObject],
        perceived: Perceived<'_>,
        deferred: &[bool],
    ) -> Result<FrameReport, LiveError> {
        if frame.world_from_camera.is_none() {
            return Err(LiveError::MissingPose {
                frame: frame.name.clone(),
            });
        }
        let i = self.frames;
        let time = frame.timestamp;
        let excluded = self.excluded();
        let perception = prepare(frame, objects, &mut self.classes, &self.tree, &self.config);
        let mut report = FrameReport {
            frame: i,
            observations: perception.observations.len(),
            ..FrameReport::default()
        };
        let matches = self.associate(frame, &perception.observations);
        let fusion = FusionConfig {
            excluded_classes: excluded.clone(),
            ..self.config.fusion.clone()
        };
        let (labels, scores) = with_background(&perception.labels, &perception.scores, perceived);
        report.insert = integrate_labelled_frame_skipping(
            &mut self.tree,
            frame,
            &labels,
            Some(&scores),
            &fusion,
            deferred,
        )
        .map_err(|e| LiveError::Frame {
            frame: frame.name.clone(),
            message: e.to_string(),
        })?;

        let mut seen = vec![false; self.instances.len()];
        for (o, obs) in perception.observations.iter().enumerate() {
            let matched = matches
                .iter()
                .find(|m| m.0 == o)
                .map(|m| self.instances[m.1].id);
            tracing::debug!(frame = i, class = %obs.class, centroid = ?obs.centroid_world, cells = obs.cells.len(), ?matched, "observation");
            match matches.iter().find(|m| m.0 == o) {
                Some(&(_, k)) => {
                    seen[k] = true;
                    report.matched += 1;
                    let inst = &mut self.instances[k];
                    inst.add_leaves(&obs.cells);
                    inst.count_class(&obs.class);
                    let ids = inst.class_ids(&self.classes);
                    if inst.last_seen_frame != i {
                        inst.observations += 1;
                    }
                    inst.last_seen_frame = i;
                    inst.last_seen_s = time;
                    inst.absent_votes = 0;
                    inst.update_geometry(&self.tree, &ids);
                }
                None => {
                    let mut inst = Instance::new(self.next_id, &obs.class, i, time);
                    self.next_id += 1;
                    inst.add_leaves(&obs.cells);
                    inst.centroid_world = obs.centroid_world;
                    inst.update_geometry(&self.tree, &inst.class_ids(&self.classes));
                    report.created.push(inst.id);
                    self.instances.push(inst);
                    seen.push(true);
                }
            }
        }
        self.change_tests(frame, &perception.labels, &excluded, &seen, &mut report);
        self.tentative_misses(frame, &perception.labels, &excluded, &seen);
        self.confirm(i, &mut report);
        self.merge_duplicates(&mut report);
        self.drop_unsupported(&mut report);
        let timeout = self.config.tentative_timeout_frames as usize;
        let need = self.config.confirm_frames;
        // Eq. L.3: a tentative instance missed `confirm_frames` more often than seen,
        // or not seen for the timeout, is dropped.
        self.instances.retain(|inst| {
            inst.state != InstanceState::Tentative
                || (i - inst.last_seen_frame <= timeout && inst.misses < inst.observations + need)
        });
        self.frames += 1;
        tracing::debug!(?report, "live frame");
        Ok(report)
    }

    /// True for the classes that make instances (neither people nor static objects).
    pub(crate) fn is_instance_class(&self, class: &str) -> bool {
        self.config.is_instance_class(class)
    }

    /// `(observation, instance index)` pairs, greedily: first the pairs of one class
    /// by mask overlap (of the smaller mask), then pairs of two instance classes whose
    /// masks overlap by `min_overlap` of the larger (the detector flipped the class of
    /// an object it saw before: both masks cover about the same pixels).
    fn associate(&self, frame: &RgbdFrame, observations: &[Observation]) -> Vec<(usize, usize)> {
        let coder = *self.tree.coder();
        let tol = self.config.surface_tolerance_m;
        let mut candidates: Vec<(bool, f64, usize, usize)> = Vec::new();
        for (k, inst) in self.instances.iter().enumerate() {
            if !(inst.state.is_live() || inst.state == InstanceState::Tentative) {
                continue;
            }
            let flip_ok = self.is_instance_class(&inst.class);
            if !observations
                .iter()
                .any(|o| o.class == inst.class || (flip_ok && self.is_instance_class(&o.class)))
            {
                continue;
            }
            let mut cells = inst.core_keys(&self.tree, &inst.class_ids(&self.classes));
            if cells.is_empty() {
                cells = inst.leaf_keys().collect();
            }
            let projected = projected_mask(frame, &coder, &cells, tol);
            let reach = 0.5 * inst.extent_m.max_element() + 0.15;
            for (o, obs) in observations.iter().enumerate() {
                let same = obs.class == inst.class;
                if !(same || (flip_ok && self.is_instance_class(&obs.class)))
                    || (obs.centroid_world - inst.centroid_world).length() > reach
                {
                    continue;
                }
                let score = if same {
                    overlap(&projected, &obs.mask)
                } else {
                    overlap_of_larger(&projected, &obs.mask)
                };
                if score >= self.config.min_overlap {
                    candidates.push((same, score, o, k));
                }
            }
        }
        candidates.sort_by(|a, b| {
            b.0.cmp(&a.0)
                .then(b.1.total_cmp(&a.1))
                .then(a.2.cmp(&b.2))
                .then(a.3.cmp(&b.3))
        });
        let mut out: Vec<(usize, usize)> = Vec::new();
        for (_, _, o, k) in candidates {
            if out.iter().all(|&(oo, kk)| oo != o && kk != k) {
                out.push((o, k));
            }
        }
        out
    }
}

/// Eq. L.0: the shortest rotation taking `up` (the poses' frame) to +z, as a pose.
fn world_from_poses(up: [f64; 3]) -> Pose {
    let up = DVec3::from_array(up).normalize();
    if up == DVec3::Z {
        return Pose::IDENTITY;
    }
    Pose::from_quat_translation(DQuat::from_rotation_arc(up, DVec3::Z), DVec3::ZERO)
}
