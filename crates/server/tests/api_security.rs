//! Hostile and broken requests: each is refused with a 4xx and a JSON message, and
//! nothing is written to the cell.

mod common;

use common::http::{self, get, json};
use common::snapshot;
use serde_json::json;

fn refused(r: &http::Response, status: u16, needle: &str) {
    assert_eq!(
        r.status,
        status,
        "body {}",
        String::from_utf8_lossy(&r.body)
    );
    assert_eq!(r.header("content-type"), Some("application/json"));
    let msg = r.error();
    assert!(msg.contains(needle), "{msg:?} should mention {needle:?}");
}

#[test]
fn hostile_requests_are_refused_and_nothing_is_written() {
    let tmp = tempfile::tempdir().unwrap();
    let server = common::test_server(tmp.path(), 1);
    let addr = server.addr;
    let rel = json!({"dynamic": "screwdriver", "static": "table", "task": "screwing"});
    assert_eq!(json(addr, "PUT", "/api/ontology", &rel).status, 200);
    let before = snapshot(tmp.path());

    // Path traversal, relative and absolute, in every path field.
    for frame in [
        json!({"kind": "files", "color": "../../../etc/passwd", "depth": "mini/depth/000000.png"}),
        json!({"kind": "files", "color": "mini/color/000000.png", "depth": "mini/../../cell/x"}),
        json!({"kind": "files", "color": "/etc/passwd", "depth": "/etc/passwd"}),
        json!({"kind": "dataset", "path": "../data/mini"}),
        json!({"kind": "files", "color": "mini/color/000000.png", "depth": "mini/depth/000000.png", "intrinsics": "../../../etc/hostname"}),
    ] {
        let r = json(addr, "POST", "/api/survey", &json!({ "frame": frame }));
        refused(&r, 403, "outside the cell directory and the data roots");
    }
    refused(
        &json(
            addr,
            "POST",
            "/api/survey",
            &json!({"frame": {"kind": "dataset", "path": "nope"}}),
        ),
        404,
        "not found",
    );

    // Oversized bodies (limit 2 MiB): JSON, multipart and ontology.
    let big = vec![b' '; 3 * 1024 * 1024];
    refused(
        &http::request(addr, "POST", "/api/survey", "application/json", &big),
        413,
        "too large",
    );
    let (ct, body) = http::multipart(&[("color", Some("a.png"), &big)]);
    refused(
        &http::request(addr, "POST", "/api/survey", &ct, &body),
        413,
        "too large",
    );
    refused(
        &http::request(addr, "PUT", "/api/ontology", "application/json", &big),
        413,
        "too large",
    );

    // Malformed JSON and wrong shapes.
    refused(
        &http::request(
            addr,
            "POST",
            "/api/survey",
            "application/json",
            b"{\"frame\": ",
        ),
        400,
        "malformed request body",
    );
    refused(
        &http::request(addr, "PUT", "/api/ontology", "application/json", b"[1, 2"),
        400,
        "malformed request body",
    );
    refused(
        &json(
            addr,
            "PUT",
            "/api/ontology",
            &json!({"dynamic": "cup", "static": "table"}),
        ),
        400,
        "missing field `task`",
    );
    refused(
        &json(
            addr,
            "PUT",
            "/api/ontology",
            &json!({"dynamic": "cup", "static": "table", "task": "x", "owner": "me"}),
        ),
        400,
        "unknown field `owner`",
    );
    refused(
        &json(
            addr,
            "POST",
            "/api/survey",
            &json!({"frame": {"kind": "camera"}}),
        ),
        400,
        "unknown variant `camera`",
    );
    refused(
        &json(addr, "POST", "/api/survey", &json!({"object": "cup"})),
        422,
        "`object` is for reconstructions",
    );
    refused(
        &http::request(addr, "POST", "/api/survey", "text/plain", b"hello"),
        415,
        "unsupported content type",
    );

    // Unknown labels and bad names in ontology requests.
    refused(
        &json(
            addr,
            "PUT",
            "/api/ontology",
            &json!({"dynamic": "lightsaber", "static": "table", "task": "x"}),
        ),
        422,
        "unknown dynamic label \"lightsaber\"",
    );
    refused(
        &json(
            addr,
            "PUT",
            "/api/ontology",
            &json!({"dynamic": "cup", "static": "moon", "task": "x"}),
        ),
        422,
        "unknown static label \"moon\"",
    );
    refused(
        &json(
            addr,
            "PUT",
            "/api/ontology",
            &json!({"dynamic": "cup", "static": "table", "task": "  "}),
        ),
        422,
        "invalid task: must not be empty",
    );
    refused(
        &http::request(addr, "DELETE", "/api/ontology/hammer", "", b""),
        404,
        "relation for \"hammer\" not found",
    );
    refused(
        &json(
            addr,
            "POST",
            "/api/reconstruct",
            &json!({"object": "lightsaber"}),
        ),
        422,
        "unknown dynamic label \"lightsaber\"",
    );

    // Uploads that are not what they claim.
    let f = common::scene::render("x", &[]);
    let color = common::scene::png_rgb(&f.color);
    let (ct, body) = http::multipart(&[
        ("color", Some("c.png"), &color),
        ("depth", Some("d.png"), &color),
    ]);
    refused(
        &http::request(addr, "POST", "/api/survey", &ct, &body),
        422,
        "expected a 16-bit greyscale PNG, got 8-bit RGB",
    );
    let (ct, body) = http::multipart(&[("color", Some("c.png"), b"GIF89a")]);
    refused(
        &http::request(addr, "POST", "/api/survey", &ct, &body),
        422,
        "invalid color: not a PNG",
    );
    let (ct, body) = http::multipart(&[("colour", Some("c.png"), &color)]);
    refused(
        &http::request(addr, "POST", "/api/survey", &ct, &body),
        422,
        "unknown upload field",
    );

    // Routing errors are JSON too.
    refused(&get(addr, "/api/nothing"), 404, "no route \"/api/nothing\"");
    refused(
        &http::request(addr, "DELETE", "/api/state", "", b""),
        405,
        "Method Not Allowed",
    );
    refused(&get(addr, "/assets/../../Cargo.toml"), 404, "no route");

    assert_eq!(
        snapshot(tmp.path()),
        before,
        "a refused request wrote something"
    );
    assert_eq!(
        get(addr, "/api/state").json()["phase"],
        "idle",
        "no job was started"
    );
}

