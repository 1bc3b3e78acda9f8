//! Ground truth and results as COCOeval sees them after `loadRes` and `_prepare`:
//! grouped by (category, image), in file order, with pycocotools' rules for ids, areas
//! and ignore flags.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::{Path, PathBuf};

use semcell_io::coco::{Dataset, DetectionResult, Rle, Segmentation};

use super::IouType;
use crate::EvalError;

/// The geometry compared by the evaluation.
#[derive(Debug, Clone)]
pub(crate) enum Geometry {
    /// COCO `[x, y, w, h]`.
    Box([f64; 4]),
    /// A mask.
    Mask(Rle),
}

/// One ground-truth object.
#[derive(Debug, Clone)]
pub(crate) struct GtObject {
    pub id: i64,
    pub area: f64,
    pub crowd: bool,
    pub geometry: Geometry,
}

/// One detection (in results-file order, which breaks score ties as in `loadRes`).
#[derive(Debug, Clone)]
pub(crate) struct DtObject {
    pub score: f64,
    pub area: f64,
    pub geometry: Geometry,
}

/// The objects of one (category, image) pair.
#[derive(Debug, Clone, Default)]
pub(crate) struct Cell {
    pub gt: Vec<GtObject>,
    pub dt: Vec<DtObject>,
}

/// Where the inputs came from, for error messages.
#[derive(Debug, Clone)]
pub struct Sources {
    /// The ground-truth (instances) file.
    pub gt: PathBuf,
    /// The results file.
    pub dt: PathBuf,
}

impl Default for Sources {
    fn default() -> Self {
        Sources {
            gt: PathBuf::from("<ground truth>"),
            dt: PathBuf::from("<results>"),
        }
    }
}

/// Ground truth and detections ready for [`super::evaluate`].
#[derive(Debug, Clone)]
pub struct CocoInput {
    pub(crate) iou_type: IouType,
    /// Sorted unique image ids of the ground truth.
    pub(crate) img_ids: Vec<i64>,
    /// Sorted unique category ids of the ground truth.
    pub(crate) cat_ids: Vec<i64>,
    /// Category names by index of `cat_ids`.
    pub(crate) cat_names: Vec<String>,
    /// Non-empty cells keyed by (category index, image index).
    pub(crate) cells: BTreeMap<(usize, usize), Cell>,
    /// Detections whose category is not in the ground truth (ignored, as pycocotools).
    pub(crate) unknown_category_dets: usize,
}

