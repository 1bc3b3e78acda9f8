//! What a live map publishes (`semcell live --record`), in the map (world) frame:
//!
//! - **Map cloud** (`PointCloud2`, the layout of [`super`]): one point per occupied
//!   leaf at its centre, `rgb` its winning class's display colour
//!   ([`semcell_core::ClassTable::color`], grey when unlabelled), `label` that class's
//!   id in the map's class table (names on [`label_info`]), `instance` the id of the live
//!   instance whose core cells hold the leaf (0 = none);
//! - **Instances** (`vision_msgs/Detection3DArray`): every live instance (tentative,
//!   confirmed, moved; absent ones are left out), `id` the instance's stable id, its
//!   class with the share of its observations that gave that class as the score, the
//!   centroid as the hypothesis pose, and its yaw-only oriented box as `bbox`;
//! - **Markers** (`MarkerArray`): the same boxes in their class colour, text
//!   `class #id state`;
//! - **Octomap**: the map's occupancy ([`super::octomap_of`]).

use semcell_core::{ClassTable, LABEL_NONE};
use semcell_live::{Instance, LiveMap};
use semcell_msgs::types::octomap_msgs::Octomap;
use semcell_msgs::types::sensor_msgs::PointCloud2;
use semcell_msgs::types::std_msgs::Header;
use semcell_msgs::types::vision_msgs::{Detection3DArray, LabelInfo, VisionClass};
use semcell_msgs::types::visualization_msgs::MarkerArray;

use super::build::{cloud_message, detections_3d_of, markers_of, BoxObject, CloudPoint};

/// Unlabelled leaves' colour.
const GREY: [u8; 3] = [128, 128, 128];

/// The occupied leaves of `map` as a semantic cloud (see the module docs).
pub fn map_cloud(map: &LiveMap, header: Header) -> PointCloud2 {
    let points: Vec<CloudPoint> = map
        .occupied_leaves()
        .iter()
        .map(|l| CloudPoint {
            position: l.center_m,
            rgb: if l.label == LABEL_NONE {
                GREY
            } else {
                ClassTable::color(l.label)
            },
            label: l.label as u32,
            instance: l.instance,
        })
        .collect();
    cloud_message(&points, header)
}

/// The share of `i`'s observations that gave its class.
fn class_share(i: &Instance) -> f64 {
    let total: u32 = i.class_histogram.values().sum();
    let of_class = i.class_histogram.get(&i.class).copied().unwrap_or(0);
    if total == 0 {
        0.0
    } else {
        of_class as f64 / total as f64
    }
}

/// The live instances as boxes, by id.
fn boxes(map: &LiveMap) -> Vec<BoxObject> {
    let mut live: Vec<&Instance> = map
        .instances()
        .iter()
        .filter(|i| i.state.is_live())
        .collect();
    live.sort_by_key(|i| i.id);
    live.iter()
        .enumerate()
        .map(|(slot, i)| {
            let b = &i.oriented_box;
            let colour = map
                .classes()
                .id(&i.class)
                .map_or(GREY, ClassTable::color)
                .map(|c| c as f32 / 255.0);
            BoxObject {
                id: i.id.to_string(),
                slot,
                class: i.class.clone(),
                score: class_share(i),
                centroid: i.centroid_world,
                centre: b.center_world,
                size: b.half_extent * 2.0,
                yaw: b.yaw,
                text: format!("{} #{} {:?}", i.class, i.id, i.state).to_lowercase(),
                color: colour,
            }
        })
        .collect()
}

/// The live instances as 3D detections (see the module docs).
pub fn instances_3d(map: &LiveMap, header: Header) -> Detection3DArray {
    detections_3d_of(&boxes(map), header)
}

/// The live instances as RViz markers.
pub fn markers(map: &LiveMap, header: Header) -> MarkerArray {
    markers_of(&boxes(map), header)
}

/// The map's class names, for the latched `LabelInfo`.
pub fn label_info(map: &LiveMap, header: Header) -> LabelInfo {
    let class_map = map
        .classes()
        .iter()
        .map(|(id, name)| VisionClass {
            class_id: id,
            class_name: name.to_string(),
        })
        .collect();
    LabelInfo {
        header,
        class_map,
        threshold: 0.0,
    }
}

/// The map's occupancy as an `Octomap` message.
pub fn octomap(map: &LiveMap, header: Header) -> Result<Octomap, String> {
    super::octomap_of(map.tree(), header)
}
