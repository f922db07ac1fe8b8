//! Golden traces: `readylog run --trace` on the classic programs must reproduce the JSON
//! lines in `tests/golden/traces/`, bit for bit, run after run.
//! Regenerate with `UPDATE_GOLDEN=1 cargo test --test golden_traces`. Every trace ends with
//! its `exit` line (docs/trace.md).

use std::path::{Path, PathBuf};
use std::process::Command;

/// Each case: golden name, program, extra arguments.
const CASES: &[(&str, &str, &[&str])] = &[
    (
        "blocks_world_search",
        "programs/classic/blocks_world.rlg",
        &[],
    ),
    (
        "elevator_interrupts",
        "programs/classic/elevator.rlg",
        &[
            "--exog",
            "2.0 heat",
            "--exog",
            "2.5 heat",
            "--exog",
            "3.0 heat",
            "--exog",
            "4.5 smoke_alarm",
            "--exog",
            "6.0 call(5)",
        ],
    ),
    (
        "elevator_replan",
        "programs/classic/elevator.rlg",
        &["--proc", "plan_tour", "--exog", "3.0 call(9)"],
    ),
    ("sensing", "programs/classic/sensing.rlg", &[]),
    (
        "delivery_policy_broken",
        "tests/fixtures/delivery_exog.rlg",
        &["--exog", "1.5 parcel_moved(1, 2)"],
    ),
    ("conc_seed_7", "programs/classic/conc.rlg", &["--seed", "7"]),
    (
        "conc_counters",
        "programs/classic/conc.rlg",
        &["--proc", "counters"],
    ),
    (
        "delivery_scenario",
        "tests/fixtures/delivery_golden.toml",
        &[],
    ),
    ("soccer_scenario", "tests/fixtures/soccer_golden.toml", &[]),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn trace_of(name: &str, program: &str, extra: &[&str], run: usize) -> String {
    let out = std::env::temp_dir().join(format!(
        "readylog-golden-{}-{name}-{run}.jsonl",
        std::process::id()
    ));
    let status = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(root())
        .arg("run")
        .arg(program)
        .args(extra)
        .arg("--quiet")
        .arg("--trace")
        .arg(&out)
        .status()
        .expect("runs");
    assert!(status.success(), "{name}: readylog run failed");
    let text = std::fs::read_to_string(&out).expect("trace written");
    let _ = std::fs::remove_file(&out);
    text
}

#[test]
fn traces_match_their_golden_files_and_repeat_exactly() {
    let update = std::env::var_os("UPDATE_GOLDEN").is_some();
    let mut failures = Vec::new();
    for (name, program, extra) in CASES {
        let first = trace_of(name, program, extra, 1);
        let second = trace_of(name, program, extra, 2);
        assert_eq!(first, second, "{name}: two runs with one seed differ");
        let golden: &Path = &root()
            .join("tests/golden/traces")
            .join(format!("{name}.jsonl"));
        if update {
            std::fs::write(golden, &first).expect("writable");
            continue;
        }
        let expected = std::fs::read_to_string(golden).unwrap_or_default();
        if expected != first {
            failures.push(format!("{name}:\n--- expected\n{expected}--- got\n{first}"));
        }
    }
    assert!(
        failures.is_empty(),
        "golden trace mismatches (UPDATE_GOLDEN=1 regenerates):\n{}",
        failures.join("\n")
    );
}

#[test]
fn every_trace_line_is_versioned_json_with_a_kind() {
    let text = trace_of(
        "schema",
        "programs/classic/elevator.rlg",
        &["--exog", "1.5 heat"],
        0,
    );
    for line in text.lines() {
        let v: serde_json::Value = serde_json::from_str(line).expect("JSON");
        assert_eq!(v["v"], 1, "{line}");
        assert!(v["kind"].is_string(), "{line}");
    }
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines.first().is_some_and(|l| l.contains("\"start\"")));
    assert!(lines[lines.len() - 2].contains("\"end\""), "{text}");
    assert!(
        lines[lines.len() - 1].contains(r#""ended":"final","kind":"exit""#),
        "{text}"
    );
}

#[test]
fn the_replanning_golden_shows_the_replan() {
    let text = std::fs::read_to_string(root().join("tests/golden/traces/elevator_replan.jsonl"))
        .expect("golden");
    assert!(text.contains("\"replan\""), "{text}");
    assert!(
        text.contains("turn_off(9)"),
        "the new call is served after replanning: {text}"
    );
}

#[test]
fn the_solve_golden_shows_the_policy_broken_and_replanned() {
    let text =
        std::fs::read_to_string(root().join("tests/golden/traces/delivery_policy_broken.jsonl"))
            .expect("golden");
    assert!(text.matches("\"solve\"").count() >= 2, "{text}");
    assert!(text.contains("\"replan\""), "{text}");
    assert!(text.contains("parcel_moved(1, 2)"), "{text}");
}

#[test]
fn the_interrupt_golden_shows_fan_alarm_and_halting() {
    let text =
        std::fs::read_to_string(root().join("tests/golden/traces/elevator_interrupts.jsonl"))
            .expect("golden");
    for needle in ["fan_on", "ring", "\"halted\"", "turn_off(5)"] {
        assert!(text.contains(needle), "missing {needle}: {text}");
    }
}
