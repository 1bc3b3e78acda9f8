//! Requests to the real engine ([`semcell_server::EngineService`]) on the synthetic work
//! cell: uploads are kept in the cell and offered as frames, engine failures reach the
//! client with their message, and hostile requests are refused with nothing written.

mod common;

use std::path::Path;

use common::engine::synthetic_server;
use common::http::{self, assert_ready, get, job, json};
use common::snapshot;
use semcell_recon::store::CellStore;
use serde_json::{json, Value};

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

    assert_ready(&job(addr, "/api/survey", &json!({})));
    let from_dataset = get(addr, "/api/results/survey").json();
    // The oracle knows the frame by its name: the upload keeps the file's stem.
    let (ct, body) = upload_parts(&synth, "frame-000000.png", &[("depth_scale", "1000")]);
    let r = http::request(addr, "POST", "/api/survey?wait=true", &ct, &body);
    assert_eq!(r.status, 200);
    assert_ready(&r.json());
    let from_upload = get(addr, "/api/results/survey").json();
    assert_eq!(from_upload["frame"]["name"], "frame-000000");
    // Detected (not plane-fitted) objects are the same in the camera frame; surfaces may
    // differ, as the upload has no pose (up is then the camera's -y axis, not the
    // world's z), and only the posed dataset frame has world-frame geometry.
    let perceived = |s: &Value, posed: bool| -> Vec<Value> {
        s["objects"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|o| o["label"] != "surface")
            .map(|o| {
                let mut o = o.clone();
                let o_map = o.as_object_mut().unwrap();
                for world in ["centroid_world_m", "aabb_world_m"] {
                    let v = o_map
                        .remove(world)
                        .expect("world fields are always written");
                    assert_eq!(v.is_null(), !posed, "{world} of {o_map:?}");
                }
                o
            })
            .collect()
    };
    assert!(!perceived(&from_dataset, true).is_empty());
    assert_eq!(
        perceived(&from_upload, false),
        perceived(&from_dataset, true)
    );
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
    assert_ready(&job(addr, "/api/survey", &json!({"frame": entry["frame"]})));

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

    assert_ready(&job(addr, "/api/survey", &json!({})));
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

#[test]
fn hostile_requests_to_the_engine_are_refused_and_nothing_is_written() {
    let tmp = tempfile::tempdir().unwrap();
    let server = synthetic_server(tmp.path());
    let addr = server.addr;
    assert_ready(&job(addr, "/api/survey", &json!({})));
    let before = snapshot(tmp.path());
    let refused = |r: http::Response, status: u16, needle: &str| {
        assert_eq!(r.status, status, "{}", String::from_utf8_lossy(&r.body));
        assert!(
            r.error().contains(needle),
            "{:?} should mention {needle:?}",
            r.error()
        );
    };
    for frame in [
        json!({"kind": "dataset", "path": "../data"}),
        json!({"kind": "dataset", "path": "synthetic-seed-1/../../.."}),
        json!({"kind": "files", "color": "/etc/passwd", "depth": "synthetic-seed-1/frame-000000.depth.png"}),
    ] {
        let r = json(addr, "POST", "/api/reconstruct", &json!({ "frame": frame }));
        refused(r, 403, "outside the cell directory and the data roots");
    }
    let big = vec![b' '; 9 * 1024 * 1024];
    refused(
        http::request(addr, "POST", "/api/survey", "application/json", &big),
        413,
        "too large",
    );
    refused(
        http::request(
            addr,
            "PUT",
            "/api/ontology",
            "application/json",
            b"{\"dynamic\": ",
        ),
        400,
        "malformed request body",
    );
    let rel = json!({"dynamic": "lightsaber", "static": "dining table", "task": "x"});
    refused(
        json(addr, "PUT", "/api/ontology", &rel),
        422,
        "unknown dynamic label \"lightsaber\"",
    );
    let rel = json!({"dynamic": "cup", "static": "floor", "task": "x"});
    refused(
        json(addr, "PUT", "/api/ontology", &rel),
        422,
        "unknown static label \"floor\"",
    );
    refused(
        json(addr, "POST", "/api/reconstruct", &json!({"object": "wall"})),
        422,
        "unknown dynamic label \"wall\"",
    );
    assert_eq!(
        snapshot(tmp.path()),
        before,
        "a refused request wrote something"
    );
}

#[test]
fn a_corrupt_store_is_refused_at_open_naming_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let (service, _) = common::engine::synthetic_service(tmp.path());
    let progress = semcell_server::Progress::default();
    semcell_server::CellService::survey(&service, &semcell_server::FrameSource::Current, &progress)
        .unwrap();
    drop(service);
    let file = tmp.path().join("cell/survey/static.json");
    std::fs::write(&file, b"{\"version\": 1, \"frame\": ").unwrap();
    let err = semcell_server::EngineService::open(&semcell_server::EngineServiceConfig {
        cell_dir: tmp.path().join("cell"),
        perception: semcell_server::PerceptionChoice::Synthetic(common::engine::SEED),
        ..Default::default()
    })
    .err()
    .expect("a corrupt survey is refused");
    assert!(
        matches!(err, semcell_server::ServiceError::BadInput { .. }),
        "{err:?}"
    );
    assert!(
        err.to_string().contains("static.json") && err.to_string().contains("corrupt"),
        "{err}"
    );
}
