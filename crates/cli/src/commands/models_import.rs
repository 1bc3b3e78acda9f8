//! `semcell models import-darknet NET.cfg NET.weights`: a Darknet network as a semcell
//! model (`DIR/NAME.onnx`, `DIR/NAME.toml`, `DIR/NAME.txt`), through
//! `semcell_perception::darknet_import`.

use std::path::PathBuf;
use std::process::ExitCode;

use semcell_perception::darknet_import::{import_darknet, DarknetImportOptions};

use super::models::perception_error;

/// Arguments of `semcell models import-darknet`.
#[derive(Debug, clap::Args)]
pub struct ImportDarknetArgs {
    /// The network definition (Darknet `.cfg`).
    cfg: PathBuf,
    /// Its trained weights (Darknet `.weights`).
    weights: PathBuf,
    /// Class names, one a line (Darknet `.names`); default `class_0`, `class_1`, ...
    #[arg(long)]
    names: Option<PathBuf>,
    /// Folder to write into (created if needed); use it as `--models DIR`.
    #[arg(long, default_value = "models")]
    out: PathBuf,
    /// Model name (file names and spec name); default: the cfg's file stem.
    #[arg(long)]
    name: Option<String>,
    /// Input size WxH instead of the cfg's [net] width/height (multiples of 32).
    #[arg(long, value_parser = parse_size)]
    size: Option<(usize, usize)>,
}

fn parse_size(s: &str) -> Result<(usize, usize), String> {
    let (w, h) = s
        .split_once('x')
        .ok_or_else(|| format!("{s:?}: expected WxH, e.g. 416x416"))?;
    let n = |v: &str| {
        v.parse::<usize>()
            .ok()
            .filter(|&v| v > 0)
            .ok_or_else(|| format!("{s:?}: {v:?} is not a positive integer"))
    };
    Ok((n(w)?, n(h)?))
}

/// Runs the import and prints what was written.
pub fn run(args: ImportDarknetArgs) -> anyhow::Result<ExitCode> {
    let mut options = DarknetImportOptions {
        names: args.names,
        name: args.name,
        ..Default::default()
    };
    options.graph.input_size = args.size;
    let report =
        import_darknet(&args.cfg, &args.weights, &args.out, &options).map_err(perception_error)?;
    println!(
        "imported {} ({} layers, {} ONNX nodes): {}, {}, {}",
        report.name,
        report.layers,
        report.nodes,
        report.onnx.display(),
        report.spec.display(),
        report.labels.display()
    );
    println!(
        "run it with: semcell detect --models {} --model {} IMAGE",
        args.out.display(),
        report.name
    );
    Ok(ExitCode::SUCCESS)
}
