//! Golden diagnostics: each `tests/diagnostics/*.rlg` holds a program and, in a trailing
//! block comment, the diagnostics `readylog check` renders for it.
//! Regenerate with `UPDATE_GOLDEN=1 cargo test -p readylog-lang --test golden`.

use readylog_lang::check::check_source;
use std::path::{Path, PathBuf};

const MARKER: &str = "/* EXPECTED DIAGNOSTICS\n";

fn golden_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/diagnostics");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/diagnostics exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "rlg"))
        .collect();
    files.sort();
    files
}

/// Renders the diagnostics of `path`, with paths shown relative to the diagnostics folder.
fn render(path: &Path) -> String {
    let text = std::fs::read_to_string(path).expect("readable golden file");
    let program = text.split(MARKER).next().unwrap_or_default().to_string();
    let name = path
        .file_name()
        .expect("file name")
        .to_string_lossy()
        .to_string();
    let (prog, diags) = check_source(&name, program);
    diags
        .iter()
        .map(|d| d.render(&prog.sources, false))
        .collect()
}

#[test]
fn every_golden_file_matches_its_rendered_diagnostics() {
    let update = std::env::var_os("UPDATE_GOLDEN").is_some();
    let files = golden_files();
    assert!(
        files.len() >= 30,
        "expected at least 30 golden files, found {}",
        files.len()
    );
    let mut failures = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(&path).expect("readable");
        let program = text.split(MARKER).next().unwrap_or_default();
        let rendered = render(&path);
        assert!(
            !rendered.is_empty(),
            "{}: the program has no diagnostic",
            path.display()
        );
        if update {
            std::fs::write(&path, format!("{program}{MARKER}{rendered}*/\n")).expect("writable");
            continue;
        }
        let expected = text
            .split(MARKER)
            .nth(1)
            .map(|e| e.trim_end_matches("*/\n"));
        if expected != Some(rendered.as_str()) {
            failures.push(format!(
                "{}:\n--- expected\n{}\n--- got\n{rendered}",
                path.display(),
                expected.unwrap_or("(none)")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "golden mismatches (UPDATE_GOLDEN=1 regenerates):\n{}",
        failures.join("\n")
    );
}

#[test]
fn golden_files_cover_distinct_error_codes() {
    let mut codes = std::collections::BTreeSet::new();
    for path in golden_files() {
        let rendered = render(&path);
        for line in rendered.lines().filter(|l| l.starts_with("error[")) {
            codes.insert(line[6..11].to_string());
        }
    }
    assert!(
        codes.len() >= 20,
        "only {} distinct codes covered: {codes:?}",
        codes.len()
    );
}

#[test]
fn import_cycle_is_reported_with_the_chain() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/diagnostics/import_cycle");
    let a = dir.join("a.rlg");
    let text = std::fs::read_to_string(&a).expect("readable");
    let (prog, diags) = check_source(&a.display().to_string(), text);
    assert_eq!(diags.len(), 1, "{diags:?}");
    assert_eq!(diags[0].code, readylog_lang::Code::ImportCycle);
    let shown = diags[0].render(&prog.sources, false);
    assert!(
        shown.contains("import cycle:") && shown.contains("b.rlg"),
        "{shown}"
    );
}
