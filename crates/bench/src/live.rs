//! The live map's figures (`semcell bench live`): on a real posed sequence, the
//! stability figures ([`real`]) and the held-back frames ([`held_back`]); on synthetic
//! sequences, the figures against the exact truth ([`sequence`]), with any perceiver
//! (the oracle or the real detector + depth segmentation).
//!
//! Perception runs once per frame, on the whole frame ([`perceive_all`]); the runs that
//! follow fuse the same objects, so the figures differ only by the map's rules.
//!
//! ```
//! use semcell_bench::live::RealFiguresConfig;
//! let c = RealFiguresConfig::default();
//! assert_eq!((c.hold_every, c.stride, c.min_jitter_frames), (5, 4, 20));
//! ```

pub mod held_back;
pub mod real;
pub mod sequence;

use semcell_core::{RgbdFrame, SegmentedObject};
use semcell_live::{LiveConfig, LiveError};
use semcell_recon::Perceiver;
use serde::Serialize;

/// Settings of the real-sequence figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RealFiguresConfig {
    /// The live map's settings.
    pub live: LiveConfig,
    /// Every this many frames one is held back ([`held_back`]).
    pub hold_every: usize,
    /// Sample grid stride of the held-back comparison, pixels.
    pub stride: u32,
    /// Observations an instance needs for a jitter figure.
    pub min_jitter_frames: usize,
}

impl Default for RealFiguresConfig {
    fn default() -> Self {
        Self {
            live: LiveConfig::default(),
            hold_every: 5,
            stride: 4,
            min_jitter_frames: 20,
        }
    }
}

/// The figures of a real posed sequence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RealFigures {
    /// Instance count, label changes and centroid jitter, every frame fused.
    pub stability: real::Stability,
    /// Held-back frames: the map's labels against the warped previous frame's.
    pub held_back: held_back::HeldBack,
}

/// Each frame with its perceived objects (whole frame, all of `perceiver`'s classes).
pub fn perceive_all(
    frames: impl IntoIterator<Item = Result<RgbdFrame, LiveError>>,
    perceiver: &dyn Perceiver,
) -> Result<Vec<(RgbdFrame, Vec<SegmentedObject>)>, LiveError> {
    let classes = perceiver.labels();
    frames
        .into_iter()
        .map(|f| {
            let f = f?;
            let objects = perceiver.perceive(&f, &classes, None)?.objects;
            Ok((f, objects))
        })
        .collect()
}

/// Both real-sequence measurements on the same perceived frames.
pub fn real_figures(
    frames: &[(RgbdFrame, Vec<SegmentedObject>)],
    config: &RealFiguresConfig,
) -> Result<RealFigures, LiveError> {
    Ok(RealFigures {
        stability: real::stability(frames, &config.live, config.min_jitter_frames)?,
        held_back: held_back::held_back(frames, &config.live, config.hold_every, config.stride)?,
    })
}
