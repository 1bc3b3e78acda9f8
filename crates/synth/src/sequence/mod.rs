//! Posed sequences of the synthetic cell with scripted events: a camera trajectory that
//! visits the tables again and again, and, between the visits, a tool removed, a tool
//! moved to another table, a tool added, a tool hidden under a box for a while and a
//! person walking past, with the exact truth of every frame (which instances are
//! present, where, and their label images).
//!
//! [`SequenceConfig`] (its `Default` works) -> [`Sequence::generate`] -> [`Sequence`]:
//! the frames (a [`SynthCell`] whose frames are the sequence's views), the
//! [`ScriptedEvent`]s and a [`FrameTruth`] per frame. [`Sequence::write`] writes the
//! cell's 3DMatch-layout folder plus `truth/sequence.json`.
//!
//! Everything is a pure function of the config: the same seed gives the same bytes.
//!
//! # Coordinate system
//! World z up, floor z = 0 (as the cell); poses `world_from_camera`.
//!
//! # Units
//! Metres; time in frames.

mod script;
mod trajectory;
mod write;

use semcell_core::glam::DVec3;
use semcell_core::{Aabb, Pose};
use serde::{Deserialize, Serialize};

use super::{layout, truth, ObjectKind, SynthCell, SynthConfig, SynthError};

pub use write::SEQUENCE_FORMAT;

/// Everything that decides a sequence. The cell's `frames` is ignored: the trajectory
/// has `laps * tables * visit_frames` frames.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SequenceConfig {
    /// The cell (layout, image size, noise). Sequences need two tables or more.
    pub cell: SynthConfig,
    /// Frames the camera spends on one table per visit (an arc around it).
    pub visit_frames: usize,
    /// How many times the camera goes round all tables. Events happen in the second
    /// lap, so at least three laps are needed to see their outcome.
    pub laps: usize,
    /// Frames the box hides its tool (rounded up to whole visits).
    pub occlusion_frames: usize,
}

impl Default for SequenceConfig {
    fn default() -> Self {
        Self {
            cell: SynthConfig {
                width: 320,
                height: 240,
                tables: 2,
                shelves: 0,
                chairs: 0,
                tools: 8,
                shadows: false,
                ..SynthConfig::default()
            },
            visit_frames: 20,
            laps: 4,
            occlusion_frames: 80,
        }
    }
}

impl SequenceConfig {
    /// The default config with another seed.
    pub fn with_seed(seed: u64) -> Self {
        let mut c = Self::default();
        c.cell.seed = seed;
        c
    }

    /// Number of frames the trajectory has.
    pub fn frames(&self) -> usize {
        self.laps * self.cell.tables * self.visit_frames
    }

    /// Checks every value; the error names the field.
    pub fn validate(&self) -> Result<(), SynthError> {
        let bad = |field: &'static str, value: String, reason: &'static str| {
            Err(SynthError::Config {
                field,
                value,
                reason,
            })
        };
        if self.cell.tables < 2 {
            return bad(
                "cell.tables",
                self.cell.tables.to_string(),
                "a sequence moves a tool between tables: at least 2",
            );
        }
        if self.cell.tools < 4 {
            return bad(
                "cell.tools",
                self.cell.tools.to_string(),
                "the events need at least 4 tools",
            );
        }
        if self.visit_frames < 4 {
            return bad("visit_frames", self.visit_frames.to_string(), "at least 4");
        }
        if self.laps < 3 {
            return bad("laps", self.laps.to_string(), "at least 3");
        }
        let cell = SynthConfig {
            frames: self.frames(),
            ..self.cell.clone()
        };
        cell.validate()
    }
}

/// What a scripted event does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EventKind {
    /// The tool is gone from `frame` on.
    Removed,
    /// The tool lies at `to_world` from `frame` on.
    Moved,
    /// The tool appears at `frame`.
    Added,
    /// A box (`cover_id`) covers the tool in `[frame, until)`.
    Occluded,
    /// A person walks past in `[frame, until)`.
    Person,
}

/// One scripted event.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScriptedEvent {
    /// What happens.
    pub kind: EventKind,
    /// The tool's instance id (the person's for [`EventKind::Person`]).
    pub id: u16,
    /// Its class.
    pub class: String,
    /// First frame of the new state.
    pub frame: usize,
    /// First frame after it ends, for events that end.
    pub until: Option<usize>,
    /// The tool's bounds before the event (removed, moved, occluded), world frame.
    pub from_world: Option<Aabb>,
    /// The tool's bounds after the event (moved, added), world frame.
    pub to_world: Option<Aabb>,
    /// The tool's centroid after the event (moved, added), world frame.
    pub to_centroid_world: Option<DVec3>,
    /// The static object it lies on after the event (moved, added).
    pub to_static: Option<u16>,
    /// The covering box's instance id (occluded).
    pub cover_id: Option<u16>,
}

/// An object present in one frame's scene (seen or not).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PresentInstance {
    /// Instance id.
    pub id: u16,
    /// Class name.
    pub class: String,
    /// Structure, static or dynamic.
    pub kind: ObjectKind,
    /// Volume-weighted centroid, world frame.
    pub centroid_world: DVec3,
    /// Exact bounds, world frame.
    pub aabb_world: Aabb,
    /// Pixels showing it in this frame (0 when hidden or out of view).
    pub visible_px: usize,
}

