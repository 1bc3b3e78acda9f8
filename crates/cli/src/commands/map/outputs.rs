//! Output files of `semcell map`: the format from the extension, and the settings
//! record next to the first output.

use std::path::{Path, PathBuf};

use crate::exit::bad_input;

/// An output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// OctoMap binary (maximum likelihood).
    Bt,
    /// OctoMap ColorOcTree (full log-odds).
    Ot,
    /// Occupied leaf centres.
    Ply,
}

/// The format of an output path, from its extension (bad input when unknown).
pub fn format_of(path: &Path) -> anyhow::Result<Format> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("bt") => Ok(Format::Bt),
        Some("ot") => Ok(Format::Ot),
        Some("ply") => Ok(Format::Ply),
        _ => Err(bad_input(anyhow::anyhow!(
            "output {path:?}: unknown extension (use .bt, .ot or .ply)"
        ))),
    }
}

/// `<output>.map.json`.
pub fn record_path(output: &Path) -> PathBuf {
    let mut name = output
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(".map.json");
    output.with_file_name(name)
}
