//! `semcell synth`: render a synthetic work cell with exact ground truth.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use semcell_synth::{ObjectKind, Sequence, SequenceConfig, SynthCell, SynthConfig, SynthError};

use crate::exit::{bad_input, ResultExt};

const HELP: &str = "\
Renders a procedural work cell (floor, walls, tables, a shelf, chairs; screwdrivers,
hammers, wrenches, scissors, cups, bottles, books, keyboards, mice on them) by ray
casting, with exact ground truth. The same seed always gives the same bytes.

Output (DIR), readable as a 3DMatch-layout dataset by `semcell cloud` and `semcell map`:
  frame-NNNNNN.color.png  .depth.png (16-bit, millimetres)  .pose.txt (world_from_camera)
  camera-intrinsics.txt, intrinsics.json, ontology.json, cell.json (manifest + config)
  truth/frame-NNNNNN.class.png, .instance.png (16-bit ids), .class-preview.png
  truth/objects.json (classes, supports, centroids and boxes in the world),
  truth/frames.json (per view: visible instances, 2D boxes, camera-frame truth),
  truth/coco.json (COCO instances with RLE masks)

Examples:
  semcell synth --out cell/ --seed 1
  semcell synth --out noisy/ --seed 2 --frames 10 --noise-m 0.002
  semcell synth --out small/ --seed 3 --width 320 --height 240 --tools 3
  semcell synth --out cell/ --seed 1 --force          # replace a previous cell
  semcell synth --out custom/ --config synth.json     # every SynthConfig field

Sequences (--sequence): a camera trajectory visiting the tables lap after lap (320x240,
2 tables, 8 tools by default) with scripted events: a tool removed, a tool moved to
another table, a tool added, a tool hidden under a box for --occlusion-frames frames, a
person walking past. Same layout as above plus truth/sequence.json (config, events,
per-frame truth: which instances are present, their centroids and boxes in the world).
  semcell synth --sequence --out seq/ --seed 1
  semcell synth --sequence --out seq/ --seed 2 --laps 5 --visit-frames 24 --width 640 --height 480
  semcell live --cell seq-cell --dataset seq/ --oracle";

/// Arguments of `semcell synth`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP)]
pub struct Args {
    /// Output directory (created; must be empty or a previous cell with --force).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Seed of the layout, colours, cameras and noise.
    #[arg(long)]
    seed: Option<u64>,
    /// Number of camera views.
    #[arg(long)]
    frames: Option<usize>,
    /// Standard deviation of Gaussian depth noise, metres (default 0: exact depth).
    #[arg(long, value_name = "SIGMA", allow_negative_numbers = true)]
    noise_m: Option<f64>,
    /// Image width, pixels.
    #[arg(long)]
    width: Option<u32>,
    /// Image height, pixels.
    #[arg(long)]
    height: Option<u32>,
    /// Number of tables.
    #[arg(long)]
    tables: Option<usize>,
    /// Number of shelves.
    #[arg(long)]
    shelves: Option<usize>,
    /// Number of chairs.
    #[arg(long)]
    chairs: Option<usize>,
    /// Number of tools and parts.
    #[arg(long)]
    tools: Option<usize>,
    /// How many tools to put where the ontology does not say they live.
    #[arg(long, value_name = "N")]
    misplaced: Option<usize>,
    /// Build the four walls.
    #[arg(long, value_name = "BOOL", action = clap::ArgAction::Set)]
    walls: Option<bool>,
    /// Cast shadows.
    #[arg(long, value_name = "BOOL", action = clap::ArgAction::Set)]
    shadows: Option<bool>,
    /// A JSON file with SynthConfig fields (as in cell.json's "config"); the flags above override it.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Replace DIR when it holds a previous synthetic cell.
    #[arg(long)]
    force: bool,
    /// Render a posed sequence with scripted events instead of independent views
    /// (--config is then a SequenceConfig: {"cell": {...}, "visit_frames", "laps",
    /// "occlusion_frames"}).
    #[arg(long)]
    sequence: bool,
    /// Sequence: frames per visit to a table.
    #[arg(long, value_name = "N", requires = "sequence")]
    visit_frames: Option<usize>,
    /// Sequence: laps round all tables (at least 3).
    #[arg(long, value_name = "N", requires = "sequence")]
    laps: Option<usize>,
    /// Sequence: frames the box hides its tool.
    #[arg(long, value_name = "N", requires = "sequence")]
    occlusion_frames: Option<usize>,
}

