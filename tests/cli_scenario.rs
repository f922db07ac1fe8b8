//! End-to-end tests of `readylog run SCENARIO.toml`, `readylog eval` and
//! `readylog check --scenario`: the default delivery scenario, outputs, and bad input.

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

fn temp_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-cli-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn s(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A named edit of the default scenario and the message it must cause.
type Edit = (&'static str, fn(String) -> String, &'static str);

const DELIVERY: &str = "programs/delivery/delivery.toml";

/// A scenario beside the shipped program and map, with `extra` appended or replacing lines.
fn scenario_variant(name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let text = std::fs::read_to_string(DELIVERY).expect("the default scenario");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("programs/delivery");
    let p = dir.join(format!(".test-{}-{name}.toml", std::process::id()));
    std::fs::write(&p, edit(text)).expect("write");
    p
}

#[test]
fn the_default_delivery_run_serves_every_request_without_collisions() {
    let dir = temp_dir();
    let trace = dir.join("d.jsonl");
    let replay = dir.join("d.html");
    let svg = dir.join("d.svg");
    let out = readylog(&[
        "run",
        DELIVERY,
        "--quiet",
        "--trace",
        trace.to_str().unwrap(),
        "--replay",
        replay.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    let text = s(&out.stdout);
    assert!(
        text.contains("summary: office scenario `delivery`, seed 1"),
        "{text}"
    );
    let metric = |name: &str| -> f64 {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("no metric {name} in {text}"));
        line.split_whitespace().last().unwrap().parse().unwrap()
    };
    assert_eq!(metric("served_ratio"), 1.0, "{text}");
    assert_eq!(metric("collisions"), 0.0, "{text}");
    let lines = std::fs::read_to_string(&trace).expect("trace written");
    let first: serde_json::Value = serde_json::from_str(lines.lines().next().unwrap()).unwrap();
    assert_eq!(first["kind"], "scenario");
    assert!(lines.contains("\"kind\":\"frame\""));
    assert!(lines.contains("\"robot\":\"courier2\""));
    let ends: Vec<&str> = lines.lines().rev().take(2).collect();
    assert!(ends[1].contains("\"kind\":\"metrics\""), "{}", ends[1]);
    assert!(
        ends[0].contains(r#""ended":"final","kind":"exit""#),
        "{}",
        ends[0]
    );
    let html = std::fs::read_to_string(&replay).expect("replay written");
    assert!(html.starts_with("<!DOCTYPE html>") || html.starts_with("<!doctype html>"));
    let svg = std::fs::read_to_string(&svg).expect("svg written");
    assert!(svg.contains("<svg"));
}

#[test]
fn the_same_seed_gives_the_same_trace() {
    let dir = temp_dir();
    let (a, b) = (dir.join("a.jsonl"), dir.join("b.jsonl"));
    for p in [&a, &b] {
        let out = readylog(&[
            "run",
            DELIVERY,
            "--quiet",
            "--seed",
            "3",
            "--until",
            "60",
            "--trace",
            p.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn check_against_the_scenario_passes_for_the_courier() {
    let out = readylog(&[
        "check",
        "programs/delivery/courier.rlg",
        "--scenario",
        DELIVERY,
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
}

#[test]
fn a_program_that_does_not_fit_the_world_is_bad_input() {
    let dir = temp_dir();
    let p = dir.join("wrong.rlg");
    std::fs::write(
        &p,
        "extern domain Room = { mailroom, moon }\nextern action fly(to: Room) { }\nextern sensed fluent here: int = 0\nproc main() { fly(moon); }\n",
    )
    .unwrap();
    let out = readylog(&["check", p.to_str().unwrap(), "--scenario", DELIVERY]);
    assert_eq!(out.status.code(), Some(2));
    let err = s(&out.stderr);
    assert!(err.contains("E0123"), "{err}");
    assert!(err.contains("no member `moon`"), "{err}");
    assert!(err.contains("no skill `fly`"), "{err}");
    assert!(err.contains("is a `Room`, not a `int`"), "{err}");
    assert!(err.contains("wrong.rlg:1:"), "{err}");
}

#[test]
fn bad_scenarios_are_errors_with_file_and_line() {
    let cases: [Edit; 4] = [
        (
            "unknown",
            |t| t.replace("seed = 1", "seed = 1\ncolour = 2"),
            "unknown field `colour`",
        ),
        (
            "duration",
            |t| t.replace("duration = 400.0", "duration = -5.0"),
            "`duration` must be in [0.01, 1000000], not -5",
        ),
        (
            "program",
            |t| t.replacen("program = \"courier.rlg\"", "program = \"nobody.rlg\"", 1),
            "no program file",
        ),
        (
            "map",
            |t| t.replace("map = \"office.map\"", "map = \"missing.map\""),
            "missing.map",
        ),
    ];
    for (name, edit, want) in cases {
        let p = scenario_variant(name, edit);
        let out = readylog(&["run", p.to_str().unwrap(), "--quiet"]);
        let _ = std::fs::remove_file(&p);
        assert_eq!(out.status.code(), Some(2), "{name}: {}", s(&out.stderr));
        let err = s(&out.stderr);
        assert!(err.contains(want), "{name}: {err}");
        assert!(err.contains(".toml"), "{name}: the file is named: {err}");
    }
}

#[test]
fn bad_arguments_are_bad_input() {
    let out = readylog(&["run", DELIVERY, "--until", "-1"]);
    assert_eq!(out.status.code(), Some(2));
    let out = readylog(&["run", "nowhere.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(s(&out.stderr).contains("nowhere.toml"));
    let out = readylog(&["eval", DELIVERY, "--runs", "0"]);
    assert_eq!(out.status.code(), Some(2));
    let out = readylog(&["run", "programs/classic/elevator.rlg", "--replay", "x.html"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn eval_gives_the_same_table_with_one_and_two_jobs() {
    let run = |jobs: &str| {
        let out = readylog(&[
            "eval", DELIVERY, "--runs", "2", "--jobs", jobs, "--until", "60", "--json",
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
        s(&out.stdout)
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    let j: serde_json::Value = serde_json::from_str(one.trim()).unwrap();
    assert_eq!(j["runs"], 2);
    for key in ["served_ratio", "collisions"] {
        let m = &j["metrics"][key];
        assert!(
            m["mean"].is_number() && m["std"].is_number() && m["ci95"].is_number(),
            "{key}: {j}"
        );
    }
}

#[test]
fn three_couriers_serve_each_of_twenty_requests_exactly_once() {
    let trace = temp_dir().join("team.jsonl");
    let out = readylog(&[
        "run",
        "programs/delivery/team.toml",
        "--quiet",
        "--trace",
        trace.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    let lines = std::fs::read_to_string(&trace).unwrap();
    let mut drops = std::collections::BTreeMap::<i64, Vec<String>>::new();
    for l in lines.lines() {
        let j: serde_json::Value = serde_json::from_str(l).unwrap();
        if j["kind"] != "action" {
            continue;
        }
        let action = j["action"].as_str().unwrap_or("");
        if let Some(r) = action
            .strip_prefix("drop(")
            .and_then(|a| a.strip_suffix(')'))
        {
            drops
                .entry(r.parse().unwrap())
                .or_default()
                .push(j["robot"].as_str().unwrap().into());
        }
    }
    let served: Vec<i64> = drops.keys().copied().collect();
    assert_eq!(
        served,
        (1..=20).collect::<Vec<_>>(),
        "{drops:?}\n{}",
        s(&out.stdout)
    );
    for (r, who) in &drops {
        assert_eq!(who.len(), 1, "request {r} served by {who:?}");
    }
    let couriers: std::collections::BTreeSet<&String> = drops.values().flatten().collect();
    assert_eq!(couriers.len(), 3, "every courier served some: {drops:?}");
}

#[test]
fn over_ten_seeds_nearly_every_request_is_served_without_collisions() {
    // The full figure is `readylog eval programs/delivery/delivery.toml --runs 100`.
    let out = readylog(&["eval", DELIVERY, "--runs", "10", "--jobs", "2", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", s(&out.stderr));
    let j: serde_json::Value = serde_json::from_str(s(&out.stdout).trim()).unwrap();
    let served = j["metrics"]["served_ratio"]["mean"].as_f64().unwrap();
    assert!(served >= 0.95, "served {served}: {j}");
    assert_eq!(
        j["metrics"]["collisions"]["mean"].as_f64(),
        Some(0.0),
        "{j}"
    );
}

#[test]
fn a_robot_whose_program_fails_names_the_robot_and_exits_1() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("programs/delivery");
    let prog = dir.join(format!(".test-{}-failing.rlg", std::process::id()));
    std::fs::write(
        &prog,
        "extern domain Room = { mailroom, lab }\nfluent n: int? = none\nextern action goto(to: Room) { outcome arrived prob 1 { } }\nproc fetch() { goto(lab); report n! + 1; }\nproc main() { fetch(); }\n",
    )
    .unwrap();
    let name = prog.file_name().unwrap().to_str().unwrap().to_string();
    let p = scenario_variant("failing", |t| {
        t.replace(
            "program = \"courier.rlg\"",
            &format!("program = \"{name}\""),
        )
    });
    let out = readylog(&["run", p.to_str().unwrap(), "--quiet"]);
    let _ = std::fs::remove_file(&p);
    let _ = std::fs::remove_file(&prog);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}{}",
        s(&out.stdout),
        s(&out.stderr)
    );
    let err = s(&out.stderr);
    assert!(err.contains("robot `courier1`"), "{err}");
    assert!(err.contains("in procedure fetch"), "{err}");
    assert!(err.contains("`!` found `none`"), "{err}");
}

/// A scenario in its own folder: robot `r1` running `program` on the shipped floor, with
/// `top` (top-level keys) added; the path of the scenario.
fn scratch_scenario(name: &str, top: &str, program: &str) -> PathBuf {
    let dir = temp_dir().join(name);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("p.rlg"), program).unwrap();
    let floor = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("programs/delivery");
    let text = format!(
        "world = \"office\"\nduration = 10.0\n{top}\n\n[[robots]]\nname = \"r1\"\n\
         start = [5.0, 9.0, 0.0]\nprogram = \"p.rlg\"\n\n[office]\nmap = {:?}\nlayout = {:?}\n",
        floor.join("office.map").display().to_string(),
        floor.join("office_rooms.toml").display().to_string(),
    );
    let p = dir.join("s.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// Three hundred program-local actions, then a report: several hundred transitions.
const COUNT: &str = "fluent n: int = 0\naction inc() { requires n < 300; effect { n := n + 1; } }\n\
                     proc main() { while n < 300 { inc(); } report \"done\"; }\n";

#[test]
fn max_steps_from_the_scenario_holds_unless_the_command_line_overrides_it() {
    let p = scratch_scenario("steps", "max_steps = 100", COUNT);
    let p = p.to_str().unwrap();
    for args in [vec!["run", p, "--quiet"], vec!["eval", p, "--runs", "1"]] {
        let out = readylog(&args);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {}", s(&out.stdout));
        let err = s(&out.stderr);
        assert!(err.contains("budget of 100 steps"), "{args:?}: {err}");
    }
    let more = ["--max-steps", "100000"];
    for mut args in [vec!["run", p, "--quiet"], vec!["eval", p, "--runs", "1"]] {
        args.extend(more);
        let out = readylog(&args);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", s(&out.stderr));
    }
    let out = readylog(&["run", p, "--quiet", "--max-steps", "150"]);
    assert!(
        s(&out.stderr).contains("budget of 150 steps"),
        "{}",
        s(&out.stderr)
    );
    for cmd in ["run", "eval"] {
        let out = readylog(&[cmd, p, "--max-steps", "0"]);
        assert_eq!(out.status.code(), Some(2), "{cmd}: {}", s(&out.stderr));
    }
}

#[test]
fn a_run_longer_than_the_step_limit_is_bad_input() {
    // --until 1e300 once started a run of 10^302 steps.
    for args in [
        vec!["run", DELIVERY, "--until", "1e300"],
        vec!["eval", DELIVERY, "--runs", "1", "--until", "1e300"],
    ] {
        let out = readylog(&args);
        let err = s(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("`--until` must be in [0.01, 1000000], not 1e300"),
            "{err}"
        );
    }
    let p = scratch_scenario("many_steps", "\n[params]\ndt = 0.0001", COUNT);
    let text = std::fs::read_to_string(&p)
        .unwrap()
        .replace("duration = 10.0", "duration = 20000.0");
    std::fs::write(&p, text).unwrap();
    let out = readylog(&["run", p.to_str().unwrap()]);
    let err = s(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("`duration` = 20000 s is 2e8 steps of 0.0001 s, more than 1e8"),
        "{err}"
    );
}
