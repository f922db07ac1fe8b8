//! Pictures of a world run: a self-contained HTML replay ([`html::write_replay`]) of a
//! [`Recording`], and an SVG snapshot of one instant ([`svg::write_snapshot`]).
//!
//! Both draw the same things in the same colours ([`style::Style`]) with the same
//! world-to-pixel mapping (`fit::Fit`); `docs/replay.md` says what a replay shows and what its
//! DOM exposes to tests.

pub mod escape;
pub(crate) mod fit;
pub mod html;
pub mod style;
pub mod svg;

use serde::{Deserialize, Serialize};

use crate::model::{Frame, Scene};

/// One line of the event log: what a program did or what happened to it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LogLine {
    /// Simulated time (s).
    pub time: f64,
    /// The robot it concerns (empty for the world's own events).
    pub robot: String,
    /// What happened: an action started or done with its outcome, a plan, a report, an
    /// exogenous event, written as in a trace.
    pub text: String,
}

/// A world run as a replay shows it: the scene, the frames in time order and the event log.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Recording {
    /// What does not move.
    pub scene: Scene,
    /// The world at successive instants, in increasing time.
    pub frames: Vec<Frame>,
    /// The programs' events, in increasing time.
    pub log: Vec<LogLine>,
}

/// The last frame at or before `t`, or `None` when `t` is before the first frame (or there is
/// none). `frames` must be in increasing time.
#[must_use]
pub fn frame_at(frames: &[Frame], t: f64) -> Option<&Frame> {
    let after = frames.partition_point(|f| f.time <= t);
    after.checked_sub(1).map(|i| &frames[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frames(times: &[f64]) -> Vec<Frame> {
        times
            .iter()
            .map(|&time| Frame {
                time,
                bodies: Vec::new(),
                doors: Vec::new(),
                score: None,
            })
            .collect()
    }

    fn time_at(fs: &[Frame], t: f64) -> Option<f64> {
        frame_at(fs, t).map(|f| f.time)
    }

    #[test]
    fn frame_at_is_the_last_frame_at_or_before_t() {
        let fs = frames(&[0.0, 0.5, 1.0, 1.5]);
        assert_eq!(time_at(&fs, 0.0), Some(0.0));
        assert_eq!(time_at(&fs, 0.49), Some(0.0));
        assert_eq!(time_at(&fs, 0.5), Some(0.5));
        assert_eq!(time_at(&fs, 1.2), Some(1.0));
        assert_eq!(time_at(&fs, 99.0), Some(1.5));
    }

    #[test]
    fn frame_at_before_the_first_frame_or_of_none_is_none() {
        assert_eq!(time_at(&frames(&[1.0, 2.0]), 0.5), None);
        assert_eq!(time_at(&[], 3.0), None);
        assert_eq!(time_at(&frames(&[1.0]), f64::NAN), None);
    }

    #[test]
    fn frame_at_with_equal_times_takes_the_last() {
        let mut fs = frames(&[0.0, 1.0, 1.0]);
        fs[2].score = Some([1, 0]);
        assert_eq!(frame_at(&fs, 1.0).and_then(|f| f.score), Some([1, 0]));
    }
}
