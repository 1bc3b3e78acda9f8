//! `semcell bench cloud` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell bench cloud`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell bench cloud`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell bench cloud` is not built yet")
}
