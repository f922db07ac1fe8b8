//! readylog-world: the continuous-time simulated world the agent programs live in.
//!
//! A world kind (the [`office`] floor, the [`soccer`] field) implements [`model::WorldModel`]
//! in its own terms (names and plain values); [`bind`] turns it into one runtime
//! [`readylog_runtime::Environment`] per robot and steps them all in one deterministic
//! order; [`scenario`] reads the TOML files that say which world, robots and programs.
//!
//! What an embedder uses:
//! - [`scenario::Scenario`]: `load` a TOML scenario, then `run` it, or `prepare` its world
//!   and programs and hand them to [`bind::run`] with [`bind::RunLimits`] and an
//!   [`bind::Observer`] (`()` observes nothing); [`scenario::ScenarioErrors`] lists every
//!   problem of a file at its line and column.
//! - [`bind`]: `run`, `SoloEnv` (one program in a world, as the REPL does), `check` of a
//!   program's `extern` declarations against a world's [`model::WorldSignature`],
//!   `load_program`.
//! - [`model`]: the [`model::WorldModel`] interface, frames and scenes; [`params::SimParams`];
//!   the worlds and their configurations ([`office`], [`soccer`]), the bodies ([`body`]),
//!   the laser ([`sensor`]), the floor map ([`nav::floor`]); [`problem`] (what is wrong with
//!   a configuration, keyed `office.people.speed`) and [`ranges`] (every numeric key's range).
//! - [`render`]: the HTML replay and the SVG snapshot of a run's frames.
//!
//! Everything else (the scheduler, the robots' links, the navigation stack, the worlds'
//! physics and skills) is `pub(crate)`.
//!
//! Running a scenario for two simulated seconds:
//!
//! ```
//! use readylog_world::scenario::Scenario;
//! use std::path::Path;
//!
//! let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/soccer/short.toml");
//! let scenario = Scenario::load(&file).unwrap();
//! assert_eq!(scenario.kind(), "soccer");
//! let outcome = scenario.run(Some(1), Some(2.0), &mut ()).unwrap().unwrap();
//! assert!(outcome.time >= 2.0 - scenario.params.dt);
//! assert_eq!(outcome.ends.len(), scenario.robots.len());
//! ```
//!
//! Stepping a world without programs:
//!
//! ```
//! use readylog_world::scenario::Scenario;
//! use std::path::Path;
//!
//! let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/soccer/short.toml");
//! let scenario = Scenario::load(&file).unwrap();
//! let mut world = scenario.build_world(1).unwrap();
//! assert_eq!(world.robot_names().len(), scenario.robots.len());
//! for _ in 0..10 {
//!     world.step(scenario.params.dt);
//! }
//! assert!(world.time() > 0.0);
//! ```

#![warn(unnameable_types)]

pub(crate) mod arena;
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
pub(crate) mod spans;
