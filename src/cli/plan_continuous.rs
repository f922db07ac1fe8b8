//! `readylog plan WORLD.toml`: plan in a continuous 2D world file with a sampling planner or
//! the visibility graph; optionally shortcut and spline the path; text, JSON or SVG out.

use super::plan::PlanArgs;
use readylog_planner::PlanError;
use readylog_planner::continuous::multirotor::{MultirotorParams, Roadmap3d};
use readylog_planner::continuous::smoothing::{shortcut, spline_path};
use readylog_planner::continuous::world3d::{load_world3d, world_dimension};
use readylog_planner::continuous::{Algorithm, Solution, World2d, load_world};
use readylog_planner::math::{Point2, Point3, length_polyline2, length_polyline3};
use std::fmt::Write as _;
use std::io::Write as _;
use std::process::ExitCode;

/// The spline's sample spacing in world units.
const SPLINE_STEP: f64 = 0.1;
/// The largest curvature a smoothed path may have (1 / minimum turning radius).
const SPLINE_MAX_CURVATURE: f64 = 2.0;

/// Runs `readylog plan` on a world file.
pub fn run(args: &PlanArgs) -> ExitCode {
    if args.from.is_some() || args.to.is_some() {
        return super::bad_input(
            "a world file has its own start and goal; --from and --to are for grid maps",
        );
    }
    // A file that cannot be read is reported by `load_world` below.
    let text = readylog_input::read_text(&args.map, readylog_input::TEXT_LIMIT);
    if text.is_ok_and(|t| world_dimension(&t) == 3) {
        return run_3d(args);
    }
    let world = match load_world(&args.map) {
        Ok(w) => w,
        Err(e) => return super::bad_input(e),
    };
    let Some(algo) = Algorithm::from_name(&args.algo) else {
        let names: Vec<&str> = Algorithm::ALL.iter().map(|a| a.name()).collect();
        return super::bad_input(format!(
            "unknown continuous algorithm `{}`; choose one of {}",
            args.algo,
            names.join(", ")
        ));
    };
    let sol = match algo.plan(&world, args.seed, args.budget) {
        Ok(s) => s,
        Err(e) if e.is_bad_input() => {
            return super::bad_input(format!("{}: {e}", args.map.display()));
        }
        Err(PlanError::NoPath) if algo == Algorithm::Apf => {
            return super::failed(
                "apf: the field descent stopped in a local minimum (potential fields are incomplete; try harmonic)",
            );
        }
        Err(e) => return super::failed(format!("{}: {e}", algo.name())),
    };
    let smoothed = args.smooth.then(|| smooth(&world, &sol, args.seed));
    if let Some(svg) = &args.svg {
        let drawn = smoothed.as_ref().map_or(&sol.path, |s| &s.path);
        if let Err(e) = std::fs::write(svg, render_svg(&world, &sol.path, drawn)) {
            return super::failed(format!("cannot write {}: {e}", svg.display()));
        }
    }
    if args.json {
        println!("{}", to_json(algo, &sol, smoothed.as_ref()));
    } else {
        print_text(algo, &sol, smoothed.as_ref());
    }
    ExitCode::SUCCESS
}

/// Plans in a 3D world with the lazy multirotor roadmap (`--algo multirotor`); `--budget`
/// is the number of roadmap vertices (default 3 000).
fn run_3d(args: &PlanArgs) -> ExitCode {
    let world = match load_world3d(&args.map) {
        Ok(w) => w,
        Err(e) => return super::bad_input(e),
    };
    if args.algo != "multirotor" {
        return super::bad_input(format!(
            "3D worlds are planned with --algo multirotor, not `{}`",
            args.algo
        ));
    }
    if args.svg.is_some() {
        return super::bad_input("--svg draws 2D worlds only");
    }
    let defaults = MultirotorParams::default();
    let samples = args.budget.map_or(defaults.samples, |b| {
        usize::try_from(b).unwrap_or(usize::MAX)
    });
    let params = MultirotorParams {
        seed: args.seed,
        samples,
        ..defaults
    };
    let ws = &world.workspace;
    let mut map = Roadmap3d::build(ws, &params);
    let path = match map.query(ws, world.start, world.goal) {
        Ok(p) => p,
        Err(e) if e.is_bad_input() => {
            return super::bad_input(format!("{}: {e}", args.map.display()));
        }
        Err(e) => return super::failed(format!("multirotor: {e}")),
    };
    let pts = |p: &[Point3]| {
        serde_json::Value::Array(
            p.iter()
                .map(|q| serde_json::json!([q.x, q.y, q.z]))
                .collect(),
        )
    };
    if args.json {
        let v = serde_json::json!({
            "algo": "multirotor",
            "length": path.length(),
            "raw_length": length_polyline3(&path.raw),
            "path": pts(&path.shortened),
            "raw_path": pts(&path.raw),
            "searches": path.searches,
            "vertices": map.len(),
            "checks": ws.checks(),
        });
        println!("{v}");
        return ExitCode::SUCCESS;
    }
    let mut out = std::io::stdout().lock();
    let _ = writeln!(
        out,
        "multirotor: path of {} waypoints, length {:.4} (roadmap path {:.4}), {} searches, {} checks",
        path.shortened.len(),
        path.length(),
        length_polyline3(&path.raw),
        path.searches,
        ws.checks()
    );
    for q in &path.shortened {
        let _ = writeln!(out, "{:.4},{:.4},{:.4}", q.x, q.y, q.z);
    }
    ExitCode::SUCCESS
}

