//! Robot motion models: differential drive, omnidirectional, multirotor.

pub mod diff_drive;
pub mod multirotor;
pub mod omni;
