//! The `goto` skill's state machine: ask for a plan, track it, watch progress and the
//! deadline, ask for a new plan when the world says the route is closed or the robot makes
//! no progress, align to a final heading, and end with an outcome and a reason.

use super::NavConfig;
use super::global::path_length;
use super::track::{Tracker, pursue};
use crate::math::wrap_angle;

/// How a goto ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum NavEnd {
    /// At the goal (and heading).
    Arrived,
    /// No progress after replanning.
    Stuck,
    /// Out of time.
    Timeout,
}

impl NavEnd {
    /// The outcome's name.
    #[must_use]
    pub(crate) fn name(self) -> &'static str {
        match self {
            NavEnd::Arrived => "arrived",
            NavEnd::Stuck => "stuck",
            NavEnd::Timeout => "timeout",
        }
    }
}

/// What the controller wants this period.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum NavStep {
    /// A plan from the robot's position to the goal (call [`Goto::set_path`]).
    Plan,
    /// The tracker's wish `(v, omega)`, to be passed through local avoidance.
    Want(f64, f64),
    /// The end, with a reason.
    End(NavEnd, String),
}

/// A goto in flight.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Goto {
    /// Where to (m).
    pub(crate) goal: [f64; 2],
    /// The final heading, for `goto_pose`.
    pub(crate) heading: Option<f64>,
    /// The path being tracked.
    pub(crate) tracker: Tracker,
    /// Why a new plan is needed, if one is.
    pub(crate) replan: Option<String>,
    /// Replans caused by a closed route, with their reasons.
    pub(crate) reroutes: Vec<String>,
    deadline: f64,
    started: f64,
    best: f64,
    since: f64,
    recoveries: u32,
    aligning: bool,
}

impl Goto {
    /// A goto to `goal` (and `heading`); its first step asks for a plan.
    #[must_use]
    pub(crate) fn new(goal: [f64; 2], heading: Option<f64>) -> Self {
        Goto {
            goal,
            heading,
            tracker: Tracker::default(),
            replan: Some("start".into()),
            reroutes: Vec::new(),
            deadline: f64::INFINITY,
            started: 0.0,
            best: f64::INFINITY,
            since: 0.0,
            recoveries: 0,
            aligning: false,
        }
    }

    /// Takes a new plan at time `now`; the first one sets the deadline.
    pub(crate) fn set_path(&mut self, path: Vec<[f64; 2]>, now: f64, cfg: &NavConfig) {
        if self.deadline.is_infinite() {
            self.started = now;
            self.deadline =
                now + cfg.timeout_base + cfg.timeout_factor * path_length(&path) / cfg.max_speed;
        }
        self.tracker = Tracker::new(path);
        self.replan = None;
        self.best = f64::INFINITY;
        self.since = now;
    }

    /// One control period at time `now` for a wheeled robot at `pose`: [`Self::progress`],
    /// then the heading alignment at the goal or the tracker's wish.
    pub(crate) fn control(
        &mut self,
        now: f64,
        pose: [f64; 3],
        cfg: &NavConfig,
        decel: f64,
    ) -> NavStep {
        let max = (cfg.max_speed, cfg.max_omega);
        match self.progress(now, [pose[0], pose[1]], cfg) {
            Progress::Step(s) => s,
            Progress::AtGoal => {
                let Some(h) = self.heading else {
                    return NavStep::End(NavEnd::Arrived, String::new());
                };
                let err = wrap_angle(h - pose[2]);
                if err.abs() < cfg.heading_tolerance {
                    return NavStep::End(NavEnd::Arrived, String::new());
                }
                NavStep::Want(0.0, (3.0 * err).clamp(-max.1, max.1))
            }
            Progress::Track(carrot, remaining) => {
                let (v, om) = pursue(pose, carrot, remaining, max, decel);
                NavStep::Want(v, om)
            }
        }
    }

