//! `semcell eval` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell eval`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell eval`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell eval` is not built yet")
}
