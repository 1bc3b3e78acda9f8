//! `semcell live`: fuse a posed sequence into the cell's live map (occupancy, per-leaf
//! classes, object instances with change detection), saved to the cell store every N
//! frames and at the end.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use semcell_live::{run as run_live, LiveConfig, LiveError, LiveMap, RunOptions};
use semcell_recon::store::CellStore;
use semcell_ros::record::live::{LiveRecorder, LiveTopics};

use super::offline::{recon_error, CellArgs, PerceptionArgs};
use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const HELP: &str = "\
Fuses every frame of a posed sequence into the cell's live map: OctoMap occupancy plus
a class distribution per leaf, object instances (class, oriented box, centroid, first
and last seen, state tentative/confirmed/absent/moved) and change detection (a tool
taken away is found absent and its leaves cleared, a tool put elsewhere is reported
moved, an occluded one is kept, people are never mapped). Writes <cell>/live/:
map.semcell (exact, versioned), instances.json, summary.json, map.bt, map.ot +
map.ot.labels.json (OctoMap-readable, labels as colours), instances/<id>.ply (the
instance's cells) and instances/<id>.json (oriented box, centroid, state, times).

Perception runs on the whole frame every --keyframe-every frames and in between only
where the measured depth disagrees with the map rendered into the view, on the regions
of the --find objects (and of the static objects the ontology puts them on) and on
instances not yet confirmed; frames where nothing changed update geometry only. Each
frame's path and cost go to <cell>/live-run.json.

Examples:
  # A synthetic sequence with oracle perception (its truth labels)
  semcell synth --sequence --out seq --seed 1
  semcell live --cell seq-cell --dataset seq --oracle
  # Go on from the saved map (the frames it already holds are skipped)
  semcell live --cell seq-cell --dataset seq --oracle --resume
  # A real posed sequence with the default detector, saved every 10 frames
  semcell live --cell shelf-cell --dataset ../shared/data/rgbd/apc_shelf --every 10
  # Look for the screwdriver in every frame; perceive whole frames every 20
  semcell live --cell seq-cell --dataset seq --oracle --find screwdriver --keyframe-every 20
  # Record what the map publishes, for `ros2 bag play` and RViz
  semcell live --cell seq-cell --dataset seq --oracle --record live.mcap
  # Where is the bottle? From the saved map alone
  semcell live --cell shelf-cell --where bottle
  # Another resolution or any LiveConfig field
  semcell live --cell c --dataset seq --oracle --resolution 0.01 --live-config live.json";

/// Arguments of `semcell live`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP)]
pub struct Args {
    /// The cell store directory (created when missing); the map goes to <cell>/live.
    #[arg(long, value_name = "DIR")]
    cell: PathBuf,
    #[command(flatten)]
    frames: FrameArgs,
    #[command(flatten)]
    perception: PerceptionArgs,
    /// Save every N frames (0: only at the end).
    #[arg(long, value_name = "N", default_value_t = 20)]
    every: usize,
    /// Load the saved live map and go on with the frames it does not hold yet.
    #[arg(long)]
    resume: bool,
    /// Leaf size, metres [default: 0.02].
    #[arg(long, value_name = "M")]
    resolution: Option<f64>,
    /// A JSON file with LiveConfig fields (every field optional).
    #[arg(long, value_name = "FILE")]
    live_config: Option<PathBuf>,
    /// Perceive the whole frame every K frames; in between only where the depth
    /// disagrees with the map, the requested objects' regions and tentative instances
    /// (1: every frame whole) [default: 10, the config's gate.keyframe_every].
    #[arg(long, value_name = "K")]
    keyframe_every: Option<u32>,
    /// Objects always looked for: their regions in the map and those of the static
    /// objects the cell's ontology puts them on are perceived in every frame.
    #[arg(long, value_name = "NAME,NAME", value_delimiter = ',')]
    find: Vec<String>,
    /// Record what the live map publishes as a rosbag2 MCAP file: per frame the
    /// camera's /tf, the live instances (Detection3DArray) and their markers; the map
    /// cloud and octomap every --every frames and at the end; the label names. The file
    /// appears when the run ends.
    #[arg(long, value_name = "OUT.mcap")]
    record: Option<PathBuf>,
    /// Up in the poses' frame: the map's world frame is that frame turned so that up
    /// is +z. `auto`: z for TUM and synthetic cells, else estimated from the
    /// sequence's horizontal planes; or `X,Y,Z`. A --live-config that sets poses_up is
    /// kept under `auto`; a resumed map keeps its own.
    #[arg(long, value_name = "auto|X,Y,Z", default_value = "auto")]
    world_up: String,
    /// Answer "where is NAME" from the saved live map (no frames, no perception):
    /// its live instances, most recently seen first, and the query's time.
    #[arg(long = "where", value_name = "NAME")]
    where_is: Option<String>,
}

/// The live map's config: [`read_live_config`] with its `poses_up` from `world_up`
/// ([`with_up`]); also the line saying which up was used.
pub(crate) fn live_config(
    path: Option<&std::path::Path>,
    world_up: &str,
    dataset: Option<&semcell_io::Dataset>,
) -> anyhow::Result<(LiveConfig, String)> {
    let (config, sets_up) = read_live_config(path)?;
    with_up(config, sets_up, world_up, dataset)
}

/// `path`'s JSON laid over the default (every `LiveConfig` field optional, in nested
/// objects too), checked, or the default without a path; also whether the file sets
/// `poses_up`.
pub(crate) fn read_live_config(
    path: Option<&std::path::Path>,
) -> anyhow::Result<(LiveConfig, bool)> {
    let Some(p) = path else {
        return Ok((LiveConfig::default(), false));
    };
    let text = std::fs::read_to_string(p)
        .map_err(|e| anyhow::anyhow!("reading live config {p:?}: {e}"))
        .bad_input()?;
    // Laid over the default field by field, nested objects too: `{"fusion":
    // {"veil_angle_deg": 3}}` keeps the live map's other fusion settings (its cloud
    // stride 2, not `FusionConfig`'s own default 1).
    let patch: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| anyhow::anyhow!("live config {p:?}: {e}"))
        .bad_input()?;
    let sets_up = patch.get("poses_up").is_some();
    let mut merged = serde_json::to_value(LiveConfig::default())?;
    overlay(&mut merged, patch);
    let config: LiveConfig = serde_json::from_value(merged)
        .map_err(|e| anyhow::anyhow!("live config {p:?}: {e}"))
        .bad_input()?;
    config
        .validate()
        .map_err(|e| anyhow::anyhow!("live config {p:?}: {e}"))
        .bad_input()?;
    Ok((config, sets_up))
}

