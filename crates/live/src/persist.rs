//! The live map in a folder, written atomically ([`semcell_io::atomic_dir`]):
//!
//! | file | what |
//! |---|---|
//! | `map.semcell` | the exact fused map ([`semcell_map::fusion::save`]) |
//! | `instances.json` | format, version, frames, class names by id, next id, config, instances |
//! | `summary.json` | counts, the map's world frame (`poses_up`, `world_from_poses` as 4x4 rows) and the live instances (class, state, centroid, last seen) |
//! | `map.bt`, `map.ot`, `map.ot.labels.json` | OctoMap-readable exports (labels as colours) |
//! | `instances/<id>.ply`, `instances/<id>.json` | per live instance: its core cell centres (the map's world frame, labelled with its class id), its oriented box, centroid, extent, state and times |
//!
//! [`LiveMap::load`] reads `map.semcell` and `instances.json` back into the same map,
//! bit for bit; a file of another format or version is refused with one line naming it.

use std::path::Path;

use semcell_core::glam::DVec3;
use semcell_core::{ClassTable, PointCloud};
use semcell_io::CloudWriteOptions;
use semcell_map::fusion;
use semcell_map::octomap::{write_bt, write_semantic_ot, ColorMode};
use semcell_map::octree::OcTreeKey;
use serde::{Deserialize, Serialize};
use serde_json::json;

use super::instance::{Instance, InstanceState};
use super::{LiveConfig, LiveError, LiveMap};

/// `instances.json`'s `format` field.
pub const LIVE_FORMAT: &str = "semcell-live";
/// `instances.json`'s `version` field. Version 3: each instance cell holds its points'
/// count and extent ([`super::LeafPoints`], for Eq. L.4); version 2 held the count
/// alone, and its files are refused (their centroids cannot be re-derived).
pub const LIVE_VERSION: u32 = 3;

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct InstancesFile {
    format: String,
    version: u32,
    frames: usize,
    next_id: u32,
    classes: Vec<String>,
    config: LiveConfig,
    instances: Vec<Instance>,
}

fn write_text(path: &Path, text: &str) -> Result<(), LiveError> {
    Ok(semcell_io::atomic_write(path, |w| {
        std::io::Write::write_all(w, text.as_bytes())
    })?)
}

impl LiveMap {
    /// Writes the map into `dir` (replacing what a previous save put there).
    pub fn save(&self, dir: impl AsRef<Path>) -> Result<(), LiveError> {
        let dir = dir.as_ref();
        semcell_io::atomic_dir(dir, |tmp| -> Result<(), LiveError> {
            fusion::save(&self.tree, tmp.join("map.semcell"))?;
            let file = InstancesFile {
                format: LIVE_FORMAT.into(),
                version: LIVE_VERSION,
                frames: self.frames,
                next_id: self.next_id,
                classes: self.classes.iter().map(|(_, n)| n.to_string()).collect(),
                config: self.config.clone(),
                instances: self.instances.clone(),
            };
            let text = serde_json::to_string_pretty(&file).map_err(|e| LiveError::Corrupt {
                path: tmp.join("instances.json"),
                message: e.to_string(),
            })?;
            write_text(&tmp.join("instances.json"), &text)?;
            let summary = serde_json::to_string_pretty(&self.summary()).unwrap_or_default();
            write_text(&tmp.join("summary.json"), &summary)?;
            let export = |e: semcell_map::octomap::OctomapError| LiveError::Corrupt {
                path: tmp.to_path_buf(),
                message: e.to_string(),
            };
            write_bt(&self.tree, tmp.join("map.bt")).map_err(export)?;
            write_semantic_ot(
                &self.tree,
                tmp.join("map.ot"),
                ColorMode::Labels,
                Some(&self.classes),
            )
            .map_err(export)?;
            self.write_instance_files(&tmp.join("instances"))
        })?;
        tracing::info!(?dir, frames = self.frames, "live map saved");
        Ok(())
    }