/// The exact truth of one frame of a sequence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameTruth {
    /// Frame name (`frame-000000`).
    pub name: String,
    /// The camera pose.
    pub world_from_camera: Pose,
    /// Every object of the frame's scene except floor and walls, by id.
    pub present: Vec<PresentInstance>,
}

impl FrameTruth {
    /// Object `id` in this frame, if it is present.
    pub fn get(&self, id: u16) -> Option<&PresentInstance> {
        self.present.iter().find(|p| p.id == id)
    }
}

/// A generated sequence: its views, events and truth.
#[derive(Debug, Clone)]
pub struct Sequence {
    /// The config it was generated from.
    pub config: SequenceConfig,
    /// The cell: its scene holds every object that ever appears (the moved tool at
    /// its first place); its frames are the sequence's views, rendered from the
    /// scene's state at each frame. Classes: [`layout::sequence_class_table`].
    pub cell: SynthCell,
    /// The scripted events, in time order.
    pub events: Vec<ScriptedEvent>,
    /// Per-frame truth, one per frame of `cell`.
    pub truth: Vec<FrameTruth>,
}

impl Sequence {
    /// Lays out, scripts and renders the sequence that `config` describes.
    pub fn generate(config: &SequenceConfig) -> Result<Self, SynthError> {
        Self::generate_with_progress(config, |_, _| {})
    }

    /// Like [`Sequence::generate`], calling `progress(done, total)` after each frame.
    pub fn generate_with_progress(
        config: &SequenceConfig,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<Self, SynthError> {
        config.validate()?;
        let cell_config = SynthConfig {
            frames: config.frames(),
            ..config.cell.clone()
        };
        let classes = layout::sequence_class_table();
        let built = layout::build(&cell_config, &classes)?;
        let poses = trajectory::plan(&built.scene, config);
        let script = script::Script::new(built.scene, config, &classes)?;
        let ontology = built.ontology;
        let objects = truth::objects(
            &script.base,
            |c| ontology.task_for(c).map(String::from),
            |c| ontology.static_for(c).map(String::from),
        );
        let mut cell = SynthCell {
            config: cell_config,
            classes,
            scene: script.base.clone(),
            objects,
            frames: Vec::with_capacity(poses.len()),
            ontology,
        };
        let mut frame_truth = Vec::with_capacity(poses.len());
        for (i, pose) in poses.iter().enumerate() {
            let scene = script.scene_at(i);
            let frame = cell.render_scene_view(&scene, pose, i);
            frame_truth.push(FrameTruth {
                name: super::frame_name(i),
                world_from_camera: *pose,
                present: scene
                    .objects
                    .iter()
                    .filter(|o| o.kind != ObjectKind::Structure && !o.primitives.is_empty())
                    .map(|o| PresentInstance {
                        id: o.id,
                        class: o.class.clone(),
                        kind: o.kind,
                        centroid_world: o.centroid_world(),
                        aabb_world: o.aabb_world(),
                        visible_px: frame.visible(o.id).map_or(0, |v| v.pixels),
                    })
                    .collect(),
            });
            cell.frames.push(frame);
            progress(i + 1, poses.len());
        }
        tracing::info!(
            seed = config.cell.seed,
            frames = cell.frames.len(),
            events = script.events.len(),
            "synthetic sequence generated"
        );
        Ok(Self {
            config: config.clone(),
            cell,
            events: script.events,
            truth: frame_truth,
        })
    }

    /// The event of `kind` (each kind happens once).
    pub fn event(&self, kind: EventKind) -> Option<&ScriptedEvent> {
        self.events.iter().find(|e| e.kind == kind)
    }

    /// The tools present in every frame (neither removed, moved nor added), by id.
    pub fn steady_tools(&self) -> Vec<u16> {
        let changed = |id: u16| {
            self.events.iter().any(|e| {
                e.id == id
                    && matches!(
                        e.kind,
                        EventKind::Removed | EventKind::Moved | EventKind::Added
                    )
            })
        };
        self.cell
            .tools()
            .map(|t| t.id)
            .filter(|&id| {
                !changed(id)
                    && self
                        .cell
                        .object(id)
                        .is_some_and(|o| o.class != layout::PERSON && o.class != layout::BOX)
            })
            .collect()
    }

    /// True when the centre of `place_world` is in view in `frame` and not hidden: it
    /// projects into the image, at least 10 % of the image size from the border, and
    /// the exact depth there reaches within `0.1` m of it.
    pub fn place_in_view(&self, place_world: &Aabb, frame: usize) -> bool {
        let Some(f) = self.cell.frames.get(frame) else {
            return false;
        };
        let k = &f.frame.intrinsics;
        let p = f.world_from_camera().inverse() * place_world.center();
        let Some((u, v)) = k.project(p) else {
            return false;
        };
        let (mx, my) = (k.width as f64 * 0.1, k.height as f64 * 0.1);
        if p.z <= 0.0 || u < mx || v < my || u > k.width as f64 - mx || v > k.height as f64 - my {
            return false;
        }
        let raw = f.frame.depth.get(u.round() as u32, v.round() as u32);
        raw > 0 && raw as f64 / f.frame.depth_scale >= p.z - 0.1
    }
}
