//! The taught cell, small (issue 11, "the taught objects in the cell"): `semcell dataset
//! synth --region-crops` renders labelled views and the crops the online stage
//! searches, `semcell train detector` (its default recipe: stems, branches and head)
//! teaches YOLOX-nano their classes, and `semcell eval synthetic` runs the online stage with
//! that detector (no oracle) against the truth. The full run (seeds 1-20 taught, 21-30
//! measured) is `bench/taught_synth.sh`; here 3 seeds are taught and measured on their
//! own views, which a working pipeline must mostly find (a broken dataset writer,
//! class order, export or scoring finds almost nothing: the COCO detector, which knows
//! neither the tables nor the tools, is the negative control). The taught spec's score
//! threshold is the validation set's best-F1 row, its description says the stems and
//! branches were trained, and `--misses` lists exactly the tools not found.

mod common;

use common::{s, semcell, stderr, stdout};

fn all_row(out: &str) -> (usize, usize) {
    let row = out
        .lines()
        .find(|l| l.trim_start().starts_with("all"))
        .unwrap_or_else(|| panic!("no 'all' row in {out}"));
    let f: Vec<&str> = row.split_whitespace().collect();
    (f[1].parse().unwrap(), f[2].parse().unwrap())
}

#[test]
fn a_detector_taught_on_rendered_views_finds_the_tools_in_their_regions() {
    let tmp = tempfile::tempdir().unwrap();
    let (data, out) = (tmp.path().join("views"), tmp.path().join("taught"));
    let o = semcell(
        &[
            "dataset",
            "synth",
            s(&data),
            "--train-seeds",
            "1..=3",
            "--valid-seeds",
            "4..=4",
            "--frames",
            "6",
            "--region-crops",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("12 classes"), "{}", stdout(&o));
    let crops = std::fs::read_dir(data.join("train/images"))
        .unwrap()
        .filter(|e| {
            let name = e.as_ref().unwrap().file_name();
            name.to_string_lossy().contains("dining_table")
        })
        .count();
    assert!(crops >= 6, "only {crops} table crops");
    let o = semcell(
        &[
            "train",
            "detector",
            "--data",
            s(&data),
            "--out",
            s(&out),
            "--epochs",
            "10",
            "--copies",
            "2",
            "--batch",
            "8",
            "--lr",
            "4e-3",
            "--backend",
            "tract",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let spec = std::fs::read_to_string(out.join("detector.toml")).unwrap();
    assert!(
        spec.contains("branch convolutions (cls_convs, reg_convs) and stems"),
        "{spec}"
    );
    let report: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("train/valid_report.json")).unwrap(),
    )
    .unwrap();
    let best = report["confidence"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|r| Some((r["f1"].as_f64()?, r["score_threshold"].as_f64()?)))
        .fold((-1.0, 0.0), |b, (f, t)| if f > b.0 { (f, t) } else { b });
    let score: f64 = spec
        .lines()
        .find_map(|l| l.strip_prefix("score = "))
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (score - best.1).abs() < 1e-6,
        "score {score}, best F1 at {best:?}"
    );
    let eval = |model: &str| {
        semcell(
            &[
                "eval",
                "synthetic",
                "--model",
                model,
                "--models",
                s(&out),
                "--seeds",
                "1..=3",
                "--frames",
                "6",
                "--min-found",
                "0.5",
                "--backend",
                "tract",
                "--misses",
            ],
            tmp.path(),
        )
    };
    let o = eval("detector");
    println!("taught:\n{}", stdout(&o));
    let (counted, found) = all_row(&stdout(&o));
    assert!(counted >= 15, "only {counted} tools counted");
    assert!(
        o.status.success(),
        "found {found} of {counted}: {}",
        stderr(&o)
    );
    let listed = stdout(&o)
        .lines()
        .find_map(|l| l.strip_prefix("misses ("))
        .and_then(|l| l.strip_suffix("):"))
        .map(|n| n.parse::<usize>().unwrap());
    assert_eq!(listed, Some(counted - found), "{}", stdout(&o));
    let reasons: usize = stdout(&o)
        .lines()
        .find_map(|l| l.strip_prefix("miss reasons: "))
        .unwrap()
        .split(", ")
        .filter(|r| !r.is_empty())
        .map(|r| r.rsplit(' ').next().unwrap().parse::<usize>().unwrap())
        .sum();
    assert_eq!(reasons, counted - found);
    // The negative control: the shipped COCO detector.
    let o = eval("yolox-nano");
    println!("COCO:\n{}", stdout(&o));
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
}
