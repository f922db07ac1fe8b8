//! Files that are not regular files (a FIFO, a directory, `/dev/urandom`) or too large are
//! clear errors with exit code 2, whichever loader reads them: scenarios, their maps,
//! layouts and programs, world files, grid maps, event files. They once blocked (a FIFO) or
//! read forever (`/dev/urandom`).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::mpsc;
use std::time::Duration;

/// Runs readylog with a hang guard (not a timing): a read that blocks fails the test.
fn readylog(args: &[&str]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_readylog"));
    cmd.args(args)
        .env("NO_COLOR", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"));
    let (tx, rx) = mpsc::channel();
    let child = cmd
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("runs");
    let id = child.id();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    match rx.recv_timeout(Duration::from_secs(60)) {
        Ok(out) => out.expect("output"),
        Err(_) => {
            let _ = Command::new("kill").arg(id.to_string()).status();
            panic!("readylog {args:?} did not return");
        }
    }
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("readylog-cli-inputs-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn fifo(name: &str) -> PathBuf {
    let p = dir().join(name);
    if !p.exists() {
        let ok = Command::new("mkfifo").arg(&p).status().unwrap();
        assert!(ok.success());
    }
    p
}

fn floor(file: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("programs/delivery")
        .join(file)
        .display()
        .to_string()
}

/// A scenario of one courier with `map`, `layout` and `program` as given; its path.
fn scenario(name: &str, map: &str, layout: &str, program: &str) -> PathBuf {
    let text = format!(
        "world = \"office\"\nduration = 5.0\n\n[[robots]]\nname = \"r1\"\n\
         start = [5.0, 9.0, 0.0]\nprogram = {program:?}\n\n[office]\nmap = {map:?}\n\
         layout = {layout:?}\n"
    );
    let p = dir().join(format!("{name}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

fn assert_refused(args: &[&str], want: &[&str]) {
    let out = readylog(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for w in want {
        assert!(err.contains(w), "{args:?}: wants `{w}`: {err}");
    }
}

#[test]
fn a_scenario_that_is_a_fifo_is_refused() {
    let p = fifo("s.toml");
    assert_refused(&["run", p.to_str().unwrap()], &["s.toml", "a FIFO"]);
}

#[test]
fn scenario_maps_layouts_and_programs_that_are_not_files_are_refused() {
    let fifo_map = fifo("map.map");
    let (map, layout, courier) = (
        floor("office.map"),
        floor("office_rooms.toml"),
        floor("courier.rlg"),
    );
    let d = dir().display().to_string();
    let cases = [
        (
            "urandom_map",
            "/dev/urandom",
            layout.as_str(),
            courier.as_str(),
            "office.map",
        ),
        (
            "fifo_map",
            fifo_map.to_str().unwrap(),
            &layout,
            &courier,
            "a FIFO",
        ),
        ("dir_layout", &map, &d, &courier, "a directory"),
        (
            "urandom_program",
            &map,
            &layout,
            "/dev/urandom",
            "a character device",
        ),
    ];
    for (name, map, layout, program, want) in cases {
        let p = scenario(name, map, layout, program);
        assert_refused(
            &["run", p.to_str().unwrap(), "--quiet"],
            &[want, "not a regular file"],
        );
    }
    let p = scenario(
        "fifo_program",
        &map,
        &layout,
        fifo("p.rlg").to_str().unwrap(),
    );
    assert_refused(&["eval", p.to_str().unwrap(), "--runs", "1"], &["a FIFO"]);
}

#[test]
fn world_files_grid_maps_and_event_files_that_are_not_files_are_refused() {
    let f = fifo("w.toml");
    assert_refused(&["plan", f.to_str().unwrap()], &["a FIFO"]);
    assert_refused(
        &["plan", "/dev/urandom", "--from", "1,1", "--to", "2,2"],
        &["a character device"],
    );
    assert_refused(&["check", "/dev/urandom"], &["a character device"]);
    assert_refused(
        &[
            "run",
            "programs/classic/conc.rlg",
            "--exog-file",
            "/dev/urandom",
        ],
        &["a character device"],
    );
    let f = fifo("e.txt");
    assert_refused(
        &[
            "run",
            "programs/classic/conc.rlg",
            "--exog-file",
            f.to_str().unwrap(),
        ],
        &["a FIFO"],
    );
}

#[test]
fn a_file_above_the_size_limit_is_refused() {
    let big = dir().join("big.toml");
    let f = std::fs::File::create(&big).unwrap();
    // Sparse: only the size is looked at.
    f.set_len(17 << 20).unwrap();
    assert_refused(
        &["run", big.to_str().unwrap()],
        &["above the limit of 16 MiB"],
    );
    assert_refused(
        &["plan", big.to_str().unwrap()],
        &["above the limit of 16 MiB"],
    );
}
