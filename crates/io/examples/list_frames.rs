//! Lists the frames of an RGB-D dataset with their poses.
//!
//!     cargo run --release -p semcell-io --example list_frames -- ../shared/data/rgbd/tum_fr1_desk

use semcell_io::Dataset;

fn main() -> Result<(), semcell_io::IoError> {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "../shared/data/rgbd/tum_fr1_desk".into());
    let ds = Dataset::open(&dir)?;
    let k = ds.intrinsics();
    println!(
        "{}: {} layout, {} frames, depth scale {}, fx {} fy {} cx {} cy {}",
        ds.root().display(),
        ds.layout(),
        ds.len(),
        ds.depth_scale(),
        k.fx,
        k.fy,
        k.cx,
        k.cy
    );
    for i in 0..ds.len() {
        let f = ds.files(i)?;
        match f.world_from_camera {
            Some(p) => println!(
                "{:>4} {:<24} camera at {:.4?}",
                i,
                f.name,
                p.translation.to_array()
            ),
            None => println!("{:>4} {:<24} no pose", i, f.name),
        }
    }
    // Images are read only now, for the first frame.
    let frame = ds.frame(0)?;
    let valid = frame
        .depth
        .pixels()
        .iter()
        .filter(|&&d| d != 0 && d != u16::MAX)
        .count();
    println!(
        "frame 0: {}x{}, {valid} pixels with depth",
        frame.color.width(),
        frame.color.height()
    );
    Ok(())
}
