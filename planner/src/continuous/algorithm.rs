//! The continuous planners by name, as the command line and benchmarks choose them.

use super::apf::{ApfParams, plan_apf};
use super::harmonic::{HarmonicParams, plan_harmonic};
use super::kinorrt::{KinoParams, Model, plan_kino_rrt};
use super::sampling::{PlanStats, SamplingParams, Solution};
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
    /// Attractive/repulsive potential field descent (budget in steps; incomplete).
    Apf,
    /// Harmonic potential on a grid (budget in relaxation sweeps).
    Harmonic,
    /// Kinodynamic RRT for a double integrator starting at rest, speed and acceleration
    /// bounded by a twentieth of the workspace's longer side (per second, per second squared).
    KinoRrt,
}

impl Algorithm {
    /// Every algorithm, in the order the command line lists them.
    pub const ALL: [Algorithm; 9] = [
        Algorithm::Prm,
        Algorithm::LazyPrm,
        Algorithm::Rrt,
        Algorithm::RrtConnect,
        Algorithm::RrtStar,
        Algorithm::VisGraph,
        Algorithm::Apf,
        Algorithm::Harmonic,
        Algorithm::KinoRrt,
    ];

    /// The algorithm with this command-line name (`prm`, `lazyprm`, `rrt`, `rrtconnect`,
    /// `rrtstar`, `visgraph`, `apf`, `harmonic`, `kinorrt`).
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
            Algorithm::Apf => "apf",
            Algorithm::Harmonic => "harmonic",
            Algorithm::KinoRrt => "kinorrt",
        }
    }

    /// The default budget in the planner's own unit: 5 000 iterations for RRT* (which spends
    /// all of it), 100 000 iterations for the other sampling planners (which stop at their
    /// first solution), 20 000 steps for the field descent, 50 000 sweeps for the harmonic
    /// potential, 20 000 iterations for the kinodynamic RRT.
    #[must_use]
    pub(crate) fn default_budget(self) -> u64 {
        match self {
            Algorithm::RrtStar => 5_000,
            Algorithm::Apf => ApfParams::default().budget,
            Algorithm::Harmonic => HarmonicParams::default().budget,
            Algorithm::KinoRrt => KinoParams::default().budget,
            _ => 100_000,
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
            Algorithm::Apf => plan_apf(
                ws,
                s,
                g,
                &ApfParams {
                    budget: p.budget,
                    ..ApfParams::default()
                },
            ),
            Algorithm::Harmonic => {
                // Cells of 0.25, or coarser so the grid has at most 200 cells a side.
                let side = (ws.max.x - ws.min.x).max(ws.max.y - ws.min.y);
                let cell = HarmonicParams::default().cell.max(side / 200.0);
                let hp = HarmonicParams {
                    cell,
                    budget: p.budget,
                    ..HarmonicParams::default()
                };
                plan_harmonic(ws, s, g, &hp)
            }
            Algorithm::KinoRrt => {
                let side = (ws.max.x - ws.min.x).max(ws.max.y - ws.min.y);
                let model = Model::DoubleIntegrator {
                    v_max: side / 20.0,
                    a_max: side / 20.0,
                };
                let kp = KinoParams {
                    seed,
                    budget: p.budget,
                    ..KinoParams::default()
                };
                let plan = plan_kino_rrt(ws, &model, s, g, &kp)?;
                // The states' positions: the path ends within the goal tolerance of the goal.
                let path = plan.path();
                let stats = PlanStats {
                    iterations: plan.iterations,
                    first_solution: plan.iterations,
                    checks: plan.checks,
                    vertices: plan.states.len(),
                };
                Ok(Solution { path, stats })
            }
        }
    }
}
