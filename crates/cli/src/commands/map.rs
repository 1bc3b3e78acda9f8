//! `semcell map`: integrate a posed RGB-D sequence (or one frame) into a semantic
//! occupancy octree and write it as OctoMap `.bt` / `.ot` and as a PLY of occupied
//! leaf centres.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use semcell_core::ClassTable;
use semcell_map::integrate::{insert_frame, InsertConfig};
use semcell_map::octomap::{write_bt, write_semantic_ot, ColorMode};
use semcell_map::semantic::SemanticOctree;
use serde::Serialize;

use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

mod outputs;
mod prefetch;

use outputs::{format_of, record_path, Format};

const EXAMPLES: &str = "\
Examples:
  # 50 posed frames at 1 cm, OctoMap binary and full (coloured) trees
  semcell map --dataset ../shared/data/rgbd/apc_shelf -o shelf.bt -o shelf.ot

  # TUM frames 0..5 at 2 cm, rays cut at 2 m, occupied cells as a PLY
  semcell map --dataset ../shared/data/rgbd/tum_fr1_desk --frames 0..5 \\
      --resolution 0.02 --max-range 2.0 -o desk.ply

  # one frame, hits only (no free-space ray casting), every 2nd pixel
  semcell map --dataset ../shared/data/rgbd/apc_shelf --frame 0 --hits-only --stride 2 -o f0.bt

  # each frame downsampled to 5 mm voxels before insertion (fewer rays, faster)
  semcell map --dataset ../shared/data/rgbd/apc_shelf --voxel 0.005 -o shelf.bt

  # labelled frames: label images labels/<frame name>.png, .ot coloured by label with
  # the sidecar shelf.ot.labels.json naming the classes
  semcell map --dataset DIR --labels labels --classes table,shelf,screwdriver -o shelf.ot

Outputs are chosen by extension: .bt (maximum-likelihood occupancy, any OctoMap tool),
.ot (ColorOcTree with full log-odds), .ply (occupied leaf centres with colour and
label). Next to the first output, <file>.map.json records the effective settings.";

/// Arguments of `semcell map`.
#[derive(Debug, clap::Args)]
#[command(after_help = EXAMPLES)]
pub struct Args {
    #[command(flatten)]
    frames: FrameArgs,
    /// Output file; the extension picks the format (.bt, .ot, .ply). Repeat for several.
    #[arg(short, long = "output", value_name = "FILE", required = true)]
    outputs: Vec<PathBuf>,
    /// Leaf size, metres.
    #[arg(long, value_name = "M", default_value_t = 0.01)]
    resolution: f64,
    /// Rays longer than this are cut here and their end not marked occupied, metres
    /// [default: unlimited, only --max-depth applies].
    #[arg(long, value_name = "M")]
    max_range: Option<f64>,
    /// Integrate the hits only, without clearing free space along rays (faster; for
    /// single views).
    #[arg(long)]
    hits_only: bool,
    /// Cast one ray per distinct end cell (OctoMap's `discretize`): faster, slightly
    /// different free space.
    #[arg(long)]
    discretize: bool,
    /// Downsample each frame's cloud on a voxel grid of this size first (camera frame;
    /// centroids, mean colours, majority labels, as Open3D's voxel_down_sample), metres.
    #[arg(long, value_name = "M")]
    voxel: Option<f64>,
    /// Use every N-th pixel of each row and column.
    #[arg(long, value_name = "N", default_value_t = 1)]
    stride: u32,
    /// Folder of label images (16-bit or 8-bit PNG of class ids), `<frame name>.png`.
    #[arg(long, value_name = "DIR")]
    labels: Option<PathBuf>,
    /// Class names for ids 1, 2, ...: comma separated, or a file with one per line.
    #[arg(long, value_name = "NAMES|FILE")]
    classes: Option<String>,
    /// What `.ot` colours mean [default: labels with --labels, else rgb].
    #[arg(long, value_enum, value_name = "WHAT")]
    ot_colors: Option<OtColorsArg>,
    /// Print the summary as JSON instead of one line.
    #[arg(long)]
    json: bool,
}

/// `--ot-colors` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
enum OtColorsArg {
    /// Mean colour of the points in each cell.
    Rgb,
    /// Display colour of each cell's dominant label (with a .labels.json sidecar).
    Labels,
}

/// The effective settings and what the run produced (printed with --json and written
/// next to the first output).
#[derive(Debug, Serialize)]
struct Summary {
    input: String,
    frames: usize,
    points: usize,
    points_rejected: usize,
    resolution_m: f64,
    insert: InsertConfig,
    stride: u32,
    voxel_m: Option<f64>,
    max_depth_m: f64,
    ot_colors: OtColorsArg,
    nodes: usize,
    leaves: usize,
    occupied_leaves: usize,
    memory_bytes: usize,
    seconds: f64,
    outputs: Vec<PathBuf>,
}

