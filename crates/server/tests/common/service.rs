//! `TestService`: a realistic [`CellService`] for the server's tests. It reads frames
//! (current, uploaded, files, datasets), "detects" by colour on synthetic frames,
//! reports progress in steps that take real time, keeps its ontology in
//! `<cell>/ontology.json` (the product's `semcell_ontology::Ontology`, saved atomically),
//! searches only the regions the ontology gives, and fails like an engine does
//! (unreadable frames, missing relations). Its jobs are slow on purpose (`step_delay`),
//! so the API tests can watch progress and provoke 409s; the real engine is tested in
//! `engine_api.rs` and the browser test.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use semcell_ontology::{Ontology, Relation};
use semcell_server::dto::*;
use semcell_server::{CellService, FrameSource, Progress, ServiceError};

use super::frames;
use super::perceive::{self, measure, pixels};
use super::scene::{self, CLASSES, UNSEEN_DYNAMIC, UNSEEN_STATIC};

/// Margin around a static object's box when searching it, pixels.
pub const ROI_MARGIN_PX: f32 = 6.0;

/// The test service.
pub struct TestService {
    cell: PathBuf,
    step_delay: Duration,
    survey: Mutex<Option<SurveyResult>>,
    /// The real ontology type, so the set/replace/remove semantics are the product's.
    ontology: Mutex<Ontology>,
}

impl TestService {
    /// A service over `cell` whose jobs take 5 steps of `step_delay` each.
    pub fn new(cell: &Path, step_delay: Duration) -> Self {
        let ontology =
            Ontology::load_or_empty(semcell_ontology::cell_file(cell)).unwrap_or_default();
        Self {
            cell: cell.to_path_buf(),
            step_delay,
            survey: Mutex::new(None),
            ontology: Mutex::new(ontology),
        }
    }

    fn step(&self, progress: &Progress, fraction: f32, stage: &str) {
        progress.report(fraction, stage);
        std::thread::sleep(self.step_delay);
    }

    /// Applies `change` to a copy of the ontology, saves it atomically, and keeps it.
    fn change(
        &self,
        change: impl FnOnce(&mut Ontology) -> Result<(), ServiceError>,
    ) -> Result<Vec<Relation>, ServiceError> {
        let mut o = self.ontology.lock().unwrap();
        let mut next = o.clone();
        change(&mut next)?;
        let path = semcell_ontology::cell_file(&self.cell);
        next.save(&path)
            .map_err(|e| ServiceError::Failed(format!("{}: {e}", path.display())))?;
        *o = next;
        Ok(relations(&o))
    }
}

/// The relations, in file order.
fn relations(o: &Ontology) -> Vec<Relation> {
    o.relations().to_vec()
}

impl CellService for TestService {
    fn info(&self) -> CellInfo {
        CellInfo {
            cell: self.cell.display().to_string(),
            perception: "test perception (colour lookup)".into(),
            data: "the test cell".into(),
            note: None,
        }
    }

    fn labels(&self) -> Result<Labels, ServiceError> {
        let pick = |s: bool| {
            CLASSES
                .iter()
                .filter(move |c| c.2 == s)
                .map(|c| c.0.to_string())
        };
        Ok(Labels {
            static_objects: pick(true).chain(UNSEEN_STATIC.map(String::from)).collect(),
            dynamic_objects: pick(false)
                .chain(UNSEEN_DYNAMIC.map(String::from))
                .collect(),
        })
    }

    fn frames(&self) -> Result<Vec<FrameOption>, ServiceError> {
        Ok(vec![FrameOption {
            title: "current camera frame".into(),
            frame: FrameRef::Current,
        }])
    }

    fn stored_survey(&self) -> Result<Option<SurveyResult>, ServiceError> {
        Ok(self.survey.lock().unwrap().clone())
    }

    fn ontology(&self) -> Result<Vec<Relation>, ServiceError> {
        Ok(relations(&self.ontology.lock().unwrap()))
    }

    fn set_relation(&self, relation: &Relation) -> Result<Vec<Relation>, ServiceError> {
        let r = relation.clone();
        self.change(|o| {
            o.set(r);
            Ok(())
        })
    }

    fn remove_relation(&self, dynamic_object: &str) -> Result<Vec<Relation>, ServiceError> {
        self.change(|o| {
            o.remove(dynamic_object)
                .map(|_| ())
                .ok_or_else(|| ServiceError::NotFound {
                    what: format!("relation for {dynamic_object:?}"),
                })
        })
    }

