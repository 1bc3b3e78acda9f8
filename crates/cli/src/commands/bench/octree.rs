//! `semcell bench octree`: octree insertion of one real 640x480 frame's cloud, with ray
//! casting (OctoMap `insertPointCloud` semantics), with OctoMap's `discretize`, and hits
//! only, at several resolutions, into an occupancy-only tree (what OctoMap's `OcTree`
//! stores), plus ray casting into the semantic tree (colours) that `semcell map`
//! builds. Each case inserts into a fresh tree: one warm-up run, then `--repeats` timed
//! runs; the median and the minimum are reported.
//!
//! `--export DIR` writes the exact cloud (`cloud.f64`, raw little-endian x y z
//! doubles in the world frame) and `meta.json` (origin, resolutions), which
//! `bench/octomap_peer.py` feeds to OctoMap (pyoctomap) to time the same work and print
//! the ratios.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use semcell_core::glam::DVec3;
use semcell_core::PointCloud;
use semcell_map::cloud::cloud_from_rgbd;
use semcell_map::integrate::{insert_point_cloud, InsertConfig};
use semcell_map::octree::{Occupancy, Octree, Payload};
use semcell_map::semantic::SemanticPayload;
use serde::Serialize;

use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const EXAMPLES: &str = "\
Examples:
  # TUM fr1/desk frame 0 (the default input), 1 cm and 2 cm, 5 repeats
  semcell bench octree

  # the same frame for OctoMap, then the side-by-side ratios
  semcell bench octree --export /tmp/octree-bench --json > /tmp/octree-bench/ours.json
  python3 bench/octomap_peer.py /tmp/octree-bench

  # an apc_shelf frame at 5 mm, 10 repeats
  semcell bench octree --dataset ../shared/data/rgbd/apc_shelf --frame 10 \\
      --resolutions 0.005 --repeats 10";

/// Arguments of `semcell bench octree`.
#[derive(Debug, clap::Args)]
#[command(after_help = EXAMPLES)]
pub struct Args {
    #[command(flatten)]
    frames: FrameArgs,
    /// Leaf sizes to measure, metres.
    #[arg(
        long,
        value_name = "M,M",
        value_delimiter = ',',
        default_value = "0.01,0.02"
    )]
    resolutions: Vec<f64>,
    /// Timed runs per case (after one warm-up run).
    #[arg(long, value_name = "N", default_value_t = 5)]
    repeats: usize,
    /// Write the cloud and its origin here for bench/octomap_peer.py.
    #[arg(long, value_name = "DIR")]
    export: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Serialize)]
struct CaseResult {
    case: String,
    resolution_m: f64,
    median_ms: f64,
    min_ms: f64,
    points_per_s: f64,
    leaves: usize,
    nodes: usize,
}

#[derive(Debug, Serialize)]
struct Report {
    input: String,
    points: usize,
    origin: [f64; 3],
    threads: usize,
    repeats: usize,
    results: Vec<CaseResult>,
}

/// The measured modes: name and insertion settings.
fn modes() -> [(&'static str, InsertConfig); 3] {
    [
        ("rays", InsertConfig::default()),
        (
            "rays+discretize",
            InsertConfig {
                discretize: true,
                ..Default::default()
            },
        ),
        (
            "hits only",
            InsertConfig {
                ray_casting: false,
                ..Default::default()
            },
        ),
    ]
}

/// Times `repeats` insertions of `cloud` into fresh `Octree<P>`s after one warm-up.
fn measure<P: Payload>(
    name: &str,
    res: f64,
    cloud: &PointCloud,
    origin: DVec3,
    config: &InsertConfig,
    repeats: usize,
) -> anyhow::Result<CaseResult> {
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for run in 0..=repeats {
        let mut tree = Octree::<P>::new(res).bad_input()?;
        let t = Instant::now();
        insert_point_cloud(&mut tree, cloud, origin, config);
        let ms = t.elapsed().as_secs_f64() * 1e3;
        if run > 0 {
            times.push(ms);
        }
        last = Some(tree);
    }
    times.sort_by(f64::total_cmp);
    let tree = last.expect("at least one run");
    let median_ms = times[times.len() / 2];
    Ok(CaseResult {
        case: name.to_string(),
        resolution_m: res,
        median_ms,
        min_ms: times[0],
        points_per_s: cloud.len() as f64 / (median_ms / 1e3),
        leaves: tree.leaf_count(),
        nodes: tree.size(),
    })
}

/// Runs `semcell bench octree`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.repeats == 0 {
        return Err(bad_input(anyhow::anyhow!("--repeats must be at least 1")));
    }
    let mut frames = args.frames.clone();
    if frames.dataset.is_none() && frames.color.is_none() {
        frames.dataset = Some(
            semcell_io::shared::shared_path("data/rgbd/tum_fr1_desk").ok_or_else(|| {
                bad_input(anyhow::anyhow!(
                "no input: give --dataset (the default ../shared/data/rgbd/tum_fr1_desk is absent)"
            ))
            })?,
        );
    }
    let source = frames.open()?;
    let frame = source.single()?;
    let cloud_camera = cloud_from_rgbd(&frame, None, &source.cloud_config()).bad_input()?;
    let pose = frame.world_from_camera.unwrap_or_default();
    let mut cloud = cloud_camera;
    cloud.transform(&pose);
    let origin: DVec3 = pose.translation;

    if let Some(dir) = &args.export {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {dir:?}"))?;
        let mut bytes = Vec::with_capacity(cloud.len() * 24);
        for p in &cloud.positions {
            for v in p.to_array() {
                bytes.extend_from_slice(&v.to_le_bytes());
            }
        }
        semcell_io::atomic_write(dir.join("cloud.f64"), |w| {
            std::io::Write::write_all(w, &bytes)
        })?;
        let meta = serde_json::json!({
            "input": source.describe(),
            "frame": frame.name,
            "points": cloud.len(),
            "origin": origin.to_array(),
            "resolutions": args.resolutions,
            "repeats": args.repeats,
        });
        let text = serde_json::to_string_pretty(&meta)?;
        semcell_io::atomic_write(dir.join("meta.json"), |w| {
            std::io::Write::write_all(w, text.as_bytes())
        })?;
    }

    let mut results = Vec::new();
    for &res in &args.resolutions {
        for (name, config) in modes() {
            results.push(measure::<Occupancy>(
                name,
                res,
                &cloud,
                origin,
                &config,
                args.repeats,
            )?);
        }
        let semantic = measure::<SemanticPayload>(
            "rays, semantic",
            res,
            &cloud,
            origin,
            &InsertConfig::default(),
            args.repeats,
        )?;
        results.push(semantic);
    }
    let report = Report {
        input: format!("{} frame {}", source.describe(), frame.name),
        points: cloud.len(),
        origin: origin.to_array(),
        threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        repeats: args.repeats,
        results,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "octree insertion: {} points, {} threads, {}",
            report.points, report.threads, report.input
        );
        println!(
            "{:<18} {:>7} {:>11} {:>9} {:>12} {:>9}",
            "case", "res m", "median ms", "min ms", "Mpoints/s", "leaves"
        );
        for r in &report.results {
            println!(
                "{:<18} {:>7} {:>11.1} {:>9.1} {:>12.2} {:>9}",
                r.case,
                r.resolution_m,
                r.median_ms,
                r.min_ms,
                r.points_per_s / 1e6,
                r.leaves
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}