/// Runs `semcell synth`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.sequence {
        return run_sequence(&args);
    }
    let config = effective_config(&args)?;
    let start = Instant::now();
    let bar = progress_bar(config.frames);
    let cell = SynthCell::generate_with_progress(&config, |done, _| bar.set_position(done as u64));
    bar.finish_and_clear();
    let cell = cell.map_err(|e| match e {
        SynthError::Config { .. } | SynthError::Layout { .. } => bad_input(e),
        other => anyhow::Error::new(other),
    })?;
    let rendered_s = start.elapsed().as_secs_f64();
    cell.write(&args.out, args.force).map_err(|e| match e {
        SynthError::OutputIsCell { .. } | SynthError::OutputNotEmpty { .. } => bad_input(e),
        other => anyhow::Error::new(other),
    })?;
    let count = |kind| cell.objects.iter().filter(|o| o.kind == kind).count();
    println!(
        "wrote {}: {} frame(s) {}x{}, {} static object(s), {} tool(s), {} relation(s) \
         (rendered in {:.2} s)",
        args.out.display(),
        cell.frames.len(),
        config.width,
        config.height,
        count(ObjectKind::Static),
        count(ObjectKind::Dynamic),
        cell.ontology.len(),
        rendered_s
    );
    for r in cell.ontology.relations() {
        let n = cell.tools().filter(|t| t.class == r.dynamic).count();
        println!("  {n} x {r}");
    }
    println!(
        "look at {0}/frame-000000.color.png and {0}/truth/frame-000000.class-preview.png",
        args.out.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// `semcell synth --sequence`.
fn run_sequence(args: &Args) -> anyhow::Result<ExitCode> {
    let mut config: SequenceConfig = match &args.config {
        None => SequenceConfig::default(),
        Some(path) => read_json(path)?,
    };
    config.cell = overridden(args, config.cell)?;
    macro_rules! set {
        ($($field:ident <- $arg:expr),*) => { $(if let Some(v) = $arg { config.$field = v; })* };
    }
    set!(visit_frames <- args.visit_frames, laps <- args.laps,
         occlusion_frames <- args.occlusion_frames);
    config.validate().bad_input()?;
    let start = Instant::now();
    let bar = progress_bar(config.frames());
    let seq = Sequence::generate_with_progress(&config, |done, _| bar.set_position(done as u64));
    bar.finish_and_clear();
    let seq = seq.map_err(|e| match e {
        SynthError::Config { .. } | SynthError::Layout { .. } => bad_input(e),
        other => anyhow::Error::new(other),
    })?;
    let rendered_s = start.elapsed().as_secs_f64();
    seq.write(&args.out, args.force).map_err(|e| match e {
        SynthError::OutputIsCell { .. } | SynthError::OutputNotEmpty { .. } => bad_input(e),
        other => anyhow::Error::new(other),
    })?;
    println!(
        "wrote {}: sequence of {} frame(s) {}x{} (rendered in {:.2} s); events:",
        args.out.display(),
        seq.truth.len(),
        config.cell.width,
        config.cell.height,
        rendered_s
    );
    for e in &seq.events {
        let until = e
            .until
            .map(|u| format!(" until frame {u}"))
            .unwrap_or_default();
        println!(
            "  frame {:>4}{until}: {:?} {} (instance {})",
            e.frame, e.kind, e.class, e.id
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn read_json<T: serde::de::DeserializeOwned>(path: &std::path::Path) -> anyhow::Result<T> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading synth config {path:?}"))
        .bad_input()?;
    serde_json::from_str(&text)
        .map_err(|e| anyhow::anyhow!("synth config {path:?}: {e}"))
        .bad_input()
}

fn effective_config(args: &Args) -> anyhow::Result<SynthConfig> {
    let c = match &args.config {
        None => SynthConfig::default(),
        Some(path) => read_json(path)?,
    };
    let c = overridden(args, c)?;
    c.validate().bad_input()?;
    Ok(c)
}

/// `c` with the flags given on the command line.
fn overridden(args: &Args, mut c: SynthConfig) -> anyhow::Result<SynthConfig> {
    macro_rules! set {
        ($($field:ident <- $arg:expr),*) => { $(if let Some(v) = $arg { c.$field = v; })* };
    }
    set!(seed <- args.seed, frames <- args.frames, depth_noise_m <- args.noise_m,
         width <- args.width, height <- args.height, tables <- args.tables,
         shelves <- args.shelves, chairs <- args.chairs, tools <- args.tools,
         misplaced_tools <- args.misplaced, walls <- args.walls, shadows <- args.shadows);
    Ok(c)
}

/// A bar on a terminal for more than a few views; hidden when piped.
fn progress_bar(frames: usize) -> ProgressBar {
    if frames < 4 || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(frames as u64), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} views {elapsed}") {
        bar.set_style(style);
    }
    bar
}
