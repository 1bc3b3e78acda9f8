//! `semcell ros --transport dds` against a real ROS 2 node on the default middleware:
//! `reference/ros_dds_peer.py`, PyPI `ros-rclpy[fastrtps]` (Kilted rclpy, rmw_fastrtps_cpp,
//! Fast DDS 3) with `sensor_msgs`, `geometry_msgs`, `std_msgs` and `visualization_msgs`,
//! publishes Image/CameraInfo/PoseStamped of a posed sequence (the TUM sample frame) and
//! checks the PointCloud2 and MarkerArray semcell publishes for each frame.
//!
//! Confinement, shown by the test itself: both processes run in a network namespace of
//! their own with only `lo` up (the test re-runs itself under `unshare -n`; it skips
//! where that is not allowed), under `strace -f -e trace=network`, and every destination
//! they sent to or connected to must be in 127.0.0.0/8 and not multicast
//! ([`confinement`]). Fast DDS is held to loopback by
//! `reference/fastdds_loopback.xml` (UDPv4 on 127.0.0.1 only, unicast discovery to the
//! initial peer 127.0.0.1, no multicast locators, shared memory off) together with
//! `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST` (the profile alone still let rmw_fastrtps
//! announce to 239.255.0.1, seen with strace inside `unshare -n`); RustDDS by
//! semcell's default `--dds-interface 127.0.0.1` (`semcell_ros::node::dds`). Both use
//! a domain of their own (`ROS_DOMAIN_ID` from the test's process id) so that other DDS
//! tests on the machine do not join.

#![cfg(feature = "dds")] // `--transport dds` needs the feature (on by default)

mod common;

#[path = "ros_dds_cli/confinement.rs"]
mod confinement;

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::{read_json, semcell};

const TEST: &str = "ros_dds_cli::rclpy_on_fast_dds_streams_to_semcell_over_dds";

/// Kills the child when the test ends, however it ends.
struct Guard(Child);

impl Drop for Guard {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The first child process of `pid` (the program strace started), if any.
fn child_of(pid: u32) -> Option<u32> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/task/{pid}/children")).ok()?;
    text.split_whitespace().next()?.parse().ok()
}

/// `strace -f -qq -e trace=network -o TRACE PROGRAM`.
fn traced(trace: &std::path::Path, program: &std::ffi::OsStr) -> Command {
    let mut c = Command::new("strace");
    c.args(["-f", "-qq", "-e", "trace=network", "-o"])
        .arg(trace)
        .arg(program);
    c
}

/// The environment a DDS process of the test gets: the domain, ROS 2's discovery range
/// `LOCALHOST` (with the XML profile alone, rmw_fastrtps_cpp 9.3 on Fast DDS 3.2 still
/// sent SPDP to 239.255.0.1: measured inside `unshare -n`), and none of the variables
/// that would widen discovery (static peers, Fast DDS's easy mode and builtin transports).
fn dds_env(c: &mut Command, domain: u32) {
    for v in [
        "ROS_STATIC_PEERS",
        "ROS_LOCALHOST_ONLY",
        "ROS2_EASY_MODE",
        "FASTDDS_BUILTIN_TRANSPORTS",
        "FASTRTPS_DEFAULT_PROFILES_FILE",
        "CYCLONEDDS_URI",
    ] {
        c.env_remove(v);
    }
    c.env("ROS_DOMAIN_ID", domain.to_string())
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST");
}

