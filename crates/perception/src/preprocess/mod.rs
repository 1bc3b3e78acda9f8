//! From an RGB image to a model's input tensor: stretch or letterbox resize (OpenCV's
//! bilinear, bit-exact), channel order, normalisation, layout. [`Letterbox`] records
//! the geometry so boxes can be mapped back to original pixels exactly.

mod resize;

pub use resize::resize_bilinear;

use semcell_core::{BBox, RgbImage};

use crate::backend::Tensor;
use crate::spec::{Anchor, ChannelOrder, InputSpec, Layout, ResizeMode, Rounding};

/// Where the resized image sits in the input tensor.
///
/// # Coordinate system
/// Input pixels `(x_in, y_in)` relate to original pixels by Eq. P.2:
/// `x_orig = (x_in - left) * orig_width / resized_width`, likewise `y`. Both use the
/// continuous convention of [`BBox`] (pixel `i` spans `[i, i + 1)`), so the mapping is
/// exact for a stretch (`left = 0`, `resized = input size`) and for a letterbox.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Letterbox {
    /// Original image width in pixels.
    pub orig_width: u32,
    /// Original image height in pixels.
    pub orig_height: u32,
    /// Width of the resized image inside the input.
    pub resized_width: u32,
    /// Height of the resized image inside the input.
    pub resized_height: u32,
    /// Columns of padding left of the image.
    pub left: u32,
    /// Rows of padding above the image.
    pub top: u32,
}

impl Letterbox {
    /// The geometry `input` gives an image of `width x height`.
    ///
    /// Letterbox: `r = min(W / w, H / h)` in `f64`; the resized size is `w * r` rounded
    /// as `input.rounding` says (ultralytics rounds to nearest, YOLOX truncates); the
    /// padding is split `left = (W - w') / 2` (integer division, the extra column on the
    /// right, as ultralytics' `round(dw -/+ 0.1)`) or put right and below (top-left).
    pub fn new(width: u32, height: u32, input: &InputSpec) -> Self {
        let (iw, ih) = (input.width, input.height);
        let (rw, rh) = match input.resize {
            ResizeMode::Stretch => (iw, ih),
            ResizeMode::Letterbox => {
                let r = (iw as f64 / width as f64).min(ih as f64 / height as f64);
                let round = |v: f64| match input.rounding {
                    Rounding::Nearest => v.round_ties_even(),
                    Rounding::Floor => v.floor(),
                };
                (
                    (round(width as f64 * r) as u32).clamp(1, iw),
                    (round(height as f64 * r) as u32).clamp(1, ih),
                )
            }
        };
        let (left, top) = match input.anchor {
            Anchor::Centre => ((iw - rw) / 2, (ih - rh) / 2),
            Anchor::TopLeft => (0, 0),
        };
        Self {
            orig_width: width,
            orig_height: height,
            resized_width: rw,
            resized_height: rh,
            left,
            top,
        }
    }

    /// Eq. P.2: an input-tensor point in original image pixels.
    pub fn to_original(&self, x_in: f32, y_in: f32) -> (f32, f32) {
        let sx = self.orig_width as f32 / self.resized_width as f32;
        let sy = self.orig_height as f32 / self.resized_height as f32;
        (
            (x_in - self.left as f32) * sx,
            (y_in - self.top as f32) * sy,
        )
    }

    /// A box in input pixels mapped to original pixels and clamped to the image.
    pub fn box_to_original(&self, b: &BBox) -> BBox {
        let (x0, y0) = self.to_original(b.x0, b.y0);
        let (x1, y1) = self.to_original(b.x1, b.y1);
        BBox::new(x0, y0, x1, y1).clamped(self.orig_width, self.orig_height)
    }
}

/// Per-channel lookup of Eq. P.1 for every 8-bit value, in the model's channel order.
fn lookup_tables(input: &InputSpec) -> [[f32; 256]; 3] {
    let mut lut = [[0.0f32; 256]; 3];
    for (c, table) in lut.iter_mut().enumerate() {
        for (v, out) in table.iter_mut().enumerate() {
            *out = normalise(v as f32, c, input);
        }
    }
    lut
}

/// Eq. P.1: `scale * (value - mean[c]) / std[c]`, evaluated in this order in `f32`
/// (the Python references compute `(x - mean) / std * scale` the same way).
#[inline]
fn normalise(value: f32, channel: usize, input: &InputSpec) -> f32 {
    (value - input.mean[channel]) / input.std[channel] * input.scale
}

