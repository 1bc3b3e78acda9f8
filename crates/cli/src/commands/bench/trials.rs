//! `semcell bench trials` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell bench trials`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell bench trials`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell bench trials` is not built yet")
}
