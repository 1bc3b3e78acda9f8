//! `semcell demo`: the whole story on built-in data.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use semcell_recon::demo::{run_demo, DemoSource};

use super::models::ModelArgs;
use super::offline::recon_error;

const HELP: &str = "\
Runs the whole story: surveys the static objects of a work cell, sets an ontology
(which tool lives where, for which task), asks for a tool, and prints the answer: where
it is in 3D, on what, for which task. Uses a real TUM fr1/desk frame with the real
default detector when both are present (../shared/data, and `semcell models fetch`
run once), else the synthetic work cell with oracle perception; it says which.

Writes OUT/cell/ (the cell store: survey/overlay.png, online/0001-*/overlay.png,
cloud.ply, map.bt, map.ot, scene.json) and, for the synthetic cell, OUT/synthetic-cell/.

Examples:
  semcell demo                       # into ./semcell-demo
  semcell demo --out /tmp/demo
  semcell demo --synthetic           # the synthetic cell even when real data is here";

/// Arguments of `semcell demo`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP, verbatim_doc_comment)]
pub struct Args {
    /// Output folder.
    #[arg(long, short, value_name = "DIR", default_value = "semcell-demo")]
    out: PathBuf,
    /// Use the synthetic cell with oracle perception even when real data is present.
    #[arg(long)]
    synthetic: bool,
    #[command(flatten)]
    models: ModelArgs,
}

/// Runs `semcell demo`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let t0 = Instant::now();
    let dirs = args.models.dirs();
    let source = DemoSource::choose(&dirs, args.synthetic);
    println!("semcell demo on {}", source.describe());
    let report = run_demo(&args.out, source, &dirs).map_err(recon_error)?;
    println!("1. offline survey: {}", report.statics.join(", "));
    println!("2. ontology:");
    for r in report.ontology.relations() {
        println!("     {r}");
    }
    println!("3. online request, answer:");
    for a in &report.answers {
        println!("     {}", a.summary);
    }
    let found = report.answers.iter().filter(|a| a.found).count();
    println!(
        "   {found} of {} objects found, in {:.1} s",
        report.answers.len(),
        t0.elapsed().as_secs_f64()
    );
    println!("Look at:");
    println!(
        "  {}  (static objects)",
        report.survey_dir.join("overlay.png").display()
    );
    println!(
        "  {}  (regions searched, merged labels, found objects)",
        report.online_dir.join("overlay.png").display()
    );
    println!(
        "  {}  (semantic point cloud; MeshLab, CloudCompare)",
        report.online_dir.join("cloud.ply").display()
    );
    println!(
        "  {}  (OctoMap; octovis)",
        report.online_dir.join("map.ot").display()
    );
    println!(
        "  {}  (the answers as JSON)",
        report.online_dir.join("scene.json").display()
    );
    Ok(ExitCode::SUCCESS)
}
