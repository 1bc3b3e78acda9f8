//! The labelled views and crops of `semcell dataset synth`: a crop covering the whole
//! view is labelled as the view is, and a crop's boxes are the view's boxes cut to the
//! window and moved to its anchor (Eq. 4.3-4.4), for every object that keeps enough
//! pixels in it.

use semcell_core::PixelWindow;
use semcell_synth::{labelled_crop, labelled_views, SynthCell, SynthConfig};

fn cell() -> SynthCell {
    SynthCell::generate(&SynthConfig {
        frames: 2,
        width: 320,
        height: 240,
        ..SynthConfig::with_seed(3)
    })
    .unwrap()
}

#[test]
fn a_whole_view_crop_is_labelled_as_the_view() {
    let cell = cell();
    let dir = tempfile::tempdir().unwrap();
    let views = labelled_views(&cell, dir.path(), "v", "train", 30).unwrap();
    for (i, view) in views.iter().enumerate() {
        let f = &cell.frames[i];
        let (w, h) = f.frame.color.size();
        let crop = labelled_crop(
            &cell,
            i,
            &PixelWindow::full(w, h),
            &f.frame.color,
            &dir.path().join(format!("c{i}.png")),
            "train",
            30,
        )
        .unwrap();
        assert!(!view.objects.is_empty());
        let boxes = |im: &semcell_io::labels::LabelledImage| -> Vec<_> {
            im.objects.iter().map(|o| (o.class, o.bbox)).collect()
        };
        assert_eq!(boxes(view), boxes(&crop), "view {i}");
        assert_eq!((crop.width, crop.height), (w, h));
    }
}

#[test]
fn a_crops_boxes_are_the_views_cut_to_the_window() {
    let cell = cell();
    let dir = tempfile::tempdir().unwrap();
    let f = &cell.frames[0];
    let window = PixelWindow::new(60, 40, 200, 150);
    let color = f.frame.color.crop(&window).unwrap();
    let crop = labelled_crop(
        &cell,
        0,
        &window,
        &color,
        &dir.path().join("c.png"),
        "valid",
        1,
    )
    .unwrap();
    assert_eq!(crop.split.as_deref(), Some("valid"));
    assert_eq!((crop.width, crop.height), (200, 150));
    let views = labelled_views(&cell, dir.path(), "v", "train", 1).unwrap();
    let mut matched = 0;
    for o in &crop.objects {
        let [x0, y0, x1, y1] = o.bbox;
        assert!(
            x0 >= 0.0 && y0 >= 0.0 && x1 <= 200.0 && y1 <= 150.0,
            "{:?}",
            o.bbox
        );
        // Inside the view's box of the same class, moved to the anchor.
        let inside = views[0].objects.iter().any(|v| {
            let [a0, b0, a1, b1] = v.bbox;
            v.class == o.class
                && x0 + 60.0 >= a0
                && y0 + 40.0 >= b0
                && x1 + 60.0 <= a1
                && y1 + 40.0 <= b1
        });
        assert!(inside, "{:?} of class {:?}", o.bbox, o.class);
        matched += 1;
    }
    assert!(matched > 0, "the window shows no object");
    assert!(crop.file.is_file());
}
