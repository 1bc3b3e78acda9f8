//! How a thread budget is spent on the crops of one frame: a segmenter loaded with two
//! threads has two lanes of one thread and a whole-budget run for a crop that goes
//! alone; both widths give the same outputs, and `segmenter_masks` (side by side, the
//! odd crop alone) gives the masks of one crop after another. Runs on the committed
//! DeepLabV3 (no shared data needed), with tract and, when present, ONNX Runtime.

use semcell_core::{BBox, Image, RgbImage};
use semcell_perception::backend::auto::choose;
use semcell_perception::segment::{segmenter_mask, segmenter_masks, SegmentConfig, Segmenter};
use semcell_perception::segment::{ScoreMap, SegmentTimings};
use semcell_perception::{BackendKind, BackendOptions, BackendRequest, ModelDirs, RunWidth};

/// A 160x120 frame with structure (gradients and a bright block), so masks are not empty.
fn frame() -> RgbImage {
    Image::from_fn(160, 120, |x, y| {
        if (40..90).contains(&x) && (30..80).contains(&y) {
            [230, 40, 40]
        } else {
            [(x * 255 / 160) as u8, (y * 255 / 120) as u8, 90]
        }
    })
}

fn kinds() -> Vec<BackendKind> {
    let mut kinds = vec![BackendKind::Tract];
    let dirs = ModelDirs::discover(&[]);
    if choose(BackendRequest::Auto, &dirs).backend == BackendKind::Ort {
        kinds.push(BackendKind::Ort);
    } else if semcell_testkit::references_required() && cfg!(feature = "ort") {
        panic!("ONNX Runtime is required here (SEMCELL_REQUIRE_REFERENCES) but not found");
    } else {
        eprintln!("SKIP the ort half: no ONNX Runtime library found or built without `ort`");
    }
    kinds
}

fn load(kind: BackendKind, threads: usize) -> Segmenter {
    let model = ModelDirs::discover(&[])
        .find("deeplabv3")
        .expect("deeplabv3 spec");
    Segmenter::load(&model, &BackendOptions { kind, threads }).expect("DeepLabV3 loads")
}

/// The largest difference between two score maps of the same size.
fn max_difference(a: &ScoreMap<'_>, b: &ScoreMap<'_>) -> f32 {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let mut worst = 0.0f32;
    for y in 0..a.height() {
        for x in 0..a.width() {
            for c in 0..a.channels() {
                worst = worst.max((a.get(x, y, c) - b.get(x, y, c)).abs());
            }
        }
    }
    worst
}

#[test]
fn a_split_that_another_tensor_crosses_is_refused_naming_the_model() {
    let mut model = ModelDirs::discover(&[])
        .find("deeplabv3")
        .expect("deeplabv3 spec");
    // Inside a residual block: the block's input is read again by its `add`.
    model.spec.segmenter.as_mut().unwrap().split =
        "MobilenetV2/expanded_conv_2/expand/Relu6".into();
    let options = BackendOptions {
        kind: BackendKind::Tract,
        threads: 2,
    };
    let err = Segmenter::load(&model, &options)
        .err()
        .expect("refused")
        .to_string();
    assert!(
        err.contains("deeplab_v3_1_default_1.opset11.onnx") && err.contains("not a clean cut"),
        "{err}"
    );
}

#[test]
fn lane_and_budget_runs_agree_and_are_sized_as_the_budget_says() {
    let img = frame();
    for kind in kinds() {
        let seg = load(kind, 2);
        assert_eq!(seg.lanes(), 2, "{kind}: two threads are two lanes");
        assert_eq!(
            seg.model().backend.threads(),
            2,
            "{kind}: a run alone has the whole budget"
        );
        let lane = seg
            .run_tensor_with(seg.prepare(&img), RunWidth::Lane)
            .unwrap();
        let whole = seg
            .run_tensor_with(seg.prepare(&img), RunWidth::Budget)
            .unwrap();
        let (a, b) = (lane.scores(), whole.scores());
        let worst = max_difference(&a, &b);
        let mut scale = 0.0f32;
        for y in 0..b.height() {
            for x in 0..b.width() {
                for c in 0..b.channels() {
                    scale = scale.max(b.get(x, y, c).abs());
                }
            }
        }
        eprintln!("{kind}: lane vs budget run differ by {worst:.2e} (max |logit| {scale:.1})");
        assert!(worst <= 1e-4 * scale.max(1.0), "{kind}: {worst}");
        // The model in two parts (the spec's `split`) gives the whole model's scores.
        let split = seg.split().expect("two lanes load the spec's split");
        let parts = seg
            .output_of(split.run(seg.prepare(&img)).unwrap())
            .unwrap();
        let worst = max_difference(&parts.scores(), &lane.scores());
        eprintln!("{kind}: head + tail vs the whole model differ by {worst:.2e}");
        assert!(worst <= 1e-5 * scale.max(1.0), "{kind}: {worst}");
        let one = load(kind, 1);
        assert_eq!((one.lanes(), one.model().backend.threads()), (1, 1));
        assert!(one.split().is_none(), "{kind}: one lane needs no split");
    }
}

#[test]
fn side_by_side_crops_with_a_lone_last_crop_equal_one_after_another() {
    let img = frame();
    let config = SegmentConfig::default();
    // Three crops on two lanes: two side by side, the third in two parts (the split
    // model's head on one lane first, its tail on the lane that finishes first).
    let jobs: Vec<(BBox, usize)> = [
        BBox::new(30.0, 20.0, 100.0, 90.0),
        BBox::new(0.0, 0.0, 80.0, 60.0),
        BBox::new(70.0, 50.0, 160.0, 120.0),
    ]
    .into_iter()
    .map(|b| (b, 0))
    .collect();
    for kind in kinds() {
        let seg = load(kind, 2);
        for n in 1..=jobs.len() {
            let mut t = SegmentTimings::default();
            let together = segmenter_masks(&img, &jobs[..n], &seg, &config, &mut t).unwrap();
            assert_eq!(together.len(), n);
            for (i, (bbox, class)) in jobs[..n].iter().enumerate() {
                let mut t = SegmentTimings::default();
                let alone = segmenter_mask(&img, bbox, &seg, *class, &config, &mut t).unwrap();
                let differ = alone
                    .pixels()
                    .iter()
                    .zip(together[i].pixels())
                    .filter(|(a, b)| a != b)
                    .count();
                // Thread counts change float sums in the last bits: a pixel or two at
                // a class boundary may flip, no more.
                assert!(
                    differ <= 2,
                    "{kind}: {n} crops, crop {i}: {differ} pixels differ"
                );
                assert!(alone.count() > 0, "{kind}: crop {i} has an empty mask");
            }
        }
    }
}
