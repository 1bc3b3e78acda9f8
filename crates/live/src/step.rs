//! One frame of the live loop with gated perception ([`crate::gate`]): decide where to
//! perceive, perceive there only, fuse, and record which path ran and what it cost.

use std::time::Instant;

use semcell_core::{BBox, RgbdFrame};
use semcell_map::fusion::render_expected;
use semcell_map::octree::OcTreeKey;
use semcell_recon::Perceiver;
use serde::Serialize;

use super::gate::{
    changes, covered_px, grid_box, grow_to, merge_boxes, regions, unexplained_mask, Changes,
};
use super::live_map::{FrameReport, LiveMap};
use super::observe::Perceived;
use super::project::cells_box;
use super::LiveError;

/// Which perception a frame got.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PerceptionPath {
    /// The whole frame: a keyframe, the first frame, or regions that would cover more
    /// than `gate.max_region_fraction` of it (one pass over the frame is cheaper then).
    Whole,
    /// Only the changed, requested and tentative regions.
    Regions,
    /// Nothing changed: geometry only, no perception.
    GeometryOnly,
}

/// What one frame cost and where it was perceived.
#[derive(Debug, Clone, Serialize)]
pub struct FrameCost {
    /// Frame index in the map.
    pub frame: usize,
    /// The path that ran.
    pub path: PerceptionPath,
    /// Pixels handed to the perceiver.
    pub perceived_px: usize,
    /// Pixels of the frame.
    pub frame_px: usize,
    /// Regions perceived (0 on keyframes and geometry-only frames).
    pub regions: usize,
    /// Grid samples whose depth disagreed with the map (Eq. L.1, before cleanup).
    pub changed_samples: usize,
    /// Grid samples with a measured depth.
    pub measured_samples: usize,
    /// Rendering the map and finding the regions, milliseconds.
    pub gate_ms: f64,
    /// Perception, milliseconds.
    pub perception_ms: f64,
    /// Fusion, instances and change tests ([`LiveMap::process`]), milliseconds.
    pub fusion_ms: f64,
    /// All of it, milliseconds.
    pub total_ms: f64,
}

/// Where one frame is to be perceived.
#[derive(Debug, Clone)]
pub struct GatePlan {
    /// The path.
    pub path: PerceptionPath,
    /// The regions (empty unless [`PerceptionPath::Regions`]).
    pub regions: Vec<BBox>,
    /// The frame compared with the map ([`crate::gate::changes`]; `None` on keyframes
    /// and the first frame, which are not compared).
    pub changes: Option<Changes>,
}

impl GatePlan {
    /// Grid samples whose depth disagreed with the map (Eq. L.1, before the cleanup).
    pub fn changed_samples(&self) -> usize {
        self.changes.as_ref().map_or(0, |c| c.changed_raw)
    }

    /// Grid samples with a measured depth (0 when not compared).
    pub fn measured_samples(&self) -> usize {
        self.changes.as_ref().map_or(0, |c| c.measured)
    }
}

impl LiveMap {
    /// Where to perceive `frame`: the whole frame on keyframes; else the changed
    /// regions, the regions where the map shows a class of `requested` (the requested
    /// objects and the static objects they live on), and the tentative instances in
    /// view; nothing when all three are empty. Each region is grown to at least
    /// `min_window_side` pixels a side ([`Perceiver::min_window_side`]; 0 = as found).
    pub fn plan(&self, frame: &RgbdFrame, requested: &[String], min_window_side: u32) -> GatePlan {
        self.plan_in_world(&self.in_world(frame), requested, min_window_side)
    }

