//! The `[input]` table of a spec: the input tensor and how an image becomes it.

use serde::{Deserialize, Serialize};

/// Memory layout of an image tensor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Layout {
    /// `[1, channels, height, width]`.
    #[default]
    Nchw,
    /// `[1, height, width, channels]`.
    Nhwc,
}

/// Channel order the model expects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ChannelOrder {
    /// Red, green, blue (PIL, ultralytics, Darknet).
    #[default]
    Rgb,
    /// Blue, green, red (OpenCV's `imread` order).
    Bgr,
}

/// How the image is brought to the input size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ResizeMode {
    /// Resize both axes independently to the input size (aspect ratio not kept).
    #[default]
    Stretch,
    /// Keep the aspect ratio, fill the rest with `pad`.
    Letterbox,
}

/// How a letterbox rounds the resized size `w * r`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Rounding {
    /// Round half to even (Python's `round`, as ultralytics does).
    #[default]
    Nearest,
    /// Truncate (Python's `int`, as YOLOX does).
    Floor,
}

/// Where the resized image sits inside a letterboxed input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Anchor {
    /// Image at the top-left corner, padding right and below (YOLOX).
    TopLeft,
    /// Image centred, padding split between both sides (ultralytics, NanoDet).
    #[default]
    Centre,
}

/// The input tensor and the preprocessing that produces it from an RGB image.
///
/// # Units
/// `pad`, `mean` and `std` are in 8-bit pixel units (0..255), in the model's channel
/// order. Each value fed to the model is `scale * (pixel - mean[c]) / std[c]` (Eq. P.1),
/// so "/255" is `scale = 1/255`, ImageNet is `mean = [123.675, 116.28, 103.53]`,
/// `std = [58.395, 57.12, 57.375]` (RGB), and "[-1, 1]" is `scale = 1/127.5`,
/// `mean = 127.5`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InputSpec {
    /// Input tensor name; empty means the model's first input.
    pub name: String,
    /// Input width in pixels.
    pub width: u32,
    /// Input height in pixels.
    pub height: u32,
    /// Tensor layout.
    pub layout: Layout,
    /// Channel order.
    pub channels: ChannelOrder,
    /// Stretch or letterbox.
    pub resize: ResizeMode,
    /// Placement of the image in a letterbox.
    pub anchor: Anchor,
    /// Rounding of the letterboxed image size.
    pub rounding: Rounding,
    /// Letterbox fill value (8-bit units, before normalisation).
    pub pad: f32,
    /// Multiplier applied after subtracting the mean and dividing by the std (Eq. P.1).
    pub scale: f32,
    /// Per-channel mean, model channel order, 8-bit units.
    pub mean: [f32; 3],
    /// Per-channel standard deviation, model channel order, 8-bit units.
    pub std: [f32; 3],
}

impl Default for InputSpec {
    fn default() -> Self {
        Self {
            name: String::new(),
            width: 640,
            height: 640,
            layout: Layout::Nchw,
            channels: ChannelOrder::Rgb,
            resize: ResizeMode::Letterbox,
            anchor: Anchor::Centre,
            rounding: Rounding::Nearest,
            pad: 114.0,
            scale: 1.0 / 255.0,
            mean: [0.0; 3],
            std: [1.0; 3],
        }
    }
}

impl InputSpec {
    /// The tensor shape this spec produces: `[1, 3, h, w]` or `[1, h, w, 3]`.
    pub fn shape(&self) -> [usize; 4] {
        let (w, h) = (self.width as usize, self.height as usize);
        match self.layout {
            Layout::Nchw => [1, 3, h, w],
            Layout::Nhwc => [1, h, w, 3],
        }
    }
}
