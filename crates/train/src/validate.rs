//! Detections from the head being trained, and their evaluation with semcell-metrics'
//! COCO evaluator (the one `semcell eval detections` runs, equal to pycocotools).
//!
//! The head's raw predictions become the exported model's output rows (box values,
//! `sigmoid(obj)`, `sigmoid(cls)`), which the `yolox` decoder, NMS and the letterbox
//! inverse of semcell-perception turn into detections, exactly as `Detector::detect`
//! does with the exported ONNX.

use candle_core::Tensor;
use semcell_core::Detection;
use semcell_io::coco::{Dataset, DetectionResult};
use semcell_metrics::coco::report::{DetectionConfig, DetectionReport};
use semcell_metrics::coco::{CocoInput, IouType, Sources};
use semcell_perception::decode::{DecodeContext, DecoderSpec};
use semcell_perception::{to_detections, Outputs, Thresholds};

use crate::features::Sample;
use crate::head::{batch_features, values, Head};
use crate::Result;

/// How detections are made for validation.
pub struct Decoding<'a> {
    /// The `yolox` decoder of the exported spec.
    pub decoder: &'a DecoderSpec,
    /// Score and NMS thresholds (a low score for mAP).
    pub thresholds: Thresholds,
    /// Class names.
    pub labels: &'a [String],
    /// Input width and height.
    pub input_size: (u32, u32),
    /// Channels of each level's features.
    pub channels: &'a [usize],
}

/// Eq. L.1's inputs turned outputs: `[B, N, 5 + C]` raw to the exported rows
/// (sigmoid on objectness and classes).
pub fn output_rows(raw: &Tensor) -> Result<Tensor> {
    let (_, _, width) = raw.dims3()?;
    let boxes = raw.narrow(2, 0, 4)?;
    let rest = candle_nn::ops::sigmoid(&raw.narrow(2, 4, width - 4)?)?;
    Ok(Tensor::cat(&[boxes, rest], 2)?)
}

/// Detections of every sample (in order), batches of `batch`.
pub fn detect_samples(
    head: &Head,
    samples: &[Sample],
    decoding: &Decoding,
    batch: usize,
) -> Result<Vec<Vec<Detection>>> {
    let mut out = Vec::with_capacity(samples.len());
    for chunk in samples.chunks(batch.max(1)) {
        let refs: Vec<&Sample> = chunk.iter().collect();
        let feats = batch_features(&refs, decoding.channels, &head.device)?;
        let rows = output_rows(&head.forward(&feats, refs.len())?)?;
        let (_, n, width) = rows.dims3()?;
        let data = values(&rows)?;
        for (b, s) in chunk.iter().enumerate() {
            out.push(decode_rows(
                &data[b * n * width..(b + 1) * n * width],
                n,
                width,
                s,
                decoding,
            )?);
        }
    }
    Ok(out)
}

/// One image's output rows (`[N, 5 + C]`, the exported model's) to detections.
pub fn decode_rows(
    rows: &[f32],
    n: usize,
    width: usize,
    sample: &Sample,
    decoding: &Decoding,
) -> Result<Vec<Detection>> {
    let name = decoding
        .decoder
        .output_names()
        .first()
        .map(|s| s.to_string())
        .unwrap_or_default();
    let tensor = semcell_perception::Tensor::new(vec![1, n, width], rows.to_vec())?;
    let outputs = Outputs::new(vec![(name, tensor)]);
    let ctx = DecodeContext {
        input_width: decoding.input_size.0,
        input_height: decoding.input_size.1,
        score_threshold: decoding.thresholds.score,
    };
    let candidates = decoding.decoder.decode(&outputs, &ctx)?;
    Ok(to_detections(
        &candidates,
        &decoding.thresholds,
        decoding.labels,
        &sample.letterbox,
    ))
}

/// COCO results of `detections` (image `i` of the list has id `i + 1`, class `k`
/// category `k + 1`, as [`semcell_io::labels::coco_json::to_coco`] numbers them).
pub fn coco_results(detections: &[Vec<Detection>]) -> Vec<DetectionResult> {
    let mut out = Vec::new();
    for (i, dets) in detections.iter().enumerate() {
        for d in dets {
            let [x, y, w, h] = d.bbox.to_xywh().map(|v| v as f64);
            out.push(
                DetectionResult::new(i as i64 + 1, d.class_index as i64 + 1, d.score as f64)
                    .with_bbox([x, y, w, h])
                    .with_label(d.label.clone()),
            );
        }
    }
    out
}

/// The evaluation of one epoch: the full report and the score early stopping uses.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// `semcell eval detections`' report.
    pub report: DetectionReport,
    /// mAP@0.5 over the classes with at least `min_instances` ground-truth objects.
    pub map50: f64,
    /// Those classes.
    pub classes: Vec<String>,
}

/// Evaluates `results` against `gt` (boxes), the design's tables included.
pub fn evaluate(
    gt: &Dataset,
    results: &[DetectionResult],
    min_instances: usize,
) -> Result<Evaluation> {
    let config = DetectionConfig {
        iou_type: IouType::Bbox,
        ..DetectionConfig::default()
    };
    let report = if results.is_empty() {
        None
    } else {
        let input = CocoInput::new(gt, results, IouType::Bbox, &Sources::default())?;
        Some(DetectionReport::compute(&input, results.len(), &config)?)
    };
    let Some(report) = report else {
        // pycocotools refuses an empty results list; nothing detected scores 0.
        let dummy = vec![
            DetectionResult::new(gt.images[0].id, gt.categories[0].id, 0.0)
                .with_bbox([0.0, 0.0, 1.0, 1.0]),
        ];
        let input = CocoInput::new(gt, &dummy, IouType::Bbox, &Sources::default())?;
        let report = DetectionReport::compute(&input, 0, &config)?;
        let classes = kept(&report, min_instances);
        return Ok(Evaluation {
            report,
            map50: 0.0,
            classes,
        });
    };
    let classes = kept(&report, min_instances);
    let aps: Vec<f64> = report
        .per_class
        .iter()
        .filter(|c| classes.contains(&c.name))
        .map(|c| c.ap50.max(0.0))
        .collect();
    let map50 = if aps.is_empty() {
        0.0
    } else {
        aps.iter().sum::<f64>() / aps.len() as f64
    };
    Ok(Evaluation {
        report,
        map50,
        classes,
    })
}

/// The score threshold of the exported model: the row of the report's confidence table
/// (precision and recall of all classes pooled, at IoU 0.5, thresholds 0.05-0.95 by
/// 0.05) with the highest F1 = 2PR / (P + R), the lowest threshold on a tie; `None`
/// when no row has an F1 (nothing detected).
pub fn best_f1_score(report: &DetectionReport) -> Option<f32> {
    report
        .confidence
        .iter()
        .filter_map(|r| Some((r.f1?, r.score_threshold)))
        .fold(None, |best: Option<(f64, f64)>, (f, t)| match best {
            Some((bf, _)) if bf >= f => best,
            _ => Some((f, t)),
        })
        .map(|(_, t)| t as f32)
}

/// The classes with at least `min_instances` validation objects; when none has that
/// many (a small validation set), every class with one, so early stopping still has a
/// metric to follow.
fn kept(report: &DetectionReport, min_instances: usize) -> Vec<String> {
    let with = |n: usize| -> Vec<String> {
        report
            .per_class
            .iter()
            .filter(|c| c.n_gt >= n.max(1))
            .map(|c| c.name.clone())
            .collect()
    };
    match with(min_instances) {
        none if none.is_empty() => with(1),
        some => some,
    }
}
