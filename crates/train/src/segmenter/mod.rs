//! Fine-tuning a segmenter's classifier on a CPU (`semcell train segmenter`), the
//! design's second training step: the base DeepLabV3 is frozen and cut before its
//! last 1x1 convolution ([`graph`]); its features are computed once per crop of a
//! `semcell dataset crops` folder ([`data`]); a new classifier for the crops' classes
//! is trained with per-cell cross-entropy and AdamW ([`fit`], Eq. S.1), early-stopped
//! on the validation mIoU, plotted, and written back into the base graph as a normal
//! semcell segmenter (ONNX + spec + labels). The exported model is then evaluated
//! through semcell-perception's `Segmenter` on the validation crops at full
//! resolution (PA, mPA, mIoU, fwIoU), beside the baseline the two-stage pipeline would
//! use for classes the base does not know: the box itself.

pub mod data;
pub mod fit;
pub mod graph;
pub mod state;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use semcell_core::Image;
use semcell_metrics::masks::{ConfusionMatrix, MaskMetrics};
use semcell_metrics::plot::{write_plot, LineChart, Series};
use semcell_perception::segment::Segmenter;
use semcell_perception::{backend, BackendOptions, ModelDirs, ResolvedModel};

use self::data::{CropSet, IGNORE};
use self::fit::SegHead;
use self::graph::Classifier;
use crate::checkpoint;
use crate::optim::AdamW;
use crate::{Progress, Result, TrainError};

/// What to train.
#[derive(Debug, Clone)]
pub struct SegmenterRequest {
    /// The crops folder (`semcell dataset crops`) and its training and validation
    /// splits.
    pub crops: PathBuf,
    /// Training split name (`train`).
    pub train_split: String,
    /// Validation split name (`valid`).
    pub valid_split: String,
    /// The base segmenter (a DeepLabV3 spec).
    pub base: ResolvedModel,
    /// Output folder.
    pub out: PathBuf,
    /// Name of the exported model.
    pub name: String,
    /// Epochs at most.
    pub epochs: usize,
    /// Crops per step.
    pub batch: usize,
    /// Peak learning rate.
    pub lr: f64,
    /// Seed of the crop order.
    pub seed: u64,
    /// Epochs without a better validation mIoU before stopping.
    pub patience: usize,
    /// The backend running the frozen network and the final evaluation.
    pub backend: BackendOptions,
    /// Go on from `OUT/train/last.safetensors` (same crops and classes).
    pub resume: bool,
}

/// One epoch's record.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SegEpoch {
    /// 1-based.
    pub epoch: usize,
    /// Mean training loss (Eq. S.1).
    pub loss: f64,
    /// Validation mIoU on the feature grid.
    pub miou: f64,
}

/// What a run produced.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SegmenterOutcome {
    /// The exported spec.
    pub spec: PathBuf,
    /// Every epoch.
    pub history: Vec<SegEpoch>,
    /// The epoch whose classifier was exported.
    pub best_epoch: usize,
    /// The exported model on the validation crops, full resolution: the label of
    /// every pixel its arg-max (the segmenter alone, the design's Table 5.2).
    pub tuned: MaskMetrics,
    /// The same runs as the two-stage pipeline uses them for a box of class `c`
    /// (`MaskRule::Argmax`): the pixels whose arg-max is `c` are `c`, the rest
    /// background. Compare with [`SegmenterOutcome::boxes`].
    pub tuned_in_box: MaskMetrics,
    /// The same runs with `MaskRule::Foreground`: the pixels whose arg-max is any
    /// class but the background are `c` (the detector names the class).
    pub tuned_foreground: MaskMetrics,
    /// The box masks on the same crops (the base knows none of the classes).
    pub boxes: MaskMetrics,
    /// Training and validation crops.
    pub crops: (usize, usize),
    /// Seconds: features, epochs, total.
    pub seconds: (f64, f64, f64),
    /// The curves written.
    pub curves: Vec<PathBuf>,
}

