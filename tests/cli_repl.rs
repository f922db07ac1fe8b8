//! `readylog repl` driven through standard input: golden transcripts (tests/golden/repl/,
//! regenerate with `UPDATE_GOLDEN=1 cargo test --test cli_repl`), bad arguments, and
//! `:reload` of a file changed while the session runs.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const HEADER: &str = "# Transcript of `readylog repl --echo FILE < CASE.in` (tests/cli_repl.rs).\n\
# Regenerate with: UPDATE_GOLDEN=1 cargo test --test cli_repl\n";

fn readylog() -> Command {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
}

/// Runs the REPL on `file` with `input` on standard input; the transcript and exit code.
fn transcript(file: &str, input: &str) -> (String, i32) {
    let mut cmd = readylog();
    cmd.args(["repl", "--echo"]);
    if !file.is_empty() {
        cmd.arg(file);
    }
    let mut child = cmd
        .env("NO_COLOR", "1")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // A REPL that stops early (bad arguments) closes its input: that is not this test's error.
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    let out = child.wait_with_output().unwrap();
    let mut text = String::from_utf8(out.stdout).unwrap();
    text.push_str(&String::from_utf8(out.stderr).unwrap());
    (text, out.status.code().unwrap_or(-1))
}

fn golden(case: &str, file: &str) {
    let dir = Path::new("tests/golden/repl");
    let input = std::fs::read_to_string(dir.join(format!("{case}.in"))).unwrap();
    let (text, code) = transcript(file, &input);
    let got = format!("{HEADER}{text}# exit code {code}\n");
    let (again, _) = transcript(file, &input);
    assert_eq!(
        text, again,
        "{case}: the same script gives the same transcript"
    );
    let path = dir.join(format!("{case}.out"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, &got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path)
        .unwrap_or_else(|_| panic!("{} is missing: run with UPDATE_GOLDEN=1", path.display()));
    assert_eq!(
        got,
        want,
        "{case}: transcript differs from {}",
        path.display()
    );
}

const COUNTER: &str = "programs/classic/counter.rlg";

#[test]
fn queries_statements_and_declarations() {
    golden("basics", COUNTER);
}

#[test]
fn mistakes_are_reported_and_the_session_goes_on() {
    golden("errors", COUNTER);
}

#[test]
fn breakpoints_steps_watches_and_exogenous_events() {
    golden("debug", COUNTER);
}

#[test]
fn solve_plans_without_executing() {
    golden("solve", "tests/fixtures/delivery_exog.rlg");
}

#[test]
fn reload_keeps_the_state_and_the_typed_declarations() {
    golden("reload", COUNTER);
}

#[test]
fn a_session_without_a_file_declares_imports_and_loads() {
    golden("empty", "");
}

#[test]
fn a_missing_file_is_bad_input() {
    let out = readylog()
        .args(["repl", "missing.rlg"])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("cannot read `missing.rlg`"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn a_file_that_does_not_check_is_bad_input() {
    let dir = temp_dir("bad");
    let file = dir.join("bad.rlg");
    std::fs::write(&file, "fluent x: int = true\n").unwrap();
    let out = readylog()
        .arg("repl")
        .arg(&file)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("error[E0103]"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The results (not the echoed inputs) of a script against a scenario, and the exit code.
fn scenario_results(args: &[&str], input: &str) -> (Vec<String>, i32) {
    let mut child = readylog()
        .arg("repl")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // A REPL that stops early (bad arguments) closes its input: that is not this test's error.
    let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
    let out = child.wait_with_output().unwrap();
    let mut lines: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    lines.extend(
        String::from_utf8(out.stderr)
            .unwrap()
            .lines()
            .map(String::from),
    );
    (lines, out.status.code().unwrap_or(-1))
}

const SCENARIO: &str = "programs/delivery/first.toml";

#[test]
fn statements_in_a_scenario_move_the_robot_in_its_world() {
    let script = "self\nhere\n:trace off\ngoto(office1);\nhere\n:world\n:reset\nhere\n";
    let (lines, code) = scenario_results(&[SCENARIO], script);
    assert_eq!(code, 0, "{lines:?}");
    assert_eq!(lines[0], "courier1 : Robot");
    assert_eq!(lines[1], "mailroom : Room");
    assert!(
        lines[2].starts_with("ok: final after 1 action"),
        "{lines:?}"
    );
    assert_eq!(lines[3], "office1 : Room");
    assert!(
        lines[4].starts_with("office world `programs/delivery/first.toml`, robot `courier1`"),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.trim_start().starts_with("distance = ") && l.trim() != "distance = 0"),
        "{lines:?}"
    );
    let reset = lines
        .iter()
        .position(|l| l.starts_with("state reset"))
        .unwrap();
    assert_eq!(lines[reset + 1], "mailroom : Room");
}

#[test]
fn a_scenario_robot_is_chosen_by_name() {
    let (lines, code) = scenario_results(&[SCENARIO, "--robot", "courier2"], "self\n");
    assert_eq!((code, lines[0].as_str()), (0, "courier2 : Robot"));
    let (lines, code) = scenario_results(&[SCENARIO, "--robot", "nobody"], "self\n");
    assert_eq!(code, 2);
    assert!(
        lines
            .iter()
            .any(|l| l.contains("no robot `nobody` (it has courier1, courier2)")),
        "{lines:?}"
    );
    let (lines, code) = scenario_results(&["missing.toml"], "");
    assert_eq!(code, 2);
    assert!(
        lines.iter().any(|l| l.contains("missing.toml")),
        "{lines:?}"
    );
}

#[test]
fn loading_a_program_leaves_the_scenarios_world() {
    let script =
        ":load programs/classic/counter.rlg\nat\n:world\n:load programs/delivery/first.toml\n";
    let (lines, code) = scenario_results(&[SCENARIO], script);
    assert_eq!(code, 1, "{lines:?}");
    assert_eq!(lines[0], "loaded `programs/classic/counter.rlg`");
    assert_eq!(lines[1], "hall : Room");
    assert!(lines[2].contains("no scenario is loaded"), "{lines:?}");
    assert!(lines[3].contains("`:load` takes a program"), "{lines:?}");
}

#[test]
fn world_without_a_scenario_says_so() {
    let (text, code) = transcript(COUNTER, ":world\n");
    assert_eq!(code, 1);
    assert!(text.contains("no scenario is loaded"), "{text}");
}

#[test]
fn a_script_without_mistakes_exits_0_and_one_with_a_mistake_exits_1() {
    assert_eq!(transcript(COUNTER, "go(lab);\nat\n").1, 0);
    assert_eq!(transcript(COUNTER, "go(lab);\nnope\nat\n").1, 1);
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-repl-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn reload_reads_the_changed_file_and_keeps_the_values_that_fit() {
    let dir = temp_dir("reload");
    let file = dir.join("p.rlg");
    std::fs::write(
        &file,
        "fluent n: int = 0\nfluent m: int = 5\naction inc { effect { n := n + 1; m := m + 1; } }\n",
    )
    .unwrap();
    let mut child = readylog()
        .arg("repl")
        .arg(&file)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    writeln!(stdin, ":trace off\ninc;\nn").unwrap();
    stdin.flush().unwrap();
    let mut line = String::new();
    while !line.starts_with("1 : int") {
        line.clear();
        assert!(
            stdout.read_line(&mut line).unwrap() > 0,
            "the REPL ended early"
        );
    }
    // `m` changes type, `dec` is new, `n` still fits and keeps its value.
    std::fs::write(
        &file,
        "fluent n: int = 0\nfluent m: bool = false\naction dec { effect { n := n - 1; } }\n",
    )
    .unwrap();
    writeln!(stdin, ":reload\nn\nm\ndec;\nn").unwrap();
    drop(stdin);
    let mut rest = String::new();
    for l in stdout.lines() {
        rest.push_str(&l.unwrap());
        rest.push('\n');
    }
    assert_eq!(child.wait().unwrap().code(), Some(0), "{rest}");
    let reloaded = format!(
        "reloaded `{}`: 1 fluent kept its value; from their declarations: m\n",
        file.display()
    );
    assert_eq!(
        rest,
        format!(
            "{reloaded}1 : int\nfalse : bool\nok: final after 1 action, 1 step, at t = 0.0\n0 : int\n"
        )
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_scenario_max_steps_holds_in_the_repl_unless_the_command_line_overrides_it() {
    let dir = temp_dir("steps");
    let floor = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("programs/delivery");
    std::fs::write(
        dir.join("p.rlg"),
        "fluent n: int = 0\naction inc() { requires n < 300; effect { n := n + 1; } }\n\
         proc main() { while n < 300 { inc(); } report \"done\"; }\n",
    )
    .unwrap();
    let scenario = format!(
        "world = \"office\"\nduration = 10.0\nmax_steps = 100\n\n[[robots]]\nname = \"r1\"\n\
         start = [5.0, 9.0, 0.0]\nprogram = \"p.rlg\"\n\n[office]\nmap = {:?}\nlayout = {:?}\n",
        floor.join("office.map").display().to_string(),
        floor.join("office_rooms.toml").display().to_string(),
    );
    let path = dir.join("s.toml");
    std::fs::write(&path, scenario).unwrap();
    let p = path.to_str().unwrap();
    let script = ":trace off\nmain();\n";
    let (lines, code) = scenario_results(&[p], script);
    assert_eq!(code, 1, "{lines:?}");
    assert!(
        lines.iter().any(|l| l.contains("budget of 100 steps")),
        "{lines:?}"
    );
    let (lines, code) = scenario_results(&[p, "--max-steps", "100000"], script);
    assert_eq!(code, 0, "{lines:?}");
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("ok: final after 300 actions")),
        "{lines:?}"
    );
    let (lines, code) = scenario_results(&[p, "--max-steps", "0"], "");
    assert_eq!(code, 2, "{lines:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