    /// `<id>.ply` and `<id>.json` of every live instance into `dir`.
    fn write_instance_files(&self, dir: &Path) -> Result<(), LiveError> {
        std::fs::create_dir_all(dir).map_err(|e| semcell_io::IoError::os(dir, e))?;
        let coder = *self.tree.coder();
        for inst in self.instances.iter().filter(|i| i.state.is_live()) {
            let label = self.classes.id(&inst.class).unwrap_or(0);
            let positions: Vec<DVec3> = inst
                .core_leaves
                .iter()
                .map(|&m| DVec3::from_array(coder.center(OcTreeKey::from_morton(m))))
                .collect();
            let cloud = PointCloud {
                labels: vec![label; positions.len()],
                positions,
                colors: Vec::new(),
            };
            let options = CloudWriteOptions {
                comments: vec![format!(
                    "semcell live instance {} ({})",
                    inst.id, inst.class
                )],
                ..CloudWriteOptions::default()
            };
            semcell_io::write_ply(dir.join(format!("{}.ply", inst.id)), &cloud, &options)?;
            let json = json!({
                "id": inst.id,
                "class": inst.class,
                "state": inst.state,
                "centroid_world": inst.centroid_world,
                "extent_m": inst.extent_m,
                "oriented_box": inst.oriented_box,
                "first_seen_frame": inst.first_seen_frame,
                "last_seen_frame": inst.last_seen_frame,
                "first_seen_s": inst.first_seen_s,
                "last_seen_s": inst.last_seen_s,
                "observations": inst.observations,
                "moved_from_world": inst.moved_from_world,
                "points": format!("{}.ply", inst.id),
            });
            let text = serde_json::to_string_pretty(&json).unwrap_or_default();
            write_text(&dir.join(format!("{}.json", inst.id)), &text)?;
        }
        Ok(())
    }

    /// Reads a map written by [`LiveMap::save`].
    pub fn load(dir: impl AsRef<Path>) -> Result<Self, LiveError> {
        let dir = semcell_io::atomic_dir_current(dir.as_ref());
        let path = dir.join("instances.json");
        let corrupt = |message: String| LiveError::Corrupt {
            path: path.clone(),
            message,
        };
        let text = std::fs::read_to_string(&path).map_err(|e| corrupt(e.to_string()))?;
        let head: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| corrupt(e.to_string()))?;
        if head["format"] != LIVE_FORMAT {
            return Err(corrupt(format!(
                "format {}, expected {LIVE_FORMAT:?}",
                head["format"]
            )));
        }
        if head["version"] != LIVE_VERSION {
            return Err(corrupt(format!(
                "version {}, this build reads version {LIVE_VERSION}",
                head["version"]
            )));
        }
        let file: InstancesFile =
            serde_json::from_value(head).map_err(|e| corrupt(e.to_string()))?;
        let tree = fusion::load(dir.join("map.semcell"))?;
        if tree.resolution() != file.config.resolution_m {
            return Err(corrupt(format!(
                "config resolution {} m, map.semcell {} m",
                file.config.resolution_m,
                tree.resolution()
            )));
        }
        Ok(Self {
            config: file.config,
            tree,
            classes: ClassTable::from_names(&file.classes),
            instances: file.instances,
            next_id: file.next_id,
            frames: file.frames,
        })
    }

    /// Counts and the live instances, as `summary.json` holds them.
    pub fn summary(&self) -> serde_json::Value {
        let count = |s: InstanceState| self.instances.iter().filter(|i| i.state == s).count();
        let live: Vec<_> = self
            .instances
            .iter()
            .filter(|i| i.state.is_live())
            .map(|i| {
                json!({
                    "id": i.id,
                    "class": i.class,
                    "state": i.state,
                    "centroid_world": i.centroid_world,
                    "extent_m": i.extent_m,
                    "last_seen_frame": i.last_seen_frame,
                    "last_seen_s": i.last_seen_s,
                    "observations": i.observations,
                })
            })
            .collect();
        json!({
            "format": LIVE_FORMAT,
            "version": LIVE_VERSION,
            "frames": self.frames,
            "resolution_m": self.tree.resolution(),
            "poses_up": self.config.poses_up,
            "world_from_poses": self.world_from_poses().to_rows(),
            "leaves": self.tree.leaf_count(),
            "occupied_leaves": self.tree.occupied_leaf_count(),
            "instances": {
                "tentative": count(InstanceState::Tentative),
                "confirmed": count(InstanceState::Confirmed),
                "moved": count(InstanceState::Moved),
                "absent": count(InstanceState::Absent),
            },
            "live": live,
        })
    }
}