    /// [`LiveMap::plan`] of a frame posed in the map's world frame.
    fn plan_in_world(
        &self,
        frame: &RgbdFrame,
        requested: &[String],
        min_window_side: u32,
    ) -> GatePlan {
        let gate = &self.config.gate;
        if self.frames.is_multiple_of(gate.keyframe_every as usize) || self.tree.is_empty() {
            return GatePlan {
                path: PerceptionPath::Whole,
                regions: Vec::new(),
                changes: None,
            };
        }
        let c = changes(
            &self.tree,
            frame,
            gate,
            self.config.fusion.cloud.max_depth_m,
        );
        let (w, h) = frame.depth.size();
        let mut boxes = c.boxes.clone();
        // The requested objects' regions, from the map's labels in this view.
        let ids: Vec<u16> = requested
            .iter()
            .filter_map(|name| self.classes.id(name))
            .collect();
        if !ids.is_empty() {
            let pose = frame.world_from_camera.unwrap_or_default();
            let view = render_expected(
                &self.tree,
                &frame.intrinsics,
                &pose,
                gate.stride,
                self.config.fusion.cloud.max_depth_m,
            );
            let mask: Vec<bool> = view.labels.iter().map(|l| ids.contains(l)).collect();
            let (gw, gh) = (view.width as usize, view.height as usize);
            for (i0, j0, i1, j1) in regions(&mask, gw, gh, 1) {
                boxes.push(grid_box(i0, j0, i1, j1, gate.stride, gate.margin_px, w, h));
            }
        }
        // Tentative instances, until they are confirmed; live ones coming into view
        // or under a change test (`Instance::needs_perception`).
        let coder = *self.tree.coder();
        for inst in self
            .instances
            .iter()
            .filter(|i| i.needs_perception(self.frames))
        {
            let cells: Vec<OcTreeKey> = inst.leaf_keys().collect();
            if let Some(b) = cells_box(frame, &coder, &cells, gate.margin_px) {
                boxes.push(b);
            }
        }
        let mut boxes = merge_boxes(
            boxes
                .iter()
                .map(|b| grow_to(b, min_window_side, w, h))
                .collect(),
        );
        if gate.max_regions > 0 && boxes.len() > gate.max_regions {
            boxes = vec![boxes.iter().skip(1).fold(boxes[0], |a, b| a.union(b))];
        }
        let covered = covered_px(&boxes, w, h) as f64 / (w as f64 * h as f64).max(1.0);
        let (path, regions) = if covered > gate.max_region_fraction {
            (PerceptionPath::Whole, Vec::new())
        } else if boxes.is_empty() {
            (PerceptionPath::GeometryOnly, boxes)
        } else {
            (PerceptionPath::Regions, boxes)
        };
        GatePlan {
            path,
            regions,
            changes: Some(c),
        }
    }

    /// One frame with gated perception: [`LiveMap::plan`], `perceiver` on the plan's
    /// regions (all of `classes`; it gets `frame` as it came, posed in the poses'
    /// frame), then [`LiveMap::process`].
    pub fn step(
        &mut self,
        frame: &RgbdFrame,
        perceiver: &dyn Perceiver,
        classes: &[String],
        requested: &[String],
    ) -> Result<(FrameReport, FrameCost), LiveError> {
        let t0 = Instant::now();
        let index = self.frames;
        let posed = self.in_world(frame);
        let plan = self.plan_in_world(&posed, requested, perceiver.min_window_side());
        let gate_ms = t0.elapsed().as_secs_f64() * 1e3;
        let (w, h) = frame.depth.size();
        let t1 = Instant::now();
        // The pixels the perceiver examined (its `Perception::examined`: the regions'
        // windows), empty unless regions were perceived.
        let (objects, examined) = match plan.path {
            PerceptionPath::Whole => (perceiver.perceive(frame, classes, None)?.objects, None),
            PerceptionPath::Regions => {
                let p = perceiver.perceive(frame, classes, Some(&plan.regions))?;
                (p.objects, Some(p.examined))
            }
            PerceptionPath::GeometryOnly => (Vec::new(), None),
        };
        let perception_ms = t1.elapsed().as_secs_f64() * 1e3;
        let t2 = Instant::now();
        let covered: &[bool] = examined.as_ref().map_or(&[], |m| m.pixels());
        let perceived_px = match plan.path {
            PerceptionPath::Whole => (w * h) as usize,
            _ => covered.iter().filter(|&&p| p).count(),
        };
        let perceived = match plan.path {
            PerceptionPath::Whole => Perceived::Whole,
            PerceptionPath::Regions => Perceived::Pixels(covered),
            PerceptionPath::GeometryOnly => Perceived::Nowhere,
        };
        // What changed outside the perceived pixels waits to be perceived.
        let deferred = match (plan.path, &plan.changes) {
            (PerceptionPath::Regions | PerceptionPath::GeometryOnly, Some(c)) => unexplained_mask(
                &c.changed_before_cleanup,
                c.grid,
                self.config.gate.stride,
                (!covered.is_empty()).then_some(covered),
                w,
                h,
            ),
            _ => Vec::new(),
        };
        let report = self.fuse(&posed, &objects, perceived, &deferred)?;
        let fusion_ms = t2.elapsed().as_secs_f64() * 1e3;
        let cost = FrameCost {
            frame: index,
            path: plan.path,
            perceived_px,
            frame_px: (w * h) as usize,
            regions: plan.regions.len(),
            changed_samples: plan.changed_samples(),
            measured_samples: plan.measured_samples(),
            gate_ms,
            perception_ms,
            fusion_ms,
            total_ms: t0.elapsed().as_secs_f64() * 1e3,
        };
        tracing::debug!(?cost, "live frame cost");
        Ok((report, cost))
    }
}

