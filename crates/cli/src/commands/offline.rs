//! `semcell offline`: survey a cell's static objects into its store. Also the argument
//! groups and helpers `semcell online` and `semcell demo` share (the cell, the frame,
//! the perception pipeline).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Context;
use semcell_core::{Image, Intrinsics, RgbdFrame};
use semcell_perception::segment::SegmentConfig;
use semcell_recon::config::StageConfig;
use semcell_recon::perceiver::Perceiver;
use semcell_recon::perception::{load_perception, SegmenterChoice};
use semcell_recon::{Engine, OraclePerceiver, ReconError};

use super::models::ModelArgs;
use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const HELP: &str = "\
Surveys the static objects of one frame (tables, chairs, shelves, tv, ... and work
surfaces found as horizontal planes in the depth image) and stores the survey in the
cell directory: survey/static.json (label, score, box, centroid in pixels and metres,
3D box, plane), survey/static_labels.png, survey/overlay.png, survey/config.json.

Examples:
  # A TUM frame with the default detector (run `semcell models fetch` once)
  semcell offline --cell desk-cell --dataset ../shared/data/rgbd/tum_fr1_desk --frame 0
  # Explicit files
  semcell offline --cell c --color rgb.png --depth d.png --intrinsics 525,525,319.5,239.5
  # A COCO image (2D only: no depth, so no 3D and no surfaces)
  semcell offline --cell coco-cell --image ../shared/data/images/000000002431.jpg
  # A synthetic cell with oracle perception (its truth labels instead of a network)
  semcell synth --out synth --seed 1
  semcell offline --cell synth-cell --dataset synth --oracle
  # Another set of static classes
  echo '{\"offline\": {\"static_classes\": [\"dining table\", \"surface\"]}}' > stages.json
  semcell offline --cell c --dataset ../shared/data/rgbd/tum_fr1_desk --config stages.json
Config fields (all optional): offline.static_classes, offline.geometry {max_depth_m,
aabb_trim_frac}, offline.surfaces {stride, distance_m, max_tilt_deg, ...},
offline.world_up [0, 0, 1]; online.roi {margin_frac, margin_px, clearance_m},
online.support {plane_tolerance_m, extent_margin_m}, online.map {resolution_m,
ray_casting, stride}; each run's effective config is written next to its results.";

/// Where the cell, the frame and the perception come from.
#[derive(Debug, Clone, clap::Args)]
pub struct CellArgs {
    /// The cell store directory (created when missing).
    #[arg(long, value_name = "DIR")]
    pub cell: PathBuf,
    #[command(flatten)]
    pub frames: FrameArgs,
    /// A colour image without depth (2D only: regions and masks, no 3D).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["dataset", "color"])]
    pub image: Option<PathBuf>,
    #[command(flatten)]
    pub perception: PerceptionArgs,
    /// Stage config (JSON: {"offline": {...}, "online": {...}}; every field optional).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Up in the dataset's world: `auto` keeps the config's world_up, z for TUM and
    /// synthetic cells, else estimates it from the sequence's horizontal planes; or
    /// `X,Y,Z`.
    #[arg(long, value_name = "auto|X,Y,Z", default_value = "auto")]
    pub world_up: String,
}

/// Which perception pipeline to use.
#[derive(Debug, Clone, clap::Args)]
#[command(next_help_heading = "Perception")]
pub struct PerceptionArgs {
    /// Detector: a spec name on the models path, or a spec file
    /// [default: yolov12n when fetched, else the committed yolox-nano].
    #[arg(long, value_name = "NAME")]
    pub detector: Option<String>,
    /// Segmenter for the classes it knows, or `none` for depth-based masks only
    /// [default: deeplabv3 when its model is on the path].
    #[arg(long, value_name = "NAME")]
    pub segmenter: Option<String>,
    /// Oracle perception: read the truth labels of the synthetic cell given with
    /// --dataset (written by `semcell synth`) instead of running models.
    #[arg(long)]
    pub oracle: bool,
    /// Segmentation settings of the models' perception: TOML with the fields of
    /// SegmentConfig, as `semcell segment --config` reads it (e.g. `[depth]
    /// max_gap_px = 0`) [default: SegmentConfig's defaults].
    #[arg(long, value_name = "FILE")]
    pub segment_config: Option<PathBuf>,
    #[command(flatten)]
    pub models: ModelArgs,
}

