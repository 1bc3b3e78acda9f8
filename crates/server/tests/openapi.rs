//! `api/openapi.yaml` lists exactly the server's routes, and each listed route is served
//! (not the 404/405 fallback).

mod common;

use std::collections::BTreeSet;

/// `(method, path)` pairs under `paths:` (two-space path keys, four-space method keys).
fn spec_routes(yaml: &str) -> BTreeSet<(String, String)> {
    let mut out = BTreeSet::new();
    let mut in_paths = false;
    let mut path = None;
    for line in yaml.lines() {
        if !line.starts_with(' ') && !line.is_empty() {
            in_paths = line == "paths:";
            continue;
        }
        if !in_paths {
            continue;
        }
        if let Some(p) = line.strip_prefix("  /") {
            path = Some(format!("/{}", p.trim_end_matches(':')));
        } else if let Some(m) = line.strip_prefix("    ").filter(|m| !m.starts_with(' ')) {
            let m = m.trim_end_matches(':');
            if ["get", "put", "post", "delete", "patch"].contains(&m) {
                out.insert((m.to_string(), path.clone().expect("method before path")));
            }
        }
    }
    out
}

#[test]
fn spec_matches_routes_and_every_route_is_served() {
    let spec = spec_routes(semcell_server::assets::OPENAPI_YAML);
    let routes: BTreeSet<_> = semcell_server::ROUTES
        .iter()
        .map(|(m, p)| (m.to_string(), p.to_string()))
        .collect();
    assert_eq!(
        spec, routes,
        "api/openapi.yaml and semcell_server::ROUTES disagree"
    );

    let tmp = tempfile::tempdir().unwrap();
    let server = common::test_server(tmp.path(), 1);
    for (method, path) in &routes {
        let concrete = path
            .replace("{dynamic}", "cup")
            .replace("{kind}", "survey")
            .replace(
                "{file}",
                if path.starts_with("/assets") {
                    "app.js"
                } else {
                    "masks.png"
                },
            );
        let body: &[u8] = if method == "put" { b"{}" } else { b"" };
        let r = common::http::request(
            server.addr,
            &method.to_uppercase(),
            &concrete,
            "application/json",
            body,
        );
        assert_ne!(r.status, 405, "{method} {concrete}");
        if r.status == 404 {
            let msg = r.json()["error"].as_str().unwrap_or("").to_string();
            assert!(
                !msg.starts_with("no route"),
                "{method} {concrete} is not routed: {msg}"
            );
        }
    }
}
