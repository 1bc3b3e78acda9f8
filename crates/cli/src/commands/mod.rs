//! One module per subcommand; each has `Args` (clap) and `run`.

pub mod bench;
pub mod capture;
pub mod cloud;
pub mod dataset;
pub mod dataset_synth;
pub mod demo;
pub mod detect;
pub mod eval;
pub mod live;
pub mod map;
pub mod models;
pub mod models_import;
pub mod offline;
pub mod online;
pub mod ontology;
pub mod ros;
pub mod segment;
pub mod serve;
pub mod synth;
pub mod train;
