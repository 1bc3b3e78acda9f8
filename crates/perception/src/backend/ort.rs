//! The ONNX Runtime backend (cargo feature `ort`).
//!
//! The library is not linked at build time: it is opened at run time (`ort`'s
//! `load-dynamic`), once per process. `--backend auto` opens the library it chose
//! ([`super::auto`], which checks it first); otherwise the first load looks for it in
//! the same places (`ORT_DYLIB_PATH`, semcell's model cache, the PyPI `onnxruntime`
//! package) with the same checks. Nothing is downloaded.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use ::ort::environment::Environment;
use ::ort::session::builder::GraphOptimizationLevel;
use ::ort::session::Session;
use ::ort::value::Tensor as OrtTensor;

use super::auto::{check_onnxruntime, locate_onnxruntime, ORT_DYLIB_PATH};
use super::{
    check_input_shape, Backend, BackendKind, BackendOptions, Outputs, RunWidth, TensorInfo,
};
use crate::{ModelDirs, PerceptionError};

/// The process-wide ONNX Runtime environment (ONNX Runtime allows one per process), or
/// why it could not be made.
static ENVIRONMENT: OnceLock<Result<Environment, String>> = OnceLock::new();

/// Where the ONNX Runtime shared library is, on the default models path (see
/// [`locate_onnxruntime`]). The error says where it looked.
pub fn find_onnxruntime() -> Result<PathBuf, String> {
    match locate_onnxruntime(&ModelDirs::discover(&[]))? {
        Some((path, _)) => Ok(path),
        None => Err(format!(
            "{ORT_DYLIB_PATH} is not set, semcell's model cache has no copy \
             (semcell models fetch onnxruntime) and python3 has no onnxruntime package \
             (pip install onnxruntime, or set {ORT_DYLIB_PATH} to libonnxruntime.so)"
        )),
    }
}

/// Checks the library at `lib`, opens it with `ort` (panics caught) and builds the
/// environment.
fn load_environment(lib: &Path) -> Result<Environment, String> {
    check_onnxruntime(lib).map_err(|why| format!("{lib:?} is {why}"))?;
    tracing::info!(?lib, "loading ONNX Runtime");
    let build = || {
        ::ort::init_from(lib)
            .map_err(|e| format!("{lib:?}: {e}"))?
            .with_name("semcell")
            .build()
            .map_err(|e| format!("{lib:?}: {e}"))
    };
    std::panic::catch_unwind(build).unwrap_or_else(|panic| {
        let message = panic
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| panic.downcast_ref::<&str>().copied())
            .unwrap_or("a panic");
        Err(format!("{lib:?}: ort failed to open it: {message}"))
    })
}

/// Opens the environment from `lib` unless one is open already (then that one stays:
/// ONNX Runtime is loaded once per process).
pub(crate) fn open_environment(lib: &Path) -> Result<(), String> {
    ENVIRONMENT
        .get_or_init(|| load_environment(lib))
        .as_ref()
        .map(|_| ())
        .map_err(Clone::clone)
}

/// The environment, loading the library on first use.
fn environment() -> Result<&'static Environment, PerceptionError> {
    let env = ENVIRONMENT.get_or_init(|| load_environment(&find_onnxruntime()?));
    env.as_ref()
        .map_err(|reason| PerceptionError::BackendUnavailable {
            backend: "ort".into(),
            reason: reason.clone(),
        })
}

/// A model loaded into ONNX Runtime: one session per lane (`ort` runs a session from
/// one caller at a time), so `lanes` callers run at once, and with several lanes one
/// more session with the whole budget for a run that goes alone.
pub struct OrtBackend {
    path: PathBuf,
    sessions: Vec<Mutex<Session>>,
    /// The whole budget's session; `None` when a lane already has it (one lane).
    whole: Option<Mutex<Session>>,
    /// The lane the next run tries first (round robin).
    next: AtomicUsize,
    input: TensorInfo,
    outputs: Vec<TensorInfo>,
    threads: usize,
    lane_threads: usize,
}

impl std::fmt::Debug for OrtBackend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OrtBackend")
            .field("path", &self.path)
            .field("input", &self.input)
            .field("outputs", &self.outputs)
            .field("threads", &self.threads)
            .field("lane_threads", &self.lane_threads)
            .field("lanes", &self.sessions.len())
            .finish()
    }
}

/// An `ort` shape (`-1` = dynamic) as ours.
fn dims(shape: &[i64]) -> Vec<Option<usize>> {
    shape
        .iter()
        .map(|&d| usize::try_from(d).ok().filter(|_| d >= 0))
        .collect()
}

impl OrtBackend {
    /// Loads `path` into `lanes` (at least 1) ONNX Runtime sessions, sharing
    /// `options.threads`: each gets `threads / lanes` intra-op threads, at least 1; with
    /// several lanes, one more session gets all of them ([`RunWidth::Budget`]).
    pub fn load(
        path: &Path,
        input_name: &str,
        shape: &[usize],
        options: &BackendOptions,
        lanes: usize,
    ) -> Result<Self, PerceptionError> {
        Self::load_from(path, None, input_name, shape, options, lanes)
    }

