//! Runs every command of docs/guide.md (the `sh` blocks) as written in a fresh copy of the
//! tree, and compares the blocks the guide says it shows with the output and files.

use std::path::Path;
use std::process::Command;

/// Splits a command line into words, keeping double-quoted words together.
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ' ' if !quoted => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn commands(doc: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_sh = false;
    for line in doc.lines() {
        if line.trim_start().starts_with("```") {
            in_sh = line.trim() == "```sh";
            continue;
        }
        if in_sh && line.starts_with("readylog ") {
            out.push(line.to_string());
        }
    }
    out
}

/// A copy of the tracked tree (`git ls-files`) in a fresh temporary folder: the guide's
/// commands run there exactly as written, as on a fresh clone (no `out/`, no build products).
fn fresh_tree(root: &Path) -> std::path::PathBuf {
    let listed = Command::new("git")
        .args(["ls-files", "-z"])
        .current_dir(root)
        .output()
        .expect("the guide test copies the tree with `git ls-files`: git must be installed");
    assert!(
        listed.status.success(),
        "`git ls-files` failed (the guide test needs the checkout's git metadata): {}",
        String::from_utf8_lossy(&listed.stderr)
    );
    let dir = std::env::temp_dir().join(format!("readylog-guide-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for rel in listed.stdout.split(|b| *b == 0).filter(|p| !p.is_empty()) {
        let rel = Path::new(std::str::from_utf8(rel).expect("UTF-8 paths"));
        let to = dir.join(rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        // A file deleted but not yet committed is listed and missing: skip it.
        let _ = std::fs::copy(root.join(rel), &to);
    }
    dir
}

/// What the guide claims a block shows: `<!-- output of: CMD -->` (every line of the block
/// appears in CMD's standard output, in order) or `<!-- excerpt of: FILE -->` (the block is
/// a contiguous part of FILE), with the block.
fn claims(doc: &str) -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    let mut rest = doc;
    while let Some(i) = rest.find("<!-- ") {
        let after = &rest[i + 5..];
        let (claim, tail) = after.split_once(" -->").expect("a closed comment");
        let (kind, what) = claim.split_once(": ").expect("`kind: what`");
        let body = tail
            .split_once("```text\n")
            .and_then(|(_, b)| b.split_once("```"))
            .map(|(b, _)| b.to_string())
            .expect("a text block after the claim");
        out.push((kind.to_string(), what.to_string(), body));
        rest = tail;
    }
    out
}

fn readylog_in(dir: &Path, args: &[String]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("runs")
}

#[test]
fn every_command_of_the_guide_runs_as_written_in_a_fresh_tree() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("docs/guide.md")).expect("the guide");
    let tree = fresh_tree(root);
    let cmds = commands(&doc);
    assert!(cmds.len() >= 8, "the guide has its commands: {cmds:?}");
    for cmd in cmds {
        let out = readylog_in(&tree, &words(&cmd)[1..]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "`{cmd}` failed:\n{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    for f in ["delivery.jsonl", "delivery.html", "delivery.svg"] {
        assert!(tree.join("out").join(f).is_file(), "out/{f} was written");
    }
    let _ = std::fs::remove_dir_all(&tree);
}

#[test]
fn what_the_guide_shows_is_what_the_tool_prints_and_the_files_hold() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("docs/guide.md")).expect("the guide");
    let claims = claims(&doc);
    assert!(claims.len() >= 3, "the guide's blocks say what they show");
    for (kind, what, body) in claims {
        match kind.as_str() {
            "output of" => {
                let out = readylog_in(root, &words(&what)[1..]);
                let text = String::from_utf8_lossy(&out.stdout);
                let mut lines = text.lines();
                for want in body.lines() {
                    assert!(
                        lines.any(|l| l == want),
                        "`{what}` does not print, in this order, the guide's line\n{want}\n\
                         it prints:\n{text}"
                    );
                }
            }
            "excerpt of" => {
                let file = std::fs::read_to_string(root.join(&what)).expect("the file shown");
                assert!(file.contains(&body), "{what} does not contain:\n{body}");
            }
            other => panic!("unknown claim `{other}` in docs/guide.md"),
        }
    }
}

#[test]
fn the_guides_planning_courier_serves_every_request() {
    // The guide shows its main (an `excerpt of` claim, checked above) and says it serves all.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(["run", "programs/delivery/first_planner.toml", "--quiet"])
        .current_dir(root)
        .output()
        .expect("runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    assert!(text.contains("served 8/8"), "{text}");
}