/// An image already at the input size (`input.width x input.height`) as a tensor:
/// channel order, Eq. P.1 and layout applied. Pixels where `valid` is false (the
/// letterbox padding) get the pad value.
fn image_to_tensor(img: &RgbImage, lb: &Letterbox, input: &InputSpec) -> Tensor {
    let (w, h) = (input.width as usize, input.height as usize);
    let lut = lookup_tables(input);
    let order: [usize; 3] = match input.channels {
        ChannelOrder::Rgb => [0, 1, 2],
        ChannelOrder::Bgr => [2, 1, 0],
    };
    let pad: [f32; 3] = std::array::from_fn(|c| normalise(input.pad, c, input));
    let mut data = vec![0.0f32; 3 * w * h];
    let (x0, y0) = (lb.left as usize, lb.top as usize);
    let (x1, y1) = (
        x0 + lb.resized_width as usize,
        y0 + lb.resized_height as usize,
    );
    for y in 0..h {
        let inside_row = y >= y0 && y < y1;
        for x in 0..w {
            let px = if inside_row && x >= x0 && x < x1 {
                let p = img.get((x - x0) as u32, (y - y0) as u32);
                std::array::from_fn(|c| lut[c][p[order[c]] as usize])
            } else {
                pad
            };
            match input.layout {
                Layout::Nchw => {
                    for (c, v) in px.iter().enumerate() {
                        data[c * w * h + y * w + x] = *v;
                    }
                }
                Layout::Nhwc => data[(y * w + x) * 3..(y * w + x) * 3 + 3].copy_from_slice(&px),
            }
        }
    }
    Tensor::from_parts(input.shape().to_vec(), data)
}

/// Preprocesses `img` for a model with input `input`: resize (stretch or letterbox, see
/// [`Letterbox::new`]) with OpenCV-exact bilinear interpolation, then channel order,
/// normalisation (Eq. P.1) and layout. Returns the tensor and the geometry needed to
/// map outputs back to `img`'s pixels.
pub fn prepare(img: &RgbImage, input: &InputSpec) -> (Tensor, Letterbox) {
    let lb = Letterbox::new(img.width(), img.height(), input);
    let resized = resize_bilinear(img, lb.resized_width, lb.resized_height);
    (image_to_tensor(&resized, &lb, input), lb)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn letterbox_spec(anchor: Anchor, rounding: Rounding) -> InputSpec {
        InputSpec {
            width: 416,
            height: 416,
            anchor,
            rounding,
            ..InputSpec::default()
        }
    }

    #[test]
    fn letterbox_geometry_follows_each_convention() {
        // 640x449 into 416: r = 0.65, 449 * 0.65 = 291.85.
        let yolox = Letterbox::new(640, 449, &letterbox_spec(Anchor::TopLeft, Rounding::Floor));
        assert_eq!((yolox.resized_width, yolox.resized_height), (416, 291));
        assert_eq!((yolox.left, yolox.top), (0, 0));
        let ultra = Letterbox::new(640, 449, &letterbox_spec(Anchor::Centre, Rounding::Nearest));
        assert_eq!((ultra.resized_width, ultra.resized_height), (416, 292));
        // (416 - 292) / 2 = 62 rows above, 62 below.
        assert_eq!((ultra.left, ultra.top), (0, 62));
        // Eq. P.2 maps the padded image's corners to the original corners exactly.
        assert_eq!(ultra.to_original(0.0, 62.0), (0.0, 0.0));
        assert_eq!(ultra.to_original(416.0, 354.0), (640.0, 449.0));
    }

    #[test]
    fn tensor_layout_order_and_normalisation() {
        // A 2x1 image stretched to 2x1: no resampling, so values are exact.
        let img = RgbImage::from_vec(2, 1, vec![[10, 20, 30], [40, 50, 60]]).unwrap();
        let mut spec = InputSpec {
            width: 2,
            height: 1,
            resize: ResizeMode::Stretch,
            channels: ChannelOrder::Bgr,
            scale: 1.0,
            mean: [1.0, 2.0, 3.0],
            std: [1.0, 2.0, 4.0],
            ..InputSpec::default()
        };
        let (t, _) = prepare(&img, &spec);
        assert_eq!(t.shape(), &[1, 3, 1, 2]);
        // Channel 0 is blue: (30 - 1) / 1, (60 - 1) / 1; channel 2 is red: (10 - 3) / 4.
        assert_eq!(t.data(), &[29.0, 59.0, 9.0, 24.0, 1.75, 9.25]);
        spec.layout = Layout::Nhwc;
        spec.channels = ChannelOrder::Rgb;
        spec.mean = [127.5; 3];
        spec.std = [1.0; 3];
        spec.scale = 1.0 / 127.5;
        let (t, _) = prepare(&img, &spec);
        assert_eq!(t.shape(), &[1, 1, 2, 3]);
        let want = [10.0f32, 20.0, 30.0, 40.0, 50.0, 60.0].map(|v| (v - 127.5) / 127.5);
        for (a, b) in t.data().iter().zip(want) {
            // Same operations in another order: within 2 ulp of 1.0.
            assert!((a - b).abs() <= 2.0 * f32::EPSILON, "{a} vs {b}");
        }
    }

    #[test]
    fn letterbox_padding_gets_the_pad_value() {
        let img = RgbImage::filled(4, 2, [255, 255, 255]);
        let spec = InputSpec {
            width: 4,
            height: 4,
            scale: 1.0,
            ..InputSpec::default()
        };
        let (t, lb) = prepare(&img, &spec);
        assert_eq!((lb.top, lb.resized_height), (1, 2));
        // Row 0 is padding (114), rows 1-2 the image, row 3 padding again.
        let red = &t.data()[0..16];
        assert_eq!(&red[0..4], &[114.0; 4]);
        assert_eq!(&red[4..12], &[255.0; 8]);
        assert_eq!(&red[12..16], &[114.0; 4]);
    }
}
