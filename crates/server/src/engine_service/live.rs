//! The cell's live map for the page: `<cell>/live` as `semcell live` saves it (its
//! current version, [`semcell_io::atomic_dir_current`]), loaded with
//! [`semcell_live::LiveMap::load`] and kept until its instances file changes, so the
//! page can poll while `semcell live` runs and writes the map every N frames.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::UNIX_EPOCH;

use semcell_live::LiveMap;

use crate::dto::LiveSnapshot;
use crate::error::ServiceError;

/// The last live map loaded, by the version it was loaded at.
#[derive(Debug)]
pub struct LiveCache {
    dir: PathBuf,
    last: Mutex<Option<Arc<LiveSnapshot>>>,
}

impl LiveCache {
    /// A cache of the live map in `dir` (`<cell>/live`).
    pub fn new(dir: &Path) -> Self {
        Self {
            dir: dir.to_path_buf(),
            last: Mutex::new(None),
        }
    }

    /// The live map as saved now: the cached one when its instances file has not
    /// changed, else loaded again; `None` when there is none. A map that cannot be read
    /// (corrupt, another version) is an error naming its file.
    pub fn get(&self) -> Result<Option<Arc<LiveSnapshot>>, ServiceError> {
        let dir = semcell_io::atomic_dir_current(&self.dir);
        let instances = dir.join("instances.json");
        let Ok(meta) = std::fs::metadata(&instances) else {
            return Ok(None);
        };
        let version = meta
            .modified()
            .ok()
            .and_then(|t| t.duration_since(UNIX_EPOCH).ok())
            .map_or(0, |d| d.as_nanos() as u64);
        let mut last = self.last.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(s) = last.as_ref().filter(|s| s.version == version) {
            return Ok(Some(s.clone()));
        }
        let map = LiveMap::load(&dir).map_err(|e| ServiceError::Failed(e.to_string()))?;
        let snapshot = Arc::new(LiveSnapshot {
            version,
            view: map.view(),
            leaves: map.occupied_leaves(),
        });
        tracing::info!(dir = ?dir, frames = snapshot.view.frames, instances = snapshot.view.instances.len(), "live map loaded");
        *last = Some(snapshot.clone());
        Ok(Some(snapshot))
    }
}
