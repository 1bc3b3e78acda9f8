//! Inference backends behind one small trait: [`tract`](TractBackend) (pure Rust, always
//! built) and ONNX Runtime (cargo feature `ort`, loaded at run time from
//! `ORT_DYLIB_PATH`, semcell's model cache or the PyPI `onnxruntime` package).
//! [`auto::choose`] picks one for `--backend auto`: ONNX Runtime when a usable library
//! is found, else tract, with the reason ([`BackendChoice`]).
//!
//! A backend is loaded for one model file with a fixed input shape (the spec's), then
//! runs one `f32` tensor in and returns the model's outputs by name.

pub mod auto;
mod elf;
#[cfg(feature = "ort")]
mod ort;
mod tensor;
mod tract;

use std::path::Path;
use std::str::FromStr;

pub use self::auto::{BackendChoice, BackendRequest};
#[cfg(feature = "ort")]
pub use self::ort::{find_onnxruntime, OrtBackend};
pub use self::tensor::{Outputs, Tensor, TensorInfo};
pub use self::tract::TractBackend;

use crate::PerceptionError;

/// Which inference runtime to use (resolved: `auto` is a [`BackendRequest`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BackendKind {
    /// tract-onnx, pure Rust.
    #[default]
    Tract,
    /// ONNX Runtime through the `ort` crate (feature `ort`).
    Ort,
}

impl BackendKind {
    /// `"tract"` or `"ort"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Tract => "tract",
            Self::Ort => "ort",
        }
    }

    /// True when this backend was compiled in.
    pub fn is_compiled(self) -> bool {
        match self {
            Self::Tract => true,
            Self::Ort => cfg!(feature = "ort"),
        }
    }
}

impl std::fmt::Display for BackendKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for BackendKind {
    type Err = PerceptionError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "tract" => Ok(Self::Tract),
            "ort" | "onnxruntime" => Ok(Self::Ort),
            other => Err(PerceptionError::InvalidInput(format!(
                "unknown backend {other:?} (expected tract or ort)"
            ))),
        }
    }
}

/// How to load a backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BackendOptions {
    /// The runtime.
    pub kind: BackendKind,
    /// Threads for one inference; 0 means all available cores.
    pub threads: usize,
}

impl Default for BackendOptions {
    fn default() -> Self {
        Self {
            kind: BackendKind::Tract,
            threads: 0,
        }
    }
}

impl BackendOptions {
    /// The thread count with 0 resolved to the number of available cores.
    pub fn effective_threads(&self) -> usize {
        match self.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            n => n,
        }
    }
}

/// The threads one run may use, for a model loaded with lanes ([`load_lanes`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunWidth {
    /// The whole budget it was loaded with: a run that nothing else runs beside (one
    /// frame's detector, a lone crop, a full-frame segmentation).
    Budget,
    /// One lane's share of the budget (`threads / lanes`, at least 1), so that `lanes`
    /// runs go at once without taking cores from each other.
    Lane,
}

/// An ONNX model loaded into a runtime, ready to run.
///
/// Implementations are `Send + Sync`; `run` takes `&self`, so one loaded model can serve
/// several threads (ONNX Runtime sessions are internally locked).
pub trait Backend: Send + Sync {
    /// Which runtime this is.
    fn kind(&self) -> BackendKind;
    /// The model's (single) image input, with the fixed shape it was loaded with.
    fn input(&self) -> &TensorInfo;
    /// The model's outputs, in the model's order, with shapes where known.
    fn outputs(&self) -> &[TensorInfo];
    /// Threads used for one run with the whole budget ([`RunWidth::Budget`]).
    fn threads(&self) -> usize;
    /// How many runs can go at once without waiting for each other ([`load_lanes`]).
    fn lanes(&self) -> usize;
    /// Runs the model on `input` (shape must equal [`Backend::input`]'s) with `width`'s
    /// threads; with one lane both widths are the same run.
    fn run_with(&self, input: Tensor, width: RunWidth) -> Result<Outputs, PerceptionError>;
    /// [`Backend::run_with`] with the whole budget.
    fn run(&self, input: Tensor) -> Result<Outputs, PerceptionError> {
        self.run_with(input, RunWidth::Budget)
    }
}

