//! The scenario's top level and its `[params]` table.

use super::{KeyRange, key};

/// Rates: once a minute and a half at least, at most a kilohertz.
const RATE: (f64, f64) = (0.01, 1000.0);
const RATE_WHY: &str = "a program that sees the world less than once in 100 s cannot react; \
                        a rate above 1 / `dt` runs at every step";

pub(super) const KEYS: &[KeyRange] = &[
    key(
        "seed",
        "the seed when `--seed` is not given",
        "1",
        (0.0, i64::MAX as f64),
        "any TOML integer that is not negative",
    ),
    key(
        "duration",
        "simulated seconds",
        "-",
        (0.01, 1e6),
        "at least one 10 ms step; 10^6 s (11.6 days) is 10^8 steps at the default step, \
         hours of computing",
    ),
    key(
        "max_steps",
        "transitions each program may take",
        "10000000",
        (1.0, 1e12),
        "a program needs at least one; 10^12 would take days",
    ),
    key(
        "robots",
        "how many `[[robots]]` tables (soccer: 1 to 5)",
        "-",
        (1.0, 32.0),
        "each robot runs its program on its own thread and is stepped with the others; \
         more than 32 couriers jam any floor",
    ),
    key(
        "params.dt",
        "the physics step (s)",
        "0.01",
        (1e-4, 0.1),
        "finer steps only make runs slower; coarser ones make the wheel, drone and ball \
         models unstable",
    ),
    key(
        "params.cycle_hz",
        "how often programs see the world (Hz)",
        "10",
        RATE,
        RATE_WHY,
    ),
    key("params.laser_hz", "laser scans (Hz)", "10", RATE, RATE_WHY),
    key(
        "params.pose_hz",
        "pose estimates (Hz)",
        "50",
        RATE,
        RATE_WHY,
    ),
    key(
        "params.camera_hz",
        "ball detection (Hz)",
        "30",
        RATE,
        RATE_WHY,
    ),
    key(
        "params.frame_hz",
        "trace and replay frames (Hz)",
        "10",
        RATE,
        RATE_WHY,
    ),
];
