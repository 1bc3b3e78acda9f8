//! Reconstruction of a work cell: the offline survey of its static objects, the online
//! search for tools in the regions the ontology gives, the cell store, the long-lived
//! engine, and the synthetic work cell that tests them against exact answers.
//!
//! - [`synth`]: a procedural, ray-cast work cell with exact ground truth
//!   ([`synth::SynthConfig`] -> [`synth::SynthCell`]).

pub mod answer;
pub mod config;
pub mod demo;
pub mod engine;
mod error;
pub mod geometry;
pub mod model_perceiver;
pub mod offline;
pub mod online;
pub mod oracle;
pub mod perceiver;
pub mod records;
pub mod roi;
pub mod scene;
pub mod store;
pub mod surfaces;
pub mod synth;

pub use engine::Engine;
pub use error::{ReconError, Result};
pub use model_perceiver::ModelPerceiver;
pub use online::OnlineRequest;
pub use oracle::OraclePerceiver;
pub use perceiver::{Perceiver, Perception};
