//! `--bag FILE.mcap` on the frame-reading commands (issue 13, item 4): a rosbag2 MCAP
//! that PyPI `mcap-ros2-support` wrote from the TUM folder (`reference/rosbags_bag.py
//! write-tum`, zstd chunks, colour as PNG `CompressedImage`, poses on /tf) gives the
//! folder's own outputs: the same cloud points (PLY body byte for byte) and the same
//! OctoMap `.bt` over every frame. Bad bag arguments exit 2 with one line. (Reading a
//! bag a batch at a time, in any order: the unit tests of `frame_args`.)

mod common;

use std::path::Path;
use std::process::Command;

use common::{assert_bad_input, semcell_cmd};
use semcell_core::glam::DVec3;
use semcell_core::{Image, Intrinsics, Pose, RgbdFrame};
use semcell_io::rosbag::{BagOptions, BagWriter};
use semcell_testkit::{require, require_python, run_ok, workspace_root};

const TUM: &str = "data/rgbd/tum_fr1_desk";

/// The topics `rosbags_bag.py write-tum` records, and TUM's depth units.
const TOPICS: [&str; 10] = [
    "--color-topic",
    "/camera/color/image_raw",
    "--depth-topic",
    "/camera/depth/image_raw",
    "--camera-info-topic",
    "/camera/color/camera_info",
    "--pose-from",
    "tf:map",
    "--depth-scale",
    "5000",
];

/// A PLY's body: what follows `end_header\n` (the header names the input).
fn ply_body(path: &Path) -> Vec<u8> {
    let bytes = std::fs::read(path).unwrap();
    let at = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .expect("a PLY header");
    bytes[at + 11..].to_vec()
}

#[test]
fn a_bag_from_mcap_ros2_gives_the_folders_cloud_and_map() {
    let test = "a_bag_from_mcap_ros2_gives_the_folders_cloud_and_map";
    let Some(tum) = require(TUM, test) else {
        return;
    };
    if require_python("rosbags, mcap_ros2, cv2", test).is_none() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let bag = tmp.path().join("tum.mcap");
    run_ok(
        Command::new("python3")
            .arg(workspace_root().join("reference/rosbags_bag.py"))
            .arg("write-tum")
            .arg(&tum)
            .arg(&bag)
            .args(["--writer", "mcap-ros2-zstd"]),
    );
    let out = |name: &str| tmp.path().join(name);
    for frame in ["0", "3", "8"] {
        run_ok(
            semcell_cmd()
                .args(["cloud", "--bag"])
                .arg(&bag)
                .args(TOPICS)
                .args(["--frame", frame, "--world", "-o"])
                .arg(out("bag.ply")),
        );
        run_ok(
            semcell_cmd()
                .args(["cloud", "--dataset"])
                .arg(&tum)
                .args(["--frame", frame, "--world", "-o"])
                .arg(out("folder.ply")),
        );
        let (a, b) = (ply_body(&out("bag.ply")), ply_body(&out("folder.ply")));
        assert!(a.len() > 1_000_000, "frame {frame}: {} bytes", a.len());
        assert!(
            a == b,
            "frame {frame}: the bag's cloud differs from the folder's"
        );
    }
    for (input, file) in [("--bag", &bag), ("--dataset", &tum)] {
        let mut cmd = semcell_cmd();
        cmd.args(["map", input]).arg(file);
        if input == "--bag" {
            cmd.args(TOPICS);
        }
        run_ok(
            cmd.args(["--resolution", "0.02", "-o"])
                .arg(out(&format!("{input}.bt"))),
        );
    }
    let (a, b) = (
        std::fs::read(out("--bag.bt")).unwrap(),
        std::fs::read(out("--dataset.bt")).unwrap(),
    );
    assert!(
        a.len() > 10_000 && a == b,
        "the bag's map differs from the folder's"
    );
}

/// `n` tiny posed frames.
fn frames(n: usize) -> Vec<RgbdFrame> {
    let k = Intrinsics::new(50.0, 50.0, 3.5, 2.5, 8, 6);
    (0..n)
        .map(|i| {
            let color = Image::filled(8, 6, [i as u8, 255 - i as u8, 7]);
            let depth = Image::filled(8, 6, 1000 + i as u16);
            let mut f = RgbdFrame::new(color, depth, 1000.0, k, format!("{i}")).unwrap();
            f.world_from_camera =
                Some(Pose::from_translation(DVec3::new(0.1 * i as f64, 0.0, 0.0)));
            f.timestamp = Some(100.0 + i as f64 * 0.1);
            f
        })
        .collect()
}

#[test]
fn bad_bag_arguments_are_one_line_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let not_a_bag = tmp.path().join("not.mcap");
    std::fs::write(&not_a_bag, b"this is not an MCAP file").unwrap();
    let run = |args: &[&str]| semcell_cmd().args(args).output().unwrap();
    let p = not_a_bag.to_str().unwrap();
    assert_bad_input(&run(&["cloud", "--bag", p, "-o", "x.ply"]), &["not.mcap"]);
    let bag = tmp.path().join("seq.mcap");
    let mut w = BagWriter::create(&bag).unwrap();
    for f in frames(3) {
        w.write_frame(&f, &BagOptions::default().topics).unwrap();
    }
    w.finish().unwrap();
    let b = bag.to_str().unwrap();
    let out = tmp.path().join("x.ply");
    let o = out.to_str().unwrap();
    assert_bad_input(
        &run(&["cloud", "--bag", b, "--pose-from", "gps", "-o", o]),
        &["--pose-from", "gps"],
    );
    assert_bad_input(
        &run(&["cloud", "--bag", b, "--frame", "3", "-o", o]),
        &["frame 3", "3 frames"],
    );
    assert_bad_input(
        &run(&["cloud", "--bag", b, "--color-topic", "/nothing", "-o", o]),
        &["seq.mcap", "/nothing"],
    );
    assert!(!out.exists(), "nothing written on bad input");
}
