//! `semcell bench fusion`: a posed sequence fused into the live map's octree at several
//! leaf sizes, on one thread and on N (`semcell_bench::fusion`); `--export DIR` writes
//! the exact frames, poses and points for `bench/fusion_peer.py` (OctoMap and Open3D).

use std::path::PathBuf;
use std::process::ExitCode;

use semcell_bench::fusion::{self, BenchFrame, Case, FusionBench};
use semcell_core::ClassTable;
use serde::Serialize;

use super::super::offline::{recon_error, CellArgs, PerceptionArgs};
use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const EXAMPLES: &str = "\
Examples:
  # apc_shelf frames 0..25 (the default input), default perceiver, 1, 2 and 5 cm
  semcell bench fusion
  # the same input for OctoMap and Open3D, then the side-by-side table
  semcell bench fusion --export /tmp/fusion-bench --json > /tmp/fusion-bench/ours.json
  python3 bench/fusion_peer.py /tmp/fusion-bench
  # TUM fr1/desk (9 frames) at 2 cm on one thread, fusion only
  semcell bench fusion --dataset ../shared/data/rgbd/tum_fr1_desk --resolutions 0.02 \\
      --fusion-threads 1 --cases fusion
  # a synthetic sequence with oracle labels (every pixel labelled)
  semcell synth --sequence --out seq --width 640 --height 480
  semcell bench fusion --dataset seq --oracle --frames 0..25";

/// Arguments of `semcell bench fusion`.
#[derive(Debug, clap::Args)]
#[command(after_help = EXAMPLES)]
pub struct Args {
    /// Leaf sizes, metres.
    #[arg(
        long,
        value_name = "M,M",
        value_delimiter = ',',
        default_value = "0.01,0.02,0.05"
    )]
    resolutions: Vec<f64>,
    /// Thread counts of the fusion (`--threads` is perception's) [default: 1 and all
    /// cores].
    #[arg(long, value_name = "N,N", value_delimiter = ',')]
    fusion_threads: Vec<usize>,
    /// Cases: fusion (the live map's integrate path), occupancy, live (the whole step).
    #[arg(
        long,
        value_name = "CASE,CASE",
        value_delimiter = ',',
        default_value = "fusion,occupancy,live"
    )]
    cases: Vec<String>,
    /// Untimed passes over the sequence per case.
    #[arg(long, value_name = "N", default_value_t = 1)]
    warmup: usize,
    /// Timed passes per case.
    #[arg(long, value_name = "N", default_value_t = 3)]
    repeats: usize,
    /// Pixel stride of the back-projection (1: every pixel of the frame).
    #[arg(long, value_name = "N", default_value_t = 1)]
    stride: u32,
    /// Rays are cut at this range (OctoMap max_range), metres.
    #[arg(long, value_name = "M", default_value_t = 4.0)]
    max_range: f64,
    /// Write the frames, poses and points here for bench/fusion_peer.py.
    #[arg(long, value_name = "DIR")]
    export: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    perception: PerceptionArgs,
    // Last, so that its help heading does not capture the options above.
    #[command(flatten)]
    frames: FrameArgs,
}

#[derive(Debug, Serialize)]
struct Report<'a> {
    input: String,
    frames: usize,
    perceiver: String,
    labelled_pixels: f64,
    bench: &'a FusionBench,
    results: Vec<fusion::CaseResult>,
}

fn parse_case(name: &str) -> anyhow::Result<Case> {
    Case::ALL
        .into_iter()
        .find(|c| c.name() == name)
        .ok_or_else(|| {
            bad_input(anyhow::anyhow!(
                "--cases: unknown case {name:?} (fusion, occupancy, live)"
            ))
        })
}

