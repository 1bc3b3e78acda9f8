//! The interop run's recording and latency checks (`ros_cli.rs`).

use super::harness::Run;

/// `--record`: rosbags reads the bag back (types parsed from its own schemas) with every
/// message the peer received, in order, byte for byte (sha256 of the CDR payload), each
/// re-serialising to the same bytes, and the latched topics recorded transient local.
pub fn recording_is_what_the_peer_received(run: &Run) {
    let bag = run.dir.join("out.mcap");
    assert!(bag.is_file(), "no bag at {}", bag.display());
    let dump_path = run.dir.join("dump.json");
    let script = semcell_testkit::workspace_root().join("reference/rosbags_bag.py");
    semcell_testkit::run_ok(
        std::process::Command::new("python3")
            .arg(script)
            .arg("dump")
            .arg(&bag)
            .arg(&dump_path),
    );
    let dump: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(&dump_path).unwrap()).unwrap();
    let received = run.report["received"].as_object().unwrap();
    let expected: usize = received
        .values()
        .map(|v| v.as_array().map_or(0, Vec::len))
        .sum();
    assert_eq!(dump.len(), expected, "messages in the bag vs received");
    let types = [
        (
            "/semcell/semantic_cloud",
            "sensor_msgs/msg/PointCloud2",
            "volatile",
        ),
        (
            "/semcell/markers",
            "visualization_msgs/msg/MarkerArray",
            "volatile",
        ),
        (
            "/semcell/detections_3d",
            "vision_msgs/msg/Detection3DArray",
            "volatile",
        ),
        (
            "/semcell/detections_2d",
            "vision_msgs/msg/Detection2DArray",
            "volatile",
        ),
        (
            "/semcell/label_info",
            "vision_msgs/msg/LabelInfo",
            "transient_local",
        ),
        (
            "/semcell/octomap_binary",
            "octomap_msgs/msg/Octomap",
            "transient_local",
        ),
    ];
    for (topic, ros_type, durability) in types {
        let in_bag: Vec<&serde_json::Value> = dump.iter().filter(|m| m["topic"] == topic).collect();
        let digests: Vec<&str> = in_bag.iter().filter_map(|m| m["sha256"].as_str()).collect();
        let got: Vec<&str> = received[topic]
            .as_array()
            .unwrap_or_else(|| panic!("the peer received nothing on {topic}"))
            .iter()
            .filter_map(|v| v.as_str())
            .collect();
        assert!(!got.is_empty(), "{topic}: nothing received");
        assert_eq!(digests, got, "{topic}: recorded payloads vs received");
        for m in &in_bag {
            assert_eq!(m["type"], ros_type, "{topic}");
            assert_eq!(m["reserialized_equal"], true, "{topic}");
            assert_eq!(m["durability"], durability, "{topic}");
        }
    }
    eprintln!(
        "recording: rosbags read {} messages on {} topics, each equal to what the peer received",
        dump.len(),
        types.len()
    );
}

/// The node's per-frame latency (`--summary` and its exit line), and the peer's view.
pub fn latency_is_reported(run: &Run, frames: u32) {
    let summary = super::common::read_json(&run.dir.join("summary.json"));
    let e = &summary["every_frame"];
    let n = e["reconstructed"].as_u64().unwrap_or(0);
    let lat = &e["latency"];
    assert!(n >= 1 && n <= frames as u64, "{summary}");
    assert_eq!(lat["n"].as_u64(), Some(n), "{summary}");
    let (median, p90) = (
        lat["median_ms"].as_f64().unwrap(),
        lat["p90_ms"].as_f64().unwrap(),
    );
    assert!(0.0 < median && median <= p90, "{summary}");
    assert!(
        run.log
            .contains("semcell: per-frame latency (arrival to cloud published)"),
        "no latency line at exit"
    );
    let peer = &run.report["latency"];
    eprintln!(
        "per-frame latency, frame arrival to cloud published (semcell): {n} of {frames} frames, \
         median {median:.1} ms, p90 {p90:.1} ms; skipped while busy {}, failed {}",
        e["skipped_busy"], e["failed"]
    );
    eprintln!(
        "per-frame latency, frame sent to cloud received (peer): {} clouds, {:?} ms",
        peer["clouds"], peer["ms"]
    );
}
