//! The seed inputs: every `.rlg` program of the repository, every `readylog` block of its
//! docs, its scenarios and a protocol script per procedure of the conformance program.

use std::path::{Path, PathBuf};

/// The seed inputs of every target, read from the repository.
#[derive(Clone, Debug, Default)]
pub struct Corpus {
    /// Programs: the `.rlg` files under `programs/` and `tests/fixtures/`, and the
    /// `readylog` blocks of `docs/*.md`.
    pub programs: Vec<String>,
    /// Scenarios: their folder (relative paths resolve from it) and text.
    pub scenarios: Vec<(PathBuf, String)>,
    /// The repository's root.
    pub root: PathBuf,
}

impl Corpus {
    /// The corpus of the repository at `root`.
    ///
    /// # Panics
    /// When `root` holds no programs or no scenarios (not the repository).
    #[must_use]
    pub fn load(root: &Path) -> Corpus {
        let mut programs = Vec::new();
        let mut scenarios = Vec::new();
        for dir in ["programs", "tests/fixtures"] {
            for f in files_under(&root.join(dir)) {
                collect(&f, &mut programs, &mut scenarios);
            }
        }
        for f in files_under(&root.join("docs")) {
            if f.extension().is_some_and(|e| e == "md") {
                programs.extend(doc_blocks(&read(&f)));
            }
        }
        assert!(
            !programs.is_empty() && !scenarios.is_empty(),
            "no corpus at {}",
            root.display()
        );
        Corpus {
            programs,
            scenarios,
            root: root.to_path_buf(),
        }
    }

    /// The corpus of the repository this crate is in.
    #[must_use]
    pub fn of_repository() -> Corpus {
        Corpus::load(&repository_root())
    }
}

/// The repository's root: the parent of this crate's folder.
#[must_use]
pub fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Sorts `f` into programs or scenarios by its extension.
fn collect(f: &Path, programs: &mut Vec<String>, scenarios: &mut Vec<(PathBuf, String)>) {
    match f.extension().and_then(|e| e.to_str()) {
        Some("rlg") => programs.push(read(f)),
        Some("toml") if is_scenario(&read(f)) => {
            let dir = f.parent().unwrap_or(Path::new(".")).to_path_buf();
            scenarios.push((dir, read(f)));
        }
        _ => {}
    }
}

/// Whether a TOML file is a scenario (it names a world), not a layout or a rules file.
fn is_scenario(text: &str) -> bool {
    text.contains("[[robots]]")
}

fn read(f: &Path) -> String {
    std::fs::read_to_string(f).unwrap_or_default()
}

/// Every file below `dir`, sorted, so that the corpus is the same on every machine.
fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The bodies of the ```` ```readylog ```` and ```` ```readylog-syntax ```` blocks of a
/// Markdown text.
#[must_use]
pub fn doc_blocks(md: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut block: Option<String> = None;
    for line in md.lines() {
        match &mut block {
            None if line.trim_start().starts_with("```readylog") => block = Some(String::new()),
            Some(b) if line.trim_start().starts_with("```") => {
                out.push(std::mem::take(b));
                block = None;
            }
            Some(b) => {
                b.push_str(line);
                b.push('\n');
            }
            None => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_of_markdown_are_their_bodies() {
        let md =
            "a\n```readylog\nproc main() { }\n```\n```text\nno\n```\n```readylog-syntax\nx\n```\n";
        assert_eq!(doc_blocks(md), ["proc main() { }\n", "x\n"]);
    }

    #[test]
    fn the_repository_corpus_has_programs_docs_and_scenarios() {
        let c = Corpus::of_repository();
        assert!(c.programs.len() > 40, "{}", c.programs.len());
        assert!(c.scenarios.len() >= 5, "{}", c.scenarios.len());
    }
}
