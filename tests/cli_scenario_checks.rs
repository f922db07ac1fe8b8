//! Scenarios are checked before anything runs: every numeric key against its documented
//! range, robot starts against the map (inside it, clear of walls, apart), scheduled
//! requests against the duration, layouts at their own lines. Each is bad input (exit 2)
//! with the file, line and column and a hint, and every problem of a kind is reported.
//! Before, `dt = 1e-9`, `cycle_hz = 1e9`, 10,000 people, `start = [-5, -5, 0]` and
//! `start = [1e308, ...]` were accepted.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn floor(file: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("programs/delivery");
    p.join(file).display().to_string()
}

/// A folder of its own for test `name`.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir()
        .join(format!("readylog-scenario-checks-{}", std::process::id()))
        .join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes scenario `text` (with `MAP`, `LAYOUT` and `COURIER` replaced by the shipped
/// files) as `s.toml` in test `name`'s folder.
fn scenario(name: &str, text: &str) -> PathBuf {
    let text = text
        .replace("MAP", &format!("{:?}", floor("office.map")))
        .replace("LAYOUT", &format!("{:?}", floor("office_rooms.toml")))
        .replace("COURIER", &format!("{:?}", floor("courier.rlg")));
    let p = dir(name).join("s.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// Runs `cmd` on the scenario; asserts exit code 2 and returns the error lines.
fn errors(cmd: &[&str], p: &Path) -> Vec<String> {
    let mut args = cmd.to_vec();
    args.insert(1, p.to_str().unwrap());
    let out = readylog(&args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{cmd:?}: {err}");
    err.lines()
        .filter(|l| l.starts_with("readylog: error: "))
        .map(str::to_string)
        .collect()
}

/// Asserts that the errors are, in order, at `want`'s lines and columns and name its keys,
/// each with a hint.
fn assert_at(p: &Path, errs: &[String], want: &[(usize, usize, &str)]) {
    let shown = p.display().to_string();
    assert_eq!(errs.len(), want.len(), "{errs:#?}");
    for (e, (line, col, key)) in errs.iter().zip(want) {
        let place = format!("readylog: error: {shown}:{line}:{col}: ");
        assert!(e.starts_with(&place), "wants {place}: {e}");
        assert!(e.contains(&format!("`{key}`")), "wants `{key}`: {e}");
    }
}

const HEAD: &str = "world = \"office\"\nduration = 60.0\n";
const ONE: &str = "\n[[robots]]\nname = \"c1\"\nstart = [5.0, 9.0, 0.0]\nprogram = COURIER\n";
const OFFICE: &str = "\n[office]\nmap = MAP\nlayout = LAYOUT\n";

#[test]
fn every_value_out_of_range_is_an_error_at_its_line_and_column() {
    let text = format!(
        "{HEAD}\n[params]\ndt = 1e-9\ncycle_hz = 1e9\n{ONE}{OFFICE}\n[office.people]\n\
         count = 10000\n\n[office.nav]\n  max_speed = 1e300\n"
    );
    let p = scenario("ranges", &text);
    let want = [
        (5, 1, "params.dt"),
        (6, 1, "params.cycle_hz"),
        (18, 1, "office.people.count"),
        (21, 3, "office.nav.max_speed"),
    ];
    for cmd in [&["run", "--quiet"][..], &["eval", "--runs", "1"]] {
        assert_at(&p, &errors(cmd, &p), &want);
    }
    let out = readylog(&["run", p.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("`params.dt` must be in [0.0001, 0.1], not 1e-9"),
        "{err}"
    );
    assert!(err.contains("hint: the physics step (s):"), "{err}");
}

#[test]
fn robot_starts_outside_the_map_in_a_wall_or_on_another_robot_are_errors() {
    let robot = |name: &str, start: &str| {
        format!("\n[[robots]]\nname = \"{name}\"\nstart = {start}\nprogram = COURIER\n")
    };
    let text = format!(
        "{HEAD}{}{}{}{}{}{OFFICE}",
        robot("a", "[-5.0, -5.0, 0.0]"),
        robot("b", "[1e308, 3.0, 0.0]"),
        robot("c", "[24.1, 9.7, 0.0]"),
        robot("d", "[5.0, 9.0, 0.0]"),
        robot("e", "[5.2, 9.1, 0.0]"),
    );
    let p = scenario("starts", &text);
    let errs = errors(&["run", "--quiet"], &p);
    let starts = [6, 11, 16, 26].map(|l| (l, 1, ""));
    let keys = [
        "robots[0].start",
        "robots[1].start",
        "robots[2].start",
        "robots[4].start",
    ];
    let want: Vec<_> = starts
        .iter()
        .zip(keys)
        .map(|(s, k)| (s.0, s.1, k))
        .collect();
    assert_at(&p, &errs, &want);
    assert!(errs[0].contains("outside the 40 x 20 m map"), "{errs:#?}");
    assert!(errs[1].contains("outside the 40 x 20 m map"), "{errs:#?}");
    assert!(errs[2].contains("in a wall"), "{errs:#?}");
    assert!(errs[3].contains("overlap robot `d`"), "{errs:#?}");
    let scenario = p.to_str().unwrap();
    let out = readylog(&[
        "check",
        "programs/delivery/courier.rlg",
        "--scenario",
        scenario,
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.matches("readylog: error: ").count(), 4, "{err}");
}

#[test]
fn a_heading_beyond_a_turn_and_too_many_robots_are_errors() {
    let robots: String = (0..40)
        .map(|i| {
            let y = 1.0 + f64::from(i % 10);
            format!(
                "\n[[robots]]\nname = \"r{i}\"\nstart = [{}, {y}, 1e308]\nprogram = COURIER\n",
                5 + i / 10
            )
        })
        .collect();
    let p = scenario("count", &format!("{HEAD}{robots}{OFFICE}"));
    let errs = errors(&["run", "--quiet"], &p);
    assert_eq!(errs.len(), 41, "{errs:#?}");
    assert!(
        errs[0].contains(":4:3: `robots` must be in [1, 32], not 40"),
        "{}",
        errs[0]
    );
    assert!(errs[1].contains(":6:"), "{}", errs[1]);
    assert!(
        errs[1].contains("`robots[0].start[2]` must be in [-6.2833, 6.2833]"),
        "{}",
        errs[1]
    );
}

#[test]
fn a_scheduled_request_after_the_duration_is_an_error() {
    let text = format!(
        "{HEAD}{ONE}{OFFICE}\n[office.requests]\nscheduled = [\n  {{ at = 2.0, from = \"mailroom\", to = \"lab\" }},\n  \
         {{ at = 90.0, from = \"mailroom\", to = \"lab\" }},\n]\n"
    );
    let p = scenario("late", &text);
    let errs = errors(&["run", "--quiet"], &p);
    assert_at(&p, &errs, &[(16, 5, "office.requests.scheduled[1].at")]);
    assert!(
        errs[0].contains("after the scenario's `duration` (60 s)"),
        "{}",
        errs[0]
    );
}

#[test]
fn layout_errors_are_at_their_line_in_the_layout_file() {
    let d = dir("layout");
    let layout = d.join("rooms.toml");
    std::fs::write(
        &layout,
        "[[rooms]]\nname = \"a\"\nrect = [2.4, 7.2, 10.6, 12.8]\ngoal = [99.0, 10.0]\n\n\
         [[rooms]]\nname = \"a\"\nrect = [2.4, 7.2, 10.6, 12.8]\ngoal = [6.4, 10.0]\n\n\
         [[doors]]\nname = \"d\"\nrect = [0.0, 0.0, 0.1, 0.1]\nclose_rate = 1e9\n",
    )
    .unwrap();
    let text = format!("{HEAD}{ONE}\n[office]\nmap = MAP\nlayout = \"rooms.toml\"\n");
    let p = scenario("layout", &text);
    let errs = errors(&["run", "--quiet"], &p);
    let shown = layout.display().to_string();
    let want = [
        (4, 1, "`rooms[0].goal` = [99.0, 10.0] lies outside its rect"),
        (7, 1, "`rooms[1].name`: `a` is named twice"),
        (13, 1, "`doors[0].rect` covers no free map cell"),
        (14, 1, "`doors[0].close_rate` must be in [0, 10], not 1e9"),
    ];
    assert_eq!(errs.len(), want.len(), "{errs:#?}");
    let mut errs = errs;
    errs.sort();
    let mut want: Vec<String> = want
        .iter()
        .map(|(l, c, m)| format!("readylog: error: {shown}:{l}:{c}: {m}"))
        .collect();
    want.sort();
    assert_eq!(errs, want);
}

#[test]
fn soccer_keys_and_starts_are_checked() {
    let text = "world = \"soccer\"\nduration = 10.0\n\n[[robots]]\nname = \"g\"\nmodel = \"omni\"\n\
                start = [30.0, 7.0, 0.0]\nprogram = \"p.rlg\"\n\n[[robots]]\nname = \"a\"\n\
                model = \"omni\"\nstart = [18.4, 7.0, 0.0]\nprogram = \"p.rlg\"\n\n[soccer]\n";
    let p = scenario("soccer", text);
    std::fs::write(p.with_file_name("p.rlg"), "proc main() { }\n").unwrap();
    let errs = errors(&["run", "--quiet"], &p);
    assert_at(
        &p,
        &errs,
        &[(7, 1, "robots[0].start"), (13, 1, "robots[1].start")],
    );
    assert!(errs[0].contains("off the field"), "{}", errs[0]);
    assert!(errs[1].contains("overlap opponent `opp1`"), "{}", errs[1]);
    let p = scenario(
        "soccer_keys",
        &format!("{text}kick_speed = 1e9\nopponents = 9\n"),
    );
    let errs = errors(&["run", "--quiet"], &p);
    assert_at(
        &p,
        &errs,
        &[(17, 1, "soccer.kick_speed"), (18, 1, "soccer.opponents")],
    );
}

#[test]
fn the_example_error_in_the_docs_is_what_readylog_prints() {
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/scenarios.md");
    let text = std::fs::read_to_string(docs).unwrap();
    let checking = &text[text.find("## Checking").unwrap()..];
    let start = checking.find("```text\n").unwrap() + 8;
    let example = &checking[start..start + checking[start..].find("```").unwrap()];
    let p = scenario(
        "docs_example",
        &format!("{HEAD}\n[params]\ndt = 1e-9\n{ONE}{OFFICE}"),
    );
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(["run", "s.toml"])
        .current_dir(p.parent().unwrap())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&out.stderr), example);
}
