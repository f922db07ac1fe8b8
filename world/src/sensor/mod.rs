//! Sensors: a 2D laser scanner by ray casting (`laser`) and a noisy pose (`pose`).
//! Each runs at its own rate from [`crate::params::SimParams`] (laser 10 Hz, pose 50 Hz by
//! default), so the physics step does not pay for them.

pub(crate) mod laser;
pub(crate) mod pose;

pub use laser::{LaserSpec, scan};
pub(crate) use pose::noisy_pose;
