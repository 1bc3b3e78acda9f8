//! `semcell online` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell online`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell online`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell online` is not built yet")
}
