//! Greedy non-maximum suppression, class-aware by default.
//!
//! Candidates are visited by decreasing score; ties keep the decoder's order (a stable
//! sort, as `numpy.argsort(-scores, kind="stable")` in `reference/onnx_detect.py`). A
//! candidate is dropped when its IoU with an already kept box of the same class (any
//! class when `class_agnostic`) is strictly greater than `iou_threshold`. IoU uses
//! continuous boxes (`width = x1 - x0`, no `+ 1`), as torchvision and OpenCV do.

use crate::decode::Candidate;

/// Indices of the kept candidates, by decreasing score, at most `max_kept`.
pub fn nms_indices(
    candidates: &[Candidate],
    iou_threshold: f32,
    class_agnostic: bool,
    max_kept: usize,
) -> Vec<usize> {
    let mut order: Vec<usize> = (0..candidates.len()).collect();
    order.sort_by(|&a, &b| candidates[b].score.total_cmp(&candidates[a].score));
    let mut kept: Vec<usize> = Vec::new();
    for i in order {
        if kept.len() >= max_kept {
            break;
        }
        let c = &candidates[i];
        let suppressed = kept.iter().any(|&k| {
            let o = &candidates[k];
            (class_agnostic || o.class_index == c.class_index)
                && o.bbox.iou(&c.bbox) > iou_threshold
        });
        if !suppressed {
            kept.push(i);
        }
    }
    kept
}

/// The kept candidates themselves (see [`nms_indices`]).
pub fn nms(
    candidates: &[Candidate],
    iou_threshold: f32,
    class_agnostic: bool,
    max_kept: usize,
) -> Vec<Candidate> {
    nms_indices(candidates, iou_threshold, class_agnostic, max_kept)
        .into_iter()
        .map(|i| candidates[i])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_core::BBox;

    fn cand(x0: f32, class_index: usize, score: f32) -> Candidate {
        Candidate {
            bbox: BBox::new(x0, 0.0, x0 + 10.0, 10.0),
            class_index,
            score,
        }
    }

    #[test]
    fn suppresses_within_class_only() {
        // Boxes 0 and 1 overlap with IoU 8/12 = 0.667; box 2 overlaps 0 but is class 1.
        let c = [
            cand(0.0, 0, 0.9),
            cand(2.0, 0, 0.8),
            cand(1.0, 1, 0.7),
            cand(30.0, 0, 0.6),
        ];
        assert_eq!(nms_indices(&c, 0.5, false, 100), vec![0, 2, 3]);
        assert_eq!(nms_indices(&c, 0.5, true, 100), vec![0, 3]);
        // IoU 0.667 is not strictly above 0.7: nothing suppressed within class 0.
        assert_eq!(nms_indices(&c, 0.7, false, 100), vec![0, 1, 2, 3]);
        assert_eq!(nms_indices(&c, 0.5, false, 2), vec![0, 2]);
    }

    #[test]
    fn ties_keep_decoder_order() {
        // Equal scores, identical boxes: the first one emitted wins.
        let c = [cand(0.0, 0, 0.5), cand(0.0, 0, 0.5), cand(0.0, 0, 0.9)];
        assert_eq!(nms_indices(&c, 0.5, false, 10), vec![2]);
        let d = [cand(0.0, 0, 0.5), cand(0.0, 0, 0.5)];
        assert_eq!(nms_indices(&d, 0.5, false, 10), vec![0]);
    }
}
