//! The synthetic work cell: a procedural room with tables, shelves and chairs, tools on
//! them, rendered by ray casting into RGB-D frames with exact ground truth. It makes the
//! offline and online stages testable against exact answers, and is what `semcell demo`
//! runs on when no real data is at hand.
//!
//! - [`SynthConfig`] (its `Default` works) -> [`SynthCell::generate`] -> [`SynthCell`]:
//!   the frames ([`SynthFrame`]: an [`RgbdFrame`] with pose, class and instance label
//!   images, and the [`VisibleInstance`]s of that view), the objects ([`TruthObject`]:
//!   class, the static object a tool lies on, centroid and box in the world), the
//!   [`ClassTable`] and the [`Ontology`] the tools follow;
//! - [`SynthCell::write`]: a 3DMatch-layout folder (`frame-NNNNNN.color.png`,
//!   `.depth.png` in millimetres, `.pose.txt`, `camera-intrinsics.txt`,
//!   `intrinsics.json`), `ontology.json`, `cell.json` and `truth/` (label PNGs,
//!   `objects.json`, `frames.json`, COCO `coco.json`);
//! - [`SynthCell::render_view`] renders any other pose of the same cell.
//!
//! Everything is a pure function of the config: the same seed gives the same bytes.
//!
//! # Coordinate system
//! World: z up, the floor is z = 0, the room spans `+-room_half_m` in x and y. Camera:
//! x right, y down, z forward; poses are `world_from_camera`. Pixel centres are at
//! integer coordinates, as [`semcell_core::Intrinsics::unproject`] assumes.
//!
//! # Units
//! Metres; raw depth in `depth_scale` units per metre (millimetres by default).
//!
//! ```
//! use semcell_synth::{SynthCell, SynthConfig};
//! let config = SynthConfig { frames: 1, width: 160, height: 120, ..SynthConfig::with_seed(7) };
//! let cell = SynthCell::generate(&config)?;
//! let frame = &cell.frames[0];
//! assert_eq!(frame.frame.depth.size(), (160, 120));
//! for tool in cell.tools() {
//!     // Every tool lies on the static class its ontology relation names.
//!     assert_eq!(tool.parent_class.as_deref(), cell.ontology.static_for(&tool.class));
//! }
//! # Ok::<(), semcell_synth::SynthError>(())
//! ```

mod camera;
mod config;
mod error;
mod furniture;
mod labelled;
mod layout;
mod material;
mod noise;
mod placement;
mod raycast;
mod render;
mod scene;
mod sequence;
mod shape;
mod tools;
mod truth;
mod write;

use semcell_core::{Aabb, BBox, ClassTable, Image, LabelImage, Mask, Pose, RgbdFrame};
use semcell_ontology::Ontology;

pub use camera::look_at;
pub use config::SynthConfig;
pub use error::SynthError;
pub use labelled::{detector_classes, labelled_crop, labelled_views};
pub use layout::{class_names, class_table, sequence_class_table, BOX, PERSON};
pub use material::{Material, Texture};
pub use raycast::{cast, SceneHit};
pub use render::{render, RenderSettings, Rendered, Shading};
pub use scene::{pose_yaw, ObjectKind, Scene, SceneObject, Support};
pub use sequence::{
    EventKind, FrameTruth, PresentInstance, ScriptedEvent, Sequence, SequenceConfig,
    SEQUENCE_FORMAT,
};
pub use shape::{Primitive, Shape};
pub use tools::{CHAIR, SHELF, TABLE};
pub use truth::{project_aabb, TruthObject, VisibleInstance};
pub use write::{CELL_FORMAT, CELL_VERSION};

/// One rendered view with its exact labels.
#[derive(Debug, Clone)]
pub struct SynthFrame {
    /// Colour, raw depth (`depth_scale` units per metre), intrinsics and
    /// `world_from_camera`.
    pub frame: RgbdFrame,
    /// Class id per pixel ([`semcell_core::LABEL_NONE`] where nothing was hit).
    pub class_labels: LabelImage,
    /// Instance id per pixel (0 where nothing was hit), [`TruthObject::id`].
    pub instance_labels: Image<u16>,
    /// The objects this view shows, in instance-id order.
    pub visible: Vec<VisibleInstance>,
}

impl SynthFrame {
    /// How instance `id` appears in this view, if at all.
    pub fn visible(&self, id: u16) -> Option<&VisibleInstance> {
        self.visible.iter().find(|v| v.id == id)
    }

    /// The pixels showing instance `id`.
    pub fn instance_mask(&self, id: u16) -> Mask {
        self.instance_labels.map(|i| i == id)
    }

    /// The camera pose of this view.
    pub fn world_from_camera(&self) -> Pose {
        self.frame.world_from_camera.unwrap_or_default()
    }
}

