//! Lists the posed RGB-D frames of a rosbag2 MCAP file.
//!
//! ```sh
//! cargo run --release -p semcell-io --example bag_frames -- BAG.mcap [COLOR DEPTH INFO WORLD]
//! ```
//! Topics default to the RealSense ROS 2 wrapper's, the pose to tf in frame `map`.

use semcell_io::rosbag::{BagFrames, BagOptions, PoseSource};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        return Err("usage: bag_frames BAG.mcap [COLOR DEPTH INFO WORLD]".into());
    };
    let mut options = BagOptions::default();
    if let [_, color, depth, info, world] = &args[..] {
        options.topics.color.clone_from(color);
        options.topics.depth.clone_from(depth);
        options.topics.camera_info.clone_from(info);
        if let PoseSource::Tf { world_frame, .. } = &mut options.topics.pose {
            world_frame.clone_from(world);
        }
    }
    let bag = BagFrames::open(path, &options)?;
    println!(
        "{} frames ({} without a pose skipped), {:?}",
        bag.len(),
        bag.skipped_without_pose(),
        bag.intrinsics()
    );
    bag.for_each_frame(|f| {
        let t = f.world_from_camera.map(|p| p.translation);
        println!(
            "{} {}x{} world_from_camera.t = {t:?}",
            f.name,
            f.color.width(),
            f.color.height()
        );
        Ok(())
    })?;
    Ok(())
}
