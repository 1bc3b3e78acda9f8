//! Reconstruction of a work cell: the offline survey of its static objects, the online
//! search for tools in the regions the ontology gives, the cell store, the long-lived
//! engine, and the synthetic work cell that tests them against exact answers.
//!
//! - [`synth`]: a procedural, ray-cast work cell with exact ground truth
//!   ([`synth::SynthConfig`] -> [`synth::SynthCell`]).

pub mod synth;
