//! `semcell dataset synth`: rendered synthetic cells as a labelled detection dataset
//! (ultralytics, train and valid splits by seed), the training set of a detector taught
//! the cell's own objects (`semcell train detector`), whose online stage
//! `semcell eval synthetic` then measures on other seeds.
//!
//! With `--region-crops` each view also gives the crops the online stage hands its
//! detector: the search windows ([`perceive_windows`]) of the regions ([`region`]) of
//! the statics the ontology relates tools to, as the oracle's survey places them. The
//! online stage letterboxes such a crop to the network input, so its tools are 1.5-3
//! times larger than in a full view: without these crops the detector is taught them
//! only at the full view's scale (`eval synthetic --misses` showed most misses as
//! detections under the score threshold).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use semcell_core::BBox;
use semcell_io::labels::{self, Format, LabelSet, LabelledImage};
use semcell_recon::config::{OfflineConfig, OnlineConfig};
use semcell_recon::offline::survey;
use semcell_recon::roi::{region, view_of};
use semcell_recon::windows::perceive_windows;
use semcell_recon::OraclePerceiver;
use semcell_synth::{
    detector_classes, frame_name, labelled_crop, labelled_views, SynthCell, SynthConfig, SynthError,
};

use crate::exit::bad_input;
use crate::frame_args::FrameRange;

/// Arguments of `semcell dataset synth`.
#[derive(Debug, clap::Args)]
pub struct SynthArgs {
    /// The output folder (an ultralytics dataset, replaced whole).
    output: PathBuf,
    /// Seeds of the training views (`A..B`, `A..=B`).
    #[arg(long, value_name = "A..B", default_value = "1..=18")]
    train_seeds: FrameRange,
    /// Seeds of the validation views.
    #[arg(long, value_name = "A..B", default_value = "19..=20")]
    valid_seeds: FrameRange,
    /// Views rendered per cell.
    #[arg(long, default_value_t = 12)]
    frames: usize,
    /// Objects with fewer visible pixels get no box.
    #[arg(long, default_value_t = 30)]
    min_pixels: usize,
    /// Also the crops the online stage searches (the regions of the statics tools
    /// belong on, as its detector sees them), labelled from the truth.
    #[arg(long)]
    region_crops: bool,
}

/// The labelled search-window crops of every view of `cell` (module docs), written into
/// `staging` as `{prefix}-frame-NNNNNN-{static}-K.png`.
fn region_crops(
    cell: &SynthCell,
    staging: &std::path::Path,
    prefix: &str,
    split: &str,
    min_pixels: usize,
) -> anyhow::Result<Vec<LabelledImage>> {
    let oracle = OraclePerceiver::from_cell(cell);
    let online = OnlineConfig::default();
    let mut statics: Vec<&str> = cell
        .ontology
        .dynamics()
        .into_iter()
        .filter_map(|d| cell.ontology.static_for(d))
        .collect();
    statics.sort_unstable();
    statics.dedup();
    let mut out = Vec::new();
    for (i, f) in cell.frames.iter().enumerate() {
        let s = survey(&f.frame, &oracle, &OfflineConfig::default())?.survey;
        let view = view_of(&f.frame, &s, &online.world_up);
        for class in &statics {
            // One search per static class, as the online stage groups its targets.
            let boxes: Vec<BBox> = s
                .with_label(class)
                .filter_map(|o| region(o, &f.frame, &view, &online.roi))
                .collect();
            if boxes.is_empty() {
                continue;
            }
            let mut crops = Vec::new();
            perceive_windows(&f.frame, Some(&boxes), |crop, w| {
                crops.push((*w, crop.color.clone()));
                Ok(Vec::new())
            })?;
            for (k, (w, color)) in crops.iter().enumerate() {
                let name = format!(
                    "{prefix}-{}-{}-{k}.png",
                    frame_name(i),
                    class.replace(' ', "_")
                );
                out.push(labelled_crop(
                    cell,
                    i,
                    w,
                    color,
                    &staging.join(name),
                    split,
                    min_pixels,
                )?);
            }
        }
    }
    Ok(out)
}

