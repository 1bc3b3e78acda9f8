//! `semcell ros` against a ROS 2 node nobody on the team wrote the transport of:
//! `reference/ros_zenoh_peer.py` (PyPI `eclipse-zenoh` + `rosbags`, written from
//! rmw_zenoh's design document) listens on 127.0.0.1 only; semcell connects to it,
//! receives the TUM sample frame as bgr8/16UC1/CameraInfo/PoseStamped, surveys, finds
//! the keyboard, and publishes; the peer checks tokens, attachments and every message. A
//! second run carries the pose as tf does (`map -> odom` latched on /tf_static before
//! semcell joins, `odom -> camera` on /tf) and must give the first run's cloud.
//! All traffic stays on loopback: both configs have multicast scouting off, and the test
//! reads semcell's own sockets from /proc (TCP to 127.0.0.1 only, no UDP socket).

#[path = "ros_cli/checks.rs"]
mod checks;
mod common;
#[path = "ros_cli/harness.rs"]
mod harness;

use std::path::Path;

use checks::{latency_is_reported, recording_is_what_the_peer_received};
use common::{assert_bad_input, semcell, semcell_cmd};
use harness::{interop_run, loopback, Run};

const TEST: &str = "ros_cli::interop_with_an_rmw_zenoh_style_peer";

/// Every peer check passed, and semcell stayed on loopback (its effective config, and its
/// sockets while it ran).
fn assert_peer_and_confinement(run: &Run, what: &str) {
    let failed = run.failed();
    assert!(
        run.peer_ok && failed.is_empty(),
        "{what}: peer failed: {failed:#?}"
    );
    assert!(
        run.report["checks"]
            .as_array()
            .is_some_and(|c| c.len() >= 25),
        "{what}: {}",
        run.report
    );
    let zenoh_line = run
        .log
        .lines()
        .find(|l| l.starts_with("semcell: zenoh:"))
        .unwrap_or_default();
    assert!(
        zenoh_line.contains("mode=\"client\"")
            && zenoh_line.contains("connect=[\"tcp/127.0.0.1:")
            && zenoh_line.contains("multicast_scouting=false"),
        "{what}: {zenoh_line}"
    );
    assert!(
        !run.tcp.is_empty(),
        "{what}: semcell held no TCP socket at the end: {:?}",
        run.inodes
    );
    assert!(
        run.tcp.iter().all(|(l, r)| loopback(l) && loopback(r)),
        "{what}: a socket off loopback: {:?}",
        run.tcp
    );
    assert!(
        run.udp.is_empty(),
        "{what}: semcell opened UDP sockets: {:?}",
        run.udp
    );
}

/// A `PointCloud2` point as semcell packs it: x y z FLOAT32, rgb, label, instance UINT32.
fn points(data: &[u8]) -> Vec<([f32; 3], [u32; 3])> {
    let f = |c: &[u8], i: usize| f32::from_le_bytes(c[i..i + 4].try_into().unwrap());
    let u = |c: &[u8], i: usize| u32::from_le_bytes(c[i..i + 4].try_into().unwrap());
    data.chunks_exact(24)
        .map(|c| ([f(c, 0), f(c, 4), f(c, 8)], [u(c, 12), u(c, 16), u(c, 20)]))
        .collect()
}

