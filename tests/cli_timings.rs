//! `--timings`: wall-clock planning times appear in `readylog run` traces and in the
//! statistics of `readylog solve` only when asked for, so that traces and the default output
//! stay deterministic; `readylog solve --json` has every statistic of the plan.

use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The trace of the delivery fixture whose policy an exogenous event breaks (two plans).
fn trace(extra: &[&str], name: &str) -> String {
    let path = std::env::temp_dir().join(format!(
        "readylog-timings-{}-{name}.jsonl",
        std::process::id()
    ));
    let mut args = vec![
        "run",
        "tests/fixtures/delivery_exog.rlg",
        "--exog",
        "1.5 parcel_moved(1, 2)",
        "--quiet",
        "--trace",
        path.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    readylog(&args);
    let text = std::fs::read_to_string(&path).expect("trace");
    let _ = std::fs::remove_file(&path);
    text
}

fn solve_lines(trace: &str) -> Vec<serde_json::Value> {
    trace
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).expect("JSON"))
        .filter(|v| v["kind"] == "solve")
        .collect()
}

#[test]
fn run_traces_carry_planning_times_only_with_timings() {
    let plain = trace(&[], "plain");
    assert!(!plain.contains("time_ms"), "{plain}");
    assert_eq!(
        plain,
        trace(&[], "again"),
        "deterministic without --timings"
    );
    let timed = solve_lines(&trace(&["--timings"], "timed"));
    assert_eq!(timed.len(), 2, "{timed:?}");
    for v in &timed {
        assert!(v["time_ms"].as_f64().is_some_and(|t| t >= 0.0), "{v}");
        for key in ["nodes", "hits", "peak", "size", "value", "success"] {
            assert!(!v[key].is_null(), "{key} in {v}");
        }
    }
    // The rest of each line is what the plain trace says.
    for (mut t, p) in timed.into_iter().zip(solve_lines(&plain)) {
        t.as_object_mut().unwrap().remove("time_ms");
        assert_eq!(t, p);
    }
}

#[test]
fn run_prints_planning_times_only_with_timings() {
    let args = [
        "run",
        "tests/fixtures/delivery_exog.rlg",
        "--exog",
        "1.5 parcel_moved(1, 2)",
    ];
    let plain = String::from_utf8_lossy(&readylog(&args).stdout).into_owned();
    let solves: Vec<&str> = plain.lines().filter(|l| l.contains(" solve (")).collect();
    assert_eq!(solves.len(), 2, "{plain}");
    assert!(solves.iter().all(|l| !l.ends_with(" ms")), "{plain}");
    let mut timed_args = args.to_vec();
    timed_args.push("--timings");
    let timed = String::from_utf8_lossy(&readylog(&timed_args).stdout).into_owned();
    let solves: Vec<&str> = timed.lines().filter(|l| l.contains(" solve (")).collect();
    assert!(
        solves.len() == 2 && solves.iter().all(|l| l.ends_with(" ms")),
        "{timed}"
    );
}

#[test]
fn solve_prints_its_time_only_with_timings_and_json_has_every_statistic() {
    let args = [
        "solve",
        "programs/classic/grid_delivery.rlg",
        "--proc",
        "deliver",
        "--horizon",
        "4",
    ];
    let a = readylog(&args).stdout;
    assert_eq!(a, readylog(&args).stdout, "deterministic without --timings");
    let text = String::from_utf8_lossy(&a).into_owned();
    let stats = text.lines().last().unwrap_or("");
    assert!(
        stats.starts_with("stats:") && !stats.ends_with(" ms"),
        "{text}"
    );
    let mut timed = args.to_vec();
    timed.push("--timings");
    let text = String::from_utf8_lossy(&readylog(&timed).stdout).into_owned();
    assert!(
        text.lines().last().is_some_and(|l| l.ends_with(" ms")),
        "{text}"
    );
    let mut json = args.to_vec();
    json.push("--json");
    let v: serde_json::Value = serde_json::from_slice(&readylog(&json).stdout).expect("JSON");
    for key in [
        "value",
        "success_prob",
        "policy",
        "nodes",
        "cache_hits",
        "time_ms",
        "policy_size",
        "peak_table",
    ] {
        assert!(!v[key].is_null(), "{key} in {v}");
    }
    assert!((v["value"].as_f64().unwrap() + 5.0).abs() < 1e-9, "{v}");
}
