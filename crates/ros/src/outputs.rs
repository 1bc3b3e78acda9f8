//! What the node publishes of an online result, as ROS 2 messages.
//!
//! - **Semantic cloud** (`sensor_msgs/PointCloud2`): one unorganised row (`height` 1),
//!   little endian, 24-byte points `x y z` FLOAT32 at 0/4/8, `rgb` FLOAT32 at 12 holding
//!   PCL's packed `0x00RRGGBB` bits (what RViz's RGB8 colour transformer reads), `label`
//!   UINT32 at 16 (the class id in the result's label table, 0 = none, names on the
//!   latched `LabelInfo`), `instance` UINT32 at 20 (1 + the index of the found object whose
//!   box holds the pixel and whose class it has, 0 = none). Datatype codes are
//!   `sensor_msgs/msg/PointField.msg`'s (UINT32 6, FLOAT32 7). Points are the result's
//!   merged labels back-projected by `semcell_map::cloud::cloud_from_rgbd` (the online
//!   stage's own projection and depth cut), in the map frame when the frame is posed, else
//!   in the camera frame.
//! - **Detections**: `vision_msgs/Detection3DArray` in the map frame (camera frame
//!   unposed): per found object its class and score, the centroid as the hypothesis pose
//!   and the trimmed box as `bbox` (axis-aligned: identity orientation);
//!   `Detection2DArray` in the colour image, box centre and size in pixels.
//! - **Markers** (`visualization_msgs/MarkerArray`): a `DELETEALL`, then per found
//!   object a translucent `CUBE` at its box and a `TEXT_VIEW_FACING` label above it.
//! - **Octomap** (`octomap_msgs/Octomap`): the online octree, `binary` true, id `OcTree`,
//!   data the `.bt` node stream without its text header (as octomap_msgs'
//!   `binaryMapToMsg` fills it with `writeBinaryData`).

use std::path::Path;

use semcell_core::glam::DVec3;
use semcell_core::{Image, LabelImage, RgbdFrame};
use semcell_map::cloud::{cloud_from_rgbd, CloudConfig};
use semcell_map::octomap::{encode_bt, header::parse_header, header::BT_MAGIC};
use semcell_map::octree::{Octree, Payload};
use semcell_msgs::types::geometry_msgs::{Point, Pose, PoseWithCovariance, Quaternion, Vector3};
use semcell_msgs::types::octomap_msgs::Octomap;
use semcell_msgs::types::sensor_msgs::{PointCloud2, PointField};
use semcell_msgs::types::std_msgs::{ColorRGBA, Header};
use semcell_msgs::types::vision_msgs::{
    BoundingBox2D, BoundingBox3D, Detection2D, Detection2DArray, Detection3D, Detection3DArray,
    LabelInfo, ObjectHypothesis, ObjectHypothesisWithPose, Point2D, Pose2D, VisionClass,
};
use semcell_msgs::types::visualization_msgs::{Marker, MarkerArray};
use semcell_recon::answer::FoundObject;
use semcell_recon::config::OnlineConfig;
use semcell_recon::scene::OnlineOutput;

/// `PointField` datatype UINT32.
pub const UINT32: u8 = 6;
/// `PointField` datatype FLOAT32.
pub const FLOAT32: u8 = 7;
/// Bytes per cloud point.
pub const POINT_STEP: u32 = 24;

/// The found objects of a result, best answer's instances first, in answer order.
pub fn found(out: &OnlineOutput) -> Vec<&FoundObject> {
    out.record
        .answers
        .iter()
        .flat_map(|a| a.instances.iter())
        .collect()
}