#[cfg(test)]
mod tests {
    use semcell_core::{Image, Intrinsics, Pose};

    use super::*;
    use crate::LiveConfig;

    /// A 160x120 view of a wall 1.5 m away, with `patches` (x0, y0, side) 0.5 m nearer.
    fn wall(patches: &[(u32, u32, u32)]) -> RgbdFrame {
        let mut depth = Image::filled(160, 120, 1500u16);
        for &(x0, y0, side) in patches {
            for y in y0..y0 + side {
                for x in x0..x0 + side {
                    depth.set(x, y, 1000);
                }
            }
        }
        let k = Intrinsics::new(120.0, 120.0, 79.5, 59.5, 160, 120);
        RgbdFrame::new(Image::filled(160, 120, [90u8; 3]), depth, 1000.0, k, "wall")
            .unwrap()
            .with_pose(Pose::IDENTITY)
    }

    /// Two changed patches far apart are two regions, and two detector runs (with
    /// `max_regions` 0, no limit, the default, and with 2); with 1 they are one region,
    /// their bounding box, which holds both; still the regions path (the box is under
    /// half the frame).
    #[test]
    fn more_regions_than_max_regions_become_their_bounding_box() {
        let plan = |max_regions: usize| {
            let mut config = LiveConfig::default();
            config.gate.keyframe_every = 100;
            config.gate.max_regions = max_regions;
            let mut map = LiveMap::new(config).unwrap();
            map.process(&wall(&[]), &[]).unwrap();
            map.plan(&wall(&[(20, 20, 16), (120, 30, 16)]), &[], 0)
        };
        assert_eq!(plan(0).regions.len(), 2);
        let two = plan(2);
        assert_eq!(two.path, PerceptionPath::Regions);
        assert_eq!(two.regions.len(), 2, "{:?}", two.regions);
        let one = plan(1);
        assert_eq!(one.path, PerceptionPath::Regions);
        assert_eq!(one.regions.len(), 1, "{:?}", one.regions);
        let b = one.regions[0];
        for r in &two.regions {
            assert!(b.x0 <= r.x0 && b.y0 <= r.y0 && b.x1 >= r.x1 && b.y1 >= r.y1);
        }
        assert!(
            b.x0 < 20.0 && b.x1 > 136.0 && b.y0 < 20.0 && b.y1 > 46.0,
            "{b:?}"
        );
    }

    /// A perceiver's smallest window grows each region to it: the two patches' regions
    /// (16 pixels and the 12-pixel margins: 40-44 a side) become 64 a side; with 90
    /// they would cover more than half the 160x120 frame together, so the frame is
    /// perceived whole.
    #[test]
    fn regions_grow_to_the_perceiver_s_smallest_window() {
        let plan = |min_side: u32| {
            let mut config = LiveConfig::default();
            config.gate.keyframe_every = 100;
            let mut map = LiveMap::new(config).unwrap();
            map.process(&wall(&[]), &[]).unwrap();
            map.plan(&wall(&[(20, 20, 16), (120, 30, 16)]), &[], min_side)
        };
        let small = plan(0);
        assert!(small
            .regions
            .iter()
            .all(|r| r.width() < 50.0 && r.height() < 50.0));
        let grown = plan(64);
        assert_eq!(grown.path, PerceptionPath::Regions);
        assert_eq!(grown.regions.len(), 2, "{:?}", grown.regions);
        for (g, s) in grown.regions.iter().zip(&small.regions) {
            assert!(g.width() >= 64.0 && g.height() >= 64.0, "{g:?}");
            assert!(g.x0 <= s.x0 && g.y0 <= s.y0 && g.x1 >= s.x1 && g.y1 >= s.y1);
        }
        assert_eq!(plan(90).path, PerceptionPath::Whole);
    }
}
