//! `semcell bench live`: the live map's figures of issue 12 (`semcell_bench::live`):
//! on a real posed sequence the stability figures and the held-back frames, on
//! synthetic sequences (one per seed, rendered in memory) the figures against their
//! exact truth; `--check` turns the bounds into the exit code.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Context;
use semcell_bench::live::{perceive_all, real_figures, sequence, RealFigures, RealFiguresConfig};
use semcell_live::{LiveConfig, LiveError};
use semcell_perception::{ModelDirs, Task};
use semcell_recon::{ModelPerceiver, OraclePerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};
use serde::Serialize;

use super::super::live::{read_live_config, with_up};
use super::super::offline::PerceptionArgs;
use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const EXAMPLES: &str = "\
Examples:
  # apc_shelf (the default input) with the default detector, synthetic seeds 1-3
  semcell bench live
  # the synthetic sequences at 640x480 with the real detector, five seeds, as JSON
  semcell bench live --real none --seeds 1,2,3,4,5 --width 640 --height 480 --json
  # the synthetic sequences with a detector taught on rendered views (any model dir
  # with one detector spec; depth-based masks), seeds it was not taught on
  semcell bench live --real none --seeds 21,22,23 --synthetic-models taught/model
  # the synthetic sequences with oracle perception (their truth labels)
  semcell bench live --real none --seeds 1,2,3 --oracle
  # apc_shelf alone, every 10th frame held back
  semcell bench live --seeds none --hold-every 10
  # the issue's bounds as the exit code (1 when one breaks), one oracle sequence
  semcell bench live --real none --seeds 1 --oracle --check
  # an ablation: the live map with Eq. F.0's veil pixels dropped (any LiveConfig field)
  echo '{\"fusion\": {\"veil_angle_deg\": 3}}' > veil.json
  semcell bench live --live-config veil.json
  # the same with perception gated (keyframes, changed regions, tentative instances)
  semcell bench live --real none --seeds 1 --oracle --gated --check";

/// Arguments of `semcell bench live`.
#[derive(Debug, clap::Args)]
#[command(after_help = EXAMPLES)]
pub struct Args {
    /// The real posed sequence: `default` (../shared/data/rgbd/apc_shelf, or --dataset),
    /// or `none` to skip it.
    #[arg(long, value_name = "default|none", default_value = "default")]
    real: String,
    /// Seeds of the synthetic sequences, or `none`.
    #[arg(long, value_name = "N,N|none", default_value = "1,2,3")]
    seeds: String,
    /// Synthetic frame width, pixels [default: the sequence's].
    #[arg(long, value_name = "PX")]
    width: Option<u32>,
    /// Synthetic frame height, pixels [default: the sequence's].
    #[arg(long, value_name = "PX")]
    height: Option<u32>,
    /// The detector of the synthetic sequences: a model dir holding one detector spec
    /// (e.g. `semcell train detector --out DIR`), masks from depth; the real sequence
    /// keeps --detector [default: --detector, --segmenter].
    #[arg(long, value_name = "DIR", conflicts_with = "oracle")]
    synthetic_models: Option<PathBuf>,
    /// Hold back every K-th frame of the real sequence.
    #[arg(long, value_name = "K", default_value_t = 5)]
    hold_every: usize,
    /// Fail (exit 1) when a figure breaks the bound (jitter <= 1 leaf, label
    /// change mean < 1 %, people never mapped, the synthetic change figures).
    #[arg(long)]
    check: bool,
    /// Run the synthetic sequences with gated perception (`LiveMap::step`: perception
    /// on keyframes, changed regions and tentative instances only) instead of on every
    /// whole frame.
    #[arg(long)]
    gated: bool,
    /// Up in the real sequence's poses: `auto` (z for TUM, else estimated from its
    /// horizontal planes) or `X,Y,Z`; the live map is built in that frame turned so
    /// that up is +z (`LiveConfig::poses_up`).
    #[arg(long, value_name = "auto|X,Y,Z", default_value = "auto")]
    world_up: String,
    /// A JSON file with LiveConfig fields (every field optional), as `semcell live
    /// --live-config` reads it: the live map of every run (the synthetic sequences keep
    /// z up).
    #[arg(long, value_name = "FILE")]
    live_config: Option<PathBuf>,
    /// Print JSON instead of lines.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    perception: PerceptionArgs,
    #[command(flatten)]
    frames: FrameArgs,
}

#[derive(Debug, Serialize)]
struct Report {
    perceiver: String,
    synthetic_perceiver: String,
    real: Option<(String, RealFigures)>,
    synthetic: Vec<(u64, sequence::Figures)>,
    failures: Vec<String>,
}

