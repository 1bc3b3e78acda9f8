//! `semcell ros`: the engine as a ROS 2 node.
//!
//! Subscriptions feed the [`Assembler`]; the services run the engine on the latest frame
//! (one job at a time, as the HTTP server: a survey, reconstruction or find requested
//! while one runs is answered at once with `success: false`, "busy"); each online result
//! is published as the semantic cloud, markers and detections, and, latched, the label
//! names and the octomap. Defaults of every name are in [`Topics::default`]; relative
//! names resolve in the node's namespace.

use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use semcell_msgs::types::geometry_msgs::PoseStamped;
use semcell_msgs::types::octomap_msgs::Octomap;
use semcell_msgs::types::sensor_msgs::{CameraInfo, CompressedImage, Image, PointCloud2};
use semcell_msgs::types::tf2_msgs::TFMessage;
use semcell_msgs::types::vision_msgs::{Detection2DArray, Detection3DArray, LabelInfo};
use semcell_msgs::types::visualization_msgs::MarkerArray;
use semcell_recon::Engine;

use crate::frames::{Assembler, PairingConfig};
use crate::names::{NodeName, Qos};
use crate::node::{Node, Publisher, Subscription};
use crate::record::Recorder;
use crate::RosError;

mod every_frame;
mod jobs;
mod map_store;
mod services;

pub use every_frame::FrameLatency;

/// Topic and service names (remappable from the command line).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topics {
    /// Colour `sensor_msgs/Image` (rgb8, bgr8, ...).
    pub color: String,
    /// Colour `sensor_msgs/CompressedImage` (JPEG/PNG); `None`: not subscribed.
    pub color_compressed: Option<String>,
    /// Depth `sensor_msgs/Image` (16UC1 mm, 32FC1 m), registered to colour.
    pub depth: String,
    /// The colour camera's `CameraInfo`.
    pub camera_info: String,
    /// `geometry_msgs/PoseStamped` holding `world_from_camera`; `None`: not subscribed.
    pub pose: Option<String>,
    /// The tf topics (`tf2_msgs/TFMessage`); `None`: not subscribed. With neither a pose
    /// topic nor these, frames are unposed.
    pub tf: Option<TfTopics>,
    /// Published: the semantic `PointCloud2`.
    pub cloud: String,
    /// Published: `visualization_msgs/MarkerArray`.
    pub markers: String,
    /// Published: `vision_msgs/Detection3DArray`.
    pub detections_3d: String,
    /// Published: `vision_msgs/Detection2DArray`.
    pub detections_2d: String,
    /// Published, latched: `vision_msgs/LabelInfo`.
    pub label_info: String,
    /// Published, latched: `octomap_msgs/Octomap`.
    pub octomap: String,
    /// Service `semcell_msgs/FindTool`.
    pub find_tool: String,
    /// Service `semcell_msgs/Survey`.
    pub survey: String,
    /// Service `semcell_msgs/Reconstruct`.
    pub reconstruct: String,
    /// Service `octomap_msgs/GetOctomap`.
    pub get_octomap: String,
    /// Service `semcell_msgs/SaveMap`.
    pub save_map: String,
    /// Service `semcell_msgs/LoadMap`.
    pub load_map: String,
}

/// The tf topics, as tf2_ros's `TransformListener` subscribes them (ros2/geometry2
/// `tf2_ros/include/tf2_ros/qos.hpp`): `/tf` reliable, volatile, keep last 100
/// (`DynamicListenerQoS`); `/tf_static` reliable, transient local, keep last 100
/// (`StaticListenerQoS`), so the transforms a `StaticTransformBroadcaster` latched
/// (transient local, depth 1) before semcell joined arrive.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TfTopics {
    /// Dynamic transforms.
    pub tf: String,
    /// Static (latched) transforms.
    pub tf_static: String,
}

impl Default for TfTopics {
    fn default() -> Self {
        Self {
            tf: "/tf".into(),
            tf_static: "/tf_static".into(),
        }
    }
}

