//! `semcell demo`: the whole story on built-in data.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use semcell_recon::demo::{run_demo, DemoSource};

use super::models::ModelArgs;
use super::offline::recon_error;

const HELP: &str = "\
Runs the whole story: surveys the static objects of a work cell, sets an ontology
(which tool lives where, for which task), asks for a tool, and prints the answer: where
it is in 3D, on what, for which task. Runs the real networks on the real TUM fr1/desk
frame committed in data/sample: the detector yolov12n when `semcell models fetch` has
installed it, else the committed YOLOX-nano, and the committed DeepLabV3 segmenter;
it prints which models and which backend. `--synthetic` runs the synthetic work cell
with oracle perception instead.

Writes OUT/cell/ (the cell store: survey/overlay.png, online/0001-*/overlay.png,
cloud.ply, map.bt, map.ot, scene.json) and, for the synthetic cell, OUT/synthetic-cell/.

Examples:
  semcell demo                       # into ./semcell-demo
  semcell demo --out /tmp/demo
  semcell demo --synthetic           # the synthetic cell with oracle perception
  semcell demo --backend tract       # the pure-Rust backend even when ONNX Runtime is here
  semcell demo --detector yolox-nano # the committed detector even when yolov12n is fetched";

/// Arguments of `semcell demo`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP, verbatim_doc_comment)]
pub struct Args {
    /// Output folder.
    #[arg(long, short, value_name = "DIR", default_value = "semcell-demo")]
    out: PathBuf,
    /// Use the synthetic cell with oracle perception instead of the real frame and networks.
    #[arg(long)]
    synthetic: bool,
    /// The detector spec to run on the real frame [default: yolov12n when fetched, else
    /// the committed yolox-nano].
    #[arg(long, value_name = "NAME", conflicts_with = "synthetic")]
    detector: Option<String>,
    #[command(flatten)]
    models: ModelArgs,
}

/// Runs `semcell demo`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let t0 = Instant::now();
    let dirs = args.models.dirs();
    let mut source = DemoSource::choose(&dirs, args.synthetic);
    if let (DemoSource::Real { detector, .. }, Some(name)) = (&mut source, &args.detector) {
        args.models.find(name)?;
        detector.clone_from(name);
    }
    println!("semcell demo on {}", source.describe());
    let backend = match source {
        DemoSource::Real { .. } => {
            let choice = args.models.backend_choice();
            // On a terminal `resolve_backend` has just printed it on stderr.
            if !std::io::stderr().is_terminal() {
                println!("backend: {choice}");
            }
            args.models.backend_options()
        }
        DemoSource::Synthetic { .. } => Default::default(),
    };
    let report = run_demo(&args.out, source, &dirs, &backend).map_err(recon_error)?;
    if let Some(p) = &report.perception {
        println!("perception: {p}");
    }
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
