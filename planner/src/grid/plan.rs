//! One entry point for all grid planners, chosen by name: what the command line uses.

use super::aco::{AcoParams, aco};
use super::dstar_lite::DStarLite;
use super::map::{Cell, Grid};
use super::search::{GridPath, SearchSpace};
use crate::error::PlanError;

/// The grid planners by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algo {
    /// [`super::astar()`].
    Astar,
    /// [`super::dijkstra()`].
    Dijkstra,
    /// [`super::jps()`].
    Jps,
    /// [`super::theta_star`] (any-angle).
    Theta,
    /// [`DStarLite`] (its first plan).
    DStar,
    /// [`super::fmm()`] (any-angle, approximate).
    Fmm,
    /// [`super::aco()`] (any-angle after string pulling, approximate, seeded).
    Aco,
}

impl Algo {
    /// Every planner, in the order the command line lists them.
    pub const ALL: [Algo; 7] = [
        Algo::Astar,
        Algo::Dijkstra,
        Algo::Jps,
        Algo::Theta,
        Algo::DStar,
        Algo::Fmm,
        Algo::Aco,
    ];

    /// The command-line name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Algo::Astar => "astar",
            Algo::Dijkstra => "dijkstra",
            Algo::Jps => "jps",
            Algo::Theta => "theta",
            Algo::DStar => "dstar",
            Algo::Fmm => "fmm",
            Algo::Aco => "aco",
        }
    }

    /// The planner of a command-line name.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Algo> {
        Algo::ALL.into_iter().find(|a| a.name() == name)
    }

    /// True for planners whose paths are waypoints in line of sight rather than
    /// 8-connected moves, and may be shorter than the 8-connected optimum.
    #[must_use]
    pub fn is_any_angle(self) -> bool {
        matches!(self, Algo::Theta | Algo::Fmm | Algo::Aco)
    }

    /// True for planners guaranteed to find the optimal 8-connected path.
    #[must_use]
    pub fn is_optimal(self) -> bool {
        matches!(self, Algo::Astar | Algo::Dijkstra | Algo::Jps | Algo::DStar)
    }
}

/// Options shared by the planners.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlanOptions {
    /// Expansion budget (ant steps for ACO); default none.
    pub budget: Option<u64>,
    /// Seed for ACO; default 0 (the command line passes its `--seed`).
    pub seed: u64,
}

/// A path and, for pictures, the cells the planner expanded.
#[derive(Clone, Debug, PartialEq)]
pub struct Planned {
    /// The path.
    pub path: GridPath,
    /// Expanded (or, for ACO, visited) cells; empty unless asked for.
    pub expanded: Vec<Cell>,
}

/// Runs `algo` from `start` to `goal`; with `record`, also lists the expanded cells.
///
/// # Errors
/// Whatever the planner reports: bad endpoints, no path, budget exhausted.
pub fn plan(
    algo: Algo,
    grid: &Grid,
    space: &mut SearchSpace,
    start: Cell,
    goal: Cell,
    options: PlanOptions,
    record: bool,
) -> Result<Planned, PlanError> {
    let budget = options.budget;
    let path = match algo {
        Algo::Astar => super::astar(grid, space, start, goal, budget)?,
        Algo::Dijkstra => super::dijkstra(grid, space, start, goal, budget)?,
        Algo::Jps => super::jps(grid, space, start, goal, budget)?,
        Algo::Theta => super::theta_star(grid, space, start, goal, budget)?,
        Algo::Fmm => super::fmm(grid, space, start, goal, budget)?,
        Algo::Aco => {
            let params = AcoParams {
                seed: options.seed,
                ..AcoParams::default()
            };
            aco(grid, space, start, goal, &params, budget)?
        }
        Algo::DStar => {
            let mut d = DStarLite::new(grid, start, goal)?;
            let path = d.plan(budget)?;
            let expanded = if record {
                d.expanded_cells()
            } else {
                Vec::new()
            };
            return Ok(Planned { path, expanded });
        }
    };
    let expanded = if record {
        space.expanded_cells(grid)
    } else {
        Vec::new()
    };
    Ok(Planned { path, expanded })
}
