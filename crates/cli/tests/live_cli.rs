//! `semcell synth --sequence` then `semcell live` end to end: the run writes the map,
//! the instances and the summary to `<cell>/live`; a run stopped halfway and resumed
//! gives the same map file, byte for byte, as one run; a damaged map is refused on
//! resume with exit code 2 and one line naming the file; `--record` writes what the map
//! publishes as a rosbag2 MCAP file that PyPI `rosbags` reads back as the saved map.

mod common;
#[path = "live_cli/record.rs"]
mod record;

use common::{assert_bad_args, assert_bad_input, read_json, s, semcell};

#[test]
fn live_over_a_synthetic_sequence_resumes_exactly() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let seq = dir.join("seq");
    let synth = semcell(
        &[
            "synth",
            "--sequence",
            "--out",
            s(&seq),
            "--seed",
            "6",
            "--visit-frames",
            "6",
            "--laps",
            "3",
            "--occlusion-frames",
            "12",
        ],
        dir,
    );
    assert!(
        synth.status.success(),
        "{}",
        String::from_utf8_lossy(&synth.stderr)
    );
    let events = read_json(&seq.join("truth/sequence.json"));
    assert_eq!(events["events"].as_array().unwrap().len(), 5);

    let one = semcell(
        &[
            "live",
            "--cell",
            "one",
            "--dataset",
            s(&seq),
            "--oracle",
            "--every",
            "10",
            "--record",
            "one.mcap",
        ],
        dir,
    );
    assert!(
        one.status.success(),
        "{}",
        String::from_utf8_lossy(&one.stderr)
    );
    record::bag_is_the_saved_map(&dir.join("one.mcap"), &dir.join("one/live"), 36, 10);
    let summary = read_json(&dir.join("one/live/summary.json"));
    assert_eq!(summary["frames"], 36);
    assert!(
        summary["instances"]["confirmed"].as_u64().unwrap() >= 3,
        "{summary}"
    );
    assert!(dir.join("one/live/map.ot.labels.json").is_file());
    // The gated run's per-frame costs.
    let run = read_json(&dir.join("one/live-run.json"));
    assert_eq!(run["costs"].as_array().unwrap().len(), 36);
    assert_eq!(
        run["costs"][0]["path"], "whole",
        "the first frame is perceived whole"
    );

    // "Where is X" from the saved map alone, under 10 ms (the bound).
    let instances = read_json(&dir.join("one/live/instances.json"));
    let class = instances["instances"]
        .as_array()
        .and_then(|a| a.iter().find(|i| i["state"] == "confirmed"))
        .map(|i| i["class"].as_str().unwrap().to_string())
        .expect("a confirmed instance");
    let asked = semcell(&["live", "--cell", "one", "--where", &class], dir);
    let text = String::from_utf8_lossy(&asked.stdout);
    assert!(asked.status.success() && text.contains(&class), "{text}");
    let ms: f64 = text
        .rsplit("answered from the map in ")
        .next()
        .and_then(|t| t.trim().trim_end_matches("ms").trim().parse().ok())
        .expect("the query's time");
    assert!(ms < 10.0, "{ms} ms");

    let half = semcell(
        &[
            "live",
            "--cell",
            "two",
            "--dataset",
            s(&seq),
            "--oracle",
            "--frames",
            "0..17",
        ],
        dir,
    );
    assert!(
        half.status.success(),
        "{}",
        String::from_utf8_lossy(&half.stderr)
    );
    assert_eq!(read_json(&dir.join("two/live/summary.json"))["frames"], 17);
    let rest = semcell(
        &[
            "live",
            "--cell",
            "two",
            "--dataset",
            s(&seq),
            "--oracle",
            "--resume",
        ],
        dir,
    );
    assert!(
        rest.status.success(),
        "{}",
        String::from_utf8_lossy(&rest.stderr)
    );
    let map = |cell: &str| std::fs::read(dir.join(cell).join("live/map.semcell")).unwrap();
    assert!(
        map("one") == map("two"),
        "resumed map differs from the one-run map"
    );
    assert_eq!(
        read_json(&dir.join("one/live/instances.json")),
        read_json(&dir.join("two/live/instances.json"))
    );

    let path = dir.join("two/live/map.semcell");
    let mut bytes = map("two");
    let n = bytes.len();
    bytes[n / 2] ^= 0x10;
    std::fs::write(&path, &bytes).unwrap();
    let bad = semcell(
        &[
            "live",
            "--cell",
            "two",
            "--dataset",
            s(&seq),
            "--oracle",
            "--resume",
        ],
        dir,
    );
    assert_bad_input(&bad, &["map.semcell", "corrupt"]);
    let bag = "no/such/dir/out.mcap";
    let args = [
        "live",
        "--cell",
        "three",
        "--dataset",
        s(&seq),
        "--oracle",
        "--record",
        bag,
    ];
    assert_bad_args(&args, dir, &[bag]);
    assert!(
        !dir.join("three/live").exists(),
        "a run with a bad --record wrote a map"
    );
}