impl Default for Topics {
    /// The RealSense ROS 2 wrapper's topics (`realsense2_camera`, `align_depth` on,
    /// as `semcell_io::rosbag::BagTopics`) and `~`-style outputs under `semcell/`.
    fn default() -> Self {
        Self {
            color: "/camera/camera/color/image_raw".into(),
            color_compressed: None,
            depth: "/camera/camera/aligned_depth_to_color/image_raw".into(),
            camera_info: "/camera/camera/color/camera_info".into(),
            pose: Some("/camera/pose".into()),
            tf: None,
            cloud: "semcell/semantic_cloud".into(),
            markers: "semcell/markers".into(),
            detections_3d: "semcell/detections_3d".into(),
            detections_2d: "semcell/detections_2d".into(),
            label_info: "semcell/label_info".into(),
            octomap: "semcell/octomap_binary".into(),
            find_tool: "semcell/find_tool".into(),
            survey: "semcell/survey".into(),
            reconstruct: "semcell/reconstruct".into(),
            get_octomap: "semcell/octomap_binary".into(),
            save_map: "semcell/save_map".into(),
            load_map: "semcell/load_map".into(),
        }
    }
}

/// Everything the node needs besides the engine.
#[derive(Debug, Clone)]
pub struct AppConfig {
    /// Node name, namespace, domain.
    pub node: NodeName,
    /// The middleware and its configuration.
    pub transport: TransportConfig,
    /// Names.
    pub topics: Topics,
    /// Pairing of colour, depth and pose.
    pub pairing: PairingConfig,
    /// The frame posed results are published in (`map`).
    pub map_frame: String,
    /// At most one log line per problem per this period.
    pub log_every: Duration,
    /// Record every published message to this rosbag2 MCAP file ([`crate::record`]).
    pub record: Option<PathBuf>,
    /// Run the online stage on every new frame (skipping frames while busy) and measure
    /// each one's arrival-to-cloud latency.
    pub cloud_every_frame: bool,
}

/// The middleware the node runs on.
#[derive(Debug, Clone)]
pub enum TransportConfig {
    /// Zenoh with rmw_zenoh's wire format; the session's configuration
    /// ([`crate::config::ZenohOptions::build`]).
    Zenoh(Box<zenoh::Config>),
    /// DDS (RustDDS), confined to the given interfaces.
    #[cfg(feature = "dds")]
    Dds(crate::node::dds::DdsOptions),
}

impl TransportConfig {
    /// Opens the node on this transport.
    pub fn open(&self, name: NodeName) -> Result<Arc<Node>, RosError> {
        match self {
            TransportConfig::Zenoh(c) => Node::open((**c).clone(), name),
            #[cfg(feature = "dds")]
            TransportConfig::Dds(o) => {
                let t = crate::node::dds::DdsTransport::open(o)?;
                Ok(Node::on(Box::new(t), name))
            }
        }
    }
}

/// What a run did, for the exit log and the summary.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunReport {
    /// Frames assembled.
    pub frames_made: u64,
    /// Samples dropped, by reason.
    pub dropped: Vec<(&'static str, u64)>,
    /// The per-frame mode's counts and latencies (empty without it).
    pub every_frame: FrameLatency,
    /// Messages recorded (`--record`), when the bag was finished.
    pub recorded: Option<u64>,
}

/// The outputs' publishers.
pub(crate) struct Outputs {
    pub cloud: Publisher<PointCloud2>,
    pub markers: Publisher<MarkerArray>,
    pub detections_3d: Publisher<Detection3DArray>,
    pub detections_2d: Publisher<Detection2DArray>,
    pub label_info: Publisher<LabelInfo>,
    pub octomap: Publisher<Octomap>,
}

/// The running node's state shared by its threads.
pub(crate) struct Shared {
    pub engine: Arc<Engine>,
    pub frames: Arc<Mutex<Assembler>>,
    pub outputs: Outputs,
    pub busy: AtomicBool,
    pub last: Mutex<Option<Arc<jobs::Result>>>,
    pub loaded: Mutex<Option<map_store::Loaded>>,
    pub map_frame: String,
}

