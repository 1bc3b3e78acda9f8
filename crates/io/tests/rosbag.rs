//! rosbag2 MCAP against writers and a reader nobody on our team wrote: bags made by PyPI
//! `rosbags` and `mcap-ros2-support` from a TUM folder give the folder's frames; a bag
//! semcell writes is read back by `rosbags` with every message intact
//! (`reference/rosbags_bag.py`).

use std::path::{Path, PathBuf};
use std::process::Command;

use semcell_core::{Pose, RgbdFrame};
use semcell_io::rosbag::{BagFrames, BagOptions, BagTopics, BagWriter, PoseSource};
use semcell_io::Dataset;
use semcell_msgs::types::{
    builtin_interfaces::Time, octomap_msgs::Octomap, std_msgs::Header, vision_msgs,
};
use semcell_msgs::Message;
use semcell_testkit::{require, require_python, run_ok, workspace_root};
use serde_json::Value;
use sha2::{Digest, Sha256};

const TUM: &str = "data/rgbd/tum_fr1_desk";

fn script(args: &[&str]) {
    let path = workspace_root().join("reference/rosbags_bag.py");
    run_ok(Command::new("python3").arg(path).args(args));
}

fn tf_topics(world: &str) -> BagTopics {
    BagTopics {
        color: "/camera/color/image_raw".into(),
        depth: "/camera/depth/image_raw".into(),
        camera_info: "/camera/color/camera_info".into(),
        pose: PoseSource::Tf {
            world_frame: world.into(),
            camera_frame: None,
            tf_topic: "/tf".into(),
            tf_static_topic: "/tf_static".into(),
        },
    }
}

/// Largest difference of two poses' matrix entries (rotation unitless, translation m).
fn pose_diff(a: &Pose, b: &Pose) -> f64 {
    let (ra, rb) = (a.to_rows(), b.to_rows());
    (0..3)
        .flat_map(|r| (0..4).map(move |c| (r, c)))
        .map(|(r, c)| (ra[r][c] - rb[r][c]).abs())
        .fold(0.0, f64::max)
}

/// Frames equal: same pixels, intrinsics and depth scale; poses and stamps within `tol`.
fn assert_same_frames(bag: &[RgbdFrame], folder: &[RgbdFrame], tol: f64, what: &str) {
    assert_eq!(bag.len(), folder.len(), "{what}: frame count");
    for (i, (b, f)) in bag.iter().zip(folder).enumerate() {
        assert!(b.color == f.color, "{what}: frame {i} colour differs");
        assert!(b.depth == f.depth, "{what}: frame {i} depth differs");
        assert_eq!(
            (b.intrinsics, b.depth_scale),
            (f.intrinsics, f.depth_scale),
            "{what}: frame {i}"
        );
        let d = pose_diff(&b.world_from_camera.unwrap(), &f.world_from_camera.unwrap());
        assert!(d < tol, "{what}: frame {i} pose differs by {d}");
        let dt = (b.timestamp.unwrap() - f.timestamp.unwrap()).abs();
        assert!(dt < 1e-6, "{what}: frame {i} stamp differs by {dt} s");
    }
}

fn folder_frames(dir: &Path) -> Vec<RgbdFrame> {
    let ds = Dataset::open(dir).unwrap();
    (0..ds.len()).map(|i| ds.frame(i).unwrap()).collect()
}

#[test]
fn bags_from_rosbags_and_mcap_ros2_give_the_folder_frames() {
    let test = "bags_from_rosbags_and_mcap_ros2_give_the_folder_frames";
    let Some(dir) = require(TUM, test) else {
        return;
    };
    if require_python("rosbags, mcap_ros2, cv2", test).is_none() {
        return;
    }
    let folder = folder_frames(&dir);
    let tmp = tempfile::tempdir().unwrap();
    // rosbags writes a bag folder `<name>/<name>.mcap`; mcap-ros2 a bare file, with
    // uncompressed or zstd chunks.
    let cases: [(&str, PathBuf, &str); 3] = [
        ("rosbags", tmp.path().join("a"), "world"),
        ("mcap-ros2", tmp.path().join("b.mcap"), "map"),
        ("mcap-ros2-zstd", tmp.path().join("c.mcap"), "map"),
    ];
    for (writer, out, world) in cases {
        script(&[
            "write-tum",
            dir.to_str().unwrap(),
            out.to_str().unwrap(),
            "--writer",
            writer,
        ]);
        let file = if out.is_dir() {
            out.join("a.mcap")
        } else {
            out
        };
        let options = BagOptions {
            topics: tf_topics(world),
            depth_scale: Some(5000.0),
            ..Default::default()
        };
        let bag = BagFrames::open(&file, &options).unwrap();
        assert_eq!(bag.skipped_without_pose(), 0, "{writer}");
        // Poses: the bag's /tf rows interpolated at the colour stamps, as the folder's
        // groundtruth; 1e-6 covers the f64 rounding of 1.3e9 s stamps (ulp 2.4e-7 s)
        // at hand-held speeds (< 1 m/s, < 1 rad/s).
        assert_same_frames(&bag.frames().unwrap(), &folder, 1e-6, writer);
    }
}

