//! rosbag2 MCAP: `semcell_io::rosbag::BagFrames::open` and `for_each_frame` on a scratch
//! file (colour `/c`, depth `/d`, camera info `/i`, poses from `/tf` in frame `map`).
//! Any input: an error or frames, never a panic or a huge allocation.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_fuzz::{fresh_dir, write};
use semcell_io::rosbag::{BagFrames, BagOptions, BagTopics, PoseSource};

fuzz_target!(|data: &[u8]| {
    let path = write(&fresh_dir("rosbag"), "bag.mcap", data);
    let options = BagOptions {
        topics: BagTopics {
            color: "/c".into(),
            depth: "/d".into(),
            camera_info: "/i".into(),
            pose: PoseSource::Tf {
                world_frame: "map".into(),
                camera_frame: None,
                tf_topic: "/tf".into(),
                tf_static_topic: "/tf_static".into(),
            },
        },
        ..Default::default()
    };
    let Ok(bag) = BagFrames::open(&path, &options) else {
        return;
    };
    let _ = bag.for_each_frame(|frame| {
        assert_eq!(frame.color.size(), frame.depth.size());
        Ok(())
    });
});
