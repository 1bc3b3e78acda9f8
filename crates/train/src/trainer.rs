//! `train_detector`: the whole recipe, from datasets and a base model to an exported
//! model. Every input is checked before anything is written into the output folder.
//!
//! ```text
//! datasets (semcell-io) + base spec/ONNX    --- checked: labels, class ids, the head
//!   -> OUT/train/features.onnx               the base network cut before its head
//!   -> features of valid images, of train images and their augmented copies (f16)
//!   -> per epoch: shuffled batches -> Head::forward -> SimOTA -> Eq. L.1 -> AdamW
//!                 validation mAP (semcell-metrics) -> last/best checkpoints, curves
//!   -> best head -> OUT/NAME.onnx + NAME.txt + NAME.toml
//!   -> the exported model on the valid images (Detector) -> OUT/train/valid_*.json
//! ```

use std::path::{Path, PathBuf};
use std::time::Instant;

use semcell_core::rng::SplitMix64;
use semcell_io::labels::coco_json::to_coco;
use semcell_io::labels::LabelSet;
use semcell_perception::decode::DecoderSpec;
use semcell_perception::{Detector, ModelDirs, Thresholds};

use crate::assign::{anchors, Anchor};
use crate::augment::augment;
use crate::checkpoint::{self, EpochRecord, RunState};
use crate::config::TrainConfig;
use crate::data;
use crate::export::export;
use crate::features::{FeatureExtractor, Sample};
use crate::head::{batch_features, Head};
use crate::head_graph::{find_head, HeadGraph};
use crate::loss::{yolox_loss, LossParts};
use crate::optim::{rate, AdamW};
use crate::validate::{coco_results, detect_samples, evaluate, Decoding};
use crate::{Result, TrainError};

pub use crate::request::{KillAt, Progress, Quiet, Timing, TrainOutcome, TrainRequest};

/// The checked inputs of a run.
struct Inputs {
    train: LabelSet,
    valid: LabelSet,
    head: HeadGraph,
    strides: Vec<u32>,
}

fn check_inputs(req: &TrainRequest) -> Result<Inputs> {
    let spec = &req.base.spec;
    let Some(DecoderSpec::Yolox { output, strides }) = &spec.decoder else {
        return Err(TrainError::NoHead {
            path: req.base.spec_path.clone(),
            reason: "the base spec's decoder is not yolox (only YOLOX heads can be retrained)"
                .into(),
        });
    };
    if !req.base.model_present() {
        return Err(TrainError::Data {
            path: req.base.model_path.clone(),
            reason: "the base model file is missing".into(),
        });
    }
    let train = data::read(&req.train)?;
    let valid = data::read(&req.valid)?;
    if valid.classes != train.classes {
        return Err(TrainError::Data {
            path: req.valid.path.clone(),
            reason: format!(
                "its classes {:?} differ from the training set's {:?}",
                valid.classes, train.classes
            ),
        });
    }
    let head = find_head(
        &req.base.model_path,
        output,
        strides,
        (spec.input.width, spec.input.height),
    )?;
    head.features(req.config.depth())?;
    if req.config.epochs == 0 || req.config.batch == 0 {
        return Err(TrainError::Data {
            path: req.out.clone(),
            reason: "epochs and batch must be at least 1".into(),
        });
    }
    Ok(Inputs {
        train,
        valid,
        head,
        strides: strides.clone(),
    })
}

fn extract(
    ex: &FeatureExtractor,
    set: &LabelSet,
    copies: usize,
    config: &TrainConfig,
    stage: &str,
    progress: &mut dyn Progress,
) -> Result<Vec<Sample>> {
    progress.start(stage, (set.images.len() * (copies + 1)) as u64);
    let mut out = Vec::new();
    for (i, image) in set.images.iter().enumerate() {
        let img = semcell_io::read_color(&image.file)?;
        let boxes = data::boxes(set, i);
        for copy in 0..=copies {
            let (a, b) = augment(&img, &boxes, &config.augment, config.seed, i, copy);
            out.push(ex.sample(&a, &b, i, copy)?);
            progress.step("");
        }
    }
    progress.finish(&format!("{} samples", out.len()));
    Ok(out)
}

