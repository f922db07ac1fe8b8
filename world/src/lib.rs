//! readylog-world: the continuous-time simulated world the agent programs live in.
//!
//! A world kind (the [`office`] floor, the [`soccer`] field) implements [`model::WorldModel`]
//! in its own terms (names and plain values); [`bind`] turns it into one runtime
//! [`readylog_runtime::Environment`] per robot and steps them all in one deterministic
//! order; [`scenario`] reads the TOML files that say which world, robots and programs.

pub mod arena;
pub mod bind;
pub mod body;
pub mod math;
pub mod model;
pub mod nav;
pub mod office;
pub mod params;
pub mod problem;
pub mod ranges;
pub mod render;
pub mod scenario;
pub mod sensor;
pub mod soccer;
pub mod spans;
