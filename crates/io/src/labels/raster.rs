//! Shapes to pixel masks by the rules of Pillow 9.5's `ImageDraw` (`polygon`,
//! `rectangle`, `ellipse` with `fill=1, outline=1`), which labelme's `shape_to_mask`
//! calls: labelme's VOC exports are made this way, so masks written from labelme
//! files are pixel-equal to labelme's own (tested on labelme's examples).
//!
//! Pillow's rules, written out (reference: Pillow 9.5.0 `src/libImaging/Draw.c`
//! `polygon_generic`, `add_edge`, `ImagingDrawPolygon`, `ImagingDrawRectangle` and
//! `_imaging.c` `_draw_polygon`):
//! - vertices are truncated to integers (C `(int)` casts, towards zero);
//! - a horizontal edge paints its whole span `xmin..=xmax`; consecutive horizontal
//!   edges going the same way are merged first;
//! - every other edge is a line `x = x0 + (y - y0) * dx` in `f32`; each row `y` from
//!   the top vertex to the bottom one (clamped to the image) collects the crossings of
//!   the edges whose `[ymin, ymax]` contains `y`; an edge ending on this row (not the
//!   last row) adds its crossing twice; corners that meet on a whole pixel are joined as
//!   Pillow does ("connect discontiguous corners"); the sorted crossings are paired and
//!   each pair fills `round_half_up(a)..=round_half_down(b)`.
//!
//! # Coordinate system
//! Pixel `(x, y)` is column `x`, row `y`; integer coordinates name pixels.

use semcell_core::Mask;

use super::Shape;

/// Paints `shape` into `mask` as labelme's `shape_to_mask` does: a circle of radius
/// `d` (centre to edge point) is Pillow's ellipse in `[cx - d, cy - d, cx + d, cy + d]`
/// ([`super::ellipse`]).
pub fn fill_shape(mask: &mut Mask, shape: &Shape) {
    match shape {
        Shape::Polygon(points) => fill_polygon(mask, points),
        Shape::Rectangle(a, b) => fill_rectangle(mask, *a, *b),
        Shape::Circle { center, edge } => {
            // labelme: `math.sqrt((cx - px) ** 2 + (cy - py) ** 2)`.
            let d = ((center[0] - edge[0]).powi(2) + (center[1] - edge[1]).powi(2)).sqrt();
            let [cx, cy] = *center;
            super::ellipse::fill_ellipse(mask, [cx - d, cy - d, cx + d, cy + d]);
        }
    }
}

/// Pillow's `ROUND_UP`: halves round away from zero.
fn round_up(f: f32) -> i32 {
    let f = f as f64;
    if f >= 0.0 {
        (f + 0.5).floor() as i32
    } else {
        -((f.abs() + 0.5).floor() as i32)
    }
}

/// Pillow's `ROUND_DOWN`: halves round towards zero.
fn round_down(f: f32) -> i32 {
    let f = f as f64;
    if f >= 0.0 {
        (f - 0.5).ceil() as i32
    } else {
        -((f.abs() - 0.5).ceil() as i32)
    }
}

/// One polygon edge (Pillow's `Edge`).
#[derive(Clone, Copy)]
struct Edge {
    x0: i32,
    y0: i32,
    xmin: i32,
    ymin: i32,
    xmax: i32,
    ymax: i32,
    dx: f32,
}

impl Edge {
    fn new(x0: i32, y0: i32, x1: i32, y1: i32) -> Self {
        let dx = if y0 == y1 {
            0.0
        } else {
            (x1 - x0) as f32 / (y1 - y0) as f32
        };
        Edge {
            x0,
            y0,
            xmin: x0.min(x1),
            xmax: x0.max(x1),
            ymin: y0.min(y1),
            ymax: y0.max(y1),
            dx,
        }
    }

    /// The edge's `x` on row `y`, in `f32` as in C.
    fn x_at(&self, y: i32) -> f32 {
        (y - self.y0) as f32 * self.dx + self.x0 as f32
    }
}

/// Paints row `y` from `x0` to `x1` inclusive, clipped (Pillow's `hline8`).
pub(super) fn hline(mask: &mut Mask, x0: i32, y: i32, x1: i32) {
    let (w, h) = (mask.width() as i32, mask.height() as i32);
    if y < 0 || y >= h || x1 < 0 || x0 >= w {
        return;
    }
    let (a, b) = (x0.max(0), x1.min(w - 1));
    if a <= b {
        mask.row_mut(y as u32)[a as usize..=b as usize].fill(true);
    }
}

/// Fills the polygon with vertices `points` into `mask` (Pillow's `draw.polygon(xy,
/// fill=1)`; the outline, drawn in the same colour, adds nothing in Pillow 9.5).
pub fn fill_polygon(mask: &mut Mask, points: &[[f64; 2]]) {
    let xy: Vec<[i32; 2]> = points.iter().map(|p| [p[0] as i32, p[1] as i32]).collect();
    let Some(first) = xy.first().copied() else {
        return;
    };
    let mut edges: Vec<Edge> = Vec::with_capacity(xy.len());
    for i in 0..xy.len() - 1 {
        let ([x0, y0], [x1, y1]) = (xy[i], xy[i + 1]);
        if y0 == y1 && i != 0 && y0 == xy[i - 1][1] {
            // A horizontal edge right after another one: extend it when both go the
            // same way.
            let before = xy[i - 1][0];
            if let Some(last) = edges.last_mut() {
                if x1 > x0 && x0 > before {
                    last.xmax = x1;
                    continue;
                } else if x1 < x0 && x0 < before {
                    last.xmin = x1;
                    continue;
                }
            }
        }
        edges.push(Edge::new(x0, y0, x1, y1));
    }
    let last = xy[xy.len() - 1];
    if last != first {
        edges.push(Edge::new(last[0], last[1], first[0], first[1]));
    }
    fill_edges(mask, &edges);
}

