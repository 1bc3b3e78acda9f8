//! Pairing by stamp, rejection of bad samples, and bounded queues under a flood.

use super::*;
use semcell_msgs::types::geometry_msgs::{Point, Pose as PoseMsg, Quaternion};
use semcell_msgs::types::std_msgs::Header;
use semcell_msgs::types::tf2_msgs::TFMessage;

fn header(t: f64) -> Header {
    Header {
        stamp: Time {
            sec: t.floor() as i32,
            nanosec: ((t - t.floor()) * 1e9).round() as u32,
        },
        frame_id: "camera_color_optical_frame".into(),
    }
}

fn colour(t: f64, w: u32, h: u32) -> Image {
    Image {
        header: header(t),
        height: h,
        width: w,
        encoding: "bgr8".into(),
        is_bigendian: 0,
        step: w * 3,
        data: (0..w * h).flat_map(|_| [1u8, 2, 3]).collect(),
    }
}

fn depth(t: f64, w: u32, h: u32) -> Image {
    Image {
        header: header(t),
        height: h,
        width: w,
        encoding: "16UC1".into(),
        is_bigendian: 0,
        step: w * 2,
        data: (0..w * h).flat_map(|_| 1500u16.to_le_bytes()).collect(),
    }
}

fn info(w: u32, h: u32) -> CameraInfo {
    CameraInfo {
        header: header(0.0),
        width: w,
        height: h,
        k: [100.0, 0.0, 1.5, 0.0, 100.0, 1.0, 0.0, 0.0, 1.0],
        ..Default::default()
    }
}

fn pose(t: f64, x: f64) -> PoseStamped {
    PoseStamped {
        header: header(t),
        pose: PoseMsg {
            position: Point { x, y: 0.0, z: 1.0 },
            orientation: Quaternion {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                w: 1.0,
            },
        },
    }
}

fn assembler() -> Assembler {
    Assembler::new(PairingConfig::default(), Duration::from_secs(60))
}

#[test]
fn pairs_colour_depth_and_pose_by_stamp() {
    let mut a = assembler();
    a.on_camera_info(&info(4, 3));
    a.on_color(&colour(10.0, 4, 3));
    a.on_depth(&depth(10.015, 4, 3));
    assert!(a.latest().is_none(), "no pose yet");
    a.on_pose(&pose(9.99, 1.0));
    a.on_pose(&pose(10.01, 2.0));
    let (f, _) = a.latest().expect("a frame");
    assert_eq!(f.color.get(0, 0), [3, 2, 1], "bgr8 to rgb");
    assert_eq!(f.depth_m(0, 0), Some(1.5));
    assert_eq!(f.timestamp, Some(10.0));
    let p = f.world_from_camera.expect("posed");
    // Halfway between the two samples (translation interpolated linearly).
    assert!((p.translation.x - 1.5).abs() < 1e-9, "{p:?}");
    assert_eq!(a.frames_made(), 1);
    assert_eq!(a.queued(), (0, 0, 2));
}

#[test]
fn depth_too_far_in_time_does_not_pair() {
    let mut a = assembler();
    a.on_camera_info(&info(4, 3));
    a.on_pose(&pose(10.0, 0.0));
    a.on_color(&colour(10.0, 4, 3));
    a.on_depth(&depth(10.025, 4, 3));
    assert!(
        a.latest().is_none(),
        "0.025 s apart is not closer than 0.02 s"
    );
    a.on_depth(&depth(9.985, 4, 3));
    assert!(a.latest().is_some(), "0.015 s apart pairs");
}

#[test]
fn bad_samples_are_dropped_and_counted() {
    let mut a = assembler();
    a.on_camera_info(&info(8, 6));
    a.on_pose(&pose(1.0, 0.0));
    let mut wrong = colour(1.0, 4, 3);
    wrong.encoding = "yuv422".into();
    a.on_color(&wrong);
    let mut short = depth(1.0, 4, 3);
    short.data.truncate(5);
    a.on_depth(&short);
    // Sizes that do not match the CameraInfo (8x6).
    a.on_color(&colour(1.0, 4, 3));
    a.on_depth(&depth(1.0, 4, 3));
    assert!(a.latest().is_none());
    assert_eq!(
        a.dropped(),
        [("colour image", 1), ("depth image", 1), ("size", 2)]
    );
    assert_eq!(a.queued(), (0, 0, 1), "wrongly sized images are not queued");
}

#[test]
fn a_flood_without_partners_stays_bounded() {
    let mut a = assembler();
    a.on_camera_info(&info(4, 3));
    for i in 0..10_000 {
        a.on_color(&colour(i as f64, 4, 3));
        a.on_pose(&pose(i as f64 + 0.5, 0.0));
    }
    let (c, d, p) = a.queued();
    assert_eq!((c, d), (8, 0));
    assert_eq!(p, 64);
    assert_eq!(a.dropped(), [("no partner", 10_000 - 8)]);
}

fn link(parent: &str, child: &str, t: f64, x: f64, w: f64) -> TFMessage {
    use semcell_msgs::types::geometry_msgs::{Transform, TransformStamped, Vector3};
    let mut h = header(t);
    h.frame_id = parent.into();
    TFMessage {
        transforms: vec![TransformStamped {
            header: h,
            child_frame_id: child.into(),
            transform: Transform {
                translation: Vector3 { x, y: 0.0, z: 0.0 },
                rotation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: 0.0,
                    w,
                },
            },
        }],
    }
}

#[test]
fn poses_from_tf_compose_static_and_dynamic_links() {
    let config = PairingConfig {
        tf: Some(TfFrames {
            map_frame: "map".into(),
            camera_frame: None,
        }),
        ..Default::default()
    };
    let mut a = Assembler::new(config, Duration::from_secs(60));
    a.on_camera_info(&info(4, 3));
    a.on_tf(&link("map", "odom", 0.0, 1.0, 1.0), true);
    a.on_tf(
        &link("odom", "camera_color_optical_frame", 10.0, 0.25, 1.0),
        false,
    );
    // A zero rotation is no transform: dropped and counted, nothing stored.
    a.on_tf(&link("odom", "elsewhere", 10.0, 0.0, 0.0), false);
    a.on_color(&colour(10.0, 4, 3));
    a.on_depth(&depth(10.0, 4, 3));
    let (f, _) = a
        .latest()
        .expect("a frame posed through map -> odom -> camera");
    let p = f.world_from_camera.expect("posed");
    assert!((p.translation.x - 1.25).abs() < 1e-12, "{p:?}");
    assert_eq!(a.dropped(), [("transform", 1)]);
    // A colour image in a frame the tree does not reach makes no frame.
    let mut other = colour(10.5, 4, 3);
    other.header.frame_id = "other_camera".into();
    a.on_color(&other);
    a.on_depth(&depth(10.5, 4, 3));
    assert_eq!(a.frames_made(), 1);
}