/// Runs `semcell bench fusion`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let cases = args
        .cases
        .iter()
        .map(|c| parse_case(c))
        .collect::<anyhow::Result<Vec<_>>>()?;
    if args.repeats == 0 || args.stride == 0 || args.max_range.is_nan() || args.max_range <= 0.0 {
        return Err(bad_input(anyhow::anyhow!(
            "--repeats and --stride must be at least 1 and --max-range positive"
        )));
    }
    if args
        .resolutions
        .iter()
        .any(|r| !(r.is_finite() && *r > 0.0))
    {
        return Err(bad_input(anyhow::anyhow!(
            "--resolutions must be positive metres"
        )));
    }
    let mut frames_args = args.frames.clone();
    if frames_args.dataset.is_none() && frames_args.color.is_none() {
        frames_args.dataset = Some(
            semcell_io::shared::shared_path("data/rgbd/apc_shelf").ok_or_else(|| {
                bad_input(anyhow::anyhow!(
                    "no input: give --dataset (the default ../shared/data/rgbd/apc_shelf is absent)"
                ))
            })?,
        );
        if frames_args.frames.is_none() && frames_args.frame.is_none() {
            frames_args.frames = Some(
                "0..25"
                    .parse()
                    .map_err(|e: String| bad_input(anyhow::anyhow!(e)))?,
            );
        }
    }
    let defaults = FusionBench::default();
    let mut bench = FusionBench {
        resolutions_m: args.resolutions.clone(),
        threads: if args.fusion_threads.is_empty() {
            defaults.threads.clone()
        } else {
            args.fusion_threads.clone()
        },
        warmup: args.warmup,
        repeats: args.repeats,
        ..defaults
    };
    bench.fusion.cloud.stride = args.stride;
    bench.fusion.insert.max_range_m = Some(args.max_range);
    if let Some(m) = args.frames.max_depth {
        bench.fusion.cloud.max_depth_m = m;
    }

    let source = frames_args.open()?;
    let cell = CellArgs {
        cell: PathBuf::from("."),
        frames: frames_args.clone(),
        image: None,
        perception: args.perception.clone(),
        config: None,
        world_up: "auto".into(),
    };
    let perceiver = cell.perceiver()?;
    let raw = (0..source.len())
        .map(|i| source.frame(i))
        .collect::<anyhow::Result<Vec<_>>>()?;
    if let Some(f) = raw.iter().find(|f| f.world_from_camera.is_none()) {
        return Err(bad_input(anyhow::anyhow!(
            "frame {:?} has no pose; the fusion bench needs a posed sequence",
            f.name
        )));
    }
    let mut classes = ClassTable::default();
    let frames: Vec<BenchFrame> =
        fusion::perceive_frames(raw, perceiver.as_ref(), &mut classes).map_err(recon_error)?;
    let input = source.describe();
    if let Some(dir) = &args.export {
        fusion::export::export(dir, &frames, &classes, &bench, &input).bad_input()?;
    }
    let quiet = args.json;
    let results = fusion::run(&frames, &classes, &bench, &cases, |case, res, threads| {
        if !quiet {
            tracing::info!(case = case.name(), res, threads, "measuring");
        }
    })?;
    let labelled = frames
        .iter()
        .map(BenchFrame::labelled_fraction)
        .sum::<f64>()
        / frames.len() as f64;
    let report = Report {
        input,
        frames: frames.len(),
        perceiver: perceiver.describe(),
        labelled_pixels: labelled,
        bench: &bench,
        results,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "fusion of {} frames of {} (stride {}, max range {} m; {:.1} % of pixels labelled by {})",
        report.frames,
        report.input,
        bench.fusion.cloud.stride,
        args.max_range,
        100.0 * labelled,
        report.perceiver
    );
    println!(
        "{:<10} {:>6} {:>7} {:>12} {:>9} {:>9} {:>10} {:>9} {:>9}",
        "case",
        "res m",
        "threads",
        "median ms/f",
        "min ms/f",
        "max ms/f",
        "points/f",
        "occupied",
        "labelled"
    );
    for r in &report.results {
        println!(
            "{:<10} {:>6} {:>7} {:>12.1} {:>9.1} {:>9.1} {:>10.0} {:>9} {:>9}",
            r.case.name(),
            r.resolution_m,
            r.threads,
            r.ms_per_frame.median_ms,
            r.ms_per_frame.min_ms,
            r.ms_per_frame.max_ms,
            r.points_per_frame,
            r.occupied_leaves,
            r.labelled_leaves
        );
    }
    Ok(ExitCode::SUCCESS)
}
