//! The interop run of `ros_cli.rs`: the peer `reference/ros_zenoh_peer.py` started on a
//! free loopback port, `semcell ros` connected to it, and what both reported, with the
//! /proc readings (sockets, RSS) that show confinement and bounded memory.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Instant;

use super::common::{semcell, semcell_cmd};

pub fn free_port() -> u16 {
    let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    l.local_addr().unwrap().port()
}

/// Kills the child when the test ends, however it ends.
pub struct Guard(pub Child);

impl Drop for Guard {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The socket inodes `pid` holds (`/proc/PID/fd` links `socket:[N]`).
pub fn socket_inodes(pid: u32) -> Vec<String> {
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
pub fn sockets_of(pid: u32, table: &str, inodes: &[String]) -> Vec<(String, String)> {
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
pub fn loopback(addr: &str) -> bool {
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
pub fn rss_kib_of(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

/// `text` without ANSI escape sequences (`ESC [ ... letter`), for matching log fields.
pub fn plain(text: &str) -> String {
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

/// What one interop run left.
pub struct Run {
    /// The peer's exit status was success.
    pub peer_ok: bool,
    /// The peer's RESULT.json (`checks`, `received`).
    pub report: serde_json::Value,
    /// semcell's log, without colours.
    pub log: String,
    /// semcell's TCP and UDP sockets `(local, remote)` while the peer was connected, and
    /// every socket inode it held then.
    pub tcp: Vec<(String, String)>,
    /// See `tcp`.
    pub udp: Vec<(String, String)>,
    /// See `tcp`.
    pub inodes: Vec<String>,
    /// semcell's RSS (KiB) at the flood's start and end.
    pub rss_flood: (u64, u64),
    /// The point data of the last `PointCloud2` the peer received.
    pub cloud: Vec<u8>,
    /// The run's directory (the cell, the log, anything semcell wrote).
    pub dir: PathBuf,
    /// semcell's exit status after SIGINT (`None`: it did not stop within 30 s).
    pub node_exit: Option<std::process::ExitStatus>,
    /// How long the node ran, seconds.
    pub secs: f64,
}

impl Run {
    /// The peer's failed checks.
    pub fn failed(&self) -> Vec<&serde_json::Value> {
        self.report["checks"]
            .as_array()
            .into_iter()
            .flatten()
            .filter(|c| c["ok"] != true)
            .collect()
    }
}

/// Runs the peer (`--pose-via pose_via`, `--flood flood`, `--latency-frames latency`)
/// and `semcell ros` in `dir` (created), semcell with the remaps for the peer's topics
/// and `extra` arguments, stopped by SIGINT when the peer is done.
pub fn interop_run(dir: &Path, pose_via: &str, flood: u32, latency: u32, extra: &[&str]) -> Run {
    let root = semcell_testkit::workspace_root();
    std::fs::create_dir_all(dir).unwrap();
    let d = dir;
    let o = semcell(
        &[
            "ontology", "set", "keyboard", "--on", "surface", "--task", "typing", "--cell", "cell",
        ],
        d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let port = free_port();
    let (result, cloud) = (d.join("peer.json"), d.join("cloud.bin"));
    let mut peer = Command::new("python3");
    peer.arg(root.join("reference/ros_zenoh_peer.py"))
        .args(["--port", &port.to_string(), "--timeout", "150"])
        .args(["--flood", &flood.to_string(), "--pose-via", pose_via])
        .args(["--latency-frames", &latency.to_string()])
        .arg("--sample")
        .arg(root.join("data/sample"))
        .arg("--out")
        .arg(&result)
        .arg("--cloud-out")
        .arg(&cloud)
        .arg("--map-dir")
        .arg(d)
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
    let mut remaps = vec![
        "/camera/camera/color/image_raw:=/rgb",
        "/camera/camera/aligned_depth_to_color/image_raw:=/depth",
        "/camera/camera/color/camera_info:=/rgb/camera_info",
    ];
    if pose_via == "pose" {
        remaps.push("/camera/pose:=/pose");
    }
    let node = semcell_cmd()
        .current_dir(d)
        .args(["-v", "ros", "--cell", "cell", "--connect"])
        .arg(format!("tcp/127.0.0.1:{port}"))
        .args(["--depth-scale", "5000", "--exit-after-secs", "170"])
        .args(["--pose-from", pose_via])
        .args(remaps.iter().flat_map(|r| ["-r", r]))
        .args(extra)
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
    }
    let status = peer.0.wait().unwrap();
    // A clean stop, as Ctrl-C gives: the node finishes its recording and summary.
    let mut node = node;
    let _ = Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status();
    let waited = Instant::now();
    let mut node_exit = None;
    while waited.elapsed().as_secs() < 30 {
        if let Some(s) = node.0.try_wait().unwrap() {
            node_exit = Some(s);
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    drop(node);
    let (tcp, udp, inodes) = sockets.unwrap_or_default();
    let log = plain(&std::fs::read_to_string(&log).unwrap_or_default());
    eprintln!(
        "--- semcell ros log ({pose_via} run, {:.1} s) ---\n{log}",
        started.elapsed().as_secs_f64()
    );
    let report = serde_json::from_str(&std::fs::read_to_string(&result).unwrap_or_default())
        .unwrap_or(serde_json::Value::Null);
    Run {
        secs: started.elapsed().as_secs_f64(),
        peer_ok: status.success(),
        report,
        log,
        tcp,
        udp,
        inodes,
        rss_flood,
        cloud: std::fs::read(&cloud).unwrap_or_default(),
        dir: d.to_path_buf(),
        node_exit,
    }
}
