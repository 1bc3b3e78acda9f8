//! The layers of a Darknet network, as [`super::parse`] types them from a `.cfg`.

/// A layer activation (Darknet `activations.c`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Activation {
    /// Identity.
    Linear,
    /// `x > 0 ? x : 0.1 x`.
    Leaky,
    /// `max(x, 0)`.
    Relu,
    /// `1 / (1 + exp(-x))`.
    Logistic,
    /// `x * tanh(softplus(x))`.
    Mish,
    /// `x * logistic(x)`.
    Swish,
}

/// One `[convolutional]` section.
#[derive(Debug, Clone, PartialEq)]
pub struct Conv {
    /// Output channels.
    pub filters: usize,
    /// Square kernel side.
    pub size: usize,
    /// Stride, both axes.
    pub stride: usize,
    /// Symmetric zero padding: `size / 2` when `pad=1`, else `padding`.
    pub padding: usize,
    /// Channel groups (depthwise when equal to the input channels).
    pub groups: usize,
    /// Whether the layer has batch normalisation (no bias in the kernel then).
    pub batch_normalize: bool,
    /// Activation after the (normalised) convolution.
    pub activation: Activation,
}

/// One `[yolo]` section.
#[derive(Debug, Clone, PartialEq)]
pub struct Yolo {
    /// Indices into `anchors` of this head's anchors.
    pub mask: Vec<usize>,
    /// All anchors of the network `(w, h)` in input pixels.
    pub anchors: Vec<[f32; 2]>,
    /// Classes.
    pub classes: usize,
    /// Box centre scale (`scale_x_y`, 1 by default).
    pub scale_x_y: f32,
    /// Whether the head uses YOLOv4-CSP/scaled-YOLOv4 box coordinates (`new_coords=1`).
    pub new_coords: bool,
}

/// A layer of the network; indices in `route`/`shortcut` are absolute (already resolved).
#[derive(Debug, Clone, PartialEq)]
pub enum Layer {
    /// `[convolutional]`.
    Conv(Conv),
    /// `[maxpool]`: total padding `padding` (Darknet default `size - 1`), split
    /// `padding / 2` left/top and the rest right/bottom (`maxpool_layer.c`).
    MaxPool {
        /// Window side.
        size: usize,
        /// Stride.
        stride: usize,
        /// Total padding per axis.
        padding: usize,
    },
    /// `[route]`: concatenation over channels of the `group_id`-th of `groups` channel
    /// groups of each layer.
    Route {
        /// Absolute layer indices.
        layers: Vec<usize>,
        /// Channel groups per input (1: the whole input).
        groups: usize,
        /// Which group.
        group_id: usize,
    },
    /// `[shortcut]`: previous layer + layer `from`, then `activation`.
    Shortcut {
        /// Absolute layer index.
        from: usize,
        /// Activation after the sum.
        activation: Activation,
    },
    /// `[upsample]`: nearest-neighbour by an integer `stride`, times `scale`.
    Upsample {
        /// Factor.
        stride: usize,
        /// Multiplier of the output (Darknet `scale`, 1 by default).
        scale: f32,
    },
    /// `[dropout]`: identity at inference.
    Dropout,
    /// `[yolo]`: a detection head reading the previous layer's raw output.
    Yolo(Yolo),
}

/// A parsed network: the `[net]` input and the layers in file order, each with the
/// 1-based line of its section header.
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    /// Input width in pixels.
    pub width: usize,
    /// Input height in pixels.
    pub height: usize,
    /// Input channels.
    pub channels: usize,
    /// `[net] letter_box=1`: images are letterboxed (centred, grey 0.5 padding), not
    /// stretched.
    pub letter_box: bool,
    /// `(layer, line)`.
    pub layers: Vec<(Layer, usize)>,
}
