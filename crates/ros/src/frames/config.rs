//! The pairing rules' settings.

use super::TfFrames;

/// How frames are assembled.
#[derive(Debug, Clone, PartialEq)]
pub struct PairingConfig {
    /// Colour/depth and pose tolerance, seconds (the bag reader's 0.02 s by default).
    pub max_dt_s: f64,
    /// Units per metre of 16-bit depth (REP-118: millimetres, 1000); 32FC1 metres are
    /// converted to these units.
    pub depth_scale: f64,
    /// Whether a frame needs a pose (else frames without one are made unposed).
    pub require_pose: bool,
    /// Colour and depth messages waiting for their partners, at most.
    pub queue: usize,
    /// Poses from the tf tree in these frames (else from `PoseStamped` messages).
    pub tf: Option<TfFrames>,
}

impl Default for PairingConfig {
    fn default() -> Self {
        Self {
            max_dt_s: semcell_io::rosbag::BagOptions::default().max_dt_s,
            depth_scale: 1000.0,
            require_pose: true,
            queue: 8,
            tf: None,
        }
    }
}
