//! The JSON summary `semcell ros --summary` writes at exit.

/// The run's summary: frames, drops by reason, the per-frame latency (numpy-linear
/// median and p90, `semcell_bench::trials::Summary`), messages recorded.
pub fn summary_json(r: &semcell_ros::app::RunReport) -> serde_json::Value {
    let e = &r.every_frame;
    let dropped: serde_json::Map<String, serde_json::Value> = r
        .dropped
        .iter()
        .map(|(k, n)| (k.to_string(), (*n).into()))
        .collect();
    serde_json::json!({
        "frames_made": r.frames_made,
        "dropped": dropped,
        "every_frame": {
            "reconstructed": e.reconstructed,
            "skipped_busy": e.skipped_busy,
            "skipped_no_survey": e.skipped_no_survey,
            "failed": e.failed,
            "latency": semcell_bench::trials::Summary::or_zero(&e.latency_ms),
            "latency_ms": e.latency_ms,
        },
        "recorded_messages": r.recorded,
    })
}
