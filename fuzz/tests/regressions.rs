//! Every input the fuzzer found breaking the contract passes its target's oracle now: the
//! files under `fuzz/tests/fuzz_regressions/TARGET/`, and the large ones built here.

use readylog_fuzz::watchdog::{Outcome, Watchdog};
use readylog_fuzz::{Corpus, Target};
use std::path::Path;
use std::time::Duration;

/// Runs `input` through `target` with a 30 s deadline; panics unless it passes.
fn passes(target: Target, input: String) {
    let corpus = Corpus::of_repository();
    let mut dog = Watchdog::new(Duration::from_secs(30), corpus.root.clone());
    let o = dog.run(target, input.into_bytes());
    assert!(matches!(o, Outcome::Pass(_)), "{o:?}");
}

/// Lang case 1120 of seed 1 (a hang): an unknown name of 100,000 characters one edit away
/// from a declared one; "did you mean" compared them in 38 s (release).
#[test]
fn a_long_unknown_name_near_a_long_declared_one() {
    let n = 100_000;
    let text = format!(
        "proc {}() {{ nil; }}\nproc main() {{ {}y; }}\n",
        "x".repeat(n),
        "x".repeat(n - 1)
    );
    passes(Target::Lang, text);
}

#[test]
fn every_saved_input_passes_its_oracle() {
    let corpus = Corpus::of_repository();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut dog = Watchdog::new(Duration::from_secs(30), corpus.root.clone());
    let mut seen = 0;
    let mut failed = Vec::new();
    for t in Target::ALL {
        let Ok(entries) = std::fs::read_dir(dir.join(t.name())) else {
            continue;
        };
        let mut files: Vec<_> = entries.flatten().map(|e| e.path()).collect();
        files.sort();
        for f in files {
            let input = std::fs::read(&f).unwrap();
            seen += 1;
            match dog.run(t, input) {
                Outcome::Pass(_) => {}
                o => failed.push(format!("{}: {o:?}", f.display())),
            }
        }
    }
    assert!(failed.is_empty(), "{failed:#?} of {seen}");
}

/// Open crashes, kept until they are fixed in the runtime (`runtime/src/dt/`, `code.rs`,
/// `eval.rs`: under active change in other branches), named `TARGET-sSEED-INDEX.rlg`:
///
/// - `run-s1-18109.rlg`: a reward of 9,999 `+` operators read by `solve (horizon: 3)` in a
///   loop: `readylog run FILE` runs past 30 s (its budgets clamped to 2,000 nodes by the
///   fuzzer, past 10 s).
///
/// Run with `cargo test -p readylog-fuzz --test regressions -- --ignored`.
#[test]
#[ignore = "open runtime crashes: see the doc comment and docs/fuzzing.md"]
fn open_crashes_pass_their_oracle() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions/open");
    let corpus = Corpus::of_repository();
    let mut dog = Watchdog::new(Duration::from_secs(30), corpus.root.clone());
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let target = Target::from_name(name.split('-').next().unwrap()).unwrap();
        let o = dog.run(target, std::fs::read(e.path()).unwrap());
        assert!(matches!(o, Outcome::Pass(_)), "{name}: {o:?}");
    }
}
