//! The up axis of posed sequences (`semcell_recon::gravity`): the synthetic cell, whose
//! world is z-up by construction, and the real posed sequences of ../shared rotated by
//! seeded random rotations, whose up the estimate must follow.

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::rng::SplitMix64;
use semcell_core::{Pose, RgbdFrame};
use semcell_recon::gravity::{estimate_up, GravityConfig, UpSource};
use semcell_synth::{SynthCell, SynthConfig};
use semcell_testkit::require;

fn angle_deg(a: DVec3, b: DVec3) -> f64 {
    a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
}

/// A rotation drawn uniformly (a normalised 4D Gaussian quaternion, Box-Muller).
fn random_rotation(rng: &mut SplitMix64) -> DQuat {
    let mut g = || {
        let (u1, u2) = (rng.unit().max(1e-12), rng.unit());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    };
    DQuat::from_xyzw(g(), g(), g(), g()).normalize()
}

/// `frames` with the world rotated by `q`: `world' = q * world`.
fn rotated(frames: &[RgbdFrame], q: DQuat) -> Vec<RgbdFrame> {
    let r = Pose::from_quat_translation(q, DVec3::ZERO);
    frames
        .iter()
        .map(|f| {
            let mut f = f.clone();
            f.world_from_camera = f.world_from_camera.map(|p| r * p);
            f
        })
        .collect()
}

#[test]
fn the_synthetic_cell_is_z_up_in_any_rotation() {
    let cell = SynthCell::generate(&SynthConfig {
        frames: 6,
        ..SynthConfig::with_seed(3)
    })
    .unwrap();
    let frames: Vec<RgbdFrame> = cell.frames.iter().map(|f| f.frame.clone()).collect();
    let config = GravityConfig::default();
    let est = estimate_up(&frames, &config).unwrap();
    eprintln!(
        "synthetic seed 3: up {:.4?} from {} ({} planes, support {:.2}, spread {:.2} deg); \
         cameras' axis {:.1} deg off",
        est.up,
        est.source,
        est.planes,
        est.support,
        est.spread_deg,
        angle_deg(est.cameras_up, DVec3::Z)
    );
    assert_eq!(est.source, UpSource::Planes);
    assert!(angle_deg(est.up, DVec3::Z) < 0.5, "{est:?}");
    // The cameras alone are pitched down at the tables: the planes are what is right.
    assert!(angle_deg(est.cameras_up, DVec3::Z) > 5.0, "{est:?}");
    let mut rng = SplitMix64::new(17);
    for _ in 0..3 {
        let q = random_rotation(&mut rng);
        let turned = estimate_up(&rotated(&frames, q), &config).unwrap();
        assert!(angle_deg(turned.up, q * DVec3::Z) < 0.5, "{turned:?}");
    }
}

/// Posed sequences of ../shared: the estimate, and that it turns with the world. TUM's
/// world is its motion-capture frame, z-up to within a few degrees (the desk's normal
/// is measured 4.0 deg from it, the cameras' mean axis 44 deg), so there the estimate
/// is checked against z within 5 deg; apc_shelf's and 3DMatch's worlds are their first
/// camera's, so their truth is unknown and the estimate is reported.
#[test]
fn real_sequences_follow_random_rotations() {
    let test = "real_sequences_follow_random_rotations";
    let config = GravityConfig::default();
    let mut rng = SplitMix64::new(2026);
    for (name, truth) in [
        ("tum_fr1_desk", Some(DVec3::Z)),
        ("apc_shelf", None),
        ("nvblox_3dmatch_replica", None),
    ] {
        let Some(dir) = require(format!("data/rgbd/{name}"), test) else {
            return;
        };
        let ds = semcell_io::Dataset::open(&dir).unwrap();
        let frames: Vec<RgbdFrame> = (0..ds.len()).map(|i| ds.frame(i).unwrap()).collect();
        let est = estimate_up(&frames, &config).unwrap();
        eprintln!(
            "{name} ({} frames): up {:.4?} from {} ({} planes, support {:.2}, spread {:.2} \
             deg); cameras' axis {:.1} deg from it{}",
            frames.len(),
            est.up,
            est.source,
            est.planes,
            est.support,
            est.spread_deg,
            angle_deg(est.cameras_up, est.up),
            truth.map_or(String::new(), |t| format!(
                "; {:.2} deg from the dataset's up",
                angle_deg(est.up, t)
            ))
        );
        if let Some(t) = truth {
            assert_eq!(est.source, UpSource::Planes, "{name}");
            assert!(angle_deg(est.up, t) < 5.0, "{name}: {est:?}");
            assert!(angle_deg(est.cameras_up, t) > 20.0, "{name}: {est:?}");
        }
        for _ in 0..3 {
            let q = random_rotation(&mut rng);
            let turned = estimate_up(&rotated(&frames, q), &config).unwrap();
            assert_eq!(turned.source, est.source, "{name}");
            assert!(
                angle_deg(turned.up, q * est.up) < 0.01,
                "{name}: {turned:?} vs {:?}",
                q * est.up
            );
        }
    }
}

#[test]
fn unposed_frames_have_no_estimate() {
    let cell = SynthCell::generate(&SynthConfig {
        frames: 1,
        ..SynthConfig::with_seed(1)
    })
    .unwrap();
    let mut f = cell.frames[0].frame.clone();
    f.world_from_camera = None;
    assert!(estimate_up(&[f], &GravityConfig::default()).is_none());
}
