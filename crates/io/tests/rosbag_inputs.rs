//! The message variants the bag reader accepts (and refuses), on bags built here with
//! exact expected frames.

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::{Image, Intrinsics};
use semcell_io::rosbag::{
    camera_info_from, image_from_color, BagFrames, BagOptions, BagTopics, BagWriter, PoseSource,
};
use semcell_msgs::types::builtin_interfaces::Time;
use semcell_msgs::types::geometry_msgs::{Point, Pose, PoseStamped, Quaternion};
use semcell_msgs::types::sensor_msgs::{CompressedImage, Image as ImageMsg};
use semcell_msgs::types::std_msgs::Header;

const W: u32 = 4;
const H: u32 = 3;

fn header(t_s: f64) -> Header {
    Header {
        stamp: Time::from_secs_f64(t_s),
        frame_id: "cam".into(),
    }
}

fn ns(t_s: f64) -> u64 {
    Time::from_secs_f64(t_s).as_nanos() as u64
}

fn topics(pose: PoseSource) -> BagTopics {
    BagTopics {
        color: "/c".into(),
        depth: "/d".into(),
        camera_info: "/i".into(),
        pose,
    }
}

fn color() -> semcell_core::RgbImage {
    Image::from_fn(W, H, |x, y| [x as u8 * 10, y as u8 * 20, 7])
}

/// A bag with colour at 1.0 s, camera info, the given depth message at 1.005 s and
/// whatever `extra` writes.
fn bag(
    depth: impl FnOnce(&mut BagWriter),
    extra: impl FnOnce(&mut BagWriter),
) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("b.mcap");
    let mut w = BagWriter::create(&path).unwrap();
    w.write("/c", ns(1.0), &image_from_color(&color(), header(1.0)))
        .unwrap();
    w.write(
        "/i",
        ns(1.0),
        &camera_info_from(&Intrinsics::new(50.0, 50.0, 1.5, 1.0, W, H), header(1.0)),
    )
    .unwrap();
    depth(&mut w);
    extra(&mut w);
    w.finish().unwrap();
    (dir, path)
}

fn depth_msg(
    encoding: &str,
    big: bool,
    bytes_per: usize,
    value: impl Fn(u32) -> Vec<u8>,
) -> ImageMsg {
    ImageMsg {
        header: header(1.005),
        height: H,
        width: W,
        encoding: encoding.into(),
        is_bigendian: u8::from(big),
        step: W * bytes_per as u32,
        data: (0..W * H).flat_map(value).collect(),
    }
}

#[test]
fn float_and_big_endian_depth_and_posestamped_poses() {
    // 32FC1 metres: i * 0.25 m, with NaN and a negative value as "no measurement".
    let metres = |i: u32| match i {
        0 => f32::NAN,
        1 => -1.0,
        _ => i as f32 * 0.25,
    };
    let pose = PoseStamped {
        header: Header {
            stamp: Time::from_secs_f64(0.99),
            frame_id: "map".into(),
        },
        pose: Pose {
            position: Point {
                x: 1.0,
                y: 2.0,
                z: 3.0,
            },
            orientation: Quaternion::IDENTITY,
        },
    };
    let mut later = pose.clone();
    later.header.stamp = Time::from_secs_f64(1.01);
    later.pose.position.x = 2.0;
    let (_d, path) = bag(
        |w| {
            w.write(
                "/d",
                ns(1.005),
                &depth_msg("32FC1", false, 4, |i| metres(i).to_le_bytes().to_vec()),
            )
            .unwrap()
        },
        |w| {
            w.write("/p", ns(0.99), &pose).unwrap();
            w.write("/p", ns(1.01), &later).unwrap();
        },
    );
    let options = BagOptions {
        topics: topics(PoseSource::PoseStamped { topic: "/p".into() }),
        ..Default::default()
    };
    let frames = BagFrames::open(&path, &options).unwrap().frames().unwrap();
    assert_eq!(frames.len(), 1);
    let f = &frames[0];
    assert!(f.color == color());
    let raw: Vec<u16> = f.depth.pixels().to_vec();
    let want: Vec<u16> = (0..W * H)
        .map(|i| if i < 2 { 0 } else { i as u16 * 250 })
        .collect();
    assert_eq!(raw, want, "32FC1 metres to mm");
    // Halfway between x = 1 and x = 2 (stamps 0.99 and 1.01 around 1.0).
    let p = f.world_from_camera.unwrap();
    assert!(
        (p.translation - DVec3::new(1.5, 2.0, 3.0)).length() < 1e-6,
        "{:?}",
        p.translation
    );
    assert!(p
        .rotation
        .abs_diff_eq(semcell_core::glam::DMat3::from_quat(DQuat::IDENTITY), 1e-12));

    // Big-endian 16UC1, no pose source.
    let (_d, path) = bag(
        |w| {
            w.write(
                "/d",
                ns(1.005),
                &depth_msg("16UC1", true, 2, |i| {
                    (i as u16 + 300).to_be_bytes().to_vec()
                }),
            )
            .unwrap()
        },
        |_| {},
    );
    let options = BagOptions {
        topics: topics(PoseSource::None),
        ..Default::default()
    };
    let f = &BagFrames::open(&path, &options).unwrap().frames().unwrap()[0];
    assert_eq!(f.depth.pixels()[5], 305);
    assert!(f.world_from_camera.is_none());
}

