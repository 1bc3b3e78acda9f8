//! `semcell ros` against a ROS 2 node nobody on the team wrote the transport of:
//! `reference/ros_zenoh_peer.py` (PyPI `eclipse-zenoh` + `rosbags`, written from
//! rmw_zenoh's design document) listens on 127.0.0.1 only; semcell connects to it,
//! receives the TUM sample frame as bgr8/16UC1/CameraInfo/PoseStamped, surveys, finds
//! the keyboard, and publishes; the peer checks tokens, attachments and every message.
//! All traffic stays on loopback: both configs have multicast scouting off, and the test
//! reads semcell's own sockets from /proc (TCP to 127.0.0.1 only, no UDP socket).

mod common;

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::Instant;

use common::{assert_bad_input, semcell, semcell_cmd};

const TEST: &str = "ros_cli::interop_with_an_rmw_zenoh_style_peer";

fn free_port() -> u16 {
    let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    l.local_addr().unwrap().port()
}

/// Kills the child when the test ends, however it ends.
struct Guard(Child);

impl Drop for Guard {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The socket inodes `pid` holds (`/proc/PID/fd` links `socket:[N]`).
fn socket_inodes(pid: u32) -> Vec<String> {
    let Ok(dir) = std::fs::read_dir(format!("/proc/{pid}/fd")) else {
        return Vec::new();
    };
    dir.filter_map(|e| std::fs::read_link(e.ok()?.path()).ok())
        .filter_map(|l| {
            let s = l.to_string_lossy().into_owned();
            s.strip_prefix("socket:[")?
                .strip_suffix(']')
                .map(String::from)
        })
        .collect()
}

/// Rows of a `/proc/PID/net/{tcp,tcp6,udp,udp6}` table whose inode is one of `inodes`:
/// `(local, remote)` addresses as the kernel prints them (hex).
fn sockets_of(pid: u32, table: &str, inodes: &[String]) -> Vec<(String, String)> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/net/{table}")).unwrap_or_default();
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f.len() > 9 && inodes.iter().any(|i| i == f[9]))
                .then(|| (f[1].to_string(), f[2].to_string()))
        })
        .collect()
}

/// True for 127.0.0.0/8 (IPv4 hex is little endian: the first octet is the last byte)
/// or its IPv4-mapped IPv6 form, or ::1.
fn loopback(addr: &str) -> bool {
    let host = addr.split(':').next().unwrap_or_default();
    match host.len() {
        8 => host.ends_with("7F"),
        32 => {
            host == "00000000000000000000000001000000"
                || (host.starts_with("0000000000000000FFFF0000") && host.ends_with("7F"))
        }
        _ => false,
    }
}