/// Runs `semcell map`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let formats: Vec<Format> = args
        .outputs
        .iter()
        .map(|p| format_of(p))
        .collect::<Result<_, _>>()?;
    let mut tree = SemanticOctree::new(args.resolution).bad_input()?;
    if let Some(r) = args.max_range {
        if !(r.is_finite() && r > 0.0) {
            return Err(bad_input(anyhow::anyhow!(
                "--max-range must be positive, got {r}"
            )));
        }
    }
    if let Some(v) = args.voxel {
        if !(v.is_finite() && v > 0.0) {
            return Err(bad_input(anyhow::anyhow!(
                "--voxel must be positive, got {v}"
            )));
        }
    }
    if args.stride == 0 {
        return Err(bad_input(anyhow::anyhow!("--stride must be at least 1")));
    }
    let classes = args.classes.as_deref().map(parse_classes).transpose()?;
    let source = args.frames.open()?;
    let insert = InsertConfig {
        max_range_m: args.max_range,
        ray_casting: !args.hits_only,
        discretize: args.discretize,
    };
    let cloud = semcell_map::cloud::CloudConfig {
        stride: args.stride,
        ..source.cloud_config()
    };

    let start = Instant::now();
    let progress = progress_bar(source.len());
    let (mut points, mut rejected) = (0, 0);
    let several = source.len() > 1;
    prefetch::for_each_frame(&source, args.labels.as_deref(), 2, 4, |loaded| {
        let frame = &loaded.frame;
        if frame.world_from_camera.is_none() && several {
            return Err(bad_input(anyhow::anyhow!(
                "frame {:?} has no pose: a sequence needs world_from_camera for every frame",
                frame.name
            )));
        }
        let stats = insert_frame(
            &mut tree,
            frame,
            loaded.labels.as_ref(),
            &cloud,
            args.voxel,
            &insert,
        )
        .with_context(|| format!("frame {:?}", frame.name))
        .bad_input()?;
        points += stats.points;
        rejected += stats.points_rejected;
        tracing::debug!(frame = %frame.name, ?stats, "integrated");
        progress.inc(1);
        Ok(())
    })?;
    progress.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();

    let ot_colors = args.ot_colors.unwrap_or(if args.labels.is_some() {
        OtColorsArg::Labels
    } else {
        OtColorsArg::Rgb
    });
    for (path, format) in args.outputs.iter().zip(&formats) {
        match format {
            Format::Bt => write_bt(&tree, path)?,
            Format::Ot => {
                let mode = match ot_colors {
                    OtColorsArg::Rgb => ColorMode::Rgb,
                    OtColorsArg::Labels => ColorMode::Labels,
                };
                write_semantic_ot(&tree, path, mode, classes.as_ref())?;
            }
            Format::Ply => {
                let cloud = tree.occupied_cloud(args.labels.is_some());
                semcell_io::write_ply(path, &cloud, &semcell_io::CloudWriteOptions::default())?;
            }
        }
    }

    let summary = Summary {
        input: source.describe(),
        frames: source.len(),
        points,
        points_rejected: rejected,
        resolution_m: args.resolution,
        insert,
        stride: args.stride,
        voxel_m: args.voxel,
        max_depth_m: source.max_depth_m(),
        ot_colors,
        nodes: tree.size(),
        leaves: tree.leaf_count(),
        occupied_leaves: tree.occupied_leaf_count(),
        memory_bytes: tree.memory_usage(),
        seconds,
        outputs: args.outputs.clone(),
    };
    let record = record_path(&args.outputs[0]);
    let json = serde_json::to_string_pretty(&summary)?;
    semcell_io::atomic_write(&record, |w| std::io::Write::write_all(w, json.as_bytes()))?;
    if args.json {
        println!("{json}");
    } else {
        println!(
            "map: {} frames, {} points, {} leaves ({} occupied) at {} m in {:.2} s -> {}",
            summary.frames,
            summary.points,
            summary.leaves,
            summary.occupied_leaves,
            summary.resolution_m,
            summary.seconds,
            args.outputs
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// `a,b,c` or a file with one class name per line (blank lines and `#` comments
/// skipped).
fn parse_classes(arg: &str) -> anyhow::Result<ClassTable> {
    let path = Path::new(arg);
    let names: Vec<String> = if path.is_file() {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("reading class names {path:?}"))
            .bad_input()?;
        text.lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
            .map(str::to_string)
            .collect()
    } else {
        arg.split(',').map(|s| s.trim().to_string()).collect()
    };
    if names.iter().any(|n| n.is_empty()) {
        return Err(bad_input(anyhow::anyhow!(
            "--classes {arg:?}: empty class name"
        )));
    }
    Ok(ClassTable::from_names(names))
}

fn progress_bar(n: usize) -> ProgressBar {
    if n < 2 || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(n as u64), ProgressDrawTarget::stderr());
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} frames {elapsed} (eta {eta})")
    {
        bar.set_style(style);
    }
    bar
}
