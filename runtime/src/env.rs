//! The Environment trait: the engine's only door to a world.

use crate::error::RunError;
use crate::ir::{ActionId, FluentId, Program};
use crate::state::State;
use crate::value::Value;
use std::sync::Arc;

/// An action the engine asks the environment to do, or an event it reports.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionCall {
    /// The action.
    pub action: ActionId,
    /// Its arguments.
    pub args: Arc<[Value]>,
}

/// What an environment reports while time advances.
#[derive(Clone, Debug, PartialEq)]
pub enum Report {
    /// The action in flight completed, with the outcome that happened (by name) and, for a
    /// sensing action, the sensed value.
    Done {
        /// The outcome's name, for stochastic actions.
        outcome: Option<String>,
        /// The sensed value, for sensing actions.
        sensed: Option<Value>,
    },
    /// An exogenous action happened.
    Exog(ActionCall),
    /// A sensed fluent instance has a new value.
    Sensed(FluentId, Vec<Value>, Value),
}

/// What an environment offers, so a program can be checked against it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Signature {
    /// Actions it executes: name and parameter type names.
    pub actions: Vec<(String, Vec<String>)>,
    /// Fluents it senses: name, parameter type names, value type name.
    pub sensed: Vec<(String, Vec<String>, String)>,
    /// Functions it provides: name, parameter type names, result type name.
    pub functions: Vec<(String, Vec<String>, String)>,
}

/// A world the engine acts in. Time is the environment's simulated time.
pub trait Environment {
    /// What the environment offers.
    fn signature(&self) -> Signature;
    /// The current simulated time.
    fn now(&self) -> f64;
    /// Where in the program the next action started comes from (`file:line`), for worlds that
    /// show it; called just before [`Environment::start`]. Does nothing by default.
    fn position(&mut self, _at: &str) {}
    /// Starts an action; `state` is the engine's view (models may be evaluated in it).
    fn start(&mut self, prog: &Program, state: &State, call: &ActionCall) -> Result<(), RunError>;
    /// Advances time until the action in flight completes, an exogenous event happens, or
    /// time `until` (when given) is reached; returns what happened (possibly nothing).
    /// `state` is the engine's view now, with the effects of every completed action applied
    /// (a world reads the robot's `shared fluent` assignments from it).
    fn advance(
        &mut self,
        prog: &Program,
        state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError>;
    /// Stops the action in flight without its effects.
    fn halt(&mut self) -> Result<(), RunError>;
    /// When the next exogenous event is due: `Some(t)` when known, `Some(f64::INFINITY)`
    /// when events may come at any time (an open world: a robot, a simulator), `None` when
    /// no event will ever come (then a blocked program is stuck).
    fn next_event(&self) -> Option<f64>;
}
