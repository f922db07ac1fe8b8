//! End-to-end tests of `readylog run`: traces, limits, and every kind of bad input.

use std::path::PathBuf;
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-cli-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

fn s(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

const COUNTER: &str = "fluent n: int = 0\nexogenous action bump(k: Small) { effect { n := n + k; } }\ndomain Small = 1..3\naction inc { requires n < 3; effect { n := n + 1; } }\nproc main() { while n < 3 { inc; } report \"n is\", n; }\nproc forever() { loop { test true; } }\n";

#[test]
fn runs_main_prints_the_trace_and_a_summary() {
    let p = temp("counter.rlg", COUNTER);
    let out = readylog(&["run", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    let text = s(&out.stdout);
    assert!(text.contains("start main (seed 1)"), "{text}");
    assert_eq!(text.matches("  inc").count(), 3, "{text}");
    assert!(text.contains("report: n is 3"), "{text}");
    assert!(text.contains("summary: final after 3 actions"), "{text}");
}

#[test]
fn quiet_prints_only_the_summary() {
    let p = temp("quiet.rlg", COUNTER);
    let out = readylog(&["run", "--quiet", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(s(&out.stdout).lines().count(), 1, "{}", s(&out.stdout));
}

#[test]
fn a_stuck_program_exits_one_naming_the_action_place_and_backtrace() {
    let p = temp(
        "stuck.rlg",
        "fluent n: int = 0\naction inc { requires n < 1; effect { n := n + 1; } }\nproc two() { inc; inc; }\nproc main() { two(); nil; }\n",
    );
    let out = readylog(&["run", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = s(&out.stderr);
    assert!(err.contains("no legal execution"), "{err}");
    assert!(err.contains("the `requires` of `inc` is false"), "{err}");
    assert!(err.contains("stuck.rlg:3:19"), "{err}");
    assert!(err.contains("in procedure two, called from main"), "{err}");
}

#[test]
fn the_step_budget_is_a_clear_error() {
    let p = temp("loop.rlg", COUNTER);
    let out = readylog(&[
        "run",
        "--proc",
        "forever",
        "--max-steps",
        "100",
        p.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = s(&out.stderr);
    assert!(
        err.contains("budget of 100 steps") && err.contains("--max-steps"),
        "{err}"
    );
}

#[test]
fn exogenous_events_from_the_command_line_and_a_file() {
    let p = temp(
        "wait.rlg",
        "fluent n: int = 0\nexogenous action bump(k: Small) { effect { n := n + k; } }\ndomain Small = 1..3\nproc main() { wait_for n >= 3; report \"at\", now; }\n",
    );
    let out = readylog(&[
        "run",
        p.to_str().unwrap(),
        "--exog",
        "2.5 bump(1)",
        "--exog",
        "4.0 bump(2)",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    let text = s(&out.stdout);
    assert!(
        text.contains("exogenous bump(2)") && text.contains("report: at 4.0"),
        "{text}"
    );
    let events = temp("events.txt", "# two bumps\n1.0 bump(3)\n");
    let out = readylog(&[
        "run",
        p.to_str().unwrap(),
        "--exog-file",
        events.to_str().unwrap(),
    ]);
    assert!(
        s(&out.stdout).contains("report: at 1.0"),
        "{}",
        s(&out.stdout)
    );
}

#[test]
fn bad_exogenous_events_exit_two_with_the_reason() {
    let p = temp("bad_exog.rlg", COUNTER);
    let f = p.to_str().unwrap();
    for (spec, needle) in [
        ("soon bump(1)", "is not a time"),
        ("1.0 nosuch", "is not an action of this program"),
        ("1.0 inc", "is not an exogenous action"),
        ("1.0 bump(1, 2)", "takes 1 arguments"),
        ("1.0 bump(7)", "not a member of domain `Small`"),
        ("1.0 bump(", "is not an action call"),
        ("-1 bump(1)", "non-negative"),
    ] {
        let out = readylog(&["run", f, &format!("--exog={spec}")]);
        assert_eq!(out.status.code(), Some(2), "{spec}");
        assert!(
            s(&out.stderr).contains(needle),
            "{spec}: {}",
            s(&out.stderr)
        );
    }
    let events = temp("bad_events.txt", "1.0 bump(1)\n2.0 bump(9)\n");
    let out = readylog(&["run", f, "--exog-file", events.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        s(&out.stderr).contains("bad_events.txt:2:"),
        "{}",
        s(&out.stderr)
    );
}

#[test]
fn bad_programs_and_arguments_exit_two() {
    let p = temp("ok.rlg", COUNTER);
    let out = readylog(&["run", p.to_str().unwrap(), "--proc", "nosuch"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(s(&out.stderr).contains("no procedure `nosuch`"));
    let bad = temp("syntax.rlg", "proc main() { nil }\n");
    let out = readylog(&["run", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(s(&out.stderr).contains("expected `;`"));
    assert_eq!(readylog(&["run", "/no/such.rlg"]).status.code(), Some(2));
    assert_eq!(
        readylog(&["run", p.to_str().unwrap(), "--until", "-3"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        readylog(&["run", p.to_str().unwrap(), "--seed", "x"])
            .status
            .code(),
        Some(2)
    );
    // A folder that cannot exist: the program file stands where it would be.
    let under_a_file = p.join("t.jsonl");
    let out = readylog(&[
        "run",
        p.to_str().unwrap(),
        "--trace",
        under_a_file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = s(&out.stderr);
    assert!(
        err.contains("--trace") && err.contains("cannot write"),
        "{err}"
    );
}

#[test]
fn the_time_limit_stops_a_waiting_program() {
    let p = temp(
        "until.rlg",
        "continuous fluent x: real = 0.0\naction go { effect { x := linear(0.0, 1.0); } }\nproc main() { go; wait_for x >= 100.0; report \"late\"; }\n",
    );
    let out = readylog(&["run", p.to_str().unwrap(), "--until", "10"]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    let text = s(&out.stdout);
    assert!(
        !text.contains("report: late") && text.contains("summary: time limit"),
        "{text}"
    );
    let out = readylog(&["run", p.to_str().unwrap(), "--until", "200"]);
    assert!(
        s(&out.stdout).contains("100.0  report: late"),
        "{}",
        s(&out.stdout)
    );
}

#[test]
fn wait_for_sees_comparisons_inside_a_parameterless_function() {
    let p = temp(
        "wait_fn.rlg",
        "continuous fluent x: real = 0.0\nfn arrived(): bool = x >= 7.0\naction go { effect { x := linear(0.0, 2.0); } }\nproc main() { go; wait_for arrived(); report \"at\", now; }\n",
    );
    let out = readylog(&["run", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    assert!(
        s(&out.stdout).contains("report: at 3.5"),
        "{}",
        s(&out.stdout)
    );
}

#[test]
fn a_fluent_with_int_parameters_assigned_none_reads_none() {
    let p = temp(
        "sparse_none.rlg",
        "domain D = 1..3\nfluent slot(k: int): D? = 2\naction clear(k: int) { effect { slot(k) := none; } }\nproc main() { report slot(5); clear(5); report slot(5), slot(6); }\n",
    );
    let out = readylog(&["run", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    let text = s(&out.stdout);
    assert!(
        text.contains("report: 2") && text.contains("report: none 2"),
        "{text}"
    );
}

#[test]
fn a_builtin_called_with_its_own_arity_beside_a_declaration_of_its_name() {
    // Both worlds offer a sensed fluent `pose`; the constructor `pose(x, y, th)` still works.
    let p = temp(
        "builtin_shadow.rlg",
        "sensed fluent pose: pose = pose(1, 2, 0.5)\n\
         fn ahead(d: real): pose = pose(pose.x + d, pose.y, pose.theta)\n\
         proc main() { report \"now \", pose, \" ahead \", ahead(2.0); }\n",
    );
    let out = readylog(&["run", p.to_str().unwrap()]);
    assert!(out.status.success(), "{}", s(&out.stderr));
    assert!(
        s(&out.stdout).contains("report: now pose(1.0, 2.0, 0.5) ahead pose(3.0, 2.0, 0.5)"),
        "{}",
        s(&out.stdout)
    );
}
