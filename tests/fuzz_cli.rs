//! The `readylog` binary on fuzzed inputs (readylog-fuzz's cases, raw bytes included, and
//! every saved regression input): it exits 0, 1 or 2, never 3 (a panic), never by a signal
//! (an abort, a stack overflow), never later than its deadline.

use readylog_fuzz::{Corpus, Target, case, cli};
use std::path::{Path, PathBuf};

fn bin() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_readylog"))
}

fn check_cases(target: Target, seed: u64, n: u64) {
    let corpus = Corpus::of_repository();
    let dir = tempfile::tempdir().unwrap();
    cli::sandbox(&corpus.root, dir.path()).unwrap();
    for i in 0..n {
        let input = case::input(&corpus, seed, target, i);
        let file = cli::file_for(target, &input, dir.path());
        if let Err(e) = cli::check(&bin(), target, &input, &file) {
            panic!(
                "case {i} of {}: {e}\n{}",
                target.name(),
                String::from_utf8_lossy(&input)
            );
        }
    }
}

#[test]
fn program_mutants_exit_0_1_or_2() {
    check_cases(Target::Lang, 21, 12);
}

#[test]
fn scenario_mutants_exit_0_1_or_2() {
    check_cases(Target::Scenario, 22, 4);
}

#[test]
fn saved_regressions_exit_0_1_or_2() {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/tests/fuzz_regressions");
    for t in [Target::Lang, Target::Run, Target::Solve] {
        let Ok(entries) = std::fs::read_dir(root.join(t.name())) else {
            continue;
        };
        for f in entries.flatten() {
            let input = std::fs::read(f.path()).unwrap();
            let r = cli::check(&bin(), t, &input, &dir.path().join("r.rlg"));
            assert!(r.is_ok(), "{}: {r:?}", f.path().display());
        }
    }
}
