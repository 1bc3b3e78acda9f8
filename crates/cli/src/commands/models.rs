//! `semcell models` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell models`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell models`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell models` is not built yet")
}