/// The one detector spec in `dir`, loaded with depth-based masks.
fn model_dir_perceiver(args: &Args, dir: &Path) -> anyhow::Result<Arc<dyn Perceiver>> {
    let dirs = ModelDirs::new(vec![dir.to_path_buf()]);
    let detectors: Vec<String> = dirs
        .list()
        .into_iter()
        .filter(|(_, m)| m.as_ref().is_ok_and(|m| m.spec.task == Task::Detect))
        .map(|(name, _)| name)
        .collect();
    let [name] = detectors.as_slice() else {
        return Err(bad_input(anyhow::anyhow!(
            "--synthetic-models {}: {} detector specs ({detectors:?}), need exactly one",
            dir.display(),
            detectors.len()
        )));
    };
    let backend = args.perception.models.backend_options();
    let config = args.perception.segment_config()?;
    let p = ModelPerceiver::load(&dirs, name, None, &backend, config)
        .with_context(|| format!("--synthetic-models {}", dir.display()))
        .bad_input()?;
    Ok(Arc::new(p))
}

fn perceiver_for(args: &Args, seq: Option<&Sequence>) -> anyhow::Result<Arc<dyn Perceiver>> {
    match seq {
        Some(s) if args.perception.oracle => Ok(Arc::new(OraclePerceiver::from_cell(&s.cell))),
        _ => {
            let mut p = args.perception.clone();
            p.oracle = false;
            p.perceiver(None)
        }
    }
}

