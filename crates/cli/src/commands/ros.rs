//! `semcell ros`: the engine as a ROS 2 node over Zenoh (rmw_zenoh's wire format) or,
//! with `--transport dds` (the `dds` feature), over DDS.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::Ordering;
use std::sync::Arc;
use std::time::Duration;

use anyhow::Context;
use semcell_recon::Engine;
use semcell_ros::app::{AppConfig, TfTopics, Topics, TransportConfig};
use semcell_ros::config::{domain_id_from_env, summary, ZenohOptions};
use semcell_ros::frames::{PairingConfig, TfFrames};
use semcell_ros::names::NodeName;
use semcell_ros::RosError;

use super::offline::{recon_error, PerceptionArgs};
use crate::exit::{bad_input, ResultExt};

mod stop;
mod summary;
use summary::summary_json;

const HELP: &str = "\
A ROS 2 node over Zenoh with rmw_zenoh's wire format: ROS 2 nodes on rmw_zenoh_cpp (through
the router `ros2 run rmw_zenoh_cpp rmw_zenohd`, tcp/localhost:7447) see its topics and
services. It pairs colour, depth, CameraInfo and the camera pose (a PoseStamped topic,
or with --pose-from tf the tf tree of /tf + /tf_static, map frame to camera frame) by
stamp into frames; the services run the engine on the latest frame, one job at a time (a second
request while one runs is answered at once with success false, \"busy\"):
  semcell/find_tool    semcell_msgs/srv/FindTool    find a tool (the online stage for it)
  semcell/survey       semcell_msgs/srv/Survey      survey the static objects
  semcell/reconstruct  semcell_msgs/srv/Reconstruct every tool of the ontology
  semcell/octomap_binary octomap_msgs/srv/GetOctomap the current map's octree
  semcell/save_map     semcell_msgs/srv/SaveMap     the current map to a .bt file (path)
  semcell/load_map     semcell_msgs/srv/LoadMap     a .bt file as the current map (path)
and each result is published: semcell/semantic_cloud (PointCloud2: x y z rgb label
instance), semcell/markers (MarkerArray), semcell/detections_3d and _2d, and latched
semcell/label_info (LabelInfo) and semcell/octomap_binary (Octomap).

--transport dds runs the same node on DDS (RustDDS; the topics and types rmw_fastrtps and
rmw_cyclonedds use: rt/<topic>, rq/<service>Request, rr/<service>Reply), for robots on the
default middleware. Its participant discovers, multicasts and advertises only on the
addresses --dds-interface gives (default 127.0.0.1: this machine only); give the robot's
LAN address to reach other machines.

The Zenoh session: mode client, connect tcp/localhost:7447, multicast scouting off;
ZENOH_SESSION_CONFIG_URI replaces this with a Zenoh config file, ZENOH_CONFIG_OVERRIDE
('key=value;...') changes keys, --connect replaces the endpoints. ROS_DOMAIN_ID is the
domain (0). The effective settings are printed at start.

Examples:
  # The cell surveyed and its ontology set as for `semcell online`, a RealSense on rmw_zenoh
  semcell ontology set keyboard --on surface --task typing --cell desk-cell
  semcell ros --cell desk-cell
  # Other camera topics (ROS-style remapping) and a pose topic from a localiser
  semcell ros --cell desk-cell -r /camera/camera/color/image_raw:=/rgb/image \\
      -r /camera/camera/aligned_depth_to_color/image_raw:=/depth/image \\
      -r /camera/camera/color/camera_info:=/rgb/camera_info -r /camera/pose:=/localiser/pose
  # The pose from tf (e.g. map -> odom static, odom -> camera from odometry), composed
  semcell ros --cell desk-cell --pose-from tf --map-frame map --camera-frame camera_color_optical_frame
  # Record every message semcell publishes as a rosbag2 MCAP (finished on Ctrl-C)
  semcell ros --cell desk-cell --record semcell-outputs.mcap
  # From ROS 2
  ros2 service call /semcell/find_tool semcell_msgs/srv/FindTool \"{tool_name: keyboard}\"
  # A router elsewhere, or a peer listening on a port
  semcell ros --cell desk-cell --connect tcp/127.0.0.1:7448
  # On DDS (rmw_fastrtps / rmw_cyclonedds nodes), on this machine and the LAN 192.168.1.20
  semcell ros --cell desk-cell --transport dds --dds-interface 127.0.0.1 --dds-interface 192.168.1.20";

/// Arguments of `semcell ros`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP, verbatim_doc_comment)]
pub struct Args {
    /// The cell store directory (its ontology, survey and results).
    #[arg(long, value_name = "DIR")]
    pub cell: PathBuf,
    /// Stage config (JSON: {"offline": {...}, "online": {...}}; every field optional).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// The middleware: `zenoh` (rmw_zenoh's wire format) or `dds` (RTPS, as
    /// rmw_fastrtps/rmw_cyclonedds; needs the `dds` feature).
    #[arg(long, value_name = "zenoh|dds", default_value = "zenoh")]
    pub transport: TransportKind,
    /// With `--transport dds`: an interface address DDS may use (repeatable)
    /// [default: 127.0.0.1].
    #[arg(long, value_name = "IP")]
    pub dds_interface: Vec<std::net::IpAddr>,
    /// Zenoh endpoints to connect to, instead of the config's (repeatable).
    #[arg(long, value_name = "ENDPOINT")]
    pub connect: Vec<String>,
    /// Node name.
    #[arg(long, default_value = "semcell")]
    pub node_name: String,
    /// Node namespace (relative names resolve in it).
    #[arg(long, default_value = "/")]
    pub namespace: String,
    /// Remap a topic or service name, `FROM:=TO` (repeatable); FROM is a default name as
    /// `--help` lists them.
    #[arg(short = 'r', long = "remap", value_name = "FROM:=TO")]
    pub remaps: Vec<String>,
    /// Also take colour from this `CompressedImage` (JPEG/PNG) topic.
    #[arg(long, value_name = "TOPIC")]
    pub color_compressed: Option<String>,
    /// Frames without a pose: no pose topic (results in the camera frame).
    #[arg(long, conflicts_with = "pose_from")]
    pub no_pose: bool,
    /// Where the camera pose comes from: `pose` (a PoseStamped topic, /camera/pose) or
    /// `tf` (/tf + /tf_static, `--map-frame` from `--camera-frame`, the chain composed).
    #[arg(long, value_name = "pose|tf", default_value = "pose")]
    pub pose_from: PoseFrom,
    /// With `--pose-from tf`: the camera's frame [default: each colour image's
    /// header.frame_id].
    #[arg(long, value_name = "FRAME")]
    pub camera_frame: Option<String>,
    /// Colour/depth/pose stamps pair when closer than this, seconds.
    #[arg(long, default_value_t = 0.02)]
    pub max_dt_s: f64,
    /// Units per metre of 16UC1 depth (REP-118: millimetres).
    #[arg(long, default_value_t = 1000.0)]
    pub depth_scale: f64,
    /// The frame posed results are published in (with `--pose-from tf`, the tf frame the
    /// camera pose is looked up in).
    #[arg(long, default_value = "map")]
    pub map_frame: String,
    /// Write every message semcell publishes to this rosbag2 MCAP file, finished when
    /// the node stops (Ctrl-C, SIGTERM or --exit-after-secs).
    #[arg(long, value_name = "FILE.mcap")]
    pub record: Option<PathBuf>,
    /// Run the online stage (every ontology tool) on each new frame and publish its
    /// outputs, skipping frames that arrive while a job runs; the latency from a frame's
    /// arrival to its cloud's publication is logged at exit (median, p90).
    #[arg(long)]
    pub cloud_every_frame: bool,
    /// At exit, write a JSON summary here: frames, drops, per-frame latency, recording.
    #[arg(long, value_name = "FILE.json")]
    pub summary: Option<PathBuf>,
    /// Stop after this many seconds (tests, bounded runs) [default: run until Ctrl-C or
    /// SIGTERM].
    #[arg(long, value_name = "SECS")]
    pub exit_after_secs: Option<f64>,
    #[command(flatten)]
    pub perception: PerceptionArgs,
}

/// The middleware of `semcell ros`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TransportKind {
    /// Zenoh, rmw_zenoh's wire format.
    Zenoh,
    /// DDS (RustDDS).
    Dds,
}