/// Runs the node until `stop` is set; `on_ready` gets the node once every entity is
/// declared (its liveliness keys, for the log).
pub fn run(
    config: AppConfig,
    engine: Arc<Engine>,
    stop: &AtomicBool,
    on_ready: impl FnOnce(&Node),
) -> Result<RunReport, RosError> {
    let node = config.transport.open(config.node.clone())?;
    let t = &config.topics;
    let frames = Arc::new(Mutex::new(Assembler::new(
        config.pairing.clone(),
        config.log_every,
    )));
    let recorder = match &config.record {
        Some(path) => Some(Arc::new(Recorder::create(path)?)),
        None => None,
    };
    let _subscriptions = subscribe(&node, t, &frames)?;
    let r = recorder.as_ref();
    let outputs = Outputs {
        cloud: node.publisher(&t.cloud, Qos::reliable(5))?.recorded(r),
        markers: node.publisher(&t.markers, Qos::reliable(5))?.recorded(r),
        detections_3d: node
            .publisher(&t.detections_3d, Qos::reliable(5))?
            .recorded(r),
        detections_2d: node
            .publisher(&t.detections_2d, Qos::reliable(5))?
            .recorded(r),
        label_info: node.publisher(&t.label_info, Qos::latched(1))?.recorded(r),
        octomap: node.publisher(&t.octomap, Qos::latched(1))?.recorded(r),
    };
    let shared = Arc::new(Shared {
        engine,
        frames,
        outputs,
        busy: AtomicBool::new(false),
        last: Mutex::new(None),
        loaded: Mutex::new(None),
        map_frame: config.map_frame.clone(),
    });
    let servers = services::Servers::declare(&node, t)?;
    on_ready(&node);
    let mut every = config
        .cloud_every_frame
        .then(every_frame::EveryFrame::default);
    services::serve(servers, &shared, stop, every.as_mut());
    // A per-frame job still running finishes (and is counted) before the report.
    while shared.busy.load(std::sync::atomic::Ordering::Acquire) {
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut report = {
        let f = shared.frames.lock().unwrap_or_else(|e| e.into_inner());
        tracing::info!(frames = f.frames_made(), dropped = ?f.dropped(), "semcell ros stopped");
        RunReport {
            frames_made: f.frames_made(),
            dropped: f.dropped(),
            ..Default::default()
        }
    };
    if let Some(e) = &every {
        report.every_frame = e.stats.lock().unwrap_or_else(|e| e.into_inner()).clone();
    }
    if let (Some(r), Some(path)) = (&recorder, &config.record) {
        if r.finish()? {
            tracing::info!(messages = r.written(), bag = %path.display(), "recorded");
            report.recorded = Some(r.written());
        }
    }
    Ok(report)
}

/// Subscribes the frame topics; the callbacks decode and hand each message to the
/// assembler (malformed CDR is dropped and counted there).
fn subscribe(
    node: &Node,
    t: &Topics,
    frames: &Arc<Mutex<Assembler>>,
) -> Result<Vec<Subscription>, RosError> {
    let qos = Qos::reliable(10);
    let mut subs = Vec::new();
    macro_rules! sub {
        ($topic:expr, $ty:ty, $what:literal, $method:ident) => {{
            let f = frames.clone();
            let topic: String = $topic.to_string();
            let name = topic.clone();
            subs.push(node.subscribe::<$ty, _>(&name, qos, move |msg, _| {
                let mut a = f.lock().unwrap_or_else(|e| e.into_inner());
                match msg {
                    Ok(m) => a.$method(&m),
                    Err(e) => a.reject(concat!("malformed ", $what), || format!("{topic}: {e}")),
                }
            })?);
        }};
    }
    sub!(t.color, Image, "colour image", on_color);
    if let Some(c) = &t.color_compressed {
        sub!(c, CompressedImage, "compressed image", on_compressed_color);
    }
    sub!(t.depth, Image, "depth image", on_depth);
    sub!(t.camera_info, CameraInfo, "camera info", on_camera_info);
    if let Some(p) = &t.pose {
        sub!(p, PoseStamped, "pose", on_pose);
    }
    if let Some(tf) = &t.tf {
        for (topic, is_static, qos) in [
            (&tf.tf, false, Qos::reliable(100)),
            (&tf.tf_static, true, Qos::latched(100)),
        ] {
            let f = frames.clone();
            let name = topic.clone();
            subs.push(node.subscribe::<TFMessage, _>(topic, qos, move |msg, _| {
                let mut a = f.lock().unwrap_or_else(|e| e.into_inner());
                match msg {
                    Ok(m) => a.on_tf(&m, is_static),
                    Err(e) => a.reject("malformed transform", || format!("{name}: {e}")),
                }
            })?);
        }
    }
    Ok(subs)
}
