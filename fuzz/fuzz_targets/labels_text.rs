//! Label text formats: a YOLO / ultralytics label line (`labels::yolo::parse_line`) and
//! ultralytics' `data.yaml` subset (`labels::yaml::parse`). A parsed line has a finite
//! box inside the image (to the tolerance) with its polygon's extent; YAML never panics.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_io::labels::{yaml, yolo, Region};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = yaml::parse(std::path::Path::new("data.yaml"), text);
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        if let Ok(o) = yolo::parse_line(line, 5, true, 640, 480) {
            let [x0, y0, x1, y1] = o.bbox;
            assert!(
                o.bbox.iter().all(|v| v.is_finite()) && x0 <= x1 && y0 <= y1,
                "{line:?}: {:?}",
                o.bbox
            );
            assert!(
                x0 >= -1e-3 && y0 >= -1e-3 && x1 <= 640.001 && y1 <= 480.001,
                "{line:?}: {:?}",
                o.bbox
            );
            if let Some(Region::Shapes(parts)) = &o.region {
                assert_eq!(parts[0].extent(), o.bbox);
            }
        }
    }
});