/// The source of the camera pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PoseFrom {
    /// A `geometry_msgs/PoseStamped` topic.
    Pose,
    /// The tf tree of `/tf` and `/tf_static`.
    Tf,
}

/// Runs `semcell ros`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if !(args.max_dt_s > 0.0 && args.depth_scale > 0.0) {
        return Err(anyhow::anyhow!(
            "--max-dt-s and --depth-scale must be positive"
        ))
        .bad_input();
    }
    let topics = remapped(Topics::default(), &args)?;
    for (flag, file) in [("--record", &args.record), ("--summary", &args.summary)] {
        let parent = file.as_deref().and_then(|f| f.parent());
        if parent.is_some_and(|p| !p.as_os_str().is_empty() && !p.is_dir()) {
            return Err(anyhow::anyhow!(
                "{flag} {}: its directory does not exist",
                file.as_deref().unwrap_or(Path::new("")).display()
            ))
            .bad_input();
        }
    }
    let domain_id = domain_id_from_env().map_err(ros_error)?;
    let transport = transport(&args, domain_id)?;
    let stages = match &args.config {
        Some(p) => semcell_recon::config::StageConfig::from_file(p).bad_input()?,
        None => Default::default(),
    };
    let perceiver = args.perception.perceiver(None)?;
    eprintln!("semcell: perception: {}", perceiver.describe());
    let engine = Engine::open(&args.cell, perceiver.clone(), perceiver, stages)
        .map_err(recon_error)
        .with_context(|| format!("opening cell {:?}", args.cell))?;
    let config = AppConfig {
        node: NodeName {
            domain_id,
            namespace: args.namespace.clone(),
            name: args.node_name.clone(),
            enclave: "/".into(),
        },
        transport,
        topics,
        pairing: PairingConfig {
            max_dt_s: args.max_dt_s,
            depth_scale: args.depth_scale,
            require_pose: !args.no_pose,
            tf: (args.pose_from == PoseFrom::Tf && !args.no_pose).then(|| TfFrames {
                map_frame: args.map_frame.clone(),
                camera_frame: args.camera_frame.clone(),
            }),
            ..Default::default()
        },
        map_frame: args.map_frame.clone(),
        log_every: Duration::from_secs(5),
        record: args.record.clone(),
        cloud_every_frame: args.cloud_every_frame,
    };
    stop::install();
    if let Some(secs) = args.exit_after_secs {
        std::thread::spawn(move || {
            std::thread::sleep(Duration::from_secs_f64(secs.max(0.0)));
            stop::STOP.store(true, Ordering::Relaxed);
        });
    }
    let report = semcell_ros::app::run(config, Arc::new(engine), &stop::STOP, |node| {
        for key in node.token_keys() {
            eprintln!("semcell: liveliness {key}");
        }
        eprintln!("semcell: node {} ready", node.qualify(&node.name().name));
    })
    .map_err(ros_error)?;
    let summary = summary_json(&report);
    if args.cloud_every_frame {
        let e = &report.every_frame;
        let l = semcell_bench::trials::Summary::or_zero(&e.latency_ms);
        eprintln!(
            "semcell: per-frame latency (arrival to cloud published): {} frames, median {:.1} ms, \
             p90 {:.1} ms ({} skipped while busy, {} before a survey, {} failed)",
            e.reconstructed, l.median_ms, l.p90_ms, e.skipped_busy, e.skipped_no_survey, e.failed
        );
    }
    if let Some(path) = &args.summary {
        semcell_io::atomic_write(path, |w| {
            serde_json::to_writer_pretty(&mut *w, &summary).map_err(std::io::Error::other)
        })
        .with_context(|| format!("writing the summary {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The middleware of `--transport`, its settings printed.
fn transport(args: &Args, domain_id: u32) -> anyhow::Result<TransportConfig> {
    if args.transport == TransportKind::Zenoh {
        if !args.dds_interface.is_empty() {
            return Err(bad_input(anyhow::anyhow!(
                "--dds-interface needs --transport dds"
            )));
        }
        let zenoh = ZenohOptions::from_env(args.connect.clone())
            .build()
            .map_err(ros_error)?;
        eprintln!("semcell: zenoh: {}", summary(&zenoh));
        return Ok(TransportConfig::Zenoh(Box::new(zenoh)));
    }
    if !args.connect.is_empty() {
        return Err(bad_input(anyhow::anyhow!(
            "--connect is a Zenoh endpoint: not with --transport dds"
        )));
    }
    dds_transport(args, domain_id)
}

#[cfg(feature = "dds")]
fn dds_transport(args: &Args, domain_id: u32) -> anyhow::Result<TransportConfig> {
    let mut options = semcell_ros::node::dds::DdsOptions {
        domain_id,
        ..Default::default()
    };
    if !args.dds_interface.is_empty() {
        options.interfaces = args.dds_interface.clone();
    }
    eprintln!(
        "semcell: dds: domain={} interfaces={:?} multicast=only on these interfaces",
        options.domain_id, options.interfaces
    );
    Ok(TransportConfig::Dds(options))
}

#[cfg(not(feature = "dds"))]
fn dds_transport(_: &Args, _: u32) -> anyhow::Result<TransportConfig> {
    Err(bad_input(anyhow::anyhow!(
        "--transport dds: this semcell was built without the `dds` feature"
    )))
}

/// The topics with `--remap`, `--color-compressed`, `--pose-from` and `--no-pose` applied.
fn remapped(mut t: Topics, args: &Args) -> anyhow::Result<Topics> {
    t.color_compressed = args.color_compressed.clone();
    if args.pose_from == PoseFrom::Tf {
        t.pose = None;
        t.tf = Some(TfTopics::default());
    }
    if args.no_pose {
        t.pose = None;
        t.tf = None;
    }
    for r in &args.remaps {
        let Some((from, to)) = r
            .split_once(":=")
            .filter(|(f, t)| !f.is_empty() && !t.is_empty())
        else {
            return Err(bad_input(anyhow::anyhow!(
                "--remap {r:?}: expected FROM:=TO"
            )));
        };
        let mut hits = 0;
        let mut names: Vec<&mut String> = vec![
            &mut t.color,
            &mut t.depth,
            &mut t.camera_info,
            &mut t.cloud,
            &mut t.markers,
            &mut t.detections_3d,
            &mut t.detections_2d,
            &mut t.label_info,
            &mut t.octomap,
            &mut t.find_tool,
            &mut t.survey,
            &mut t.reconstruct,
            &mut t.get_octomap,
            &mut t.save_map,
            &mut t.load_map,
        ];
        names.extend(t.pose.as_mut());
        if let Some(tf) = t.tf.as_mut() {
            names.extend([&mut tf.tf, &mut tf.tf_static]);
        }
        for n in names {
            if n.trim_start_matches('/') == from.trim_start_matches('/') {
                *n = to.to_string();
                hits += 1;
            }
        }
        if hits == 0 {
            return Err(bad_input(anyhow::anyhow!(
                "--remap {r:?}: {from:?} is none of the node's topic or service names (see --help)"
            )));
        }
    }
    Ok(t)
}

fn ros_error(e: RosError) -> anyhow::Error {
    if e.is_bad_input() {
        bad_input(e)
    } else {
        anyhow::Error::new(e)
    }
}
