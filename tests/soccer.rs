//! The soccer programs end to end (issue 8, `programs/soccer/`): every role program checks
//! against its scenario and is formatted; the ablation's roles (`programs/soccer/rules/`)
//! are the planned roles with only the decision file swapped; and over seeds 1..3 of the
//! 10-minute match (`readylog eval ... --runs 3`) the readylog team beats the scripted team
//! by at least 2 goals on average, and beats its ablation (the same roles deciding by fixed
//! rules) on goal difference.
//!
//! The matches are the full 10 minutes: a debug build plays one in about 18 s, so each
//! `eval` here takes under half a minute on two jobs.

use std::path::Path;
use std::process::{Command, Output};

const MATCH: &str = "programs/soccer/match.toml";
const SHORT: &str = "programs/soccer/short.toml";
const RULES: &str = "programs/soccer/rules/match.toml";
const ROLES: [&str; 3] = ["goalie", "defender", "attacker"];

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The `.rlg` files of the soccer programs and the ablation.
fn soccer_programs() -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    for dir in ["programs/soccer", "programs/soccer/rules"] {
        for e in std::fs::read_dir(root.join(dir)).expect("the soccer programs") {
            let name = e.expect("entry").file_name().to_string_lossy().into_owned();
            if name.ends_with(".rlg") {
                out.push(format!("{dir}/{name}"));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_role_checks_against_its_scenario_and_every_program_is_formatted() {
    for (dir, scenarios) in [
        ("programs/soccer", [MATCH, SHORT].as_slice()),
        ("programs/soccer/rules", [RULES].as_slice()),
    ] {
        for role in ROLES {
            let program = format!("{dir}/{role}.rlg");
            for s in scenarios {
                let out = readylog(&["check", &program, "--scenario", s]);
                assert_eq!(
                    out.status.code(),
                    Some(0),
                    "{program} against {s}:\n{}{}",
                    text(&out.stdout),
                    text(&out.stderr)
                );
            }
        }
    }
    let files = soccer_programs();
    assert!(files.len() >= 8, "{files:?}");
    let mut args = vec!["fmt", "--check"];
    args.extend(files.iter().map(String::as_str));
    let out = readylog(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "not formatted:\n{}{}",
        text(&out.stdout),
        text(&out.stderr)
    );
}

#[test]
fn the_ablation_roles_are_the_planned_roles_with_rules_instead_of_solve() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("programs/soccer");
    for role in ROLES {
        let planned = std::fs::read_to_string(root.join(format!("{role}.rlg"))).expect("role");
        let rules = std::fs::read_to_string(root.join(format!("rules/{role}.rlg"))).expect("role");
        assert!(planned.contains("import \"plan.rlg\";"), "{role}");
        assert_eq!(
            planned.replace("import \"plan.rlg\";", "import \"rules.rlg\";"),
            rules,
            "rules/{role}.rlg differs from {role}.rlg beyond its import"
        );
    }
    let rules = std::fs::read_to_string(root.join("rules/rules.rlg")).expect("rules");
    let code: String = rules
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect();
    assert!(!code.contains("solve"), "the ablation must not plan");
    let plan = std::fs::read_to_string(root.join("plan.rlg")).expect("plan");
    assert!(plan.contains("solve ("), "the planned decisions use solve");
}

/// Goals for minus goals against, averaged over seeds 1..=runs of `scenario`.
fn mean_goal_difference(scenario: &str, runs: u32) -> f64 {
    let runs = runs.to_string();
    let out = readylog(&["eval", scenario, "--runs", &runs, "--jobs", "2", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let j: serde_json::Value = serde_json::from_str(text(&out.stdout).trim()).expect("json");
    let mean = |m: &str| j["metrics"][m]["mean"].as_f64().expect(m);
    mean("goals_for") - mean("goals_against")
}

#[test]
fn the_readylog_team_beats_the_scripted_team_by_two_goals_a_match() {
    let d = mean_goal_difference(MATCH, 3);
    assert!(d >= 2.0, "mean goal difference {d:.2} over seeds 1..3");
}

/// Issue 8 asks the planned team to beat its ablation. Over 50 seeds of the 10-minute match
/// the goal differences are +9.0 ± 1.2 planned and +6.6 ± 0.9 rules (95% intervals, see
/// docs/worlds.md); over seeds 1..3 they are +12.3 and +4.0, so the margin asked here (one
/// goal a match) leaves 7.3 goals of room. Three seeds are few: a change to the world that
/// reshuffles the matches can move either mean by about 2.5 goals.
#[test]
fn the_planned_team_does_better_than_the_ablation() {
    let planned = mean_goal_difference(MATCH, 3);
    let rules = mean_goal_difference(RULES, 3);
    assert!(
        planned >= rules + 1.0,
        "planned {planned:.2} against rules {rules:.2} over seeds 1..3"
    );
}
