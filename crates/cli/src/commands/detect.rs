//! `semcell detect` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell detect`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell detect`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell detect` is not built yet")
}
