//! `semcell synth` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell synth`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell synth`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell synth` is not built yet")
}
