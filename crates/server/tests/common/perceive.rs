//! The test service's "perception" and 3D: colour lookup on synthetic frames, boxes,
//! centroids by back-projection, overlays, a semantic cloud and octree leaves.

use std::collections::BTreeMap;

use image::{ImageBuffer, Luma, RgbImage};
use semcell_core::glam::DVec3;
use semcell_core::{Aabb, BBox, ClassTable, Intrinsics, PointCloud};
use semcell_ontology::Relation;
use semcell_recon::geometry::MaskGeometry;
use semcell_server::dto::{Answer, OctreeLeaf, Scene3d};

use super::scene::{self, Depth16, CLASSES, DEPTH_SCALE};

/// Octree leaf size of the test scenes.
pub const RESOLUTION_M: f64 = 0.05;

/// Per-pixel class ids of a frame (colour lookup).
pub fn labels_of(color: &RgbImage) -> ImageBuffer<Luma<u16>, Vec<u16>> {
    ImageBuffer::from_fn(color.width(), color.height(), |x, y| {
        Luma([scene::class_of(color.get_pixel(x, y).0)])
    })
}

/// Pixels of class `id` inside `region` (whole image when `None`).
pub fn pixels(
    labels: &ImageBuffer<Luma<u16>, Vec<u16>>,
    id: u16,
    region: Option<BBox>,
) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for (x, y, l) in labels.enumerate_pixels() {
        if l.0[0] == id && region.is_none_or(|r| r.contains_pixel(x, y)) {
            out.push((x, y));
        }
    }
    out
}

/// What the test perception found for one class.
pub struct Found {
    /// Box in pixels.
    pub bbox: BBox,
    /// Pixel centroid.
    pub centroid_px: [f64; 2],
    /// 3D centroid and box, camera frame (unposed: no world fields).
    pub geometry: Option<MaskGeometry>,
}

/// Box, centroids and 3D box of a set of pixels (`None` when empty).
pub fn measure(px: &[(u32, u32)], depth: &Depth16, k: &Intrinsics) -> Option<Found> {
    if px.is_empty() {
        return None;
    }
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    let (mut sx, mut sy) = (0.0, 0.0);
    let mut points = Vec::new();
    for &(x, y) in px {
        x0 = x0.min(x);
        y0 = y0.min(y);
        x1 = x1.max(x + 1);
        y1 = y1.max(y + 1);
        sx += x as f64;
        sy += y as f64;
        if let Some(p) = point(depth, k, x, y) {
            points.push(p);
        }
    }
    let n = px.len() as f64;
    let geometry = (!points.is_empty()).then(|| MaskGeometry {
        centroid_m: points.iter().copied().sum::<DVec3>() / points.len() as f64,
        aabb_m: Aabb::from_points(points.iter().copied()),
        centroid_world_m: None,
        aabb_world_m: None,
    });
    Some(Found {
        bbox: BBox::new(x0 as f32, y0 as f32, x1 as f32, y1 as f32),
        centroid_px: [sx / n, sy / n],
        geometry,
    })
}

fn point(depth: &Depth16, k: &Intrinsics, x: u32, y: u32) -> Option<DVec3> {
    let raw = depth.get_pixel(x, y).0[0];
    if raw == 0 || raw == u16::MAX {
        return None;
    }
    let z = (raw as f32 / DEPTH_SCALE as f32) as f64;
    Some(k.unproject(x as f64, y as f64, z))
}

/// The frame with `boxes` outlined (2 px, class colour darkened) over it.
pub fn draw_boxes(color: &RgbImage, boxes: &[(u16, BBox)]) -> RgbImage {
    let mut out = color.clone();
    for (id, b) in boxes {
        let c = ClassTable::color(*id);
        let Some(semcell_core::PixelWindow {
            x0,
            y0,
            width: w,
            height: h,
        }) = semcell_core::PixelWindow::covering(b, out.width(), out.height())
        else {
            continue;
        };
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                let edge = x < x0 + 2 || x + 2 >= x0 + w || y < y0 + 2 || y + 2 >= y0 + h;
                if edge {
                    out.put_pixel(x, y, image::Rgb(c));
                }
            }
        }
    }
    out
}

