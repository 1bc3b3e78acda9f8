//! `--world-up` on a dataset whose world is not z-up: 3DMatch's poses are in a camera's
//! frame, y roughly up. With `auto` (the default) the survey estimates up from the
//! sequence and finds the couch's seat as a work surface; with z forced, as before the
//! estimate, it finds none. Bad values are refused with one line.

mod common;

use std::process::Output;

use common::{assert_bad_input, read_json, semcell};
use semcell_testkit::require;

fn surfaces(cell: &std::path::Path) -> usize {
    let survey = read_json(&cell.join("survey/static.json"));
    survey["objects"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|o| o["label"] == "surface")
        .count()
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn three_d_match_up_is_estimated_and_its_surfaces_found() {
    let test = "three_d_match_up_is_estimated_and_its_surfaces_found";
    let Some(data) = require("data/rgbd/nvblox_3dmatch_replica", test) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let data = data.to_str().unwrap();
    let survey = |cell: &str, extra: &[&str]| {
        // `-v`: the choice of up is logged at `info` when stderr is not a terminal.
        let mut args = vec![
            "-v",
            "offline",
            "--cell",
            cell,
            "--dataset",
            data,
            "--detector",
            "yolox-nano",
            "--backend",
            "tract",
        ];
        args.extend_from_slice(extra);
        let o = semcell(&args, dir.path());
        assert!(o.status.success(), "{}", text(&o));
        text(&o)
    };
    let auto = survey("auto", &[]);
    assert!(
        auto.contains("estimated from horizontal planes of the depth"),
        "{auto}"
    );
    let config = read_json(&dir.path().join("auto/survey/config.json"));
    let up = config["run"]["config"]["world_up"].as_array().unwrap()[1]
        .as_f64()
        .unwrap();
    assert!(up > 0.99, "the estimate is y up: {config}");
    assert!(surfaces(&dir.path().join("auto")) >= 1, "{auto}");

    let z = survey("z", &["--world-up", "0,0,1"]);
    assert!(z.contains("(given)"), "{z}");
    assert_eq!(surfaces(&dir.path().join("z")), 0, "{z}");

    let o = semcell(
        &[
            "offline",
            "--cell",
            "bad",
            "--dataset",
            data,
            "--world-up",
            "0,0",
        ],
        dir.path(),
    );
    assert_bad_input(&o, &["--world-up", "three numbers"]);
}

/// `semcell live` on the same sequence builds its map in the 3DMatch frame turned so
/// that the estimated up is +z, says so, and records it in summary.json; up given as
/// z keeps the poses' frame; a zero up is refused with one line.
#[test]
fn live_maps_3dmatch_in_a_frame_turned_to_its_up() {
    let test = "live_maps_3dmatch_in_a_frame_turned_to_its_up";
    let Some(data) = require("data/rgbd/nvblox_3dmatch_replica", test) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let data = data.to_str().unwrap();
    let live = |cell: &str, extra: &[&str]| {
        let mut args = vec![
            "live",
            "--cell",
            cell,
            "--dataset",
            data,
            "--frames",
            "0..3",
            "--detector",
            "yolox-nano",
            "--backend",
            "tract",
        ];
        args.extend_from_slice(extra);
        semcell(&args, dir.path())
    };
    let o = live("auto", &[]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        text(&o).contains("map frame: the poses' frame turned")
            && text(&o).contains("estimated from horizontal planes of the depth"),
        "{}",
        text(&o)
    );
    let summary = read_json(&dir.path().join("auto/live/summary.json"));
    let up = summary["poses_up"][1].as_f64().unwrap();
    assert!(up > 0.99, "the estimate is y up: {summary}");
    let rows = &summary["world_from_poses"];
    // The map's z axis is the poses' up: the third row of the rotation is `up`.
    let third: Vec<f64> = (0..3).map(|c| rows[2][c].as_f64().unwrap()).collect();
    assert!((third[1] - up).abs() < 1e-9, "{summary}");

    let o = live("z", &["--world-up", "0,0,1"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("turned 0.0 deg"), "{}", text(&o));

    let o = live("bad", &["--world-up", "0,0,0"]);
    assert_bad_input(&o, &["--world-up", "not a direction"]);
}
