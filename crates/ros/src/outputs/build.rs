//! Message builders shared by the online result's outputs ([`super`]) and the live
//! map's ([`super::live`]): the semantic cloud's point layout, boxed objects as 3D
//! detections and as RViz markers.

use semcell_core::glam::{DQuat, DVec3};
use semcell_msgs::types::geometry_msgs::{Point, Pose, PoseWithCovariance, Quaternion, Vector3};
use semcell_msgs::types::sensor_msgs::{PointCloud2, PointField};
use semcell_msgs::types::std_msgs::{ColorRGBA, Header};
use semcell_msgs::types::vision_msgs::{
    BoundingBox3D, Detection3D, Detection3DArray, ObjectHypothesis, ObjectHypothesisWithPose,
};
use semcell_msgs::types::visualization_msgs::{Marker, MarkerArray};

/// `PointField` datatype UINT32.
pub const UINT32: u8 = 6;
/// `PointField` datatype FLOAT32.
pub const FLOAT32: u8 = 7;
/// Bytes per cloud point.
pub const POINT_STEP: u32 = 24;

/// One point of a semantic cloud (layout in [`super`]'s module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CloudPoint {
    /// Position in the header's frame, metres.
    pub position: [f32; 3],
    /// Colour.
    pub rgb: [u8; 3],
    /// Class id (0 = none; names on the latched `LabelInfo`).
    pub label: u32,
    /// Instance id (0 = none).
    pub instance: u32,
}

/// The semantic `PointCloud2` of `points`: one unorganised row, 24-byte little-endian
/// points `x y z rgb label instance`.
pub fn cloud_message(points: &[CloudPoint], header: Header) -> PointCloud2 {
    let n = points.len();
    let mut data = Vec::with_capacity(n * POINT_STEP as usize);
    for p in points {
        for v in p.position {
            data.extend_from_slice(&v.to_le_bytes());
        }
        let [r, g, b] = p.rgb;
        let rgb = (r as u32) << 16 | (g as u32) << 8 | b as u32;
        data.extend_from_slice(&rgb.to_le_bytes());
        data.extend_from_slice(&p.label.to_le_bytes());
        data.extend_from_slice(&p.instance.to_le_bytes());
    }
    let field = |name: &str, offset, datatype| PointField {
        name: name.into(),
        offset,
        datatype,
        count: 1,
    };
    PointCloud2 {
        header,
        height: 1,
        width: n as u32,
        fields: vec![
            field("x", 0, FLOAT32),
            field("y", 4, FLOAT32),
            field("z", 8, FLOAT32),
            field("rgb", 12, FLOAT32),
            field("label", 16, UINT32),
            field("instance", 20, UINT32),
        ],
        is_bigendian: false,
        point_step: POINT_STEP,
        row_step: POINT_STEP * n as u32,
        data,
        is_dense: true,
    }
}

/// An object with a box, as published.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxObject {
    /// The detection's `id`.
    pub id: String,
    /// Its markers are `2 slot + 1` (box) and `2 slot + 2` (text).
    pub slot: usize,
    /// Class name (the hypothesis' `class_id`).
    pub class: String,
    /// The hypothesis' score.
    pub score: f64,
    /// Centroid (the hypothesis' pose).
    pub centroid: DVec3,
    /// Box centre.
    pub centre: DVec3,
    /// Box size (full extents along its own axes).
    pub size: DVec3,
    /// Box rotation about the frame's z axis, radians.
    pub yaw: f64,
    /// The marker's text.
    pub text: String,
    /// The box marker's colour, `[r, g, b]` in 0..1.
    pub color: [f32; 3],
}

/// A pose at `p` rotated by `yaw` about z.
pub fn pose_at(p: DVec3, yaw: f64) -> Pose {
    let q = if yaw == 0.0 {
        DQuat::IDENTITY
    } else {
        DQuat::from_rotation_z(yaw)
    };
    Pose {
        position: Point {
            x: p.x,
            y: p.y,
            z: p.z,
        },
        orientation: Quaternion {
            x: q.x,
            y: q.y,
            z: q.z,
            w: q.w,
        },
    }
}

/// `objects` as a `Detection3DArray`: one hypothesis each, its centroid as the pose.
pub fn detections_3d_of(objects: &[BoxObject], header: Header) -> Detection3DArray {
    let detections = objects
        .iter()
        .map(|o| Detection3D {
            header: header.clone(),
            results: vec![ObjectHypothesisWithPose {
                hypothesis: ObjectHypothesis {
                    class_id: o.class.clone(),
                    score: o.score,
                },
                pose: PoseWithCovariance {
                    pose: pose_at(o.centroid, 0.0),
                    covariance: [0.0; 36],
                },
            }],
            bbox: BoundingBox3D {
                center: pose_at(o.centre, o.yaw),
                size: Vector3 {
                    x: o.size.x,
                    y: o.size.y,
                    z: o.size.z,
                },
            },
            id: o.id.clone(),
        })
        .collect();
    Detection3DArray { header, detections }
}

/// RViz markers for `objects`: a `DELETEALL`, then per object a translucent `CUBE` at
/// its box and a `TEXT_VIEW_FACING` label 5 cm above it.
pub fn markers_of(objects: &[BoxObject], header: Header) -> MarkerArray {
    let mut markers = vec![Marker {
        header: header.clone(),
        ns: "semcell".into(),
        action: Marker::DELETEALL,
        ..Default::default()
    }];
    for o in objects {
        let [r, g, b] = o.color;
        let color = ColorRGBA { r, g, b, a: 0.5 };
        markers.push(Marker {
            header: header.clone(),
            ns: "semcell".into(),
            id: 2 * o.slot as i32 + 1,
            type_: Marker::CUBE,
            action: Marker::ADD,
            pose: pose_at(o.centre, o.yaw),
            scale: Vector3 {
                x: o.size.x.max(0.01),
                y: o.size.y.max(0.01),
                z: o.size.z.max(0.01),
            },
            color: color.clone(),
            ..Default::default()
        });
        markers.push(Marker {
            header: header.clone(),
            ns: "semcell".into(),
            id: 2 * o.slot as i32 + 2,
            type_: Marker::TEXT_VIEW_FACING,
            action: Marker::ADD,
            pose: pose_at(o.centre + DVec3::new(0.0, 0.0, o.size.z / 2.0 + 0.05), 0.0),
            scale: Vector3 {
                x: 0.0,
                y: 0.0,
                z: 0.05,
            },
            color: ColorRGBA { a: 1.0, ..color },
            text: o.text.clone(),
            ..Default::default()
        });
    }
    MarkerArray { markers }
}
