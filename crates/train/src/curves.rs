//! The learning curves, as PNG + SVG through semcell-metrics' plots: `loss` (the
//! training loss and its parts per epoch) and `map` (validation mAP@0.5 over the
//! classes with enough instances, and mAP@[0.5:0.95]).

use std::path::{Path, PathBuf};

use semcell_metrics::plot::{write_plot, LineChart, Series};

use crate::checkpoint::EpochRecord;
use crate::Result;

/// Writes `dir/loss.{png,svg}` and `dir/map.{png,svg}`; returns the files.
pub fn write_curves(history: &[EpochRecord], dir: &Path) -> Result<Vec<PathBuf>> {
    let epochs = history.len().max(1) as f64;
    let series = |label: &str, f: &dyn Fn(&EpochRecord) -> f64| {
        Series::new(
            label,
            history.iter().map(|r| (r.epoch as f64, f(r))).collect(),
        )
        .with_markers()
    };
    let top = history
        .iter()
        .map(|r| {
            r.loss
                .total
                .max(5.0 * r.loss.iou)
                .max(r.loss.obj)
                .max(r.loss.cls)
        })
        .fold(0.0f64, f64::max);
    let mut loss = LineChart::unit("Training loss (Eq. L.1)", "epoch", "loss per positive")
        .with_series(series("total", &|r| r.loss.total))
        .with_series(series("5 x IoU", &|r| 5.0 * r.loss.iou))
        .with_series(series("objectness", &|r| r.loss.obj))
        .with_series(series("class", &|r| r.loss.cls));
    loss.x_range = (1.0, epochs.max(2.0));
    loss.y_range = (0.0, (top * 1.05).max(1e-3));
    let mut map = LineChart::unit("Validation mAP", "epoch", "mAP")
        .with_series(series("mAP@0.5 (classes with enough instances)", &|r| {
            r.map50
        }))
        .with_series(series("mAP@[0.5:0.95]", &|r| r.map));
    map.x_range = loss.x_range;
    let mut files = Vec::new();
    files.extend(write_plot(&loss, &dir.join("loss"))?);
    files.extend(write_plot(&map, &dir.join("map"))?);
    Ok(files)
}
