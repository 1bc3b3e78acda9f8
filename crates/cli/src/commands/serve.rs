//! `semcell serve` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell serve`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell serve`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell serve` is not built yet")
}
