//! `semcell capture` (issue 11, item 2): every N-th frame of a rosbag2 MCAP saved as a
//! 3DMatch-layout folder gives, read back as a dataset, the bag's own clouds byte for
//! byte (millimetre depth is copied exactly) and its poses; an existing folder that is
//! not an earlier capture is never replaced; bad input exits 2 writing nothing.

mod common;

use common::{assert_bad_input, semcell_cmd};
use semcell_core::glam::DVec3;
use semcell_core::{Image, Intrinsics, Pose, RgbdFrame};
use semcell_io::rosbag::{BagTopics, BagWriter};
use semcell_testkit::run_ok;

fn write_bag(path: &std::path::Path, n: u8) {
    let k = Intrinsics::new(50.0, 50.0, 3.5, 2.5, 8, 6);
    let mut bag = BagWriter::create(path).unwrap();
    for i in 0..n {
        let color = Image::from_fn(8, 6, |x, y| [i, x as u8 * 20, y as u8 * 30]);
        let depth = Image::from_fn(8, 6, |x, y| {
            900 + u16::from(i) * 7 + x as u16 * 3 + y as u16
        });
        let mut f = RgbdFrame::new(color, depth, 1000.0, k, i.to_string()).unwrap();
        let t = DVec3::new(0.1 * f64::from(i), -0.05 * f64::from(i), 1.0);
        f.world_from_camera = Some(Pose::from_translation(t));
        f.timestamp = Some(50.0 + 0.1 * f64::from(i));
        bag.write_frame(&f, &BagTopics::default()).unwrap();
    }
    bag.finish().unwrap();
}

fn ply_body(path: &std::path::Path) -> Vec<u8> {
    let bytes = std::fs::read(path).unwrap();
    let at = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .unwrap();
    bytes[at + 11..].to_vec()
}

#[test]
fn a_capture_of_a_bag_reads_back_as_the_bags_frames() {
    let tmp = tempfile::tempdir().unwrap();
    let bag = tmp.path().join("run.mcap");
    write_bag(&bag, 20);
    let cap = tmp.path().join("cap");
    let o = run_ok(
        semcell_cmd()
            .args(["capture", "--bag"])
            .arg(&bag)
            .args(["--every", "3", "--out"])
            .arg(&cap),
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("captured 7 of 20 frames"));
    let manifest: serde_json::Value =
        serde_json::from_slice(&std::fs::read(cap.join("capture.json")).unwrap()).unwrap();
    let frames = manifest["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 7);
    for (n, f) in frames.iter().enumerate() {
        assert_eq!(f["source_index"], 3 * n, "{f}");
        let t = f["timestamp_s"].as_f64().unwrap();
        assert!((t - (50.0 + 0.3 * n as f64)).abs() < 1e-6, "{f}");
    }
    let (a, b) = (tmp.path().join("a.ply"), tmp.path().join("b.ply"));
    for n in [0usize, 4, 6] {
        run_ok(
            semcell_cmd()
                .args(["cloud", "--dataset"])
                .arg(&cap)
                .args(["--frame", &n.to_string(), "--world", "-o"])
                .arg(&a),
        );
        run_ok(
            semcell_cmd()
                .args(["cloud", "--bag"])
                .arg(&bag)
                .args(["--frame", &(3 * n).to_string(), "--world", "-o"])
                .arg(&b),
        );
        let body = ply_body(&a);
        assert!(body.len() >= 48 * 15, "frame {n}: {} bytes", body.len());
        assert!(
            body == ply_body(&b),
            "capture frame {n} differs from bag frame {}",
            3 * n
        );
    }
}

#[test]
fn capture_refuses_bad_input_and_keeps_other_folders() {
    let tmp = tempfile::tempdir().unwrap();
    let bag = tmp.path().join("run.mcap");
    write_bag(&bag, 3);
    let b = bag.to_str().unwrap();
    let run = |args: &[&str]| semcell_cmd().args(args).output().unwrap();
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    assert_bad_input(
        &run(&["capture", "--bag", b, "--every", "0", "--out", o]),
        &["--every"],
    );
    assert!(!out.exists(), "nothing written");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    assert_bad_input(
        &run(&["capture", "--bag", b, "--out", o]),
        &["out", "not empty"],
    );
    assert_bad_input(
        &run(&["capture", "--bag", b, "--replace", "--out", o]),
        &["not a folder semcell capture wrote"],
    );
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    // An earlier capture is replaced whole.
    let cap = tmp.path().join("cap");
    let c = cap.to_str().unwrap();
    run_ok(semcell_cmd().args(["capture", "--bag", b, "--out", c]));
    run_ok(semcell_cmd().args([
        "capture",
        "--bag",
        b,
        "--every",
        "2",
        "--replace",
        "--out",
        c,
    ]));
    assert!(cap.join("frame-000001.color.png").exists());
    assert!(
        !cap.join("frame-000002.color.png").exists(),
        "the old capture's frames are gone"
    );
}