/// A generated synthetic cell: scene, views and their truth.
#[derive(Debug, Clone)]
pub struct SynthCell {
    /// The config it was generated from.
    pub config: SynthConfig,
    /// Class names and ids (the same for every cell: [`class_table`]).
    pub classes: ClassTable,
    /// The geometry, for rendering more views.
    pub scene: Scene,
    /// Truth of every object, in instance-id order (`objects[i].id == i + 1`).
    pub objects: Vec<TruthObject>,
    /// The rendered views.
    pub frames: Vec<SynthFrame>,
    /// Which static class each tool class lives on, and its task.
    pub ontology: Ontology,
}

impl SynthCell {
    /// Lays out, renders and annotates the cell that `config` describes.
    pub fn generate(config: &SynthConfig) -> Result<Self, SynthError> {
        Self::generate_with_progress(config, |_, _| {})
    }

    /// Like [`SynthCell::generate`], calling `progress(done, total)` after each view is
    /// rendered (for a progress bar).
    pub fn generate_with_progress(
        config: &SynthConfig,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<Self, SynthError> {
        config.validate()?;
        let classes = class_table();
        let built = layout::build(config, &classes)?;
        let ontology = built.ontology;
        let objects = truth::objects(
            &built.scene,
            |c| ontology.task_for(c).map(String::from),
            |c| ontology.static_for(c).map(String::from),
        );
        let mut cell = Self {
            config: config.clone(),
            classes,
            scene: built.scene,
            objects,
            frames: Vec::new(),
            ontology,
        };
        let poses = camera::plan(&cell.scene, config);
        for (i, pose) in poses.iter().enumerate() {
            cell.frames.push(cell.render_view(pose, i));
            progress(i + 1, poses.len());
        }
        tracing::info!(
            seed = config.seed,
            objects = cell.objects.len(),
            frames = cell.frames.len(),
            "synthetic cell generated"
        );
        Ok(cell)
    }

    /// Renders the view from `world_from_camera` with the cell's intrinsics; `index`
    /// names it `frame-<index>` and selects its noise stream.
    pub fn render_view(&self, world_from_camera: &Pose, index: usize) -> SynthFrame {
        self.render_scene_view(&self.scene, world_from_camera, index)
    }

    /// Like [`SynthCell::render_view`] but of another state of the cell's scene (a
    /// sequence moves, adds and removes objects; instance ids stay those of `scene`).
    pub fn render_scene_view(
        &self,
        scene: &Scene,
        world_from_camera: &Pose,
        index: usize,
    ) -> SynthFrame {
        let k = self.config.intrinsics();
        let settings = RenderSettings {
            depth_scale: self.config.depth_scale,
            max_depth_m: self.config.max_depth_m,
            depth_noise_m: self.config.depth_noise_m,
            seed: self.config.seed,
            frame_index: index as u64,
            shading: Shading::Lit {
                light_world: semcell_core::glam::DVec3::new(0.4, -0.6, 2.9),
                shadows: self.config.shadows,
            },
        };
        let rendered = render(scene, &k, world_from_camera, &settings);
        let visible = truth::visible(scene, &rendered, &k, world_from_camera);
        let frame = RgbdFrame::new(
            rendered.color,
            rendered.depth,
            self.config.depth_scale,
            k,
            frame_name(index),
        )
        .expect("renderer output matches the validated intrinsics")
        .with_pose(*world_from_camera);
        SynthFrame {
            frame,
            class_labels: rendered.class_labels,
            instance_labels: rendered.instance_labels,
            visible,
        }
    }

    /// Where object `id` is in view `frame`, occluded or not: its exact camera-frame
    /// box, and the image box that contains that box's projection (`None` when part of
    /// it is behind the camera or it is outside the image). `None` for an unknown id or
    /// frame.
    pub fn project(&self, id: u16, frame: usize) -> Option<(Aabb, Option<BBox>)> {
        let object = self.scene.object(id)?;
        let f = self.frames.get(frame)?;
        let aabb_camera = object.aabb_in(&f.world_from_camera().inverse());
        Some((aabb_camera, project_aabb(&aabb_camera, &f.frame.intrinsics)))
    }

    /// The truth of instance `id`.
    pub fn object(&self, id: u16) -> Option<&TruthObject> {
        self.objects.iter().find(|o| o.id == id)
    }

    /// The dynamic objects (tools and parts).
    pub fn tools(&self) -> impl Iterator<Item = &TruthObject> {
        self.objects
            .iter()
            .filter(|o| o.kind == ObjectKind::Dynamic)
    }

    /// The static objects (tables, shelves, chairs).
    pub fn statics(&self) -> impl Iterator<Item = &TruthObject> {
        self.objects.iter().filter(|o| o.kind == ObjectKind::Static)
    }
}

/// The name of view `index`: `frame-000000`, as in the 3DMatch layout.
pub fn frame_name(index: usize) -> String {
    format!("frame-{index:06}")
}
