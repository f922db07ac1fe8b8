//! readylog-world: the continuous-time simulated world the agent programs live in.
//!
//! A world kind (the [`office`] floor, the [`soccer`] field) implements [`model::WorldModel`]
//! in its own terms (names and plain values); [`bind`] turns it into one runtime
//! [`readylog_runtime::Environment`] per robot and steps them all in one deterministic
//! order; [`scenario`] reads the TOML files that say which world, robots and programs.
//!
//! What an embedder uses: [`scenario::Scenario`] (`load`, `build_world`, `prepare`, `run`),
//! [`bind`] (`run` with its limits and observers, `SoloEnv` for one program in a world,
//! `check` of a program's `extern` declarations), [`model`] (the [`model::WorldModel`]
//! interface, frames and scenes), [`params::SimParams`], the worlds' configurations
//! ([`office`], [`soccer`]) and [`render`] (HTML replay, SVG).
//!
//! ```
//! use readylog_world::scenario::Scenario;
//! use std::path::Path;
//!
//! let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/soccer/short.toml");
//! let scenario = Scenario::load(&file).unwrap();
//! assert_eq!(scenario.kind(), "soccer");
//! let mut world = scenario.build_world(1).unwrap();
//! assert_eq!(world.robot_names().len(), scenario.robots.len());
//! for _ in 0..10 {
//!     world.step(scenario.params.dt);
//! }
//! assert!(world.time() > 0.0);
//! ```

pub(crate) mod arena;
pub mod bind;
pub mod body;
pub mod math;
pub mod model;
pub mod nav;
pub mod office;
pub mod params;
pub(crate) mod problem;
pub mod ranges;
pub mod render;
pub mod scenario;
pub mod sensor;
pub mod soccer;
pub(crate) mod spans;
