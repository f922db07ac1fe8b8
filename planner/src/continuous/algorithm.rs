//! The continuous planners by name, as the command line and benchmarks choose them.

use super::sampling::{SamplingParams, Solution};
use super::visgraph::{VisGraphParams, plan_visgraph};
use super::world::World2d;
use super::{plan_lazy_prm, plan_prm, plan_rrt, plan_rrt_connect, plan_rrt_star};
use crate::error::PlanError;

/// A continuous 2D planner.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// Probabilistic roadmap, k-nearest, A*.
    Prm,
    /// Lazy probabilistic roadmap.
    LazyPrm,
    /// Rapidly-exploring random tree.
    Rrt,
    /// Bidirectional RRT-Connect.
    RrtConnect,
    /// Anytime RRT*; runs its whole budget.
    RrtStar,
    /// Reduced visibility graph (no randomness, no budget).
    VisGraph,
}

impl Algorithm {
    /// Every algorithm, in the order the command line lists them.
    pub const ALL: [Algorithm; 6] = [
        Algorithm::Prm,
        Algorithm::LazyPrm,
        Algorithm::Rrt,
        Algorithm::RrtConnect,
        Algorithm::RrtStar,
        Algorithm::VisGraph,
    ];

    /// The algorithm with this command-line name (`prm`, `lazyprm`, `rrt`, `rrtconnect`,
    /// `rrtstar`, `visgraph`).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }

    /// The command-line name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Prm => "prm",
            Algorithm::LazyPrm => "lazyprm",
            Algorithm::Rrt => "rrt",
            Algorithm::RrtConnect => "rrtconnect",
            Algorithm::RrtStar => "rrtstar",
            Algorithm::VisGraph => "visgraph",
        }
    }

    /// The default budget in iterations: 5 000 for RRT* (which spends all of it), 100 000 for
    /// the others (which stop at their first solution).
    #[must_use]
    pub fn default_budget(self) -> u64 {
        if self == Algorithm::RrtStar {
            5_000
        } else {
            100_000
        }
    }

    /// Plans the world's query with this algorithm.
    pub fn plan(self, w: &World2d, seed: u64, budget: Option<u64>) -> Result<Solution, PlanError> {
        let p = SamplingParams::new(seed, budget.unwrap_or(self.default_budget()));
        let (ws, s, g) = (&w.workspace, w.start, w.goal);
        match self {
            Algorithm::Prm => plan_prm(ws, s, g, &p),
            Algorithm::LazyPrm => plan_lazy_prm(ws, s, g, &p),
            Algorithm::Rrt => plan_rrt(ws, s, g, &p),
            Algorithm::RrtConnect => plan_rrt_connect(ws, s, g, &p),
            Algorithm::RrtStar => plan_rrt_star(ws, s, g, &p),
            Algorithm::VisGraph => plan_visgraph(ws, s, g, &VisGraphParams::default()),
        }
    }
}
