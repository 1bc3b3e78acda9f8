//! Darknet `.cfg` files: `[section]` headers and `key=value` lines, parsed as Darknet's
//! `read_cfg` does (all spaces removed, `#` and `;` lines are comments), then typed into
//! [`Layer`]s with Darknet's defaults (AlexeyAB/darknet `src/parser.c`).

use std::path::Path;

use super::layers::{Activation, Conv, Layer, Network, Yolo};
use super::DarknetError;

/// The largest integer option accepted (2^20: far above any real network's sizes).
const MAX_INT: usize = 1 << 20;

struct Section {
    name: String,
    line: usize,
    options: Vec<(String, String, usize)>,
}

impl Section {
    fn raw(&self, key: &str) -> Option<(&str, usize)> {
        self.options
            .iter()
            .rev()
            .find(|(k, _, _)| k == key)
            .map(|(_, v, l)| (v.as_str(), *l))
    }
}

/// Parses `.cfg` text; `path` only names the file in errors.
pub fn parse(text: &str, path: &Path) -> Result<Network, DarknetError> {
    let err = |line: usize, message: String| DarknetError::Cfg {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut sections: Vec<Section> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line: String = raw.chars().filter(|c| !c.is_whitespace()).collect();
        match line.chars().next() {
            None | Some('#') | Some(';') => {}
            Some('[') => {
                let name = line
                    .strip_prefix('[')
                    .and_then(|l| l.strip_suffix(']'))
                    .filter(|n| !n.is_empty())
                    .ok_or_else(|| err(line_no, format!("malformed section header {raw:?}")))?;
                sections.push(Section {
                    name: name.to_string(),
                    line: line_no,
                    options: Vec::new(),
                });
            }
            Some(_) => {
                let (k, v) = line
                    .split_once('=')
                    .filter(|(k, v)| !k.is_empty() && !v.is_empty())
                    .ok_or_else(|| err(line_no, format!("expected key=value, got {raw:?}")))?;
                let section = sections
                    .last_mut()
                    .ok_or_else(|| err(line_no, "option before the first [section]".into()))?;
                section.options.push((k.into(), v.into(), line_no));
            }
        }
    }
    let mut iter = sections.into_iter();
    let net = iter
        .next()
        .filter(|s| s.name == "net" || s.name == "network")
        .ok_or_else(|| err(1, "the first section must be [net]".into()))?;
    let o = Opts { s: &net, err: &err };
    let (width, height, channels) = (
        o.int("width", 0)?,
        o.int("height", 0)?,
        o.int("channels", 0)?,
    );
    if width == 0 || height == 0 || channels == 0 {
        return Err(err(
            net.line,
            "[net] needs width, height and channels > 0".into(),
        ));
    }
    let letter_box = o.int("letter_box", 0)? != 0;
    let mut layers = Vec::new();
    for s in iter {
        let index = layers.len();
        let layer = typed(&s, index, &err)?;
        layers.push((layer, s.line));
    }
    Ok(Network {
        width,
        height,
        channels,
        letter_box,
        layers,
    })
}

struct Opts<'a, F> {
    s: &'a Section,
    err: &'a F,
}

impl<F: Fn(usize, String) -> DarknetError> Opts<'_, F> {
    fn parse<T: std::str::FromStr>(&self, key: &str, default: T) -> Result<T, DarknetError> {
        match self.s.raw(key) {
            None => Ok(default),
            Some((v, line)) => v.parse().map_err(|_| {
                (self.err)(line, format!("[{}] {key}={v}: not a number", self.s.name))
            }),
        }
    }
    /// A non-negative integer up to [`MAX_INT`] (so shapes and weight counts cannot
    /// overflow).
    fn int(&self, key: &str, default: usize) -> Result<usize, DarknetError> {
        let v = self.parse(key, default)?;
        if v > MAX_INT {
            let line = self.s.raw(key).map_or(self.s.line, |(_, l)| l);
            return Err((self.err)(
                line,
                format!("[{}] {key}={v} is larger than {MAX_INT}", self.s.name),
            ));
        }
        Ok(v)
    }
    fn list<T: std::str::FromStr>(&self, key: &str) -> Result<Option<Vec<T>>, DarknetError> {
        let Some((v, line)) = self.s.raw(key) else {
            return Ok(None);
        };
        v.split(',')
            .filter(|p| !p.is_empty())
            .map(|p| {
                p.parse().map_err(|_| {
                    (self.err)(
                        line,
                        format!("[{}] {key}: {p:?} is not a number", self.s.name),
                    )
                })
            })
            .collect::<Result<Vec<T>, _>>()
            .map(Some)
    }
    fn activation(&self) -> Result<Activation, DarknetError> {
        let Some((v, line)) = self.s.raw("activation") else {
            return Ok(Activation::Linear);
        };
        Ok(match v {
            "linear" => Activation::Linear,
            "leaky" => Activation::Leaky,
            "relu" => Activation::Relu,
            "logistic" => Activation::Logistic,
            "mish" => Activation::Mish,
            "swish" => Activation::Swish,
            other => {
                return Err((self.err)(
                    line,
                    format!("[{}] unsupported activation {other:?}", self.s.name),
                ))
            }
        })
    }
    /// Fails on options whose non-default value changes the computation and that this
    /// importer does not implement.
    fn unsupported(&self, keys: &[(&str, &str)]) -> Result<(), DarknetError> {
        for (key, default) in keys {
            if let Some((v, line)) = self.s.raw(key) {
                if v != *default {
                    return Err((self.err)(
                        line,
                        format!("[{}] {key}={v} is not supported", self.s.name),
                    ));
                }
            }
        }
        Ok(())
    }
    /// A layer reference: negative is relative to `index`, else absolute; must be earlier.
    fn layer_ref(&self, v: i64, index: usize, line: usize) -> Result<usize, DarknetError> {
        let abs = if v < 0 { index as i64 + v } else { v };
        if abs < 0 || abs >= index as i64 {
            return Err((self.err)(
                line,
                format!(
                    "[{}] layer {v} (absolute {abs}) is not an earlier layer of layer {index}",
                    self.s.name
                ),
            ));
        }
        Ok(abs as usize)
    }
}

