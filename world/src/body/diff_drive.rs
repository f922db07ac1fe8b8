//! Differential drive (unicycle kinematics with wheel-speed and acceleration limits).
