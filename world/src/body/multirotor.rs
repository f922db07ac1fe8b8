//! A multirotor as a point mass in 3D with thrust and speed limits.
