//! ultralytics YOLO datasets: `data.yaml` (`path`, `train`, `val`, `test`, `nc`,
//! `names`; see [`super::yaml`]), `SPLIT/images/` beside `SPLIT/labels/` (a label's
//! path is its image's with the last `images` folder replaced by `labels`); a line is
//! a box `class cx cy w h` or a polygon `class x1 y1 x2 y2 ...` ([`super::yolo`]).

use std::path::{Path, PathBuf};

use super::yaml::{self, Value};
use super::{yolo, LabelSet, Problems, ReadOptions};
use crate::{IoError, Result};

/// Reads an ultralytics dataset: the folder holding `data.yaml` (or the file).
pub fn read(input: &Path, options: &ReadOptions, problems: &mut Problems) -> Result<LabelSet> {
    let yaml_file = if input.is_dir() {
        ["data.yaml", "data.yml", "dataset.yaml"]
            .iter()
            .map(|n| input.join(n))
            .find(|p| p.is_file())
            .ok_or_else(|| IoError::invalid(input, "no data.yaml in this folder"))?
    } else {
        input.to_path_buf()
    };
    let text = std::fs::read_to_string(&yaml_file).map_err(|e| IoError::os(&yaml_file, e))?;
    let pairs = yaml::parse(&yaml_file, &text)?;
    let get = |k: &str| {
        pairs
            .iter()
            .find(|(key, _)| key == k)
            .map(|(_, v)| v.clone())
    };
    let names = match get("names") {
        Some(Value::List(names)) => names,
        _ => return Err(IoError::invalid(&yaml_file, "no `names` list")),
    };
    if let Some(Value::Scalar(nc)) = get("nc") {
        if nc.parse::<usize>().ok() != Some(names.len()) {
            return Err(IoError::invalid(
                &yaml_file,
                format!("nc is {nc} but names has {} entries", names.len()),
            ));
        }
    }
    let classes = options.classes.clone().unwrap_or(names);
    let dir = yaml_file.parent().unwrap_or(Path::new(".")).to_path_buf();
    let base = match get("path") {
        Some(Value::Scalar(p)) => dir.join(p),
        _ => dir.clone(),
    };
    let mut set = LabelSet::new(classes);
    for (key, split) in [("train", "train"), ("val", "valid"), ("test", "test")] {
        let Some(Value::Scalar(rel)) = get(key) else {
            continue;
        };
        // roboflow writes `../train/images` for a folder beside data.yaml.
        let found = [base.join(&rel), base.join(rel.trim_start_matches("../"))]
            .into_iter()
            .find(|p| p.exists());
        let Some(images_dir) = found else {
            if key != "test" {
                problems.push(&yaml_file, None, format!("{key}: {rel:?} not found"));
            }
            continue;
        };
        let mut images = Vec::new();
        yolo::collect_images(&images_dir, &mut images)?;
        for file in images {
            let label = label_path(&file);
            if let Some(mut image) =
                yolo::read_image(&file, &label, set.classes.len(), true, problems)
            {
                image.split = Some(split.to_string());
                set.images.push(image);
            }
        }
    }
    Ok(set)
}

/// The label file of an ultralytics image: the last `images` folder of its path
/// replaced by `labels`, extension `.txt`.
pub fn label_path(image: &Path) -> PathBuf {
    let parts: Vec<_> = image.components().collect();
    let at = parts.iter().rposition(|c| c.as_os_str() == "images");
    let mut out = PathBuf::new();
    for (i, c) in parts.iter().enumerate() {
        if Some(i) == at {
            out.push("labels");
        } else {
            out.push(c.as_os_str());
        }
    }
    out.with_extension("txt")
}

/// Writes `set` as an ultralytics dataset: `data.yaml` and `SPLIT/images`,
/// `SPLIT/labels` (images without a split go to `train`), polygons where the objects
/// have drawn shapes.
pub fn write(set: &LabelSet, dir: &Path) -> Result<()> {
    let mut splits: Vec<String> = Vec::new();
    for image in &set.images {
        let split = image.split.clone().unwrap_or_else(|| "train".into());
        super::copy_image(image, dir, &format!("{split}/images/{}", image.file_name()))?;
        super::make_dir(&dir.join(&split).join("labels"))?;
        super::write_text(
            &dir.join(format!("{split}/labels/{}.txt", image.stem())),
            &yolo::label_text(image, true),
        )?;
        if !splits.contains(&split) {
            splits.push(split);
        }
    }
    let mut text = String::from("path: .\n");
    for (split, key) in split_keys(&splits).map_err(|m| IoError::invalid(dir, m))? {
        text.push_str(&format!("{key}: {split}/images\n"));
    }
    let names: Vec<String> = set.classes.iter().map(|c| yaml::quote(c)).collect();
    text.push_str(&format!(
        "nc: {}\nnames: [{}]\n",
        set.classes.len(),
        names.join(", ")
    ));
    super::write_text(&dir.join("data.yaml"), &text)
}

/// The `data.yaml` key of each split: `train`, `val` (`valid`, `val`) and `test` by
/// name, other names the first free key in that order; more than three splits do not
/// fit ultralytics' file.
fn split_keys(splits: &[String]) -> std::result::Result<Vec<(&str, &'static str)>, String> {
    let by_name = |s: &str| match s {
        "train" => Some("train"),
        "valid" | "val" => Some("val"),
        "test" => Some("test"),
        _ => None,
    };
    let mut used: Vec<&'static str> = splits.iter().filter_map(|s| by_name(s)).collect();
    let mut out = Vec::new();
    for split in splits {
        let key = match by_name(split) {
            Some(k) => k,
            None => {
                let free = ["train", "val", "test"]
                    .into_iter()
                    .find(|k| !used.contains(k));
                let k = free.ok_or_else(|| {
                    format!(
                        "ultralytics holds 3 splits (train, val, test); got {}",
                        splits.join(", ")
                    )
                })?;
                used.push(k);
                k
            }
        };
        out.push((split.as_str(), key));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_get_distinct_keys() {
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        let keys = |v: &[&str]| {
            split_keys(&s(v)).map(|k| k.into_iter().map(|(_, k)| k).collect::<Vec<_>>())
        };
        assert_eq!(keys(&["valid", "train"]).unwrap(), ["val", "train"]);
        assert_eq!(keys(&["a", "b", "test"]).unwrap(), ["train", "val", "test"]);
        assert!(keys(&["a", "b", "c", "d"])
            .unwrap_err()
            .contains("3 splits"));
    }
}