/// A smoothed path and how it was made.
struct Smooth {
    path: Vec<Point2>,
    shortcut_length: f64,
    spline: Result<(), String>,
}

fn smooth(w: &World2d, sol: &Solution, seed: u64) -> Smooth {
    let cut = shortcut(&w.workspace, &sol.path, seed);
    let shortcut_length = length_polyline2(&cut.path);
    match spline_path(
        &w.workspace,
        &cut.path,
        SPLINE_STEP,
        SPLINE_MAX_CURVATURE,
        6,
    ) {
        Ok(s) => Smooth {
            path: s.path,
            shortcut_length,
            spline: Ok(()),
        },
        Err(e) => Smooth {
            path: cut.path,
            shortcut_length,
            spline: Err(e.to_string()),
        },
    }
}

fn print_text(algo: Algorithm, sol: &Solution, sm: Option<&Smooth>) {
    // Written to a locked handle, ignoring errors: a closed pipe (`| head`) is not a bug.
    let mut out = std::io::stdout().lock();
    let st = &sol.stats;
    let _ = writeln!(
        out,
        "{}: path of {} waypoints, length {:.4}",
        algo.name(),
        sol.path.len(),
        sol.length()
    );
    let _ = writeln!(
        out,
        "  iterations {}, vertices {}, state checks {}, motion checks {}",
        st.iterations, st.vertices, st.checks.points, st.checks.motions
    );
    if let Some(s) = sm {
        let _ = writeln!(out, "  shortcut length {:.4}", s.shortcut_length);
        let _ = match &s.spline {
            Ok(()) => writeln!(
                out,
                "  spline: {} samples, length {:.4}",
                s.path.len(),
                length_polyline2(&s.path)
            ),
            Err(e) => writeln!(out, "  spline refused ({e}); keeping the shortcut path"),
        };
    }
    for p in sm.map_or(&sol.path, |s| &s.path) {
        let _ = writeln!(out, "{:.4},{:.4}", p.x, p.y);
    }
}

fn points_json(path: &[Point2]) -> serde_json::Value {
    serde_json::Value::Array(path.iter().map(|p| serde_json::json!([p.x, p.y])).collect())
}

fn to_json(algo: Algorithm, sol: &Solution, sm: Option<&Smooth>) -> serde_json::Value {
    let st = &sol.stats;
    let mut v = serde_json::json!({
        "algo": algo.name(),
        "length": sol.length(),
        "path": points_json(&sol.path),
        "iterations": st.iterations,
        "vertices": st.vertices,
        "state_checks": st.checks.points,
        "motion_checks": st.checks.motions,
    });
    if let Some(s) = sm {
        v["smoothed"] = serde_json::json!({
            "shortcut_length": s.shortcut_length,
            "spline": s.spline.is_ok(),
            "spline_error": s.spline.as_ref().err(),
            "length": length_polyline2(&s.path),
            "path": points_json(&s.path),
        });
    }
    v
}

fn render_svg(w: &World2d, raw: &[Point2], drawn: &[Point2]) -> String {
    let ws = &w.workspace;
    let (width, height) = (ws.max.x - ws.min.x, ws.max.y - ws.min.y);
    let scale = 800.0 / width.max(height);
    let tx = |p: &Point2| ((p.x - ws.min.x) * scale, (ws.max.y - p.y) * scale);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0}\" height=\"{:.0}\">",
        width * scale,
        height * scale
    );
    let _ = writeln!(
        s,
        "<rect width=\"100%\" height=\"100%\" fill=\"white\" stroke=\"black\"/>"
    );
    for c in &ws.circles {
        let (x, y) = tx(&c.center);
        let _ = writeln!(
            s,
            "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{:.2}\" fill=\"#555\"/>",
            c.radius * scale
        );
    }
    for p in &ws.polygons {
        let pts: Vec<String> = p
            .vertices()
            .iter()
            .map(|v| {
                let (x, y) = tx(v);
                format!("{x:.2},{y:.2}")
            })
            .collect();
        let _ = writeln!(s, "<polygon points=\"{}\" fill=\"#555\"/>", pts.join(" "));
    }
    for (path, colour, wdt) in [(raw, "#e08", 1.0), (drawn, "#08f", 2.0)] {
        let pts: Vec<String> = path
            .iter()
            .map(|v| {
                let (x, y) = tx(v);
                format!("{x:.2},{y:.2}")
            })
            .collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"{wdt}\"/>",
            pts.join(" ")
        );
    }
    for (p, colour) in [(&w.start, "green"), (&w.goal, "red")] {
        let (x, y) = tx(p);
        let _ = writeln!(
            s,
            "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"4\" fill=\"{colour}\"/>"
        );
    }
    s.push_str("</svg>\n");
    s
}
