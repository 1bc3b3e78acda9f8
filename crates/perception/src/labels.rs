//! Label files (one class name per line) and the COCO category ids.

use std::path::Path;

use crate::PerceptionError;

/// The 80 COCO detection classes in the order detectors trained on COCO use.
pub const COCO80: [&str; 80] = [
    "person",
    "bicycle",
    "car",
    "motorcycle",
    "airplane",
    "bus",
    "train",
    "truck",
    "boat",
    "traffic light",
    "fire hydrant",
    "stop sign",
    "parking meter",
    "bench",
    "bird",
    "cat",
    "dog",
    "horse",
    "sheep",
    "cow",
    "elephant",
    "bear",
    "zebra",
    "giraffe",
    "backpack",
    "umbrella",
    "handbag",
    "tie",
    "suitcase",
    "frisbee",
    "skis",
    "snowboard",
    "sports ball",
    "kite",
    "baseball bat",
    "baseball glove",
    "skateboard",
    "surfboard",
    "tennis racket",
    "bottle",
    "wine glass",
    "cup",
    "fork",
    "knife",
    "spoon",
    "bowl",
    "banana",
    "apple",
    "sandwich",
    "orange",
    "broccoli",
    "carrot",
    "hot dog",
    "pizza",
    "donut",
    "cake",
    "chair",
    "couch",
    "potted plant",
    "bed",
    "dining table",
    "toilet",
    "tv",
    "laptop",
    "mouse",
    "remote",
    "keyboard",
    "cell phone",
    "microwave",
    "oven",
    "toaster",
    "sink",
    "refrigerator",
    "book",
    "clock",
    "vase",
    "scissors",
    "teddy bear",
    "hair drier",
    "toothbrush",
];

/// COCO's original category ids (1..=90, with gaps) of [`COCO80`], index for index.
pub const COCO80_CATEGORY_IDS: [u32; 80] = [
    1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 27, 28,
    31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55,
    56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 67, 70, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 84,
    85, 86, 87, 88, 89, 90,
];

/// Reads a label file: one name per line, surrounding whitespace trimmed; trailing
/// empty lines are ignored, empty lines in between are errors (they would shift
/// every following class).
pub fn read_labels(path: &Path) -> Result<Vec<String>, PerceptionError> {
    let text = std::fs::read_to_string(path).map_err(|e| PerceptionError::io(path, e))?;
    let mut names: Vec<String> = text.lines().map(|l| l.trim().to_string()).collect();
    while names.last().is_some_and(|n| n.is_empty()) {
        names.pop();
    }
    if let Some(i) = names.iter().position(|n| n.is_empty()) {
        return Err(PerceptionError::Spec {
            path: path.to_path_buf(),
            message: format!(
                "line {} is empty (a label file has one name per line)",
                i + 1
            ),
        });
    }
    if names.is_empty() {
        return Err(PerceptionError::Spec {
            path: path.to_path_buf(),
            message: "the label file is empty".into(),
        });
    }
    Ok(names)
}

/// True when `labels` are exactly the COCO-80 classes in order.
pub fn is_coco80(labels: &[String]) -> bool {
    labels.len() == 80 && labels.iter().zip(COCO80).all(|(a, b)| a == b)
}

/// The category id to write in COCO results for class `index` of `labels`: COCO's
/// original id when the labels are COCO-80, else `index + 1`.
pub fn category_id(labels: &[String], index: usize) -> u32 {
    if is_coco80(labels) {
        COCO80_CATEGORY_IDS
            .get(index)
            .copied()
            .unwrap_or(index as u32 + 1)
    } else {
        index as u32 + 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coco_ids_skip_the_gaps() {
        let labels: Vec<String> = COCO80.iter().map(|s| s.to_string()).collect();
        assert!(is_coco80(&labels));
        // "stop sign" is id 13 (12 is unused), "tv" 72, "toothbrush" 90.
        assert_eq!(category_id(&labels, 11), 13);
        assert_eq!(category_id(&labels, 62), 72);
        assert_eq!(category_id(&labels, 79), 90);
        let voc = vec!["background".to_string(), "aeroplane".to_string()];
        assert_eq!(category_id(&voc, 1), 2);
    }

    #[test]
    fn label_files_reject_holes() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("l.txt");
        std::fs::write(&p, "a\n b \n\n").unwrap();
        assert_eq!(read_labels(&p).unwrap(), vec!["a", "b"]);
        std::fs::write(&p, "a\n\nb\n").unwrap();
        assert!(read_labels(&p)
            .unwrap_err()
            .to_string()
            .contains("line 2 is empty"));
    }
}
