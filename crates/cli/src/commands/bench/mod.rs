//! `semcell bench`: one submodule per benchmark family. Each prints a table (and JSON
//! with `--json`), measured in-process with warm-up and repeated runs; the peer scripts
//! in `bench/` time the reference implementations on the same input, side by side.

use std::process::ExitCode;

use clap::Subcommand;

pub mod cloud;
pub mod fusion;
pub mod live;
pub mod octree;
pub mod perception;
pub mod trials;

/// Arguments of `semcell bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    which: Which,
}

#[derive(Debug, Subcommand)]
enum Which {
    /// RGB-D to point cloud and voxel downsampling on a real 640x480 frame.
    Cloud(cloud::Args),
    /// Fusion of a posed sequence into the live map, 1-5 cm, one thread and N.
    Fusion(fusion::Args),
    /// The live map's figures: stability and held-back frames on a real sequence,
    /// synthetic sequences against their truth.
    Live(live::Args),
    /// Octree insertion with and without ray casting on a real 640x480 frame.
    Octree(octree::Args),
    /// Per-stage perception latency (tract and ort), two-stage vs raw.
    Perception(perception::Args),
    /// Timing trials of the online stage (the design's Figures 5.7-5.9).
    Trials(trials::Args),
}

/// Runs `semcell bench`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.which {
        Which::Cloud(a) => cloud::run(a),
        Which::Fusion(a) => fusion::run(a),
        Which::Live(a) => live::run(a),
        Which::Octree(a) => octree::run(a),
        Which::Perception(a) => perception::run(a),
        Which::Trials(a) => trials::run(a),
    }
}
