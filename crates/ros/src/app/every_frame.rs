//! `--cloud-every-frame`: the online stage on each new frame, and the latency from the
//! frame's arrival to its cloud's publication.
//!
//! A frame "arrives" when its last message (colour, depth, camera info or pose) reaches
//! the assembler and the frame is made; its cloud is "published" when the `PointCloud2`
//! put returns (before a `--record` bag write). Frames made while a job runs (a
//! service's, or the previous frame's) are skipped and counted, not queued: the node
//! keeps up with the camera by dropping, never by lagging. Frames made before a survey is stored are skipped too (the online stage
//! searches the surveyed regions).

use std::sync::{Arc, Mutex};

use super::jobs::{self, JobSlot};
use super::Shared;

/// Most latency samples kept (8 bytes each); later frames are counted, not sampled.
pub const MAX_SAMPLES: usize = 100_000;

/// What the per-frame mode measured.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrameLatency {
    /// Arrival to cloud published, milliseconds, per reconstructed frame (at most
    /// [`MAX_SAMPLES`]).
    pub latency_ms: Vec<f64>,
    /// Frames reconstructed.
    pub reconstructed: u64,
    /// Frames skipped because a job was running.
    pub skipped_busy: u64,
    /// Frames skipped because no survey was stored yet.
    pub skipped_no_survey: u64,
    /// Frames whose reconstruction failed (each logged).
    pub failed: u64,
}

/// The per-frame mode's state.
#[derive(Default)]
pub(crate) struct EveryFrame {
    seen: u64,
    pub stats: Arc<Mutex<FrameLatency>>,
}

impl EveryFrame {
    /// Starts a reconstruction of the latest frame when one was made since the last call
    /// and the job slot is free.
    pub fn poll(&mut self, shared: &Arc<Shared>) {
        let made = {
            let f = shared.frames.lock().unwrap_or_else(|e| e.into_inner());
            f.frames_made()
        };
        if made == self.seen {
            return;
        }
        let new = made - self.seen;
        self.seen = made;
        let stats = self.stats.clone();
        let mut s = stats.lock().unwrap_or_else(|e| e.into_inner());
        // All but the latest new frame were never looked at: skipped while busy.
        s.skipped_busy += new - 1;
        if !matches!(shared.engine.stored_survey(), Ok(Some(_))) {
            s.skipped_no_survey += 1;
            return;
        }
        let Some(slot) = JobSlot::take(shared) else {
            s.skipped_busy += 1;
            return;
        };
        drop(s);
        let shared = shared.clone();
        std::thread::spawn(move || {
            let outcome = jobs::reconstruct(&shared, None);
            drop(slot);
            let mut s = stats.lock().unwrap_or_else(|e| e.into_inner());
            match outcome {
                Ok((_, timing)) => {
                    s.reconstructed += 1;
                    if s.latency_ms.len() < MAX_SAMPLES {
                        s.latency_ms.push(timing.cloud_age.as_secs_f64() * 1e3);
                    }
                }
                Err(e) => {
                    s.failed += 1;
                    tracing::warn!("per-frame reconstruction: {e}");
                }
            }
        });
    }
}
