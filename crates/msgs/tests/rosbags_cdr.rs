//! Our CDR against PyPI `rosbags` (its `serialize_cdr` / `deserialize_cdr` with the Kilted
//! typestore, our vision_msgs / octomap_msgs / semcell_msgs registered from our `.msg` and
//! `.srv` text), through `reference/rosbags_cdr.py`.

mod common;

use semcell_msgs::types::*;
use semcell_msgs::Message;
use serde_json::Value;

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn unhex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

/// Decodes rosbags' bytes as `T`, checks the values (as JSON, field by field) and that our
/// encoding gives back the same bytes. Returns an error text instead of panicking so the
/// test can list every failure.
fn check<T: Message>(entry: &Value) -> Result<(), String> {
    let bytes = unhex(entry["cdr"].as_str().unwrap());
    let msg = T::from_cdr(&bytes).map_err(|e| format!("decode: {e}"))?;
    let ours = serde_json::to_value(&msg).unwrap();
    if ours != entry["value"] {
        return Err(format!(
            "values differ:\n ours     {ours}\n rosbags  {}",
            entry["value"]
        ));
    }
    let again = msg.to_cdr();
    if again != bytes {
        return Err(format!(
            "bytes differ:\n ours     {}\n rosbags  {}",
            hex(&again),
            hex(&bytes)
        ));
    }
    Ok(())
}

macro_rules! check_by_name {
    ($($t:ty),*) => {
        fn check_named(name: &str, entry: &Value) -> Option<Result<(), String>> {
            $( if name == <$t as Message>::TYPE_NAME { return Some(check::<$t>(entry)); } )*
            None
        }
        fn encode_named(name: &str, entry: &Value) -> Option<Vec<u8>> {
            let bytes = unhex(entry["cdr"].as_str().unwrap());
            $( if name == <$t as Message>::TYPE_NAME {
                return Some(<$t>::from_cdr(&bytes).ok()?.to_cdr());
            } )*
            None
        }
    };
}
all_rust_types!(check_by_name);

#[test]
fn every_type_matches_rosbags_bytes_and_values() {
    let test = "every_type_matches_rosbags_bytes_and_values";
    if semcell_testkit::require_python("rosbags, numpy", test).is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ref.json");
    common::reference_script(&["make", out.to_str().unwrap(), "--per-type", "5"]);
    let reference: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let instances = reference["instances"].as_array().unwrap();
    let mut failures = Vec::new();
    let mut checked = std::collections::BTreeMap::<&str, usize>::new();
    for entry in instances {
        let name = entry["type"].as_str().unwrap();
        if common::NO_RUST_TYPE.contains(&name) {
            continue;
        }
        match check_named(name, entry) {
            Some(Ok(())) => *checked.entry(name).or_default() += 1,
            Some(Err(e)) => failures.push(format!("{name}: {e}")),
            None => failures.push(format!("{name}: no Rust type")),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} instances differ:\n{}",
        failures.len(),
        instances.len(),
        failures.join("\n")
    );
    // Every Rust message type was exercised with 5 instances.
    for t in semcell_msgs::all_types()
        .iter()
        .filter(|t| common::needs_rust_type(t))
    {
        assert_eq!(
            checked.get(t.name),
            Some(&5),
            "{} not checked against rosbags",
            t.name
        );
    }
    eprintln!(
        "{} instances of {} types equal rosbags' bytes and values",
        instances.len(),
        checked.len()
    );
}