    /// The part of a control period every body shares, for a robot at `p`: a plan when one
    /// is needed, the deadline, the goal (once reached, the goto stays there: the body aligns
    /// or lands), else the look-ahead point and the length left, watching progress.
    pub(crate) fn progress(&mut self, now: f64, p: [f64; 2], cfg: &NavConfig) -> Progress {
        if self.replan.is_some() {
            return Progress::Step(NavStep::Plan);
        }
        if now > self.deadline {
            let took = now - self.started;
            let why = format!("timeout after {took:.1} s");
            return Progress::Step(NavStep::End(NavEnd::Timeout, why));
        }
        let d = (self.goal[0] - p[0]).hypot(self.goal[1] - p[1]);
        if self.aligning || d < cfg.goal_tolerance {
            self.aligning = true;
            return Progress::AtGoal;
        }
        let (carrot, remaining) = self.tracker.carrot(p, cfg.lookahead);
        let remaining = remaining.max(d);
        if remaining < self.best - 0.2 {
            self.best = remaining;
            self.since = now;
        } else if now - self.since > cfg.stuck_time {
            if self.recoveries >= 2 {
                let why = format!(
                    "no progress for {:.0} s, {remaining:.1} m short",
                    cfg.stuck_time
                );
                return Progress::Step(NavStep::End(NavEnd::Stuck, why));
            }
            self.recoveries += 1;
            self.replan = Some("no progress".into());
            return Progress::Step(NavStep::Plan);
        }
        Progress::Track(carrot, remaining)
    }
}

/// What [`Goto::progress`] found.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Progress {
    /// A plan is needed, or the goto ended.
    Step(NavStep),
    /// At the goal (within the tolerance, or was): align, land, or end.
    AtGoal,
    /// Track towards this look-ahead point, with this many metres left.
    Track([f64; 2], f64),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn asks_for_a_plan_then_drives_then_arrives() {
        let cfg = NavConfig::default();
        let mut g = Goto::new([2.0, 0.0], None);
        assert_eq!(g.control(0.0, [0.0, 0.0, 0.0], &cfg, 1.0), NavStep::Plan);
        g.set_path(vec![[0.0, 0.0], [2.0, 0.0]], 0.0, &cfg);
        match g.control(0.1, [0.0, 0.0, 0.0], &cfg, 1.0) {
            NavStep::Want(v, om) => assert!(v > 0.5 && om.abs() < 1e-9),
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            g.control(0.2, [1.95, 0.0, 0.0], &cfg, 1.0),
            NavStep::End(NavEnd::Arrived, _)
        ));
    }

    #[test]
    fn no_progress_replans_twice_then_is_stuck() {
        let cfg = NavConfig::default();
        let mut g = Goto::new([5.0, 0.0], None);
        g.set_path(vec![[0.0, 0.0], [5.0, 0.0]], 0.0, &cfg);
        let mut plans = 0;
        let mut t = 0.0;
        loop {
            t += 0.05;
            match g.control(t, [0.0, 0.0, 0.0], &cfg, 1.0) {
                NavStep::Plan => {
                    plans += 1;
                    g.set_path(vec![[0.0, 0.0], [5.0, 0.0]], t, &cfg);
                }
                NavStep::End(e, _) => {
                    assert_eq!(e, NavEnd::Stuck);
                    break;
                }
                NavStep::Want(..) => {}
            }
            assert!(t < 100.0);
        }
        assert_eq!(plans, 2);
    }

    #[test]
    fn past_the_deadline_is_a_timeout_after_the_time_taken() {
        let cfg = NavConfig {
            timeout_base: 1.0,
            timeout_factor: 1.0,
            ..NavConfig::default()
        };
        let mut g = Goto::new([8.0, 0.0], None);
        // Planned at t = 100 s: 8 m at 0.8 m/s, deadline 100 + 1 + 10 s.
        g.set_path(vec![[0.0, 0.0], [8.0, 0.0]], 100.0, &cfg);
        assert!(matches!(
            g.control(110.5, [5.0, 0.0, 0.0], &cfg, 1.0),
            NavStep::Want(..)
        ));
        assert_eq!(
            g.control(111.5, [6.0, 0.0, 0.0], &cfg, 1.0),
            NavStep::End(NavEnd::Timeout, "timeout after 11.5 s".into())
        );
    }
}
