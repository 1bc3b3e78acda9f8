//! The events of a sequence and the scene's state at each frame.
//!
//! The tool placed last is held back and added; three other tools on tables are
//! removed, moved to another table and covered by a box. Each change happens at the
//! start of a visit to another table than the tool's, so the camera comes back to see
//! its outcome; the person walks behind the table of the last lap's first visit.
//!
//! # Coordinate system
//! World frame, z up.
//!
//! # Units
//! Metres, frames.

use semcell_core::glam::DVec3;
use semcell_core::rng::SplitMix64;
use semcell_core::{Aabb, ClassTable, Pose};

use super::super::furniture::cuboid;
use super::super::layout::{grow_xy, overlap_xy, BOX, PERSON};
use super::super::material::Material;
use super::super::scene::{pose_yaw, ObjectKind, Scene, SceneObject};
use super::super::shape::{Primitive, Shape};
use super::trajectory::{table_of_visit, tables};
use super::{EventKind, ScriptedEvent, SequenceConfig, SynthError};

/// How one object's presence varies over the frames.
enum Variant {
    /// Gone from frame `at` on.
    RemovedAt(usize),
    /// Replaced by the object (same id) from frame `at` on.
    MovedAt(usize, SceneObject),
    /// Present from frame `at` on.
    AddedAt(usize),
    /// Present in `[from, until)`.
    During(usize, usize),
    /// Present in `[from, until)`, walking from `start` to `end` (world, on the floor).
    Walking(usize, usize, DVec3, DVec3, Vec<Primitive>),
}

/// The scripted sequence: every object that ever appears, and how each varies.
pub(super) struct Script {
    /// The scene with every object at its first state.
    pub base: Scene,
    /// The events, in time order.
    pub events: Vec<ScriptedEvent>,
    variants: Vec<(u16, Variant)>,
}

