//! `readylog plan MAP.map`: one query on a Moving AI grid map with any grid planner; text,
//! JSON, and an SVG of the map, the expanded cells and the path.

use readylog_planner::grid::{self, Algo, Cell, Grid, PlanOptions, Planned, SearchSpace};
use std::fmt::Write as _;
use std::process::ExitCode;
use std::time::Instant;

/// Parses `X,Y` into a cell; the message names the flag.
pub(super) fn parse_cell(flag: &str, text: Option<&str>) -> Result<Cell, String> {
    let text = text.ok_or_else(|| format!("a grid map needs `--{flag} X,Y`"))?;
    let bad =
        || format!("`--{flag} {text}`: expected two whole numbers X,Y (column, row), like 3,7");
    let (x, y) = text.split_once(',').ok_or_else(bad)?;
    Ok((
        x.trim().parse().map_err(|_| bad())?,
        y.trim().parse().map_err(|_| bad())?,
    ))
}

/// Runs `readylog plan` on a grid map.
pub fn run(args: &super::plan::PlanArgs) -> ExitCode {
    let name = args.algo.as_deref().unwrap_or("astar");
    let Some(algo) = Algo::from_name(name) else {
        let names: Vec<&str> = Algo::ALL.iter().map(|a| a.name()).collect();
        return super::bad_input(format!(
            "unknown grid planner `{name}`; choose one of {}",
            names.join(", ")
        ));
    };
    let (start, goal) = match (
        parse_cell("from", args.from.as_deref()),
        parse_cell("to", args.to.as_deref()),
    ) {
        (Ok(s), Ok(g)) => (s, g),
        (Err(e), _) | (_, Err(e)) => return super::bad_input(e),
    };
    let grid = match grid::load_map(&args.map) {
        Ok(g) => g,
        Err(e) => return super::bad_input(e),
    };
    let options = PlanOptions {
        budget: args.budget,
        seed: args.seed,
    };
    let mut space = SearchSpace::new();
    let clock = Instant::now();
    let result = grid::plan(
        algo,
        &grid,
        &mut space,
        start,
        goal,
        options,
        args.svg.is_some(),
    );
    let micros = clock.elapsed().as_secs_f64() * 1e6;
    let planned = match result {
        Ok(p) => p,
        Err(e) if e.is_bad_input() => {
            return super::bad_input(format!(
                "{}: {e} ({:?} -> {:?})",
                args.map.display(),
                start,
                goal
            ));
        }
        Err(e) => return super::failed(format!("{}: {e}", args.map.display())),
    };
    // --smooth: string pulling, then corner cutting that keeps at least one cell of
    // clearance (or the clearance the path already had).
    let smoothed = args.smooth.then(|| {
        let pulled = grid::string_pull(&grid, &planned.path.cells);
        grid::smooth(&grid, &grid::centres(&pulled), 1.0, 4)
    });
    if let Some(out) = &args.svg {
        let picture = svg(&grid, &planned, smoothed.as_deref(), start, goal);
        if let Err(e) = std::fs::write(out, picture) {
            return super::failed(format!("cannot write {}: {e}", out.display()));
        }
    }
    let p = &planned.path;
    if args.json {
        let cells: Vec<[u32; 2]> = p.cells.iter().map(|&(x, y)| [x, y]).collect();
        let mut v = serde_json::json!({
            "map": args.map.display().to_string(),
            "algo": algo.name(),
            "from": [start.0, start.1],
            "to": [goal.0, goal.1],
            "cost": p.length,
            "length": p.length,
            "expansions": p.expansions,
            "time_us": micros,
            "path": cells,
        });
        if let Some(sm) = &smoothed {
            v["smoothed_length"] = serde_json::json!(grid::polyline_length(sm));
            let points: Vec<[f64; 2]> = sm.iter().map(|&(x, y)| [x, y]).collect();
            v["smoothed"] = serde_json::json!(points);
        }
        println!("{v}");
    } else {
        let kind = if algo.is_any_angle() {
            "waypoints"
        } else {
            "cells"
        };
        println!(
            "{} {:?} -> {:?} on {}",
            algo.name(),
            start,
            goal,
            args.map.display()
        );
        println!("cost:       {:.6}", p.length);
        println!("length:     {:.6} ({} {kind})", p.length, p.cells.len());
        println!("expansions: {}", p.expansions);
        println!("time:       {micros:.1} us");
        if let Some(sm) = &smoothed {
            println!(
                "smoothed:   {:.6} ({} points, cell units)",
                grid::polyline_length(sm),
                sm.len()
            );
        }
    }
    ExitCode::SUCCESS
}

