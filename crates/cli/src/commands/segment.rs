//! `semcell segment` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell segment`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell segment`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell segment` is not built yet")
}