/// Trains, exports and evaluates (module docs).
pub fn train_segmenter(
    req: &SegmenterRequest,
    progress: &mut dyn Progress,
) -> Result<SegmenterOutcome> {
    let start = Instant::now();
    let spec = &req.base.spec;
    let seg = spec.segmenter_or_default();
    let classifier = Classifier::find(&req.base.model_path, &seg.output)?;
    let train = CropSet::read(&req.crops, &req.train_split)?;
    let valid = CropSet::read(&req.crops, &req.valid_split)?;
    let classes = train.classes.len();
    let run = req.out.join("train");
    let (last, best_path, state_path) = state::paths(&run);
    let resumed = match req.resume {
        true => Some(state::load(&state_path, &train.classes)?),
        false => None,
    };
    std::fs::create_dir_all(&req.out).map_err(|e| TrainError::io(&req.out, e))?;
    std::fs::create_dir_all(&run).map_err(|e| TrainError::io(&run, e))?;
    let features_path = run.join("features.onnx");
    let bytes = semcell_onnx::Model(classifier.features_model()?).to_bytes();
    semcell_io::atomic_write(&features_path, |w| std::io::Write::write_all(w, &bytes))?;
    let net = backend::load(
        &features_path,
        &spec.input.name,
        &spec.input.shape(),
        &req.backend,
    )?;
    let mut extract = |set: &CropSet, what: &str| {
        progress.start(&format!("features {what}"), set.pairs.len() as u64);
        let r = data::samples(set, net.as_ref(), &spec.input, classifier.channels, || {
            progress.step("")
        });
        progress.finish(what);
        r
    };
    let train_samples = extract(&train, "train")?;
    let valid_samples = extract(&valid, "valid")?;
    let t_features = start.elapsed().as_secs_f64();

    let (pw, pb) = &classifier.pretrained;
    let head = SegHead::new(
        classifier.channels,
        classes,
        &pw[..classifier.channels],
        pb[0],
    )?;
    let mut opt = AdamW::new(&head.vars(), 1e-4)?;
    let weights = fit::class_weights(&train_samples, classes);
    tracing::info!(?weights, "class weights (median frequency balancing)");
    let steps_per_epoch = train_samples.len().div_ceil(req.batch.max(1)) as u64;
    let total = steps_per_epoch * req.epochs as u64;
    let names: BTreeMap<u16, String> = train
        .classes
        .iter()
        .enumerate()
        .map(|(i, n)| (i as u16, n.clone()))
        .collect();
    let mut st = state::SegState {
        epochs_done: 0,
        best_epoch: 0,
        best_miou: f64::NEG_INFINITY,
        step: 0,
        classes: train.classes.clone(),
        history: Vec::new(),
    };
    if let Some(r) = resumed {
        checkpoint::load_vars(&head.vars(), Some(&mut opt), &last)?;
        opt.step = r.step;
        st = r;
    }
    let t0 = Instant::now();
    for e in st.epochs_done + 1..=req.epochs {
        if st.best_epoch > 0 && e - 1 - st.best_epoch >= req.patience {
            break;
        }
        progress.start(&format!("epoch {e}/{}", req.epochs), steps_per_epoch);
        let schedule = (
            req.lr,
            (e as u64 - 1) * steps_per_epoch,
            total,
            steps_per_epoch.min(total / 10 + 1),
        );
        let loss = fit::epoch(
            &head,
            &mut opt,
            &train_samples,
            &weights,
            req.batch,
            schedule,
            req.seed + e as u64,
            |l| progress.step(&format!("loss {l:.4}")),
        )?;
        let miou = fit::confusion(&head, &valid_samples)?.metrics(&names).miou;
        progress.finish(&format!("loss {loss:.4}, valid mIoU {miou:.4}"));
        tracing::info!(epoch = e, loss, miou, "segmenter epoch");
        st.history.push(SegEpoch {
            epoch: e,
            loss,
            miou,
        });
        st.epochs_done = e;
        st.step = opt.step;
        if miou > st.best_miou {
            st.best_miou = miou;
            st.best_epoch = e;
            checkpoint::save_vars(&head.vars(), None, &best_path)?;
        }
        checkpoint::save_vars(&head.vars(), Some(&opt), &last)?;
        state::save(&st, &state_path)?;
    }
    let t_epochs = t0.elapsed().as_secs_f64();
    if st.best_epoch == 0 {
        return Err(TrainError::Data {
            path: req.crops.clone(),
            reason: "no epoch ran (--epochs 0?)".into(),
        });
    }
    checkpoint::load_vars(&head.vars(), None, &best_path)?;
    let (history, best_epoch) = (st.history, st.best_epoch);
    let curves = write_curves(&history, &req.out)?;
    let spec_path = export(req, &classifier, &head, &train.classes)?;
    progress.start("evaluate valid", valid.pairs.len() as u64);
    let model = ModelDirs::new(vec![req.out.clone()]).find(&req.name)?;
    let tuned = Segmenter::load(&model, &req.backend).map_err(|e| TrainError::Data {
        path: spec_path.clone(),
        reason: format!("the exported segmenter does not load: {e}"),
    })?;
    let [tuned, tuned_in_box, tuned_foreground, boxes] =
        evaluate(&tuned, &valid, &names, || progress.step(""))?;
    progress.finish("evaluated");
    Ok(SegmenterOutcome {
        spec: spec_path,
        history,
        best_epoch,
        tuned,
        tuned_in_box,
        tuned_foreground,
        boxes,
        crops: (train_samples.len(), valid_samples.len()),
        seconds: (t_features, t_epochs, start.elapsed().as_secs_f64()),
        curves,
    })
}

