//! `semcell demo` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell demo`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell demo`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell demo` is not built yet")
}
