//! The node's services: find a tool, survey, reconstruct (jobs, one at a time, each on
//! its own thread so a second request is refused at once), and get, save and load the
//! map ([`super::map_store`], answered in place).

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use semcell_msgs::types::octomap_msgs::{GetOctomap, GetOctomapResponse};
use semcell_msgs::types::semcell::{
    FindTool, FindToolRequest, FindToolResponse, LoadMap, LoadMapResponse, Reconstruct,
    ReconstructResponse, SaveMap, SaveMapResponse, Survey, SurveyResponse,
};
use semcell_msgs::types::vision_msgs::BoundingBox3D;
use semcell_msgs::Service;

use super::every_frame::EveryFrame;
use super::jobs::{self, header, JobSlot, BUSY};
use super::{map_store, Shared, Topics};
use crate::node::{Node, Request, ServiceServer};
use crate::{outputs, RosError};

/// The declared services.
pub(crate) struct Servers {
    find_tool: ServiceServer<FindTool>,
    survey: ServiceServer<Survey>,
    reconstruct: ServiceServer<Reconstruct>,
    get_octomap: ServiceServer<GetOctomap>,
    save_map: ServiceServer<SaveMap>,
    load_map: ServiceServer<LoadMap>,
}

impl Servers {
    /// Declares the six services.
    pub fn declare(node: &Node, t: &Topics) -> Result<Self, RosError> {
        Ok(Self {
            find_tool: node.service(&t.find_tool)?,
            survey: node.service(&t.survey)?,
            reconstruct: node.service(&t.reconstruct)?,
            get_octomap: node.service(&t.get_octomap)?,
            save_map: node.service(&t.save_map)?,
            load_map: node.service(&t.load_map)?,
        })
    }
}

/// How long each queryable is polled before the next.
const POLL: Duration = Duration::from_millis(20);

/// Serves until `stop` is set; with `every_frame`, also starts the online stage on each
/// new frame.
pub(crate) fn serve(
    s: Servers,
    shared: &Arc<Shared>,
    stop: &AtomicBool,
    mut every_frame: Option<&mut EveryFrame>,
) {
    while !stop.load(Ordering::Relaxed) {
        if let Some(e) = every_frame.as_deref_mut() {
            e.poll(shared);
        }
        each_request(&s.find_tool, |r| {
            job(shared, r, find_tool, |message| FindToolResponse {
                message,
                ..Default::default()
            });
        });
        each_request(&s.survey, |r| {
            job(shared, r, survey, |message| SurveyResponse {
                message,
                ..Default::default()
            });
        });
        each_request(&s.reconstruct, |r| {
            job(shared, r, reconstruct, |message| ReconstructResponse {
                message,
                ..Default::default()
            });
        });
        each_request(&s.get_octomap, |r| {
            let response = get_octomap(shared);
            send(r, &response);
        });
        each_request(&s.save_map, |r| {
            let response = match &r.request {
                Ok(q) => map_store::save(shared, q),
                Err(e) => SaveMapResponse {
                    message: format!("bad request: {e}"),
                    ..Default::default()
                },
            };
            send(r, &response);
        });
        each_request(&s.load_map, |r| {
            let response = match &r.request {
                Ok(q) => map_store::load(shared, q),
                Err(e) => LoadMapResponse {
                    message: format!("bad request: {e}"),
                    ..Default::default()
                },
            };
            send(r, &response);
        });
    }
}

/// Hands `handle` the requests waiting on `server`: the first waited for at most
/// [`POLL`], then every one already queued, so requests that arrive together are
/// answered together (the second of two back-to-back job requests is refused as busy at
/// once instead of waiting a polling round, by which time the first may be done); at
/// most [`BURST`] per round, so a flood of requests cannot starve the other services.
fn each_request<S: Service>(server: &ServiceServer<S>, mut handle: impl FnMut(Request<S>)) {
    let mut timeout = POLL;
    for _ in 0..BURST {
        let Some(r) = server.next(timeout) else {
            return;
        };
        handle(r);
        timeout = Duration::ZERO;
    }
}

/// Requests taken from one service per polling round at most.
const BURST: usize = 16;

fn send<S: Service>(r: Request<S>, response: &S::Response) {
    if let Err(e) = r.reply(response) {
        tracing::warn!("{e}");
    }
}

/// Runs `work` on its own thread when the job slot is free, else replies `failed(BUSY)`;
/// a request that did not decode is answered `failed` with the reason.
fn job<S, W, F>(shared: &Arc<Shared>, r: Request<S>, work: W, failed: F)
where
    S: Service + 'static,
    S::Request: Send,
    W: FnOnce(&Shared, &S::Request) -> S::Response + Send + 'static,
    F: Fn(String) -> S::Response,
{
    let request = match &r.request {
        Ok(q) => q.clone(),
        Err(e) => {
            tracing::warn!("{}: bad request: {e}", S::TYPE_NAME);
            let message = format!("bad request: {e}");
            send(r, &failed(message));
            return;
        }
    };
    let Some(slot) = JobSlot::take(shared) else {
        send(r, &failed(BUSY.into()));
        return;
    };
    let shared = shared.clone();
    std::thread::spawn(move || {
        let response = work(&shared, &request);
        drop(slot);
        send(r, &response);
    });
}

