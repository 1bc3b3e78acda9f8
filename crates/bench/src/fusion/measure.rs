//! The timed passes of [`super::run`]: each case over the whole sequence into a fresh
//! map, in a rayon pool of the asked size.

use std::time::Instant;

use semcell_core::ClassTable;
use semcell_live::{LiveConfig, LiveMap};
use semcell_map::fusion::{integrate_labelled_frame, FusedOctree, FusionConfig};
use semcell_map::integrate::insert_frame;
use semcell_map::octree::{Occupancy, Octree};

use super::{frame_error, BenchFrame, Case, CaseResult, FusionBench, FusionBenchError};
use crate::trials::Summary;

/// What one pass left behind.
struct Pass {
    ms: f64,
    points: usize,
    leaves: usize,
    occupied: usize,
    labelled: usize,
}

impl Pass {
    /// A pass that left the fused map `tree`: its leaves, occupied and labelled leaves.
    fn of_fused(tree: &FusedOctree, ms: f64, points: usize) -> Self {
        let params = *tree.params();
        let occupied: Vec<_> = tree
            .leaves()
            .filter(|l| params.is_occupied(l.payload.log_odds))
            .map(|l| l.payload.label().is_some())
            .collect();
        Self {
            ms,
            points,
            leaves: tree.leaf_count(),
            occupied: occupied.len(),
            labelled: occupied.iter().filter(|&&b| b).count(),
        }
    }
}

/// Runs `case` over `frames` once into a fresh map.
fn pass(
    case: Case,
    frames: &[BenchFrame],
    classes: &ClassTable,
    bench: &FusionBench,
    res: f64,
) -> Result<Pass, FusionBenchError> {
    let config_error = |e: &dyn std::fmt::Display| FusionBenchError::Config(e.to_string());
    let excluded: Vec<u16> = bench
        .person_classes
        .iter()
        .filter_map(|c| classes.id(c))
        .collect();
    let fusion = FusionConfig {
        excluded_classes: excluded,
        ..bench.fusion.clone()
    };
    let mut points = 0;
    match case {
        Case::Fusion => {
            let mut tree = FusedOctree::new(res).map_err(|e| config_error(&e))?;
            let t = Instant::now();
            for f in frames {
                let s = integrate_labelled_frame(
                    &mut tree,
                    &f.frame,
                    &f.labels,
                    Some(&f.scores),
                    &fusion,
                )
                .map_err(|e| frame_error(f, e))?;
                points += s.points;
            }
            Ok(Pass::of_fused(
                &tree,
                t.elapsed().as_secs_f64() * 1e3,
                points,
            ))
        }
        Case::Occupancy => {
            let mut tree = Octree::<Occupancy>::new(res).map_err(|e| config_error(&e))?;
            let t = Instant::now();
            for f in frames {
                let s = insert_frame(
                    &mut tree,
                    &f.frame,
                    None,
                    &fusion.cloud,
                    None,
                    &fusion.insert,
                )
                .map_err(|e| frame_error(f, e))?;
                points += s.points;
            }
            let ms = t.elapsed().as_secs_f64() * 1e3;
            Ok(Pass {
                ms,
                points,
                leaves: tree.leaf_count(),
                occupied: tree.occupied_leaf_count(),
                labelled: 0,
            })
        }
        Case::Live => {
            let config = LiveConfig {
                resolution_m: res,
                fusion,
                person_classes: bench.person_classes.clone(),
                ..LiveConfig::default()
            };
            let mut map = LiveMap::new(config).map_err(|e| config_error(&e))?;
            let t = Instant::now();
            for f in frames {
                let r = map
                    .process(&f.frame, &f.objects)
                    .map_err(|e| frame_error(f, e))?;
                points += r.insert.points;
            }
            Ok(Pass::of_fused(
                map.tree(),
                t.elapsed().as_secs_f64() * 1e3,
                points,
            ))
        }
    }
}

/// Measures `cases` at every leaf size and thread count of `bench` over `frames`
/// (`classes`: the table the frames' labels use). `progress(case, res, threads)` is
/// called before each.
pub fn run(
    frames: &[BenchFrame],
    classes: &ClassTable,
    bench: &FusionBench,
    cases: &[Case],
    mut progress: impl FnMut(Case, f64, usize),
) -> Result<Vec<CaseResult>, FusionBenchError> {
    if frames.is_empty() || bench.repeats == 0 {
        return Err(FusionBenchError::Config("no frames or no repeats".into()));
    }
    let mut out = Vec::new();
    for &res in &bench.resolutions_m {
        for &threads in &bench.threads {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads.max(1))
                .build()
                .map_err(|e| FusionBenchError::Config(e.to_string()))?;
            for &case in cases {
                progress(case, res, threads);
                let passes: Vec<Pass> = pool.install(|| {
                    (0..bench.warmup + bench.repeats)
                        .map(|_| pass(case, frames, classes, bench, res))
                        .collect::<Result<_, _>>()
                })?;
                let timed = &passes[bench.warmup..];
                let per_frame: Vec<f64> =
                    timed.iter().map(|p| p.ms / frames.len() as f64).collect();
                let last = &timed[timed.len() - 1];
                out.push(CaseResult {
                    case,
                    resolution_m: res,
                    threads,
                    ms_per_frame: Summary::of(&per_frame)
                        .ok_or_else(|| FusionBenchError::Config("non-finite timing".into()))?,
                    points_per_frame: last.points as f64 / frames.len() as f64,
                    leaves: last.leaves,
                    occupied_leaves: last.occupied,
                    labelled_leaves: last.labelled,
                });
            }
        }
    }
    Ok(out)
}
