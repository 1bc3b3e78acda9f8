//! `semcell bench octree` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell bench octree`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell bench octree`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell bench octree` is not built yet")
}
