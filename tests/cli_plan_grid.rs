//! End-to-end tests of `readylog plan MAP.map` and `readylog bench grid`: outputs, exit
//! codes (0 found, 1 no path, 2 bad input) and messages.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .output()
        .expect("the readylog binary runs")
}

fn data(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("planner/data/movingai")
        .join(name)
        .display()
        .to_string()
}

/// Writes `text` to a fresh file in the test's temporary directory.
fn temp_file(name: &str, text: &str) -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_plan_grid");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

const SMALL: &str =
    "type octile\nheight 5\nwidth 7\nmap\n.......\n.@@@@@.\n.@...@.\n.@.@.@.\n...@...\n";

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_str(stdout(o).trim()).unwrap_or_else(|e| panic!("{e}: {}", stdout(o)))
}

#[test]
fn plan_astar_on_arena2_matches_the_scenario_optimum() {
    // arena2.map.scen line 2: 0 arena2.map 281 209 99 159 101 162 3.82842712
    let o = readylog(&[
        "plan",
        &data("arena2.map"),
        "--from",
        "99,159",
        "--to",
        "101,162",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert!(
        (v["length"].as_f64().unwrap() - 3.82842712).abs() < 1e-6,
        "{v}"
    );
    assert_eq!(v["path"][0], serde_json::json!([99, 159]));
    assert!(v["expansions"].as_u64().unwrap() >= 3);
}

#[test]
fn every_grid_planner_runs_and_prints_its_figures() {
    let map = temp_file("small.map", SMALL);
    for algo in ["astar", "dijkstra", "jps", "theta", "dstar", "fmm", "aco"] {
        let o = readylog(&["plan", &map, "--from", "2,2", "--to", "0,0", "--algo", algo]);
        assert!(o.status.success(), "{algo}: {}", stderr(&o));
        let text = stdout(&o);
        for word in ["cost:", "length:", "expansions:", "time:"] {
            assert!(text.contains(word), "{algo}: {text}");
        }
    }
    let o = readylog(&[
        "plan", &map, "--from", "2,2", "--to", "0,0", "--algo", "jps", "--json",
    ]);
    let a = readylog(&["plan", &map, "--from", "2,2", "--to", "0,0", "--json"]);
    assert_eq!(json(&o)["length"], json(&a)["length"]);
}

#[test]
fn svg_shows_map_expanded_cells_and_path() {
    let map = temp_file("svg.map", SMALL);
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_plan_grid/out.svg");
    let o = readylog(&[
        "plan",
        &map,
        "--from",
        "0,4",
        "--to",
        "6,4",
        "--svg",
        &out.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(svg.starts_with("<svg"));
    assert!(svg.contains("#333333") && svg.contains("#cfe3ff") && svg.contains("<polyline"));
}

#[test]
fn smooth_adds_a_shorter_curve_with_the_same_ends() {
    let o = readylog(&[
        "plan",
        &data("arena2.map"),
        "--from",
        "99,159",
        "--to",
        "120,140",
        "--smooth",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let smoothed = v["smoothed"].as_array().unwrap();
    assert_eq!(smoothed[0], serde_json::json!([99.5, 159.5]));
    assert_eq!(
        smoothed[smoothed.len() - 1],
        serde_json::json!([120.5, 140.5])
    );
    assert!(v["smoothed_length"].as_f64().unwrap() < v["length"].as_f64().unwrap());
}

#[test]
fn blocked_or_outside_endpoints_are_bad_input() {
    let map = temp_file("bad_ends.map", SMALL);
    let o = readylog(&["plan", &map, "--from", "1,1", "--to", "0,0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("the start is blocked"),
        "{}",
        stderr(&o)
    );
    let o = readylog(&["plan", &map, "--from", "0,0", "--to", "7,0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("the goal lies outside the map"),
        "{}",
        stderr(&o)
    );
    let o = readylog(&["plan", &map, "--from", "0,x", "--to", "1,0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--from 0,x"), "{}", stderr(&o));
    let o = readylog(&["plan", &map, "--to", "1,0"]);
    assert_eq!(o.status.code(), Some(2));
    let o = readylog(&[
        "plan", &map, "--from", "0,0", "--to", "1,0", "--algo", "bfs",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown grid planner `bfs`"));
}

#[test]
fn no_path_exits_1_for_every_planner() {
    let map = temp_file(
        "walled.map",
        "type octile\nheight 3\nwidth 3\nmap\n.@.\n.@.\n.@.\n",
    );
    for algo in ["astar", "dijkstra", "jps", "theta", "dstar", "fmm", "aco"] {
        let o = readylog(&["plan", &map, "--from", "0,0", "--to", "2,2", "--algo", algo]);
        assert_eq!(o.status.code(), Some(1), "{algo}: {}", stderr(&o));
        assert!(stderr(&o).contains("no path"), "{algo}: {}", stderr(&o));
    }
}

#[test]
fn an_exhausted_budget_exits_1() {
    let o = readylog(&[
        "plan",
        &data("arena2.map"),
        "--from",
        "99,159",
        "--to",
        "101,162",
        "--budget",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("budget of 2 expansions ran out"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn malformed_map_names_file_and_line() {
    let map = temp_file(
        "broken.map",
        "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n...\r\n.?.\r\n",
    );
    let o = readylog(&["plan", &map, "--from", "0,0", "--to", "1,0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("broken.map:6: unknown cell `?` in column 2"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bench_grid_json_has_exactly_the_documented_keys() {
    for algo in ["astar", "jps", "pathfinding", "dstar", "dijkstra"] {
        let o = readylog(&[
            "bench",
            "grid",
            "--map",
            &data("arena2.map"),
            "--scen",
            &data("arena2.map.scen"),
            "--algo",
            algo,
            "--last",
            "15",
            "--json",
        ]);
        assert!(o.status.success(), "{algo}: {}", stderr(&o));
        let v = json(&o);
        let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        keys.sort_unstable();
        let want = [
            "expansions_mean",
            "illegal",
            "mean_us",
            "median_us",
            "mismatches",
            "p95_us",
            "queries",
        ];
        assert_eq!(keys, want, "{algo}");
        assert_eq!(
            (
                v["queries"].as_u64(),
                v["mismatches"].as_u64(),
                v["illegal"].as_u64()
            ),
            (Some(15), Some(0), Some(0))
        );
    }
}

#[test]
fn bench_grid_any_angle_reports_ratio_and_success() {
    for algo in ["theta", "fmm", "aco"] {
        let o = readylog(&[
            "bench",
            "grid",
            "--map",
            &data("arena2.map"),
            "--scen",
            &data("arena2.map.scen"),
            "--algo",
            algo,
            "--last",
            "5",
            "--json",
        ]);
        assert!(o.status.success(), "{algo}: {}", stderr(&o));
        let v = json(&o);
        assert_eq!(v["illegal"].as_u64(), Some(0), "{algo}");
        let ratio = v["length_ratio_mean"].as_f64().unwrap();
        assert!(ratio > 0.8 && ratio < 2.0, "{algo}: {v}");
        assert!(v["success_rate"].as_f64().unwrap() <= 1.0);
    }
}

#[test]
fn bench_grid_rejects_a_malformed_or_mismatched_scenario() {
    let scen = temp_file("bad.scen", "version 1\n0\tarena2.map\t281\t209\t1\t2\n");
    let o = readylog(&[
        "bench",
        "grid",
        "--map",
        &data("arena2.map"),
        "--scen",
        &scen,
        "--algo",
        "astar",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("bad.scen:2: expected 9 columns"),
        "{}",
        stderr(&o)
    );
    let o = readylog(&[
        "bench",
        "grid",
        "--map",
        &data("arena2.map"),
        "--scen",
        &data("maze512-1-0.map.scen"),
        "--algo",
        "astar",
        "--last",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("512 x 512"), "{}", stderr(&o));
}

#[test]
fn bench_grid_runs_several_planners_side_by_side() {
    let o = readylog(&[
        "bench",
        "grid",
        "--map",
        &data("arena2.map"),
        "--scen",
        &data("arena2.map.scen"),
        "--algo",
        "astar,jps,pathfinding",
        "--last",
        "4",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let names: Vec<&str> = lines.iter().map(|v| v["algo"].as_str().unwrap()).collect();
    assert_eq!(names, ["astar", "jps", "pathfinding"]);
    assert!(
        lines
            .iter()
            .all(|v| v["queries"] == 4 && v["mismatches"] == 0)
    );
    let o = readylog(&[
        "bench",
        "grid",
        "--map",
        &data("arena2.map"),
        "--scen",
        &data("arena2.map.scen"),
        "--algo",
        "astar,astar",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn bench_grid_text_output_lists_the_figures() {
    let o = readylog(&[
        "bench",
        "grid",
        "--map",
        &data("arena2.map"),
        "--scen",
        &data("arena2.map.scen"),
        "--algo",
        "jps",
        "--last",
        "3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for key in [
        "queries:",
        "mismatches:",
        "illegal:",
        "mean_us:",
        "median_us:",
        "p95_us:",
        "expansions_mean:",
    ] {
        assert!(text.contains(key), "{text}");
    }
    assert!(text.contains("queries:         3"));
}

#[test]
fn bench_grid_with_no_queries_is_bad_input() {
    // `--last 0` once printed a table of zeros and exited 0.
    let (map, scen) = (data("arena2.map"), data("arena2.map.scen"));
    let o = readylog(&[
        "bench", "grid", "--map", &map, "--scen", &scen, "--algo", "astar", "--last", "0",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--last must be at least 1"),
        "{}",
        stderr(&o)
    );
    let empty = temp_file("empty.scen", "version 1\n");
    let o = readylog(&[
        "bench", "grid", "--map", &map, "--scen", &empty, "--algo", "astar",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("the scenario has no queries"),
        "{}",
        stderr(&o)
    );
}