fn seeds(r: &FrameRange, flag: &str) -> anyhow::Result<Vec<u64>> {
    let end = r
        .end
        .ok_or_else(|| bad_input(anyhow::anyhow!("--{flag}: give an end (A..B or A..=B)")))?;
    if end <= r.start {
        return Err(bad_input(anyhow::anyhow!(
            "--{flag}: no seeds in the range"
        )));
    }
    Ok((r.start as u64..end as u64).collect())
}

/// The cell of `config`, or `None` (said on stderr) when its seed's layout has no room
/// for the objects: such seeds are skipped, as a renderer of training views should.
pub fn generate(config: &SynthConfig) -> anyhow::Result<Option<SynthCell>> {
    match SynthCell::generate(config) {
        Ok(cell) => Ok(Some(cell)),
        Err(e @ SynthError::Layout { .. }) => {
            eprintln!("skipped: {e}");
            Ok(None)
        }
        Err(e) => Err(e.into()),
    }
}

/// Renders the cells of the train and valid seeds into `staging` as labelled views,
/// with how many cells of each were rendered.
fn render(
    a: &SynthArgs,
    splits: [&[u64]; 2],
    staging: &std::path::Path,
) -> anyhow::Result<(LabelSet, [usize; 2])> {
    let mut set = LabelSet::new(detector_classes());
    let mut rendered = [0usize; 2];
    for (k, (split, list)) in ["train", "valid"].into_iter().zip(splits).enumerate() {
        for &seed in list {
            let config = SynthConfig {
                frames: a.frames,
                ..SynthConfig::with_seed(seed)
            };
            let Some(cell) = generate(&config)? else {
                continue;
            };
            let prefix = format!("seed{seed:03}");
            set.images.extend(labelled_views(
                &cell,
                staging,
                &prefix,
                split,
                a.min_pixels,
            )?);
            if a.region_crops {
                set.images
                    .extend(region_crops(&cell, staging, &prefix, split, a.min_pixels)?);
            }
            rendered[k] += 1;
        }
    }
    Ok((set, rendered))
}

/// Runs `semcell dataset synth`.
pub fn run(a: SynthArgs) -> anyhow::Result<ExitCode> {
    let train = seeds(&a.train_seeds, "train-seeds")?;
    let valid = seeds(&a.valid_seeds, "valid-seeds")?;
    if let Some(s) = train.iter().find(|s| valid.contains(s)) {
        return Err(bad_input(anyhow::anyhow!(
            "seed {s} is in both --train-seeds and --valid-seeds"
        )));
    }
    if a.frames == 0 {
        return Err(bad_input(anyhow::anyhow!("--frames must be at least 1")));
    }
    // The rendered views wait beside the output until the dataset writer copies them.
    let staging = PathBuf::from(format!(
        "{}.views-{}",
        a.output.display(),
        std::process::id()
    ));
    // Removed whether rendering or writing failed: nothing is left half written.
    let result = render(&a, [&train, &valid], &staging).and_then(|(set, rendered)| {
        labels::write(Format::Ultralytics, &set, &a.output)
            .with_context(|| format!("writing {}", a.output.display()))?;
        Ok((set, rendered))
    });
    std::fs::remove_dir_all(&staging).ok();
    let (set, rendered) = result?;
    let objects: usize = set.images.iter().map(|i| i.objects.len()).sum();
    let views = (rendered[0] + rendered[1]) * a.frames;
    println!(
        "{views} views and {} region crops ({} train cells, {} valid cells, {} views each), {objects} boxes of {} classes -> {}",
        set.images.len() - views,
        rendered[0],
        rendered[1],
        a.frames,
        set.classes.len(),
        a.output.display()
    );
    Ok(ExitCode::SUCCESS)
}
