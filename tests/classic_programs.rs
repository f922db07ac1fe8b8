//! Every `.rlg` program under `programs/` checks clean.

use std::fs;
use std::path::{Path, PathBuf};

use readylog_lang::check::check_source;

/// Every `.rlg` file under `dir`, recursively, sorted.
fn programs(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in fs::read_dir(&d).unwrap().flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rlg") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_program_checks_clean() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("programs");
    let files = programs(&root);
    assert!(
        files.len() >= 5,
        "expected the classic programs under {}, found {}",
        root.display(),
        files.len()
    );
    let mut failures = Vec::new();
    for path in &files {
        let text = fs::read_to_string(path).unwrap();
        let (program, diags) = check_source(&path.display().to_string(), text);
        if !diags.is_empty() {
            let rendered: Vec<String> = diags
                .iter()
                .map(|d| d.render(&program.sources, false))
                .collect();
            failures.push(rendered.join("\n"));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} programs do not check clean:\n\n{}",
        failures.len(),
        files.len(),
        failures.join("\n\n")
    );
}
