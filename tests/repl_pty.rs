//! `readylog repl` on a pseudo-terminal: tab completion, history kept between sessions, and
//! Ctrl-C stopping a statement that would run forever (the prompt works again after it).
#![cfg(unix)]

use expectrl::session::OsSession;
use expectrl::{ControlCode, Eof, Expect, Regex, Session};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

const PROMPT: &str = "rlg> ";

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-pty-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The REPL on a pseudo-terminal, keeping its history under `data`.
fn repl(data: &Path, args: &[&str]) -> OsSession {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_readylog"));
    cmd.arg("repl")
        .args(args)
        .env("XDG_DATA_HOME", data)
        .env("TERM", "xterm")
        .env("NO_COLOR", "1");
    let mut s = Session::spawn(cmd).unwrap();
    s.set_expect_timeout(Some(Duration::from_secs(30)));
    s.expect(PROMPT).unwrap();
    s
}

#[test]
fn tab_completes_commands_and_names_and_open_braces_continue_the_input() {
    let data = temp_dir("complete");
    let mut s = repl(&data, &["programs/classic/counter.rlg"]);
    s.send(":sta\t").unwrap();
    s.send("\r").unwrap();
    s.expect("time = 0.0").unwrap();
    s.expect(PROMPT).unwrap();
    s.send("batt\t + 1\r").unwrap();
    s.expect("11 : int").unwrap();
    s.expect(PROMPT).unwrap();
    // Braces left open continue the input on the next line.
    s.send("proc back() {\r").unwrap();
    s.send("  go(hall);\r").unwrap();
    s.send("}\r").unwrap();
    s.expect(Regex("proc back\r?\n")).unwrap();
    s.expect(PROMPT).unwrap();
    s.send_line(":quit").unwrap();
    s.expect(Eof).unwrap();
}

#[test]
fn history_is_kept_between_sessions() {
    let data = temp_dir("history");
    let mut s = repl(&data, &["programs/classic/counter.rlg"]);
    s.send("battery * 3\r").unwrap();
    s.expect("30 : int").unwrap();
    s.expect(PROMPT).unwrap();
    s.send(ControlCode::EndOfTransmission).unwrap();
    s.expect(Eof).unwrap();
    let saved = std::fs::read_to_string(data.join("readylog/history")).unwrap();
    assert!(saved.contains("battery * 3"), "{saved}");
    let mut s = repl(&data, &["programs/classic/counter.rlg"]);
    s.send("\x1b[A\r").unwrap();
    s.expect("30 : int").unwrap();
    s.send_line(":quit").unwrap();
    s.expect(Eof).unwrap();
}

#[test]
fn ctrl_c_stops_a_statement_that_loops_forever() {
    let data = temp_dir("interrupt");
    let program = data.join("tick.rlg");
    std::fs::write(
        &program,
        "fluent n: int = 0\naction tick { duration 1.0; effect { n := n + 1; } }\n",
    )
    .unwrap();
    let file = program.display().to_string();
    let mut s = repl(
        &data,
        &[&file, "--max-steps", "1000000000", "--until", "1e12"],
    );
    s.send("\x03").unwrap();
    s.expect("input dropped").unwrap();
    s.expect(PROMPT).unwrap();
    s.send_line(":trace off").unwrap();
    s.expect(PROMPT).unwrap();
    s.send_line("loop { tick(); }").unwrap();
    std::thread::sleep(Duration::from_millis(500));
    s.send(ControlCode::EndOfText).unwrap();
    s.expect("interrupted: `loop { tick(); }` stopped after")
        .unwrap();
    s.expect(PROMPT).unwrap();
    s.send_line("n > 10").unwrap();
    s.expect("true : bool").unwrap();
    s.expect(PROMPT).unwrap();
    s.send_line(":quit").unwrap();
    s.expect(Eof).unwrap();
}