/// Runs the recipe. See the module docs for the steps.
pub fn train_detector(req: &TrainRequest, progress: &mut dyn Progress) -> Result<TrainOutcome> {
    let t_start = Instant::now();
    let inputs = check_inputs(req)?;
    let run = req.out.join("train");
    let (last, best, state_path) = checkpoint::paths(&run);
    let resumed = if req.resume {
        let state = checkpoint::load_state(&state_path)?;
        if state.classes != inputs.train.classes {
            return Err(TrainError::Checkpoint {
                path: state_path.clone(),
                reason: format!(
                    "made for classes {:?}, the data has {:?}",
                    state.classes, inputs.train.classes
                ),
            });
        }
        Some(state)
    } else {
        None
    };
    std::fs::create_dir_all(&run).map_err(|e| TrainError::io(&run, e))?;
    let config_text = serde_json::to_string_pretty(&serde_json::json!({
        "config": req.config, "train": req.train, "valid": req.valid,
        "base": req.base.spec_path, "name": req.name, "backend": req.backend,
    }))
    .expect("plain data");
    semcell_io::atomic_write(run.join("config.json"), |w| {
        std::io::Write::write_all(w, config_text.as_bytes())
    })?;

    let cfg = &req.config;
    let threads = req.backend.effective_threads();
    let ex = FeatureExtractor::new(
        &inputs.head,
        cfg.depth(),
        &req.base.spec.input,
        &run.join("features.onnx"),
        &req.backend,
    )?;
    let backend = ex.backend().kind().name().to_string();
    tracing::info!(backend, threads, "computing features");
    let t_feat = Instant::now();
    let valid = extract(&ex, &inputs.valid, 0, cfg, "features valid", progress)?;
    let train = extract(
        &ex,
        &inputs.train,
        cfg.copies,
        cfg,
        "features train",
        progress,
    )?;
    let features_s = t_feat.elapsed().as_secs_f64();
    drop(ex);

    let classes = inputs.train.classes.clone();
    let head = Head::new(&inputs.head, classes.len(), cfg.seed, cfg.depth())?;
    let vars = head.named_vars();
    let mut opt = AdamW::new(&vars, cfg.weight_decay)?;
    for (name, _) in vars.iter().filter(|(n, _)| Head::is_branch(n)) {
        opt.lr_scale.insert(name.clone(), cfg.branch_lr);
    }
    let mut state = RunState {
        epochs_done: 0,
        best_epoch: 0,
        best_map50: -1.0,
        step: 0,
        classes: classes.clone(),
        initial_map50: 0.0,
        history: Vec::new(),
    };
    if let Some(s) = resumed {
        checkpoint::load(&head, Some(&mut opt), &last)?;
        opt.step = s.step;
        state = s;
    }
    let levels: Vec<((usize, usize), u32)> = inputs
        .head
        .levels
        .iter()
        .map(|l| (l.grid, l.stride))
        .collect();
    let anchor_list: Vec<Anchor> = anchors(&levels);
    let channels = inputs.head.feature_channels(cfg.depth())?;
    let decoder = DecoderSpec::Yolox {
        output: "output".into(),
        strides: inputs.strides.clone(),
    };
    let decoding = Decoding {
        decoder: &decoder,
        thresholds: Thresholds {
            score: cfg.valid_score,
            ..req.base.spec.thresholds
        },
        labels: &classes,
        input_size: inputs.head.input_size,
        channels: &channels,
    };
    let gt = to_coco(&inputs.valid, |i| i.file_name());
    let steps_per_epoch = train.len().div_ceil(cfg.batch) as u64;
    let total_steps = steps_per_epoch * cfg.epochs as u64;
    let warmup = (cfg.warmup_epochs * steps_per_epoch as f64).round() as u64;
    if state.epochs_done == 0 {
        let dets = detect_samples(&head, &valid, &decoding, cfg.batch)?;
        state.initial_map50 = evaluate(&gt, &coco_results(&dets), cfg.min_instances)?.map50;
        tracing::info!(map50 = state.initial_map50, "untrained head");
    }
    let t_epochs = Instant::now();
    for epoch in state.epochs_done..cfg.epochs {
        if state.best_epoch > 0 && epoch - state.best_epoch >= cfg.patience {
            tracing::info!(epoch, best = state.best_epoch, "early stop");
            break;
        }
        let t0 = Instant::now();
        let mut order: Vec<usize> = (0..train.len()).collect();
        SplitMix64::stream(cfg.seed, (1u64 << 32) | epoch as u64).shuffle(&mut order);
        progress.start(
            &format!("epoch {}/{}", epoch + 1, cfg.epochs),
            steps_per_epoch,
        );
        let mut sum = LossParts::default();
        let mut lr = cfg.lr;
        for chunk in order.chunks(cfg.batch) {
            let batch: Vec<&Sample> = chunk.iter().map(|&i| &train[i]).collect();
            let feats = batch_features(&batch, &channels, &head.device)?;
            let preds = head.forward(&feats, batch.len())?;
            let (loss, parts) = yolox_loss(&preds, &batch, &anchor_list, &head.device)?;
            let grads = loss.backward()?;
            lr = rate(cfg.lr, opt.step, total_steps, warmup);
            opt.step(&vars, &grads, lr)?;
            sum.total += parts.total;
            sum.iou += parts.iou;
            sum.obj += parts.obj;
            sum.cls += parts.cls;
            sum.positives += parts.positives;
            progress.step(&format!(
                "loss {:.3} (iou {:.3} obj {:.3} cls {:.3})",
                parts.total, parts.iou, parts.obj, parts.cls
            ));
        }
        let n = steps_per_epoch.max(1) as f64;
        let mean = LossParts {
            total: sum.total / n,
            iou: sum.iou / n,
            obj: sum.obj / n,
            cls: sum.cls / n,
            positives: sum.positives,
        };
        let dets = detect_samples(&head, &valid, &decoding, cfg.batch)?;
        let ev = evaluate(&gt, &coco_results(&dets), cfg.min_instances)?;
        let record = EpochRecord {
            epoch: epoch + 1,
            loss: mean,
            map50: ev.map50,
            map: ev.report.stats.ap.max(0.0),
            lr,
            seconds: t0.elapsed().as_secs_f64(),
        };
        progress.finish(&format!(
            "loss {:.3}, valid mAP@0.5 {:.3} (best {:.3}), {:.1} s",
            mean.total,
            ev.map50,
            state.best_map50.max(ev.map50),
            record.seconds
        ));
        tracing::info!(
            epoch = epoch + 1,
            loss = mean.total,
            map50 = ev.map50,
            "epoch"
        );
        state.history.push(record);
        state.epochs_done = epoch + 1;
        state.step = opt.step;
        if ev.map50 > state.best_map50 {
            state.best_map50 = ev.map50;
            state.best_epoch = epoch + 1;
            checkpoint::save(&head, None, &best)?;
        }
        checkpoint::save(&head, Some(&opt), &last)?;
        checkpoint::save_state(&state, &state_path)?;
        crate::curves::write_curves(&state.history, &run)?;
    }
    let epochs_s = t_epochs.elapsed().as_secs_f64();
    checkpoint::load(&head, None, &best)?;
    let mut exported = export(
        &inputs.head,
        &head,
        &req.base.spec,
        &classes,
        &req.name,
        &req.out,
    )?;
    // The final numbers are the exported model's, loaded and run as `semcell detect`
    // would (the candle forward only chose the epoch).
    progress.start("valid (exported)", inputs.valid.images.len() as u64);
    let model = ModelDirs::new(vec![req.out.clone()]).find(&req.name)?;
    let mut detector = Detector::load(&model, &req.backend)?;
    detector.thresholds.score = cfg.valid_score;
    let mut dets = Vec::with_capacity(inputs.valid.images.len());
    for image in &inputs.valid.images {
        dets.push(
            detector
                .detect(&semcell_io::read_color(&image.file)?)?
                .detections,
        );
        progress.step("");
    }
    let results = coco_results(&dets);
    let evaluation = evaluate(&gt, &results, cfg.min_instances)?;
    progress.finish(&format!("mAP@0.5 {:.4}", evaluation.map50));
    // The spec's score threshold: the base's is for its own classes and data; the
    // taught model's is chosen on the validation set, at the best F1.
    if let Some(score) = crate::validate::best_f1_score(&evaluation.report) {
        crate::export::set_score(&mut exported, score, &inputs.head.path)?;
    }
    semcell_io::coco::write_dataset(run.join("valid_gt.json"), &gt)?;
    if !results.is_empty() {
        semcell_io::coco::write_results(run.join("valid_detections.json"), &results)?;
    }
    let report = serde_json::to_string_pretty(&evaluation.report).expect("plain data");
    semcell_io::atomic_write(run.join("valid_report.json"), |w| {
        std::io::Write::write_all(w, report.as_bytes())
    })?;
    Ok(TrainOutcome {
        exported,
        history: state.history.clone(),
        best_epoch: state.best_epoch,
        evaluation,
        initial_map50: state.initial_map50,
        seconds: Timing {
            features: features_s,
            epochs: epochs_s,
            total: t_start.elapsed().as_secs_f64(),
        },
        backend,
        samples: (train.len(), valid.len()),
    })
}

/// The run folder of an output folder.
pub fn run_dir(out: &Path) -> PathBuf {
    out.join("train")
}