/// The fuzz target `server_body`'s committed corpus (`fuzz/corpus/server_body`), which
/// `.ci/run` no longer fuzzes (its instrumented build of the HTTP and ONNX stacks was
/// 271 of the fuzz build's 441 s): every input, as a JSON body and as a multipart body
/// (the target's boundary), with `object` allowed as its mode byte says (the target's
/// own decoding, `FuzzJob::decode`), is read or refused by `read_job`, and none panics.
#[test]
fn the_server_body_fuzz_corpus_is_read_or_refused() {
    use axum::body::Body;
    use axum::http::header::CONTENT_TYPE;
    use semcell_server::api::body::{FuzzJob, FUZZ_BOUNDARY};
    use semcell_server::{App, ServerConfig};

    let tmp = tempfile::tempdir().unwrap();
    let service = std::sync::Arc::new(common::service::TestService::new(
        tmp.path(),
        std::time::Duration::ZERO,
    ));
    let config = ServerConfig {
        cell_dir: tmp.path().to_path_buf(),
        body_limit_bytes: 1 << 16,
        ..ServerConfig::default()
    };
    let app = App::new(service, config).unwrap();
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_time()
        .build()
        .unwrap();
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus/server_body");
    let (mut inputs, mut read, mut refused) = (0, 0, 0);
    for entry in std::fs::read_dir(&dir).unwrap() {
        let data = std::fs::read(entry.unwrap().path()).unwrap();
        // The target's input, read as the target reads it; each body is replayed as
        // the target sent it and as the other two content types.
        let Some(job) = FuzzJob::decode(&data) else {
            continue;
        };
        let multipart = format!("multipart/form-data; boundary={FUZZ_BOUNDARY}");
        let types = [
            job.content_type.as_deref(),
            Some("application/json"),
            Some(multipart.as_str()),
        ];
        for content_type in types {
            let mut req = axum::http::Request::builder()
                .method("POST")
                .uri("/api/survey");
            if let Some(ct) = content_type {
                let Ok(value) = axum::http::HeaderValue::from_str(ct) else {
                    continue;
                };
                req = req.header(CONTENT_TYPE, value);
            }
            let req = req.body(Body::from(job.body.to_vec())).unwrap();
            let reading = semcell_server::api::body::read_job(&app, req, job.with_object);
            match runtime.block_on(reading) {
                Ok(_) => read += 1,
                Err(_) => refused += 1,
            }
        }
        inputs += 1;
    }
    assert!(inputs >= 100, "{inputs} inputs in {}", dir.display());
    // Both outcomes occur: the corpus reaches the readers past the first checks.
    eprintln!("{inputs} inputs: {read} bodies read, {refused} refused");
    assert!(read > 0 && refused > 0, "{read} read, {refused} refused");
}