/// `config` with its `poses_up` from `world_up` (`auto`: the config file's when
/// `sets_up`, else estimated from `dataset`), and the line saying which was used.
pub(crate) fn with_up(
    mut config: LiveConfig,
    sets_up: bool,
    world_up: &str,
    dataset: Option<&semcell_io::Dataset>,
) -> anyhow::Result<(LiveConfig, String)> {
    if sets_up && world_up == "auto" {
        return Ok((config, "up: the live config's poses_up".into()));
    }
    let (up, line) = crate::world_up::up_of(world_up, dataset)?;
    config.poses_up = up.to_array();
    Ok((config, line))
}

/// `patch` laid over `base`: objects key by key (recursively), anything else replaced.
fn overlay(base: &mut serde_json::Value, patch: serde_json::Value) {
    match (base, patch) {
        (serde_json::Value::Object(b), serde_json::Value::Object(p)) => {
            for (k, v) in p {
                match b.get_mut(&k) {
                    Some(slot) => overlay(slot, v),
                    None => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (b, p) => *b = p,
    }
}

/// Runs `semcell live`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if let Some(name) = &args.where_is {
        return where_is(&args.cell.join("live"), name);
    }
    let store = CellStore::open_or_create(&args.cell).map_err(recon_error)?;
    let out = store.dir().join("live");
    let source = args.frames.open()?;
    let cell_args = CellArgs {
        cell: args.cell.clone(),
        frames: args.frames.clone(),
        image: None,
        perception: args.perception.clone(),
        config: None,
        world_up: args.world_up.clone(),
    };
    let perceiver = cell_args.perceiver()?;
    let mut up_line = String::from("up: the resumed map's");
    let mut map = if args.resume {
        LiveMap::load(&out).bad_input()?
    } else {
        let (mut config, line) = live_config(
            args.live_config.as_deref(),
            &args.world_up,
            source.dataset(),
        )?;
        up_line = line;
        if let Some(r) = args.resolution {
            config.resolution_m = r;
        }
        if let Some(k) = args.keyframe_every {
            config.gate.keyframe_every = k;
        }
        LiveMap::new(config).bad_input()?
    };
    if args.resume {
        if let Some(k) = args.keyframe_every {
            map.set_keyframe_every(k).bad_input()?;
        }
    }
    let ontology = store.ontology().map_err(recon_error)?;
    let mut requested = Vec::new();
    for name in &args.find {
        requested.push(name.clone());
        if let Some(s) = ontology.static_for(name) {
            requested.push(s.to_string());
        }
    }
    let skip = map.frames();
    if skip > source.len() {
        return Err(bad_input(anyhow::anyhow!(
            "the saved map holds {skip} frames, the selection has {}",
            source.len()
        )));
    }
    let todo = source.len() - skip;
    let mut recorder = match &args.record {
        None => None,
        Some(path) => Some(
            LiveRecorder::create(path, LiveTopics::default(), args.every)
                .map_err(|e| bad_input(anyhow::Error::new(e)))?,
        ),
    };
    let bar = progress_bar(todo);
    let frames = (skip..source.len()).map(|i| {
        source.frame(i).map_err(|e| LiveError::Frame {
            frame: format!("#{i}"),
            message: format!("{e:#}"),
        })
    });
    let options = RunOptions {
        classes: Vec::new(),
        requested,
        save_every: args.every,
        out_dir: Some(out.clone()),
    };
    let summary = run_live(&mut map, frames, perceiver.as_ref(), &options, |done| {
        bar.set_position(done.done as u64);
        if let Some(r) = recorder.as_mut() {
            r.frame(done);
        }
    });
    bar.finish_and_clear();
    let summary = summary.map_err(|e| match e {
        LiveError::Frame { .. } | LiveError::MissingPose { .. } => bad_input(e),
        other => anyhow::Error::new(other),
    })?;
    println!(
        "{} frame(s) fused ({} skipped as already in the map) by {}: {:.1} ms/frame \
         ({:.1} ms perception); map {} leaves at {} m -> {}",
        summary.frames,
        skip,
        perceiver.describe(),
        summary.ms_per_frame,
        summary.perception_ms_per_frame,
        map.tree().leaf_count(),
        map.tree().resolution(),
        out.display()
    );
    println!("  {}", map_frame_line(&map, &up_line));
    let mut live: Vec<_> = map
        .instances()
        .iter()
        .filter(|i| i.state.is_live())
        .collect();
    live.sort_by_key(|i| i.id);
    for i in live {
        let c = i.centroid_world;
        let moved = i
            .moved_from_world
            .map(|f| format!(", moved from ({:.3}, {:.3}, {:.3})", f.x, f.y, f.z))
            .unwrap_or_default();
        println!(
            "  #{:<3} {:<14} {:?} at ({:.3}, {:.3}, {:.3}) m, last seen frame {}{moved}",
            i.id, i.class, i.state, c.x, c.y, c.z, i.last_seen_frame
        );
    }
    let absent = map
        .instances()
        .iter()
        .filter(|i| i.state == semcell_live::InstanceState::Absent)
        .count();
    println!("  ({absent} instance(s) absent)");
    let path = |name: &str, p: &semcell_live::PathCost| {
        if p.frames == 0 {
            return;
        }
        println!(
            "  {name:<14} {:>4} frame(s) {:>8.1} ms/frame ({:.1} ms perception, {:.1} % of the pixels)",
            p.frames,
            p.ms_per_frame,
            p.perception_ms_per_frame,
            100.0 * p.perceived_fraction
        );
    };
    path("whole frame", &summary.whole);
    path("regions", &summary.regions);
    path("geometry only", &summary.geometry_only);
    if let Some(r) = summary.unchanged_over_full {
        println!(
            "  an unchanged frame costs {:.1} % of a whole-frame one",
            100.0 * r
        );
    }
    if let (Some(r), Some(path)) = (recorder, &args.record) {
        let written = r.finish(&map, summary.frames)?;
        println!("  {written} message(s) recorded -> {}", path.display());
    }
    let run_file = store.dir().join("live-run.json");
    let text = serde_json::to_string_pretty(&summary)?;
    semcell_io::atomic_write(&run_file, |w| std::io::Write::write_all(w, text.as_bytes()))?;
    Ok(ExitCode::SUCCESS)
}

/// `--where NAME`: the saved map's live instances of `NAME`, timed.
fn where_is(dir: &std::path::Path, name: &str) -> anyhow::Result<ExitCode> {
    let map = LiveMap::load(dir).bad_input()?;
    let t = std::time::Instant::now();
    let found = map.where_is(name);
    let ms = t.elapsed().as_secs_f64() * 1e3;
    if found.is_empty() {
        println!("no live {name:?} in {} ({ms:.3} ms)", dir.display());
    }
    for i in &found {
        let c = i.centroid_world;
        let at = i
            .last_seen_s
            .map(|s| format!(" (t = {s:.3} s)"))
            .unwrap_or_default();
        println!(
            "#{} {} at ({:.3}, {:.3}, {:.3}) m, {:?}, last seen frame {}{at}",
            i.id, i.class, c.x, c.y, c.z, i.state, i.last_seen_frame
        );
    }
    println!("{}", map_frame_line(&map, "as saved"));
    println!("answered from the map in {ms:.3} ms");
    Ok(ExitCode::SUCCESS)
}

/// The map's world frame against the poses' frame, and where its up came from.
fn map_frame_line(map: &LiveMap, up_line: &str) -> String {
    use semcell_core::glam::DVec3;
    let up = DVec3::from_array(map.config().poses_up).normalize();
    format!(
        "map frame: the poses' frame turned {:.1} deg so that up ({:.3}, {:.3}, {:.3}) is +z; {up_line}",
        up.angle_between(DVec3::Z).to_degrees(),
        up.x,
        up.y,
        up.z
    )
}

/// A bar on a terminal; hidden when piped.
fn progress_bar(frames: usize) -> ProgressBar {
    if frames < 2 || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(frames as u64), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} frames {elapsed}") {
        bar.set_style(style);
    }
    bar
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_live_config_file_is_laid_over_the_default_nested_objects_too() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("veil.json");
        std::fs::write(
            &p,
            r#"{"fusion": {"veil_angle_deg": 3}, "confirm_frames": 4}"#,
        )
        .unwrap();
        let (config, _) = live_config(Some(&p), "0,0,1", None).unwrap();
        let default = LiveConfig::default();
        assert_eq!(config.fusion.veil_angle_deg, 3.0);
        assert_eq!(config.confirm_frames, 4);
        // The live map's own fusion defaults stay (its cloud stride is 2, where
        // `FusionConfig::default()` has 1).
        assert_eq!(config.fusion.cloud, default.fusion.cloud);
        assert_eq!(config.fusion.cloud.stride, 2);
        assert_eq!(
            LiveConfig {
                fusion: default.fusion.clone(),
                confirm_frames: default.confirm_frames,
                ..config
            },
            default
        );
    }
}
