//! An annotation's `segmentation` field in its three COCO forms, and its conversion to
//! an [`Rle`] (pycocotools `annToRLE`).

use serde::{Deserialize, Serialize};

use super::{CocoError, Rle};

/// The `segmentation` of a COCO annotation or result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Segmentation {
    /// One or more polygons `[x0, y0, x1, y1, ...]` (parts of one object).
    Polygons(Vec<Vec<f64>>),
    /// A run-length encoding, compressed or not.
    Rle(RleJson),
}

/// COCO's JSON form of an RLE: `{"size": [h, w], "counts": ...}`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RleJson {
    /// `[height, width]`.
    pub size: [u32; 2],
    /// The runs.
    pub counts: RleCounts,
}

/// The `counts` of an [`RleJson`].
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum RleCounts {
    /// pycocotools' compressed string (what `encode` returns and results files hold).
    Compressed(String),
    /// Plain run lengths (COCO's crowd annotations use this form).
    Uncompressed(Vec<u32>),
}

impl RleJson {
    /// The RLE this JSON describes; its size is its own `size`.
    pub fn to_rle(&self) -> Result<Rle, CocoError> {
        let [height, width] = self.size;
        match &self.counts {
            RleCounts::Compressed(s) => Rle::from_compressed(s, height, width),
            RleCounts::Uncompressed(counts) => Ok(Rle {
                height,
                width,
                counts: counts.clone(),
            }),
        }
    }
}

impl Rle {
    /// The compressed JSON form, as pycocotools' `encode` returns it.
    pub fn to_json(&self) -> RleJson {
        RleJson {
            size: [self.height, self.width],
            counts: RleCounts::Compressed(self.to_compressed()),
        }
    }
}

impl Segmentation {
    /// A compressed-RLE segmentation of `rle`.
    pub fn from_rle(rle: &Rle) -> Segmentation {
        Segmentation::Rle(rle.to_json())
    }

    /// The mask as an RLE, as pycocotools' `annToRLE`: polygons are rasterised at the
    /// image's `height x width` and merged; an RLE keeps its own size. A polygon list
    /// whose first part has 4 numbers or fewer is an error (pycocotools fails on it).
    pub fn to_rle(&self, height: u32, width: u32) -> Result<Rle, CocoError> {
        match self {
            Segmentation::Rle(json) => json.to_rle(),
            Segmentation::Polygons(parts) => {
                let Some(first) = parts.first() else {
                    return Err(CocoError::InvalidPolygon {
                        reason: "empty polygon list".into(),
                    });
                };
                if first.len() <= 4 {
                    // pycocotools reads a 4-number first part as a box and then fails
                    // (TypeError in frBbox); fewer numbers are "not supported".
                    return Err(CocoError::InvalidPolygon {
                        reason: format!(
                            "the first polygon has {} numbers; pycocotools needs more than 4",
                            first.len()
                        ),
                    });
                }
                let rles = parts
                    .iter()
                    .map(|p| Rle::from_polygon(p, height, width))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Rle::merge(&rles, false))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_forms_parse() {
        let poly: Segmentation = serde_json::from_str("[[0, 0, 4, 0, 4, 3]]").unwrap();
        assert!(matches!(poly, Segmentation::Polygons(ref p) if p[0].len() == 6));
        let rle: Segmentation =
            serde_json::from_str(r#"{"size": [3, 4], "counts": "512000"}"#).unwrap();
        assert_eq!(rle.to_rle(0, 0).unwrap().counts, vec![5, 1, 2, 1, 2, 1]);
        let raw: Segmentation =
            serde_json::from_str(r#"{"size": [3, 4], "counts": [5, 1, 2, 1, 2, 1]}"#).unwrap();
        assert_eq!(raw.to_rle(0, 0).unwrap().area(), 3);
        let empty: Segmentation = serde_json::from_str("[]").unwrap();
        assert!(empty.to_rle(3, 4).is_err());
    }

    #[test]
    fn polygons_rasterise_like_pycocotools() {
        // pycocotools 2.0.11: merge(frPyObjects([[0, 0, 4, 0, 4, 3]], 5, 6)) decodes
        // to runs [5, 1, 4, 2, 3, 3, 12] (compressed "5141O19"), area 6, bbox [1, 0, 3, 3].
        let s = Segmentation::Polygons(vec![vec![0.0, 0.0, 4.0, 0.0, 4.0, 3.0]]);
        let rle = s.to_rle(5, 6).unwrap();
        assert_eq!(rle.counts, vec![5, 1, 4, 2, 3, 3, 12]);
        assert_eq!(rle.to_compressed(), "5141O19");
        assert_eq!((rle.area(), rle.to_bbox()), (6, [1.0, 0.0, 3.0, 3.0]));
        // A box-like 4-number first part fails in pycocotools too.
        let b = Segmentation::Polygons(vec![vec![0.0, 0.0, 2.0, 2.0]]);
        assert!(b.to_rle(4, 4).is_err());
    }
}
