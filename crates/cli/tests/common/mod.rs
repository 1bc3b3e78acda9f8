//! What the CLI tests share: running the `semcell` binary, its output as text, and the
//! check every bad-input case makes (exit code 2 and a single `error:` line naming the
//! problem).

#![allow(dead_code)] // each test file uses a part

use std::path::Path;
use std::process::{Command, Output};

/// The `semcell` binary under test, to add arguments to.
pub fn semcell_cmd() -> Command {
    Command::new(env!("CARGO_BIN_EXE_semcell"))
}

/// Runs `semcell ARGS` in `dir` and returns its output, whatever its exit code.
pub fn semcell(args: &[&str], dir: &Path) -> Output {
    semcell_cmd()
        .args(args)
        .current_dir(dir)
        .output()
        .expect("running semcell")
}

/// What the process printed on stdout.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// What the process printed on stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts what bad input must give: exit code 2 and a stderr of exactly one line,
/// starting `error: ` and containing every one of `needles`.
#[track_caller]
pub fn assert_bad_input(o: &Output, needles: &[&str]) {
    check_bad_input(o, needles, "");
}

/// Runs `semcell ARGS` in `dir` and asserts [`assert_bad_input`] of it, naming the
/// arguments when it fails.
#[track_caller]
pub fn assert_bad_args(args: &[&str], dir: &Path, needles: &[&str]) {
    check_bad_input(&semcell(args, dir), needles, &format!("{args:?}: "));
}

#[track_caller]
fn check_bad_input(o: &Output, needles: &[&str], case: &str) {
    let err = stderr(o);
    let code = o.status.code();
    assert_eq!(code, Some(2), "{case}exit code 2 expected; stderr: {err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{case}one line expected: {err:?}");
    assert!(lines[0].starts_with("error: "), "{case}{err}");
    for n in needles {
        assert!(lines[0].contains(n), "{case}{n:?} not in {err}");
    }
}

/// A JSON file, parsed.
pub fn read_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path:?}: {e}"))
}

/// A path as a command-line argument.
pub fn s(p: &Path) -> &str {
    p.to_str().expect("test paths are UTF-8")
}