/// Loads `model_path` into the backend `options.kind`, fixing its image input
/// (`input_name`, empty for the first input) to `shape` (`[1, 3, h, w]` or
/// `[1, h, w, 3]`).
///
/// Errors: [`PerceptionError::NotOnnx`] when the file is not an ONNX model,
/// [`PerceptionError::InputRank`] / [`PerceptionError::InputMismatch`] when the model's
/// declared input disagrees with `shape`, [`PerceptionError::BackendUnavailable`] when
/// ONNX Runtime is asked for but not compiled in or not found.
pub fn load(
    model_path: &Path,
    input_name: &str,
    shape: &[usize],
    options: &BackendOptions,
) -> Result<Box<dyn Backend>, PerceptionError> {
    load_lanes(model_path, input_name, shape, options, 1)
}

/// [`load`] for `lanes` concurrent runs sharing the budget of `options.threads`: ONNX
/// Runtime gets one session per lane (a session serves one run at a time) with
/// `threads / lanes` intra-op threads each (at least 1), tract one plan whose runs keep
/// their own state, with `threads / lanes` threads a run ([`RunWidth::Lane`]); both
/// keep one more session or plan with the whole budget for a run that goes alone
/// ([`RunWidth::Budget`]). This is how a budget is spent on many small independent
/// runs, such as the crops of one frame (ARCHITECTURE.md, Segmentation, "Threads").
pub fn load_lanes(
    model_path: &Path,
    input_name: &str,
    shape: &[usize],
    options: &BackendOptions,
    lanes: usize,
) -> Result<Box<dyn Backend>, PerceptionError> {
    check_onnx_header(model_path)?;
    load_from(model_path, None, input_name, shape, options, lanes)
}

/// A model cut in two at one inner tensor ([`semcell_onnx::edit::split_at`]): `head`
/// computes tensor `cut` from the image input, `tail` the model's outputs from it, so
/// that running one after the other gives the whole model's outputs, and the two halves
/// of one input can run on different lanes at different times (ARCHITECTURE.md,
/// Segmentation, "Threads").
pub struct SplitModel {
    /// The image input to `cut`.
    pub head: Box<dyn Backend>,
    /// `cut` to the model's outputs.
    pub tail: Box<dyn Backend>,
    /// The tensor the graph is cut at.
    pub cut: String,
}

impl SplitModel {
    /// The head then the tail on `input`, each with its (one lane's) threads.
    pub fn run(&self, input: Tensor) -> Result<Outputs, PerceptionError> {
        let middle = self.run_head(input)?;
        self.tail.run(middle)
    }

    /// The head alone: the tensor at the cut, the tail's input.
    pub fn run_head(&self, input: Tensor) -> Result<Tensor, PerceptionError> {
        let mut out = self.head.run(input)?;
        out.take_or_first(&self.cut)
            .ok_or_else(|| PerceptionError::InvalidInput(format!("no tensor {:?}", self.cut)))
    }
}

/// Loads `model_path` cut at tensor `cut` into two backends of `options` with one lane
/// each: the head with input `input_name` fixed to `shape`, the tail with the cut
/// tensor's shape (as the head's plan declares it, else as one run of the head on zeros
/// gives it).
///
/// Errors as [`load`], and [`PerceptionError::NotOnnx`] naming the file when the graph
/// cannot be cut cleanly there (another tensor would cross, or there is no such tensor).
pub fn load_split(
    model_path: &Path,
    cut: &str,
    input_name: &str,
    shape: &[usize],
    options: &BackendOptions,
) -> Result<SplitModel, PerceptionError> {
    check_onnx_header(model_path)?;
    let bytes = std::fs::read(model_path).map_err(|e| PerceptionError::io(model_path, e))?;
    let cannot = |reason: String| PerceptionError::NotOnnx {
        path: model_path.to_path_buf(),
        reason: format!("cannot run it in two parts at {cut:?}: {reason}"),
    };
    let model = semcell_onnx::edit::read_model(&bytes).map_err(|e| cannot(e.to_string()))?;
    let (head, mut tail) =
        semcell_onnx::edit::split_at(&model, cut).map_err(|e| cannot(e.to_string()))?;
    let head = semcell_onnx::Model(head).to_bytes();
    let head = load_from(model_path, Some(&head), input_name, shape, options, 1)?;
    let declared: Option<Vec<usize>> = head
        .outputs()
        .first()
        .and_then(|o| o.shape.iter().copied().collect());
    let middle = match declared {
        Some(s) if !s.is_empty() => s,
        _ => {
            let zeros = Tensor::from_parts(shape.to_vec(), vec![0.0; shape.iter().product()]);
            let mut out = head.run(zeros)?;
            let t = out
                .take_or_first(cut)
                .ok_or_else(|| cannot("the head gave no output".into()))?;
            t.shape().to_vec()
        }
    };
    // The tail's input declared with the shape it will get, as a model's image input is.
    let dims: Vec<i64> = middle.iter().map(|&d| d as i64).collect();
    if let Some(g) = tail.graph.as_mut() {
        g.input[0] = semcell_onnx::value_info(cut, &dims);
    }
    let tail = semcell_onnx::Model(tail).to_bytes();
    let tail = load_from(model_path, Some(&tail), cut, &middle, options, 1)?;
    Ok(SplitModel {
        head,
        tail,
        cut: cut.to_string(),
    })
}