/// Instance ids per pixel: 1 + the index in [`found`] of the object whose box holds the
/// pixel and whose class the merged label image gives it (later objects win overlaps).
pub fn instance_image(out: &OnlineOutput) -> LabelImage {
    let (w, h) = out.labels.size();
    let mut inst: LabelImage = Image::filled(w, h, 0);
    for (i, o) in found(out).iter().enumerate() {
        let Some(class) = out.classes.id(&o.label) else {
            continue;
        };
        let x0 = o.bbox.x0.floor().max(0.0) as u32;
        let y0 = o.bbox.y0.floor().max(0.0) as u32;
        let x1 = (o.bbox.x1.ceil().max(0.0) as u32).min(w);
        let y1 = (o.bbox.y1.ceil().max(0.0) as u32).min(h);
        for y in y0..y1 {
            for x in x0..x1 {
                if out.labels.get(x, y) == class {
                    inst.set(x, y, (i + 1).min(u16::MAX as usize) as u16);
                }
            }
        }
    }
    inst
}

/// The semantic cloud of `out` (see the module docs); `header.frame_id` should be the
/// map frame when `frame` is posed, the camera's otherwise.
pub fn point_cloud(
    frame: &RgbdFrame,
    out: &OnlineOutput,
    config: &OnlineConfig,
    header: Header,
) -> Result<PointCloud2, String> {
    let cloud_config = CloudConfig {
        max_depth_m: config.geometry.max_depth_m,
        stride: config.map.stride,
        to_world: frame.world_from_camera.is_some(),
    };
    let labelled =
        cloud_from_rgbd(frame, Some(&out.labels), &cloud_config).map_err(|e| e.to_string())?;
    let instances = cloud_from_rgbd(frame, Some(&instance_image(out)), &cloud_config)
        .map_err(|e| e.to_string())?;
    let n = labelled.len();
    let mut data = Vec::with_capacity(n * POINT_STEP as usize);
    for i in 0..n {
        let p = labelled.positions[i];
        for v in [p.x, p.y, p.z] {
            data.extend_from_slice(&(v as f32).to_le_bytes());
        }
        let [r, g, b] = labelled.colors[i];
        let rgb = (r as u32) << 16 | (g as u32) << 8 | b as u32;
        data.extend_from_slice(&rgb.to_le_bytes());
        data.extend_from_slice(&(labelled.labels[i] as u32).to_le_bytes());
        data.extend_from_slice(&(instances.labels[i] as u32).to_le_bytes());
    }
    let field = |name: &str, offset, datatype| PointField {
        name: name.into(),
        offset,
        datatype,
        count: 1,
    };
    Ok(PointCloud2 {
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
    })
}

/// Centre and size of an object's box, and its centroid, in the frame the header names
/// (world when posed); `None` without depth.
fn geometry(o: &FoundObject, posed: bool) -> Option<(DVec3, DVec3, DVec3)> {
    let g = o.geometry?;
    let (centroid, aabb) = if posed {
        (g.centroid_world_m?, g.aabb_world_m?)
    } else {
        (g.centroid_m, g.aabb_m)
    };
    Some(((aabb.min + aabb.max) / 2.0, aabb.max - aabb.min, centroid))
}

fn pose_at(p: DVec3) -> Pose {
    Pose {
        position: Point {
            x: p.x,
            y: p.y,
            z: p.z,
        },
        orientation: Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        },
    }
}

/// The 3D detections (objects without depth are left out).
pub fn detections_3d(out: &OnlineOutput, posed: bool, header: Header) -> Detection3DArray {
    let detections = found(out)
        .iter()
        .enumerate()
        .filter_map(|(i, o)| {
            let (centre, size, centroid) = geometry(o, posed)?;
            Some(Detection3D {
                header: header.clone(),
                results: vec![ObjectHypothesisWithPose {
                    hypothesis: ObjectHypothesis {
                        class_id: o.label.clone(),
                        score: o.score as f64,
                    },
                    pose: PoseWithCovariance {
                        pose: pose_at(centroid),
                        covariance: [0.0; 36],
                    },
                }],
                bbox: BoundingBox3D {
                    center: pose_at(centre),
                    size: Vector3 {
                        x: size.x,
                        y: size.y,
                        z: size.z,
                    },
                },
                id: (i + 1).to_string(),
            })
        })
        .collect();
    Detection3DArray { header, detections }
}

