//! The tract-onnx backend (pure Rust, always built).
//!
//! The model's image input is fixed to the spec's shape before optimisation, so tract
//! can fold every shape computation (`into_optimized`), then the plan is built once
//! (`into_runnable_with_options`) with a thread pool of the requested size (and, for a
//! model loaded with lanes, a second plan with the whole budget).

use std::path::{Path, PathBuf};

use tract_onnx::prelude::*;
use tract_onnx::tract_hir::infer::Factoid;
use tract_onnx::tract_hir::internal::DimLike;

use super::{
    check_input_shape, Backend, BackendKind, BackendOptions, Outputs, RunWidth, TensorInfo,
};
use crate::PerceptionError;

/// A model loaded into tract.
pub struct TractBackend {
    path: PathBuf,
    /// The plan for runs in a lane (`threads / lanes` threads each).
    plan: Arc<TypedRunnableModel>,
    /// The whole budget's plan; `None` when the lane plan already has it (one lane).
    whole: Option<Arc<TypedRunnableModel>>,
    input: TensorInfo,
    outputs: Vec<TensorInfo>,
    threads: usize,
    lane_threads: usize,
    lanes: usize,
}

impl std::fmt::Debug for TractBackend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TractBackend")
            .field("path", &self.path)
            .field("input", &self.input)
            .field("outputs", &self.outputs)
            .field("threads", &self.threads)
            .field("lane_threads", &self.lane_threads)
            .field("lanes", &self.lanes)
            .finish()
    }
}

/// Formats tract's error chain on one line.
fn chain(e: &TractError) -> String {
    format!("{e:#}").replace('\n', " ")
}

impl TractBackend {
    /// Loads `path`, fixes input `input_name` (empty: the first) to `shape`, optimises.
    /// The plan runs from any number of callers at once (each run has its own state);
    /// `lanes` is how many the caller means to run at once, each with
    /// `options.threads / lanes` threads (at least 1); with several lanes a second plan
    /// runs with all of them ([`RunWidth::Budget`]).
    pub fn load(
        path: &Path,
        input_name: &str,
        shape: &[usize],
        options: &BackendOptions,
        lanes: usize,
    ) -> Result<Self, PerceptionError> {
        Self::load_from(path, None, input_name, shape, options, lanes)
    }

