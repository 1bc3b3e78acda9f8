//! Statistics and the table of `semcell bench perception`: warm-up and timed runs,
//! mean, standard deviation (n - 1) and median per stage.

use std::time::Duration;

use semcell_perception::BackendKind;
use serde::Serialize;

/// One measured stage.
#[derive(Debug, Serialize)]
pub(super) struct Row {
    pub(super) backend: BackendKind,
    pub(super) case: String,
    pub(super) stage: &'static str,
    pub(super) mean_ms: f64,
    pub(super) std_ms: f64,
    pub(super) median_ms: f64,
}

#[derive(Serialize)]
pub(super) struct Report {
    pub(super) frame: String,
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) detector: String,
    pub(super) segmenter: String,
    pub(super) threads: usize,
    pub(super) warmup: usize,
    pub(super) repeats: usize,
    pub(super) rows: Vec<Row>,
}

/// Warm-up, then `repeats` runs of `f`, each returning its stage durations.
pub(super) fn measure<const N: usize>(
    warmup: usize,
    repeats: usize,
    mut f: impl FnMut() -> anyhow::Result<[Duration; N]>,
) -> anyhow::Result<Vec<[Duration; N]>> {
    for _ in 0..warmup {
        f()?;
    }
    (0..repeats).map(|_| f()).collect()
}

pub(super) fn rows_for<const N: usize>(
    kind: BackendKind,
    case: &str,
    stages: [&'static str; N],
    samples: &[[Duration; N]],
) -> Vec<Row> {
    let totals: Vec<Duration> = samples.iter().map(|s| s.iter().sum()).collect();
    rows_with_total(kind, case, stages, samples, &totals)
}

/// One row per stage, then a `total` row of `totals` (one per sample): their sum for
/// stages run one after another ([`rows_for`]), the wall time when they overlap.
pub(super) fn rows_with_total<const N: usize>(
    kind: BackendKind,
    case: &str,
    stages: [&'static str; N],
    samples: &[[Duration; N]],
    totals: &[Duration],
) -> Vec<Row> {
    let mut rows: Vec<Row> = (0..N)
        .map(|i| stats(kind, case, stages[i], samples.iter().map(|s| s[i])))
        .collect();
    rows.push(stats(kind, case, "total", totals.iter().copied()));
    rows
}

fn stats(
    kind: BackendKind,
    case: &str,
    stage: &'static str,
    d: impl Iterator<Item = Duration>,
) -> Row {
    let mut ms: Vec<f64> = d.map(|d| d.as_secs_f64() * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    let n = ms.len() as f64;
    let mean = ms.iter().sum::<f64>() / n;
    let var = ms.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    let mid = ms.len() / 2;
    let median = if ms.len() % 2 == 1 {
        ms[mid]
    } else {
        0.5 * (ms[mid - 1] + ms[mid])
    };
    Row {
        backend: kind,
        case: case.to_string(),
        stage,
        mean_ms: mean,
        std_ms: var.sqrt(),
        median_ms: median,
    }
}

pub(super) fn print_table(r: &Report) {
    println!(
        "{} ({}x{}), detector {}, segmenter {}, {} thread(s), {} warm-up + {} runs",
        r.frame, r.width, r.height, r.detector, r.segmenter, r.threads, r.warmup, r.repeats
    );
    println!(
        "{:<7} {:<12} {:<12} {:>9} {:>8} {:>9}",
        "backend", "case", "stage", "mean ms", "std ms", "median ms"
    );
    for row in &r.rows {
        println!(
            "{:<7} {:<12} {:<12} {:>9.2} {:>8.2} {:>9.2}",
            row.backend.name(),
            row.case,
            row.stage,
            row.mean_ms,
            row.std_ms,
            row.median_ms
        );
    }
}
