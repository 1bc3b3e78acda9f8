//! `semcell map` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell map`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell map`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell map` is not built yet")
}