fn survey(shared: &Shared, q: &semcell_msgs::types::semcell::SurveyRequest) -> SurveyResponse {
    if !q.source.is_empty() || !q.store.is_empty() {
        return SurveyResponse {
            message: "only the live topics are a source here: leave source and store empty \
                      (survey a recording with `semcell offline`)"
                .into(),
            ..Default::default()
        };
    }
    match jobs::survey(shared) {
        Ok((frames, objects)) => SurveyResponse {
            success: true,
            message: format!("surveyed 1 frame: {objects} static objects"),
            frames,
            objects,
        },
        Err(message) => SurveyResponse {
            message,
            ..Default::default()
        },
    }
}

fn reconstruct(
    shared: &Shared,
    q: &semcell_msgs::types::semcell::ReconstructRequest,
) -> ReconstructResponse {
    if !q.source.is_empty() {
        return ReconstructResponse {
            message: "only the live topics are a source here: leave source empty".into(),
            ..Default::default()
        };
    }
    match jobs::reconstruct(shared, None) {
        Ok((r, latency)) => {
            let tools = outputs::found(&r.output).len() as u32;
            ReconstructResponse {
                success: true,
                message: format!("{tools} objects found; {latency}"),
                frames: 1,
                tools,
            }
        }
        Err(message) => ReconstructResponse {
            message,
            ..Default::default()
        },
    }
}

fn find_tool(shared: &Shared, q: &FindToolRequest) -> FindToolResponse {
    let fail = |message: String| FindToolResponse {
        message,
        ..Default::default()
    };
    let tool = q.tool_name.trim();
    if tool.is_empty() {
        return fail("tool_name is empty".into());
    }
    let ontology = match shared.engine.ontology() {
        Ok(o) => o,
        Err(e) => return fail(e.to_string()),
    };
    let task = ontology.task_for(tool).map(str::to_string);
    if !q.task.is_empty() && task.as_deref() != Some(q.task.as_str()) {
        return fail(format!(
            "the ontology gives {tool:?} the task {task:?}, not {:?}",
            q.task
        ));
    }
    let last = shared
        .last
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .clone();
    let cached = last.filter(|r| {
        !q.reconstruct_first
            && r.output
                .record
                .answers
                .iter()
                .any(|a| a.object == tool && a.found)
    });
    let (r, latency) = match cached {
        Some(r) => (r, None),
        None => match jobs::reconstruct(shared, Some(tool.to_string())) {
            Ok((r, latency)) => (r, Some(latency)),
            Err(e) => return fail(e),
        },
    };
    let Some(answer) = r.output.record.answers.iter().find(|a| a.object == tool) else {
        return fail(format!("{tool:?} is not in the ontology"));
    };
    let posed = r.posed();
    let (map, camera) = (
        header(shared, &r.frame, posed),
        header(shared, &r.frame, false),
    );
    let mut detections_3d = outputs::detections_3d(&r.output, posed, map);
    detections_3d
        .detections
        .retain(|d| d.results.iter().any(|h| h.hypothesis.class_id == tool));
    let mut detections_2d = outputs::detections_2d(&r.output, camera);
    detections_2d
        .detections
        .retain(|d| d.results.iter().any(|h| h.hypothesis.class_id == tool));
    let placement = answer.best().and_then(|b| b.placement.as_ref());
    let static_bbox = placement
        .and_then(|p| static_box(shared, p.static_id, posed))
        .unwrap_or_default();
    let mut message = answer.summary.clone();
    if let Some(l) = latency {
        message.push_str(&format!("; {l}"));
    }
    FindToolResponse {
        success: answer.found,
        message,
        detections_2d,
        detections_3d,
        static_object: placement.map(|p| p.static_name()).unwrap_or_default(),
        static_object_bbox: static_bbox,
        tool_task: answer.task.clone().unwrap_or_default(),
    }
}

/// The surveyed static object's box, in the map frame when posed.
fn static_box(shared: &Shared, id: u32, posed: bool) -> Option<BoundingBox3D> {
    let survey = shared.engine.stored_survey().ok()??;
    let g = survey.objects.iter().find(|o| o.id == id)?.geometry?;
    let aabb = if posed { g.aabb_world_m? } else { g.aabb_m };
    let (c, s) = ((aabb.min + aabb.max) / 2.0, aabb.max - aabb.min);
    let mut b = BoundingBox3D::default();
    b.center.position.x = c.x;
    b.center.position.y = c.y;
    b.center.position.z = c.z;
    b.center.orientation.w = 1.0;
    (b.size.x, b.size.y, b.size.z) = (s.x, s.y, s.z);
    Some(b)
}

fn get_octomap(shared: &Shared) -> GetOctomapResponse {
    match map_store::current_octomap(shared) {
        None => GetOctomapResponse::default(),
        Some(Ok(map)) => GetOctomapResponse { map },
        Some(Err(e)) => {
            tracing::warn!("octomap: {e}");
            GetOctomapResponse::default()
        }
    }
}