/// Runs `semcell bench live`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if !["default", "none"].contains(&args.real.as_str()) || args.hold_every < 2 {
        return Err(bad_input(anyhow::anyhow!(
            "--real is default or none, --hold-every at least 2"
        )));
    }
    let seeds: Vec<u64> = if args.seeds == "none" {
        Vec::new()
    } else {
        args.seeds
            .split(',')
            .map(|t| t.trim().parse::<u64>())
            .collect::<Result<_, _>>()
            .map_err(|e| bad_input(anyhow::anyhow!("--seeds {:?}: {e}", args.seeds)))?
    };
    // The config file, read once: the real sequence's maps and the synthetic ones.
    let (file_config, sets_up) = read_live_config(args.live_config.as_deref())?;
    let mut failures = Vec::new();
    let mut real = None;
    let mut described = String::new();
    if args.real == "default" {
        let mut frames_args = args.frames.clone();
        if frames_args.dataset.is_none() {
            frames_args.dataset = Some(
                semcell_io::shared::shared_path("data/rgbd/apc_shelf").ok_or_else(|| {
                    bad_input(anyhow::anyhow!(
                        "no input: give --dataset (../shared/data/rgbd/apc_shelf is absent)"
                    ))
                })?,
            );
        }
        let source = frames_args.open()?;
        let perceiver = perceiver_for(&args, None)?;
        described = perceiver.describe();
        let frames = perceive_all(
            (0..source.len()).map(|i| {
                source.frame(i).map_err(|e| LiveError::Frame {
                    frame: format!("#{i}"),
                    message: format!("{e:#}"),
                })
            }),
            perceiver.as_ref(),
        )
        .bad_input()?;
        let (live, up_line) = with_up(
            file_config.clone(),
            sets_up,
            &args.world_up,
            source.dataset(),
        )?;
        let config = RealFiguresConfig {
            hold_every: args.hold_every,
            live,
            ..RealFiguresConfig::default()
        };
        let fig = real_figures(&frames, &config).bad_input()?;
        let s = &fig.stability;
        if s.worst_jitter_voxels.is_some_and(|j| j > 1.0) {
            failures.push(format!("real: centroid jitter {:?}", s.worst_jitter_voxels));
        }
        if s.label_change_mean >= 0.01 {
            failures.push(format!("real: label change mean {}", s.label_change_mean));
        }
        if s.count_range.1 - s.count_range.0 > 1 {
            failures.push(format!("real: live instances {:?}", s.count_range));
        }
        // The map's labels at the held-back frame's measured surface (Eq. H.4); the
        // renders from the map's own surfaces (Eq. H.3, the splat) are reported too.
        if fig.held_back.surface_agreement < fig.held_back.warp_agreement {
            failures.push(
                "real: held-back map agreement at the measured surface below the warped frame's"
                    .into(),
            );
        }
        real = Some((format!("{} ({up_line})", source.describe()), fig));
    }
    let mut synthetic = Vec::new();
    let mut described_synthetic = String::new();
    let taught = match (&args.synthetic_models, seeds.is_empty()) {
        (Some(dir), false) => Some(model_dir_perceiver(&args, dir)?),
        _ => None,
    };
    // The synthetic sequences are z-up.
    let live = LiveConfig {
        poses_up: [0.0, 0.0, 1.0],
        ..file_config
    };
    for &seed in &seeds {
        let mut config = SequenceConfig::with_seed(seed);
        if let Some(w) = args.width {
            config.cell.width = w;
        }
        if let Some(h) = args.height {
            config.cell.height = h;
        }
        let seq = Sequence::generate(&config).bad_input()?;
        let perceiver = match &taught {
            Some(p) => p.clone(),
            None => perceiver_for(&args, Some(&seq))?,
        };
        described_synthetic = perceiver.describe();
        let fig = if args.gated {
            sequence::run_sequence_gated(&seq, perceiver.as_ref(), &live)
                .bad_input()?
                .0
        } else {
            sequence::run_sequence(&seq, perceiver.as_ref(), &live).bad_input()?
        };
        failures.extend(
            sequence::failures(&fig, 1.0)
                .into_iter()
                .map(|f| format!("seed {seed}: {f}")),
        );
        synthetic.push((seed, fig));
    }
    let report = Report {
        perceiver: described,
        synthetic_perceiver: described_synthetic,
        real,
        synthetic,
        failures,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_lines(&report);
    }
    Ok(if args.check && !report.failures.is_empty() {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

fn print_lines(r: &Report) {
    if r.real.is_some() {
        println!("perceiver: {}", r.perceiver);
    }
    if let Some((input, fig)) = &r.real {
        let s = &fig.stability;
        let h = &fig.held_back;
        println!("real {input}: {} frames", s.frames);
        println!(
            "  live instances from frame {}: {}..{}  per frame {:?}",
            s.stable_from, s.count_range.0, s.count_range.1, s.live_counts
        );
        println!(
            "  leaves changing label per frame: mean {:.4} max {:.4}",
            s.label_change_mean, s.label_change_max
        );
        for j in &s.jitter {
            println!(
                "  jitter #{} {} ({} frames): {:.4} m RMS",
                j.id, j.class, j.frames, j.rms_m
            );
        }
        for l in &s.lifetimes {
            println!(
                "  instance #{} {}: in view from frame {:?}, first seen at {}, live {}..={}, {} observations",
                l.id, l.class, l.in_view_from, l.first_seen, l.live.0, l.live.1, l.observations
            );
        }
        println!(
            "  held back every {} ({} frames): map agreement {:.3} recall {:.3} (ray cast: {:.3} recall {:.3}; at the measured surface: {:.3} recall {:.3}) | previous warped agreement {:.3} recall {:.3}",
            h.every,
            h.frames.len(),
            h.map_agreement,
            h.map_recall,
            h.cast_agreement,
            h.cast_recall,
            h.surface_agreement,
            h.surface_recall,
            h.warp_agreement,
            h.warp_recall
        );
    }
    if !r.synthetic.is_empty() {
        println!("synthetic sequences, perceiver: {}", r.synthetic_perceiver);
    }
    for (seed, f) in &r.synthetic {
        let found: Vec<String> = f
            .steady_found
            .iter()
            .map(|(c, ok)| format!("{c}{}", if *ok { "" } else { " (missed)" }))
            .collect();
        println!(
            "  seed {seed}: steady tools {}/{} [{}], one instance {}, id switches {}, worst centroid {:.1} mm",
            f.steady_tools,
            f.steady_total,
            found.join(", "),
            f.steady_one_instance,
            f.id_switches,
            1000.0 * f.worst_centroid_error_m
        );
        println!(
            "    removed: absent after {:?} frames, leaves gone {:.2} free {:?} | moved: reported {} at {:.1} mm, false moves {:?} | added: confirmed after {:?} | occluded {} frames: kept {} | person: {} instances, {} leaves",
            f.removed_absent_after,
            f.removed_gone_fraction,
            f.removed_free_fraction,
            f.moved_reported,
            1000.0 * f.moved_error_m,
            f.false_moves,
            f.added_confirmed_after,
            f.occluded_frames,
            f.occluded_kept,
            f.person_instances,
            f.person_leaves
        );
        println!("    perceived per class: {:?}", f.detections);
        for t in &f.steady_seen {
            println!(
                "    {}: in view in {} frames, detected in {} (mean score {:.2}), another class over it in {}",
                t.class, t.visible, t.detected, t.mean_score, t.other_class
            );
        }
    }
    for f in &r.failures {
        println!("FAIL {f}");
    }
}
