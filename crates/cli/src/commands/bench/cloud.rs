//! `semcell bench cloud`: reading an RGB-D frame (image decoding), RGB-D to point cloud
//! and voxel downsampling on one real 640x480 frame, in-process: `--warmup` untimed
//! runs, then `--repeats` timed runs; median, 90th percentile and minimum are reported.
//! The cloud and voxel cases run on one thread, as Open3D's do; reading decodes colour
//! and depth on two threads.
//!
//! `bench/open3d_peer.py` runs this with `--json`, times Open3D's `io.read_image` (both
//! files), `create_from_color_and_depth` + `create_from_rgbd_image` and
//! `voxel_down_sample` on the same files with the same settings, and prints the two
//! side by side with ratios.

use std::process::ExitCode;
use std::time::Instant;

use semcell_map::cloud::cloud_from_rgbd;
use semcell_map::voxel::VoxelGrid;
use serde::Serialize;

use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const EXAMPLES: &str = "\
Examples:
  # TUM fr1/desk frame 0 (the default input), 1 cm voxels, 3 warm-up and 20 timed runs
  semcell bench cloud

  # side by side with Open3D on the same frame (runs this command with --json)
  python3 bench/open3d_peer.py

  # an apc_shelf frame truncated at 0.8 m, 50 repeats, JSON
  semcell bench cloud --dataset ../shared/data/rgbd/apc_shelf --frame 10 --max-depth 0.8 \\
      --repeats 50 --json";

/// Arguments of `semcell bench cloud`.
#[derive(Debug, clap::Args)]
#[command(after_help = EXAMPLES)]
pub struct Args {
    /// Voxel size for the downsampling case, metres.
    #[arg(long, value_name = "M", default_value_t = 0.01)]
    voxel_size: f64,
    /// Untimed runs before timing.
    #[arg(long, value_name = "N", default_value_t = 3)]
    warmup: usize,
    /// Timed runs per case.
    #[arg(long, value_name = "N", default_value_t = 20)]
    repeats: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    // Last, so that its help heading does not capture the options above.
    #[command(flatten)]
    frames: FrameArgs,
}

#[derive(Debug, Serialize)]
struct Timing {
    case: &'static str,
    median_ms: f64,
    p90_ms: f64,
    min_ms: f64,
    /// Points in per second (input points of the case).
    points_per_s: f64,
}

/// The exact input, so that a peer can repeat it.
#[derive(Debug, Serialize)]
struct Input {
    description: String,
    frame: String,
    color: Option<String>,
    depth: Option<String>,
    width: u32,
    height: u32,
    depth_scale: f64,
    max_depth_m: f64,
    fx: f64,
    fy: f64,
    cx: f64,
    cy: f64,
}

#[derive(Debug, Serialize)]
struct Report {
    input: Input,
    points: usize,
    voxel_size_m: f64,
    voxels: usize,
    threads: usize,
    warmup: usize,
    repeats: usize,
    results: Vec<Timing>,
}

/// Runs `f` `warmup` times untimed, then `repeats` times timed; milliseconds, sorted.
fn measure<T>(warmup: usize, repeats: usize, mut f: impl FnMut() -> T) -> Vec<f64> {
    for _ in 0..warmup {
        std::hint::black_box(f());
    }
    let mut ms: Vec<f64> = (0..repeats)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(f());
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    ms.sort_by(f64::total_cmp);
    ms
}

fn timing(case: &'static str, ms: &[f64], points: usize) -> Timing {
    // Nearest-rank percentiles of the sorted samples.
    let rank = |q: f64| ms[((q * ms.len() as f64).ceil() as usize).clamp(1, ms.len()) - 1];
    let median_ms = rank(0.5);
    Timing {
        case,
        median_ms,
        p90_ms: rank(0.9),
        min_ms: ms[0],
        points_per_s: points as f64 / (median_ms / 1e3),
    }
}

/// Runs `semcell bench cloud`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.repeats == 0 {
        return Err(bad_input(anyhow::anyhow!("--repeats must be at least 1")));
    }
    let mut frames = args.frames.clone();
    if frames.dataset.is_none() && frames.color.is_none() {
        frames.dataset = Some(semcell_io::shared::shared_path("data/rgbd/tum_fr1_desk").ok_or_else(|| {
            bad_input(anyhow::anyhow!(
                "no input: give --dataset or --color/--depth (the default ../shared/data/rgbd/tum_fr1_desk is absent)"
            ))
        })?);
    }
    let source = frames.open()?;
    let frame = source.single()?;
    let config = source.cloud_config();
    let cloud = cloud_from_rgbd(&frame, None, &config).bad_input()?;
    let grid = VoxelGrid::from_cloud(&cloud, args.voxel_size).bad_input()?;
    let pixels = (frame.depth.width() * frame.depth.height()) as usize;

    let read = measure(args.warmup, args.repeats, || source.frame(0));
    let to_cloud = measure(args.warmup, args.repeats, || {
        cloud_from_rgbd(&frame, None, &config)
    });
    let to_voxels = measure(args.warmup, args.repeats, || {
        VoxelGrid::from_cloud(&cloud, args.voxel_size)
    });

    let files = source
        .dataset()
        .and_then(|d| d.files(source.dataset_index(0)).ok());
    let k = frame.intrinsics;
    let report = Report {
        input: Input {
            description: source.describe(),
            frame: frame.name.clone(),
            color: files
                .map(|f| f.color.display().to_string())
                .or(frames.color.as_ref().map(|p| p.display().to_string())),
            depth: files
                .map(|f| f.depth.display().to_string())
                .or(frames.depth.as_ref().map(|p| p.display().to_string())),
            width: k.width,
            height: k.height,
            depth_scale: frame.depth_scale,
            max_depth_m: config.max_depth_m,
            fx: k.fx,
            fy: k.fy,
            cx: k.cx,
            cy: k.cy,
        },
        points: cloud.len(),
        voxel_size_m: args.voxel_size,
        voxels: grid.len(),
        threads: 1,
        warmup: args.warmup,
        repeats: args.repeats,
        results: vec![
            timing("read_frame", &read, pixels),
            timing("rgbd_to_cloud", &to_cloud, pixels),
            timing("voxel_down_sample", &to_voxels, cloud.len()),
        ],
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "input: {} (frame {})",
            report.input.description, report.input.frame
        );
        println!(
            "{} pixels -> {} points -> {} voxels of {} m; 1 thread, {} warm-up + {} timed runs",
            pixels,
            report.points,
            report.voxels,
            report.voxel_size_m,
            report.warmup,
            report.repeats
        );
        println!(
            "{:<20} {:>10} {:>10} {:>10} {:>14}",
            "case", "median ms", "p90 ms", "min ms", "points/s"
        );
        for t in &report.results {
            println!(
                "{:<20} {:>10.3} {:>10.3} {:>10.3} {:>14.3e}",
                t.case, t.median_ms, t.p90_ms, t.min_ms, t.points_per_s
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}