#[test]
fn confinement_check_flags_multicast_and_off_machine_destinations() {
    // The first line was recorded (its payload cut) from rclpy on rmw_fastrtps_cpp with
    // reference/fastdds_loopback.xml alone, inside `unshare -n`: SPDP to Fast DDS's
    // multicast group on domain 150's port. The others are as strace prints them.
    let bad = "\
32503 sendmsg(9, {msg_name={sa_family=AF_INET, sin_port=htons(44900), sin_addr=inet_addr(\"239.255.0.1\")}, msg_namelen=16, msg_iov=[{iov_base=\"RTPS\\2\\2\\1\\17\"..., iov_len=56}], msg_iovlen=1, msg_controllen=0, msg_flags=0}, MSG_NOSIGNAL) = 544
1235  connect(7, {sa_family=AF_INET, sin_port=htons(443), sin_addr=inet_addr(\"10.1.2.3\")}, 16) = -1 EINPROGRESS
1236  sendmsg(9, {msg_name={sa_family=AF_INET6, sin6_port=htons(7400), sin6_flowinfo=htonl(0), inet_pton(AF_INET6, \"ff02::1\", &sin6_addr), sin6_scope_id=0}, msg_namelen=28}, 0) = 40
";
    let good = "\
1237  sendmsg(5, {msg_name={sa_family=AF_INET, sin_port=htons(7412), sin_addr=inet_addr(\"127.0.0.1\")}, msg_namelen=16, msg_iov=[{iov_base=\"RTPS\"..., iov_len=52}], msg_iovlen=1}, 0) = 52
1238  connect(3, {sa_family=AF_UNIX, sun_path=\"/var/run/nscd/socket\"}, 110) = -1 ENOENT
1239  sendto(4, {{nlmsg_len=20, nlmsg_type=RTM_GETLINK}}, 20, 0, {sa_family=AF_NETLINK, nl_pid=0, nl_groups=00000000}, 12) = 20
1240  connect(6, {sa_family=AF_INET6, sin6_port=htons(80), inet_pton(AF_INET6, \"::1\", &sin6_addr)}, 28) = 0
";
    let v = confinement::violations(bad);
    let addrs: Vec<String> = v.iter().map(|d| d.addr.to_string()).collect();
    assert_eq!(addrs, ["239.255.0.1", "10.1.2.3", "ff02::1"], "{v:#?}");
    assert!(confinement::violations(good).is_empty());
    assert_eq!(confinement::destinations(good).len(), 2);
}

/// Set in the test's own re-run inside the network namespace.
const IN_NETNS: &str = "SEMCELL_DDS_TEST_IN_NETNS";

#[test]
fn rclpy_on_fast_dds_streams_to_semcell_over_dds() {
    let modules = "rclpy, sensor_msgs.msg, geometry_msgs.msg, std_msgs.msg, visualization_msgs.msg, PIL, numpy";
    if semcell_testkit::require_python(modules, TEST).is_none()
        || semcell_testkit::require_tool("strace", &["-V"], "strace", TEST).is_none()
    {
        return;
    }
    if std::env::var_os(IN_NETNS).is_none() {
        // Both processes run in a network namespace of their own with only `lo` up: on a
        // host with a LAN interface, rmw_fastrtps with ROS_AUTOMATIC_DISCOVERY_RANGE=
        // LOCALHOST advertises that interface's address, which RustDDS then sends to
        // (the check below caught it: the host's own eth0 address), and with the XML
        // profile alone Fast DDS announces to 239.255.0.1. Never run unconfined: skip.
        // As root `unshare -n`; otherwise a user namespace too (`-r`, unprivileged
        // where the kernel allows it, as Debian's does).
        let flag = match ["-n", "-rn"].into_iter().find(|f| {
            Command::new("unshare")
                .args([f, "true"])
                .status()
                .is_ok_and(|s| s.success())
        }) {
            Some(f) => f,
            None => {
                // The issue: a DDS test that cannot be confined is left out, and said so
                // (even under SEMCELL_REQUIRE_REFERENCES: it must never run unconfined).
                eprintln!(
                    "{TEST}: left out: neither `unshare -n` nor `unshare -rn` can make a \
                     network namespace here, and Fast DDS cannot be kept on loopback without one"
                );
                return;
            }
        };
        let me = std::env::current_exe().unwrap();
        let o = Command::new("unshare")
            .arg(flag)
            .args(["sh", "-c", "ip link set lo up && exec \"$0\" \"$@\""])
            .arg(&me)
            .args([
                "--exact",
                "rclpy_on_fast_dds_streams_to_semcell_over_dds",
                "--nocapture",
            ])
            .env(IN_NETNS, "1")
            .output()
            .unwrap();
        eprintln!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(
            o.status.success(),
            "the test inside `unshare -n` failed ({})",
            o.status
        );
        return;
    }
    let root = semcell_testkit::workspace_root();
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // The cell surveyed from the sample frame, the keyboard on a surface.
    let sample = root.join("data/sample");
    let o = semcell(
        &[
            "offline",
            "--cell",
            "cell",
            "--dataset",
            sample.to_str().unwrap(),
        ],
        d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = semcell(
        &[
            "ontology", "set", "keyboard", "--on", "surface", "--task", "typing", "--cell", "cell",
        ],
        d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let frames: u32 = std::env::var("SEMCELL_ROS_LATENCY_FRAMES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10);
    let domain = 100 + std::process::id() % 100;
    let (node_trace, peer_trace) = (d.join("semcell.strace"), d.join("peer.strace"));

    let log = d.join("semcell.log");
    let mut node = traced(&node_trace, env!("CARGO_BIN_EXE_semcell").as_ref());
    node.current_dir(d)
        .args(["-v", "ros", "--transport", "dds", "--cell", "cell"])
        .args(["--depth-scale", "5000", "--exit-after-secs", "150"])
        .args(["--cloud-every-frame", "--summary", "summary.json"])
        // tract: ONNX Runtime 1.32 (the `auto` backend when PyPI onnxruntime is installed)
        // resolves a host name during inference (getaddrinfo -> a DNS query to the
        // resolver, off this machine), which this test's check catches.
        .args(["--backend", "tract"])
        .args(["-r", "/camera/camera/color/image_raw:=/rgb"])
        .args([
            "-r",
            "/camera/camera/aligned_depth_to_color/image_raw:=/depth",
        ])
        .args(["-r", "/camera/camera/color/camera_info:=/rgb/camera_info"])
        .args(["-r", "/camera/pose:=/pose"])
        .env("NO_COLOR", "1")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap());
    dds_env(&mut node, domain);
    let node = Guard(node.spawn().expect("strace semcell ros"));
    let started = Instant::now();

    let (result, cloud) = (d.join("peer.json"), d.join("cloud.bin"));
    let mut peer = traced(&peer_trace, "python3".as_ref());
    peer.arg(root.join("reference/ros_dds_peer.py"))
        .arg("--sample")
        .arg(&sample)
        .args(["--frames", &frames.to_string(), "--timeout", "60"])
        .arg("--out")
        .arg(&result)
        .arg("--cloud-out")
        .arg(&cloud)
        .env(
            "FASTDDS_DEFAULT_PROFILES_FILE",
            root.join("reference/fastdds_loopback.xml"),
        )
        .env("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit());
    dds_env(&mut peer, domain);
    let mut peer = Guard(peer.spawn().expect("strace python3"));
    for line in BufReader::new(peer.0.stdout.take().unwrap()).lines() {
        eprintln!("{}", line.unwrap());
    }
    let peer_ok = peer.0.wait().unwrap().success();

    // A clean stop, as Ctrl-C gives (strace -o blocks fatal signals itself, so the
    // signal goes to semcell, its child).
    let mut node = node;
    if let Some(pid) = child_of(node.0.id()) {
        let _ = Command::new("kill")
            .args(["-INT", &pid.to_string()])
            .status();
    }
    let waited = Instant::now();
    let mut node_exit = None;
    while waited.elapsed() < Duration::from_secs(30) {
        if let Some(s) = node.0.try_wait().unwrap() {
            node_exit = Some(s);
            break;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    drop(node);
    let log = std::fs::read_to_string(&log).unwrap_or_default();
    eprintln!(
        "--- semcell ros --transport dds log ({:.1} s) ---\n{log}",
        started.elapsed().as_secs_f64()
    );

    // Confinement first: nothing else matters if it failed.
    for (who, trace) in [("semcell", &node_trace), ("the rclpy peer", &peer_trace)] {
        let text = std::fs::read_to_string(trace).unwrap_or_default();
        let sent = confinement::destinations(&text);
        let bad = confinement::violations(&text);
        eprintln!(
            "{who}: {} send/connect calls with an IP destination, {} off loopback or multicast",
            sent.len(),
            bad.len()
        );
        assert!(
            bad.is_empty(),
            "{who} sent outside 127.0.0.0/8 or to a multicast group: {:#?}",
            &bad[..bad.len().min(5)]
        );
        assert!(!sent.is_empty(), "{who}: no traced send at all ({trace:?})");
    }
    assert!(
        log.contains("semcell: dds: domain=") && log.contains("[127.0.0.1]"),
        "{log}"
    );

    let report = read_json(&result);
    let failed: Vec<_> = report["checks"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|c| c["ok"] != true)
        .collect();
    assert!(peer_ok && failed.is_empty(), "peer failed: {failed:#?}");
    assert!(
        report["checks"].as_array().is_some_and(|c| c.len() >= 10),
        "{report}"
    );
    assert!(
        node_exit.is_some_and(|s| s.success()),
        "semcell did not stop cleanly on SIGINT: {node_exit:?}"
    );
    let summary = read_json(&d.join("summary.json"));
    let e = &summary["every_frame"];
    let n = e["reconstructed"].as_u64().unwrap_or(0);
    let lat = &e["latency"];
    assert!(n >= 1 && n <= frames as u64, "{summary}");
    let (median, p90) = (
        lat["median_ms"].as_f64().unwrap_or(0.0),
        lat["p90_ms"].as_f64().unwrap_or(0.0),
    );
    assert!(0.0 < median && median <= p90, "{summary}");
    eprintln!(
        "per-frame latency over DDS, frame arrival to cloud published (semcell): {n} of \
         {frames} frames, median {median:.1} ms, p90 {p90:.1} ms; skipped while busy {}",
        e["skipped_busy"]
    );
    eprintln!(
        "per-frame latency over DDS, frame sent to cloud received (peer): {} clouds, {:?} ms",
        report["latency"]["clouds"], report["latency"]["ms"]
    );
}
