//! `readylog run --env`: an external environment process over the JSON-lines protocol,
//! driven by `tests/fixtures/fake_env.py`.

use std::process::{Command, Output};

fn run_with(mode: &str) -> Output {
    let root = env!("CARGO_MANIFEST_DIR");
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(root)
        .args(["run", "tests/fixtures/courier_ext.rlg", "--env"])
        .arg(format!("python3 tests/fixtures/fake_env.py {mode}"))
        .output()
        .expect("runs")
}

fn has_python() -> bool {
    Command::new("python3")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn outcomes_sensing_and_events_come_from_the_process() {
    if !has_python() {
        eprintln!("python3 not found: skipping the external environment test");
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
fn a_dying_lying_or_outdated_process_is_a_clear_error() {
    if !has_python() {
        return;
    }
    // A dying process is seen either when reading (it closed its output) or, if the
    // runner writes first, when writing (it stopped reading): which one depends on timing.
    for (mode, needles) in [
        ("die", &["closed its output", "stopped reading"][..]),
        ("garbage", &["malformed line"][..]),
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
fn a_missing_command_is_an_error() {
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "run",
            "tests/fixtures/courier_ext.rlg",
            "--env",
            "/no/such/simulator",
        ])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot start the environment"));
}
