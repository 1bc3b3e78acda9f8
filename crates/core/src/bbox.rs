use serde::{Deserialize, Serialize};

/// An axis-aligned box in image pixels.
///
/// # Coordinate system
/// Continuous pixel coordinates: `[x0, x1) x [y0, y1)`, so width is `x1 - x0`
/// (no `+ 1`, as in COCO and ultralytics). Pixel column `i` spans `[i, i + 1)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BBox {
    /// Left edge.
    pub x0: f32,
    /// Top edge.
    pub y0: f32,
    /// Right edge.
    pub x1: f32,
    /// Bottom edge.
    pub y1: f32,
}

impl BBox {
    /// Box from its edges.
    pub fn new(x0: f32, y0: f32, x1: f32, y1: f32) -> Self {
        Self { x0, y0, x1, y1 }
    }

    /// Box from COCO `[x, y, width, height]`.
    pub fn from_xywh(x: f32, y: f32, w: f32, h: f32) -> Self {
        Self::new(x, y, x + w, y + h)
    }

    /// Box from centre and size.
    pub fn from_center(cx: f32, cy: f32, w: f32, h: f32) -> Self {
        Self::new(cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h)
    }

    /// COCO `[x, y, width, height]`.
    pub fn to_xywh(&self) -> [f32; 4] {
        [self.x0, self.y0, self.width(), self.height()]
    }

    /// Width (0 when inverted).
    #[inline]
    pub fn width(&self) -> f32 {
        (self.x1 - self.x0).max(0.0)
    }

    /// Height (0 when inverted).
    #[inline]
    pub fn height(&self) -> f32 {
        (self.y1 - self.y0).max(0.0)
    }

    /// Area in square pixels.
    #[inline]
    pub fn area(&self) -> f32 {
        self.width() * self.height()
    }

    /// Centre `(x, y)`.
    pub fn center(&self) -> [f32; 2] {
        [0.5 * (self.x0 + self.x1), 0.5 * (self.y0 + self.y1)]
    }

    /// Overlap of two boxes (may be empty, area 0).
    pub fn intersection(&self, other: &BBox) -> BBox {
        BBox::new(
            self.x0.max(other.x0),
            self.y0.max(other.y0),
            self.x1.min(other.x1),
            self.y1.min(other.y1),
        )
    }

    /// The smallest box holding both.
    pub fn union(&self, other: &BBox) -> BBox {
        BBox::new(
            self.x0.min(other.x0),
            self.y0.min(other.y0),
            self.x1.max(other.x1),
            self.y1.max(other.y1),
        )
    }

    /// Intersection over union; 0 when both are empty.
    pub fn iou(&self, other: &BBox) -> f32 {
        let inter = self.intersection(other).area();
        let union = self.area() + other.area() - inter;
        if union <= 0.0 {
            0.0
        } else {
            inter / union
        }
    }

    /// The box grown by `margin_px` on every side.
    pub fn expanded(&self, margin_px: f32) -> BBox {
        BBox::new(
            self.x0 - margin_px,
            self.y0 - margin_px,
            self.x1 + margin_px,
            self.y1 + margin_px,
        )
    }

    /// The box clipped to a `width x height` image.
    pub fn clamped(&self, width: u32, height: u32) -> BBox {
        let (w, h) = (width as f32, height as f32);
        BBox::new(
            self.x0.clamp(0.0, w),
            self.y0.clamp(0.0, h),
            self.x1.clamp(0.0, w),
            self.y1.clamp(0.0, h),
        )
    }

    /// True when the pixel centre `(x + 0.5, y + 0.5)` lies inside.
    pub fn contains_pixel(&self, x: u32, y: u32) -> bool {
        let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
        px >= self.x0 && px < self.x1 && py >= self.y0 && py < self.y1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iou_and_pixel_centres() {
        let a = BBox::new(0.0, 0.0, 10.0, 10.0);
        let b = BBox::new(5.0, 0.0, 15.0, 10.0);
        assert!((a.iou(&b) - 1.0 / 3.0).abs() < 1e-6);
        assert_eq!(a.to_xywh(), [0.0, 0.0, 10.0, 10.0]);
        // The window assertions that were here are in `window.rs`
        // (`covering_floors_ceils_and_clips`).
        assert!(a.contains_pixel(9, 9));
        assert!(!a.contains_pixel(10, 9));
    }
}
