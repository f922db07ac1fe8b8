//! `readylog run --env`: an external environment process over the JSON-lines protocol.
//! The fake environment `tests/fixtures/fake_env.py` plays a whole version 1 run; the
//! conformance cases, one per rule of docs/protocol.md (at least), run
//! `tests/fixtures/protocol.rlg` against the scripted `tests/fixtures/script_env.py`.

mod cases;
mod harness;

use cases::*;
use harness::{ROOT, check_all, fails, has_python, hi};
use serde_json::json;
use std::collections::BTreeSet;
use std::process::{Command, Output};

fn run_with(mode: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(ROOT)
        .args(["run", "tests/fixtures/courier_ext.rlg", "--env"])
        .arg(format!("python3 tests/fixtures/fake_env.py {mode}"))
        .output()
        .expect("runs")
}

#[test]
fn outcomes_sensing_and_events_come_from_the_process() {
    if !has_python() {
        return;
    }
    let out = run_with("normal");
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    assert!(
        lines.contains(&"2.0  goto(lab) -> blocked (from 0.0)"),
        "{text}"
    );
    assert!(lines.contains(&"3.0  exogenous alarm"), "{text}");
    assert!(
        lines.contains(&"4.0  goto(lab) -> arrived (from 2.0)"),
        "{text}"
    );
    assert!(lines.contains(&"6.0  report: alarm was true"), "{text}");
}

#[test]
fn a_run_against_a_well_behaved_environment_traces_the_same_every_time() {
    if !has_python() {
        return;
    }
    let trace = |i: u32| {
        let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("env-{i}.jsonl"));
        let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
            .current_dir(ROOT)
            .args([
                "run",
                "tests/fixtures/courier_ext.rlg",
                "--quiet",
                "--trace",
            ])
            .arg(&path)
            .args(["--env", "python3 tests/fixtures/fake_env.py normal"])
            .output()
            .expect("runs");
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read(&path).expect("the trace")
    };
    let first = trace(1);
    assert!(first.len() > 200, "{}", String::from_utf8_lossy(&first));
    for i in 2..=3 {
        assert_eq!(trace(i), first, "run {i}");
    }
}

#[test]
fn a_dying_lying_or_outdated_process_is_a_clear_error() {
    if !has_python() {
        return;
    }
    // A dying process is seen either when reading (it closed its output) or, if the
    // runner writes first, when writing (it stopped reading): which one depends on timing.
    for (mode, needles) in [
        ("die", &["closed its output", "stopped reading"][..]),
        ("garbage", &["the line is not JSON", "this is not json"][..]),
        ("old", &["protocol version 0"][..]),
        ("backwards", &["time went backwards"][..]),
    ] {
        let out = run_with(mode);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{mode}: {err}");
        assert!(
            needles.iter().any(|n| err.contains(n)) && !err.contains("internal error"),
            "{mode}: {err}"
        );
    }
}

#[test]
fn transport_rules() {
    check_all(&transport_cases());
}

#[test]
fn handshake_rules() {
    check_all(&handshake_cases());
}

#[test]
fn engine_rules() {
    check_all(&engine_cases());
}

#[test]
fn answer_rules() {
    check_all(&answer_cases());
}

#[test]
fn value_rules() {
    check_all(&value_cases());
}

#[test]
fn version2_rules() {
    check_all(&version2_cases());
}

#[test]
fn exit_code_rules() {
    check_all(&exit_cases());
}

/// The rules docs/protocol.md lists: `- **T1**` and so on.
fn documented_rules() -> BTreeSet<String> {
    let doc = std::fs::read_to_string(format!("{ROOT}/docs/protocol.md")).expect("reads");
    doc.lines()
        .filter_map(|l| l.strip_prefix("- **"))
        .filter_map(|l| l.split_once("**").map(|(id, _)| id.to_string()))
        .collect()
}

#[test]
fn every_documented_rule_has_a_conformance_case() {
    let cases = [
        transport_cases(),
        handshake_cases(),
        engine_cases(),
        answer_cases(),
        value_cases(),
        version2_cases(),
        exit_cases(),
    ];
    let tested: BTreeSet<String> = cases.iter().flatten().map(|c| c.rule.to_string()).collect();
    let documented = documented_rules();
    assert!(documented.len() > 20, "{documented:?}");
    assert_eq!(documented, tested);
}

#[test]
fn the_error_shown_in_docs_protocol_md_is_what_the_engine_prints() {
    if !has_python() {
        return;
    }
    let doc = std::fs::read_to_string(format!("{ROOT}/docs/protocol.md")).expect("reads");
    let start = doc
        .find("```text\nreadylog: run failed")
        .expect("the example")
        + 8;
    let shown = &doc[start..start + doc[start..].find("```").expect("its end")];
    let line = r#"{"type":"sensed","t":1.0,"fluent":"here","value":42}"#;
    let case = fails("V1", "main", vec![hi(), json!([line])], &[]);
    let (code, _, stderr) = case.run("doc-example");
    assert_eq!(code, Some(1));
    let printed: String = stderr
        .lines()
        .filter(|l| !l.starts_with("env got: "))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(printed, shown);
}

#[test]
fn a_missing_command_is_bad_input() {
    for cmd in ["/no/such/simulator", "", "   "] {
        let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
            .current_dir(ROOT)
            .args(["run", "tests/fixtures/courier_ext.rlg", "--env", cmd])
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "`{cmd}`: {err}");
        assert!(
            err.contains("cannot start the environment") || err.contains("--env needs a command"),
            "`{cmd}`: {err}"
        );
    }
}

#[test]
fn an_env_does_not_go_with_a_scenario() {
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(ROOT)
        .args(["run", "programs/delivery/delivery.toml", "--env", "python3"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--env is for programs"));
}

#[test]
fn an_env_timeout_needs_an_env() {
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(ROOT)
        .args([
            "run",
            "tests/fixtures/courier_ext.rlg",
            "--env-timeout",
            "5",
        ])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--env <CMD>"));
}
