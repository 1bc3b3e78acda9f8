//! The one place that loads the model perception: a detector, plus DeepLabV3 when its
//! model file is on the models path (else depth-based masks for every class), unless a
//! segmenter is named or turned off. The CLI (`offline`, `online`, `bench trials`), the
//! server and the demo load their models here, and say which were used
//! ([`LoadedPerception::describe`]).

use semcell_perception::backend::BackendOptions;
use semcell_perception::segment::SegmentConfig;
use semcell_perception::ModelDirs;

use crate::model_perceiver::{ModelPerceiver, DEFAULT_DETECTOR, DEFAULT_SEGMENTER};
use crate::Result;

/// Which segmenter a [`ModelPerceiver`] gets.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub enum SegmenterChoice {
    /// [`DEFAULT_SEGMENTER`] when its model file is on the models path, else none.
    #[default]
    Default,
    /// This segmenter spec (a name on the models path, or a spec file).
    Named(String),
    /// None: depth-based masks for every class.
    Off,
}

impl SegmenterChoice {
    /// From a command-line value: absent is [`SegmenterChoice::Default`], `none` is
    /// [`SegmenterChoice::Off`], anything else names a spec.
    pub fn from_arg(arg: Option<&str>) -> Self {
        match arg {
            None => Self::Default,
            Some("none") => Self::Off,
            Some(name) => Self::Named(name.to_string()),
        }
    }

    /// The segmenter spec this choice loads from `dirs`, if any.
    pub fn resolve(&self, dirs: &ModelDirs) -> Option<String> {
        match self {
            Self::Default => dirs
                .find(DEFAULT_SEGMENTER)
                .ok()
                .filter(|m| m.model_present())
                .map(|_| DEFAULT_SEGMENTER.to_string()),
            Self::Named(name) => Some(name.clone()),
            Self::Off => None,
        }
    }
}

/// A loaded model perceiver and which models it runs.
pub struct LoadedPerception {
    /// The perceiver (models loaded once).
    pub perceiver: ModelPerceiver,
    /// The detector spec loaded.
    pub detector: String,
    /// The segmenter spec loaded; `None` means depth-based masks.
    pub segmenter: Option<String>,
    /// How the segmenter was chosen.
    pub choice: SegmenterChoice,
}

impl std::fmt::Debug for LoadedPerception {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LoadedPerception")
            .field("detector", &self.detector)
            .field("segmenter", &self.segmenter)
            .field("choice", &self.choice)
            .finish_non_exhaustive()
    }
}

impl LoadedPerception {
    /// Which models, and why this segmenter, for people:
    /// `"detector yolov12n, segmenter deeplabv3 (on the models path)"`.
    pub fn describe(&self) -> String {
        let segmenter = match (&self.segmenter, &self.choice) {
            (Some(s), SegmenterChoice::Default) => format!("segmenter {s} (on the models path)"),
            (Some(s), _) => format!("segmenter {s}"),
            (None, SegmenterChoice::Default) => format!(
                "no segmenter ({DEFAULT_SEGMENTER} is not on the models path): depth-based masks"
            ),
            (None, _) => "no segmenter (turned off): depth-based masks".to_string(),
        };
        format!("detector {}, {segmenter}", self.detector)
    }
}

/// Loads the detector `detector` (a spec name or file) and the segmenter `segmenter`
/// chooses, from the models search path `dirs`, with the segmentation config `config`.
pub fn load_perception(
    dirs: &ModelDirs,
    detector: &str,
    segmenter: &SegmenterChoice,
    backend: &BackendOptions,
    config: SegmentConfig,
) -> Result<LoadedPerception> {
    let segmenter_name = segmenter.resolve(dirs);
    let perceiver =
        ModelPerceiver::load(dirs, detector, segmenter_name.as_deref(), backend, config)?;
    let loaded = LoadedPerception {
        perceiver,
        detector: detector.to_string(),
        segmenter: segmenter_name,
        choice: segmenter.clone(),
    };
    tracing::info!("perception: {}", loaded.describe());
    Ok(loaded)
}

/// The default perception: [`DEFAULT_DETECTOR`] when fetched, else the committed
/// [`crate::model_perceiver::EMBEDDED_DETECTOR`] ([`ModelPerceiver::default_detector`]),
/// plus [`DEFAULT_SEGMENTER`] when its model file is on the path. Errors when neither
/// detector is on the models path.
pub fn default_perception(dirs: &ModelDirs, backend: &BackendOptions) -> Result<LoadedPerception> {
    let detector = ModelPerceiver::default_detector(dirs).unwrap_or(DEFAULT_DETECTOR);
    load_perception(
        dirs,
        detector,
        &SegmenterChoice::Default,
        backend,
        SegmentConfig::default(),
    )
}

impl ModelPerceiver {
    /// The perceiver of [`default_perception`].
    pub fn load_default(dirs: &ModelDirs, backend: &BackendOptions) -> Result<Self> {
        default_perception(dirs, backend).map(|p| p.perceiver)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segmenter_choice_from_the_command_line() {
        assert_eq!(SegmenterChoice::from_arg(None), SegmenterChoice::Default);
        assert_eq!(
            SegmenterChoice::from_arg(Some("none")),
            SegmenterChoice::Off
        );
        assert_eq!(
            SegmenterChoice::from_arg(Some("deeplabv3-129")),
            SegmenterChoice::Named("deeplabv3-129".into())
        );
        // An empty models path: the default finds no segmenter, a named one is kept.
        let tmp = tempfile::tempdir().unwrap();
        let dirs = ModelDirs::new(vec![tmp.path().to_path_buf()]);
        assert_eq!(SegmenterChoice::Default.resolve(&dirs), None);
        assert_eq!(SegmenterChoice::Off.resolve(&dirs), None);
        assert_eq!(
            SegmenterChoice::Named("x".into()).resolve(&dirs).as_deref(),
            Some("x")
        );
    }
}
