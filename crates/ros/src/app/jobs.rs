//! The engine's jobs on the latest frame, and the publication of their results.

use std::sync::atomic::Ordering;
use std::sync::Arc;
use std::time::{Duration, Instant};

use semcell_core::RgbdFrame;
use semcell_msgs::types::builtin_interfaces::Time;
use semcell_msgs::types::std_msgs::Header;
use semcell_recon::scene::OnlineOutput;
use semcell_recon::OnlineRequest;

use super::Shared;
use crate::outputs;

/// An online result with the frame it was computed on.
pub(crate) struct Result {
    /// The frame.
    pub frame: RgbdFrame,
    /// The engine's output.
    pub output: OnlineOutput,
}

impl Result {
    /// True when the frame had a pose: 3D outputs are in the map frame.
    pub fn posed(&self) -> bool {
        self.frame.world_from_camera.is_some()
    }
}

/// How long a reconstruction took: from the request to the last output published, and
/// the age of its frame then (since its last message arrived).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Timing {
    /// Request to published.
    pub job: Duration,
    /// Frame arrival to published.
    pub frame_age: Duration,
    /// Frame arrival to its `PointCloud2` published (the per-frame latency).
    pub cloud_age: Duration,
}

impl std::fmt::Display for Timing {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "published {:.0} ms after the request, {:.0} ms after the frame arrived",
            self.job.as_secs_f64() * 1e3,
            self.frame_age.as_secs_f64() * 1e3
        )
    }
}

/// Holds the node's one job slot; released when dropped.
pub(crate) struct JobSlot(Arc<Shared>);

impl JobSlot {
    /// The slot, or `None` when a job runs ("busy").
    pub fn take(shared: &Arc<Shared>) -> Option<Self> {
        shared
            .busy
            .compare_exchange(false, true, Ordering::AcqRel, Ordering::Acquire)
            .is_ok()
            .then(|| Self(shared.clone()))
    }
}

impl Drop for JobSlot {
    fn drop(&mut self) {
        self.0.busy.store(false, Ordering::Release);
    }
}

/// The message of a refused job.
pub(crate) const BUSY: &str =
    "busy: another survey, reconstruction or find is running; try again when it is done";

/// The latest frame and when it was made.
pub(crate) fn latest_frame(shared: &Shared) -> std::result::Result<(RgbdFrame, Instant), String> {
    let frames = shared.frames.lock().unwrap_or_else(|e| e.into_inner());
    match frames.latest() {
        Some((f, at)) => Ok((f.clone(), at)),
        None => {
            let (c, d, p) = frames.queued();
            Err(format!(
                "no frame yet: nothing paired from the colour, depth, camera info and pose topics \
                 ({c} colour, {d} depth, {p} poses waiting; dropped: {:?})",
                frames.dropped()
            ))
        }
    }
}

/// Surveys the latest frame; returns frames and static objects.
pub(crate) fn survey(shared: &Shared) -> std::result::Result<(u32, u32), String> {
    let (frame, _) = latest_frame(shared)?;
    let input = serde_json::json!({"ros": frame.name});
    let run = shared
        .engine
        .survey(&frame, input, &|_, _| {})
        .map_err(|e| e.to_string())?;
    let n = run.output.survey.objects.len() as u32;
    tracing::info!(frame = %frame.name, objects = n, dir = %run.dir.display(), "survey done");
    Ok((1, n))
}

/// Reconstructs the latest frame for `object` (every ontology object: `None`),
/// publishes the result and returns it with its [`Timing`].
pub(crate) fn reconstruct(
    shared: &Shared,
    object: Option<String>,
) -> std::result::Result<(Arc<Result>, Timing), String> {
    let started = Instant::now();
    let (frame, arrived) = latest_frame(shared)?;
    let request = OnlineRequest {
        object,
        fallback: false,
    };
    let input = serde_json::json!({"ros": frame.name});
    let run = shared
        .engine
        .reconstruct(&frame, &request, input, &|_, _| {})
        .map_err(|e| e.to_string())?;
    let result = Arc::new(Result {
        frame,
        output: run.output,
    });
    let cloud_at = publish(shared, &result)?;
    let timing = Timing {
        job: started.elapsed(),
        frame_age: arrived.elapsed(),
        cloud_age: cloud_at.saturating_duration_since(arrived),
    };
    tracing::info!(
        frame = %result.frame.name,
        job_ms = timing.job.as_secs_f64() * 1e3,
        frame_age_ms = timing.frame_age.as_secs_f64() * 1e3,
        cloud_age_ms = timing.cloud_age.as_secs_f64() * 1e3,
        dir = %run.dir.display(),
        "reconstruction published"
    );
    *shared.last.lock().unwrap_or_else(|e| e.into_inner()) = Some(result.clone());
    // A new result is the current map again (LoadMap's is replaced).
    *shared.loaded.lock().unwrap_or_else(|e| e.into_inner()) = None;
    Ok((result, timing))
}

/// The header of an output: the frame's stamp, the map frame when posed, else the
/// camera's frame id (the frame name's part before `@`).
pub(crate) fn header(shared: &Shared, frame: &RgbdFrame, in_map: bool) -> Header {
    let t = frame.timestamp.unwrap_or(0.0).max(0.0);
    let frame_id = if in_map {
        shared.map_frame.clone()
    } else {
        frame.name.split('@').next().unwrap_or_default().to_string()
    };
    Header {
        stamp: Time {
            sec: t.floor() as i32,
            nanosec: ((t - t.floor()) * 1e9).round().min(999_999_999.0) as u32,
        },
        frame_id,
    }
}

/// Publishes a result's cloud, markers, detections, label names and octomap; returns
/// when the cloud was published.
fn publish(shared: &Shared, r: &Result) -> std::result::Result<Instant, String> {
    let posed = r.posed();
    let config = &shared.engine.config().online;
    let (map, camera) = (
        header(shared, &r.frame, posed),
        header(shared, &r.frame, false),
    );
    let o = &shared.outputs;
    let failed = |e: crate::RosError| e.to_string();
    o.label_info
        .publish(&outputs::label_info(&r.output, camera.clone()))
        .map_err(failed)?;
    let cloud = outputs::point_cloud(&r.frame, &r.output, config, map.clone())?;
    let (_, cloud_at) = o.cloud.publish_timed(&cloud).map_err(failed)?;
    o.detections_3d
        .publish(&outputs::detections_3d(&r.output, posed, map.clone()))
        .map_err(failed)?;
    o.detections_2d
        .publish(&outputs::detections_2d(&r.output, camera.clone()))
        .map_err(failed)?;
    o.markers
        .publish(&outputs::markers(&r.output, posed, map))
        .map_err(failed)?;
    o.octomap
        .publish(&outputs::octomap(&r.output, camera)?)
        .map_err(failed)?;
    Ok(cloud_at)
}
