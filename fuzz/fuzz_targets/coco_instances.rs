//! COCO instances JSON: `semcell_io::coco::read_dataset` on a scratch file, then what
//! the evaluation does with each annotation: its mask as an RLE at the image's size
//! (polygons rasterised, compressed strings decoded), area, box, decoded mask, IoU with
//! itself.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_fuzz::{fresh_dir, write};
use semcell_io::coco::{self, Rle};

fuzz_target!(|data: &[u8]| {
    let path = write(&fresh_dir("coco"), "instances.json", data);
    let Ok(ds) = coco::read_dataset(&path) else {
        return;
    };
    for ann in &ds.annotations {
        let image = ds.images.iter().find(|i| i.id == ann.image_id);
        let (h, w) = image.map_or((0, 0), |i| (i.height.unwrap_or(0), i.width.unwrap_or(0)));
        if let Some(seg) = &ann.segmentation {
            if let Ok(rle) = seg.to_rle(h, w) {
                let _ = (rle.area(), rle.to_bbox(), rle.to_compressed(), rle.to_mask());
                let _ = coco::iou::rle_iou_one(&rle, &rle, ann.iscrowd.unwrap_or(false));
                let _ = Rle::merge(&[rle.clone(), rle], false);
            }
        }
        if let Some(b) = ann.bbox {
            let _ = coco::iou::bbox_iou_one(&b, &b, false);
        }
    }
});
