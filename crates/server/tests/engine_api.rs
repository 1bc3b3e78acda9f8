//! The API over the real engine ([`semcell_server::EngineService`]) on the synthetic work
//! cell with oracle perception, whose answers are exact: what the server serves equals
//! what the engine stored, answers agree with the ground truth, uploads are kept in the
//! cell, a restarted server starts from its store, and failures reach the client.

mod common;

use std::path::Path;
use std::sync::Arc;

use common::engine::{findable_tool, synth_cell, synthetic_server, synthetic_service};
use common::http::{self, get, json};
use semcell_recon::store::CellStore;
use semcell_server::CellService;
use serde_json::{json, Value};

/// Runs a job to its end (`?wait=true`); returns the final state.
fn job(addr: std::net::SocketAddr, path: &str, body: &Value) -> Value {
    let r = json(addr, "POST", &format!("{path}?wait=true"), body);
    assert_eq!(r.status, 200, "{path}: {:?}", r.json());
    r.json()
}

fn ok(state: &Value) {
    assert_eq!(state["phase"], "ready", "{state}");
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn synthetic_cell_survey_and_find_serve_what_the_engine_stored() {
    let truth = synth_cell();
    let ((dynamic, statik, task), tool_id) = findable_tool(&truth);
    let tmp = tempfile::tempdir().unwrap();
    let server = synthetic_server(tmp.path());
    let addr = server.addr;
    let cell = tmp.path().join("cell");

    let info = get(addr, "/api/cell").json();
    assert!(
        info["perception"].as_str().unwrap().contains("oracle"),
        "{info}"
    );
    assert!(
        info["data"]
            .as_str()
            .unwrap()
            .contains("synthetic-seed-1 (3 frames)"),
        "{info}"
    );
    let labels = get(addr, "/api/labels").json();
    assert_eq!(
        labels["static_objects"],
        json!(["dining table", "chair", "shelf", "surface"])
    );
    let dynamics: Vec<&str> = labels["dynamic_objects"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert!(dynamics.contains(&dynamic.as_str()), "{dynamics:?}");
    assert!(
        !dynamics.contains(&"floor") && !dynamics.contains(&"wall"),
        "background classes are not objects: {dynamics:?}"
    );
    let frames = get(addr, "/api/frames").json();
    assert_eq!(frames.as_array().unwrap().len(), 3, "{frames}");
    assert_eq!(frames[0]["frame"], json!({"kind": "current"}));
    // The cell starts from the synthetic cell's ontology.
    let ontology = get(addr, "/api/ontology").json();
    assert_eq!(
        ontology["ontologies"].as_array().unwrap().len(),
        truth.ontology.len()
    );

    ok(&job(addr, "/api/survey", &json!({})));
    let survey = get(addr, "/api/results/survey").json();
    let stored = CellStore::open(&cell).unwrap().survey().unwrap();
    let objects = survey["objects"].as_array().unwrap();
    assert_eq!(objects.len(), stored.objects.len());
    for (o, s) in objects.iter().zip(&stored.objects) {
        assert_eq!(o["label"], s.label.as_str());
        // Exact: the same f64 through JSON's shortest round-trip representation.
        assert_eq!(f64s(&o["centroid_m"]), s.centroid_m.unwrap().to_vec());
        assert_eq!(o["bbox"]["x1"].as_f64().unwrap(), s.bbox.x1 as f64);
    }
    assert!(objects.iter().any(|o| o["label"] == statik.as_str()));
    let labels_png = get(addr, "/api/results/survey/labels.png").body;
    assert_eq!(
        labels_png,
        std::fs::read(cell.join("survey/static_labels.png")).unwrap()
    );
    // The static scene: one point per pixel with depth in (0, 10 m), the synthetic range.
    let depth = &truth.frames[0].frame.depth;
    let with_depth = depth
        .pixels()
        .iter()
        .filter(|&&d| d != 0 && d != u16::MAX && (d as f64) < 10_000.0)
        .count();
    assert_eq!(survey["scene"]["points"], with_depth);

    let put = |rel: Value| json(addr, "PUT", "/api/ontology", &rel);
    let before = std::fs::read(cell.join("ontology.json")).unwrap();
    let r = put(json!({"dynamic": dynamic, "static": "tabel", "task": task}));
    assert_eq!(r.status, 422, "{:?}", r.json());
    assert_eq!(
        std::fs::read(cell.join("ontology.json")).unwrap(),
        before,
        "nothing written"
    );
    assert_eq!(
        put(json!({"dynamic": dynamic, "static": statik, "task": task})).status,
        200
    );

    ok(&job(addr, "/api/reconstruct", &json!({"object": dynamic})));
    let online = get(addr, "/api/results/online").json();
    let a = &online["answers"][0];
    assert_eq!(
        (a["object"].as_str(), a["found"].as_bool()),
        (Some(dynamic.as_str()), Some(true)),
        "{a}"
    );
    assert_eq!(
        (a["on"].as_str(), a["task"].as_str()),
        (Some(statik.as_str()), Some(task.as_str()))
    );
    assert!(a["searched"]
        .as_array()
        .unwrap()
        .iter()
        .all(|s| s.as_str().unwrap().starts_with(&statik)));
    // Oracle masks are the exact instance pixels, so the centroid is the mean of the
    // exact surface points behind them; 1 cm is issue 4's bound at 1-2 m range.
    let want = truth.frames[0]
        .visible(tool_id)
        .unwrap()
        .visible_centroid_camera;
    let got = f64s(&a["centroid_m"]);
    let err =
        ((got[0] - want.x).powi(2) + (got[1] - want.y).powi(2) + (got[2] - want.z).powi(2)).sqrt();
    assert!(err < 0.01, "centroid {got:?} vs truth {want:?}: {err} m");

    let run = CellStore::open(&cell).unwrap().online_runs().pop().unwrap();
    let record: Value =
        serde_json::from_slice(&std::fs::read(run.join("scene.json")).unwrap()).unwrap();
    let labels_png = get(addr, "/api/results/online/labels.png").body;
    assert_eq!(labels_png, std::fs::read(run.join("labels.png")).unwrap());
    let id = online["scene"]["classes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == dynamic.as_str())
        .unwrap()["id"]
        .as_u64()
        .unwrap() as u16;
    let labels = image::load_from_memory(&labels_png).unwrap().to_luma16();
    let mask = truth.frames[0].instance_mask(tool_id);
    let (mut inside, mut labelled) = (0, 0);
    for (x, y, p) in labels.enumerate_pixels() {
        if mask.get(x, y) {
            inside += 1;
            labelled += (p.0[0] == id) as usize;
        }
    }
    assert_eq!(
        labelled, inside,
        "every pixel of the {dynamic} carries its id"
    );
    let ply = get(addr, "/api/results/online/cloud.ply").body;
    assert!(String::from_utf8_lossy(&ply[..400])
        .contains(&format!("element vertex {}\n", record["cloud_points"])));
    let bin = get(addr, "/api/results/online/octree.bin").body;
    assert_eq!(
        bin.len() as u64,
        20 * record["octree_leaves"].as_u64().unwrap()
    );
    let png =
        image::load_from_memory(&get(addr, "/api/results/online/detections.png").body).unwrap();
    assert_eq!((png.width(), png.height()), (640, 480));
}

/// Copies frame 0 of the synthetic cell's files as an upload body.
fn upload_parts(synth: &Path, color_name: &str, extra: &[(&str, &str)]) -> (String, Vec<u8>) {
    let color = std::fs::read(synth.join("frame-000000.color.png")).unwrap();
    let depth = std::fs::read(synth.join("frame-000000.depth.png")).unwrap();
    let mut parts: Vec<(&str, Option<&str>, &[u8])> = vec![
        ("color", Some(color_name), &color),
        ("depth", Some("d.png"), &depth),
    ];
    for (k, v) in extra {
        parts.push((k, None, v.as_bytes()));
    }
    http::multipart(&parts)
}

#[test]
fn uploads_are_kept_in_the_cell_and_offered_as_frames() {
    let tmp = tempfile::tempdir().unwrap();
    let server = synthetic_server(tmp.path());
    let addr = server.addr;
    let cell = tmp.path().join("cell");
    let synth = cell.join("synthetic-seed-1");

    ok(&job(addr, "/api/survey", &json!({})));
    let from_dataset = get(addr, "/api/results/survey").json();
    // The oracle knows the frame by its name: the upload keeps the file's stem.
    let (ct, body) = upload_parts(&synth, "frame-000000.png", &[("depth_scale", "1000")]);
    let r = http::request(addr, "POST", "/api/survey?wait=true", &ct, &body);
    assert_eq!(r.status, 200);
    ok(&r.json());
    let from_upload = get(addr, "/api/results/survey").json();
    assert_eq!(from_upload["frame"]["name"], "frame-000000");
    // Detected (not plane-fitted) objects are the same; surfaces may differ, as the
    // upload has no pose (up is then the camera's -y axis, not the world's z).
    let perceived = |s: &Value| -> Vec<Value> {
        s["objects"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|o| o["label"] != "surface")
            .cloned()
            .collect()
    };
    assert!(!perceived(&from_dataset).is_empty());
    assert_eq!(perceived(&from_upload), perceived(&from_dataset));
    let up = cell.join("uploads/0001-frame-000000");
    for f in [
        "frame-000000.png",
        "frame-000000.depth.png",
        "intrinsics.json",
        "upload.json",
    ] {
        assert!(up.join(f).is_file(), "{f}");
    }
    let frames = get(addr, "/api/frames").json();
    let entry = frames
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["title"] == "upload 0001-frame-000000")
        .expect("the upload is offered");
    assert_eq!(entry["frame"]["kind"], "files");
    ok(&job(addr, "/api/survey", &json!({"frame": entry["frame"]})));

    // Refused before the service sees it: nothing kept.
    let bad_depth = std::fs::read(synth.join("frame-000000.color.png")).unwrap();
    let color = std::fs::read(synth.join("frame-000000.color.png")).unwrap();
    let (ct, body) = http::multipart(&[
        ("color", Some("x.png"), &color),
        ("depth", Some("d.png"), &bad_depth),
    ]);
    assert_eq!(
        http::request(addr, "POST", "/api/survey", &ct, &body).status,
        422
    );
    assert_eq!(std::fs::read_dir(cell.join("uploads")).unwrap().count(), 1);
    // A frame the oracle has no truth for: the job fails with the engine's message.
    let (ct, body) = upload_parts(&synth, "elsewhere.png", &[]);
    let s = http::request(addr, "POST", "/api/survey?wait=true", &ct, &body).json();
    assert_eq!(s["phase"], "error");
    assert!(
        s["message"]
            .as_str()
            .unwrap()
            .contains("no ground truth for frame \"elsewhere\""),
        "{s}"
    );
}

#[test]
fn a_restarted_server_starts_ready_from_its_store() {
    let tmp = tempfile::tempdir().unwrap();
    let cell = tmp.path().join("cell");
    let (service, _) = synthetic_service(tmp.path());
    let progress = semcell_server::Progress::default();
    let first = service
        .survey(&semcell_server::FrameSource::Current, &progress)
        .unwrap();
    assert_eq!(
        progress.snapshot().fraction,
        0.9,
        "the last step before the result"
    );
    let removed = service.ontology().unwrap()[0].dynamic_object.clone();
    service.remove_relation(&removed).unwrap();
    drop(service);
    let rendered = std::fs::metadata(cell.join("synthetic-seed-1/cell.json"))
        .unwrap()
        .modified()
        .unwrap();

    let (service, config) = synthetic_service(tmp.path());
    let again = std::fs::metadata(cell.join("synthetic-seed-1/cell.json"))
        .unwrap()
        .modified()
        .unwrap();
    assert_eq!(
        rendered, again,
        "the synthetic cell is read back, not rendered again"
    );
    assert!(
        service
            .ontology()
            .unwrap()
            .iter()
            .all(|r| r.dynamic_object != removed),
        "the cell's ontology is kept"
    );
    let stored = service.stored_survey().unwrap().expect("stored survey");
    assert_eq!(stored.objects, first.objects);
    let server = common::start(Arc::new(service), config);
    assert_eq!(get(server.addr, "/api/state").json()["phase"], "ready");
    let overlay = get(server.addr, "/api/results/survey/detections.png").body;
    assert_eq!(
        overlay,
        std::fs::read(cell.join("survey/overlay.png")).unwrap()
    );
}

#[test]
fn engine_failures_reach_the_client_with_their_message() {
    let tmp = tempfile::tempdir().unwrap();
    let server = synthetic_server(tmp.path());
    let addr = server.addr;
    let cell = tmp.path().join("cell");
    let r = json(addr, "POST", "/api/reconstruct", &json!({}));
    assert_eq!(r.status, 409, "no survey yet");

    let missing = json!({"frame": {"kind": "dataset", "path": "synthetic-seed-1", "index": 99}});
    let s = json(addr, "POST", "/api/survey?wait=true", &missing).json();
    assert_eq!(s["phase"], "error");
    assert!(
        s["message"]
            .as_str()
            .unwrap()
            .contains("frame 99 of dataset"),
        "{s}"
    );
    assert!(s["message"].as_str().unwrap().contains("(it has 3)"), "{s}");
    assert!(
        !cell.join("survey").exists(),
        "a failed survey writes nothing"
    );

    ok(&job(addr, "/api/survey", &json!({})));
    let first = get(addr, "/api/ontology").json()["ontologies"][0]["dynamic"]
        .as_str()
        .unwrap()
        .to_string();
    assert_eq!(
        http::request(addr, "DELETE", &format!("/api/ontology/{first}"), "", b"").status,
        200
    );
    assert_eq!(
        http::request(addr, "DELETE", &format!("/api/ontology/{first}"), "", b"").status,
        404
    );
    let s = json(
        addr,
        "POST",
        "/api/reconstruct?wait=true",
        &json!({"object": first}),
    )
    .json();
    assert_eq!(s["phase"], "error");
    assert!(
        s["message"]
            .as_str()
            .unwrap()
            .contains(&format!("no relation for \"{first}\"")),
        "{s}"
    );
    assert!(
        CellStore::open(&cell).unwrap().online_runs().is_empty(),
        "a failed reconstruction writes nothing"
    );
    let r = json(
        addr,
        "POST",
        "/api/survey",
        &json!({"frame": {"kind": "dataset", "path": "../outside"}}),
    );
    assert_eq!(r.status, 403);
}