/// `VmRSS` of process `pid`, KiB (0 when unreadable).
fn rss_kib_of(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

/// `text` without ANSI escape sequences (`ESC [ ... letter`), for matching log fields.
fn plain(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars();
    while let Some(c) = chars.next() {
        if c == '\u{1b}' {
            for d in chars.by_ref() {
                if d.is_ascii_alphabetic() {
                    break;
                }
            }
        } else {
            out.push(c);
        }
    }
    out
}

#[test]
fn interop_with_an_rmw_zenoh_style_peer() {
    if semcell_testkit::require_python("zenoh, zenoh.ext, rosbags, xxhash, PIL", TEST).is_none() {
        return;
    }
    let root = semcell_testkit::workspace_root();
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = semcell(
        &[
            "ontology", "set", "keyboard", "--on", "surface", "--task", "typing", "--cell", "cell",
        ],
        d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let port = free_port();
    let result = d.join("peer.json");
    // A flood of full-size images at the end (SEMCELL_ROS_FLOOD=10000 for the issue's
    // measurement; 300 by default, about a second of traffic).
    let flood: u32 = std::env::var("SEMCELL_ROS_FLOOD")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300);
    let mut peer = Command::new("python3");
    peer.arg(root.join("reference/ros_zenoh_peer.py"))
        .args([
            "--port",
            &port.to_string(),
            "--timeout",
            "150",
            "--flood",
            &flood.to_string(),
        ])
        .arg("--sample")
        .arg(root.join("data/sample"))
        .arg("--out")
        .arg(&result)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit());
    let mut peer = Guard(peer.spawn().expect("python3"));
    let mut lines = BufReader::new(peer.0.stdout.take().unwrap()).lines();
    let mut peer_log = Vec::new();
    for line in lines.by_ref() {
        let line = line.unwrap();
        peer_log.push(line.clone());
        if line.starts_with("peer: ready") {
            break;
        }
    }
    let config_line = peer_log
        .iter()
        .find(|l| l.starts_with("peer: zenoh config"))
        .cloned()
        .unwrap_or_default();
    assert!(
        config_line.contains(&format!("listen=[\"tcp/127.0.0.1:{port}\"]"))
            && config_line.contains("multicast=false"),
        "the peer listens on loopback only, multicast off: {peer_log:?}"
    );
    let log = d.join("semcell.log");
    let node = semcell_cmd()
        .current_dir(d)
        .args([
            "-v",
            "ros",
            "--cell",
            "cell",
            "--connect",
            &format!("tcp/127.0.0.1:{port}"),
        ])
        .args(["--depth-scale", "5000", "--exit-after-secs", "170"])
        .args([
            "-r",
            "/camera/camera/color/image_raw:=/rgb",
            "-r",
            "/camera/camera/aligned_depth_to_color/image_raw:=/depth",
        ])
        .args([
            "-r",
            "/camera/camera/color/camera_info:=/rgb/camera_info",
            "-r",
            "/camera/pose:=/pose",
        ])
        .env_remove("ZENOH_SESSION_CONFIG_URI")
        .env_remove("ZENOH_CONFIG_OVERRIDE")
        .env_remove("ROS_DOMAIN_ID")
        .env("NO_COLOR", "1")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .expect("semcell ros");
    let node = Guard(node);
    let started = Instant::now();
    let pid = node.0.id();
    let mut sockets = None;
    let mut rss_flood = (0u64, 0u64);
    for line in lines.by_ref() {
        let line = line.unwrap();
        eprintln!("{line}");
        if line.starts_with("peer: flood start") {
            rss_flood.0 = rss_kib_of(pid);
        }
        if line.starts_with("peer: flood done") {
            rss_flood.1 = rss_kib_of(pid);
        }
        if line.starts_with("peer: find_tool took") {
            // While the peer's session is still open: semcell's sockets at that moment.
            let inodes = socket_inodes(pid);
            let of = |tables: [&str; 2]| -> Vec<(String, String)> {
                tables
                    .iter()
                    .flat_map(|t| sockets_of(pid, t, &inodes))
                    .collect()
            };
            sockets = Some((of(["tcp", "tcp6"]), of(["udp", "udp6"]), inodes.clone()));
        }
        peer_log.push(line);
    }
    let status = peer.0.wait().unwrap();
    drop(node);
    let (tcp, udp, inodes) = sockets.unwrap_or_default();
    let semcell_log = plain(&std::fs::read_to_string(&log).unwrap_or_default());
    eprintln!(
        "--- semcell ros log ({:.1} s) ---\n{semcell_log}",
        started.elapsed().as_secs_f64()
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&result).unwrap_or_default())
            .unwrap_or(serde_json::Value::Null);
    let failed: Vec<_> = report["checks"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|c| c["ok"] != true)
        .collect();
    assert!(
        status.success() && failed.is_empty(),
        "peer failed ({status}): {failed:#?}"
    );
    assert!(
        report["checks"].as_array().is_some_and(|c| c.len() >= 25),
        "{report}"
    );

    // Confinement: semcell's effective config, and its sockets while it ran.
    let zenoh_line = semcell_log
        .lines()
        .find(|l| l.starts_with("semcell: zenoh:"))
        .unwrap_or_default();
    assert!(
        zenoh_line.contains("mode=\"client\"")
            && zenoh_line.contains(&format!("connect=[\"tcp/127.0.0.1:{port}\"]"))
            && zenoh_line.contains("multicast_scouting=false"),
        "{zenoh_line}"
    );
    assert!(
        !tcp.is_empty(),
        "semcell held no TCP socket at the end: {inodes:?}"
    );
    assert!(
        tcp.iter().all(|(l, r)| loopback(l) && loopback(r)),
        "a socket off loopback: {tcp:?}"
    );
    assert!(udp.is_empty(), "semcell opened UDP sockets: {udp:?}");

    // Memory under the flood: the queues are bounded, so RSS stays within a few frames.
    let (before, after) = rss_flood;
    eprintln!("semcell RSS: {before} KiB before the flood of {flood} images, {after} KiB after");
    assert!(before > 0 && after > 0, "RSS not read: {rss_flood:?}");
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
            semcell_log.contains(reason),
            "no drop line for {reason}: {semcell_log}"
        );
    }
    let partner_lines = semcell_log
        .lines()
        .filter(|l| l.contains("reason=\"no partner\""))
        .count();
    assert!(
        partner_lines <= 3,
        "the 200-message flood logged {partner_lines} lines"
    );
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
    assert!(
        !Path::new(&d.join("cell")).exists(),
        "nothing written on bad input"
    );
}
