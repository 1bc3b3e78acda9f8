//! labelme JSON (`labels::read` in the labelme format, one file): never panics; a file
//! read without problems paints its VOC class and object masks (`voc::paint`, Pillow's
//! polygon, rectangle and ellipse rules) at its size when that is small.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_io::labels::{self, voc, Format, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("a.json");
    std::fs::write(&file, data).expect("write input");
    let Ok((set, problems)) = labels::read(Format::Labelme, &file, &ReadOptions::default()) else {
        return;
    };
    let _ = labels::ops::Stats::of(&set);
    if !problems.is_empty() {
        return;
    }
    for image in &set.images {
        if image.width as u64 * image.height as u64 <= 1 << 16 {
            let (cls, obj) = voc::paint(image).expect("paint");
            assert_eq!(cls.size(), (image.width, image.height));
            assert_eq!(obj.size(), cls.size());
        }
    }
});
