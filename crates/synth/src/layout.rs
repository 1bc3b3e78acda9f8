//! The procedural layout: floor and walls, tables in the room, shelves against the
//! walls, chairs beside the tables, then the tools on the static objects that the
//! ontology relates them to. Every draw comes from the config's seed.
//!
//! # Coordinate system
//! World frame: z up, floor at z = 0, the room spans `[-room_half_m, room_half_m]` in
//! x and y.

use semcell_core::glam::{DVec2, DVec3};
use semcell_core::rng::SplitMix64;
use semcell_core::{Aabb, ClassTable, Pose};
use semcell_ontology::Ontology;

use super::furniture::{self, Built};
use super::placement::{choose_ontology, place_tools};
use super::scene::{pose_yaw, ObjectKind, Scene, SceneObject};
use super::tools::{CHAIR, SHELF, TABLE, TOOLS};
use super::{SynthConfig, SynthError};

/// Class names in id order (ids 1..): structure, statics, then every tool class. The
/// table is fixed for all seeds, so class ids agree between cells.
pub fn class_names() -> Vec<&'static str> {
    let mut names = vec!["floor", "wall", TABLE, SHELF, CHAIR];
    names.extend(TOOLS.iter().map(|t| t.class));
    names
}

/// The class table every synthetic cell uses.
pub fn class_table() -> ClassTable {
    ClassTable::from_names(class_names())
}

/// The class of the person who walks through a sequence.
pub const PERSON: &str = "person";
/// The class of the box that hides a tool for a while in a sequence.
pub const BOX: &str = "box";

/// The class table of a sequence: [`class_names`], then [`PERSON`] and [`BOX`] (so
/// every class id of [`class_table`] keeps its value).
pub fn sequence_class_table() -> ClassTable {
    let mut names = class_names();
    names.extend([PERSON, BOX]);
    ClassTable::from_names(names)
}

/// The scene and the ontology its tools follow.
pub struct Layout {
    /// All objects.
    pub scene: Scene,
    /// Relations of the tool classes present to their static classes.
    pub ontology: Ontology,
}

