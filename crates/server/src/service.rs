//! The seam between the HTTP server and the engine: [`CellService`].
//!
//! The server owns the state machine, request parsing, path checks and encoding; a
//! service owns perception, the cell store and the ontology. The engine of
//! `semcell-recon` implements this trait in [`crate::EngineService`]; the server's tests
//! also use a test implementation to check the API contract.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use semcell_core::Intrinsics;
use serde::Serialize;

use semcell_ontology::Relation;

use crate::dto::{CellInfo, FrameOption, Labels, LiveSnapshot, OnlineResult, SurveyResult};
use crate::error::ServiceError;

/// Where the frame of a survey or reconstruction comes from.
///
/// Paths are already checked by the server: they are canonical and lie inside the cell
/// directory or a data root.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum FrameSource {
    /// The service's own current frame: the cell's camera, or the frame it was started
    /// with. What an operator pressing "Survey" without choosing anything means.
    Current,
    /// Frame `index` of an RGB-D dataset directory (TUM, 3DMatch, Redwood, synthetic).
    Dataset {
        /// Canonical dataset directory.
        dir: PathBuf,
        /// Frame index in the dataset's order.
        index: usize,
    },
    /// A colour and a depth image on the server's disk.
    Files {
        /// 8-bit colour image.
        color: PathBuf,
        /// 16-bit depth image registered to the colour image.
        depth: PathBuf,
        /// Intrinsics JSON; `None` lets the service use the cell's camera.
        intrinsics: Option<PathBuf>,
        /// Depth units per metre; `None` lets the service use the cell's camera.
        depth_scale: Option<f64>,
    },
    /// PNGs uploaded with the request (already checked to be PNGs of equal size, colour
    /// 8-bit and depth 16-bit greyscale).
    Upload {
        /// The colour PNG file's bytes.
        color_png: Vec<u8>,
        /// The 16-bit depth PNG file's bytes.
        depth_png: Vec<u8>,
        /// Intrinsics sent with the upload; `None` lets the service use the cell's camera.
        intrinsics: Option<Intrinsics>,
        /// Depth units per metre; `None` lets the service use the cell's camera.
        depth_scale: Option<f64>,
        /// The uploaded colour file's name, for messages and outputs.
        name: String,
    },
}

/// What a long job reports while it runs: a fraction in `[0, 1]` and a stage name.
///
/// Cheap to clone; all clones share one value, which the server shows in `GET /api/state`.
#[derive(Debug, Clone, Default)]
pub struct Progress(Arc<Mutex<ProgressSnapshot>>);

/// One reading of a [`Progress`].
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ProgressSnapshot {
    /// Done fraction, `0.0..=1.0`.
    pub fraction: f32,
    /// What the job is doing now, e.g. `"detecting static objects"`.
    pub stage: String,
}

impl Progress {
    /// Records that the job is `fraction` done (clamped to `[0, 1]`; NaN counts as 0)
    /// and now in `stage`.
    pub fn report(&self, fraction: f32, stage: &str) {
        let fraction = if fraction.is_nan() {
            0.0
        } else {
            fraction.clamp(0.0, 1.0)
        };
        let mut p = self.0.lock().unwrap_or_else(|e| e.into_inner());
        p.fraction = fraction;
        if p.stage != stage {
            p.stage = stage.to_string();
        }
    }

    /// The latest report.
    pub fn snapshot(&self) -> ProgressSnapshot {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }
}

/// A work cell as the server sees it: the engine, its cell store and its ontology.
///
/// # Contract
/// - The server runs at most one [`survey`](Self::survey) or
///   [`reconstruct`](Self::reconstruct) at a time (its state machine refuses a second
///   one with 409), on a blocking thread.
/// - The ontology and label methods may be called while a job runs (the page stays
///   usable) and from several requests at once, so implementations guard their own
///   mutable state and serialise their ontology writes (the engine holds one lock over
///   its ontology's read-modify-save; the server adds none).
/// - Errors are [`ServiceError`]s; the server maps each kind to an HTTP status in one
///   place ([`crate::error::ApiError::status`]).
/// - Results are owned DTOs ([`SurveyResult`], [`OnlineResult`]), not engine internals:
///   the server keeps the last one of each and serves its parts.
///
/// # Coordinate system
/// Clouds, centroids, boxes and octree leaves in results are in the camera frame of the
/// processed frame (x right, y down, z forward), metres.
pub trait CellService: Send + Sync + 'static {
    /// What the service runs on (perception, data), for the page and the log.
    fn info(&self) -> CellInfo;

    /// The models' label lists: static classes the survey can find, dynamic classes the
    /// online stage can find.
    fn labels(&self) -> Result<Labels, ServiceError>;

    /// Frames the service can read without an upload (for the page's frame picker),
    /// [`FrameSource::Current`] first when the service has one.
    fn frames(&self) -> Result<Vec<FrameOption>, ServiceError>;

    /// The survey already in the cell store when the server starts, if any (then the
    /// server starts in `ready` instead of `idle`).
    fn stored_survey(&self) -> Result<Option<SurveyResult>, ServiceError>;

    /// The ontology's relations, in file order.
    fn ontology(&self) -> Result<Vec<Relation>, ServiceError>;

    /// Sets the relation of `relation.dynamic`: replaces its existing relation or
    /// appends a new one, saves the ontology, and returns all relations. The server has
    /// already checked the names against [`labels`](Self::labels).
    fn set_relation(&self, relation: &Relation) -> Result<Vec<Relation>, ServiceError>;

    /// Removes the relation of `dynamic_object` (`NotFound` when it has none), saves, and
    /// returns the remaining relations.
    fn remove_relation(&self, dynamic_object: &str) -> Result<Vec<Relation>, ServiceError>;

    /// Offline stage: surveys the static objects seen in `frame` and stores the survey
    /// in the cell, reporting progress as it goes.
    fn survey(
        &self,
        frame: &FrameSource,
        progress: &Progress,
    ) -> Result<SurveyResult, ServiceError>;

    /// The live map `semcell live` saved in the cell, as the page shows it; `None` when
    /// the cell has none (the default: a service without a cell store).
    fn live_map(&self) -> Result<Option<Arc<LiveSnapshot>>, ServiceError> {
        Ok(None)
    }

    /// Online stage: searches `frame` for `object` (or, with `None`, for every dynamic
    /// object the ontology names) in the regions the ontology gives, and builds the
    /// semantic cloud and octree. An object not found is an answer with `found: false`,
    /// not an error.
    fn reconstruct(
        &self,
        frame: &FrameSource,
        object: Option<&str>,
        progress: &Progress,
    ) -> Result<OnlineResult, ServiceError>;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_clamps_and_shares() {
        let p = Progress::default();
        let q = p.clone();
        q.report(1.5, "done");
        assert_eq!(p.snapshot().fraction, 1.0);
        assert_eq!(p.snapshot().stage, "done");
        q.report(f32::NAN, "x");
        assert_eq!(p.snapshot().fraction, 0.0);
        q.report(-2.0, "x");
        assert_eq!(p.snapshot().fraction, 0.0);
    }
}
