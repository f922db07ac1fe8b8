//! readylog-planner: grid and continuous path planners, smoothing and multi-robot planning.
//!
//! Pure algorithms with no world types: generic free functions over closures where that
//! fits, a flat grid type for speed, and one failure taxonomy ([`PlanError`]).

pub mod continuous;
pub mod error;
pub mod grid;
pub mod math;

pub use error::{Endpoint, PlanError};