    /// [`OrtBackend::load`] from `bytes` when given (a model made in memory, such as a
    /// part of `path`'s graph), else from the file; `path` names the model in messages.
    pub fn load_from(
        path: &Path,
        bytes: Option<&[u8]>,
        input_name: &str,
        shape: &[usize],
        options: &BackendOptions,
        lanes: usize,
    ) -> Result<Self, PerceptionError> {
        let env = environment()?;
        let lanes = lanes.max(1);
        let threads = options.effective_threads().max(1);
        let lane_threads = (threads / lanes).max(1);
        let not_onnx = |e: String| PerceptionError::NotOnnx {
            path: path.to_path_buf(),
            reason: e.replace('\n', " "),
        };
        let build = |threads: usize| {
            let mut builder = Session::builder(env)
                .map_err(|e| not_onnx(e.to_string()))?
                // ORT_ENABLE_ALL, onnxruntime's default (`ort`'s `Level3` is only up to
                // the layout pass: DeepLabV3 ran 1.4x slower than in Python with it).
                .with_optimization_level(GraphOptimizationLevel::All)
                .map_err(|e| not_onnx(e.to_string()))?
                .with_intra_threads(threads)
                .map_err(|e| not_onnx(e.to_string()))?
                // Workers spin between the operators of a run (onnxruntime's default,
                // what Python's sessions do: without it YOLOX-nano's two-thread detect
                // took 1.22x Python's time), but stop when the run ends
                // (`session.force_spinning_stop`): the detector and the segmenter's lanes
                // take turns in every frame, and a spinning idle pool would take their
                // cores.
                .with_intra_op_spinning(true)
                .map_err(|e| not_onnx(e.to_string()))?
                .with_config_entry("session.force_spinning_stop", "1")
                .map_err(|e| not_onnx(e.to_string()))?;
            match bytes {
                Some(bytes) => builder.commit_from_memory(bytes),
                None => builder.commit_from_file(path),
            }
            .map_err(|e| not_onnx(e.to_string()))
        };
        let session = build(lane_threads)?;
        let names: Vec<String> = session
            .inputs()
            .iter()
            .map(|i| i.name().to_string())
            .collect();
        let input = if input_name.is_empty() {
            session.inputs().first()
        } else {
            session.inputs().iter().find(|i| i.name() == input_name)
        }
        .ok_or_else(|| PerceptionError::InputMismatch {
            path: path.to_path_buf(),
            input: input_name.to_string(),
            expected: format!("an input named {input_name:?}"),
            got: format!("inputs {names:?}"),
        })?;
        if let Some(declared) = input.dtype().tensor_shape() {
            check_input_shape(path, input.name(), &dims(declared), shape)?;
        }
        let input = TensorInfo {
            name: input.name().to_string(),
            shape: shape.iter().map(|&d| Some(d)).collect(),
        };
        let outputs = session
            .outputs()
            .iter()
            .map(|o| TensorInfo {
                name: o.name().to_string(),
                shape: o
                    .dtype()
                    .tensor_shape()
                    .map(|s| dims(s))
                    .unwrap_or_default(),
            })
            .collect();
        let mut sessions = vec![Mutex::new(session)];
        for _ in 1..lanes {
            sessions.push(Mutex::new(build(lane_threads)?));
        }
        let whole = match lane_threads < threads {
            true => Some(Mutex::new(build(threads)?)),
            false => None,
        };
        tracing::debug!(
            ?path,
            threads,
            lane_threads,
            lanes,
            "ONNX Runtime session ready"
        );
        Ok(Self {
            path: path.to_path_buf(),
            sessions,
            whole,
            next: AtomicUsize::new(0),
            input,
            outputs,
            threads,
            lane_threads,
        })
    }
}

impl Backend for OrtBackend {
    fn kind(&self) -> BackendKind {
        BackendKind::Ort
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
        self.sessions.len()
    }

    fn run_with(&self, input: super::Tensor, width: RunWidth) -> Result<Outputs, PerceptionError> {
        let fail = |message: String| PerceptionError::Inference {
            path: self.path.clone(),
            backend: "ort".into(),
            message,
        };
        let (shape, data) = input.into_parts();
        let value = OrtTensor::from_array((shape, data)).map_err(|e| fail(e.to_string()))?;
        let poisoned = |_| fail("a previous run panicked".into());
        let mut session = match (width, &self.whole) {
            (RunWidth::Budget, Some(whole)) => whole.lock().map_err(poisoned)?,
            _ => {
                // A free lane if there is one (starting round robin), else wait for the first.
                let n = self.sessions.len();
                let first = self.next.fetch_add(1, Ordering::Relaxed) % n;
                let free = (0..n).find_map(|i| self.sessions[(first + i) % n].try_lock().ok());
                match free {
                    Some(s) => s,
                    None => self.sessions[first].lock().map_err(poisoned)?,
                }
            }
        };
        let results = session
            .run(::ort::inputs![self.input.name.as_str() => value])
            .map_err(|e| fail(e.to_string()))?;
        let mut named = Vec::with_capacity(self.outputs.len());
        for info in &self.outputs {
            let value = results
                .get(&info.name)
                .ok_or_else(|| fail(format!("output {:?} missing from the run", info.name)))?;
            let (shape, data) = value
                .try_extract_tensor::<f32>()
                .map_err(|e| fail(format!("output {:?}: {e}", info.name)))?;
            let shape: Vec<usize> = shape.iter().map(|&d| d.max(0) as usize).collect();
            named.push((
                info.name.clone(),
                super::Tensor::from_parts(shape, data.to_vec()),
            ));
        }
        Ok(Outputs::new(named))
    }
}
