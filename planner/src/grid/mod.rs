//! Grid path planning: the padded grid type, Moving AI loaders, occupancy from geometry,
//! and the 8-connected and any-angle planners over it.
//!
//! Moves are 8-connected with costs 1 and sqrt 2 and no corner cutting (a diagonal move
//! needs both orthogonal neighbours free) unless a planner says otherwise. Costs follow
//! one ordering policy, fixed point ([`Cost`]). Every planner checks its endpoints first
//! and reports "no path" as a [`crate::PlanError`], never a panic.
//!
//! ```
//! use readylog_planner::grid::{self, SearchSpace};
//!
//! let map = "type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n";
//! let g = grid::parse_map(map, "example.map").unwrap();
//! let mut space = SearchSpace::new();
//! let path = grid::astar(&g, &mut space, (0, 1), (3, 1), None).unwrap();
//! // No corner cutting: around the wall by five straight moves, no diagonal shortcut.
//! assert_eq!(path.length, 5.0);
//! let jps = grid::jps(&g, &mut space, (0, 1), (3, 1), None).unwrap();
//! assert_eq!(jps.length, path.length);
//! assert!(grid::check_grid_path(&g, &jps.cells, (0, 1), (3, 1)).is_ok());
//! ```

pub(crate) mod aco;
pub(crate) mod astar;
pub mod baseline;
mod bits;
pub(crate) mod bucket;
pub(crate) mod cost;
pub(crate) mod dijkstra;
pub(crate) mod dstar_lite;
pub(crate) mod fmm;
pub(crate) mod jps;
mod jump;
pub(crate) mod map;
pub(crate) mod movingai;
pub(crate) mod occupancy;
mod octile;
pub(crate) mod path;
pub(crate) mod plan;
pub(crate) mod search;
pub(crate) mod smooth;
pub(crate) mod theta;

pub use aco::{AcoParams, aco};
pub use astar::{astar, astar_with_costs};
pub use cost::{Cost, SCALE, cost_of_len, len_of_cost};
pub use dijkstra::{DistanceField, dijkstra, distance_field};
pub use dstar_lite::DStarLite;
pub use fmm::{eikonal_field, fmm};
pub use jps::jps;
pub use map::{Cell, DIRS, Grid};
pub use movingai::{MapError, Query, load_map, load_scen, parse_ascii, parse_map, parse_scen};
pub use occupancy::{
    Circle, CostMap, DistanceMap, LETHAL, Raster, inflate, inflation_radius, rasterise,
};
pub use path::{
    PathFault, check_any_angle_path, check_grid_path, line_of_sight, path_length, segment_is_clear,
};
pub use plan::{Algo, PlanOptions, Planned, plan};
pub use search::{GridPath, SearchSpace, check_endpoints};
pub use smooth::{centres, polyline_length, smooth, string_pull};
pub use theta::theta_star;
