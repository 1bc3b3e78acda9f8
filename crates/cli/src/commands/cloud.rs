//! `semcell cloud`: one RGB-D frame to a coloured (optionally labelled) PLY or PCD
//! point cloud, optionally voxel-downsampled.

use std::path::PathBuf;
use std::process::ExitCode;

use semcell_io::{read_labels, write_cloud, CloudFormat, CloudWriteOptions};
use semcell_map::cloud::{cloud_from_rgbd, CloudConfig};
use semcell_map::voxel::VoxelGrid;

use crate::exit::{bad_input, ResultExt};
use crate::frame_args::FrameArgs;

const EXAMPLES: &str = "\
Examples:
  # First frame of a TUM sequence (depth scale 5000 implied), binary PLY
  semcell cloud --dataset ../shared/data/rgbd/tum_fr1_desk -o desk.ply

  # Frame 10 of a 3DMatch/tsdf-fusion folder, 1 cm voxels, in the world frame, PCD
  semcell cloud --dataset ../shared/data/rgbd/apc_shelf --frame 10 --voxel-size 0.01 --world -o shelf.pcd

  # Explicit files, intrinsics as fx,fy,cx,cy, depth in mm truncated at 2 m, ASCII
  semcell cloud --color rgb.png --depth depth.png --intrinsics 615.2,615.2,298.4,247.5 \\
      --depth-scale 1000 --max-depth 2 --ascii -o frame.ply

  # Carry a label image (class ids) into a per-point `label` property
  semcell cloud --dataset DIR --frame 3 --labels labels.png --stride 2 -o labelled.ply

The point cloud equals Open3D's PointCloud.create_from_rgbd_image point for point
(same order; see ARCHITECTURE.md); --voxel-size equals Open3D's voxel_down_sample.";

/// Arguments of `semcell cloud`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = EXAMPLES)]
pub struct Args {
    /// Output point cloud: `.ply` or `.pcd`.
    #[arg(short, long, value_name = "FILE")]
    output: PathBuf,
    /// Label image (8- or 16-bit single-channel PNG of class ids, same size as the
    /// frame), written as a per-point `label`.
    #[arg(long, value_name = "FILE")]
    labels: Option<PathBuf>,
    /// Downsample to one point per voxel of this size (metres): centroid, mean colour,
    /// majority label.
    #[arg(long, value_name = "M")]
    voxel_size: Option<f64>,
    /// Keep only pixels whose row and column are multiples of N.
    #[arg(long, value_name = "N", default_value_t = 1)]
    stride: u32,
    /// Points in the world frame (`world_from_camera` of the frame's pose).
    #[arg(long)]
    world: bool,
    /// Write text instead of binary.
    #[arg(long)]
    ascii: bool,
    /// Write 64-bit positions instead of 32-bit.
    #[arg(long)]
    double: bool,
    // Last, so that its help heading does not capture the options above.
    #[command(flatten)]
    frames: FrameArgs,
}

/// Runs `semcell cloud`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    // Check everything cheap before reading images.
    CloudFormat::from_path(&args.output).bad_input()?;
    if let Some(dir) = args.output.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.is_dir() {
            return Err(bad_input(anyhow::anyhow!(
                "output directory {} does not exist",
                dir.display()
            )));
        }
    }
    if let Some(v) = args.voxel_size {
        if !(v.is_finite() && v > 0.0) {
            return Err(bad_input(anyhow::anyhow!(
                "--voxel-size must be a positive number of metres, got {v}"
            )));
        }
    }
    let source = args.frames.open()?;
    let config = CloudConfig {
        stride: args.stride,
        to_world: args.world,
        ..source.cloud_config()
    };
    config.validate().bad_input()?;
    let frame = source.single()?;
    let labels = match &args.labels {
        Some(p) => Some(read_labels(p).bad_input()?),
        None => None,
    };
    let mut cloud = cloud_from_rgbd(&frame, labels.as_ref(), &config).bad_input()?;
    let points = cloud.len();
    if let Some(v) = args.voxel_size {
        cloud = VoxelGrid::from_cloud(&cloud, v).bad_input()?.cloud;
    }
    let options = CloudWriteOptions {
        ascii: args.ascii,
        double: args.double,
        comments: vec![
            format!("semcell {} cloud", env!("CARGO_PKG_VERSION")),
            format!("input {}", source.describe()),
            format!("frame {}", frame.name),
            format!(
                "config max_depth_m={} stride={} frame={} voxel_size_m={}",
                config.max_depth_m,
                config.stride,
                if config.to_world { "world" } else { "camera" },
                args.voxel_size
                    .map_or("none".to_string(), |v| v.to_string())
            ),
        ],
    };
    write_cloud(&args.output, &cloud, &options)?;
    match args.voxel_size {
        Some(v) => println!(
            "wrote {} voxels of {v} m ({points} points) from frame {} to {}",
            cloud.len(),
            frame.name,
            args.output.display()
        ),
        None => println!(
            "wrote {points} points from frame {} to {}",
            frame.name,
            args.output.display()
        ),
    }
    Ok(ExitCode::SUCCESS)
}
