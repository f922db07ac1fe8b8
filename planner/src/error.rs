//! The failure taxonomy shared by every planner (after Nav2's): bad endpoints, no path, budget.

use std::fmt;

/// Which end of a query an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Endpoint {
    /// The start of the query.
    Start,
    /// The goal of the query.
    Goal,
}

impl fmt::Display for Endpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Endpoint::Start => "start",
            Endpoint::Goal => "goal",
        })
    }
}

/// Why a planner returned no path.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanError {
    /// The start or goal lies outside the map or workspace bounds.
    OutsideBounds(Endpoint),
    /// The start or goal is blocked (occupied cell, or in collision for the robot's radius).
    InCollision(Endpoint),
    /// The search space was exhausted: start and goal are not connected.
    NoPath,
    /// The planner used up its budget (iterations, nodes or its own time counter) first.
    BudgetExhausted {
        /// What ran out, in the user's words ("10000 iterations").
        budget: String,
    },
    /// The workspace has numbers no planner can compute with (non-finite, so large that
    /// squared distances overflow, empty bounds, a motion check too fine): what is wrong.
    BadWorkspace(String),
}

impl PlanError {
    /// True for errors caused by the query itself (bad input, exit code 2), false for
    /// failures to find a path (exit code 1).
    #[must_use]
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            PlanError::OutsideBounds(_) | PlanError::InCollision(_) | PlanError::BadWorkspace(_)
        )
    }
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanError::OutsideBounds(e) => write!(f, "the {e} lies outside the map"),
            PlanError::InCollision(e) => write!(f, "the {e} is blocked (in an obstacle)"),
            PlanError::NoPath => f.write_str("no path connects the start and the goal"),
            PlanError::BadWorkspace(why) => write!(f, "the workspace cannot be planned in: {why}"),
            PlanError::BudgetExhausted { budget } => {
                write!(
                    f,
                    "the planner's budget of {budget} ran out before it found a path"
                )
            }
        }
    }
}

impl std::error::Error for PlanError {}
