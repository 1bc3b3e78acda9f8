//! Binary encodings of a [`Scene3d`] for the API: the semantic cloud as binary PLY and
//! the octree leaves as packed little-endian records, plus the JSON summary (legend).
//!
//! # Coordinate system
//! Camera frame of the processed frame (x right, y down, z forward).
//!
//! # Units
//! Metres, written as 32-bit floats (sub-micrometre precision at cell scale).

use semcell_core::{ClassTable, PointCloud};
use semcell_io::{write_cloud_to, CloudFormat, CloudWriteOptions};
use serde::Serialize;

use crate::dto::Scene3d;
use crate::error::ServiceError;

/// Bytes per record of [`octree_bin`]: `f32 x, y, z, size`, `u16 label`, `u16` zero.
pub const OCTREE_RECORD_BYTES: usize = 20;

/// The header comment of [`cloud_ply`].
pub const CLOUD_COMMENT: &str =
    "semcell semantic cloud, camera frame (x right, y down, z forward), metres";

/// The cloud as a binary little-endian PLY, written by [`semcell_io::write_cloud_to`]:
/// `x y z` (float), `red green blue` (uchar) and `label` (int, when the cloud has
/// labels). Points without colours get their class colour.
pub fn cloud_ply(scene: &Scene3d) -> Result<Vec<u8>, ServiceError> {
    let cloud = &scene.cloud;
    let colored;
    let cloud = if cloud.has_colors() || cloud.is_empty() {
        cloud
    } else {
        let label = |i: usize| cloud.labels.get(i).copied().unwrap_or(0);
        colored = PointCloud {
            colors: (0..cloud.len())
                .map(|i| ClassTable::color(label(i)))
                .collect(),
            ..cloud.clone()
        };
        &colored
    };
    let options = CloudWriteOptions {
        comments: vec![CLOUD_COMMENT.into()],
        ..CloudWriteOptions::default()
    };
    // The longest record: three f32, three colour bytes, an i32 label.
    let mut out = Vec::with_capacity(512 + cloud.len() * 19);
    write_cloud_to(&mut out, CloudFormat::Ply, cloud, &options)
        .map_err(|e| ServiceError::Failed(format!("encoding the cloud as PLY: {e}")))?;
    Ok(out)
}

/// The leaves as packed records of [`OCTREE_RECORD_BYTES`] bytes, little-endian.
pub fn octree_bin(scene: &Scene3d) -> Vec<u8> {
    leaf_records(scene.leaves.iter().map(|l| (l.center_m, l.size_m, l.label)))
}

/// Leaves `(centre, edge, label)` as packed records of [`OCTREE_RECORD_BYTES`] bytes,
/// little-endian: `f32 x, y, z, size`, `u16 label`, `u16` zero (the result scenes' and
/// the live map's leaves alike).
pub fn leaf_records(leaves: impl ExactSizeIterator<Item = ([f32; 3], f32, u16)>) -> Vec<u8> {
    let mut out = Vec::with_capacity(leaves.len() * OCTREE_RECORD_BYTES);
    for (center, size, label) in leaves {
        for v in [center[0], center[1], center[2], size] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&label.to_le_bytes());
        out.extend_from_slice(&[0, 0]);
    }
    out
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegendEntry {
    /// Class id (as in the PLY `label` and the leaves).
    pub id: u16,
    /// Class name.
    pub name: String,
    /// Display colour, `[r, g, b]`.
    pub color: [u8; 3],
    /// Points of this class in the cloud.
    pub points: usize,
    /// Leaves of this class in the octree.
    pub leaves: usize,
}

/// What the JSON of a result says about its 3D scene.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneSummary {
    /// Points in the cloud.
    pub points: usize,
    /// Occupied leaves.
    pub leaves: usize,
    /// Octree resolution, metres.
    pub resolution_m: f64,
    /// Classes present in the cloud or the octree, by id.
    pub classes: Vec<LegendEntry>,
}

