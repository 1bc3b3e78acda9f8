//! `semcell ontology` (not built yet).

use std::process::ExitCode;

/// Arguments of `semcell ontology`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `semcell ontology`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`semcell ontology` is not built yet")
}