#[test]
fn interop_with_an_rmw_zenoh_style_peer() {
    if semcell_testkit::require_python("zenoh, zenoh.ext, rosbags, xxhash, PIL", TEST).is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    // A flood of full-size images at the end (SEMCELL_ROS_FLOOD=10000 for the issue's
    // measurement; 300 by default, about a second of traffic).
    let flood: u32 = std::env::var("SEMCELL_ROS_FLOOD")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300);
    // Posed frames streamed at the end, each reconstructed (--cloud-every-frame) for the
    // per-frame latency (SEMCELL_ROS_LATENCY_FRAMES=N for more; 10 by default).
    let latency_frames: u32 = std::env::var("SEMCELL_ROS_LATENCY_FRAMES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10);
    let run = interop_run(
        &dir.path().join("pose"),
        "pose",
        flood,
        latency_frames,
        &[
            "--record",
            "out.mcap",
            "--summary",
            "summary.json",
            "--cloud-every-frame",
        ],
    );
    assert_peer_and_confinement(&run, "PoseStamped run");
    assert!(
        run.node_exit.is_some_and(|s| s.success()),
        "semcell did not stop cleanly on SIGINT: {:?}",
        run.node_exit
    );
    recording_is_what_the_peer_received(&run);
    latency_is_reported(&run, latency_frames);

    // Memory under the flood: the queues are bounded, so RSS stays within a few frames.
    let (before, after) = run.rss_flood;
    eprintln!("semcell RSS: {before} KiB before the flood of {flood} images, {after} KiB after");
    assert!(before > 0 && after > 0, "RSS not read: {:?}", run.rss_flood);
    assert!(
        after < before + 64 * 1024,
        "RSS grew from {before} to {after} KiB over {flood} images"
    );

    // Bad samples: one rate-limited line per reason, and the node kept serving (above).
    for reason in [
        "malformed colour image",
        "reason=\"colour image\"",
        "reason=\"size\"",
        "reason=\"no partner\"",
    ] {
        assert!(
            run.log.contains(reason),
            "no drop line for {reason}: {}",
            run.log
        );
    }
    let partner_lines = run
        .log
        .lines()
        .filter(|l| l.contains("reason=\"no partner\""))
        .count();
    // The node logs a reason at most once per 5 s (`semcell ros`'s `log_every`): a
    // flood costs lines by its duration, not by its messages.
    assert!(
        partner_lines as f64 <= 3.0 + run.secs / 5.0,
        "the flood logged {partner_lines} lines in {:.1} s",
        run.secs
    );

    // The same sequence with the pose as tf carries it: map -> odom latched on /tf_static
    // before semcell joined, odom -> camera on /tf. The composed pose is the PoseStamped
    // one, so the clouds are equal: labels, instances and colours exactly, coordinates
    // within 1e-5 m (the two poses differ by float64 rounding, then each point is rounded
    // to float32, whose step is 2.4e-7 m at 2-4 m).
    let tf = interop_run(&dir.path().join("tf"), "tf", 0, 0, &[]);
    assert_peer_and_confinement(&tf, "tf run");
    let (a, b) = (points(&run.cloud), points(&tf.cloud));
    assert!(a.len() > 1000, "PoseStamped run: {} points", a.len());
    assert_eq!(a.len(), b.len(), "the tf run's cloud has another size");
    let mut worst = 0f32;
    for (i, (p, q)) in a.iter().zip(&b).enumerate() {
        assert_eq!(p.1, q.1, "point {i}: rgb/label/instance differ");
        for k in 0..3 {
            worst = worst.max((p.0[k] - q.0[k]).abs());
        }
    }
    eprintln!(
        "tf run: {} points equal to the PoseStamped run's, coordinates within {worst:e} m",
        b.len()
    );
    assert!(worst < 1e-5, "the tf run's points are up to {worst} m off");
}

#[test]
fn bad_zenoh_settings_are_one_line_errors() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = semcell_cmd()
        .current_dir(d)
        .args(["ros", "--cell", "cell"])
        .env("ZENOH_CONFIG_OVERRIDE", "no/such/key=1")
        .output()
        .unwrap();
    assert_bad_input(&o, &["ZENOH_CONFIG_OVERRIDE", "no/such/key"]);
    let o = semcell_cmd()
        .current_dir(d)
        .args(["ros", "--cell", "cell"])
        .env("ROS_DOMAIN_ID", "banana")
        .output()
        .unwrap();
    assert_bad_input(&o, &["ROS_DOMAIN_ID", "banana"]);
    let o = semcell(&["ros", "--cell", "cell", "-r", "/nope:=/x"], d);
    assert_bad_input(&o, &["--remap", "/nope"]);
    let o = semcell(
        &["ros", "--cell", "cell", "--record", "no/such/dir/out.mcap"],
        d,
    );
    assert_bad_input(&o, &["--record", "no/such/dir/out.mcap"]);
    let o = semcell(&["ros", "--cell", "cell", "-r", "/tf:=/x"], d);
    assert_bad_input(&o, &["--remap", "/tf"]);
    assert!(
        !Path::new(&d.join("cell")).exists(),
        "nothing written on bad input"
    );
}