/// The frame with the label image blended over it (50 %).
pub fn blend_labels(color: &RgbImage, labels: &ImageBuffer<Luma<u16>, Vec<u16>>) -> RgbImage {
    let mut out = color.clone();
    for (x, y, p) in out.enumerate_pixels_mut() {
        let id = labels.get_pixel(x, y).0[0];
        if id != 0 {
            let c = ClassTable::color(id);
            for (v, k) in p.0.iter_mut().zip(c) {
                *v = ((*v as u16 + k as u16) / 2) as u8;
            }
        }
    }
    out
}

/// The semantic cloud (every pixel with depth) and octree leaves (majority label per
/// voxel of [`RESOLUTION_M`]).
pub fn scene3d(
    color: &RgbImage,
    depth: &Depth16,
    labels: &ImageBuffer<Luma<u16>, Vec<u16>>,
    k: &Intrinsics,
) -> Scene3d {
    let mut cloud = PointCloud::with_capacity((k.width * k.height) as usize, true, true);
    let mut voxels: BTreeMap<(i64, i64, i64), BTreeMap<u16, usize>> = BTreeMap::new();
    for y in 0..k.height {
        for x in 0..k.width {
            let Some(p) = point(depth, k, x, y) else {
                continue;
            };
            let l = labels.get_pixel(x, y).0[0];
            cloud.positions.push(p);
            cloud.colors.push(color.get_pixel(x, y).0);
            cloud.labels.push(l);
            let key = (
                (p.x / RESOLUTION_M).floor() as i64,
                (p.y / RESOLUTION_M).floor() as i64,
                (p.z / RESOLUTION_M).floor() as i64,
            );
            *voxels.entry(key).or_default().entry(l).or_default() += 1;
        }
    }
    let leaves = voxels
        .into_iter()
        .map(|((i, j, kk), votes)| {
            let label = votes
                .into_iter()
                .max_by_key(|(l, n)| (*n, *l))
                .map_or(0, |(l, _)| l);
            let c = |v: i64| ((v as f64 + 0.5) * RESOLUTION_M) as f32;
            OctreeLeaf {
                center_m: [c(i), c(j), c(kk)],
                size_m: RESOLUTION_M as f32,
                label,
            }
        })
        .collect();
    Scene3d {
        classes: ClassTable::from_names(CLASSES.iter().map(|c| c.0)),
        cloud,
        resolution_m: RESOLUTION_M,
        leaves,
    }
}

/// The test service's answer for `rel`: found (with `found`'s geometry) or not, and
/// which regions were searched.
pub fn answer(rel: &Relation, found: Option<&Found>, regions: &[semcell_core::BBox]) -> Answer {
    let searched = if regions.is_empty() {
        vec![]
    } else {
        vec![rel.static_object.clone()]
    };
    let summary = match found.and_then(|f| f.geometry).map(|g| g.centroid_m) {
        Some(c) => format!(
            "{} on {} at ({:.2}, {:.2}, {:.2}) m, for {}",
            rel.dynamic, rel.static_object, c.x, c.y, c.z, rel.task
        ),
        None if regions.is_empty() => format!(
            "{} not searched: no {} in the survey",
            rel.dynamic, rel.static_object
        ),
        None => format!("{} not found on {}", rel.dynamic, rel.static_object),
    };
    Answer {
        object: rel.dynamic.clone(),
        found: found.is_some(),
        score: found.map(|_| 0.9),
        bbox: found.map(|f| f.bbox),
        geometry: found.and_then(|f| f.geometry),
        on: found.map(|_| rel.static_object.clone()),
        task: Some(rel.task.clone()),
        searched,
        summary,
    }
}
