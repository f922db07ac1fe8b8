//! The office world: a floor of rooms, corridors and doors, couriers, parcels and people.
//!
//! Couriers are differential-drive discs ([`crate::body::diff_drive`]) navigating with
//! [`crate::nav`]; they sense with [`crate::sensor`]. Requests arise at scheduled times or
//! as Poisson processes per person, each creating a parcel and raising `request(r, a, b)`.
//! Doors close and reopen at random. `docs/worlds.md` (section Office) is the reference
//! programs are written against.

pub mod body;
pub mod config;
mod contact;
mod detect;
pub mod drone;
mod events;
mod fly;
pub mod layout;
pub mod layout_check;
mod model;
mod motion;
pub mod people;
mod plan;
mod scene;
mod sense;
pub mod skills;
mod start;
mod step;
pub mod world;

pub use crate::nav::shapes::wall_rects;
pub use config::OfficeConfig;
pub use model::NO_ROUTE;
pub use world::{Counters, OfficeWorld};
