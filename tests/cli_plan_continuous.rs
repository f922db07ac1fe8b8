//! End-to-end tests of `readylog plan WORLD.toml` and `readylog bench continuous`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .output()
        .unwrap()
}

fn bench_world() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("planner/data/worlds/bench50.toml")
        .display()
        .to_string()
}

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-cli-cont-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn plan_prints_a_json_path_from_start_to_goal_for_every_algorithm() {
    let w = bench_world();
    for algo in ["prm", "lazyprm", "rrt", "rrtconnect", "rrtstar", "visgraph"] {
        let out = readylog(&[
            "plan", &w, "--algo", algo, "--seed", "3", "--budget", "3000", "--json",
        ]);
        assert!(
            out.status.success(),
            "{algo}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let path = v["path"].as_array().unwrap();
        assert_eq!(path[0], serde_json::json!([1.0, 1.0]), "{algo}");
        assert_eq!(
            path[path.len() - 1],
            serde_json::json!([99.0, 99.0]),
            "{algo}"
        );
        assert!(
            v["length"].as_f64().unwrap() >= 138.59,
            "{algo}: shorter than the straight line"
        );
    }
}

#[test]
fn plan_is_reproducible_and_smooth_shortens() {
    let w = bench_world();
    let args = [
        "plan", &w, "--algo", "rrt", "--seed", "8", "--smooth", "--json",
    ];
    let a = readylog(&args);
    let b = readylog(&args);
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    let before = v["length"].as_f64().unwrap();
    let cut = v["smoothed"]["shortcut_length"].as_f64().unwrap();
    assert!(cut < before, "shortcut {cut} vs {before}");
}

#[test]
fn plan_writes_an_svg() {
    let svg = std::env::temp_dir().join(format!("readylog-cont-{}.svg", std::process::id()));
    let out = readylog(&[
        "plan",
        &bench_world(),
        "--algo",
        "rrtconnect",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg")
            && text.matches("<circle").count() >= 52
            && text.contains("<polyline")
    );
    let _ = std::fs::remove_file(svg);
}

#[test]
fn bad_world_files_exit_2_with_file_and_line() {
    let p = temp(
        "bad.toml",
        "[world]\nmin = [0, 0]\nmax = [10, 10]\nstart = [1, 1]\ngoal = [9, 9]\n\n[[circle]]\ncenter = [5, 5]\nradius = 0\n",
    );
    let out = readylog(&["plan", p.to_str().unwrap(), "--algo", "rrt"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.toml:9:10: radius must be positive"),
        "{err}"
    );

    let p = temp(
        "blocked.toml",
        "[world]\nmin = [0, 0]\nmax = [10, 10]\nstart = [5, 5]\ngoal = [9, 9]\n\n[[circle]]\ncenter = [5, 5]\nradius = 1\n",
    );
    let out = readylog(&["plan", p.to_str().unwrap(), "--algo", "rrt"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("the start is blocked"));

    let out = readylog(&["plan", &bench_world(), "--algo", "dijkstra"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown continuous algorithm"));
}

#[test]
fn an_exhausted_budget_exits_1() {
    let out = readylog(&["plan", &bench_world(), "--algo", "rrt", "--budget", "3"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("budget of 3 iterations"));
}

#[test]
fn bench_continuous_reports_every_figure() {
    let out = readylog(&[
        "bench",
        "continuous",
        &bench_world(),
        "--algo",
        "rrtconnect",
        "--runs",
        "20",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["successes"], 20);
    assert_eq!(v["invalid"], 0);
    for key in ["median", "p10", "p90"] {
        assert!(v["first_solution_ms"][key].as_f64().unwrap() > 0.0);
    }
    assert!(v["smoothed_length_median"].as_f64().unwrap() < v["length_median"].as_f64().unwrap());
    assert!(v["state_checks_median"].as_f64().unwrap() > 0.0);
}

#[test]
fn apf_is_trapped_in_the_u_where_harmonic_gets_out() {
    let w = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("planner/data/worlds/utrap.toml")
        .display()
        .to_string();
    let out = readylog(&["plan", &w, "--algo", "apf"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("local minimum"));
    let out = readylog(&["plan", &w, "--algo", "harmonic", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let path = v["path"].as_array().unwrap();
    assert_eq!(path[path.len() - 1], serde_json::json!([17.0, 10.0]));
}

#[test]
fn kinorrt_ends_within_its_tolerance_of_the_goal() {
    let out = readylog(&[
        "plan",
        &bench_world(),
        "--algo",
        "kinorrt",
        "--seed",
        "2",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let path = v["path"].as_array().unwrap();
    let last = path[path.len() - 1].as_array().unwrap();
    let (x, y) = (last[0].as_f64().unwrap(), last[1].as_f64().unwrap());
    assert!(
        ((x - 99.0).powi(2) + (y - 99.0).powi(2)).sqrt() <= 1.0,
        "ends at ({x}, {y})"
    );
}

#[test]
fn plan_a_3d_city_world_with_the_multirotor_roadmap() {
    let w = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("planner/data/worlds/city.toml")
        .display()
        .to_string();
    let out = readylog(&["plan", &w, "--algo", "multirotor", "--seed", "3", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let path = v["path"].as_array().unwrap();
    assert_eq!(path[0], serde_json::json!([2.0, 2.0, 2.0]));
    assert_eq!(path[path.len() - 1], serde_json::json!([97.0, 97.0, 30.0]));
    assert!(v["length"].as_f64().unwrap() <= v["raw_length"].as_f64().unwrap() + 1e-9);
    let out = readylog(&["plan", &w, "--algo", "rrt"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--algo multirotor"));
}

#[test]
fn huge_bounds_are_bad_input_before_any_planning() {
    // prm, lazyprm and rrtconnect once ran forever here: squared distances overflowed.
    let w = temp(
        "huge.toml",
        "[world]\nmin = [0, 0]\nmax = [1e160, 1e160]\nstart = [1, 1]\ngoal = [9, 9]\n\n\
         [[polygon]]\npoints = [[4, -1], [6, -1], [6, 20], [4, 20]]\n",
    );
    let w = w.to_str().unwrap();
    let algos = [
        "prm",
        "lazyprm",
        "rrtconnect",
        "rrt",
        "rrtstar",
        "visgraph",
        "apf",
        "harmonic",
        "kinorrt",
    ];
    for algo in algos {
        let out = readylog(&["plan", w, "--algo", algo]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{algo}: {err}");
        assert!(
            err.contains("huge.toml:3:7: max must be finite numbers in [-1e6, 1e6]"),
            "{algo}: {err}"
        );
        assert!(
            err.contains("hint: world files hold coordinates"),
            "{algo}: {err}"
        );
    }
    let out = readylog(&["bench", "continuous", w, "--algo", "prm", "--runs", "1"]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn bench_continuous_exits_1_when_no_run_succeeds_and_refuses_zero_runs() {
    // Both once exited 0: a table of NaN for --runs 0, and for runs that all failed.
    let walled = temp(
        "walled.toml",
        "[world]\nmin = [0, 0]\nmax = [10, 10]\nstart = [1, 1]\ngoal = [9, 9]\n\n\
         [[polygon]]\npoints = [[4, -1], [6, -1], [6, 11], [4, 11]]\n",
    );
    let w = walled.to_str().unwrap();
    let out = readylog(&[
        "bench",
        "continuous",
        w,
        "--algo",
        "rrtconnect",
        "--runs",
        "3",
        "--budget",
        "200",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("rrtconnect: none of the 3 runs found a path"),
        "{err}"
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("0 of 3 runs solved") && !text.contains("NaN"),
        "{text}"
    );
    let b = bench_world();
    for (args, want) in [
        (vec!["--runs", "0"], "--runs must be at least 1"),
        (
            vec!["--seed", "18446744073709551615", "--runs", "2"],
            "below 2^64",
        ),
    ] {
        let mut all = vec!["bench", "continuous", b.as_str(), "--algo", "prm"];
        all.extend(args);
        let out = readylog(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{all:?}: {err}");
        assert!(err.contains(want), "{err}");
    }
}
