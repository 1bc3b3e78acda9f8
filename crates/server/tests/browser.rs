//! The operator page end to end in headless Chromium, over the real engine: survey ->
//! set ontology -> find, asserting on what the page shows, the 3D canvas not all
//! background, a screenshot of each tab in `target/test-output/web/<case>/`. Runs
//! `web/tests/e2e.mjs` (node, npm playwright-core, Debian chromium; `.ci/setup`
//! installs them) on
//! - the synthetic work cell with oracle perception (no model needed), asking for a
//!   tool the truth places on its related static object;
//! - a real TUM fr1/desk frame with the default detector: `keyboard -> surface -> typing`.
//!
//! The synthetic cell also holds a live map (the first frames of a synthetic sequence
//! fused with oracle perception), which the "Live map" tab must list and draw.

mod common;

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use semcell_testkit::{require_tool, workspace_root};

/// One Chromium at a time: two at once on a 2-core machine only slow both down.
static BROWSER: Mutex<()> = Mutex::new(());

/// Node, Chromium and `npm ci` in `web/`; `None` (skip) or panic under CI when missing.
fn browser_tools(test: &str) -> Option<PathBuf> {
    require_tool("node", &["--version"], "node", test)?;
    require_tool("/usr/bin/chromium", &["--version"], "Debian chromium", test)?;
    let web = workspace_root().join("web");
    let probe = format!(
        "{}/node_modules/playwright-core/package.json",
        web.display()
    );
    require_tool(
        "test",
        &["-f", &probe],
        "playwright-core (npm ci in web/)",
        test,
    )?;
    Some(web)
}

/// Runs the page test against `addr` for the relation `(dynamic, static, task)`,
/// expecting the page to say `perception`; screenshots go to `out`.
fn run_e2e(
    web: &Path,
    addr: std::net::SocketAddr,
    out: &Path,
    triple: [&str; 3],
    perception: &str,
    live_instances: Option<usize>,
) {
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let _ = std::fs::remove_dir_all(out);
    let status = std::process::Command::new("node")
        .current_dir(web)
        .arg("tests/e2e.mjs")
        .arg(format!("http://{addr}"))
        .arg(out)
        .args(triple)
        .arg(perception)
        // A real survey or reconstruction on a busy 2-core machine: minutes at worst.
        .env("E2E_JOB_TIMEOUT_MS", "300000")
        .envs(live_instances.map(|n| ("E2E_LIVE_INSTANCES", n.to_string())))
        .status()
        .expect("run node");
    assert!(
        status.success(),
        "web/tests/e2e.mjs failed; see its output and {}/failure.png",
        out.display()
    );
    for name in [
        "1-detections-survey",
        "2-masks-survey",
        "3-ontology",
        "4-find",
        "5-detections-online",
        "6-masks-online",
        "7-3d",
        "8-live",
    ] {
        let png = out.join(format!("{name}.png"));
        let len = std::fs::metadata(&png).map(|m| m.len()).unwrap_or(0);
        // A blank 1280x860 PNG compresses to a few kB; a rendered tab is far larger.
        assert!(len > 20_000, "{} is {len} bytes", png.display());
    }
    eprintln!("screenshots in {}", out.display());
}

fn out_dir(case: &str) -> PathBuf {
    workspace_root().join("target/test-output/web").join(case)
}

#[test]
fn page_on_the_synthetic_cell_with_oracle_perception() {
    let Some(web) = browser_tools("page_on_the_synthetic_cell_with_oracle_perception") else {
        return;
    };
    let ((dynamic, statik, task), _) = common::engine::findable_tool(&common::engine::synth_cell());
    let tmp = tempfile::tempdir().unwrap();
    let server = common::engine::synthetic_server(tmp.path());
    // A live map written into the cell while the server runs, as `semcell live` beside
    // it would: the "Live map" tab must list and draw it.
    let live = common::engine::live_map_in(&tmp.path().join("cell"));
    run_e2e(
        &web,
        server.addr,
        &out_dir("synthetic"),
        [&dynamic, &statik, &task],
        "oracle",
        Some(live),
    );
}

#[test]
fn page_on_a_real_tum_frame_with_the_default_detector() {
    let test = "page_on_a_real_tum_frame_with_the_default_detector";
    let Some(web) = browser_tools(test) else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let Some(server) = common::engine::tum_server(tmp.path(), test) else {
        return;
    };
    run_e2e(
        &web,
        server.addr,
        &out_dir("tum"),
        ["keyboard", "surface", "typing"],
        "yolov12n",
        None,
    );
}

#[test]
fn committed_bundle_is_what_the_sources_build_to() {
    let Some(web) = browser_tools("committed_bundle_is_what_the_sources_build_to") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let status = std::process::Command::new("node")
        .current_dir(&web)
        .arg("build.mjs")
        .arg(tmp.path())
        .status()
        .expect("run node");
    assert!(status.success(), "node build.mjs failed");
    for f in ["index.html", "app.js", "app.css"] {
        let built = std::fs::read(tmp.path().join(f)).unwrap();
        let committed = std::fs::read(web.join("dist").join(f)).unwrap();
        assert!(
            built == committed,
            "web/dist/{f} is stale: run `npm run build` in web/ and commit dist/"
        );
    }
}
