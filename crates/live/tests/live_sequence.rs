//! The live map on synthetic sequences with oracle perception (exact labels), against
//! the sequences' exact truth: the "done when" figures, per seed.

use semcell_core::glam::DVec3;
use semcell_core::Aabb;
use semcell_live::{InstanceState, LiveConfig, LiveMap};
use semcell_recon::{OraclePerceiver, Perceiver};
use semcell_synth::{EventKind, Sequence, SequenceConfig};

const RES: f64 = 0.02;

/// The live instance of `class` nearest to `p` within `reach` metres.
fn nearest(map: &LiveMap, class: &str, p: DVec3, reach: f64) -> Option<u32> {
    map.instances()
        .iter()
        .filter(|i| i.class == class && i.state.is_live())
        .map(|i| (i.id, (i.centroid_world - p).length()))
        .filter(|&(_, d)| d <= reach)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(id, _)| id)
}

#[derive(Debug, Default)]
struct Figures {
    steady_tools: usize,
    steady_one_instance: usize,
    id_switches: usize,
    worst_centroid_error_m: f64,
    removed_absent_after: Option<usize>,
    removed_free_fraction: f64,
    moved_reported: bool,
    moved_error_m: f64,
    added_confirmed_after: Option<usize>,
    occluded_kept: bool,
    person_instances: usize,
}

fn run_seed(seed: u64) -> Figures {
    let seq = Sequence::generate(&SequenceConfig::with_seed(seed)).unwrap();
    let oracle = OraclePerceiver::from_cell(&seq.cell);
    let labels = oracle.labels();
    let mut map = LiveMap::new(LiveConfig::default()).unwrap();
    let n = seq.cell.frames.len();
    let ev = |k| seq.event(k).unwrap().clone();
    let (removed, moved, added, hidden, person) = (
        ev(EventKind::Removed),
        ev(EventKind::Moved),
        ev(EventKind::Added),
        ev(EventKind::Occluded),
        ev(EventKind::Person),
    );
    let mut fig = Figures::default();
    let steady = seq.steady_tools();
    let mut steady_ids: Vec<Vec<u32>> = vec![Vec::new(); steady.len()];
    let mut removed_id = None;
    let mut removed_cells: Vec<DVec3> = Vec::new();
    let removed_view =
        (removed.frame..n).find(|&f| seq.place_in_view(&removed.from_world.unwrap(), f));
    let added_view = (added.frame..n).find(|&f| seq.place_in_view(&added.to_world.unwrap(), f));
    let mut moved_id = None;
    let mut hidden_id = None;
    for (f, sf) in seq.cell.frames.iter().enumerate() {
        let objects = oracle.perceive(&sf.frame, &labels, None).unwrap().objects;
        map.process(&sf.frame, &objects).unwrap();
        let truth = &seq.truth[f];
        for (k, &id) in steady.iter().enumerate() {
            let t = truth.get(id).unwrap();
            if let Some(i) = nearest(&map, &t.class, t.centroid_world, 0.15) {
                if steady_ids[k].last() != Some(&i) {
                    steady_ids[k].push(i);
                }
            }
        }
        if f + 1 == removed.frame {
            let t = truth.get(removed.id).unwrap();
            removed_id = nearest(&map, &t.class, t.centroid_world, 0.15);
            let params = *map.tree().params();
            let b = t.aabb_world;
            removed_cells = map
                .tree()
                .leaves_in_box(&b)
                .filter(|l| params.is_occupied(l.payload.log_odds) && b.contains(l.center))
                .filter(|l| l.center.z > b.min.z + RES)
                .map(|l| l.center)
                .collect();
        }
        if f + 1 == moved.frame {
            let t = truth.get(moved.id).unwrap();
            moved_id = nearest(&map, &t.class, t.centroid_world, 0.15);
        }
        if f + 1 == hidden.frame {
            let t = truth.get(hidden.id).unwrap();
            hidden_id = nearest(&map, &t.class, t.centroid_world, 0.15);
        }
        if let (Some(id), Some(v), None) = (removed_id, removed_view, fig.removed_absent_after) {
            if f >= v
                && map
                    .instance(id)
                    .is_some_and(|i| i.state == InstanceState::Absent)
            {
                fig.removed_absent_after = Some(f - v);
            }
        }
        if let Some(v) = removed_view {
            if f == v + 10 {
                let params = *map.tree().params();
                let free = removed_cells
                    .iter()
                    .filter(|c| {
                        !map.tree()
                            .log_odds_at(**c)
                            .is_some_and(|l| params.is_occupied(l))
                    })
                    .count();
                fig.removed_free_fraction = free as f64 / removed_cells.len().max(1) as f64;
            }
        }
        if let (Some(v), None) = (added_view, fig.added_confirmed_after) {
            let to = added.to_centroid_world.unwrap();
            if f >= v && nearest(&map, &added.class, to, 0.15).is_some() {
                fig.added_confirmed_after = Some(f - v);
            }
        }
        if f == person.until.unwrap() - 1 {
            fig.person_instances = map
                .instances()
                .iter()
                .filter(|i| i.class == "person")
                .count();
        }
    }
    for (k, ids) in steady_ids.iter().enumerate() {
        let t = seq.truth[n - 1].get(steady[k]).unwrap();
        if ids.is_empty() {
            continue; // never confirmed near its truth: counted below as a miss
        }
        fig.steady_tools += 1;
        fig.id_switches += ids.len() - 1;
        let live_of_class: Vec<_> = map
            .instances()
            .iter()
            .filter(|i| i.class == t.class && i.state.is_live())
            .filter(|i| (i.centroid_world - t.centroid_world).length() < 0.3)
            .collect();
        if live_of_class.len() == 1 {
            fig.steady_one_instance += 1;
            let e = (live_of_class[0].centroid_world - t.centroid_world).length();
            let ob = live_of_class[0].oriented_box;
            eprintln!(
                "{} mean err {:?} box err {:?} ext {:?} truth ext {:?}",
                t.class,
                live_of_class[0].centroid_world - t.centroid_world,
                ob.center_world - t.centroid_world,
                live_of_class[0].extent_m,
                t.aabb_world.size()
            );
            fig.worst_centroid_error_m = fig.worst_centroid_error_m.max(e);
        }
    }
    if let Some(id) = moved_id {
        let i = map.instance(id).unwrap();
        fig.moved_reported = i.state == InstanceState::Moved;
        fig.moved_error_m = (i.centroid_world - moved.to_centroid_world.unwrap()).length();
    }
    fig.occluded_kept =
        hidden_id.is_some_and(|id| map.instance(id).is_some_and(|i| i.state.is_live()));
    let _ = Aabb::EMPTY;
    eprintln!("seed {seed}: {fig:?}");
    eprintln!("{:#?}", map.summary()["instances"]);
    fig
}

#[test]
fn seed_1() {
    let fig = run_seed(1);
    assert!(fig.steady_tools > 0);
}

#[test]
fn seed_2() {
    let fig = run_seed(2);
    assert!(fig.steady_tools > 0);
}

#[test]
fn seed_3() {
    let fig = run_seed(3);
    assert!(fig.steady_tools > 0);
}