/// Counts per class for the legend (classes with no point and no leaf are left out).
pub fn summary(scene: &Scene3d) -> SceneSummary {
    let n = scene.classes.len() + 1;
    let mut points = vec![0usize; n];
    let mut leaves = vec![0usize; n];
    for &l in &scene.cloud.labels {
        if let Some(c) = points.get_mut(l as usize) {
            *c += 1;
        }
    }
    for leaf in &scene.leaves {
        if let Some(c) = leaves.get_mut(leaf.label as usize) {
            *c += 1;
        }
    }
    let classes = scene
        .classes
        .iter()
        .filter(|(id, _)| points[*id as usize] + leaves[*id as usize] > 0)
        .map(|(id, name)| LegendEntry {
            id,
            name: name.to_string(),
            color: ClassTable::color(id),
            points: points[id as usize],
            leaves: leaves[id as usize],
        })
        .collect();
    SceneSummary {
        points: scene.cloud.len(),
        leaves: scene.leaves.len(),
        resolution_m: scene.resolution_m,
        classes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dto::OctreeLeaf;
    use semcell_core::glam::DVec3;
    use semcell_core::PointCloud;

    fn scene() -> Scene3d {
        Scene3d {
            classes: ClassTable::from_names(["table", "screwdriver", "shelf"]),
            cloud: PointCloud {
                positions: vec![DVec3::new(0.5, -0.25, 1.0), DVec3::new(0.0, 0.0, 2.0)],
                colors: vec![],
                labels: vec![1, 2],
            },
            resolution_m: 0.05,
            leaves: vec![OctreeLeaf {
                center_m: [0.025, 0.075, 1.025],
                size_m: 0.05,
                label: 2,
            }],
        }
    }

    #[test]
    fn ply_layout_is_exact() {
        let s = scene();
        let bytes = cloud_ply(&s).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        let end = text.find("end_header\n").unwrap() + "end_header\n".len();
        let header = &text[..end];
        assert!(header.starts_with("ply\nformat binary_little_endian 1.0\n"));
        assert!(header.contains(&format!("comment {CLOUD_COMMENT}\n")));
        assert!(header.contains("element vertex 2\n"));
        assert!(
            header.contains("property uchar red\n"),
            "class colours filled in"
        );
        assert!(header.contains("property int label\n"));
        let body = &bytes[end..];
        // Per point: 3 f32, 3 colour bytes, an i32 label.
        assert_eq!(body.len(), 2 * 19);
        // First vertex: exact f32 values (0.5, -0.25, 1.0 are representable).
        assert_eq!(f32::from_le_bytes(body[0..4].try_into().unwrap()), 0.5);
        assert_eq!(f32::from_le_bytes(body[4..8].try_into().unwrap()), -0.25);
        assert_eq!(body[12..15], ClassTable::color(1));
        assert_eq!(i32::from_le_bytes(body[15..19].try_into().unwrap()), 1);
        assert_eq!(body[31..34], ClassTable::color(2));
        assert_eq!(i32::from_le_bytes(body[34..38].try_into().unwrap()), 2);
        // And semcell_io's reader gets the cloud back, colours filled in.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("c.ply");
        std::fs::write(&path, &bytes).unwrap();
        let back = semcell_io::read_ply(&path).unwrap();
        assert_eq!(back.positions, s.cloud.positions);
        assert_eq!(back.labels, s.cloud.labels);
        assert_eq!(back.colors, [ClassTable::color(1), ClassTable::color(2)]);
    }

    #[test]
    fn ply_keeps_camera_colours() {
        let mut s = scene();
        s.cloud.colors = vec![[1, 2, 3], [4, 5, 6]];
        let bytes = cloud_ply(&s).unwrap();
        let end = bytes
            .windows(11)
            .position(|w| w == b"end_header\n")
            .unwrap()
            + 11;
        assert_eq!(bytes[end + 12..end + 15], [1, 2, 3]);
        s.cloud.labels.pop();
        let err = cloud_ply(&s).unwrap_err();
        assert!(err.to_string().contains("1 labels for 2 points"), "{err}");
    }

    #[test]
    fn octree_records_and_legend() {
        let s = scene();
        let bin = octree_bin(&s);
        assert_eq!(bin.len(), OCTREE_RECORD_BYTES);
        assert_eq!(f32::from_le_bytes(bin[12..16].try_into().unwrap()), 0.05);
        assert_eq!(u16::from_le_bytes([bin[16], bin[17]]), 2);
        let sum = summary(&s);
        assert_eq!((sum.points, sum.leaves), (2, 1));
        let names: Vec<_> = sum
            .classes
            .iter()
            .map(|c| (c.name.as_str(), c.points, c.leaves))
            .collect();
        assert_eq!(
            names,
            [("table", 1, 0), ("screwdriver", 1, 1)],
            "shelf has nothing: left out"
        );
    }
}
