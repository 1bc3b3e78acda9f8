//! `semcell models import-darknet`: a Darknet `.cfg` + `.weights` becomes a normal
//! semcell model, `DIR/NAME.onnx` + `DIR/NAME.toml` (spec) + `DIR/NAME.txt` (labels).
//! The graph comes from [`semcell_onnx::darknet`]; its outputs are the raw tensors
//! feeding each `[yolo]` layer, which the `darknet` decoder reads.
//!
//! The network is converted in memory first; each file is then written under a
//! temporary name and renamed (`semcell_io::atomic_write`), the spec last, so a failed
//! import leaves no model behind.

use std::path::{Path, PathBuf};

use semcell_onnx::darknet::{import_files, ImportConfig, Imported};

use crate::decode::{DarknetHead, DecoderSpec};
use crate::labels::read_labels;
use crate::spec::{Anchor, InputSpec, ModelSpec, ResizeMode, Thresholds};
use crate::PerceptionError;

/// What an import wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct DarknetImport {
    /// Model name (the cfg's file stem unless given).
    pub name: String,
    /// The ONNX file.
    pub onnx: PathBuf,
    /// The spec.
    pub spec: PathBuf,
    /// The label file.
    pub labels: PathBuf,
    /// The spec as written.
    pub model_spec: ModelSpec,
    /// Layers in the cfg, nodes in the graph.
    pub layers: usize,
    /// Nodes in the ONNX graph.
    pub nodes: usize,
}

/// Options of [`import_darknet`].
#[derive(Debug, Clone, Default)]
pub struct DarknetImportOptions {
    /// Class names, one a line (Darknet's `.names`); `class_0`, ... when absent.
    pub names: Option<PathBuf>,
    /// Model name; the cfg's file stem when absent.
    pub name: Option<String>,
    /// Graph options (input name, BN epsilon, input size).
    pub graph: ImportConfig,
}

/// Converts `cfg` + `weights` and writes the model into `out_dir` (created if needed).
pub fn import_darknet(
    cfg: &Path,
    weights: &Path,
    out_dir: &Path,
    options: &DarknetImportOptions,
) -> Result<DarknetImport, PerceptionError> {
    let imported = import_files(cfg, weights, &options.graph)?;
    let classes = imported.heads[0].yolo.classes;
    if let Some(h) = imported.heads.iter().find(|h| h.yolo.classes != classes) {
        return Err(PerceptionError::Spec {
            path: cfg.to_path_buf(),
            message: format!(
                "[yolo] layer {} has {} classes, the first head {classes}",
                h.layer, h.yolo.classes
            ),
        });
    }
    let labels = match &options.names {
        Some(path) => {
            let names = read_labels(path)?;
            if names.len() != classes {
                return Err(PerceptionError::Spec {
                    path: path.clone(),
                    message: format!("{} names for a network of {classes} classes", names.len()),
                });
            }
            names
        }
        None => (0..classes).map(|i| format!("class_{i}")).collect(),
    };
    let name = match &options.name {
        Some(n) => n.clone(),
        None => cfg
            .file_stem()
            .and_then(|s| s.to_str())
            .filter(|s| !s.is_empty())
            .ok_or_else(|| PerceptionError::Spec {
                path: cfg.to_path_buf(),
                message: "no file name to name the model after (give a name)".into(),
            })?
            .to_string(),
    };
    let spec = spec_for(&imported, &name, cfg);
    let spec_text = toml::to_string(&spec).map_err(|e| PerceptionError::Spec {
        path: cfg.to_path_buf(),
        message: format!("cannot write the spec: {e}"),
    })?;
    std::fs::create_dir_all(out_dir).map_err(|e| PerceptionError::io(out_dir, e))?;
    let onnx = out_dir.join(&spec.file);
    let labels_path = out_dir.join(&spec.labels);
    let spec_path = out_dir.join(format!("{name}.toml"));
    let bytes = imported.model.to_bytes();
    write(&onnx, &bytes)?;
    write(&labels_path, (labels.join("\n") + "\n").as_bytes())?;
    let header = format!(
        "# Imported from {} + {} by `semcell models import-darknet`.\n",
        cfg.display(),
        weights.display()
    );
    write(&spec_path, (header + &spec_text).as_bytes())?;
    Ok(DarknetImport {
        name,
        onnx,
        spec: spec_path,
        labels: labels_path,
        model_spec: spec,
        layers: imported.network.layers.len(),
        nodes: imported.model.0.graph.as_ref().map_or(0, |g| g.node.len()),
    })
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), PerceptionError> {
    semcell_io::atomic_write(path, |w| std::io::Write::write_all(w, bytes)).map_err(|e| {
        PerceptionError::Spec {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    })
}

/// The spec of an imported network: Darknet's preprocessing (RGB / 255, stretched, or
/// letterboxed with grey 0.5 when `letter_box=1`), the `darknet` decoder over every
/// head, Darknet's detector thresholds (0.25, NMS 0.45).
fn spec_for(imported: &Imported, name: &str, cfg: &Path) -> ModelSpec {
    let net = &imported.network;
    let first = &imported.heads[0].yolo;
    let heads = imported
        .heads
        .iter()
        .map(|h| DarknetHead {
            output: h.output.clone(),
            mask: h.yolo.mask.clone(),
            scale_x_y: (h.yolo.scale_x_y != first.scale_x_y).then_some(h.yolo.scale_x_y),
            new_coords: h.yolo.new_coords,
        })
        .collect();
    let mut input = InputSpec {
        name: imported_input_name(imported),
        width: net.width as u32,
        height: net.height as u32,
        scale: 1.0 / 255.0,
        resize: ResizeMode::Stretch,
        ..InputSpec::default()
    };
    if net.letter_box {
        input.resize = ResizeMode::Letterbox;
        input.anchor = Anchor::Centre;
        input.pad = 127.5;
    }
    ModelSpec {
        description: format!(
            "{name} (Darknet {}, {} classes, {}x{})",
            cfg.file_name().and_then(|s| s.to_str()).unwrap_or("cfg"),
            first.classes,
            net.width,
            net.height
        ),
        license: "as the Darknet weights".into(),
        file: PathBuf::from(format!("{name}.onnx")),
        labels: PathBuf::from(format!("{name}.txt")),
        input,
        decoder: Some(DecoderSpec::Darknet {
            heads,
            anchors: first.anchors.clone(),
            scale_x_y: first.scale_x_y,
        }),
        thresholds: Thresholds::default(),
        ..ModelSpec::default()
    }
}

fn imported_input_name(imported: &Imported) -> String {
    imported
        .model
        .0
        .graph
        .as_ref()
        .and_then(|g| g.input.first())
        .and_then(|i| i.name.clone())
        .unwrap_or_default()
}