/// Pillow's `polygon_generic` for an 8-bit image.
fn fill_edges(mask: &mut Mask, all: &[Edge]) {
    if all.is_empty() {
        return;
    }
    let height = mask.height() as i32;
    let (mut ymin, mut ymax) = (height - 1, 0);
    let mut table: Vec<Edge> = Vec::with_capacity(all.len());
    for e in all {
        ymin = ymin.min(e.ymin);
        ymax = ymax.max(e.ymax);
        if e.ymin == e.ymax {
            hline(mask, e.xmin, e.ymin, e.xmax);
            continue;
        }
        table.push(*e);
    }
    let ymin = ymin.max(0);
    let ymax = ymax.min(height);
    let mut xx: Vec<f32> = vec![0.0; table.len() * 2];
    for y in ymin..=ymax {
        let mut j = 0usize;
        for (i, current) in table.iter().enumerate() {
            if y < current.ymin || y > current.ymax {
                continue;
            }
            xx[j] = current.x_at(y);
            j += 1;
            if y == current.ymax && y < ymax {
                // Pillow: "needed to draw consistent polygons".
                xx[j] = xx[j - 1];
                j += 1;
            } else if current.dx != 0.0 && xx[j - 1].round() == xx[j - 1] {
                join_corner(&table, i, y, ymax, &mut xx, j);
            }
        }
        let row = &mut xx[..j];
        row.sort_by(f32::total_cmp);
        for pair in row.chunks_exact(2) {
            hline(mask, round_up(pair[0]), y, round_down(pair[1]));
        }
    }
}

/// Pillow's "connect discontiguous corners": when edge `i` and an earlier edge of the
/// same slope sign meet at a whole-pixel crossing on their common top or bottom row,
/// the crossing slot with the earlier edge's index is moved to the next (or, on the
/// last row, the previous) row's extent. The slot index is the edge index, as in C.
fn join_corner(table: &[Edge], i: usize, y: i32, ymax: i32, xx: &mut [f32], j: usize) {
    let current = &table[i];
    let here = xx[j - 1];
    for (k, other) in table[..i].iter().enumerate() {
        if (current.dx > 0.0 && other.dx <= 0.0) || (current.dx < 0.0 && other.dx >= 0.0) {
            continue;
        }
        let corner =
            (y == current.ymin && y == other.ymin) || (y == current.ymax && y == other.ymax);
        if !corner || here != other.x_at(y) {
            continue;
        }
        let offset = if y == ymax { -1 } else { 1 };
        let a = current.x_at(y + offset) as f64;
        let b = other.x_at(y + offset) as f64;
        xx[k] = if y == current.ymax {
            if current.dx > 0.0 {
                (a.max(b) + 1.0) as f32
            } else {
                (a.min(b) - 1.0) as f32
            }
        } else if current.dx > 0.0 {
            a.min(b) as f32
        } else {
            (a.max(b) + 1.0) as f32
        };
        break;
    }
}

/// Fills the axis-aligned rectangle with corners `a` and `b` (Pillow's
/// `draw.rectangle`, corners truncated to integers, both edges inclusive). Pillow
/// refuses corners out of order; they are sorted here.
pub fn fill_rectangle(mask: &mut Mask, a: [f64; 2], b: [f64; 2]) {
    let (x0, x1) = (a[0].min(b[0]) as i32, a[0].max(b[0]) as i32);
    let (y0, y1) = (a[1].min(b[1]) as i32, a[1].max(b[1]) as i32);
    let height = mask.height() as i32;
    if y0 >= height || y1 < 0 {
        return;
    }
    for y in y0.max(0)..=y1.min(height) {
        hline(mask, x0, y, x1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(mask: &Mask) -> Vec<String> {
        (0..mask.height())
            .map(|y| {
                mask.row(y)
                    .iter()
                    .map(|&b| if b { '#' } else { '.' })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn triangle_matches_pillow_9_5() {
        // Pillow 9.5.0: Image.new("L", (6, 5)); ImageDraw.Draw(im).polygon(
        // [(0.7, 0.2), (4.9, 0.5), (4.2, 3.9)], fill=1, outline=1).
        let mut m = Mask::filled(6, 5, false);
        fill_polygon(&mut m, &[[0.7, 0.2], [4.9, 0.5], [4.2, 3.9]]);
        assert_eq!(rows(&m), ["#####.", ".####.", "...##.", "....#.", "......"]);
    }

    #[test]
    fn rectangle_is_inclusive_and_clipped() {
        let mut m = Mask::filled(4, 3, false);
        fill_rectangle(&mut m, [2.9, 2.0], [1.2, -1.0]);
        assert_eq!(rows(&m), [".##.", ".##.", ".##."]);
    }
}
