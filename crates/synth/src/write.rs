//! Writing a synthetic cell to a folder that the dataset readers take as a 3DMatch
//! sequence, plus `cell.json`, `ontology.json` and the exact truth under `truth/`.
//!
//! The whole folder is written by `semcell_io::atomic_dir`: under a temporary sibling
//! name, then renamed into place, so a failed run leaves nothing half-written.

use std::io::Write;
use std::path::{Path, PathBuf};

use semcell_core::ClassTable;
use semcell_io::coco::{self, Annotation, Category, Dataset, ImageInfo, Rle, Segmentation};
use serde_json::{json, Value};

use super::{frame_name, ObjectKind, SynthCell, SynthError};

/// `cell.json`'s `format` field.
pub const CELL_FORMAT: &str = "semcell-synth";
/// `cell.json`'s `version` field; bumped when the layout changes.
pub const CELL_VERSION: u32 = 1;

impl SynthCell {
    /// Writes the cell into `dir`. An existing non-empty `dir` is replaced only when it
    /// holds a previous synthetic cell and `replace` is true.
    pub fn write(&self, dir: impl AsRef<Path>, replace: bool) -> Result<(), SynthError> {
        let dir = dir.as_ref();
        check_output(dir, replace)?;
        semcell_io::atomic_dir(dir, |tmp| self.write_into(tmp))?;
        tracing::info!(?dir, frames = self.frames.len(), "synthetic cell written");
        Ok(())
    }

    pub(crate) fn write_into(&self, dir: &Path) -> Result<(), SynthError> {
        let truth = dir.join("truth");
        std::fs::create_dir_all(&truth).map_err(|source| SynthError::Write {
            path: truth.clone(),
            source,
        })?;
        let k = self.config.intrinsics();
        semcell_io::write_intrinsics_txt(dir.join("camera-intrinsics.txt"), &k)?;
        semcell_io::write_intrinsics_json(dir.join("intrinsics.json"), &k)?;
        write_text(&dir.join("ontology.json"), &self.ontology.to_json_string())?;
        let mut frames_truth = Vec::new();
        for (i, f) in self.frames.iter().enumerate() {
            let name = frame_name(i);
            let base = dir.join(&name);
            semcell_io::write_color_png(with_suffix(&base, ".color.png"), &f.frame.color)?;
            semcell_io::write_depth_png(with_suffix(&base, ".depth.png"), &f.frame.depth)?;
            semcell_io::write_pose_txt(with_suffix(&base, ".pose.txt"), &f.world_from_camera())?;
            let tbase = truth.join(&name);
            semcell_io::write_labels_png(with_suffix(&tbase, ".class.png"), &f.class_labels)?;
            semcell_io::write_labels_png(with_suffix(&tbase, ".instance.png"), &f.instance_labels)?;
            semcell_io::write_color_png(
                with_suffix(&tbase, ".class-preview.png"),
                &f.class_labels.map(ClassTable::color),
            )?;
            frames_truth.push(json!({
                "name": name,
                "world_from_camera": f.world_from_camera().to_rows(),
                "visible": f.visible,
            }));
        }
        write_json(&truth.join("objects.json"), &json!(self.objects))?;
        write_json(&truth.join("frames.json"), &Value::Array(frames_truth))?;
        let coco_path = truth.join("coco.json");
        coco::write_dataset(&coco_path, &self.coco()).map_err(|e| SynthError::Encode {
            path: coco_path.clone(),
            message: e.to_string(),
        })?;
        write_json(&dir.join("cell.json"), &self.manifest())?;
        Ok(())
    }

    /// The manifest: format, version, effective config, intrinsics, classes and files.
    pub fn manifest(&self) -> Value {
        let classes: Vec<Value> = self
            .classes
            .iter()
            .map(|(id, name)| json!({"id": id, "name": name, "kind": class_kind(name)}))
            .collect();
        let frames: Vec<Value> = (0..self.frames.len())
            .map(|i| {
                let n = frame_name(i);
                json!({
                    "name": n,
                    "color": format!("{n}.color.png"),
                    "depth": format!("{n}.depth.png"),
                    "pose": format!("{n}.pose.txt"),
                    "class_labels": format!("truth/{n}.class.png"),
                    "instance_labels": format!("truth/{n}.instance.png"),
                })
            })
            .collect();
        json!({
            "format": CELL_FORMAT,
            "version": CELL_VERSION,
            "layout": "3dmatch",
            "config": self.config,
            "depth_scale": self.config.depth_scale,
            "intrinsics": self.config.intrinsics(),
            "world_frame": "z up, floor at z = 0, metres",
            "pose_json": "poses in truth/objects.json are {rotation: 3x3 column-major, \
                translation}; world_from_camera in truth/frames.json is a row-major 4x4",
            "classes": classes,
            "ontology": "ontology.json",
            "frames": frames,
            "truth": {
                "objects": "truth/objects.json",
                "frames": "truth/frames.json",
                "coco": "truth/coco.json",
            },
        })
    }