/// Writes `OUT/NAME.onnx`, `OUT/NAME.txt` and, last, `OUT/NAME.toml` (each to a
/// temporary name, then renamed), so a failed export leaves no loadable model.
fn export(
    req: &SegmenterRequest,
    c: &Classifier,
    head: &SegHead,
    classes: &[String],
) -> Result<PathBuf> {
    let (w, b) = head.to_conv()?;
    let base = &req.base.spec;
    let nhwc = matches!(
        base.segmenter_or_default().layout,
        semcell_perception::spec::Layout::Nhwc
    );
    let model = c.with_classifier(&w, &b, nhwc);
    let mut spec = base.clone();
    spec.description = format!(
        "{}: {} with a classifier trained by `semcell train segmenter` ({} classes)",
        req.name,
        base.description,
        classes.len()
    );
    spec.license = format!("as the base model ({})", base.license);
    spec.file = PathBuf::from(format!("{}.onnx", req.name));
    spec.labels = PathBuf::from(format!("{}.txt", req.name));
    spec.fetch = None;
    let spec_path = req.out.join(format!("{}.toml", req.name));
    let text = toml::to_string(&spec).map_err(|e| TrainError::Data {
        path: spec_path.clone(),
        reason: format!("cannot write the spec: {e}"),
    })?;
    let write = |path: &Path, bytes: &[u8]| -> Result<()> {
        Ok(semcell_io::atomic_write(path, |out| {
            std::io::Write::write_all(out, bytes)
        })?)
    };
    write(
        &req.out.join(&spec.file),
        &semcell_onnx::Model(model).to_bytes(),
    )?;
    write(
        &req.out.join(&spec.labels),
        (classes.join("\n") + "\n").as_bytes(),
    )?;
    let header = format!(
        "# Trained by `semcell train segmenter` on the base model {}.\n",
        c.path.display()
    );
    write(&spec_path, (header + &text).as_bytes())?;
    Ok(spec_path)
}

