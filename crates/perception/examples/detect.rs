//! Detect objects in an image with a model from the models path.
//!
//! cargo run --release -p semcell-perception --example detect -- IMAGE [MODEL]

use semcell_perception::{BackendOptions, Detector, ModelDirs};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let image_path = args.next().ok_or("usage: detect IMAGE [MODEL]")?;
    let model_name = args.next().unwrap_or_else(|| "yolox-nano".into());

    let model = ModelDirs::discover(&[]).find(&model_name)?;
    let detector = Detector::load(&model, &BackendOptions::default())?;
    let image = semcell_io::read_color(&image_path)?;

    let out = detector.detect(&image)?;
    for d in &out.detections {
        let b = d.bbox;
        println!(
            "{:<14} {:.3} [{:.0} {:.0} {:.0} {:.0}]",
            d.label, d.score, b.x0, b.y0, b.x1, b.y1
        );
    }
    println!(
        "{:.1} ms in all ({:?})",
        out.timings.total().as_secs_f64() * 1e3,
        out.timings
    );
    Ok(())
}