    /// [`TractBackend::load`] from `bytes` when given (a model made in memory, such as a
    /// part of `path`'s graph), else from the file; `path` names the model in messages.
    pub fn load_from(
        path: &Path,
        bytes: Option<&[u8]>,
        input_name: &str,
        shape: &[usize],
        options: &BackendOptions,
        lanes: usize,
    ) -> Result<Self, PerceptionError> {
        let not_onnx = |e: TractError| PerceptionError::NotOnnx {
            path: path.to_path_buf(),
            reason: chain(&e),
        };
        let onnx = tract_onnx::onnx();
        let mut model = match bytes {
            Some(bytes) => onnx.model_for_read(&mut std::io::Cursor::new(bytes)),
            None => onnx.model_for_path(path),
        }
        .map_err(not_onnx)?;
        let inputs = model.input_outlets().map_err(not_onnx)?.to_vec();
        let names: Vec<String> = inputs
            .iter()
            .map(|o| model.node(o.node).name.clone())
            .collect();
        let ix = if input_name.is_empty() {
            0
        } else {
            names.iter().position(|n| n == input_name).ok_or_else(|| {
                PerceptionError::InputMismatch {
                    path: path.to_path_buf(),
                    input: input_name.to_string(),
                    expected: format!("an input named {input_name:?}"),
                    got: format!("inputs {names:?}"),
                }
            })?
        };
        let name = names.get(ix).cloned().unwrap_or_default();
        let declared = model.input_fact(ix).map_err(not_onnx)?;
        let declared: Vec<Option<usize>> = if declared.shape.is_open() {
            Vec::new()
        } else {
            declared
                .shape
                .dims()
                .map(|d| d.concretize().and_then(|d| d.to_usize().ok()))
                .collect()
        };
        if !declared.is_empty() {
            check_input_shape(path, &name, &declared, shape)?;
        }
        if inputs.len() > 1 {
            // Keep only the image input; others would need values we do not have.
            model.set_input_names([name.as_str()]).map_err(not_onnx)?;
        }
        let fact = f32::fact(shape).into();
        let infer_err = |e: TractError| PerceptionError::NotOnnx {
            path: path.to_path_buf(),
            reason: format!("tract cannot prepare the model: {}", chain(&e)),
        };
        let model = model.with_input_fact(0, fact).map_err(infer_err)?;
        let output_names: Vec<String> = model
            .output_outlets()
            .map_err(infer_err)?
            .iter()
            .map(|o| {
                model
                    .outlet_label(*o)
                    .map(str::to_string)
                    .unwrap_or_else(|| model.node(o.node).name.clone())
            })
            .collect();
        let typed = model.into_optimized().map_err(infer_err)?;
        let outputs = typed
            .output_outlets()
            .map_err(infer_err)?
            .iter()
            .zip(&output_names)
            .map(|(o, n)| {
                let shape = typed
                    .outlet_fact(*o)
                    .ok()
                    .map(|f| f.shape.iter().map(|d| d.to_usize().ok()).collect())
                    .unwrap_or_default();
                TensorInfo {
                    name: n.clone(),
                    shape,
                }
            })
            .collect();
        let lanes = lanes.max(1);
        let threads = options.effective_threads().max(1);
        let lane_threads = (threads / lanes).max(1);
        let plan_for = |typed: TypedModel, threads: usize| {
            let run_options = RunOptions {
                executor: (threads > 1).then(|| multithread::Executor::multithread(threads)),
                ..RunOptions::default()
            };
            typed
                .into_runnable_with_options(&run_options)
                .map_err(infer_err)
        };
        let whole = match lane_threads < threads {
            true => Some(plan_for(typed.clone(), threads)?),
            false => None,
        };
        let plan = plan_for(typed, lane_threads)?;
        tracing::debug!(?path, threads, lane_threads, lanes, "tract model ready");
        Ok(Self {
            path: path.to_path_buf(),
            plan,
            whole,
            input: TensorInfo {
                name,
                shape: shape.iter().map(|&d| Some(d)).collect(),
            },
            outputs,
            threads,
            lane_threads,
            lanes,
        })
    }
}

impl Backend for TractBackend {
    fn kind(&self) -> BackendKind {
        BackendKind::Tract
    }

    fn input(&self) -> &TensorInfo {
        &self.input
    }

    fn outputs(&self) -> &[TensorInfo] {
        &self.outputs
    }

    fn threads(&self) -> usize {
        self.threads
    }

    fn lanes(&self) -> usize {
        self.lanes
    }

    fn run_with(&self, input: super::Tensor, width: RunWidth) -> Result<Outputs, PerceptionError> {
        let fail = |message: String| PerceptionError::Inference {
            path: self.path.clone(),
            backend: "tract".into(),
            message,
        };
        let want: Vec<usize> = self.input.shape.iter().flatten().copied().collect();
        if input.shape() != want.as_slice() {
            return Err(fail(format!(
                "input shape {:?}, the model was loaded for {want:?}",
                input.shape()
            )));
        }
        let (shape, data) = input.into_parts();
        let array =
            tract_ndarray::ArrayD::from_shape_vec(shape, data).map_err(|e| fail(e.to_string()))?;
        let plan = match (width, &self.whole) {
            (RunWidth::Budget, Some(whole)) => whole,
            _ => &self.plan,
        };
        let results = plan
            .run(tvec!(array.into_tensor().into()))
            .map_err(|e| fail(chain(&e)))?;
        let mut named = Vec::with_capacity(results.len());
        for (value, info) in results.into_iter().zip(&self.outputs) {
            let array = value
                .cast_to::<f32>()
                .map_err(|e| fail(chain(&e)))?
                .into_owned()
                .into_plain_array::<f32>()
                .map_err(|e| fail(chain(&e)))?;
            let shape = array.shape().to_vec();
            let data = array.iter().copied().collect();
            named.push((info.name.clone(), super::Tensor::from_parts(shape, data)));
        }
        Ok(Outputs::new(named))
    }
}
