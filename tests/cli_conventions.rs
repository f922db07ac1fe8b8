//! The command line follows conventions: flags that do not apply are errors, the kind of a
//! file is decided by its extension in any case or its content, negative numbers reach the
//! option that refuses them, unknown procedures get a suggestion, and defaults exist where a
//! user expects one.

use std::path::PathBuf;
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("NO_COLOR", "1")
        .output()
        .expect("runs")
}

fn err(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-conv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

const SCENARIO: &str = "programs/delivery/first.toml";
const PROGRAM: &str = "programs/classic/elevator.rlg";

#[test]
fn program_flags_given_to_a_scenario_are_refused_naming_the_flag() {
    for (flag, value) in [
        ("--proc", "main"),
        ("--exog", "1.0 heat"),
        ("--exog-file", "events.txt"),
        ("--env", "cat"),
    ] {
        let out = readylog(&["run", SCENARIO, flag, value, "--quiet"]);
        assert_eq!(out.status.code(), Some(2), "{flag}: {}", err(&out));
        assert!(
            err(&out).contains(&format!("{flag} is for programs")),
            "{}",
            err(&out)
        );
    }
}

#[test]
fn the_kind_of_a_file_is_its_extension_in_any_case_or_its_content() {
    let upper = temp("FIRST.TOML");
    let text = std::fs::read_to_string(SCENARIO)
        .unwrap()
        .replace(
            "first_courier.rlg",
            &format!(
                "{}/programs/delivery/first_courier.rlg",
                env!("CARGO_MANIFEST_DIR")
            ),
        )
        .replace(
            "\"office.map\"",
            &format!(
                "\"{}/programs/delivery/office.map\"",
                env!("CARGO_MANIFEST_DIR")
            ),
        )
        .replace(
            "\"office_rooms.toml\"",
            &format!(
                "\"{}/programs/delivery/office_rooms.toml\"",
                env!("CARGO_MANIFEST_DIR")
            ),
        );
    std::fs::write(&upper, &text).unwrap();
    let out = readylog(&["run", upper.to_str().unwrap(), "--quiet", "--until", "5"]);
    assert_eq!(out.status.code(), Some(0), "{}", err(&out));
    assert!(String::from_utf8_lossy(&out.stdout).contains("office scenario"));
    let bare = temp("scenario_without_extension");
    std::fs::write(&bare, &text).unwrap();
    let out = readylog(&[
        "eval",
        bare.to_str().unwrap(),
        "--runs",
        "1",
        "--until",
        "5",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", err(&out));
    let out = readylog(&["eval", PROGRAM]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err(&out).contains("is a program; eval runs a scenario"),
        "{}",
        err(&out)
    );
}

#[test]
fn an_unknown_procedure_gets_the_nearest_name_and_the_list() {
    let out = readylog(&["run", PROGRAM, "--proc", "mian"]);
    assert_eq!(out.status.code(), Some(2));
    let e = err(&out);
    assert!(
        e.contains("has no procedure `mian` (did you mean `main`?)"),
        "{e}"
    );
    assert!(e.contains("its procedures: go_floor, serve_floor"), "{e}");
}

#[test]
fn negative_numbers_reach_the_option_that_refuses_them() {
    for args in [
        vec!["run", PROGRAM, "--seed", "-1"],
        vec!["eval", SCENARIO, "--runs", "-3"],
        vec![
            "plan",
            "planner/data/movingai/arena2.map",
            "--from",
            "-1,112",
            "--to",
            "1,1",
        ],
        vec!["run", PROGRAM, "--exog", "-2.0 heat"],
    ] {
        let out = readylog(&args);
        let e = err(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {e}");
        assert!(
            !e.contains("-- -"),
            "{args:?}: clap's tip is wrong here: {e}"
        );
        assert!(
            e.contains("-1") || e.contains("-3") || e.contains("non-negative"),
            "{args:?}: {e}"
        );
    }
}

#[test]
fn plan_has_a_default_algorithm_for_every_kind_of_map() {
    let out = readylog(&["plan", "planner/data/worlds/utrap.toml"]);
    assert_eq!(out.status.code(), Some(0), "{}", err(&out));
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("rrtconnect: path"));
    let out = readylog(&["plan", "--help"]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("multirotor"));
}

#[test]
fn bench_grid_takes_the_map_as_plan_does() {
    let map = "planner/data/movingai/arena2.map";
    let scen = "planner/data/movingai/arena2.map.scen";
    let out = readylog(&[
        "bench", "grid", map, "--scen", scen, "--algo", "astar", "--last", "2",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", err(&out));
    let out = readylog(&["bench", "grid", "--scen", scen, "--algo", "astar"]);
    assert_eq!(out.status.code(), Some(2));
}
