//! `semcell cloud` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell cloud`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell cloud`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell cloud` is not built yet")
}
