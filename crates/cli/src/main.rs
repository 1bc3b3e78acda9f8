//! The `semcell` binary: parses arguments, sets up logging, calls the library crates and
//! maps errors to exit codes (0 ok, 1 runtime failure, 2 bad input or usage).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;
mod exit;
mod frame_args;
mod world_up;

use commands::*;

/// A 3D semantic map of a robot work cell from RGB-D frames.
///
/// Examples:
///   semcell demo                                   # the whole story on built-in data
///   semcell cloud --dataset ../shared/data/rgbd/tum_fr1_desk --frame 0 -o desk.ply
///   semcell map --dataset ../shared/data/rgbd/apc_shelf --resolution 0.01 -o shelf.bt
#[derive(Debug, Parser)]
#[command(name = "semcell", version, about, long_about = None, verbatim_doc_comment)]
struct Cli {
    /// More log output (-v info, -vv debug, -vvv trace); `RUST_LOG` overrides.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    verbose: u8,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// One RGB-D frame to a coloured (optionally labelled) point cloud, PLY or PCD.
    Cloud(cloud::Args),
    /// Integrate a posed sequence (or one frame) into a semantic octree; .bt/.ot/.ply.
    Map(map::Args),
    /// Run an object detector on an image; COCO-style JSON and an overlay PNG.
    Detect(detect::Args),
    /// Two-stage segmentation (detect, then segment each box), or `--raw` full frame.
    Segment(segment::Args),
    /// List, check and fetch models.
    Models(models::Args),
    /// Edit and query the ontology (which tool lives where, for which task).
    Ontology(ontology::Args),
    /// Offline stage: survey the static objects of a cell into its store.
    Offline(offline::Args),
    /// Online stage: find dynamic objects in the regions the ontology gives.
    Online(online::Args),
    /// Render a synthetic work cell with exact ground truth (or a sequence with events).
    Synth(synth::Args),
    /// Save every N-th frame of any frame source into a dataset folder for labelling.
    Capture(capture::Args),
    /// Fuse a posed sequence into the live map: instances and change detection.
    Live(live::Args),
    /// The whole story on built-in data: survey, ontology, request, answer.
    Demo(demo::Args),
    /// Evaluate detections and masks against ground truth.
    Eval(eval::Args),
    /// Labelled image datasets: convert, stats, check, split, merge, map classes.
    Dataset(dataset::Args),
    /// Benchmarks, printed as tables and JSON.
    Bench(bench::Args),
    /// Serve the HTTP API and the web GUI.
    Serve(serve::Args),
    /// A ROS 2 node over Zenoh (rmw_zenoh): camera topics in; cloud, markers, services out.
    Ros(ros::Args),
    /// Fine-tune a detector's head for your own classes, on a CPU.
    Train(train::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    init_logging(cli.verbose);
    match run(cli.command) {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            exit::code_for(&err)
        }
    }
}

fn run(command: Command) -> anyhow::Result<ExitCode> {
    match command {
        Command::Cloud(a) => cloud::run(a),
        Command::Map(a) => map::run(a),
        Command::Live(a) => live::run(a),
        Command::Capture(a) => capture::run(a),
        Command::Detect(a) => detect::run(a),
        Command::Segment(a) => segment::run(a),
        Command::Models(a) => models::run(a),
        Command::Ontology(a) => ontology::run(a),
        Command::Offline(a) => offline::run(a),
        Command::Online(a) => online::run(a),
        Command::Synth(a) => synth::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Eval(a) => eval::run(a),
        Command::Dataset(a) => dataset::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Serve(a) => serve::run(a),
        Command::Ros(a) => ros::run(a),
        Command::Train(a) => train::run(a),
    }
}

fn init_logging(verbose: u8) {
    use tracing_subscriber::EnvFilter;
    let default = match verbose {
        0 => "warn",
        1 => "info",
        2 => "debug",
        _ => "trace",
    };
    let filter = EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new(default));
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_target(false)
        .init();
}
