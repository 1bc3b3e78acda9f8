//! The operator page end to end in headless Chromium: survey -> set ontology -> find,
//! asserting on what the page shows, the 3D canvas not all background, a screenshot of
//! each tab in `target/test-output/web/`. Runs `web/tests/e2e.mjs` (node, npm
//! playwright-core, Debian chromium; `.ci/setup` installs them).

mod common;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use semcell_io::shared::{require_tool, workspace_root};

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

#[test]
fn page_survey_ontology_find_in_chromium() {
    let Some(web) = browser_tools("page_survey_ontology_find_in_chromium") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let config = common::cell_and_data(tmp.path());
    // The service behind the page. To run the same test on the real engine, replace this
    // line with the engine's adapter (synthetic cell or a TUM frame as `--cell`).
    let service = Arc::new(common::TestService::new(
        &config.cell_dir,
        Duration::from_millis(150),
    ));
    let server = common::start(service, config);

    let out = workspace_root().join("target/test-output/web");
    let _ = std::fs::remove_dir_all(&out);
    let status = std::process::Command::new("node")
        .current_dir(&web)
        .arg("tests/e2e.mjs")
        .arg(format!("http://{}", server.addr))
        .arg(&out)
        .args(["screwdriver", "table", "screwing"])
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
        "6-3d",
    ] {
        let png = out.join(format!("{name}.png"));
        let len = std::fs::metadata(&png).map(|m| m.len()).unwrap_or(0);
        // A blank 1280x860 PNG compresses to a few kB; a rendered tab is far larger.
        assert!(len > 20_000, "{} is {len} bytes", png.display());
    }
    eprintln!("screenshots in {}", out.display());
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
