//! `semcell bench perception` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell bench perception`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell bench perception`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell bench perception` is not built yet")
}
