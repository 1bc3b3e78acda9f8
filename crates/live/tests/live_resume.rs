//! Save, load, go on: the map after loading equals the map before, bit for bit, and
//! goes on exactly as the one never saved; damaged or other-version files are refused
//! with one line naming them.

use semcell_live::{LiveConfig, LiveMap};
use semcell_map::fusion;
use semcell_recon::{OraclePerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};

fn same(a: &LiveMap, b: &LiveMap) {
    assert_eq!(fusion::encode(a.tree()), fusion::encode(b.tree()));
    assert_eq!(a.instances(), b.instances());
    assert_eq!(a.frames(), b.frames());
    assert_eq!(
        a.classes().iter().collect::<Vec<_>>(),
        b.classes().iter().collect::<Vec<_>>()
    );
}

#[test]
fn resume_is_exact_and_bad_files_are_refused() {
    let mut config = SequenceConfig::with_seed(5);
    config.visit_frames = 6;
    config.laps = 3;
    config.occlusion_frames = 12;
    let seq = Sequence::generate(&config).unwrap();
    let oracle = OraclePerceiver::from_cell(&seq.cell);
    let labels = oracle.labels();
    let objects = |i: usize| {
        oracle
            .perceive(&seq.cell.frames[i].frame, &labels, None)
            .unwrap()
            .objects
    };
    let mut map = LiveMap::new(LiveConfig::default()).unwrap();
    let half = seq.cell.frames.len() / 2;
    for i in 0..half {
        map.process(&seq.cell.frames[i].frame, &objects(i)).unwrap();
    }
    assert!(!map.instances().is_empty());
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("live");
    map.save(&dir).unwrap();
    let mut back = LiveMap::load(&dir).unwrap();
    same(&map, &back);
    for i in half..seq.cell.frames.len() {
        let o = objects(i);
        map.process(&seq.cell.frames[i].frame, &o).unwrap();
        back.process(&seq.cell.frames[i].frame, &o).unwrap();
    }
    same(&map, &back);
    // Saving again replaces the folder.
    map.save(&dir).unwrap();
    same(&map, &LiveMap::load(&dir).unwrap());
    for name in [
        "map.semcell",
        "instances.json",
        "summary.json",
        "map.bt",
        "map.ot",
        "map.ot.labels.json",
    ] {
        assert!(dir.join(name).is_file(), "{name}");
    }

    // "Where is X" from the loaded map alone, every class, under 10 ms (the bound;
    // it is a scan of the instances, microseconds here).
    let loaded = LiveMap::load(&dir).unwrap();
    let t = std::time::Instant::now();
    let found: usize = loaded
        .classes()
        .iter()
        .map(|(_, name)| loaded.where_is(name).len())
        .sum();
    let query_ms = t.elapsed().as_secs_f64() * 1e3;
    eprintln!(
        "where_is over {} classes: {query_ms:.3} ms, {found} answers",
        loaded.classes().len()
    );
    assert!(
        found > 0 && query_ms < 10.0,
        "{found} answers in {query_ms} ms"
    );

    // Per live instance: its core cells as a PLY and its box as JSON.
    for inst in map.instances().iter().filter(|i| i.state.is_live()) {
        let cloud = semcell_io::read_ply(dir.join(format!("instances/{}.ply", inst.id))).unwrap();
        assert_eq!(cloud.len(), inst.core_leaves.len());
        let text =
            std::fs::read_to_string(dir.join(format!("instances/{}.json", inst.id))).unwrap();
        let json: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(json["class"], inst.class.as_str());
        // Tolerance: JSON prints f64 exactly (shortest round-trip form).
        assert_eq!(
            json["oriented_box"]["yaw"].as_f64(),
            Some(inst.oriented_box.yaw)
        );
    }

    let map_file = dir.join("map.semcell");
    let bytes = std::fs::read(&map_file).unwrap();
    let mut damaged = bytes.clone();
    damaged[bytes.len() / 3] ^= 1;
    std::fs::write(&map_file, &damaged).unwrap();
    let err = LiveMap::load(&dir).unwrap_err().to_string();
    assert!(
        err.contains("map.semcell") && err.contains("corrupt") && !err.contains('\n'),
        "{err}"
    );
    std::fs::write(&map_file, &bytes).unwrap();

    let inst = dir.join("instances.json");
    let text = std::fs::read_to_string(&inst).unwrap();
    std::fs::write(
        &inst,
        text.replacen(
            &format!("\"version\": {}", semcell_live::LIVE_VERSION),
            "\"version\": 0",
            1,
        ),
    )
    .unwrap();
    let err = LiveMap::load(&dir).unwrap_err().to_string();
    assert!(
        err.contains("instances.json") && err.contains("version 0") && !err.contains('\n'),
        "{err}"
    );
    std::fs::write(&inst, &text[..text.len() / 2]).unwrap();
    let err = LiveMap::load(&dir).unwrap_err().to_string();
    assert!(
        err.contains("instances.json") && !err.contains('\n'),
        "{err}"
    );
}
