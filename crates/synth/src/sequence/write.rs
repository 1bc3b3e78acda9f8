//! Writing a sequence: the cell's folder (3DMatch layout, label images, `cell.json`)
//! plus `truth/sequence.json` with the config, the events and every frame's truth.
//! The whole folder is written by `semcell_io::atomic_dir`.

use std::path::Path;

use serde_json::json;

use super::super::write::{check_output, write_json};
use super::{Sequence, SynthError};

/// `truth/sequence.json`'s `format` field.
pub const SEQUENCE_FORMAT: &str = "semcell-synth-sequence";

impl Sequence {
    /// Writes the sequence into `dir` (replaced only when it holds a previous synthetic
    /// cell and `replace` is true).
    pub fn write(&self, dir: impl AsRef<Path>, replace: bool) -> Result<(), SynthError> {
        let dir = dir.as_ref();
        check_output(dir, replace)?;
        semcell_io::atomic_dir(dir, |tmp| {
            self.cell.write_into(tmp)?;
            write_json(
                &tmp.join("truth").join("sequence.json"),
                &json!({
                    "format": SEQUENCE_FORMAT,
                    "version": 1,
                    "config": self.config,
                    "frame_time": "frame index; one frame per step",
                    "events": self.events,
                    "frames": self.truth,
                }),
            )
        })?;
        tracing::info!(
            ?dir,
            frames = self.truth.len(),
            "synthetic sequence written"
        );
        Ok(())
    }
}