/// A horizontal run of cells: `(x, y, length)`.
type Run = (u32, u32, u32);

/// Horizontal runs of cells (in row-major order).
fn runs(width: u32, height: u32, mut on: impl FnMut(Cell) -> bool) -> Vec<Run> {
    let mut out = Vec::new();
    for y in 0..height {
        let mut x = 0;
        while x < width {
            if on((x, y)) {
                let x0 = x;
                while x < width && on((x, y)) {
                    x += 1;
                }
                out.push((x0, y, x - x0));
            } else {
                x += 1;
            }
        }
    }
    out
}

/// An SVG in cell units: blocked cells dark, expanded cells pale blue, the path red, the
/// smoothed path (if any) purple.
fn svg(
    grid: &Grid,
    planned: &Planned,
    smoothed: Option<&[(f64, f64)]>,
    start: Cell,
    goal: Cell,
) -> String {
    let (w, h) = (grid.width(), grid.height());
    let scale = (1024.0 / f64::from(w.max(h))).clamp(1.0, 24.0);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{:.0}" viewBox="0 0 {w} {h}" shape-rendering="crispEdges">"#,
        f64::from(w) * scale,
        f64::from(h) * scale
    );
    let _ = writeln!(s, r##"<rect width="{w}" height="{h}" fill="#ffffff"/>"##);
    let mut expanded = vec![false; (w * h) as usize];
    for &(x, y) in &planned.expanded {
        expanded[(y * w + x) as usize] = true;
    }
    let layers: [(&str, Vec<Run>); 2] = [
        (
            "#cfe3ff",
            runs(w, h, |(x, y)| expanded[(y * w + x) as usize]),
        ),
        ("#333333", runs(w, h, |c| !grid.is_free(c))),
    ];
    for (colour, rects) in layers {
        let _ = writeln!(s, r#"<g fill="{colour}">"#);
        for (x, y, len) in rects {
            let _ = writeln!(s, r#"<rect x="{x}" y="{y}" width="{len}" height="1"/>"#);
        }
        s.push_str("</g>\n");
    }
    let points: Vec<String> = planned
        .path
        .cells
        .iter()
        .map(|&(x, y)| format!("{}.5,{}.5", x, y))
        .collect();
    let stroke = (f64::from(w.max(h)) / 300.0).max(0.25);
    let _ = writeln!(
        s,
        r##"<polyline points="{}" fill="none" stroke="#d62728" stroke-width="{stroke:.2}" stroke-linejoin="round"/>"##,
        points.join(" ")
    );
    if let Some(sm) = smoothed {
        let points: Vec<String> = sm.iter().map(|(x, y)| format!("{x:.3},{y:.3}")).collect();
        let _ = writeln!(
            s,
            r##"<polyline points="{}" fill="none" stroke="#9467bd" stroke-width="{stroke:.2}"/>"##,
            points.join(" ")
        );
    }
    for ((x, y), colour) in [(start, "#2ca02c"), (goal, "#ff7f0e")] {
        let _ = writeln!(
            s,
            r#"<circle cx="{x}.5" cy="{y}.5" r="{:.2}" fill="{colour}"/>"#,
            stroke * 2.0
        );
    }
    s.push_str("</svg>\n");
    s
}
