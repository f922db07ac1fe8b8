//! `readylog plan`: plan one path on a grid map (`.map`) or a continuous world (`.toml`).

use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `readylog plan`.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// A Moving AI grid map (`.map`) or a continuous planning world (`.toml`).
    pub map: PathBuf,
    /// Start cell as X,Y (column, row) for grid maps; continuous worlds take theirs from the file.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true)]
    pub from: Option<String>,
    /// Goal cell as X,Y (column, row) for grid maps; continuous worlds take theirs from the file.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true)]
    pub to: Option<String>,
    /// The algorithm. Grid: astar (the default), dijkstra, jps, theta, dstar, fmm, aco.
    /// Continuous: prm, lazyprm, rrt, rrtconnect (the default), rrtstar, visgraph, apf,
    /// harmonic, kinorrt. 3D worlds: multirotor (the default and only one).
    #[arg(long)]
    pub algo: Option<String>,
    /// Seed for randomised planners (aco and the sampling planners).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Budget for the planner (iterations or nodes; the planner documents its unit).
    #[arg(long)]
    pub budget: Option<u64>,
    /// Smooth the path after planning (continuous worlds).
    #[arg(long)]
    pub smooth: bool,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write an SVG picture of the map, the path and the expanded cells.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// Runs `readylog plan`, choosing the grid or continuous planner by the file's extension.
pub fn run(args: &PlanArgs) -> ExitCode {
    let is_world = super::kind::is_toml(&args.map);
    if is_world {
        super::plan_continuous::run(args)
    } else {
        super::plan_grid::run(args)
    }
}
