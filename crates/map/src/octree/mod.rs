//! The occupancy octree: storage generic over its node payload, with OctoMap's exact
//! semantics (keys, log-odds updates, clamping, pruning, ray traversal).
//!
//! - [`Octree<P>`]: a depth-16 tree in a flat node arena; [`Payload`] says what a node
//!   stores ([`Occupancy`] for plain OctoMap `OcTree` nodes,
//!   [`crate::semantic::SemanticPayload`] for colour and labels);
//! - [`OcTreeKey`] and [`KeyCoder`]: OctoMap's `coordToKey` / `keyToCoord`;
//! - [`OccupancyConfig`]: the sensor model (hit 0.7, miss 0.4, clamping 0.1192 / 0.971,
//!   threshold 0.5);
//! - updates ([`Octree::update_key`], [`Octree::apply_scan`]), queries
//!   ([`Octree::state_at`], [`Octree::leaves_in_box`]) and [`compute_ray_keys`].
//!
//! Integrators that turn point clouds into updates live in [`crate::integrate`]; the
//! OctoMap file formats in [`crate::octomap`].
//!
//! # Coordinate system
//! Axis-aligned cells in the map's frame; the tree is centred on the origin (see
//! [`key`]).
//!
//! # Units
//! Metres.
//!
//! ```
//! use semcell_map::octree::{Occupancy, Octree};
//! use semcell_core::glam::DVec3;
//! let mut tree = Octree::<Occupancy>::new(0.05).unwrap();
//! let key = tree.coder().key_checked([0.12, -0.3, 1.0]).unwrap();
//! tree.update_key(key, true);
//! assert!(tree.state_at(DVec3::new(0.11, -0.27, 1.04)).is_occupied());
//! assert!(tree.state_at(DVec3::new(0.2, -0.3, 1.0)).is_unknown());
//! ```

pub mod iter;
pub mod key;
pub mod params;
pub mod payload;
mod prune;
pub mod query;
pub mod ray;
mod tree;
mod update;

pub use iter::{Leaf, Leaves};
pub use key::{KeyCoder, OcTreeKey, TREE_DEPTH, TREE_MAX_VAL};
pub use params::{logodds, probability, OccupancyConfig, OccupancyParams};
pub use payload::{Hit, Occupancy, Payload};
pub use query::CellState;
pub use ray::{compute_ray_keys, for_each_ray_key};
pub use tree::Octree;

/// Errors of octree construction.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OctreeError {
    /// The resolution is not a positive finite number of metres.
    #[error("octree resolution must be a positive number of metres, got {resolution_m}")]
    Resolution {
        /// The rejected resolution.
        resolution_m: f64,
    },
    /// The occupancy parameters are inconsistent.
    #[error("invalid occupancy parameters: {0}")]
    Config(String),
}
