//! Helpers shared by the octree integration tests: clouds from real frames, files for
//! the OctoMap reference scripts, running those scripts.

#![allow(dead_code)]

use std::path::Path;
use std::process::Command;

use semcell_core::glam::DVec3;
use semcell_core::{PointCloud, RgbdFrame};

/// Back-projects every `stride`-th pixel with depth (Open3D's pinhole formula, depth in
/// f32 metres) into the world frame with the frame's pose; returns the cloud (with
/// colours) and the camera centre.
pub fn world_cloud(frame: &RgbdFrame, stride: u32) -> (PointCloud, DVec3) {
    let k = frame.intrinsics;
    let pose = frame.world_from_camera.unwrap_or_default();
    let mut cloud = PointCloud::with_capacity(0, true, false);
    for v in (0..frame.depth.height()).step_by(stride as usize) {
        for u in (0..frame.depth.width()).step_by(stride as usize) {
            if let Some(z) = frame.depth_m(u, v) {
                let p = k.unproject(u as f64, v as f64, z as f64);
                cloud.positions.push(pose * p);
                cloud.colors.push(frame.color.get(u, v));
            }
        }
    }
    (cloud, pose.translation)
}

/// Writes points as raw little-endian f64 triples (the reference scripts' input).
pub fn write_points(path: &Path, points: &[DVec3]) {
    let mut bytes = Vec::with_capacity(points.len() * 24);
    for p in points {
        for v in p.to_array() {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
    }
    std::fs::write(path, bytes).expect("write points file");
}

/// Runs `python3 reference/<script> args...` from the workspace root; returns stdout.
pub fn run_reference(script: &str, args: &[&str]) -> String {
    let root = semcell_io::shared::workspace_root();
    let out = Command::new("python3")
        .arg(root.join("reference").join(script))
        .args(args)
        .current_dir(&root)
        .output()
        .expect("run python3");
    assert!(
        out.status.success(),
        "{script} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

/// True when pyoctomap is importable (else skips, or panics in CI).
pub fn have_pyoctomap(test: &str) -> bool {
    semcell_io::shared::require_tool(
        "python3",
        &["-c", "import pyoctomap"],
        "python3 with pyoctomap",
        test,
    )
    .is_some()
}

/// A small deterministic generator (SplitMix64), for seeded sampling in tests.
pub struct Rng(pub u64);

impl Rng {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform index in 0..n.
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
}