/// Arguments of `semcell offline`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP, verbatim_doc_comment)]
pub struct Args {
    #[command(flatten)]
    cell: CellArgs,
    /// Print the survey as JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// Runs `semcell offline`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (frame, input) = args.cell.frame()?;
    let engine = args.cell.engine()?;
    let run = engine
        .survey(&frame, input, &|_, _| {})
        .map_err(recon_error)?;
    let s = &run.output.survey;
    if args.json {
        println!("{}", serde_json::to_string_pretty(s)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!("survey of {} by {}:", s.frame.name, s.perceiver);
    for o in &s.objects {
        let at = o
            .geometry
            .map(|g| g.centroid_m)
            .map(|c| format!("({:.3}, {:.3}, {:.3}) m", c[0], c[1], c[2]))
            .unwrap_or_else(|| "no depth".into());
        let b = o.bbox;
        println!(
            "  {:<18} score {:.2}  box [{:.0}, {:.0}, {:.0}, {:.0}]  {} px  centroid {at}",
            o.name(),
            o.score,
            b.x0,
            b.y0,
            b.x1,
            b.y1,
            o.pixels
        );
    }
    if s.objects.is_empty() {
        println!("  (no static object found)");
    }
    println!("written to {}", run.dir.display());
    Ok(ExitCode::SUCCESS)
}

impl CellArgs {
    /// The stage config (`--config`, else the defaults), with up as `--world-up` says
    /// (the choice is announced: `models::announce`).
    pub fn stage_config(&self) -> anyhow::Result<StageConfig> {
        let (mut config, sets_up) = match &self.config {
            Some(p) => {
                let config = StageConfig::from_file(p).bad_input()?;
                let text = std::fs::read_to_string(p).unwrap_or_default();
                (config, crate::world_up::config_sets_up(&text))
            }
            None => (StageConfig::default(), false),
        };
        let source = match self.image {
            Some(_) => None,
            None => Some(self.frames.open()?),
        };
        let dataset = source.as_ref().and_then(|s| s.dataset());
        if let Some(line) = crate::world_up::resolve(&self.world_up, &mut config, sets_up, dataset)?
        {
            super::models::announce(&line);
        }
        Ok(config)
    }

    /// The frame and a description of it for the provenance record.
    pub fn frame(&self) -> anyhow::Result<(RgbdFrame, serde_json::Value)> {
        if let Some(image) = &self.image {
            let frame = image_only_frame(image)?;
            return Ok((frame, serde_json::json!({"image": image, "depth": null})));
        }
        let source = self.frames.open()?;
        let frame = source.single()?;
        Ok((
            frame,
            serde_json::json!({"input": source.describe(), "frame": source.dataset_index(0)}),
        ))
    }

    /// The perceiver: the oracle for `--oracle`, else the models (loaded once).
    pub fn perceiver(&self) -> anyhow::Result<Arc<dyn Perceiver>> {
        self.perception.perceiver(self.frames.dataset.as_deref())
    }

    /// An engine over the cell with the perceiver for both stages.
    pub fn engine(&self) -> anyhow::Result<Engine> {
        let perceiver = self.perceiver()?;
        let config = self.stage_config()?;
        Engine::open(&self.cell, perceiver.clone(), perceiver, config).map_err(recon_error)
    }
}

impl PerceptionArgs {
    /// The perceiver: the oracle of the synthetic cell `dataset` for `--oracle`, else
    /// the models (loaded once).
    pub fn perceiver(&self, dataset: Option<&Path>) -> anyhow::Result<Arc<dyn Perceiver>> {
        let p = self;
        if p.oracle {
            let Some(dir) = dataset else {
                return Err(bad_input(anyhow::anyhow!(
                    "--oracle needs --dataset DIR, a cell written by `semcell synth`"
                )));
            };
            let oracle = OraclePerceiver::from_dir(dir).map_err(recon_error)?;
            return Ok(Arc::new(oracle));
        }
        let config = p.segment_config()?;
        let dirs = p.models.dirs();
        let detector = super::models::detector_or_default(p.detector.as_deref(), &dirs);
        let loaded = load_perception(
            &dirs,
            &detector,
            &SegmenterChoice::from_arg(p.segmenter.as_deref()),
            &p.models.backend_options(),
            config,
        )
        .map_err(recon_error)
        .context("loading the perception models")?;
        Ok(Arc::new(loaded.perceiver))
    }

    /// The segmentation settings of `--segment-config`, else the defaults.
    pub fn segment_config(&self) -> anyhow::Result<SegmentConfig> {
        match &self.segment_config {
            Some(path) => SegmentConfig::from_file(path).bad_input(),
            None => Ok(SegmentConfig::default()),
        }
    }
}

/// A frame from a colour image alone: depth "no measurement" everywhere, intrinsics
/// of a 60-degree camera (unused without depth).
pub fn image_only_frame(path: &Path) -> anyhow::Result<RgbdFrame> {
    let color = semcell_io::read_color(path).bad_input()?;
    let (w, h) = color.size();
    let f = w.max(h) as f64;
    let k = Intrinsics::new(f, f, (w as f64 - 1.0) / 2.0, (h as f64 - 1.0) / 2.0, w, h);
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "image".into());
    RgbdFrame::new(color, Image::filled(w, h, 0u16), 1000.0, k, name)
        .with_context(|| format!("{}", path.display()))
        .bad_input()
}

/// A reconstruction error, marked as bad input when it is the user's.
pub fn recon_error(e: ReconError) -> anyhow::Error {
    if e.is_bad_input() {
        bad_input(e)
    } else {
        anyhow::Error::new(e)
    }
}
