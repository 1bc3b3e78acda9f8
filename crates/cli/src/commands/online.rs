//! `semcell online`: find tools in the regions the ontology gives; the 3D answer.

use std::process::ExitCode;

use semcell_recon::OnlineRequest;

use super::offline::{recon_error, CellArgs};

const HELP: &str = "\
Searches the frame for a tool only inside the regions of the static objects the
ontology relates it to (their surveyed boxes, with a margin), segments what it finds,
merges the dynamic masks over the static labels and projects them with depth into a
semantic point cloud and an OctoMap octree. Prints, per object: score, 3D centroid
(camera frame, and world frame when posed), what it lies on or in (decided by 3D
geometry: support plane or box), and the task. Results go to CELL/online/NNNN-OBJECT/:
scene.json, labels.png, overlay.png, cloud.ply, map.bt, map.ot (+ .labels.json),
config.json. An object not found is reported (exit code 0); --fallback then searches
the whole frame.

Examples:
  TUM=../shared/data/rgbd/tum_fr1_desk
  semcell offline --cell desk-cell --dataset $TUM --frame 0
  semcell ontology set keyboard --on surface --task typing --cell desk-cell
  semcell online --cell desk-cell --dataset $TUM --frame 0 --find keyboard
  # Every object the ontology names, whole frame when not in its regions
  semcell online --cell desk-cell --dataset $TUM --fallback
  # 2D only (a COCO image): cups searched only in the dining table's box
  semcell ontology set cup --on \"dining table\" --task drinking --cell coco-cell
  semcell online --cell coco-cell --image ../shared/data/images/000000002431.jpg --find cup
  # A synthetic cell with oracle perception (copy its ontology into the cell first)
  semcell online --cell synth-cell --dataset synth --oracle --json";

/// Arguments of `semcell online`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP, verbatim_doc_comment)]
pub struct Args {
    #[command(flatten)]
    cell: CellArgs,
    /// The object to find [default: every dynamic object of the ontology].
    #[arg(long, value_name = "OBJECT")]
    find: Option<String>,
    /// Search the whole frame for objects not found in their regions.
    #[arg(long)]
    fallback: bool,
    /// Print scene.json instead of the answers.
    #[arg(long)]
    json: bool,
}

/// Runs `semcell online`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (frame, input) = args.cell.frame()?;
    let engine = args.cell.engine()?;
    let request = OnlineRequest {
        object: args.find.clone(),
        fallback: args.fallback,
    };
    let run = engine
        .reconstruct(&frame, &request, input, &|_, _| {})
        .map_err(recon_error)?;
    let r = &run.output.record;
    if args.json {
        println!("{}", serde_json::to_string_pretty(r)?);
        return Ok(ExitCode::SUCCESS);
    }
    for a in &r.answers {
        println!("{}", a.summary);
    }
    println!(
        "searched {} of {} pixels ({:.1} %); cloud {} points, octree {} leaves at {} m",
        r.examined_px,
        r.frame_px,
        100.0 * r.examined_px as f64 / r.frame_px.max(1) as f64,
        r.cloud_points,
        r.octree_leaves,
        r.resolution_m
    );
    println!("written to {}", run.dir.display());
    Ok(ExitCode::SUCCESS)
}
