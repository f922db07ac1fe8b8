//! Continuous planning: workspaces, the world file, nearest neighbours, sampling planners,
//! the visibility graph, potential fields, kinodynamic RRT and path smoothing.

pub mod algorithm;
pub mod apf;
pub mod broadphase;
pub mod harmonic;
pub mod kdtree;
pub mod kinorrt;
pub mod lazy_prm;
pub mod multi;
pub mod multirotor;
pub mod prm;
pub mod rrt;
pub mod rrt_connect;
pub mod rrt_star;
pub mod sampling;
pub mod sanity;
pub mod smoothing;
pub mod visgraph;
pub mod workspace2d;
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
