//! The map's world frame (Eq. L.0, `LiveConfig::poses_up`): a synthetic sequence whose
//! poses are given in a frame turned by an arbitrary rotation (as 7-Scenes, 3DMatch and
//! apc_shelf give theirs, in the first camera's frame) must give the same instances as
//! the z-up sequence, once the map knows which way is up in that frame.

use semcell_core::glam::{DQuat, DVec3, EulerRot};
use semcell_core::Pose;
use semcell_live::{LiveConfig, LiveMap};
use semcell_recon::{OraclePerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};

const RES: f64 = 0.02;

fn sequence() -> Sequence {
    let mut config = SequenceConfig::with_seed(2);
    config.visit_frames = 6;
    config.laps = 3;
    config.occlusion_frames = 12;
    Sequence::generate(&config).unwrap()
}

/// The sequence's frames posed in the frame `poses_from_synth` (the synthetic world
/// turned and shifted), fused with the oracle's objects into a map told `poses_up`.
fn run(seq: &Sequence, poses_from_synth: Pose, poses_up: [f64; 3]) -> LiveMap {
    let oracle = OraclePerceiver::from_cell(&seq.cell);
    let labels = oracle.labels();
    let config = LiveConfig {
        poses_up,
        ..LiveConfig::default()
    };
    let mut map = LiveMap::new(config).unwrap();
    for sf in &seq.cell.frames {
        let objects = oracle.perceive(&sf.frame, &labels, None).unwrap().objects;
        let mut frame = sf.frame.clone();
        frame.world_from_camera = Some(poses_from_synth * sf.world_from_camera());
        map.process(&frame, &objects).unwrap();
    }
    map
}

/// Per steady tool: the live instances of its class within 0.15 m of its truth taken
/// into the map's world frame, and the distance to the nearest (infinite without one).
fn against_truth(seq: &Sequence, map: &LiveMap, poses_from_synth: Pose) -> Vec<(usize, f64)> {
    let map_from_synth = map.world_from_poses() * poses_from_synth;
    let last = &seq.truth[seq.truth.len() - 1];
    seq.steady_tools()
        .into_iter()
        .map(|id| {
            let t = last.get(id).unwrap();
            let at = map_from_synth * t.centroid_world;
            let near: Vec<f64> = map
                .instances()
                .iter()
                .filter(|i| i.state.is_live() && i.class == t.class)
                .map(|i| (i.centroid_world - at).length())
                .filter(|&d| d <= 0.15)
                .collect();
            (
                near.len(),
                near.iter().copied().fold(f64::INFINITY, f64::min),
            )
        })
        .collect()
}

/// Turned poses with their up given: every steady tool one live instance, its
/// centroid within 1 leaf of the truth, as with the z-up poses; and the map's world
/// frame is z-up (the synthetic world up to a turn about z). The same turned poses
/// with up left at z (the map before Eq. L.0, which took the poses' z for up) break
/// it: the centroids assume a support below them along the poses' z.
#[test]
fn turned_poses_with_their_up_give_the_z_up_instances() {
    let seq = sequence();
    let straight = against_truth(
        &seq,
        &run(&seq, Pose::IDENTITY, [0.0, 0.0, 1.0]),
        Pose::IDENTITY,
    );
    let turn = Pose::from_quat_translation(
        DQuat::from_euler(EulerRot::XYZ, 1.9, -0.6, 2.4),
        DVec3::new(0.4, -1.3, 0.7),
    );
    let up = turn.rotation * DVec3::Z;
    let map = run(&seq, turn, up.to_array());
    let map_from_synth = map.world_from_poses() * turn;
    assert!(
        (map_from_synth.rotation * DVec3::Z - DVec3::Z).length() < 1e-12,
        "the map's z is not the synthetic world's up"
    );
    let turned = against_truth(&seq, &map, turn);
    println!("z-up poses: {straight:?}\nturned poses, up given: {turned:?}");
    for (name, figures) in [("z-up", &straight), ("turned", &turned)] {
        for (k, &(n, err)) in figures.iter().enumerate() {
            assert_eq!(
                n, 1,
                "{name} poses: steady tool {k} has {n} live instances near it"
            );
            assert!(
                err <= RES,
                "{name} poses: steady tool {k} is {err:.4} m off"
            );
        }
    }
    let blind = against_truth(&seq, &run(&seq, turn, [0.0, 0.0, 1.0]), turn);
    println!("turned poses, up left at z: {blind:?}");
    assert!(
        blind.iter().any(|&(n, err)| n != 1 || err > RES),
        "up left at z passes too: the sequence does not test up"
    );
}

/// Eq. L.0 itself: up goes to +z, z-up poses are kept as they are (bit for bit: the
/// frame is not even copied), and up = -z is turned half round.
#[test]
fn world_from_poses_takes_up_to_z() {
    let map = |up: [f64; 3]| {
        LiveMap::new(LiveConfig {
            poses_up: up,
            ..LiveConfig::default()
        })
        .unwrap()
    };
    assert!(map([0.0, 0.0, 1.0]).world_from_poses().is_identity());
    assert!(map([0.0, 0.0, 3.0]).world_from_poses().is_identity());
    for up in [
        [0.25, -0.831, -0.497],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
        [1.0, 1e-9, 0.0],
    ] {
        let t = map(up).world_from_poses();
        let u = DVec3::from_array(up).normalize();
        assert!((t.rotation * u - DVec3::Z).length() < 1e-12, "{up:?}");
        assert!((t.rotation.determinant() - 1.0).abs() < 1e-12, "{up:?}");
        assert_eq!(t.translation, DVec3::ZERO);
    }
    let seq = sequence();
    let f = &seq.cell.frames[0].frame;
    assert!(matches!(
        map([0.0, 0.0, 1.0]).in_world(f),
        std::borrow::Cow::Borrowed(_)
    ));
    let turned = map([0.0, -1.0, 0.0]).in_world(f).into_owned();
    assert_eq!(turned.depth, f.depth);
    assert_ne!(turned.world_from_camera, f.world_from_camera);
    for bad in [[0.0, 0.0, 0.0], [f64::NAN, 0.0, 1.0]] {
        let e = LiveMap::new(LiveConfig {
            poses_up: bad,
            ..LiveConfig::default()
        })
        .unwrap_err()
        .to_string();
        assert!(e.contains("poses_up"), "{e}");
    }
}
