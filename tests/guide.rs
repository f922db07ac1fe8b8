//! Runs every command of docs/guide.md (the `sh` blocks), so the guide stays true.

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

#[test]
fn every_command_of_the_guide_runs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("docs/guide.md")).expect("the guide");
    let out_dir = std::env::temp_dir().join(format!("readylog-guide-{}", std::process::id()));
    std::fs::create_dir_all(&out_dir).unwrap();
    let cmds = commands(&doc);
    assert!(cmds.len() >= 8, "the guide has its commands: {cmds:?}");
    for cmd in cmds {
        let args: Vec<String> = words(&cmd)[1..]
            .iter()
            .map(|w| w.replace("out/", &format!("{}/", out_dir.display())))
            .collect();
        let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
            .args(&args)
            .current_dir(root)
            .env("NO_COLOR", "1")
            .output()
            .expect("runs");
        assert_eq!(
            out.status.code(),
            Some(0),
            "`{cmd}` failed:\n{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    for f in ["delivery.jsonl", "delivery.html", "delivery.svg"] {
        assert!(out_dir.join(f).is_file(), "{f} was written");
    }
}

/// The `text` block of the guide that starts with `proc main() {` and mentions `solve`.
fn planner_excerpt(doc: &str) -> String {
    let mut blocks = doc.split("```text\n").skip(1);
    blocks
        .find_map(|b| {
            let body = b.split("```").next()?;
            (body.starts_with("proc main() {") && body.contains("solve")).then(|| body.to_string())
        })
        .expect("the guide shows the planning courier's main")
}

#[test]
fn the_guides_planning_courier_is_the_shipped_one_and_serves_every_request() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("docs/guide.md")).expect("the guide");
    let program = std::fs::read_to_string(root.join("programs/delivery/first_planner.rlg"))
        .expect("the planning courier");
    let excerpt = planner_excerpt(&doc);
    assert!(
        program.contains(&excerpt),
        "docs/guide.md shows a main that first_planner.rlg does not have:\n{excerpt}"
    );
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(["run", "programs/delivery/first_planner.toml", "--quiet"])
        .current_dir(root)
        .output()
        .expect("runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    assert!(text.contains("served 8/8"), "{text}");
}