/// Messages built here (not decoded from rosbags first): rosbags decodes our bytes,
/// serialises them back to the same bytes, and sees the values we wrote.
#[test]
fn rosbags_decodes_what_we_encode() {
    let test = "rosbags_decodes_what_we_encode";
    if semcell_testkit::require_python("rosbags, numpy", test).is_none() {
        return;
    }
    let header = std_msgs::Header {
        stamp: builtin_interfaces::Time {
            sec: 1_700_000_000,
            nanosec: 123,
        },
        frame_id: "map".into(),
    };
    let field = |name: &str, offset, datatype| sensor_msgs::PointField {
        name: name.into(),
        offset,
        datatype,
        count: 1,
    };
    let cloud = sensor_msgs::PointCloud2 {
        header: header.clone(),
        height: 1,
        width: 2,
        fields: vec![
            field("x", 0, sensor_msgs::PointField::FLOAT32),
            field("y", 4, sensor_msgs::PointField::FLOAT32),
            field("z", 8, sensor_msgs::PointField::FLOAT32),
            field("rgb", 12, sensor_msgs::PointField::UINT32),
            field("label", 16, sensor_msgs::PointField::UINT16),
        ],
        is_bigendian: false,
        point_step: 18,
        row_step: 36,
        data: (0..36u8).collect(),
        is_dense: true,
    };
    let mut bbox = vision_msgs::BoundingBox3D::default();
    bbox.center.position = geometry_msgs::Point {
        x: 0.25,
        y: -1.0,
        z: 0.75,
    };
    bbox.center.orientation = geometry_msgs::Quaternion::IDENTITY;
    bbox.size = geometry_msgs::Vector3 {
        x: 0.2,
        y: 0.03,
        z: 0.03,
    };
    let mut hypothesis = vision_msgs::ObjectHypothesisWithPose {
        hypothesis: vision_msgs::ObjectHypothesis {
            class_id: "screwdriver".into(),
            score: 0.875,
        },
        ..Default::default()
    };
    hypothesis.pose.covariance[35] = 0.5;
    let detection = vision_msgs::Detection3D {
        header: header.clone(),
        results: vec![hypothesis],
        bbox: bbox.clone(),
        id: "7".into(),
    };
    let found = semcell::FindToolResponse {
        success: true,
        message: "screwdriver on workbench".into(),
        detections_3d: vision_msgs::Detection3DArray {
            header: header.clone(),
            detections: vec![detection],
        },
        static_object: "workbench".into(),
        static_object_bbox: bbox,
        tool_task: "assembly".into(),
        ..Default::default()
    };
    let marker = visualization_msgs::Marker {
        header,
        ns: "tools".into(),
        id: 3,
        type_: visualization_msgs::Marker::CUBE,
        scale: geometry_msgs::Vector3 {
            x: 1.0,
            y: 2.0,
            z: 3.0,
        },
        color: std_msgs::ColorRGBA {
            r: 1.0,
            g: 0.5,
            b: 0.25,
            a: 1.0,
        },
        points: vec![geometry_msgs::Point {
            x: 1.0,
            y: 2.0,
            z: 3.0,
        }],
        text: "screwdriver".into(),
        ..Default::default()
    };
    // The pose as tf carries it (`semcell ros --pose-from tf`): two links in one message.
    let link = |parent: &str, child: &str, x: f64| geometry_msgs::TransformStamped {
        header: std_msgs::Header {
            stamp: builtin_interfaces::Time {
                sec: 1_305_031_453,
                nanosec: 559_684_000,
            },
            frame_id: parent.into(),
        },
        child_frame_id: child.into(),
        transform: geometry_msgs::Transform {
            translation: geometry_msgs::Vector3 { x, y: -0.2, z: 0.1 },
            rotation: geometry_msgs::Quaternion {
                x: 0.0,
                y: 0.0,
                z: 0.258_819_045_102_520_76,
                w: 0.965_925_826_289_068_3,
            },
        },
    };
    let tf = tf2_msgs::TFMessage {
        transforms: vec![
            link("map", "odom", 0.5),
            link("odom", "camera_color_optical_frame", -1.25),
        ],
    };
    let ours: Vec<(&str, Vec<u8>, Value)> = vec![
        (
            tf2_msgs::TFMessage::TYPE_NAME,
            tf.to_cdr(),
            serde_json::to_value(&tf).unwrap(),
        ),
        (
            sensor_msgs::PointCloud2::TYPE_NAME,
            cloud.to_cdr(),
            serde_json::to_value(&cloud).unwrap(),
        ),
        (
            semcell::FindToolResponse::TYPE_NAME,
            found.to_cdr(),
            serde_json::to_value(&found).unwrap(),
        ),
        (
            visualization_msgs::Marker::TYPE_NAME,
            marker.to_cdr(),
            serde_json::to_value(&marker).unwrap(),
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    let (inp, out) = (dir.path().join("in.json"), dir.path().join("out.json"));
    let items: Vec<Value> = ours
        .iter()
        .map(|(t, b, _)| serde_json::json!({"type": t, "cdr": hex(b)}))
        .collect();
    std::fs::write(&inp, serde_json::to_string(&items).unwrap()).unwrap();
    common::reference_script(&["check", inp.to_str().unwrap(), out.to_str().unwrap()]);
    let results: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(results.len(), ours.len());
    for ((name, _, value), result) in ours.iter().zip(&results) {
        assert_eq!(
            result["equal"],
            Value::Bool(true),
            "{name}: rosbags re-serialised our bytes differently"
        );
        assert_eq!(
            &result["value"], value,
            "{name}: rosbags decoded other values"
        );
    }
}

/// Regression guard for the dispatch list: a type name maps to exactly its Rust type.
#[test]
fn encode_named_round_trips_a_known_payload() {
    let entry = serde_json::json!({"cdr": "00010000030000006869 00".replace(' ', "")});
    assert_eq!(
        encode_named("std_msgs/msg/String", &entry),
        Some(unhex("0001000003000000686900"))
    );
    assert_eq!(encode_named("no_msgs/msg/Nothing", &entry), None);
}
