//! Robot motion models: differential drive, omnidirectional, multirotor.

pub(crate) mod diff_drive;
pub mod multirotor;
pub mod omni;