fn typed<F: Fn(usize, String) -> DarknetError>(
    s: &Section,
    index: usize,
    err: &F,
) -> Result<Layer, DarknetError> {
    let o = Opts { s, err };
    let positive = |key: &str, v: usize| -> Result<usize, DarknetError> {
        if v == 0 {
            let line = s.raw(key).map_or(s.line, |(_, l)| l);
            return Err(err(line, format!("[{}] {key} must be > 0", s.name)));
        }
        Ok(v)
    };
    Ok(match s.name.as_str() {
        "convolutional" | "conv" => {
            o.unsupported(&[
                ("dilation", "1"),
                ("flipped", "0"),
                ("xnor", "0"),
                ("binary", "0"),
                ("antialiasing", "0"),
                ("deform", "0"),
            ])?;
            let size = positive("size", o.int("size", 1)?)?;
            let pad = o.int("pad", 0)?;
            let padding = if pad != 0 {
                size / 2
            } else {
                o.int("padding", 0)?
            };
            Layer::Conv(Conv {
                filters: positive("filters", o.int("filters", 1)?)?,
                size,
                stride: positive("stride", o.int("stride", 1)?)?,
                padding,
                groups: positive("groups", o.int("groups", 1)?)?,
                batch_normalize: o.int("batch_normalize", 0)? != 0,
                activation: o.activation()?,
            })
        }
        "maxpool" | "max" => {
            o.unsupported(&[("maxpool_depth", "0"), ("antialiasing", "0")])?;
            let stride = positive("stride", o.int("stride", 1)?)?;
            let size = positive("size", o.int("size", stride)?)?;
            if s.raw("stride_x").is_some() || s.raw("stride_y").is_some() {
                return Err(err(
                    s.line,
                    "[maxpool] stride_x/stride_y are not supported".into(),
                ));
            }
            Layer::MaxPool {
                size,
                stride,
                padding: o.int("padding", size - 1)?,
            }
        }
        "route" => {
            let (_, line) = s
                .raw("layers")
                .ok_or_else(|| err(s.line, "[route] needs layers=".into()))?;
            let refs: Vec<i64> = o.list("layers")?.unwrap_or_default();
            if refs.is_empty() {
                return Err(err(line, "[route] layers= is empty".into()));
            }
            let layers = refs
                .iter()
                .map(|&v| o.layer_ref(v, index, line))
                .collect::<Result<_, _>>()?;
            let groups = positive("groups", o.int("groups", 1)?)?;
            let group_id = o.int("group_id", 0)?;
            if group_id >= groups {
                return Err(err(
                    s.line,
                    format!("[route] group_id={group_id} with groups={groups}"),
                ));
            }
            Layer::Route {
                layers,
                groups,
                group_id,
            }
        }
        "shortcut" | "shortcut_layer" => {
            o.unsupported(&[("weights_type", "none")])?;
            let (v, line) = s
                .raw("from")
                .ok_or_else(|| err(s.line, "[shortcut] needs from=".into()))?;
            let refs: Vec<i64> = o.list("from")?.unwrap_or_default();
            if refs.len() != 1 {
                return Err(err(
                    line,
                    format!("[shortcut] from={v}: exactly one layer is supported"),
                ));
            }
            Layer::Shortcut {
                from: o.layer_ref(refs[0], index, line)?,
                activation: o.activation()?,
            }
        }
        "upsample" => Layer::Upsample {
            stride: positive("stride", o.int("stride", 2)?)?,
            scale: o.parse("scale", 1.0f32)?,
        },
        "dropout" => Layer::Dropout,
        "yolo" => {
            let classes = positive("classes", o.int("classes", 20)?)?;
            let flat: Vec<f32> = o.list("anchors")?.unwrap_or_default();
            if flat.is_empty() || !flat.len().is_multiple_of(2) {
                return Err(err(
                    s.line,
                    format!(
                        "[yolo] needs an even, non-empty anchors list, got {} numbers",
                        flat.len()
                    ),
                ));
            }
            let anchors: Vec<[f32; 2]> = flat.chunks(2).map(|c| [c[0], c[1]]).collect();
            let mask = o
                .list::<usize>("mask")?
                .unwrap_or_else(|| (0..anchors.len()).collect());
            if let Some(&m) = mask.iter().find(|&&m| m >= anchors.len()) {
                return Err(err(
                    s.line,
                    format!("[yolo] mask {m} has no anchor ({} anchors)", anchors.len()),
                ));
            }
            Layer::Yolo(Yolo {
                mask,
                anchors,
                classes,
                scale_x_y: o.parse("scale_x_y", 1.0f32)?,
                new_coords: o.int("new_coords", 0)? != 0,
            })
        }
        other => return Err(err(s.line, format!("unsupported section [{other}]"))),
    })
}
