//! Writing ONNX graphs without a runtime.
//!
//! - [`proto`]: the messages of onnx.proto that a writer needs, as prost structs with
//!   onnx.proto's field numbers.
//! - [`GraphBuilder`]: inputs, outputs, initializers and nodes, then a [`Model`] and its
//!   bytes.
//! - [`edit`]: reading a model back, pruning it to chosen tensors (a truncated
//!   network whose inner features are outputs), reading its float initializers.
//! - [`darknet`]: Darknet `.cfg` + `.weights` to ONNX (`semcell models import-darknet`).
//!
//! ```
//! use semcell_onnx::darknet::{import, ImportConfig};
//! use std::path::Path;
//! // One 1x1 convolution (bias 0.5, weight 2) feeding a one-anchor, one-class head.
//! let cfg = "[net]\nwidth=32\nheight=32\nchannels=1\n\
//!            [convolutional]\nfilters=6\nsize=1\nactivation=linear\n\
//!            [yolo]\nmask=0\nanchors=4,4\nclasses=1\n";
//! let mut weights: Vec<u8> = [0i32, 2, 0].iter().flat_map(|v| v.to_le_bytes()).collect();
//! weights.extend(0u64.to_le_bytes());
//! for v in [0.5f32; 6].iter().chain([2.0f32; 6].iter()) {
//!     weights.extend(v.to_le_bytes());
//! }
//! let net = import(cfg, Path::new("a.cfg"), &weights, Path::new("a.weights"), &ImportConfig::default()).unwrap();
//! assert_eq!(net.heads[0].output, "yolo0");
//! assert_eq!(net.heads[0].grid, (32, 32));
//! // One weight too many is an error naming the file.
//! weights.extend(1.0f32.to_le_bytes());
//! let err = import(cfg, Path::new("a.cfg"), &weights, Path::new("a.weights"), &ImportConfig::default());
//! assert!(err.unwrap_err().to_string().starts_with("a.weights: wrong weight count"));
//! ```

mod builder;
pub mod darknet;
pub mod edit;
pub mod proto;

pub use builder::{value_info, Attr, GraphBuilder, Model, IR_VERSION, OPSET};