impl Script {
    /// Scripts the events on the laid-out `scene` (its last tool is the added one).
    pub fn new(
        mut scene: Scene,
        config: &SequenceConfig,
        classes: &ClassTable,
    ) -> Result<Self, SynthError> {
        let seed = config.cell.seed;
        let fail = |message: String| SynthError::Layout { seed, message };
        let mut rng = SplitMix64::stream(seed, 7);
        let tables = tables(&scene);
        let host_of = |o: &SceneObject| o.resting_on.map(|(h, _)| h);
        let mut on_tables: Vec<u16> = scene
            .objects
            .iter()
            .filter(|o| o.kind == ObjectKind::Dynamic)
            .filter(|o| host_of(o).is_some_and(|h| tables.contains(&h)))
            .map(|o| o.id)
            .collect();
        let added = on_tables
            .pop()
            .ok_or_else(|| fail("no tool on a table to add".into()))?;
        if on_tables.len() < 3 {
            return Err(fail(format!(
                "{} tools on tables; the events need 4",
                on_tables.len() + 1
            )));
        }
        rng.shuffle(&mut on_tables);
        let (removed, moved, covered) = (on_tables[0], on_tables[1], on_tables[2]);
        let v = config.visit_frames;
        let n = tables.len();
        let hosts: Vec<(u16, u16)> = scene
            .objects
            .iter()
            .filter_map(|o| Some((o.id, host_of(o)?)))
            .collect();
        let table = |id: u16| hosts.iter().find(|h| h.0 == id).map_or(0, |h| h.1);
        // First visit at or after `from` that looks at another table than `avoid`.
        let visit_away = |from: usize, avoid: u16| {
            (from..)
                .find(|&k| table_of_visit(&tables, k) != avoid)
                .unwrap_or(from)
        };
        let mut variants = Vec::new();
        let mut events = Vec::new();
        let object = |scene: &Scene, id: u16| {
            scene
                .object(id)
                .cloned()
                .ok_or_else(|| fail(format!("no object {id}")))
        };

        // Covered by a box for at least `occlusion_frames`.
        let c = object(&scene, covered)?;
        let start = visit_away(1, table(covered)) * v;
        let until = visit_away(
            (start + config.occlusion_frames).div_ceil(v),
            table(covered),
        ) * v;
        let b = c.aabb_world();
        let cover = SceneObject::new(
            0,
            BOX,
            classes.id(BOX).unwrap_or(0),
            ObjectKind::Dynamic,
            Pose::IDENTITY,
            vec![Primitive::aligned_box(
                DVec3::new(b.min.x - 0.03, b.min.y - 0.03, b.min.z),
                DVec3::new(b.max.x + 0.03, b.max.y + 0.03, b.max.z + 0.04),
                Material::plain([0.66, 0.5, 0.32]),
            )],
        );
        let cover_id = scene.push(cover);
        variants.push((cover_id, Variant::During(start, until)));
        let mut e = event(EventKind::Occluded, &c, start, Some(until), Some(b), None);
        e.cover_id = Some(cover_id);
        events.push(e);

        // Removed.
        let r = object(&scene, removed)?;
        let at = visit_away(n, table(removed)) * v;
        variants.push((removed, Variant::RemovedAt(at)));
        events.push(event(
            EventKind::Removed,
            &r,
            at,
            None,
            Some(r.aabb_world()),
            None,
        ));

        // Moved to another table.
        let m = object(&scene, moved)?;
        let from_table = table(moved);
        let others: Vec<u16> = tables
            .iter()
            .copied()
            .filter(|&t| t != from_table)
            .collect();
        let to_table = *rng.pick(&others);
        let at = visit_away(n, from_table) * v;
        let there = new_place(&scene, &m, to_table, &mut rng).ok_or_else(|| {
            fail(format!(
                "no free place for tool {moved} on table {to_table}"
            ))
        })?;
        let mut e = event(
            EventKind::Moved,
            &m,
            at,
            None,
            Some(m.aabb_world()),
            Some(&there),
        );
        e.to_static = Some(to_table);
        events.push(e);
        variants.push((moved, Variant::MovedAt(at, there)));

        // Added.
        let a = object(&scene, added)?;
        let at = visit_away(n, table(added)) * v;
        let mut e = event(EventKind::Added, &a, at, None, None, Some(&a));
        e.to_static = Some(table(added));
        events.push(e);
        variants.push((added, Variant::AddedAt(at)));

        // A person walks behind the table of the last lap's first visit.
        let visit = (config.laps - 1) * n;
        let (from, until) = (visit * v, (visit + 1) * v);
        let t = scene
            .object(table_of_visit(&tables, visit))
            .ok_or_else(|| fail("no table".into()))?;
        let top = t.supports[0];
        let c = top.world_from_surface.translation;
        let away = DVec3::new(c.x, c.y, 0.0)
            .try_normalize()
            .unwrap_or(-DVec3::X);
        let side = DVec3::new(-away.y, away.x, 0.0);
        let behind = DVec3::new(c.x, c.y, 0.0) + away * (top.half_extent.max_element() + 0.45);
        let half = config.cell.room_half_m - 0.25;
        let clamp = |p: DVec3| DVec3::new(p.x.clamp(-half, half), p.y.clamp(-half, half), 0.0);
        let (p0, p1) = (clamp(behind - side * 1.3), clamp(behind + side * 1.3));
        let parts = person_parts();
        let person = SceneObject::new(
            0,
            PERSON,
            classes.id(PERSON).unwrap_or(0),
            ObjectKind::Dynamic,
            Pose::from_translation(p0),
            parts.clone(),
        );
        let person_id = scene.push(person);
        let p = scene
            .object(person_id)
            .cloned()
            .ok_or_else(|| fail("no person".into()))?;
        events.push(event(EventKind::Person, &p, from, Some(until), None, None));
        variants.push((person_id, Variant::Walking(from, until, p0, p1, parts)));

        events.sort_by_key(|e| (e.frame, e.id));
        Ok(Self {
            base: scene,
            events,
            variants,
        })
    }

