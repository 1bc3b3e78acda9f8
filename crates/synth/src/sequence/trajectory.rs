//! The camera trajectory of a sequence: lap after lap, a visit to each table in turn,
//! each visit an arc of `visit_frames` views around the table on the side facing the
//! room centre, looking at the table top from about 1.4 m.
//!
//! # Coordinate system
//! Poses are `world_from_camera` (camera x right, y down, z forward; world z up).
//!
//! # Units
//! Metres, radians.

use semcell_core::glam::DVec3;
use semcell_core::Pose;

use super::super::camera::look_at;
use super::super::scene::Scene;
use super::super::tools::TABLE;
use super::SequenceConfig;

/// Horizontal distance of the camera from the table centre, metres.
const DISTANCE_M: f64 = 1.1;
/// Camera height above the table top, metres.
const HEIGHT_M: f64 = 0.85;
/// Half the arc a visit sweeps, radians.
const HALF_ARC: f64 = 0.9;

/// The ids of the tables, in id order.
pub(super) fn tables(scene: &Scene) -> Vec<u16> {
    scene
        .objects
        .iter()
        .filter(|o| o.class == TABLE && !o.supports.is_empty())
        .map(|o| o.id)
        .collect()
}

/// The table visit `v` looks at.
pub(super) fn table_of_visit(tables: &[u16], visit: usize) -> u16 {
    tables[visit % tables.len()]
}

/// One pose per frame.
pub(super) fn plan(scene: &Scene, config: &SequenceConfig) -> Vec<Pose> {
    let tables = tables(scene);
    let half = config.cell.room_half_m;
    let mut poses = Vec::with_capacity(config.frames());
    for i in 0..config.frames() {
        let visit = i / config.visit_frames;
        let j = i % config.visit_frames;
        let id = table_of_visit(&tables, visit);
        let Some(top) = scene.object(id).map(|t| t.supports[0]) else {
            continue;
        };
        let c = top.world_from_surface.translation;
        // Face the room centre; sweep the arc one way on even laps, back on odd ones.
        let to_centre = DVec3::new(-c.x, -c.y, 0.0)
            .try_normalize()
            .unwrap_or(DVec3::X);
        let lap = visit / tables.len();
        let s = j as f64 / (config.visit_frames - 1) as f64;
        let s = if lap.is_multiple_of(2) { s } else { 1.0 - s };
        let azimuth = to_centre.y.atan2(to_centre.x) + HALF_ARC * (2.0 * s - 1.0);
        let mut eye = c + DVec3::new(azimuth.cos(), azimuth.sin(), 0.0) * DISTANCE_M;
        eye.x = eye.x.clamp(-half + 0.3, half - 0.3);
        eye.y = eye.y.clamp(-half + 0.3, half - 0.3);
        eye.z = c.z + HEIGHT_M;
        let target = c + DVec3::new(0.0, 0.0, 0.03);
        poses.push(look_at(eye, target).unwrap_or(Pose::from_translation(eye)));
    }
    poses
}
