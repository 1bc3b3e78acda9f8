//! The taught cell, small (issue 11, "the taught objects in the cell"): `semcell dataset
//! synth` renders labelled views, `semcell train detector --train-convs` teaches
//! YOLOX-nano their classes, and `semcell eval synthetic` runs the online stage with
//! that detector (no oracle) against the truth. The full run (seeds 1-20 taught, 21-30
//! measured) is `bench/taught_synth.sh`; here 3 seeds are taught and measured on their
//! own views, which a working pipeline must mostly find (a broken dataset writer,
//! class order, export or scoring finds almost nothing: the COCO detector, which knows
//! neither the tables nor the tools, is the negative control).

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
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("12 classes"), "{}", stdout(&o));
    let o = semcell(
        &[
            "train",
            "detector",
            "--data",
            s(&data),
            "--out",
            s(&out),
            "--train-convs",
            "--epochs",
            "20",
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
    // The negative control: the shipped COCO detector.
    let o = eval("yolox-nano");
    println!("COCO:\n{}", stdout(&o));
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
}
