//! Continuous planning: workspaces, the world file, nearest neighbours, sampling planners,
//! the visibility graph, potential fields, kinodynamic RRT and path smoothing.

pub(crate) mod algorithm;
pub mod apf;
pub(crate) mod broadphase;
pub mod harmonic;
pub(crate) mod kdtree;
pub mod kinorrt;
pub(crate) mod lazy_prm;
pub mod multi;
pub mod multirotor;
pub(crate) mod prm;
pub(crate) mod rrt;
pub(crate) mod rrt_connect;
pub(crate) mod rrt_star;
pub(crate) mod sampling;
pub(crate) mod sanity;
pub mod smoothing;
pub(crate) mod visgraph;
pub(crate) mod workspace2d;
pub mod workspace3d;
pub mod world;
pub mod world3d;

pub use algorithm::Algorithm;
pub use apf::{ApfParams, plan_apf};
pub use harmonic::{HarmonicParams, plan_harmonic};
pub use kinorrt::{KinoParams, Model, plan_kino_rrt};
pub use lazy_prm::plan_lazy_prm;
pub use prm::plan_prm;
pub use rrt::plan_rrt;
pub use rrt_connect::plan_rrt_connect;
pub use rrt_star::{plan_rrt_star, plan_rrt_star_observed};
pub use sampling::{PlanStats, SamplingParams, Solution};
pub use visgraph::{VisGraphParams, plan_visgraph};
pub use workspace2d::{CheckCounts, Checker, Circle, MotionCheck, Polygon, Workspace2d};
pub use world::{World2d, WorldError, load_world, parse_world};
