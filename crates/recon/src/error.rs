//! Errors of the reconstruction stages, the cell store and the engine.

use std::path::PathBuf;

use thiserror::Error;

/// Everything that can go wrong surveying, reconstructing or using a cell store.
///
/// Store variants name the file; perception and map errors keep their own messages.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum ReconError {
    /// The cell directory does not exist or is not a directory.
    #[error("cell store {path:?}: {message}")]
    Store {
        /// The cell directory or the file in it.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The cell has no offline survey yet.
    #[error("{path:?}: no offline survey in this cell; run `semcell offline --cell {cell}` first")]
    NoSurvey {
        /// The missing `static.json`.
        path: PathBuf,
        /// The cell directory, for the hint.
        cell: String,
    },
    /// A store file was written by another version of semcell.
    #[error("{path:?}: format version {found}, this semcell reads version {expected}")]
    Version {
        /// The file.
        path: PathBuf,
        /// The version in the file.
        found: u64,
        /// The version this build reads.
        expected: u32,
    },
    /// A store file is not valid JSON of the expected shape.
    #[error("{path:?}: corrupt: {message}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// Reading or writing a store file failed.
    #[error("{path:?}: {source}")]
    Os {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// An image or point-cloud file could not be read or written.
    #[error(transparent)]
    Io(#[from] semcell_io::IoError),
    /// The ontology file is invalid or could not be saved.
    #[error(transparent)]
    Ontology(#[from] semcell_ontology::OntologyError),
    /// A relation given to the engine is invalid (empty name).
    #[error("invalid relation: {0}")]
    Relation(#[from] semcell_ontology::Problem),
    /// Loading or running a model failed.
    #[error(transparent)]
    Perception(#[from] semcell_perception::PerceptionError),
    /// Segmentation failed.
    #[error(transparent)]
    Segment(#[from] semcell_perception::segment::SegmentError),
    /// Building the point cloud failed.
    #[error(transparent)]
    Cloud(#[from] semcell_map::cloud::CloudError),
    /// Writing the octree failed.
    #[error(transparent)]
    Octomap(#[from] semcell_map::octomap::OctomapError),
    /// The octree could not be created (bad resolution).
    #[error("octree: {0}")]
    Octree(String),
    /// The oracle has no truth for the frame it was given.
    #[error("oracle perception has no ground truth for frame {frame:?} (known: {known})")]
    NoTruth {
        /// The frame's name.
        frame: String,
        /// The frames it knows, comma-separated.
        known: String,
    },
    /// A requested object has no relation in the ontology.
    #[error("the ontology has no relation for {object:?} (it knows: {known}); add one with `semcell ontology set`")]
    NotInOntology {
        /// The object asked for.
        object: String,
        /// The dynamic objects the ontology names.
        known: String,
    },
    /// The ontology names no dynamic object at all, so there is nothing to search.
    #[error("the ontology {path:?} is empty: nothing to search for")]
    EmptyOntology {
        /// The ontology file.
        path: PathBuf,
    },
    /// A configuration value is out of range or a config file is invalid.
    #[error("config{}: {message}", path.as_ref().map(|p| format!(" {p:?}")).unwrap_or_default())]
    Config {
        /// The config file, when the value came from one.
        path: Option<PathBuf>,
        /// What is wrong, naming the field and the value.
        message: String,
    },
    /// A frame given to a stage is unusable (e.g. sizes that disagree with the survey).
    #[error("frame {frame:?}: {message}")]
    Frame {
        /// The frame's name.
        frame: String,
        /// What is wrong.
        message: String,
    },
}

impl ReconError {
    /// True when the error is the user's input (a bad file, config, ontology, request or
    /// a store that is missing, old or corrupt) rather than a runtime failure; the CLI
    /// maps these to exit code 2.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Self::Os { .. } | Self::Octree(_) => false,
            Self::Perception(e) => e.is_bad_input(),
            Self::Segment(e) => e.is_bad_input(),
            Self::Ontology(semcell_ontology::OntologyError::Write { .. }) => false,
            _ => true,
        }
    }

    pub(crate) fn os(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Os {
            path: path.into(),
            source,
        }
    }

    pub(crate) fn config(message: impl Into<String>) -> Self {
        Self::Config {
            path: None,
            message: message.into(),
        }
    }
}

/// Results of this crate.
pub type Result<T, E = ReconError> = std::result::Result<T, E>;