/// The 2D detections, in the colour image.
pub fn detections_2d(out: &OnlineOutput, header: Header) -> Detection2DArray {
    let detections = found(out)
        .iter()
        .enumerate()
        .map(|(i, o)| Detection2D {
            header: header.clone(),
            results: vec![ObjectHypothesisWithPose {
                hypothesis: ObjectHypothesis {
                    class_id: o.label.clone(),
                    score: o.score as f64,
                },
                pose: PoseWithCovariance::default(),
            }],
            bbox: BoundingBox2D {
                center: Pose2D {
                    position: Point2D {
                        x: (o.bbox.x0 as f64 + o.bbox.x1 as f64) / 2.0,
                        y: (o.bbox.y0 as f64 + o.bbox.y1 as f64) / 2.0,
                    },
                    theta: 0.0,
                },
                size_x: (o.bbox.x1 - o.bbox.x0) as f64,
                size_y: (o.bbox.y1 - o.bbox.y0) as f64,
            },
            id: (i + 1).to_string(),
        })
        .collect();
    Detection2DArray { header, detections }
}

/// RViz markers for the found objects.
pub fn markers(out: &OnlineOutput, posed: bool, header: Header) -> MarkerArray {
    let mut markers = vec![Marker {
        header: header.clone(),
        ns: "semcell".into(),
        action: Marker::DELETEALL,
        ..Default::default()
    }];
    for (i, o) in found(out).iter().enumerate() {
        let Some((centre, size, _)) = geometry(o, posed) else {
            continue;
        };
        let color = ColorRGBA {
            r: 0.1,
            g: 0.8,
            b: 0.2,
            a: 0.5,
        };
        markers.push(Marker {
            header: header.clone(),
            ns: "semcell".into(),
            id: 2 * i as i32 + 1,
            type_: Marker::CUBE,
            action: Marker::ADD,
            pose: pose_at(centre),
            scale: Vector3 {
                x: size.x.max(0.01),
                y: size.y.max(0.01),
                z: size.z.max(0.01),
            },
            color: color.clone(),
            ..Default::default()
        });
        markers.push(Marker {
            header: header.clone(),
            ns: "semcell".into(),
            id: 2 * i as i32 + 2,
            type_: Marker::TEXT_VIEW_FACING,
            action: Marker::ADD,
            pose: pose_at(centre + DVec3::new(0.0, 0.0, size.z / 2.0 + 0.05)),
            scale: Vector3 {
                x: 0.0,
                y: 0.0,
                z: 0.05,
            },
            color: ColorRGBA { a: 1.0, ..color },
            text: format!("{} {:.2}", o.label, o.score),
            ..Default::default()
        });
    }
    MarkerArray { markers }
}

/// The label names of a result's cloud, for the latched `LabelInfo`.
pub fn label_info(out: &OnlineOutput, header: Header) -> LabelInfo {
    let class_map = (1..=out.classes.len() as u16)
        .filter_map(|id| {
            Some(VisionClass {
                class_id: id,
                class_name: out.classes.name(id)?.to_string(),
            })
        })
        .collect();
    LabelInfo {
        header,
        class_map,
        threshold: 0.0,
    }
}

/// The online octree as an `Octomap` message (camera frame).
pub fn octomap(out: &OnlineOutput, header: Header) -> Result<Octomap, String> {
    octomap_of(&out.octree, header)
}

/// Any octree as an `Octomap` message: its `.bt` node stream (see the module docs).
pub fn octomap_of<P: Payload>(tree: &Octree<P>, header: Header) -> Result<Octomap, String> {
    let bt = encode_bt(tree);
    let (h, at) = parse_header(&bt, BT_MAGIC, Path::new("octomap")).map_err(|e| e.to_string())?;
    Ok(Octomap {
        header,
        binary: true,
        id: h.id,
        resolution: h.resolution_m,
        data: bt[at..].iter().map(|&b| b as i8).collect(),
    })
}
