//! Darknet networks (`.cfg` + `.weights`) as ONNX graphs whose outputs are the raw
//! tensors feeding each `[yolo]` layer (`yolo0`, `yolo1`, ... in file order), as
//! `[1, anchors * (5 + classes), grid_h, grid_w]`.
//!
//! Supported: `[convolutional]` (groups, batch normalisation folded into the kernel by
//! Eq. D.1; activations linear, leaky, relu, logistic, mish, swish), `[maxpool]`
//! (Darknet's asymmetric padding), `[route]` (absolute and relative layers,
//! `groups`/`group_id` as Slice), `[shortcut]`, `[upsample]` (Resize nearest),
//! `[dropout]` (identity) and `[yolo]`. OpenCV's reader (`cv2.dnn.readNetFromDarknet`)
//! is the reference the tests compare with.

mod cfg;
mod graph;
mod layers;
mod weights;

use std::path::{Path, PathBuf};

pub use cfg::parse;
pub use layers::{Activation, Conv, Layer, Network, Yolo};
pub use weights::{Header, WeightsReader};

use crate::Model;

/// What can go wrong reading a Darknet network.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DarknetError {
    /// A `.cfg` problem at a line (1-based).
    #[error("{path}:{line}: {message}", path = path.display())]
    Cfg {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A `.weights` problem (truncated, too long, bad header).
    #[error("{path}: {message}", path = path.display())]
    Weights {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// Import options.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportConfig {
    /// Name of the graph input (`[1, channels, height, width]`, RGB in `[0, 1]`).
    pub input_name: String,
    /// Batch-normalisation epsilon inside the square root (Eq. D.1). Default `1e-6`:
    /// Darknet's CPU `normalize_cpu` adds `.000001f` and OpenCV's importer uses `1e-6`
    /// inside the root (its GPU kernels and `fuse_conv_batchnorm` use `.00001f`).
    pub bn_epsilon: f32,
    /// Replaces `[net]` width and height (Darknet's networks are fully convolutional;
    /// each must stay a multiple of the total stride, 32 for YOLO).
    pub input_size: Option<(usize, usize)>,
}

impl Default for ImportConfig {
    fn default() -> Self {
        Self {
            input_name: "input".into(),
            bn_epsilon: 1e-6,
            input_size: None,
        }
    }
}

/// One `[yolo]` head of an imported network.
#[derive(Debug, Clone, PartialEq)]
pub struct Head {
    /// Graph output name (`yolo0`, ...).
    pub output: String,
    /// Index of the `[yolo]` layer in the cfg (0-based, `[net]` not counted).
    pub layer: usize,
    /// The head's parameters.
    pub yolo: Yolo,
    /// `(grid_h, grid_w)`.
    pub grid: (usize, usize),
}

/// An imported network.
#[derive(Debug, Clone)]
pub struct Imported {
    /// The ONNX model.
    pub model: Model,
    /// The parsed cfg (with the input size used).
    pub network: Network,
    /// The heads in file order.
    pub heads: Vec<Head>,
    /// The weights file's header.
    pub header: Header,
}

/// Imports a network from its cfg text and weights bytes; the paths only name the
/// files in errors. Fails unless every weight is used exactly once.
pub fn import(
    cfg_text: &str,
    cfg_path: &Path,
    weights: &[u8],
    weights_path: &Path,
    config: &ImportConfig,
) -> Result<Imported, DarknetError> {
    let mut network = parse(cfg_text, cfg_path)?;
    if let Some((w, h)) = config.input_size {
        network.width = w;
        network.height = h;
    }
    let mut reader = WeightsReader::new(weights, weights_path)?;
    let built = graph::build(&network, &mut reader, cfg_path, config)?;
    let header = reader.finish()?;
    Ok(Imported {
        model: built.graph.finish("semcell-onnx darknet import"),
        network,
        heads: built.heads,
        header,
    })
}

/// Reads both files and imports them; I/O errors name the file.
pub fn import_files(
    cfg_path: &Path,
    weights_path: &Path,
    config: &ImportConfig,
) -> Result<Imported, DarknetError> {
    let cfg_text = std::fs::read_to_string(cfg_path).map_err(|e| DarknetError::Cfg {
        path: cfg_path.to_path_buf(),
        line: 0,
        message: format!("cannot read: {e}"),
    })?;
    let weights = std::fs::read(weights_path).map_err(|e| DarknetError::Weights {
        path: weights_path.to_path_buf(),
        message: format!("cannot read: {e}"),
    })?;
    import(&cfg_text, cfg_path, &weights, weights_path, config)
}
