//! `semcell eval synthetic`: the online stage on rendered cells against their exact
//! truth, with a real detector (e.g. one taught on other seeds by `semcell dataset
//! synth` + `semcell train detector`) and depth-based box segmentation, or the oracle.
//!
//! Per view: the survey (offline stage) with the perceiver, then the online request
//! for every tool of the ontology. A tool counts when the truth places it on its
//! related static object, that object is in view and the tool shows at least
//! `--min-pixels` pixels. It is **found** when the answer for its class has an instance
//! whose box overlaps the truth's visible box by IoU >= 0.5; its **centroid error** is
//! `|c - c_truth|` between the instance's 3D centroid and the truth's visible-surface
//! centroid, in the camera frame, for tools not cut by the image border.
//!
//! Found counts only recall; **false** counts the answers' instances that match no
//! visible object of their class (box IoU < 0.5 with each), so that a lower score
//! threshold (`--score`, to be chosen on validation seeds) shows its cost.
//!
//! With `--misses`, every counted tool that was not found is listed with the reason
//! ([`super::misses`]).

use std::process::ExitCode;

use semcell_perception::Detector;
use semcell_recon::config::{OfflineConfig, OnlineConfig};
use semcell_recon::offline::survey;
use semcell_recon::online::{search, OnlineRequest};
use semcell_recon::perceiver::Perceiver;
use semcell_recon::{ModelPerceiver, OraclePerceiver};
use semcell_synth::{SynthCell, SynthConfig};

use super::misses::{self, Miss, Probe, PROBE_SCORE};
use crate::commands::dataset_synth::generate;

use crate::commands::models::ModelArgs;
use crate::exit::bad_input;
use crate::frame_args::FrameRange;

/// Arguments of `semcell eval synthetic`.
#[derive(Debug, clap::Args)]
pub struct SyntheticArgs {
    /// The detector (a spec name on the models path, or a spec file); depth-based box
    /// segmentation makes its masks.
    #[arg(long, value_name = "MODEL", required_unless_present = "oracle")]
    model: Option<String>,
    /// The oracle (exact truth) instead of a model: the reference.
    #[arg(long, conflicts_with = "model")]
    oracle: bool,
    /// Seeds of the cells (`A..B`, `A..=B`).
    #[arg(long, value_name = "A..B", default_value = "21..=30")]
    seeds: FrameRange,
    /// Views rendered per cell.
    #[arg(long, default_value_t = 6)]
    frames: usize,
    /// Tools with fewer visible pixels are not counted.
    #[arg(long, default_value_t = 200)]
    min_pixels: usize,
    /// Centroid tolerance, metres.
    #[arg(long, default_value_t = 0.02)]
    tolerance: f64,
    /// Fail (exit code 1) when fewer than this fraction are found in their regions.
    #[arg(long, value_name = "F")]
    min_found: Option<f64>,
    /// List each counted tool that was not found, with why (its class detected under
    /// the score threshold, as another class, with a poor box, outside the searched
    /// regions, or not at all), and a count of each reason.
    #[arg(long)]
    misses: bool,
    /// The detector's score threshold, instead of its spec's (choose it on other seeds
    /// than the ones measured).
    #[arg(long, value_name = "S")]
    score: Option<f32>,
    #[command(flatten)]
    models: ModelArgs,
}

#[derive(Debug, Default)]
struct Tally {
    counted: usize,
    found: usize,
    errors: Vec<f64>,
    misses: Vec<Miss>,
    /// Instances matching no visible object of their class.
    false_found: usize,
}