/// The exported segmenter on each validation crop against its mask: its arg-max
/// labels, the same kept only where they are the crop's class (`MaskRule::Argmax`),
/// every non-background pixel as the crop's class (`MaskRule::Foreground`), and the
/// box masks (the crop's box, its margin taken off, as the crop's class).
fn evaluate(
    seg: &Segmenter,
    valid: &CropSet,
    names: &BTreeMap<u16, String>,
    mut step: impl FnMut(),
) -> Result<[MaskMetrics; 4]> {
    let mut m: [ConfusionMatrix; 4] = std::array::from_fn(|_| ConfusionMatrix::new(&[IGNORE]));
    for (image, mask) in &valid.pairs {
        let bad = |e: String| TrainError::Data {
            path: image.clone(),
            reason: e,
        };
        let img = semcell_io::read_color(image)?;
        let gt = semcell_io::labels::palette::read_label_png(mask)?;
        let out = seg.run(&img).map_err(|e| bad(e.to_string()))?;
        let scores = out.scores();
        let (sw, sh) = (scores.width(), scores.height());
        let grid = scores.argmax_grid();
        let (w, h) = gt.size();
        // The output is the input's size (257 for a 257 crop); else nearest cells.
        let pred = Image::from_fn(w, h, |x, y| {
            let sx = (x as usize * sw / w as usize).min(sw - 1);
            let sy = (y as usize * sh / h as usize).min(sh - 1);
            grid[sy * sw + sx]
        });
        let class = crop_class(&gt);
        let in_box = Image::from_fn(w, h, |x, y| if pred.get(x, y) == class { class } else { 0 });
        let what = image.display().to_string();
        let foreground = Image::from_fn(w, h, |x, y| if pred.get(x, y) != 0 { class } else { 0 });
        for (k, p) in [pred, in_box, foreground, box_labels(&gt, class)]
            .iter()
            .enumerate()
        {
            m[k].add(&gt, p, &what).map_err(|e| bad(e.to_string()))?;
        }
        step();
    }
    Ok(m.map(|m| m.metrics(names)))
}

/// A crop's class: its mask's most frequent label other than background and void.
fn crop_class(gt: &semcell_core::LabelImage) -> u16 {
    let mut counts = BTreeMap::new();
    for &v in gt.pixels() {
        if v != 0 && v != IGNORE {
            *counts.entry(v).or_insert(0usize) += 1;
        }
    }
    counts
        .into_iter()
        .max_by_key(|&(_, n)| n)
        .map_or(0, |(v, _)| v)
}

/// The box of a crop made with the default margin (`semcell dataset crops`: 10 % of
/// the box on each side, so the box is the middle `1 / 1.2` of each axis), labelled
/// `class`.
fn box_labels(gt: &semcell_core::LabelImage, class: u16) -> semcell_core::LabelImage {
    let (w, h) = gt.size();
    let m = 0.1 / 1.2;
    let inside = |i: u32, n: u32| {
        let c = (i as f64 + 0.5) / n as f64;
        c >= m && c <= 1.0 - m
    };
    Image::from_fn(w, h, |x, y| {
        if inside(x, w) && inside(y, h) {
            class
        } else {
            0
        }
    })
}

/// `OUT/loss.{png,svg}` and `OUT/miou.{png,svg}`.
fn write_curves(history: &[SegEpoch], dir: &Path) -> Result<Vec<PathBuf>> {
    let series = |label: &str, f: &dyn Fn(&SegEpoch) -> f64| {
        Series::new(
            label,
            history.iter().map(|r| (r.epoch as f64, f(r))).collect(),
        )
        .with_markers()
    };
    let epochs = (history.len() as f64).max(2.0);
    let top = history.iter().map(|r| r.loss).fold(0.0f64, f64::max);
    let mut loss = LineChart::unit("Training loss (Eq. S.1)", "epoch", "cross-entropy per cell")
        .with_series(series("loss", &|r| r.loss));
    loss.x_range = (1.0, epochs);
    loss.y_range = (0.0, (top * 1.05).max(1e-3));
    let mut miou = LineChart::unit("Validation mIoU (feature grid)", "epoch", "mIoU")
        .with_series(series("mIoU", &|r| r.miou));
    miou.x_range = loss.x_range;
    let mut files = Vec::new();
    files.extend(write_plot(&loss, &dir.join("loss"))?);
    files.extend(write_plot(&miou, &dir.join("miou"))?);
    Ok(files)
}
