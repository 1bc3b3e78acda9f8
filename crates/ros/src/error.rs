//! The crate's error type.

use semcell_recon::ReconError;

/// What can go wrong in the node.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RosError {
    /// A configuration value (a Zenoh config file or override, `ROS_DOMAIN_ID`, a topic
    /// name) is not usable; the user's to fix.
    #[error("{what}: {message}")]
    Config {
        /// The setting, with where it came from.
        what: String,
        /// Why.
        message: String,
    },
    /// Zenoh refused an operation (opening the session, declaring an entity).
    #[error("zenoh: {what}: {message}")]
    Zenoh {
        /// The operation.
        what: String,
        /// Zenoh's message.
        message: String,
    },
    /// RustDDS refused an operation (the participant, a topic, a reader or writer, a
    /// write).
    #[error("dds: {what}: {message}")]
    Dds {
        /// The operation.
        what: String,
        /// RustDDS's message.
        message: String,
    },
    /// The recording (`--record`) could not be started or finished.
    #[error("recording {path}: {message}")]
    Record {
        /// The bag.
        path: String,
        /// Why.
        message: String,
    },
    /// The engine failed.
    #[error(transparent)]
    Engine(#[from] ReconError),
}

impl RosError {
    /// True when the error is the user's input (exit code 2).
    pub fn is_bad_input(&self) -> bool {
        match self {
            RosError::Config { .. } => true,
            RosError::Zenoh { .. } | RosError::Dds { .. } | RosError::Record { .. } => false,
            RosError::Engine(e) => e.is_bad_input(),
        }
    }

    pub(crate) fn zenoh(what: impl Into<String>, e: impl std::fmt::Display) -> Self {
        RosError::Zenoh {
            what: what.into(),
            message: e.to_string(),
        }
    }
}
