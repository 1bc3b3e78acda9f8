//! The engine's records as the server's DTOs, and its errors as [`ServiceError`]s.
//!
//! # Coordinate system
//! Camera frame of the processed frame (x right, y down, z forward), as the engine's
//! `*_m` fields; world-frame values stay in the cell store's files.
//!
//! # Units
//! Metres, pixels.

use semcell_core::RgbdFrame;
use semcell_recon::answer::Answer as ReconAnswer;
use semcell_recon::engine::{OnlineRun, SurveyRun};
use semcell_recon::records::{StaticObject as ReconStatic, Survey};
use semcell_recon::ReconError;

use super::images;
use crate::dto::{
    Answer, Detected, FrameInfo, Images, ObjectKind, OnlineResult, Scene3d, StaticObject,
    SurveyResult,
};
use crate::error::ServiceError;

/// An engine error: no survey -> [`ServiceError::NoSurvey`]; the user's input (a bad
/// file, request, ontology, or a store that is missing, old or corrupt) -> `BadInput`;
/// anything else -> `Failed`.
pub fn recon_error(e: ReconError) -> ServiceError {
    match e {
        ReconError::NoSurvey { .. } => ServiceError::NoSurvey,
        e if e.is_bad_input() => ServiceError::BadInput {
            path: None,
            message: e.to_string(),
        },
        e => ServiceError::Failed(e.to_string()),
    }
}

/// A fresh survey of `frame`, with overlays drawn on it and its static scene in 3D.
pub(crate) fn survey_result(
    frame: &RgbdFrame,
    run: &SurveyRun,
    scene: Option<Scene3d>,
) -> Result<SurveyResult, ServiceError> {
    let s = &run.output.survey;
    Ok(SurveyResult {
        frame: frame_info(&s.frame.name, s.frame.width, s.frame.height),
        objects: s.objects.iter().map(static_object).collect(),
        images: Images {
            detections_png: images::survey_boxes(frame, s)?,
            masks_png: images::label_overlay(frame, &run.output.labels, &s.classes)?,
            labels_png: images::read_png(&run.dir.join("static_labels.png"))?,
        },
        scene,
    })
}

/// The survey a cell store already holds. Its frame is not stored, so both overlays
/// are the stored `overlay.png` (masks, boxes and labels) and there is no 3D scene.
pub(crate) fn stored_survey_result(
    survey: &Survey,
    dir: &std::path::Path,
) -> Result<SurveyResult, ServiceError> {
    let overlay = images::read_png(&dir.join("overlay.png"))?;
    Ok(SurveyResult {
        frame: frame_info(&survey.frame.name, survey.frame.width, survey.frame.height),
        objects: survey.objects.iter().map(static_object).collect(),
        images: Images {
            detections_png: overlay.clone(),
            masks_png: overlay,
            labels_png: images::read_png(&dir.join("static_labels.png"))?,
        },
        scene: None,
    })
}

/// An online run on `frame` against `survey`.
pub(crate) fn online_result(
    frame: &RgbdFrame,
    survey: &Survey,
    run: &OnlineRun,
) -> Result<OnlineResult, ServiceError> {
    let out = &run.output;
    let r = &out.record;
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
    for a in &r.answers {
        detections.extend(a.instances.iter().map(|i| Detected {
            label: i.label.clone(),
            score: i.score,
            bbox: i.bbox,
            kind: ObjectKind::Dynamic,
        }));
    }
    Ok(OnlineResult {
        frame: frame_info(&r.frame.name, r.frame.width, r.frame.height),
        request: r.request.clone(),
        answers: r.answers.iter().map(answer).collect(),
        images: Images {
            detections_png: images::online_boxes(frame, &detections, &r.answers, &out.classes)?,
            masks_png: images::label_overlay(frame, &out.labels, &r.classes)?,
            labels_png: images::read_png(&run.dir.join("labels.png"))?,
        },
        detections,
        scene: images::scene3d(&out.classes, out.cloud.clone(), &out.octree),
    })
}

fn frame_info(name: &str, width: u32, height: u32) -> FrameInfo {
    FrameInfo {
        name: name.to_string(),
        width,
        height,
    }
}

fn static_object(o: &ReconStatic) -> StaticObject {
    StaticObject {
        label: o.label.clone(),
        score: o.score,
        bbox: o.bbox,
        centroid_px: o.centroid_px,
        geometry: o.geometry,
    }
}

/// The answer for one object: its best instance, what it lies on (the placement's
/// class, else the ontology's), the regions searched by static object name.
pub fn answer(a: &ReconAnswer) -> Answer {
    let best = a.best();
    Answer {
        object: a.object.clone(),
        found: a.found,
        score: best.map(|b| b.score),
        bbox: best.map(|b| b.bbox),
        geometry: best.and_then(|b| b.geometry),
        on: best
            .and_then(|b| b.placement.as_ref().map(|p| p.static_label.clone()))
            .or_else(|| best.and(a.related_static.clone())),
        task: a.task.clone(),
        searched: a
            .searched
            .iter()
            .map(|r| format!("{} #{}", r.static_label, r.static_id))
            .collect(),
        summary: a.summary.clone(),
    }
}
