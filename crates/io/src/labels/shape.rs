//! Geometry of drawn shapes and regions: extents, polygons, masks.

use super::{extent, raster, Region, Shape};

impl Shape {
    /// The shape's vertices (a rectangle's four corners, a circle's box corners).
    pub fn extent(&self) -> [f64; 4] {
        let points: Vec<[f64; 2]> = match self {
            Shape::Polygon(p) => p.clone(),
            Shape::Rectangle(a, b) => vec![*a, *b],
            Shape::Circle { center, edge } => {
                let r = (center[0] - edge[0]).hypot(center[1] - edge[1]);
                vec![
                    [center[0] - r, center[1] - r],
                    [center[0] + r, center[1] + r],
                ]
            }
        };
        extent(&points)
    }

    /// The shape as a polygon: a rectangle's four corners; a circle as labelme's COCO
    /// export writes it (`max(int(pi / arccos(1 - 1 / r)), 12)` points from angle 0,
    /// `x = cx + r sin(a)`, `y = cy + r cos(a)`).
    pub fn to_polygon(&self) -> Vec<[f64; 2]> {
        match self {
            Shape::Polygon(p) => p.clone(),
            Shape::Rectangle(a, b) => {
                let (x0, x1) = (a[0].min(b[0]), a[0].max(b[0]));
                let (y0, y1) = (a[1].min(b[1]), a[1].max(b[1]));
                vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
            }
            Shape::Circle { center, edge } => {
                let r = (edge[0] - center[0]).hypot(edge[1] - center[1]);
                let n = ((std::f64::consts::PI / (1.0 - 1.0 / r).acos()) as usize).max(12);
                (0..n)
                    .map(|i| {
                        let a = 2.0 * std::f64::consts::PI / n as f64 * i as f64;
                        [center[0] + r * a.sin(), center[1] + r * a.cos()]
                    })
                    .collect()
            }
        }
    }
}

impl Region {
    /// The region's pixels in a `width x height` image: shapes by Pillow's rules
    /// ([`raster`]), a mask as it is.
    pub fn to_mask(&self, width: u32, height: u32) -> semcell_core::Mask {
        let mut mask = semcell_core::Mask::filled(width, height, false);
        match self {
            Region::Shapes(shapes) => {
                for s in shapes {
                    raster::fill_shape(&mut mask, s);
                }
            }
            Region::Mask(rle) => {
                if let Ok(m) = rle.to_mask() {
                    if m.size() == mask.size() {
                        mask = m;
                    }
                }
            }
        }
        mask
    }
}