/// `lanes` of `options.kind` for the model in `bytes` when given (a model made in
/// memory; `path` names it in messages), else in the file `path`.
fn load_from(
    path: &Path,
    bytes: Option<&[u8]>,
    input_name: &str,
    shape: &[usize],
    options: &BackendOptions,
    lanes: usize,
) -> Result<Box<dyn Backend>, PerceptionError> {
    match options.kind {
        BackendKind::Tract => Ok(Box::new(TractBackend::load_from(
            path, bytes, input_name, shape, options, lanes,
        )?)),
        #[cfg(feature = "ort")]
        BackendKind::Ort => Ok(Box::new(OrtBackend::load_from(
            path, bytes, input_name, shape, options, lanes,
        )?)),
        #[cfg(not(feature = "ort"))]
        BackendKind::Ort => Err(PerceptionError::BackendUnavailable {
            backend: "ort".into(),
            reason: "this build has no ONNX Runtime support (rebuild with `--features ort`)".into(),
        }),
    }
}

/// A cheap check that `path` holds a protobuf `ModelProto` before handing it to a
/// runtime (whose messages for arbitrary files are obscure): the first field of every
/// ONNX file written by an exporter is `ir_version` (field 1, varint: byte `0x08`).
fn check_onnx_header(path: &Path) -> Result<(), PerceptionError> {
    use std::io::Read;
    let mut first = [0u8; 1];
    let mut f = std::fs::File::open(path).map_err(|e| PerceptionError::io(path, e))?;
    let n = f
        .read(&mut first)
        .map_err(|e| PerceptionError::io(path, e))?;
    if n == 0 {
        return Err(PerceptionError::NotOnnx {
            path: path.to_path_buf(),
            reason: "the file is empty".into(),
        });
    }
    if first[0] != 0x08 {
        return Err(PerceptionError::NotOnnx {
            path: path.to_path_buf(),
            reason: format!(
                "it does not start with an ONNX ModelProto (first byte {:#04x}, expected 0x08)",
                first[0]
            ),
        });
    }
    Ok(())
}

/// Checks the model's declared input against the requested fixed shape: same rank,
/// and every dimension the model fixes equals the requested one.
pub(crate) fn check_input_shape(
    path: &Path,
    name: &str,
    declared: &[Option<usize>],
    requested: &[usize],
) -> Result<(), PerceptionError> {
    let fmt = |d: &[Option<usize>]| {
        let parts: Vec<String> = d
            .iter()
            .map(|v| v.map_or("?".to_string(), |v| v.to_string()))
            .collect();
        format!("[{}]", parts.join(", "))
    };
    if declared.len() != requested.len() {
        return Err(PerceptionError::InputRank {
            path: path.to_path_buf(),
            input: name.to_string(),
            expected: requested.len(),
            got: declared.len(),
            shape: fmt(declared),
        });
    }
    let fixed_differs = declared
        .iter()
        .zip(requested)
        .any(|(d, r)| d.is_some_and(|d| d != *r));
    if fixed_differs {
        return Err(PerceptionError::InputMismatch {
            path: path.to_path_buf(),
            input: name.to_string(),
            expected: format!("{requested:?}"),
            got: fmt(declared),
        });
    }
    Ok(())
}
