//! `semcell bench`: one submodule per benchmark family (map, perception, trials).

use std::process::ExitCode;

/// Arguments of `semcell bench`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell bench`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell bench` is not built yet")
}
