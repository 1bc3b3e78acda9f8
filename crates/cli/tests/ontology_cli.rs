//! `semcell ontology`: set/replace/remove semantics through the binary, exit codes, and
//! malformed files (one-line error, exit code 2, file untouched).

mod common;

use std::path::Path;

use common::{assert_bad_input, read_json, semcell, stderr, stdout};

fn relations(path: &Path) -> Vec<(String, String, String)> {
    let v = read_json(path);
    v["ontologies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let s = |k: &str| r[k].as_str().unwrap().to_string();
            (s("dynamic"), s("static"), s("task"))
        })
        .collect()
}

fn rel(d: &str, s: &str, t: &str) -> (String, String, String) {
    (d.into(), s.into(), t.into())
}

#[test]
fn set_appends_replaces_in_place_and_removes() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let set = |dynamic: &str, on: &str, task: &str| {
        let o = semcell(
            &[
                "ontology", "set", dynamic, "--on", on, "--task", task, "--cell", "cell",
            ],
            d,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
    };
    assert!(set("screwdriver", "table", "screwing").starts_with("added"));
    assert!(set("cup", "dining table", "drinking").starts_with("added"));
    let out = set("screwdriver", "shelf", "screwing");
    assert!(
        out.starts_with("replaced screwdriver -> table (screwing) with screwdriver -> shelf"),
        "{out}"
    );
    let file = d.join("cell/ontology.json");
    assert_eq!(
        relations(&file),
        [
            rel("screwdriver", "shelf", "screwing"),
            rel("cup", "dining table", "drinking")
        ],
        "the replaced relation keeps its place"
    );

    let list = semcell(
        &["ontology", "list", "--on", "dining table", "--cell", "cell"],
        d,
    );
    assert!(list.status.success());
    let lines: Vec<_> = stdout(&list).lines().map(str::to_string).collect();
    assert_eq!(lines.len(), 2, "header and one row: {lines:?}");
    assert!(lines[1].starts_with("cup") && lines[1].ends_with("drinking"));

    let json = semcell(
        &[
            "ontology",
            "list",
            "--dynamic",
            "screwdriver",
            "--json",
            "--file",
            "cell/ontology.json",
        ],
        d,
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&json)).unwrap();
    assert_eq!(v["ontologies"][0]["static"], "shelf");
    assert_eq!(v["ontologies"].as_array().unwrap().len(), 1);

    let rm = semcell(&["ontology", "remove", "screwdriver", "--cell", "cell"], d);
    assert!(rm.status.success(), "{}", stderr(&rm));
    assert_eq!(relations(&file), [rel("cup", "dining table", "drinking")]);
    let again = semcell(&["ontology", "remove", "screwdriver", "--cell", "cell"], d);
    assert_bad_input(&again, &["no relation for dynamic object \"screwdriver\""]);
}

#[test]
fn malformed_files_exit_2_with_one_line_and_stay_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cases: &[(&str, &str)] = &[
        ("{\"ontologies\": [", "not valid JSON"),
        (
            r#"{"ontologies": [{"dynamic": "cup", "static": "table", "tsk": "x"}]}"#,
            r#"unknown key "tsk""#,
        ),
        (
            r#"{"ontologies": [{"dynamic": " ", "static": "table", "task": "x"}]}"#,
            "ontologies[0].dynamic: empty name",
        ),
        (
            r#"{"ontologies": [{"dynamic": "cup", "static": "table", "task": "a"},
                               {"dynamic": "cup", "static": "shelf", "task": "b"}]}"#,
            "ontologies[0] and ontologies[1] both relate dynamic object \"cup\"",
        ),
        (r#"{"ontologies": {}}"#, "expected an array, got an object"),
    ];
    for (i, (content, expected)) in cases.iter().enumerate() {
        let name = format!("bad{i}.json");
        let path = d.join(&name);
        std::fs::write(&path, content).unwrap();
        for args in [
            vec![
                "ontology", "set", "mouse", "--on", "table", "--task", "pointing",
            ],
            vec!["ontology", "remove", "cup"],
            vec!["ontology", "list"],
            vec!["ontology", "check"],
        ] {
            let mut args = args.clone();
            args.extend(["--file", name.as_str()]);
            let o = semcell(&args, d);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{args:?} on {content}: {err}");
            let last = err.lines().last().unwrap_or_default();
            assert!(
                last.starts_with("error: ") && last.contains(&name) && last.contains(expected),
                "{args:?} on {content}: {err}"
            );
            if args[1] != "check" {
                assert_eq!(err.lines().count(), 1, "one-line error: {err}");
            }
            assert_eq!(
                std::fs::read_to_string(&path).unwrap(),
                *content,
                "{args:?} left the file untouched"
            );
        }
    }
    let listing: Vec<_> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| !n.starts_with("bad"))
        .collect();
    assert!(listing.is_empty(), "no temporary files: {listing:?}");
}

#[test]
fn check_warns_about_unknown_labels_and_strict_fails() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("labels.txt"), "cup\ndining table\n\n").unwrap();
    std::fs::write(
        d.join("o.json"),
        r#"{"ontologies": [{"dynamic": "cup", "static": "dining table", "task": "drinking"},
                           {"dynamic": "screwdriver", "static": "surface", "task": "screwing"}]}"#,
    )
    .unwrap();
    let args = [
        "ontology",
        "check",
        "--labels",
        "labels.txt",
        "--label",
        "surface",
        "--file",
        "o.json",
    ];
    let o = semcell(&args, d);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let warnings: Vec<_> = err.lines().filter(|l| l.starts_with("warning:")).collect();
    assert_eq!(warnings.len(), 1, "{err}");
    assert!(warnings[0].contains("ontologies[1].dynamic: \"screwdriver\" is not a known label"));
    assert!(warnings[0].contains("known labels: surface, cup, dining table"));
    assert!(stdout(&o).contains("2 relation(s), 1 warning(s)"));

    let mut strict = args.to_vec();
    strict.push("--strict");
    assert_eq!(semcell(&strict, d).status.code(), Some(2));

    let missing = semcell(&["ontology", "list", "--file", "nope.json"], d);
    assert_bad_input(&missing, &["nope.json"]);
    let neither = semcell(&["ontology", "list"], d);
    assert_eq!(neither.status.code(), Some(2), "clap usage error");
}
