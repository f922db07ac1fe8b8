//! readylog-planner: grid and continuous path planners, smoothing and multi-robot planning.
//!
//! Pure algorithms with no world types: generic free functions over closures where that
//! fits, a flat grid type for speed, and one failure taxonomy ([`PlanError`]).
//!
//! What an embedder uses: [`grid`] (the padded [`grid::Grid`], the Moving AI loaders, one
//! function per planner and [`grid::plan`] to run one by name), [`continuous`] (workspaces
//! and world files, one `plan_*` function per planner and [`continuous::Algorithm`] to run
//! one by name, smoothing, the 3D multirotor roadmap, multi-robot planning), [`math`] (the
//! shared nalgebra and parry types) and [`PlanError`]. Everything else is internal.
//!
//! ```
//! use readylog_planner::continuous::{Algorithm, parse_world};
//!
//! let text = "[world]\nmin = [0.0, 0.0]\nmax = [10.0, 10.0]\nrobot_radius = 0.0\n\
//!     resolution = 0.1\nstart = [1.0, 5.0]\ngoal = [9.0, 5.0]\n\
//!     [[circle]]\ncenter = [5.0, 5.0]\nradius = 2.0\n";
//! let world = parse_world(text, "doc.toml").unwrap();
//! let sol = Algorithm::RrtConnect.plan(&world, 7, None).unwrap();
//! assert_eq!(sol.path.first(), Some(&world.start));
//! assert_eq!(sol.path.last(), Some(&world.goal));
//! assert!(sol.length() > 8.0); // around the circle, never through it
//! ```

pub mod continuous;
mod error;
pub mod grid;
pub mod math;

pub use error::{Endpoint, PlanError};