impl CocoInput {
    /// Groups `gt` and `results` as pycocotools' `loadRes` + `COCOeval._prepare` do.
    ///
    /// Errors (pycocotools crashes or asserts on each of these): a detection on an image
    /// that is not in the ground truth, an empty results list, results whose first entry
    /// has neither a box nor a mask, missing `area`/`iscrowd`/`bbox`/`segmentation`
    /// fields where the evaluation needs them, duplicate annotation ids.
    pub fn new(
        gt: &Dataset,
        results: &[DetectionResult],
        iou_type: IouType,
        sources: &Sources,
    ) -> Result<CocoInput, EvalError> {
        let mut img_size: HashMap<i64, (Option<u32>, Option<u32>)> = HashMap::new();
        for img in &gt.images {
            img_size.insert(img.id, (img.height, img.width));
        }
        let mut img_ids: Vec<i64> = img_size.keys().copied().collect();
        img_ids.sort_unstable();
        let mut names: BTreeMap<i64, String> = BTreeMap::new();
        for c in &gt.categories {
            names.insert(c.id, c.name.clone());
        }
        let cat_ids: Vec<i64> = names.keys().copied().collect();
        let cat_names: Vec<String> = names.into_values().collect();
        let img_index: HashMap<i64, usize> =
            img_ids.iter().enumerate().map(|(i, &id)| (id, i)).collect();
        let cat_index: HashMap<i64, usize> =
            cat_ids.iter().enumerate().map(|(k, &id)| (id, k)).collect();
        let size_of = |path: &Path, what: &str, img: i64| -> Result<(u32, u32), EvalError> {
            match img_size.get(&img) {
                Some((Some(h), Some(w))) => Ok((*h, *w)),
                _ => Err(EvalError::invalid(
                    path,
                    format!(
                        "{what}: image {img} has no width/height, needed to rasterise polygons"
                    ),
                )),
            }
        };

        let mut cells: BTreeMap<(usize, usize), Cell> = BTreeMap::new();
        let mut seen_ids = HashSet::new();
        for ann in &gt.annotations {
            let what = format!("annotation {}", ann.id);
            if !seen_ids.insert(ann.id) {
                return Err(EvalError::invalid(
                    &sources.gt,
                    format!("{what} appears twice (annotation ids must be unique)"),
                ));
            }
            let (Some(&i), Some(&k)) = (
                img_index.get(&ann.image_id),
                cat_index.get(&ann.category_id),
            ) else {
                continue; // not evaluated by pycocotools either
            };
            let need =
                |field: &str| EvalError::invalid(&sources.gt, format!("{what} has no `{field}`"));
            let area = ann.area.ok_or_else(|| need("area"))?;
            let crowd = ann.iscrowd.ok_or_else(|| need("iscrowd"))?;
            let geometry = match iou_type {
                IouType::Bbox => Geometry::Box(ann.bbox.ok_or_else(|| need("bbox"))?),
                IouType::Segm => {
                    let seg = ann
                        .segmentation
                        .as_ref()
                        .ok_or_else(|| need("segmentation"))?;
                    let (h, w) = match seg {
                        Segmentation::Rle(_) => (0, 0),
                        Segmentation::Polygons(_) => size_of(&sources.gt, &what, ann.image_id)?,
                    };
                    let rle = seg
                        .to_rle(h, w)
                        .map_err(|e| EvalError::invalid(&sources.gt, format!("{what}: {e}")))?;
                    Geometry::Mask(rle)
                }
            };
            let obj = GtObject {
                id: ann.id,
                area,
                crowd,
                geometry,
            };
            cells.entry((k, i)).or_default().gt.push(obj);
        }

        let Some(first) = results.first() else {
            return Err(EvalError::invalid(
                &sources.dt,
                "no detections (pycocotools' loadRes cannot load an empty results list either)",
            ));
        };
        // loadRes decides by the first result: boxes if it has one, else masks.
        let box_results = first.bbox.is_some();
        if !box_results && first.segmentation.is_none() {
            return Err(EvalError::invalid(
                &sources.dt,
                "detection 0 has neither `bbox` nor `segmentation`",
            ));
        }
        let mut unknown_category_dets = 0;
        for (n, r) in results.iter().enumerate() {
            let what = format!(
                "detection {n} (image {}, category {})",
                r.image_id, r.category_id
            );
            let Some(&i) = img_index.get(&r.image_id) else {
                return Err(EvalError::invalid(
                    &sources.dt,
                    format!(
                        "{what}: image {} is not in the ground truth {:?}",
                        r.image_id, sources.gt
                    ),
                ));
            };
            let fail =
                |reason: String| EvalError::invalid(&sources.dt, format!("{what}: {reason}"));
            let (area, bbox, mask) = if box_results {
                let b = r.bbox.ok_or_else(|| {
                    fail("no `bbox` (the first detection has one, so all must)".into())
                })?;
                (b[2] * b[3], b, None)
            } else {
                let Some(Segmentation::Rle(json)) = &r.segmentation else {
                    return Err(fail(
                        "needs a compressed-RLE `segmentation` (the first detection has no box)"
                            .into(),
                    ));
                };
                if !matches!(json.counts, semcell_io::coco::RleCounts::Compressed(_)) {
                    return Err(fail(
                        "mask results need compressed RLE counts, as pycocotools".into(),
                    ));
                }
                let rle = json.to_rle().map_err(|e| fail(e.to_string()))?;
                let b = r.bbox.unwrap_or_else(|| rle.to_bbox());
                (rle.area() as f64, b, Some(rle))
            };
            let Some(&k) = cat_index.get(&r.category_id) else {
                unknown_category_dets += 1;
                continue;
            };
            let geometry = match iou_type {
                IouType::Bbox => Geometry::Box(bbox),
                IouType::Segm => Geometry::Mask(match (mask, &r.segmentation) {
                    (Some(rle), _) => rle,
                    (None, Some(seg)) => {
                        let (h, w) = match seg {
                            Segmentation::Rle(_) => (0, 0),
                            Segmentation::Polygons(_) => size_of(&sources.dt, &what, r.image_id)?,
                        };
                        seg.to_rle(h, w).map_err(|e| fail(e.to_string()))?
                    }
                    (None, None) => {
                        // loadRes gives a box-only result the box as its polygon.
                        let (h, w) = size_of(&sources.dt, &what, r.image_id)?;
                        let [x, y, bw, bh] = bbox;
                        let poly = Segmentation::Polygons(vec![vec![
                            x,
                            y,
                            x,
                            y + bh,
                            x + bw,
                            y + bh,
                            x + bw,
                            y,
                        ]]);
                        poly.to_rle(h, w).map_err(|e| fail(e.to_string()))?
                    }
                }),
            };
            let obj = DtObject {
                score: r.score,
                area,
                geometry,
            };
            cells.entry((k, i)).or_default().dt.push(obj);
        }
        if unknown_category_dets > 0 {
            tracing::warn!(
                "{unknown_category_dets} detections in {:?} have categories that are not in the ground truth; ignored (as pycocotools)",
                sources.dt
            );
        }
        Ok(CocoInput {
            iou_type,
            img_ids,
            cat_ids,
            cat_names,
            cells,
            unknown_category_dets,
        })
    }

    /// Sorted image ids of the ground truth.
    pub fn image_ids(&self) -> &[i64] {
        &self.img_ids
    }

    /// Sorted category ids of the ground truth.
    pub fn category_ids(&self) -> &[i64] {
        &self.cat_ids
    }

    /// Category names, in the order of [`CocoInput::category_ids`].
    pub fn category_names(&self) -> &[String] {
        &self.cat_names
    }

    /// Boxes or masks.
    pub fn iou_type(&self) -> IouType {
        self.iou_type
    }

    /// Detections ignored because their category is not in the ground truth.
    pub fn unknown_category_detections(&self) -> usize {
        self.unknown_category_dets
    }
}
