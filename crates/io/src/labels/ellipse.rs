//! Filled ellipses by Pillow 9.5's rule (`ImageDraw.ellipse(xy, fill=1)`, reference:
//! `src/libImaging/Draw.c` `quarter_*`, `ellipse_*`, `ellipseNew`), which labelme's
//! `shape_to_mask` uses for circles.
//!
//! The ellipse of the box `(x0, y0)-(x1, y1)` (corners truncated to integers) has
//! axes `a = x1 - x0`, `b = y1 - y0` on a doubled grid: points `(2i + a mod 2, 2j + b mod
//! 2)`. One quarter is walked from `(a, b mod 2)` to `(a mod 2, b)` by Bresenham steps
//! that keep `|a^2 y^2 + b^2 x^2 - a^2 b^2|` smallest (up, up-left or left, in that
//! order of preference on ties); each doubled-grid row `Y` gets the span `-X..=X` of
//! its first (rightmost) point, mirrored to `-Y`; a span `[X0, X1]` paints pixels
//! `x0 + (X0 + a) / 2 ..= x0 + (X1 + a) / 2` in row `y0 + (Y + b) / 2` (C division).
//! With `fill`, Pillow's inner ellipse (width `a + b`) is empty, so the spans are
//! whole.

use semcell_core::Mask;

/// Pillow's `quarter_state`: one quarter of the outline on the doubled grid.
struct Quarter {
    a2: i64,
    b2: i64,
    a2b2: i64,
    cx: i32,
    cy: i32,
    ex: i32,
    ey: i32,
    finished: bool,
}

impl Quarter {
    fn new(a: i32, b: i32) -> Self {
        let (a2, b2) = (a as i64 * a as i64, b as i64 * b as i64);
        Quarter {
            a2,
            b2,
            a2b2: a2 * b2,
            cx: a,
            cy: b % 2,
            ex: a % 2,
            ey: b,
            finished: a < 0 || b < 0,
        }
    }

    fn delta(&self, x: i64, y: i64) -> i64 {
        (self.a2 * y * y + self.b2 * x * x - self.a2b2).abs()
    }

    /// The next outline point, `None` past the last.
    fn next_point(&mut self) -> Option<(i32, i32)> {
        if self.finished {
            return None;
        }
        let here = (self.cx, self.cy);
        if self.cx == self.ex && self.cy == self.ey {
            self.finished = true;
        } else {
            let (mut nx, mut ny) = (self.cx, self.cy + 2);
            let mut best = self.delta(nx as i64, ny as i64);
            if nx > 1 {
                let diag = self.delta(self.cx as i64 - 2, self.cy as i64 + 2);
                if best > diag {
                    (nx, ny, best) = (self.cx - 2, self.cy + 2, diag);
                }
                let left = self.delta(self.cx as i64 - 2, self.cy as i64);
                if best > left {
                    (nx, ny) = (self.cx - 2, self.cy);
                }
            }
            (self.cx, self.cy) = (nx, ny);
        }
        Some(here)
    }
}

/// Boxes wider or taller than this are not drawn: the walk takes `O(a + b)` steps, and
/// such a circle is far outside any image (reading reports it first).
pub const MAX_AXIS_PX: i64 = 1 << 20;

/// Fills the ellipse inscribed in the box `[x0, y0, x1, y1]` (pixels, truncated to
/// integers; both edges inclusive). Nothing for a box with `x1 < x0` or `y1 < y0`, or
/// one over [`MAX_AXIS_PX`].
pub fn fill_ellipse(mask: &mut Mask, [x0, y0, x1, y1]: [f64; 4]) {
    let (x0, y0, x1, y1) = (x0 as i32, y0 as i32, x1 as i32, y1 as i32);
    let (wide, tall) = (x1 as i64 - x0 as i64, y1 as i64 - y0 as i64);
    if wide < 0 || tall < 0 || wide > MAX_AXIS_PX || tall > MAX_AXIS_PX {
        return;
    }
    let (a, b) = (wide as i32, tall as i32);
    let mut outer = Quarter::new(a, b);
    let Some((mut right, mut row)) = outer.next_point() else {
        return;
    };
    let mut paint = |xa: i32, y: i32, xb: i32| {
        super::raster::hline(mask, x0 + (xa + a) / 2, y0 + (y + b) / 2, x0 + (xb + a) / 2);
    };
    loop {
        let (y, r) = (row, right);
        // Advance to the first point of the next row (Pillow's `ellipse_next`).
        let mut next = None;
        while let Some((cx, cy)) = outer.next_point() {
            if cy > y {
                next = Some((cx, cy));
                break;
            }
        }
        // The filled span of this row and its mirror (`l` is the inner ellipse's
        // leftmost point, `a mod 2`, when filling).
        let l = a % 2;
        if (l > 0 || l < r) && y > 0 {
            paint(if l == 0 { 2 } else { l }, y, r);
        }
        if y > 0 {
            paint(-r, y, -l);
        }
        if l > 0 || l < r {
            paint(if l == 0 { 2 } else { l }, -y, r);
        }
        paint(-r, -y, -l);
        match next {
            Some((cx, cy)) => (right, row) = (cx, cy),
            None => break,
        }
    }
}
