//! A few seconds of every target with fixed seeds (fewer cases in debug builds): no case
//! breaks the contract, and each target's cases reach its deep part.
//!
//! The longer campaign is `readylog-fuzz` (docs/fuzzing.md).

use readylog_fuzz::campaign::{self, Stats};
use readylog_fuzz::watchdog::Watchdog;
use readylog_fuzz::{Corpus, Target};
use std::time::Duration;

/// Cases per target: (debug, release).
fn cases(target: Target) -> u64 {
    let (debug, release) = match target {
        Target::Lang => (40, 1500),
        Target::Run | Target::Solve => (150, 2000),
        Target::Scenario => (40, 400),
        Target::Protocol => (300, 3000),
    };
    if cfg!(debug_assertions) {
        debug
    } else {
        release
    }
}

fn short(target: Target, seed: u64) -> Stats {
    let corpus = Corpus::of_repository();
    let mut dog = Watchdog::new(Duration::from_secs(30), corpus.root.clone());
    let s = campaign::run_target(
        &corpus,
        &mut dog,
        (target, seed),
        (0, cases(target)),
        campaign::Hooks {
            before: &mut |_| {},
            failed: &mut |_| {},
        },
    );
    for f in &s.failures {
        eprintln!(
            "{} case {} ({:?}):\n{}",
            target.name(),
            f.index,
            f.outcome,
            String::from_utf8_lossy(&f.input)
        );
    }
    assert!(s.failures.is_empty(), "{}", s.line());
    assert!(
        s.deep > 0,
        "no case of {} went deep: {}",
        target.name(),
        s.line()
    );
    s
}

#[test]
fn lang_parse_check_fmt() {
    short(Target::Lang, 1);
}

#[test]
fn run_clean_mutants() {
    short(Target::Run, 2);
}

#[test]
fn solve_clean_mutants() {
    short(Target::Solve, 3);
}

#[test]
fn scenario_mutants() {
    short(Target::Scenario, 4);
}

#[test]
fn protocol_mutants() {
    short(Target::Protocol, 5);
}

#[test]
fn a_case_is_the_same_input_every_time() {
    let corpus = Corpus::of_repository();
    for t in Target::ALL {
        let a = readylog_fuzz::case::input(&corpus, 9, t, 12_345);
        assert_eq!(a, readylog_fuzz::case::input(&corpus, 9, t, 12_345));
        assert_ne!(a, readylog_fuzz::case::input(&corpus, 9, t, 12_346));
    }
}

#[test]
fn large_inputs_are_generated() {
    let corpus = Corpus::of_repository();
    let big = (0..400)
        .map(|i| readylog_fuzz::case::input(&corpus, 1, Target::Lang, i).len())
        .filter(|&n| n > 20_000)
        .count();
    assert!(big >= 20, "only {big} of 400 lang cases are over 20 KB");
}
