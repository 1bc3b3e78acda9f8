//! The default recipe on an ultralytics dataset, through the library (what
//! `semcell train detector --data DATA --out OUT` runs), with one line per stage.
//!
//! `cargo run --release -p semcell-train --example train_detector -- DATA OUT [EPOCHS [LR]]`

use semcell_perception::{BackendRequest, ModelDirs};
use semcell_train::data::DataSource;
use semcell_train::{train_detector, Progress, TrainConfig, TrainRequest};

struct Lines(String);

impl Progress for Lines {
    fn start(&mut self, stage: &str, _: u64) {
        self.0 = stage.to_string();
    }
    fn step(&mut self, _: &str) {}
    fn finish(&mut self, summary: &str) {
        eprintln!("{}: {summary}", self.0);
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [data, out, rest @ ..] = args.as_slice() else {
        return Err("usage: train_detector DATA OUT [EPOCHS [LR]]".into());
    };
    let dirs = ModelDirs::discover(&[]);
    let choice = semcell_perception::backend::auto::choose(BackendRequest::Auto, &dirs);
    let mut config = TrainConfig::default();
    if let Some(e) = rest.first() {
        config.epochs = e.parse()?;
    }
    if let Some(lr) = rest.get(1) {
        config.lr = lr.parse()?;
    }
    let source = |split: &str| DataSource {
        path: data.into(),
        format: "ultralytics".into(),
        split: Some(split.into()),
    };
    let request = TrainRequest {
        train: source("train"),
        valid: source("valid"),
        base: dirs.find("yolox-nano")?,
        out: out.into(),
        name: "detector".into(),
        config,
        backend: semcell_perception::BackendOptions {
            kind: choice.backend,
            threads: 0,
        },
        resume: false,
    };
    let outcome = train_detector(&request, &mut Lines(String::new()))?;
    let ev = &outcome.evaluation;
    println!(
        "backend {} ({}), timing {:?}",
        outcome.backend, choice.reason, outcome.seconds
    );
    println!(
        "untrained mAP@0.5 {:.4}; exported model: mAP@0.5 {:.4} over {:?}; mAP@[.5:.95] {:.4}",
        outcome.initial_map50, ev.map50, ev.classes, ev.report.stats.ap
    );
    Ok(())
}
