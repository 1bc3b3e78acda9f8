//! `semcell_msgs/SaveMap` and `LoadMap`: the node's current map, the octree `GetOctomap`
//! serves, in a file and back.
//!
//! The current map is the last reconstruction's octree or, after a `LoadMap`, the loaded
//! one (until the next reconstruction replaces it). It is saved as an OctoMap `.bt` file
//! with `semcell_map::octomap::write_bt` (temporary name, then rename, so a failed save
//! leaves nothing half written) and loaded with `read_bt`, whose errors name the file:
//! the same format the octomap topic and `GetOctomap` carry (maximum likelihood, pruned),
//! so a save and a load give `GetOctomap` the same bytes again. A loaded map is published
//! on the latched octomap topic at once.

use std::path::Path;

use semcell_map::octomap::{read_bt, write_bt};
use semcell_map::octree::{Occupancy, Octree};
use semcell_msgs::types::octomap_msgs::Octomap;
use semcell_msgs::types::semcell::{
    LoadMapRequest, LoadMapResponse, SaveMapRequest, SaveMapResponse,
};
use semcell_msgs::types::std_msgs::Header;

use super::jobs::header;
use super::Shared;
use crate::outputs;

/// The map `LoadMap` put in place, with the header it is served under.
pub(crate) struct Loaded {
    pub tree: Octree<Occupancy>,
    pub header: Header,
}

/// The current map as an `Octomap` message; `None` before any result or load.
pub(crate) fn current_octomap(shared: &Shared) -> Option<Result<Octomap, String>> {
    if let Some(l) = shared
        .loaded
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .as_ref()
    {
        return Some(outputs::octomap_of(&l.tree, l.header.clone()));
    }
    let last = shared
        .last
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .clone()?;
    let h = header(shared, &last.frame, false);
    Some(outputs::octomap(&last.output, h))
}

fn no_path(path: &str) -> Option<String> {
    path.trim()
        .is_empty()
        .then(|| "path is empty: give the .bt file to write or read".to_string())
}

/// Writes the current map to `q.path`.
pub(crate) fn save(shared: &Shared, q: &SaveMapRequest) -> SaveMapResponse {
    let fail = |message: String| SaveMapResponse {
        success: false,
        message,
    };
    if let Some(m) = no_path(&q.path) {
        return fail(m);
    }
    let path = Path::new(&q.path);
    let written = {
        let loaded = shared.loaded.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(l) = loaded.as_ref() {
            Some(write_bt(&l.tree, path))
        } else {
            let last = shared.last.lock().unwrap_or_else(|e| e.into_inner());
            last.as_ref().map(|r| write_bt(&r.output.octree, path))
        }
    };
    match written {
        None => fail("no map yet: reconstruct (or load a map) first".into()),
        Some(Err(e)) => fail(e.to_string()),
        Some(Ok(())) => {
            tracing::info!(path = %path.display(), "map saved");
            SaveMapResponse {
                success: true,
                message: format!("map saved to {}", path.display()),
            }
        }
    }
}

/// Replaces the current map by the one in `q.path` and publishes it (latched).
pub(crate) fn load(shared: &Shared, q: &LoadMapRequest) -> LoadMapResponse {
    let fail = |message: String| LoadMapResponse {
        success: false,
        message,
    };
    if let Some(m) = no_path(&q.path) {
        return fail(m);
    }
    let path = Path::new(&q.path);
    let tree = match read_bt(path) {
        Ok(t) => t,
        Err(e) => {
            tracing::warn!("LoadMap: {e}");
            return fail(e.to_string());
        }
    };
    let mut h = Header {
        frame_id: shared.map_frame.clone(),
        ..Default::default()
    };
    if let Some(r) = shared
        .last
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .as_ref()
    {
        h = header(shared, &r.frame, false);
    }
    let msg = outputs::octomap_of(&tree, h.clone());
    *shared.loaded.lock().unwrap_or_else(|e| e.into_inner()) = Some(Loaded { tree, header: h });
    if let Ok(m) = msg {
        if let Err(e) = shared.outputs.octomap.publish(&m) {
            tracing::warn!("LoadMap: publishing the loaded map: {e}");
        }
    }
    tracing::info!(path = %path.display(), "map loaded");
    LoadMapResponse {
        success: true,
        message: format!("map loaded from {}", path.display()),
    }
}
