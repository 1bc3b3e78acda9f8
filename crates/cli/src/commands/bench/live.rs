//! `semcell bench live`: the live map's figures of issue 12 (`semcell_bench::live`):
//! on a real posed sequence the stability figures and the held-back frames, on
//! synthetic sequences (one per seed, rendered in memory) the figures against their
//! exact truth; `--check` turns the bounds into the exit code.

use std::process::ExitCode;
use std::sync::Arc;

use semcell_bench::live::{perceive_all, real_figures, sequence, RealFigures, RealFiguresConfig};
use semcell_live::LiveError;
use semcell_recon::{OraclePerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};
use serde::Serialize;

use super::super::offline::PerceptionArgs;
use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const EXAMPLES: &str = "\
Examples:
  # apc_shelf (the default input) with the default detector, synthetic seeds 1-3
  semcell bench live
  # the synthetic sequences at 640x480 with the real detector, five seeds, as JSON
  semcell bench live --real none --seeds 1,2,3,4,5 --width 640 --height 480 --json
  # the synthetic sequences with oracle perception (their truth labels)
  semcell bench live --real none --seeds 1,2,3 --oracle
  # apc_shelf alone, every 10th frame held back
  semcell bench live --seeds none --hold-every 10
  # the issue's bounds as the exit code (1 when one breaks), one oracle sequence
  semcell bench live --real none --seeds 1 --oracle --check";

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
    /// Hold back every K-th frame of the real sequence.
    #[arg(long, value_name = "K", default_value_t = 5)]
    hold_every: usize,
    /// Fail (exit 1) when a figure breaks the bound (jitter <= 1 leaf, label
    /// change mean < 1 %, people never mapped, the synthetic change figures).
    #[arg(long)]
    check: bool,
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
    real: Option<(String, RealFigures)>,
    synthetic: Vec<(u64, sequence::Figures)>,
    failures: Vec<String>,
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
        let config = RealFiguresConfig {
            hold_every: args.hold_every,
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
        if fig.held_back.map_agreement < fig.held_back.warp_agreement {
            failures.push("real: held-back map agreement below the warped frame's".into());
        }
        real = Some((source.describe(), fig));
    }
    let mut synthetic = Vec::new();
    for &seed in &seeds {
        let mut config = SequenceConfig::with_seed(seed);
        if let Some(w) = args.width {
            config.cell.width = w;
        }
        if let Some(h) = args.height {
            config.cell.height = h;
        }
        let seq = Sequence::generate(&config).bad_input()?;
        let perceiver = perceiver_for(&args, Some(&seq))?;
        described = perceiver.describe();
        let fig = sequence::run_sequence(&seq, perceiver.as_ref());
        failures.extend(
            sequence::failures(&fig, 1.0)
                .into_iter()
                .map(|f| format!("seed {seed}: {f}")),
        );
        synthetic.push((seed, fig));
    }
    let report = Report {
        perceiver: described,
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
    println!("perceiver: {}", r.perceiver);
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
        println!(
            "  held back every {} ({} frames): map agreement {:.3} recall {:.3} | previous warped agreement {:.3} recall {:.3}",
            h.every,
            h.frames.len(),
            h.map_agreement,
            h.map_recall,
            h.warp_agreement,
            h.warp_recall
        );
    }
    for (seed, f) in &r.synthetic {
        println!("synthetic seed {seed}: {f:?}");
    }
    for f in &r.failures {
        println!("FAIL {f}");
    }
}