    fn survey(
        &self,
        frame: &FrameSource,
        progress: &Progress,
    ) -> Result<SurveyResult, ServiceError> {
        self.step(progress, 0.05, "reading frame");
        let f = frames::load(frame)?;
        self.step(progress, 0.3, "detecting static objects");
        let labels = perceive::labels_of(&f.color);
        let mut objects = Vec::new();
        let mut static_labels = image::ImageBuffer::new(f.k.width, f.k.height);
        for (i, (label, _, is_static)) in CLASSES.iter().enumerate() {
            let id = i as u16 + 1;
            let px = pixels(&labels, id, None);
            let Some(found) = measure(&px, &f.depth, &f.k).filter(|_| *is_static) else {
                continue;
            };
            for &(x, y) in &px {
                static_labels.put_pixel(x, y, image::Luma([id]));
            }
            objects.push(StaticObject {
                label: label.to_string(),
                score: 0.95 - 0.05 * i as f32,
                bbox: found.bbox,
                centroid_px: Some(found.centroid_px),
                geometry: found.geometry,
            });
        }
        self.step(progress, 0.6, "segmenting static objects");
        let boxes: Vec<_> = objects
            .iter()
            .map(|o| (scene::class_id(&o.label).unwrap_or(0), o.bbox))
            .collect();
        let images = Images {
            detections_png: scene::png_rgb(&perceive::draw_boxes(&f.color, &boxes)),
            masks_png: scene::png_rgb(&perceive::blend_labels(&f.color, &static_labels)),
            labels_png: scene::png_u16(&static_labels),
        };
        self.step(progress, 0.9, "storing the survey");
        let result = SurveyResult {
            frame: FrameInfo {
                name: f.name.clone(),
                width: f.k.width,
                height: f.k.height,
            },
            objects,
            images,
            scene: Some(perceive::scene3d(&f.color, &f.depth, &static_labels, &f.k)),
        };
        *self.survey.lock().unwrap() = Some(result.clone());
        Ok(result)
    }

    fn reconstruct(
        &self,
        frame: &FrameSource,
        object: Option<&str>,
        progress: &Progress,
    ) -> Result<OnlineResult, ServiceError> {
        let survey = self
            .survey
            .lock()
            .unwrap()
            .clone()
            .ok_or(ServiceError::NoSurvey)?;
        let ontology = self.ontology()?;
        let wanted: Vec<Relation> = match object {
            Some(o) => vec![ontology
                .iter()
                .find(|r| r.dynamic == o)
                .cloned()
                .ok_or_else(|| ServiceError::NotFound {
                    what: format!("ontology relation for {o:?}"),
                })?],
            None => ontology.clone(),
        };
        self.step(progress, 0.05, "reading frame");
        let f = frames::load(frame)?;
        let labels = perceive::labels_of(&f.color);
        self.step(progress, 0.25, "searching the ontology's regions");
        let mut merged = image::ImageBuffer::from_fn(f.k.width, f.k.height, |x, y| {
            let l = labels.get_pixel(x, y).0[0];
            image::Luma([if CLASSES.get(l as usize - 1).is_some_and(|c| c.2) {
                l
            } else {
                0
            }])
        });
        let mut answers = Vec::new();
        let mut detections: Vec<Detected> = survey
            .objects
            .iter()
            .map(|o| Detected {
                label: o.label.clone(),
                score: o.score,
                bbox: o.bbox,
                kind: ObjectKind::Static,
            })
            .collect();
        for rel in &wanted {
            let regions: Vec<_> = survey
                .objects
                .iter()
                .filter(|o| o.label == rel.static_object)
                .map(|o| o.bbox.expanded(ROI_MARGIN_PX))
                .collect();
            let id = scene::class_id(&rel.dynamic).unwrap_or(u16::MAX);
            let px: Vec<_> = regions
                .iter()
                .flat_map(|r| pixels(&labels, id, Some(*r)))
                .collect();
            let found = measure(&px, &f.depth, &f.k);
            if found.is_some() {
                for &(x, y) in &px {
                    merged.put_pixel(x, y, image::Luma([id]));
                }
            }
            answers.push(perceive::answer(rel, found.as_ref(), &regions));
            if let Some(fd) = &found {
                detections.push(Detected {
                    label: rel.dynamic.clone(),
                    score: 0.9,
                    bbox: fd.bbox,
                    kind: ObjectKind::Dynamic,
                });
            }
        }
        self.step(progress, 0.6, "projecting labels into 3D");
        let boxes: Vec<_> = detections
            .iter()
            .map(|d| (scene::class_id(&d.label).unwrap_or(0), d.bbox))
            .collect();
        let images = Images {
            detections_png: scene::png_rgb(&perceive::draw_boxes(&f.color, &boxes)),
            masks_png: scene::png_rgb(&perceive::blend_labels(&f.color, &merged)),
            labels_png: scene::png_u16(&merged),
        };
        self.step(progress, 0.9, "building the octree");
        Ok(OnlineResult {
            frame: FrameInfo {
                name: f.name.clone(),
                width: f.k.width,
                height: f.k.height,
            },
            request: object.map(str::to_string),
            answers,
            detections,
            images,
            scene: perceive::scene3d(&f.color, &f.depth, &merged, &f.k),
        })
    }
}
