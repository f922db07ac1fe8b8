//! Output files of `readylog run` and `readylog eval`: checked before the run, created with
//! their folders, the trace written as the run goes and closed by its `exit` line, and
//! Ctrl-C / SIGTERM stopping a run cleanly (docs/trace.md).

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

const SHORT_SOCCER: &str = "tests/fixtures/soccer_golden.toml";
const LONG_SOCCER: &str = "programs/soccer/match.toml";

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-outputs-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn s(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn p(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

/// Every line of the trace at `path`, parsed (each must be JSON).
fn json_lines(path: &Path) -> Vec<serde_json::Value> {
    let text = std::fs::read_to_string(path).expect("the trace");
    text.lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("not JSON ({e}): {l}")))
        .collect()
}

fn last(path: &Path) -> serde_json::Value {
    json_lines(path).pop().expect("a line")
}

#[test]
fn a_path_that_cannot_be_written_is_refused_before_the_simulation() {
    let dir = temp_dir("refused");
    let file = dir.join("plain");
    std::fs::write(&file, "").unwrap();
    let trace = dir.join("t.jsonl");
    let bad = file.join("replay.html");
    let out = readylog(&[
        "run",
        SHORT_SOCCER,
        "--quiet",
        "--trace",
        p(&trace),
        "--replay",
        p(&bad),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", s(&out.stderr));
    let err = s(&out.stderr);
    assert!(err.contains("--replay"), "{err}");
    assert!(err.contains(p(&bad)), "{err}");
    assert!(err.contains("hint:"), "{err}");
    assert_eq!(s(&out.stdout), "", "nothing ran, so no summary");
    let ran = std::fs::read_to_string(&trace).unwrap_or_default();
    assert_eq!(ran, "", "the simulation did not run first");
    for flag in ["--trace", "--svg"] {
        let out = readylog(&["run", SHORT_SOCCER, "--quiet", flag, p(&bad)]);
        assert_eq!(out.status.code(), Some(2), "{flag}");
        assert!(s(&out.stderr).contains(flag), "{}", s(&out.stderr));
    }
    let out = readylog(&["eval", SHORT_SOCCER, "--runs", "1", "--csv", p(&bad)]);
    assert_eq!(out.status.code(), Some(2));
    assert!(s(&out.stderr).contains("--csv"), "{}", s(&out.stderr));
}

#[test]
fn output_options_create_missing_parent_folders() {
    let dir = temp_dir("folders");
    let (trace, replay, svg) = (
        dir.join("a/b/t.jsonl"),
        dir.join("c/r.html"),
        dir.join("d/e/s.svg"),
    );
    let out = readylog(&[
        "run",
        SHORT_SOCCER,
        "--quiet",
        "--trace",
        p(&trace),
        "--replay",
        p(&replay),
        "--svg",
        p(&svg),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    assert_eq!(last(&trace)["kind"], "exit");
    assert!(
        std::fs::read_to_string(&replay)
            .unwrap()
            .contains("id=\"recording\"")
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let csv = dir.join("f/g/runs.csv");
    let out = readylog(&["eval", SHORT_SOCCER, "--runs", "1", "--csv", p(&csv)]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    assert!(std::fs::read_to_string(&csv).unwrap().starts_with("seed,"));
}

#[test]
fn every_trace_ends_with_how_the_run_ended() {
    let dir = temp_dir("exit");
    let trace = dir.join("t.jsonl");
    let run = |file: &str, extra: &[&str]| {
        let mut args = vec!["run", file, "--quiet", "--trace", p(&trace)];
        args.extend_from_slice(extra);
        readylog(&args)
    };
    let out = run("programs/classic/blocks_world.rlg", &[]);
    assert_eq!(out.status.code(), Some(0));
    let end = last(&trace);
    assert_eq!(
        (&end["kind"], &end["ended"]),
        (&"exit".into(), &"final".into())
    );
    let stuck = dir.join("stuck.rlg");
    std::fs::write(
        &stuck,
        "fluent ok: bool = false\naction go { requires ok; }\nproc main() { go; }\n",
    )
    .unwrap();
    let out = run(p(&stuck), &[]);
    assert_eq!(out.status.code(), Some(1));
    let end = last(&trace);
    assert_eq!(end["ended"], "failed");
    assert!(
        end["error"].as_str().is_some_and(|e| !e.is_empty()),
        "{end}"
    );
    let waits = dir.join("waits.rlg");
    std::fs::write(
        &waits,
        "action tick { duration 1; }\nproc main() { while true { tick; } }\n",
    )
    .unwrap();
    let out = run(p(&waits), &["--until", "5"]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    assert_eq!(last(&trace)["ended"], "time limit");
    let out = run(SHORT_SOCCER, &[]);
    assert_eq!(out.status.code(), Some(0));
    let lines = json_lines(&trace);
    assert_eq!(lines[lines.len() - 2]["kind"], "metrics");
    assert_eq!(lines[lines.len() - 1]["ended"], "final");
}

/// Starts `readylog run` with a trace at `trace`, and waits until the trace has at least
/// `lines` lines (it is written as the run goes).
fn start_until_traced(args: &[&str], trace: &Path, lines: usize) -> Child {
    let mut child = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .args(["--quiet", "--trace", p(trace)])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    let patience = Instant::now();
    loop {
        let n = std::fs::read_to_string(trace).map_or(0, |t| t.lines().count());
        if n >= lines {
            return child;
        }
        if patience.elapsed() > Duration::from_secs(120)
            || child.try_wait().ok().flatten().is_some()
        {
            let _ = child.kill();
            panic!("the trace never had {lines} lines while the run went (it has {n})");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Sends `signal` (`INT`, `TERM`) and waits for the end (a run that does not stop is killed,
/// and the test fails).
fn signal_and_wait(child: Child, signal: &str) -> Output {
    let pid = child.id().to_string();
    let sent = Command::new("kill")
        .args([&format!("-{signal}"), &pid])
        .status();
    assert!(sent.is_ok_and(|s| s.success()), "kill -{signal} {pid}");
    let deadline = Instant::now() + Duration::from_secs(60);
    let mut child = child;
    while child.try_wait().ok().flatten().is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("the run did not stop after SIG{signal}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().expect("its output")
}

fn assert_interrupted(out: &Output, trace: &Path) -> Vec<serde_json::Value> {
    assert_eq!(out.status.code(), Some(1), "{}", s(&out.stderr));
    assert!(s(&out.stderr).contains("interrupted"), "{}", s(&out.stderr));
    let lines = json_lines(trace);
    let end = lines.last().expect("a line");
    assert_eq!(end["kind"], "exit", "{end}");
    assert_eq!(end["ended"], "interrupted", "{end}");
    assert!(end["t"].as_f64().is_some(), "{end}");
    lines
}

#[test]
fn sigint_stops_a_scenario_run_with_its_summary_and_a_closed_trace() {
    let dir = temp_dir("sigint");
    let trace = dir.join("t.jsonl");
    std::fs::write(&trace, "{\"an old\":\"trace\"}\n").unwrap();
    let args = ["run", LONG_SOCCER, "--until", "100000"];
    let child = start_until_traced(&args, &trace, 20);
    let out = signal_and_wait(child, "INT");
    let lines = assert_interrupted(&out, &trace);
    assert_eq!(lines[0]["kind"], "scenario", "the old trace was replaced");
    assert_eq!(lines[lines.len() - 2]["kind"], "metrics");
    let stdout = s(&out.stdout);
    assert!(stdout.contains("summary: soccer scenario"), "{stdout}");
    assert!(stdout.contains("(interrupted)"), "{stdout}");
    assert!(
        stdout.contains("running when the run was interrupted"),
        "{stdout}"
    );
}

#[test]
fn sigterm_stops_a_program_run_with_the_summary_so_far() {
    let dir = temp_dir("sigterm");
    let trace = dir.join("t.jsonl");
    let program = dir.join("forever.rlg");
    std::fs::write(
        &program,
        "fluent n: int = 0\naction tick { duration 1; effect { n := n + 1; } }\nproc main() { while true { tick; } }\n",
    )
    .unwrap();
    let args = [
        "run",
        p(&program),
        "--until",
        "1e15",
        "--max-steps",
        "100000000000",
    ];
    let child = start_until_traced(&args, &trace, 20);
    let out = signal_and_wait(child, "TERM");
    let lines = assert_interrupted(&out, &trace);
    let actions = lines.iter().filter(|l| l["kind"] == "action").count();
    let stdout = s(&out.stdout);
    assert!(
        stdout.contains(&format!("summary: interrupted after {actions} actions")),
        "{stdout}"
    );
}
