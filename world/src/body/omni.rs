//! Omnidirectional drive (soccer robots): holonomic, with speed and acceleration limits.