/// The cell's tally; with `probe` (the detector at [`PROBE_SCORE`]) each miss is
/// diagnosed.
fn evaluate(
    cell: &SynthCell,
    seed: u64,
    p: &dyn Perceiver,
    probe: Option<&dyn Perceiver>,
    a: &SyntheticArgs,
) -> anyhow::Result<Tally> {
    let mut t = Tally::default();
    for (k, f) in cell.frames.iter().enumerate() {
        let mut probed: Option<Probe> = None;
        let s = survey(&f.frame, p, &OfflineConfig::default())?;
        let found = search(
            &f.frame,
            &s.survey,
            &cell.ontology,
            p,
            &OnlineRequest::default(),
            &OnlineConfig::default(),
        )?;
        for (class, i) in found
            .answers
            .iter()
            .flat_map(|ans| ans.instances.iter().map(move |i| (&ans.object, i)))
        {
            let real = f.visible.iter().any(|v| {
                cell.object(v.id).is_some_and(|o| &o.class == class) && i.bbox.iou(&v.bbox) >= 0.5
            });
            t.false_found += usize::from(!real);
        }
        for v in &f.visible {
            let Some(truth) = cell.object(v.id) else {
                continue;
            };
            let parent_seen = truth
                .parent_static
                .is_some_and(|id| f.visible(id).is_some());
            if truth.on_related_static != Some(true) || v.pixels < a.min_pixels || !parent_seen {
                continue;
            }
            t.counted += 1;
            let hit = found
                .answers
                .iter()
                .filter(|ans| ans.object == truth.class)
                .flat_map(|ans| &ans.instances)
                .filter(|i| i.bbox.iou(&v.bbox) >= 0.5)
                .max_by(|x, y| x.bbox.iou(&v.bbox).total_cmp(&y.bbox.iou(&v.bbox)));
            let Some(hit) = hit else {
                if let Some(pp) = probe {
                    if probed.is_none() {
                        probed = Some(Probe::run(&f.frame, &s.survey, &cell.ontology, pp)?);
                    }
                    let (reason, detail) = probed
                        .as_ref()
                        .expect("probed above")
                        .diagnose(&truth.class, v)?;
                    t.misses.push(Miss {
                        seed,
                        frame: k,
                        class: truth.class.clone(),
                        pixels: v.pixels,
                        bbox: v.bbox,
                        distance_m: v.visible_centroid_camera.length(),
                        border: v.touches_border,
                        reason,
                        detail,
                    });
                }
                continue;
            };
            t.found += 1;
            if let (Some(g), false) = (&hit.geometry, v.touches_border) {
                t.errors
                    .push((g.centroid_m - v.visible_centroid_camera).length());
            }
        }
    }
    Ok(t)
}

/// Runs `semcell eval synthetic`.
pub fn run(a: SyntheticArgs) -> anyhow::Result<ExitCode> {
    let end = a
        .seeds
        .end
        .filter(|&e| e > a.seeds.start)
        .ok_or_else(|| bad_input(anyhow::anyhow!("--seeds: give a range with an end")))?;
    let load = |m: &str, score: Option<f32>| -> anyhow::Result<ModelPerceiver> {
        let mut d = Detector::load(&a.models.dirs().find(m)?, &a.models.backend_options())?;
        if let Some(s) = score {
            d.thresholds.score = s;
        }
        Ok(ModelPerceiver::new(d, None, Default::default()))
    };
    let model = a.model.as_deref().map(|m| load(m, a.score)).transpose()?;
    let probe = match (&a.model, a.misses) {
        (Some(m), true) => Some(load(m, Some(PROBE_SCORE))?),
        _ => None,
    };
    println!(
        "{:>5} {:>8} {:>6} {:>8} {:>10} {:>10} {:>6}",
        "seed", "counted", "found", "found%", "<= tol", "median cm", "false"
    );
    let mut all = Tally::default();
    for seed in a.seeds.start as u64..end as u64 {
        let Some(cell) = generate(&SynthConfig {
            frames: a.frames,
            ..SynthConfig::with_seed(seed)
        })?
        else {
            continue;
        };
        let oracle;
        let p: &dyn Perceiver = match &model {
            Some(m) => m,
            None => {
                oracle = OraclePerceiver::from_cell(&cell);
                &oracle
            }
        };
        let probe = probe.as_ref().map(|q| q as &dyn Perceiver);
        let t = evaluate(&cell, seed, p, probe, &a)?;
        print_row(&seed.to_string(), &t, a.tolerance);
        all.counted += t.counted;
        all.found += t.found;
        all.errors.extend(t.errors);
        all.misses.extend(t.misses);
        all.false_found += t.false_found;
    }
    print_row("all", &all, a.tolerance);
    if probe.is_some() {
        misses::print(&all.misses);
    }
    let fraction = all.found as f64 / all.counted.max(1) as f64;
    if a.min_found.is_some_and(|m| fraction < m) {
        eprintln!("found {fraction:.3} of the tools, below --min-found");
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

fn print_row(name: &str, t: &Tally, tol: f64) {
    let within = t.errors.iter().filter(|&&e| e <= tol).count();
    let mut e = t.errors.clone();
    e.sort_by(f64::total_cmp);
    let median = e.get(e.len() / 2).map_or(f64::NAN, |m| 100.0 * m);
    println!(
        "{name:>5} {:>8} {:>6} {:>7.1}% {:>4}/{:<5} {:>10.2} {:>6}",
        t.counted,
        t.found,
        100.0 * t.found as f64 / t.counted.max(1) as f64,
        within,
        e.len(),
        median,
        t.false_found
    );
}
