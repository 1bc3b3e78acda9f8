//! `semcell live --record`: the bag, read by PyPI `rosbags` (its rosbag2 reader and CDR
//! deserialiser, types parsed from the bag's own schemas), holds what the saved map
//! holds.

use std::path::Path;

use serde_json::Value;

/// Checks `bag`, recorded over `frames` frames with `--every every`, against the map
/// the same run saved in `live` (`summary.json`, `instances.json`, `map.bt`).
pub fn bag_is_the_saved_map(bag: &Path, live: &Path, frames: usize, every: usize) {
    if semcell_testkit::require_python("rosbags, numpy", "live --record").is_none() {
        return;
    }
    let dump_path = bag.with_extension("json");
    let script = semcell_testkit::workspace_root().join("reference/rosbags_bag.py");
    semcell_testkit::run_ok(
        std::process::Command::new("python3")
            .arg(script)
            .arg("dump")
            .arg(bag)
            .arg(&dump_path),
    );
    let dump: Vec<Value> = serde_json::from_str(&std::fs::read_to_string(&dump_path).unwrap())
        .expect("the dump's JSON");
    let on = |topic: &str| -> Vec<&Value> { dump.iter().filter(|m| m["topic"] == topic).collect() };
    let saves = frames.div_ceil(every);
    let expected = [
        ("/tf", "tf2_msgs/msg/TFMessage", "volatile", frames),
        (
            "/semcell/live/instances",
            "vision_msgs/msg/Detection3DArray",
            "volatile",
            frames,
        ),
        (
            "/semcell/live/markers",
            "visualization_msgs/msg/MarkerArray",
            "volatile",
            frames,
        ),
        (
            "/semcell/live/map_cloud",
            "sensor_msgs/msg/PointCloud2",
            "volatile",
            saves,
        ),
        (
            "/semcell/octomap_binary",
            "octomap_msgs/msg/Octomap",
            "transient_local",
            saves,
        ),
    ];
    for (topic, ros_type, durability, count) in expected {
        let got = on(topic);
        assert_eq!(got.len(), count, "{topic}: messages");
        for m in &got {
            assert_eq!(m["type"], ros_type, "{topic}");
            assert_eq!(m["durability"], durability, "{topic}");
            assert_eq!(m["reserialized_equal"], true, "{topic}");
        }
    }
    let labels = on("/semcell/label_info");
    assert!(!labels.is_empty(), "no LabelInfo");
    assert_eq!(labels[0]["durability"], "transient_local");
    let times: Vec<u64> = on("/tf")
        .iter()
        .map(|m| m["log_time"].as_u64().unwrap())
        .collect();
    assert!(
        times.windows(2).all(|w| w[0] < w[1]),
        "frame times not increasing: {times:?}"
    );

    // The last messages are the saved map.
    let summary = super::common::read_json(&live.join("summary.json"));
    let instances = super::common::read_json(&live.join("instances.json"));
    let cloud = on("/semcell/live/map_cloud").pop().unwrap();
    assert_eq!(
        cloud["value"]["width"], summary["occupied_leaves"],
        "map cloud points vs the map's occupied leaves"
    );
    let last = on("/semcell/live/instances").pop().unwrap();
    let detections = last["value"]["detections"].as_array().unwrap();
    let live_ones = summary["live"].as_array().unwrap();
    assert_eq!(detections.len(), live_ones.len(), "live instances");
    let names = labels.last().unwrap()["value"]["class_map"]
        .as_array()
        .unwrap();
    let class_id = |name: &str| {
        names
            .iter()
            .find(|c| c["class_name"] == name)
            .map(|c| c["class_id"].to_string())
            .unwrap_or_else(|| panic!("{name} not in LabelInfo"))
    };
    let per_instance = &cloud["uint32_fields"]["instance"];
    let per_label = &cloud["uint32_fields"]["label"];
    for inst in live_ones {
        let id = inst["id"].to_string();
        let d = detections
            .iter()
            .find(|d| d["id"] == id.as_str())
            .unwrap_or_else(|| panic!("instance {id} not published"));
        let hyp = &d["results"][0];
        assert_eq!(hyp["hypothesis"]["class_id"], inst["class"]);
        let p = &hyp["pose"]["pose"]["position"];
        for (axis, k) in ["x", "y", "z"].iter().enumerate() {
            let (a, b) = (
                p[k].as_f64().unwrap(),
                inst["centroid_world"][axis].as_f64().unwrap(),
            );
            assert!(
                (a - b).abs() < 1e-9,
                "instance {id} centroid {k}: {a} vs {b}"
            );
        }
        let cells = instances["instances"]
            .as_array()
            .unwrap()
            .iter()
            .find(|i| i["id"] == inst["id"])
            .map(|i| i["core_leaves"].as_array().map_or(0, Vec::len))
            .unwrap();
        let points = per_instance[&id].as_u64().unwrap_or(0) as usize;
        assert!(
            points > 0 && points <= cells,
            "instance {id}: {points} cloud points, {cells} core cells"
        );
        assert!(
            per_label[&class_id(inst["class"].as_str().unwrap())]
                .as_u64()
                .is_some(),
            "no point of instance {id}'s class"
        );
    }

    // The octomap is the saved map.bt's node stream (what follows its text header).
    let bt = std::fs::read(live.join("map.bt")).unwrap();
    let (_, at) = semcell_map::octomap::header::parse_header(
        &bt,
        semcell_map::octomap::header::BT_MAGIC,
        &live.join("map.bt"),
    )
    .expect("map.bt's header");
    let octomap = on("/semcell/octomap_binary").pop().unwrap();
    assert_eq!(octomap["value"]["data"]["len"], bt.len() - at);
    let digest = semcell_testkit::run_ok(std::process::Command::new("python3").args([
        "-c",
        &format!(
            "import hashlib,sys; print(hashlib.sha256(open(sys.argv[1],'rb').read()[{at}:]).hexdigest())"
        ),
        live.join("map.bt").to_str().unwrap(),
    ]));
    assert_eq!(
        octomap["value"]["data"]["sha256"].as_str().unwrap(),
        String::from_utf8_lossy(&digest.stdout).trim(),
        "the recorded octomap vs map.bt"
    );
    eprintln!(
        "live --record: rosbags read {} messages; the last map cloud ({} points), instances and octomap are the saved map",
        dump.len(),
        cloud["value"]["width"]
    );
}
