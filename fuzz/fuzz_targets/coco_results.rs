//! COCO results JSON: `semcell_io::coco::read_results` on a scratch file, then each
//! detection's mask as an RLE (its own size), area, box, decoded mask and IoU with
//! its box.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_fuzz::{fresh_dir, write};
use semcell_io::coco::{self, Rle};

fuzz_target!(|data: &[u8]| {
    let path = write(&fresh_dir("coco"), "results.json", data);
    let Ok(results) = coco::read_results(&path) else {
        return;
    };
    for r in &results {
        if let Some(seg) = &r.segmentation {
            if let Ok(rle) = seg.to_rle(0, 0) {
                let _ = (rle.area(), rle.to_bbox(), rle.to_mask());
                if let Some(b) = r.bbox {
                    if let Ok(boxed) = Rle::from_bbox(b, rle.height, rle.width) {
                        let _ = coco::iou::rle_iou_one(&rle, &boxed, false);
                    }
                }
            }
        }
    }
});