    /// The scene as it is in frame `i`.
    pub fn scene_at(&self, i: usize) -> Scene {
        let mut scene = self.base.clone();
        for (id, variant) in &self.variants {
            let Some(slot) = scene.objects.get_mut(*id as usize - 1) else {
                continue;
            };
            match variant {
                Variant::RemovedAt(at) if i >= *at => *slot = emptied(slot),
                Variant::MovedAt(at, there) if i >= *at => *slot = there.clone(),
                Variant::AddedAt(at) if i < *at => *slot = emptied(slot),
                Variant::During(from, until) if !(*from..*until).contains(&i) => {
                    *slot = emptied(slot)
                }
                Variant::Walking(from, until, p0, p1, parts) => {
                    if (*from..*until).contains(&i) {
                        let s = (i - from) as f64 / (until - from - 1).max(1) as f64;
                        let pose = Pose::from_translation(p0.lerp(*p1, s));
                        *slot = SceneObject::new(
                            slot.id,
                            &slot.class,
                            slot.class_id,
                            slot.kind,
                            pose,
                            parts.clone(),
                        );
                    } else {
                        *slot = emptied(slot);
                    }
                }
                _ => {}
            }
        }
        scene
    }
}

fn event(
    kind: EventKind,
    o: &SceneObject,
    frame: usize,
    until: Option<usize>,
    from_world: Option<Aabb>,
    to: Option<&SceneObject>,
) -> ScriptedEvent {
    ScriptedEvent {
        kind,
        id: o.id,
        class: o.class.clone(),
        frame,
        until,
        from_world,
        to_world: to.map(|t| t.aabb_world()),
        to_centroid_world: to.map(|t| t.centroid_world()),
        to_static: None,
        cover_id: None,
    }
}

/// The object with the same id and class but no solids (absent from the frame).
fn emptied(o: &SceneObject) -> SceneObject {
    SceneObject::new(
        o.id,
        &o.class,
        o.class_id,
        o.kind,
        o.world_from_object,
        Vec::new(),
    )
}

/// A standing person: a body and a head, 1.7 m tall, object frame on the floor.
fn person_parts() -> Vec<Primitive> {
    let cloth = Material::plain([0.2, 0.25, 0.45]);
    let skin = Material::plain([0.85, 0.66, 0.55]);
    let body = Primitive::new(
        Shape::Cylinder {
            radius: 0.18,
            half_height: 0.725,
        },
        Pose::from_translation(DVec3::new(0.0, 0.0, 0.725)),
        cloth,
    );
    vec![
        body,
        cuboid(
            DVec3::new(0.0, 0.0, 1.575),
            DVec3::new(0.09, 0.1, 0.125),
            skin,
        ),
    ]
}

/// The same tool lying at a free spot of the top of table `host`.
fn new_place(
    scene: &Scene,
    tool: &SceneObject,
    host: u16,
    rng: &mut SplitMix64,
) -> Option<SceneObject> {
    let table = scene.object(host)?;
    let top = *table.supports.first()?;
    let object_from_world = tool.world_from_object.inverse();
    let parts: Vec<Primitive> = tool
        .primitives
        .iter()
        .map(|p| {
            let mut p = p.clone();
            p.world_from_local = object_from_world * p.world_from_local;
            p
        })
        .collect();
    let taken: Vec<Aabb> = scene
        .objects
        .iter()
        .filter(|o| o.kind == ObjectKind::Dynamic && o.resting_on.is_some_and(|(h, _)| h == host))
        .map(|o| grow_xy(&o.aabb_world(), 0.05))
        .collect();
    let h = top.half_extent;
    for _ in 0..400 {
        let local = pose_yaw(
            DVec3::new(
                rng.uniform(-h.x, h.x) * 0.8,
                rng.uniform(-h.y, h.y) * 0.8,
                0.0,
            ),
            rng.uniform(0.0, std::f64::consts::TAU),
        );
        let pose = top.world_from_surface * local;
        let mut o = SceneObject::new(
            tool.id,
            &tool.class,
            tool.class_id,
            tool.kind,
            pose,
            parts.clone(),
        );
        let b = o.aabb_world();
        let inside = top.holds(DVec3::new(b.min.x, b.min.y, b.min.z), -0.03, 0.01)
            && top.holds(DVec3::new(b.max.x, b.max.y, b.min.z), -0.03, 0.01)
            && top.holds(DVec3::new(b.min.x, b.max.y, b.min.z), -0.03, 0.01)
            && top.holds(DVec3::new(b.max.x, b.min.y, b.min.z), -0.03, 0.01);
        if inside && taken.iter().all(|t| !overlap_xy(t, &b)) {
            o.resting_on = Some((host, 0));
            return Some(o);
        }
    }
    None
}
