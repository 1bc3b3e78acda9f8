//! Servers over the real engine ([`semcell_server::EngineService`]): the synthetic work
//! cell with oracle perception (no model needed), and a real TUM frame with the default
//! detector (shared data and `semcell models fetch` needed; skipped without them, a
//! failure under `SEMCELL_REQUIRE_REFERENCES=1`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use semcell_recon::model_perceiver::DEFAULT_DETECTOR;
use semcell_recon::ModelPerceiver;
use semcell_server::{EngineService, EngineServiceConfig, PerceptionChoice, ServerConfig};
use semcell_synth::{SynthCell, SynthConfig};
use semcell_testkit::{references_required, require};

use super::Running;

/// The synthetic cell's seed in these tests (the demo's).
pub const SEED: u64 = 1;
/// The TUM sequence of the real-frame tests, under the shared folder.
pub const TUM: &str = "data/rgbd/tum_fr1_desk";

/// A relation of the synthetic ontology, `(dynamic, static, task)`.
pub type Triple = (String, String, String);

/// The synthetic cell the service renders for [`SEED`] (same config, same bytes).
pub fn synth_cell() -> SynthCell {
    SynthCell::generate(&SynthConfig {
        frames: semcell_server::engine_service::SYNTHETIC_FRAMES,
        ..SynthConfig::with_seed(SEED)
    })
    .expect("synthetic cell")
}

/// A tool of `cell` that frame 0 shows well (at least 2000 pixels), lying on the
/// static object its ontology relation names, which frame 0 shows too, the only tool
/// of its class: the relation the online stage must answer with "found, on that static
/// class". Returns the relation and the tool's instance id.
pub fn findable_tool(cell: &SynthCell) -> (Triple, u16) {
    let f = &cell.frames[0];
    let mut best: Option<(usize, Triple, u16)> = None;
    for t in cell.tools() {
        let (Some(parent), Some(class), Some(task)) = (t.parent_static, &t.parent_class, &t.task)
        else {
            continue;
        };
        let unique = cell.tools().filter(|o| o.class == t.class).count() == 1;
        let seen = f
            .visible(t.id)
            .map_or(0, |v| if v.touches_border { 0 } else { v.pixels });
        let parent_seen = f.visible(parent).map_or(0, |v| v.pixels);
        if unique && t.on_related_static == Some(true) && seen >= 2000 && parent_seen >= 5000 {
            let triple = (t.class.clone(), class.clone(), task.clone());
            if best.as_ref().is_none_or(|b| seen > b.0) {
                best = Some((seen, triple, t.id));
            }
        }
    }
    let (_, triple, id) = best.expect("seed 1 has a well visible tool on its related static");
    (triple, id)
}

/// A cell directory and an empty data root in `tmp`.
fn dirs(tmp: &Path) -> (PathBuf, PathBuf) {
    let cell = tmp.join("cell");
    let data = tmp.join("data");
    std::fs::create_dir_all(&data).unwrap();
    (cell, data)
}

/// The engine over the synthetic cell of [`SEED`] with oracle perception, in `tmp/cell`.
pub fn synthetic_service(tmp: &Path) -> (EngineService, ServerConfig) {
    let (cell, data) = dirs(tmp);
    let service = EngineService::open(&EngineServiceConfig {
        cell_dir: cell.clone(),
        perception: PerceptionChoice::Synthetic(SEED),
        ..EngineServiceConfig::default()
    })
    .expect("synthetic engine service");
    let config = ServerConfig {
        cell_dir: cell,
        data_roots: vec![data],
        body_limit_bytes: 8 * 1024 * 1024,
        ..ServerConfig::default()
    };
    (service, config)
}

/// A server over [`synthetic_service`].
pub fn synthetic_server(tmp: &Path) -> Running {
    let (service, config) = synthetic_service(tmp);
    super::start(Arc::new(service), config)
}

/// True when the default detector is installed; else skips (prints why) or, when
/// references are required, panics.
pub fn require_default_detector(test: &str) -> bool {
    let dirs = semcell_perception::ModelDirs::discover(&[]);
    if ModelPerceiver::default_installed(&dirs) {
        return true;
    }
    let why = format!(
        "the default detector {DEFAULT_DETECTOR} is not installed (run `semcell models fetch`)"
    );
    assert!(
        !references_required(),
        "{test}: {why}, and SEMCELL_REQUIRE_REFERENCES=1"
    );
    eprintln!("SKIP {test}: {why}");
    false
}

/// A server over the engine with the default models and the TUM fr1/desk sequence as
/// its data root (its frame 0 is the current frame); `None` (skip) without them.
pub fn tum_server(tmp: &Path, test: &str) -> Option<Running> {
    let tum = require(TUM, test)?;
    if !require_default_detector(test) {
        return None;
    }
    let cell = tmp.join("cell");
    let service = EngineService::open(&EngineServiceConfig {
        cell_dir: cell.clone(),
        data_roots: vec![tum.clone()],
        ..EngineServiceConfig::default()
    })
    .expect("engine service with the default models");
    let config = ServerConfig {
        cell_dir: cell,
        data_roots: vec![tum],
        ..ServerConfig::default()
    };
    Some(super::start(Arc::new(service), config))
}

/// Fuses the first 24 frames of synthetic sequence 1 with oracle perception into a live
/// map saved in `<cell>/live`, as `semcell live` does; returns its instance count.
pub fn live_map_in(cell: &Path) -> usize {
    use semcell_recon::Perceiver;
    let seq = semcell_synth::Sequence::generate(&semcell_synth::SequenceConfig::with_seed(1))
        .expect("synthetic sequence");
    let oracle = semcell_recon::OraclePerceiver::from_cell(&seq.cell);
    let labels = oracle.labels();
    let mut map = semcell_live::LiveMap::new(semcell_live::LiveConfig::default()).unwrap();
    for sf in seq.cell.frames.iter().take(24) {
        let objects = oracle.perceive(&sf.frame, &labels, None).unwrap().objects;
        map.process(&sf.frame, &objects).unwrap();
    }
    map.save(cell.join("live")).expect("save the live map");
    let n = map.instances().len();
    assert!(n > 0, "the live map has instances");
    n
}
