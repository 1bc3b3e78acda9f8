//! `cloud_from_rgbd` on synthetic frames with exact answers.

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::{Image, Intrinsics, Pose, RgbdFrame};
use semcell_map::cloud::{cloud_from_rgbd, CloudConfig, CloudError};

const W: u32 = 8;
const H: u32 = 6;

/// A frame whose colour encodes the pixel, with depth `raw(u, v)` at 1000 units/m.
fn frame(k: Intrinsics, raw: impl Fn(u32, u32) -> u16) -> RgbdFrame {
    let color = Image::from_fn(W, H, |u, v| [u as u8, v as u8, 7]);
    let depth = Image::from_fn(W, H, raw);
    RgbdFrame::new(color, depth, 1000.0, k, "synthetic").unwrap()
}

fn k() -> Intrinsics {
    Intrinsics::new(500.0, 400.0, 3.5, 2.5, W, H)
}

#[test]
fn plane_back_projects_exactly_in_pixel_order() {
    let f = frame(k(), |_, _| 2000);
    let c = cloud_from_rgbd(&f, None, &CloudConfig::default()).unwrap();
    assert_eq!(c.len(), (W * H) as usize);
    let mut n = 0;
    for v in 0..H {
        for u in 0..W {
            // Exact (tolerance 0): the same double operations as the pinhole model,
            // x = (u - cx) * z / fx, at z = 2000 / 1000 = 2 exactly.
            let expected = DVec3::new(
                (u as f64 - 3.5) * 2.0 / 500.0,
                (v as f64 - 2.5) * 2.0 / 400.0,
                2.0,
            );
            assert_eq!(c.positions[n], expected, "pixel ({u}, {v})");
            assert_eq!(c.colors[n], [u as u8, v as u8, 7]);
            n += 1;
        }
    }
    assert!(c.labels.is_empty());
}

#[test]
fn truncation_compares_the_float_depth_like_open3d() {
    // Raw 3000 is exactly 3.0 m: `d >= trunc` drops it. Raw 100 at 1000/m is the float
    // 0.1f32 = 0.100000001..., which is >= the double 0.1, so Open3D drops it too.
    let raws = [0u16, u16::MAX, 2999, 3000, 100, 99];
    let f = frame(k(), |u, v| {
        if v == 0 && (u as usize) < raws.len() {
            raws[u as usize]
        } else {
            0
        }
    });
    let c = cloud_from_rgbd(&f, None, &CloudConfig::default()).unwrap();
    assert_eq!(
        c.len(),
        3,
        "0, 65535 and 3000 (at the 3 m truncation) are dropped"
    );
    let z: Vec<f64> = c.positions.iter().map(|p| p.z).collect();
    assert_eq!(
        z,
        vec![
            (2999f32 / 1000f32) as f64,
            (100f32 / 1000f32) as f64,
            (99f32 / 1000f32) as f64
        ]
    );
    let near = CloudConfig {
        max_depth_m: 0.1,
        ..CloudConfig::default()
    };
    let c = cloud_from_rgbd(&f, None, &near).unwrap();
    assert_eq!(
        c.len(),
        1,
        "only raw 99 is nearer than 0.1 m once converted to float"
    );
    assert_eq!(c.colors[0], [5, 0, 7]);
}

#[test]
fn stride_labels_and_negative_fy() {
    let k = Intrinsics::new(500.0, -480.0, 3.5, 2.5, W, H);
    let f = frame(k, |_, _| 1000);
    let labels = Image::from_fn(W, H, |u, v| (u + 10 * v) as u16);
    let config = CloudConfig {
        stride: 3,
        ..CloudConfig::default()
    };
    let c = cloud_from_rgbd(&f, Some(&labels), &config).unwrap();
    // Columns 0, 3, 6 and rows 0, 3.
    assert_eq!(c.len(), 6);
    assert_eq!(c.labels, vec![0, 3, 6, 30, 33, 36]);
    assert_eq!(c.colors[4], [3, 3, 7]);
    // Negative fy: a row above the principal point has y > 0.
    assert!(c.positions[0].y > 0.0 && c.positions[3].y < 0.0);
    assert_eq!(c.positions[0].y, (0.0 - 2.5) * 1.0 / -480.0);

    let wrong = Image::filled(W - 1, H, 0u16);
    let err = cloud_from_rgbd(&f, Some(&wrong), &config).unwrap_err();
    assert!(
        matches!(err, CloudError::LabelSize { label_width: 7, .. }),
        "{err}"
    );
    let zero = CloudConfig {
        stride: 0,
        ..CloudConfig::default()
    };
    assert!(cloud_from_rgbd(&f, None, &zero)
        .unwrap_err()
        .to_string()
        .contains("pixel stride"));
    let bad = CloudConfig {
        max_depth_m: f64::NAN,
        ..CloudConfig::default()
    };
    assert!(cloud_from_rgbd(&f, None, &bad).is_err());
}

#[test]
fn world_frame_uses_the_pose() {
    let camera = frame(k(), |u, v| 500 + 100 * (u as u16) + v as u16);
    let pose = Pose::from_quat_translation(
        DQuat::from_rotation_y(0.4) * DQuat::from_rotation_x(-0.3),
        DVec3::new(1.0, -2.0, 0.5),
    );
    let in_camera = cloud_from_rgbd(&camera, None, &CloudConfig::default()).unwrap();
    let world = CloudConfig {
        to_world: true,
        ..CloudConfig::default()
    };
    let err = cloud_from_rgbd(&camera, None, &world).unwrap_err();
    assert!(matches!(err, CloudError::MissingPose { .. }), "{err}");
    let posed = camera.clone().with_pose(pose);
    let in_world = cloud_from_rgbd(&posed, None, &world).unwrap();
    assert_eq!(in_world.len(), in_camera.len());
    for (w, c) in in_world.positions.iter().zip(&in_camera.positions) {
        // Exact: the same transform applied to the same camera-frame point.
        assert_eq!(*w, pose * *c);
    }
}
