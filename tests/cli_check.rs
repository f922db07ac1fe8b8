//! End-to-end tests of `readylog check`: exit codes, rendering, JSON, bad files.

use std::path::PathBuf;
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("runs")
}

fn temp_file(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-cli-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, bytes).expect("write");
    path
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn clean_program_exits_zero_and_says_ok() {
    let p = temp_file(
        "clean.rlg",
        b"fluent x: int = 0\naction inc { effect { x := x + 1; } }\nproc main() { inc; }\n",
    );
    let out = readylog(&["check", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains(": ok"));
}

#[test]
fn errors_exit_two_with_location_caret_and_hint() {
    let p = temp_file(
        "bad.rlg",
        b"fluent holding: bool = false\nproc main() {\n  test holdng;\n}\n",
    );
    let out = readylog(&["check", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("error[E0100]: unknown name `holdng`"), "{err}");
    assert!(err.contains("bad.rlg:3:8"), "{err}");
    assert!(err.contains("^^^^^^"), "{err}");
    assert!(err.contains("did you mean `holding`?"), "{err}");
    assert!(
        !err.contains('\u{1b}'),
        "no colour when NO_COLOR is set or not a terminal: {err}"
    );
}

#[test]
fn json_prints_one_object_per_diagnostic() {
    let p = temp_file("two.rlg", b"fluent a: int = true\nfluent b: bool = 1\n");
    let out = readylog(&["check", "--json", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let lines: Vec<serde_json::Value> = text(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON line"))
        .collect();
    assert_eq!(lines.len(), 2);
    for key in [
        "file", "line", "column", "span", "code", "severity", "message", "hint",
    ] {
        assert!(lines[0].get(key).is_some(), "missing {key}: {}", lines[0]);
    }
    assert_eq!(lines[0]["line"], 1);
    assert_eq!(lines[1]["line"], 2);
    assert_eq!(lines[0]["code"], "E0103");
    assert_eq!(lines[0]["severity"], "error");
}

#[test]
fn missing_file_is_an_error_naming_the_path() {
    let out = readylog(&["check", "/no/such/dir/prog.rlg"]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("/no/such/dir/prog.rlg") && err.contains("E0003"),
        "{err}"
    );
}

#[test]
fn non_utf8_file_is_an_error_not_a_panic() {
    let p = temp_file("latin1.rlg", b"fluent x: int = 0 // caf\xe9\n");
    let out = readylog(&["check", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("not UTF-8") && !err.contains("internal error"),
        "{err}"
    );
}

#[test]
fn one_bad_file_among_good_ones_still_fails() {
    let good = temp_file("good.rlg", b"proc main() { nil; }\n");
    let bad = temp_file("syntax.rlg", b"proc main() { nil }\n");
    let out = readylog(&["check", good.to_str().unwrap(), bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stdout).contains("good.rlg: ok"));
    assert!(text(&out.stderr).contains("expected `;` after `nil`"));
}

#[test]
fn bad_arguments_exit_two_and_help_exits_zero() {
    assert_eq!(readylog(&["check"]).status.code(), Some(2));
    assert_eq!(
        readylog(&["check", "--frobnicate", "x.rlg"]).status.code(),
        Some(2)
    );
    assert_eq!(readylog(&["no-such-command"]).status.code(), Some(2));
    let help = readylog(&["check", "--help"]);
    assert_eq!(help.status.code(), Some(0));
    assert!(text(&help.stdout).contains("--json"));
    let top = readylog(&["--help"]);
    assert!(text(&top.stdout).contains("check"));
}
