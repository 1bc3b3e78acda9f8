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
use semcell_msgs::types::geometry_msgs::PoseWithCovariance;
use semcell_msgs::types::octomap_msgs::Octomap;
use semcell_msgs::types::sensor_msgs::PointCloud2;
use semcell_msgs::types::std_msgs::Header;
use semcell_msgs::types::vision_msgs::{
    BoundingBox2D, Detection2D, Detection2DArray, Detection3DArray, LabelInfo, ObjectHypothesis,
    ObjectHypothesisWithPose, Point2D, Pose2D, VisionClass,
};
use semcell_msgs::types::visualization_msgs::MarkerArray;
use semcell_recon::answer::FoundObject;
use semcell_recon::config::OnlineConfig;
use semcell_recon::scene::OnlineOutput;

pub mod build;
pub mod live;

use build::{cloud_message, detections_3d_of, markers_of, BoxObject};
pub use build::{CloudPoint, FLOAT32, POINT_STEP, UINT32};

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
    let points: Vec<CloudPoint> = (0..labelled.len())
        .map(|i| {
            let p = labelled.positions[i];
            CloudPoint {
                position: [p.x as f32, p.y as f32, p.z as f32],
                rgb: labelled.colors[i],
                label: labelled.labels[i] as u32,
                instance: instances.labels[i] as u32,
            }
        })
        .collect();
    Ok(cloud_message(&points, header))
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

/// The found objects with depth as boxes: the detection id and marker slot are the
/// object's index in [`found`].
fn boxes(out: &OnlineOutput, posed: bool) -> Vec<BoxObject> {
    found(out)
        .iter()
        .enumerate()
        .filter_map(|(i, o)| {
            let (centre, size, centroid) = geometry(o, posed)?;
            Some(BoxObject {
                id: (i + 1).to_string(),
                slot: i,
                class: o.label.clone(),
                score: o.score as f64,
                centroid,
                centre,
                size,
                yaw: 0.0,
                text: format!("{} {:.2}", o.label, o.score),
                color: [0.1, 0.8, 0.2],
            })
        })
        .collect()
}

/// The 3D detections (objects without depth are left out).
pub fn detections_3d(out: &OnlineOutput, posed: bool, header: Header) -> Detection3DArray {
    detections_3d_of(&boxes(out, posed), header)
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
    markers_of(&boxes(out, posed), header)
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
