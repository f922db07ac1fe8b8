//! readylog-world: the continuous-time simulated world (not yet implemented; see issue 7).
