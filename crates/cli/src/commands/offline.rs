//! `semcell offline` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell offline`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell offline`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell offline` is not built yet")
}
