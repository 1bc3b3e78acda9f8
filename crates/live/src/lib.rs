//! semcell-live: the live map. Posed frames and their perception are fused into one
//! persistent semantic map (OctoMap occupancy plus per-leaf class evidence,
//! [`semcell_map::fusion`]) with object instances and change detection: a tool taken
//! away is found absent and its cells cleared, a tool put elsewhere is reported moved,
//! a tool only hidden is kept, and people are never mapped.
//!
//! - [`LiveConfig`] (its `Default` works) -> [`LiveMap::new`] -> [`LiveMap::process`]
//!   per frame -> [`FrameReport`];
//! - [`Instance`]: id, class histogram, cells, oriented box, centroid, extent, first
//!   and last seen, observation count, [`InstanceState`];
//! - [`LiveMap::save`] / [`LiveMap::load`]: the map, the instances and a summary in a
//!   folder, written atomically; loading gives back the same map bit for bit;
//! - [`LiveMap::step`]: one frame with perception only where it is needed ([`gate`]:
//!   the map rendered into the view, changed regions, requested objects, keyframes),
//!   with its [`FrameCost`];
//! - [`run`]: the loop over a frame source with a perceiver, saving every N frames;
//! - [`LiveMap::view`] / [`LiveMap::occupied_leaves`]: what a viewer shows (the
//!   operator page's "Live map" tab).
//!
//! # Coordinate system
//! The map's world frame: the frame of the input poses (`world_from_camera`) turned
//! about its origin so that up is +z ([`LiveConfig::poses_up`],
//! [`LiveMap::world_from_poses`], Eq. L.0); the same frame when the poses are z-up.
//! Frames are taken to it as they enter ([`LiveMap::in_world`]); cells, centroids,
//! oriented boxes (yaw about z) and every export are in it. Metres.
//!
//! ```
//! use semcell_live::{LiveConfig, LiveMap};
//! let map = LiveMap::new(LiveConfig::default())?;
//! assert!(map.instances().is_empty() && map.where_is("screwdriver").is_empty());
//! # Ok::<(), semcell_live::LiveError>(())
//! ```

mod change;
mod config;
pub mod gate;
mod instance;
mod live_map;
mod observe;
mod persist;
mod project;
mod run;
mod step;
mod view;

pub use config::LiveConfig;
pub use gate::GateConfig;
pub use instance::{Instance, InstanceState, LeafPoints, OrientedBox};
pub use live_map::{FrameReport, LiveMap};
pub use observe::{
    containers, cut_to_depth, depth_inliers, fused_labels, paint_labels, paint_labels_under,
    spread_m, Perceived, CONTAINER_MIN_OBJECTS, INSIDE_FRACTION,
};
pub use persist::{LIVE_FORMAT, LIVE_VERSION};
pub use project::DepthVotes;
pub use run::{run, FrameDone, PathCost, RunOptions, RunSummary};
pub use step::{FrameCost, GatePlan, PerceptionPath};
pub use view::{LiveClass, LiveInstance, LiveLeaf, LiveView};

use std::path::PathBuf;

/// Errors of the live map.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LiveError {
    /// A config value is out of range.
    #[error("live map config: {0}")]
    Config(String),
    /// A frame has no pose.
    #[error("frame {frame:?} has no pose; the live map needs posed frames")]
    MissingPose {
        /// Frame name.
        frame: String,
    },
    /// A frame could not be fused.
    #[error("frame {frame:?}: {message}")]
    Frame {
        /// Frame name.
        frame: String,
        /// What went wrong.
        message: String,
    },
    /// The saved map could not be read or written.
    #[error(transparent)]
    Map(#[from] semcell_map::fusion::FusionError),
    /// A saved file is malformed.
    #[error("{path:?}: {message}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Reading a frame or writing a file failed.
    #[error(transparent)]
    Io(#[from] semcell_io::IoError),
    /// Perception failed.
    #[error(transparent)]
    Perception(#[from] semcell_recon::ReconError),
}