    /// COCO instances of every view: one image per frame (`file_name` the colour PNG),
    /// one category per class (id = class id), and one annotation per visible table,
    /// shelf, chair or tool (floor and walls are left out) with its exact mask as
    /// compressed RLE, its mask area and its box (the mask's bounds).
    pub fn coco(&self) -> Dataset {
        let categories = self
            .classes
            .iter()
            .filter(|(_, name)| class_kind(name) != "structure")
            .map(|(id, name)| Category {
                id: id as i64,
                name: name.to_string(),
                supercategory: Some(class_kind(name).to_string()),
                extra: Default::default(),
            })
            .collect();
        let mut images = Vec::new();
        let mut annotations = Vec::new();
        for (i, f) in self.frames.iter().enumerate() {
            let image_id = i as i64 + 1;
            images.push(ImageInfo {
                id: image_id,
                width: Some(f.frame.color.width()),
                height: Some(f.frame.color.height()),
                file_name: format!("{}.color.png", frame_name(i)),
                extra: Default::default(),
            });
            for v in &f.visible {
                let structure = self
                    .object(v.id)
                    .is_none_or(|o| o.kind == ObjectKind::Structure);
                if structure {
                    continue;
                }
                let rle = Rle::from_mask(&f.instance_mask(v.id));
                let b = v.bbox;
                annotations.push(Annotation {
                    id: annotations.len() as i64 + 1,
                    image_id,
                    category_id: v.class_id as i64,
                    segmentation: Some(Segmentation::from_rle(&rle)),
                    area: Some(v.pixels as f64),
                    bbox: Some([
                        b.x0 as f64,
                        b.y0 as f64,
                        (b.x1 - b.x0) as f64,
                        (b.y1 - b.y0) as f64,
                    ]),
                    iscrowd: Some(false),
                    extra: [("instance_id".to_string(), json!(v.id))]
                        .into_iter()
                        .collect(),
                });
            }
        }
        Dataset {
            info: Some(
                json!({"description": "semcell synthetic work cell", "seed": self.config.seed}),
            ),
            licenses: None,
            images,
            annotations,
            categories,
        }
    }
}

/// "structure", "static" or "dynamic" for a class of the synthetic class table.
fn class_kind(name: &str) -> &'static str {
    match name {
        "floor" | "wall" => "structure",
        super::TABLE | super::SHELF | super::CHAIR => "static",
        _ => "dynamic",
    }
}

fn with_suffix(base: &Path, suffix: &str) -> PathBuf {
    let mut s = base.as_os_str().to_owned();
    s.push(suffix);
    PathBuf::from(s)
}

fn write_text(path: &Path, text: &str) -> Result<(), SynthError> {
    Ok(semcell_io::atomic_write(path, |w| {
        w.write_all(text.as_bytes())
    })?)
}

pub(crate) fn write_json(path: &Path, value: &Value) -> Result<(), SynthError> {
    let mut text = serde_json::to_string_pretty(value).map_err(|e| SynthError::Encode {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    text.push('\n');
    write_text(path, &text)
}

/// Refuses a non-empty `dir` unless it holds a previous synthetic cell and `replace`
/// is true.
pub(crate) fn check_output(dir: &Path, replace: bool) -> Result<(), SynthError> {
    let occupied = std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_some());
    let is_cell = dir.join("cell.json").is_file();
    match (occupied, is_cell, replace) {
        (true, false, _) => Err(SynthError::OutputNotEmpty {
            path: dir.to_path_buf(),
        }),
        (true, true, false) => Err(SynthError::OutputIsCell {
            path: dir.to_path_buf(),
        }),
        _ => Ok(()),
    }
}
