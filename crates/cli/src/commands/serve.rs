//! `semcell serve`: the HTTP API and the operator page for one work cell.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Context;
use semcell_server::{CellService, ServerConfig};

use crate::exit::ResultExt;

const EXAMPLES: &str = "Examples:
  semcell serve --cell cells/bench1
      # the page at http://127.0.0.1:8080 (loopback only)
  semcell serve --cell cells/bench1 --data ../shared/data/rgbd --addr 127.0.0.1:9000
      # requests may also name frames under ../shared/data/rgbd
  curl -X POST 'http://127.0.0.1:8080/api/survey?wait=true'
  curl -X PUT http://127.0.0.1:8080/api/ontology -H 'content-type: application/json' \\
       -d '{\"dynamic\": \"keyboard\", \"static\": \"surface\", \"task\": \"typing\"}'
  curl -X POST 'http://127.0.0.1:8080/api/reconstruct?wait=true' \\
       -H 'content-type: application/json' -d '{\"object\": \"keyboard\"}'
  curl http://127.0.0.1:8080/api/results/online

The API is described in api/openapi.yaml (also served at /api/openapi.yaml). One job runs
at a time: a survey or reconstruction requested while one runs is refused with 409.";

/// Arguments of `semcell serve`.
#[derive(Debug, clap::Args)]
#[command(after_help = EXAMPLES)]
pub struct Args {
    /// The cell directory (its store: ontology, survey, online results).
    #[arg(long)]
    pub cell: PathBuf,
    /// Address to listen on. Loopback by default; a non-loopback address exposes the
    /// cell to the network without authentication.
    #[arg(long, default_value = "127.0.0.1:8080")]
    pub addr: SocketAddr,
    /// A further directory request paths may name (repeatable); paths outside the cell
    /// and these are refused with 403.
    #[arg(long = "data")]
    pub data_roots: Vec<PathBuf>,
    /// Largest request body accepted, MiB.
    #[arg(long, default_value_t = 32)]
    pub body_limit_mib: usize,
}

/// Runs `semcell serve`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if !args.cell.is_dir() {
        return Err(anyhow::anyhow!(
            "cell directory {:?} does not exist",
            args.cell
        ))
        .bad_input();
    }
    for d in &args.data_roots {
        if !d.is_dir() {
            return Err(anyhow::anyhow!("data root {d:?} is not a directory")).bad_input();
        }
    }
    let config = ServerConfig {
        addr: args.addr,
        cell_dir: args.cell.clone(),
        data_roots: args.data_roots.clone(),
        body_limit_bytes: args.body_limit_mib.saturating_mul(1024 * 1024),
    };
    let service = open_service(&args.cell)?;
    semcell_server::run_blocking(service, config, |addr| {
        eprintln!(
            "semcell: serving cell {} at http://{addr} (Ctrl-C stops)",
            args.cell.display()
        );
    })
    .with_context(|| format!("serving cell {:?}", args.cell))?;
    Ok(ExitCode::SUCCESS)
}

/// The engine behind the server, as a [`CellService`].
///
/// The long-lived engine of `semcell-recon` (issue 4) is not built yet; when it is, its
/// adapter is returned here and nothing else in the server changes.
fn open_service(cell: &Path) -> anyhow::Result<Arc<dyn CellService>> {
    anyhow::bail!(
        "cannot serve cell {cell:?}: the reconstruction engine (semcell-recon) does not \
         implement semcell_server::CellService yet; the server and page are tested against \
         the test service in crates/server/tests"
    )
}