fn header(t: f64, frame: &str) -> Header {
    Header {
        stamp: Time::from_secs_f64(t),
        frame_id: frame.into(),
    }
}

#[test]
fn a_bag_semcell_writes_is_read_back_by_rosbags_intact() {
    let test = "a_bag_semcell_writes_is_read_back_by_rosbags_intact";
    let Some(dir) = require(TUM, test) else {
        return;
    };
    if require_python("rosbags, cv2", test).is_none() {
        return;
    }
    let folder = folder_frames(&dir);
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("semcell.mcap");
    let topics = tf_topics("map");
    let mut expected: Vec<(String, &str, String)> = Vec::new();
    let sha = |b: &[u8]| format!("{:x}", Sha256::digest(b));
    let mut bag = BagWriter::create(&path).unwrap();
    for f in &folder {
        bag.write_frame(f, &topics).unwrap();
    }
    // What the node publishes besides frames: detections and the map.
    let t0 = folder[0].timestamp.unwrap();
    let mut det = vision_msgs::Detection3DArray {
        header: header(t0, "map"),
        ..Default::default()
    };
    det.detections.push(vision_msgs::Detection3D {
        header: header(t0, "map"),
        id: "screwdriver#1".into(),
        ..Default::default()
    });
    let octomap = Octomap {
        header: header(t0, "map"),
        binary: true,
        id: "OcTree".into(),
        resolution: 0.05,
        data: vec![-1, 0, 3, 7],
    };
    let ns = Time::from_secs_f64(t0).as_nanos() as u64;
    bag.write("/semcell/detections", ns, &det).unwrap();
    bag.write("/semcell/octomap", ns, &octomap).unwrap();
    expected.push((
        "/semcell/detections".into(),
        vision_msgs::Detection3DArray::TYPE_NAME,
        sha(&det.to_cdr()),
    ));
    expected.push((
        "/semcell/octomap".into(),
        Octomap::TYPE_NAME,
        sha(&octomap.to_cdr()),
    ));
    bag.finish().unwrap();

    let out = tmp.path().join("dump.json");
    script(&["dump", path.to_str().unwrap(), out.to_str().unwrap()]);
    let dump: Vec<Value> = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    // 9 frames x (colour, depth, camera info, tf) + detections + octomap.
    assert_eq!(dump.len(), folder.len() * 4 + 2);
    assert!(dump
        .iter()
        .all(|m| m["reserialized_equal"] == Value::Bool(true)));
    for (topic, typ, digest) in &expected {
        let m = dump
            .iter()
            .find(|m| m["topic"] == *topic.as_str())
            .unwrap_or_else(|| panic!("{topic} missing"));
        assert_eq!(
            (m["type"].as_str().unwrap(), m["sha256"].as_str().unwrap()),
            (*typ, digest.as_str()),
            "{topic}"
        );
    }
    let oct = &dump
        .iter()
        .find(|m| m["topic"] == "/semcell/octomap")
        .unwrap()["value"];
    assert_eq!(
        (oct["id"].as_str(), oct["resolution"].as_f64(), &oct["data"]),
        (
            Some("OcTree"),
            Some(0.05),
            &serde_json::json!([-1, 0, 3, 7])
        )
    );
    // Every colour image rosbags read holds the folder's pixels (sha256 of rgb8 bytes).
    let colours: Vec<&Value> = dump
        .iter()
        .filter(|m| m["topic"] == "/camera/color/image_raw")
        .collect();
    for (m, f) in colours.iter().zip(&folder) {
        let rgb: Vec<u8> = f.color.pixels().iter().flatten().copied().collect();
        assert_eq!(m["value"]["data"]["sha256"].as_str().unwrap(), sha(&rgb));
        assert_eq!(m["value"]["encoding"], "rgb8");
    }
    // And semcell reads its own bag back to the folder's frames (poses through a
    // quaternion: 1e-9).
    let options = BagOptions {
        topics,
        depth_scale: Some(5000.0),
        ..Default::default()
    };
    assert_same_frames(
        &BagFrames::open(&path, &options).unwrap().frames().unwrap(),
        &folder,
        1e-9,
        "semcell",
    );
}

#[test]
fn bad_bags_are_one_line_errors_naming_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("x.mcap");
    std::fs::write(&path, b"\x89MCAP0\r\nnot really").unwrap();
    let err = BagFrames::open(&path, &BagOptions::default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("x.mcap") && !err.contains('\n'), "{err}");

    // A valid bag without the depth topic.
    let mut bag = BagWriter::create(&path).unwrap();
    bag.write(
        "/camera/camera/color/image_raw",
        1,
        &semcell_msgs::types::sensor_msgs::Image::default(),
    )
    .unwrap();
    bag.finish().unwrap();
    let err = BagFrames::open(&path, &BagOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("x.mcap")
            && err.contains("no depth messages on /camera/camera/aligned_depth_to_color/image_raw"),
        "{err}"
    );

    // A topic keeps its type.
    let mut bag = BagWriter::create(&path).unwrap();
    bag.write("/t", 1, &header(1.0, "a")).unwrap();
    let err = bag
        .write("/t", 2, &octomap_default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("/t has type std_msgs/msg/Header"), "{err}");
}

fn octomap_default() -> Octomap {
    Octomap::default()
}
