//! Reconstruction of a work cell: the offline survey of its static objects, the online
//! search for tools in the regions the ontology gives, the cell store and the long-lived
//! engine. The synthetic work cell that tests them against exact answers is its own
//! crate, `semcell-synth`; [`OraclePerceiver`] perceives it from its truth.

pub mod answer;
pub mod config;
pub mod demo;
pub mod engine;
mod error;
pub mod geometry;
pub mod gravity;
pub mod model_perceiver;
pub mod offline;
pub mod online;
pub mod oracle;
pub mod perceiver;
pub mod perception;
pub mod records;
pub mod roi;
pub mod scene;
pub mod store;
pub mod surfaces;
pub mod windows;

pub use engine::Engine;
pub use error::{ReconError, Result};
pub use model_perceiver::ModelPerceiver;
pub use online::OnlineRequest;
pub use oracle::OraclePerceiver;
pub use perceiver::{Perceiver, Perception};