#[test]
fn compressed_png_colour_and_depth() {
    let dir = tempfile::tempdir().unwrap();
    let (cpng, dpng) = (dir.path().join("c.png"), dir.path().join("d.png"));
    semcell_io::write_color_png(&cpng, &color()).unwrap();
    let depth = Image::from_fn(W, H, |x, y| (1000 + x + 10 * y) as u16);
    semcell_io::write_depth_png(&dpng, &depth).unwrap();
    let compressed = |t, format: &str, file: &std::path::Path| CompressedImage {
        header: header(t),
        format: format.into(),
        data: std::fs::read(file).unwrap(),
    };
    let path = dir.path().join("b.mcap");
    let mut w = BagWriter::create(&path).unwrap();
    w.write("/c", ns(1.0), &compressed(1.0, "png", &cpng))
        .unwrap();
    w.write(
        "/i",
        ns(1.0),
        &camera_info_from(&Intrinsics::new(50.0, 50.0, 1.5, 1.0, W, H), header(1.0)),
    )
    .unwrap();
    w.write(
        "/d",
        ns(1.01),
        &compressed(1.01, "16UC1; png compressed", &dpng),
    )
    .unwrap();
    w.finish().unwrap();
    let options = BagOptions {
        topics: topics(PoseSource::None),
        ..Default::default()
    };
    let f = &BagFrames::open(&path, &options).unwrap().frames().unwrap()[0];
    assert!(f.color == color() && f.depth == depth);
}

#[test]
fn problems_are_one_line_errors_naming_topic_and_message() {
    // Depth bigger than CameraInfo says.
    let (_d, path) = bag(
        |w| {
            let mut m = depth_msg("16UC1", false, 2, |_| 1u16.to_le_bytes().to_vec());
            m.width = W - 1;
            m.step = (W - 1) * 2;
            m.data.truncate(((W - 1) * H * 2) as usize);
            w.write("/d", ns(1.005), &m).unwrap();
        },
        |_| {},
    );
    let options = BagOptions {
        topics: topics(PoseSource::None),
        ..Default::default()
    };
    let err = BagFrames::open(&path, &options)
        .unwrap()
        .frames()
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("b.mcap") && err.contains("frame at 1.000000000") && !err.contains('\n'),
        "{err}"
    );

    // A wrong encoding and a short data field.
    let (_d, path) = bag(
        |w| {
            w.write(
                "/d",
                ns(1.005),
                &depth_msg("8UC3", false, 2, |_| vec![0, 0]),
            )
            .unwrap()
        },
        |_| {},
    );
    let err = BagFrames::open(&path, &options)
        .unwrap()
        .frames()
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("/d message 1") && err.contains("\"8UC3\""),
        "{err}"
    );
    let (_d, path) = bag(
        |w| {
            w.write("/d", ns(1.005), &depth_msg("16UC1", false, 2, |_| vec![0]))
                .unwrap()
        },
        |_| {},
    );
    let err = BagFrames::open(&path, &options)
        .unwrap()
        .frames()
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("12 data bytes, expected step 8 x height 3"),
        "{err}"
    );

    // Depth too far from colour to pair, and colour without a pose.
    let far = |w: &mut BagWriter| {
        let mut m = depth_msg("16UC1", false, 2, |_| vec![1, 0]);
        m.header = header(1.05);
        w.write("/d", ns(1.05), &m).unwrap();
    };
    let (_d, path) = bag(far, |_| {});
    let err = BagFrames::open(&path, &options).unwrap_err().to_string();
    assert!(
        err.contains("no frames: 1 colour and 1 depth messages"),
        "{err}"
    );
    let (_d, path) = bag(
        |w| {
            w.write(
                "/d",
                ns(1.005),
                &depth_msg("16UC1", false, 2, |_| vec![1, 0]),
            )
            .unwrap()
        },
        |_| {},
    );
    let tf = PoseSource::Tf {
        world_frame: "map".into(),
        camera_frame: None,
        tf_topic: "/tf".into(),
        tf_static_topic: "/tf_static".into(),
    };
    let err = BagFrames::open(
        &path,
        &BagOptions {
            topics: topics(tf),
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("1 pairs closer than 0.02 s had no pose"),
        "{err}"
    );
}

#[test]
fn lz4_chunks_are_refused_by_name() {
    let test = "lz4_chunks_are_refused_by_name";
    if semcell_testkit::require_python("mcap_ros2, lz4", test).is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("z.mcap");
    let code = format!(
        "from mcap.writer import CompressionType\nfrom mcap_ros2.writer import Writer\nw = Writer(open({:?}, 'wb'), compression=CompressionType.LZ4)\ns = w.register_msgdef('std_msgs/msg/String', 'string data')\nw.write_message('/c', s, {{'data': 'x' * 1000}}, log_time=1)\nw.finish()\n",
        path.to_str().unwrap()
    );
    semcell_testkit::run_ok(std::process::Command::new("python3").args(["-c", &code]));
    let options = BagOptions {
        topics: topics(PoseSource::None),
        ..Default::default()
    };
    let err = BagFrames::open(&path, &options).unwrap_err().to_string();
    assert!(
        err.contains("z.mcap") && err.contains("compressed with lz4"),
        "{err}"
    );
}
