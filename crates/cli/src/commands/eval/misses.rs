//! `semcell eval synthetic --misses`: why each counted tool that was not found was
//! missed. The same online request is run again on the same survey with a probe: the
//! same detector with its score threshold lowered to [`PROBE_SCORE`], so that what the
//! thresholded run dropped can be seen. Each miss gets the first reason that applies:
//!
//! 1. `below-score`: the probe has an instance of the tool's class with box IoU >= 0.5
//!    against the truth's visible box, scored under the model's threshold;
//! 2. `wrong-class`: the probe's best-scored instance with IoU >= 0.5 is of another
//!    class;
//! 3. `box-iou`: an instance of its class overlaps it, but by IoU < 0.5 (box too large,
//!    too small or merged with a neighbour);
//! 4. `no-region`: no object of its related static class was surveyed in the view, so
//!    nothing was searched for it;
//! 5. `outside-regions`: less than half of its visible box lies in a searched region;
//! 6. `not-detected`: searched, and nothing of any class overlaps it by IoU >= 0.1.
//!
//! Each line also gives the tool's visible pixels, box size, distance from the camera
//! and whether it touches the image border, and for the last three reasons the best
//! same-class score the probe finds on the whole frame (`full`), which tells a region
//! problem from a detector problem.

use semcell_core::{BBox, RgbdFrame};
use semcell_recon::online::{search, OnlineRequest, Search};
use semcell_recon::perceiver::Perceiver;
use semcell_synth::VisibleInstance;

/// The probe's score threshold.
pub const PROBE_SCORE: f32 = 0.01;

/// One missed tool.
#[derive(Debug, Clone)]
pub struct Miss {
    /// The cell's seed.
    pub seed: u64,
    /// The view's index.
    pub frame: usize,
    /// The tool's class.
    pub class: String,
    /// Its visible pixels.
    pub pixels: usize,
    /// Its visible box.
    pub bbox: BBox,
    /// Distance of its visible centroid from the camera, metres.
    pub distance_m: f64,
    /// Whether it touches the image border.
    pub border: bool,
    /// The reason's key (module docs).
    pub reason: &'static str,
    /// What the probe saw.
    pub detail: String,
}

/// The probe's search of one view, run once when the view has a miss.
pub struct Probe<'a> {
    frame: &'a RgbdFrame,
    found: Search,
    perceiver: &'a dyn Perceiver,
}

impl<'a> Probe<'a> {
    /// The online request of the eval (every tool of the ontology) with `perceiver`.
    pub fn run(
        frame: &'a RgbdFrame,
        survey: &semcell_recon::records::Survey,
        ontology: &semcell_ontology::Ontology,
        perceiver: &'a dyn Perceiver,
    ) -> anyhow::Result<Self> {
        let found = search(
            frame,
            survey,
            ontology,
            perceiver,
            &OnlineRequest::default(),
            &semcell_recon::config::OnlineConfig::default(),
        )?;
        Ok(Self {
            frame,
            found,
            perceiver,
        })
    }

    /// Why the tool of class `class` showing as `v` was missed.
    pub fn diagnose(
        &self,
        class: &str,
        v: &VisibleInstance,
    ) -> anyhow::Result<(&'static str, String)> {
        let all = self
            .found
            .answers
            .iter()
            .flat_map(|a| a.instances.iter().map(move |i| (a.object.as_str(), i)));
        let mut same_hit: Option<(f32, f32)> = None; // (score, iou), IoU >= 0.5
        let mut other_hit: Option<(f32, &str)> = None; // best-scored other class, IoU >= 0.5
        let mut same_overlap: Option<(f32, f32)> = None; // (iou, score), best IoU
        let mut any_overlap = false;
        for (label, i) in all {
            let iou = i.bbox.iou(&v.bbox);
            any_overlap |= iou >= 0.1;
            if label == class {
                if iou >= 0.5 && same_hit.is_none_or(|(s, _)| i.score > s) {
                    same_hit = Some((i.score, iou));
                }
                if same_overlap.is_none_or(|(u, _)| iou > u) {
                    same_overlap = Some((iou, i.score));
                }
            } else if iou >= 0.5 && other_hit.is_none_or(|(s, _)| i.score > s) {
                other_hit = Some((i.score, label));
            }
        }
        if let Some((s, iou)) = same_hit {
            return Ok(("below-score", format!("score {s:.3}, IoU {iou:.2}")));
        }
        if let Some((s, label)) = other_hit {
            return Ok(("wrong-class", format!("as {label} (score {s:.3})")));
        }
        if let Some((iou, s)) = same_overlap.filter(|&(u, _)| u >= 0.1) {
            return Ok(("box-iou", format!("IoU {iou:.2} (score {s:.3})")));
        }
        let full = self.full_frame(class, v)?;
        let searched = self
            .found
            .answers
            .iter()
            .find(|a| a.object == class)
            .map(|a| a.searched.as_slice())
            .unwrap_or_default();
        let inside = searched
            .iter()
            .map(|r| r.bbox.intersection(&v.bbox).area())
            .fold(0.0f32, f32::max)
            / v.bbox.area().max(1.0);
        let (reason, what) = if searched.is_empty() {
            ("no-region", "no related static surveyed".to_string())
        } else if inside < 0.5 {
            (
                "outside-regions",
                format!("{:.0} % of its box in a region", 100.0 * inside),
            )
        } else if any_overlap {
            ("not-detected", "only other boxes overlap".to_string())
        } else {
            ("not-detected", "nothing overlaps".to_string())
        };
        Ok((reason, format!("{what}; full {full}")))
    }

    /// The best same-class score with IoU >= 0.5 on the whole frame, or `-`.
    fn full_frame(&self, class: &str, v: &VisibleInstance) -> anyhow::Result<String> {
        let p = self
            .perceiver
            .perceive(self.frame, &[class.to_string()], None)?;
        Ok(p.objects
            .iter()
            .filter(|o| o.detection.label == class && o.detection.bbox.iou(&v.bbox) >= 0.5)
            .map(|o| o.detection.score)
            .fold(None, |m: Option<f32>, s| Some(m.map_or(s, |m| m.max(s))))
            .map_or("-".to_string(), |s| format!("{s:.3}")))
    }
}

/// Prints the misses, one a line, then how many of each reason.
pub fn print(misses: &[Miss]) {
    println!("misses ({}):", misses.len());
    println!(
        "  {:>4} {:>5} {:<12} {:>6} {:>9} {:>6} {:>6}  {:<15} detail",
        "seed", "frame", "class", "pixels", "box", "dist m", "border", "reason"
    );
    for m in misses {
        println!(
            "  {:>4} {:>5} {:<12} {:>6} {:>4.0}x{:<4.0} {:>6.2} {:>6}  {:<15} {}",
            m.seed,
            m.frame,
            m.class,
            m.pixels,
            m.bbox.width(),
            m.bbox.height(),
            m.distance_m,
            if m.border { "yes" } else { "no" },
            m.reason,
            m.detail
        );
    }
    let mut counts: std::collections::BTreeMap<&str, usize> = Default::default();
    for m in misses {
        *counts.entry(m.reason).or_default() += 1;
    }
    let summary: Vec<String> = counts.iter().map(|(r, n)| format!("{r} {n}")).collect();
    println!("miss reasons: {}", summary.join(", "));
}
