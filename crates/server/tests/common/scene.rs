//! A tiny synthetic work cell for the test service: flat-coloured boxes at known depths
//! (a table with a screwdriver and a cup on it, a shelf with a hammer, a wall behind),
//! rendered to a colour and a 16-bit depth image. Each class has its own exact colour,
//! so the test service's "perception" is a colour lookup and its answers are exact.

use image::{ImageBuffer, Luma, RgbImage};
use semcell_core::Intrinsics;

/// 16-bit depth image.
pub type Depth16 = ImageBuffer<Luma<u16>, Vec<u16>>;

/// Depth units per metre of the synthetic frames (millimetres).
pub const DEPTH_SCALE: f64 = 1000.0;

/// `(label, colour, is_static)` of every class the renderer draws, in class-id order
/// (ids from 1).
pub const CLASSES: [(&str, [u8; 3], bool); 5] = [
    ("table", [150, 100, 60], true),
    ("shelf", [110, 115, 130], true),
    ("screwdriver", [220, 40, 40], false),
    ("cup", [40, 120, 220], false),
    ("hammer", [240, 200, 30], false),
];

/// Classes the service claims to know but never sees in the synthetic cell.
pub const UNSEEN_STATIC: [&str; 2] = ["chair", "surface"];
/// Dynamic classes known but not in the cell.
pub const UNSEEN_DYNAMIC: [&str; 1] = ["wrench"];

const WALL: [u8; 3] = [226, 226, 220];
const WALL_DEPTH_M: f64 = 3.0;

/// `(class index into CLASSES, x0, y0, x1, y1, depth_m)`: drawn in order.
const RECTS: [(usize, u32, u32, u32, u32, f64); 5] = [
    (0, 16, 64, 104, 112, 1.5),
    (1, 112, 8, 152, 104, 2.0),
    (2, 36, 72, 64, 78, 1.45),
    (3, 76, 60, 86, 74, 1.44),
    (4, 118, 40, 142, 47, 1.96),
];

/// A rendered frame.
pub struct Frame {
    /// Name used in results.
    pub name: String,
    /// Colour image.
    pub color: RgbImage,
    /// Depth in millimetres.
    pub depth: Depth16,
    /// Camera intrinsics.
    pub k: Intrinsics,
}

/// The default camera: 160x120, 60 degree-ish field of view.
pub fn camera() -> Intrinsics {
    Intrinsics::new(120.0, 120.0, 79.5, 59.5, 160, 120)
}

/// Renders the cell. `without` leaves the named classes out (a tool taken away).
pub fn render(name: &str, without: &[&str]) -> Frame {
    let k = camera();
    let mut color = RgbImage::from_pixel(k.width, k.height, image::Rgb(WALL));
    let mut depth = Depth16::from_pixel(
        k.width,
        k.height,
        Luma([(WALL_DEPTH_M * DEPTH_SCALE) as u16]),
    );
    for (class, x0, y0, x1, y1, z) in RECTS {
        if without.contains(&CLASSES[class].0) {
            continue;
        }
        for y in y0..y1 {
            for x in x0..x1 {
                color.put_pixel(x, y, image::Rgb(CLASSES[class].1));
                depth.put_pixel(x, y, Luma([(z * DEPTH_SCALE).round() as u16]));
            }
        }
    }
    Frame {
        name: name.to_string(),
        color,
        depth,
        k,
    }
}

/// The class id (1-based, as in [`CLASSES`]) of a pixel colour, 0 for anything else.
pub fn class_of(rgb: [u8; 3]) -> u16 {
    CLASSES
        .iter()
        .position(|(_, c, _)| *c == rgb)
        .map_or(0, |i| i as u16 + 1)
}

/// The class id of `label`.
pub fn class_id(label: &str) -> Option<u16> {
    CLASSES
        .iter()
        .position(|(l, _, _)| *l == label)
        .map(|i| i as u16 + 1)
}

/// PNG bytes of an RGB image.
pub fn png_rgb(img: &RgbImage) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("encode PNG");
    out.into_inner()
}

/// PNG bytes of a 16-bit grey image.
pub fn png_u16(img: &Depth16) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("encode PNG");
    out.into_inner()
}

/// Writes frame `index` of a mini dataset (`color/NNNNNN.png`, `depth/NNNNNN.png`).
pub fn write_dataset(dir: &std::path::Path, frames: &[Frame]) {
    std::fs::create_dir_all(dir.join("color")).unwrap();
    std::fs::create_dir_all(dir.join("depth")).unwrap();
    for (i, f) in frames.iter().enumerate() {
        std::fs::write(dir.join(format!("color/{i:06}.png")), png_rgb(&f.color)).unwrap();
        std::fs::write(dir.join(format!("depth/{i:06}.png")), png_u16(&f.depth)).unwrap();
    }
}