/// Builds the layout for `config` (already validated).
pub fn build(config: &SynthConfig, classes: &ClassTable) -> Result<Layout, SynthError> {
    let seed = config.seed;
    let fail = |message: String| SynthError::Layout { seed, message };
    let class_id = |name: &str| classes.id(name).unwrap_or(0);
    let half = config.room_half_m;
    let mut scene = Scene::default();
    let add = |scene: &mut Scene, class: &str, kind, pose: Pose, built: Built| {
        let mut o = SceneObject::new(0, class, class_id(class), kind, pose, built.parts);
        o.supports = built
            .supports
            .into_iter()
            .map(|mut s| {
                s.world_from_surface = pose * s.world_from_surface;
                s
            })
            .collect();
        scene.push(o)
    };
    let structure = |parts| Built {
        parts,
        supports: Vec::new(),
    };
    add(
        &mut scene,
        "floor",
        ObjectKind::Structure,
        Pose::IDENTITY,
        structure(furniture::floor(half + 0.2)),
    );
    if config.walls {
        add(
            &mut scene,
            "wall",
            ObjectKind::Structure,
            Pose::IDENTITY,
            structure(furniture::walls(half, 2.6)),
        );
    }

    let mut rng = SplitMix64::stream(seed, 1);
    // Footprints (world xy boxes) so far: grown by the free space each object wants
    // around it (`taken`, for tables and shelves), and as they are (`bodies`, for the
    // chairs that stand in a table's free space).
    let mut taken: Vec<Aabb> = Vec::new();
    let mut bodies: Vec<Aabb> = Vec::new();
    let fits = |taken: &[Aabb], b: &Aabb| {
        b.min.x >= -half
            && b.max.x <= half
            && b.min.y >= -half
            && b.max.y <= half
            && taken.iter().all(|t| !overlap_xy(t, b))
    };
    for i in 0..config.tables {
        let built = furniture::table(&mut rng);
        let placed = (0..500).find_map(|_| {
            let c = DVec3::new(
                rng.uniform(-half + 1.0, half - 1.0),
                rng.uniform(-half + 1.0, half - 1.0),
                0.0,
            );
            let pose = pose_yaw(c, rng.uniform(0.0, std::f64::consts::PI));
            let b = footprint(&built, &pose, 0.6);
            fits(&taken, &b).then_some((pose, b))
        });
        let (pose, b) = placed
            .ok_or_else(|| fail(format!("no room for table {} of {}", i + 1, config.tables)))?;
        taken.push(b);
        bodies.push(footprint(&built, &pose, 0.0));
        add(&mut scene, TABLE, ObjectKind::Static, pose, built);
    }
    for i in 0..config.shelves {
        let built = furniture::shelf(&mut rng);
        let depth = built.parts[0].aabb_in(&Pose::IDENTITY).size().y;
        let placed = (0..500).find_map(|_| {
            // Back against one of the four walls; local +y points at the wall.
            let side = rng.range(0, 3);
            let yaw = [
                0.0,
                std::f64::consts::PI,
                -std::f64::consts::FRAC_PI_2,
                std::f64::consts::FRAC_PI_2,
            ][side];
            let along = rng.uniform(-half + 0.8, half - 0.8);
            let off = half - depth / 2.0 - 0.01;
            let c = [
                DVec3::new(along, off, 0.0),
                DVec3::new(along, -off, 0.0),
                DVec3::new(off, along, 0.0),
                DVec3::new(-off, along, 0.0),
            ][side];
            let pose = pose_yaw(c, yaw);
            // Free floor in front of it (for the cameras), clipped to the room.
            let room = clip(&footprint(&built, &pose, 0.8), half);
            fits(&taken, &room).then_some((pose, room))
        });
        let (pose, b) = placed
            .ok_or_else(|| fail(format!("no room for shelf {} of {}", i + 1, config.shelves)))?;
        taken.push(b);
        bodies.push(footprint(&built, &pose, 0.0));
        add(&mut scene, SHELF, ObjectKind::Static, pose, built);
    }
    let tables: Vec<u16> = scene
        .objects
        .iter()
        .filter(|o| o.class == TABLE)
        .map(|o| o.id)
        .collect();
    for i in 0..config.chairs {
        let built = furniture::chair(&mut rng);
        let placed = (0..500).find_map(|_| {
            let pose = if tables.is_empty() {
                let c = DVec3::new(
                    rng.uniform(-half + 0.5, half - 0.5),
                    rng.uniform(-half + 0.5, half - 0.5),
                    0.0,
                );
                pose_yaw(c, rng.uniform(0.0, std::f64::consts::TAU))
            } else {
                // Beside a table, facing it (the chair's front is its local -y).
                let t = scene.object(*rng.pick(&tables))?;
                let top = &t.supports[0];
                let side = rng.range(0, 3);
                let (n, along_half, out) = match side {
                    0 => (DVec2::new(0.0, -1.0), top.half_extent.x, top.half_extent.y),
                    1 => (DVec2::new(0.0, 1.0), top.half_extent.x, top.half_extent.y),
                    2 => (DVec2::new(-1.0, 0.0), top.half_extent.y, top.half_extent.x),
                    _ => (DVec2::new(1.0, 0.0), top.half_extent.y, top.half_extent.x),
                };
                let along = rng.uniform(-along_half * 0.6, along_half * 0.6);
                let dist = out + rng.uniform(0.3, 0.45);
                let local = n * dist + n.perp() * along;
                let c = t.world_from_object * DVec3::new(local.x, local.y, 0.0);
                let out_world = t
                    .world_from_object
                    .transform_vector(DVec3::new(n.x, n.y, 0.0));
                // Local -y must point back at the table: local +y along the outward normal.
                let yaw = out_world.y.atan2(out_world.x) - std::f64::consts::FRAC_PI_2;
                pose_yaw(DVec3::new(c.x, c.y, 0.0), yaw + rng.uniform(-0.3, 0.3))
            };
            let b = footprint(&built, &pose, 0.05);
            fits(&bodies, &b).then_some((pose, b))
        });
        let (pose, b) = placed
            .ok_or_else(|| fail(format!("no room for chair {} of {}", i + 1, config.chairs)))?;
        taken.push(b);
        bodies.push(b);
        add(&mut scene, CHAIR, ObjectKind::Static, pose, built);
    }

    let (ontology, specs) = choose_ontology(&scene, seed)?;
    place_tools(&mut scene, config, &ontology, &specs, classes)?;
    let mut ontology = ontology;
    // Only the tool classes that made it into the scene.
    for spec in &specs {
        if !scene.objects.iter().any(|o| o.class == spec.class) {
            ontology.remove(spec.class);
        }
    }
    Ok(Layout { scene, ontology })
}

/// World xy footprint of a built object at `pose`, grown by `margin` on every side.
fn footprint(built: &Built, pose: &Pose, margin: f64) -> Aabb {
    let o = SceneObject::new(0, "", 0, ObjectKind::Static, *pose, built.parts.clone());
    grow_xy(&o.aabb_world(), margin)
}

pub(super) fn grow_xy(b: &Aabb, m: f64) -> Aabb {
    Aabb::new(b.min - DVec3::new(m, m, 0.0), b.max + DVec3::new(m, m, 0.0))
}

fn clip(b: &Aabb, half: f64) -> Aabb {
    let lim = DVec3::new(half, half, f64::INFINITY);
    Aabb::new(b.min.max(-lim), b.max.min(lim))
}

pub(super) fn overlap_xy(a: &Aabb, b: &Aabb) -> bool {
    a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y
}
