//! What our robots sense, at their rates: a noisy pose (`pose_hz`), the ball through a camera
//! with a range, a field of view and occlusion by robots (`camera_hz`, noise growing with
//! distance; when the robot does not see the ball it takes a team mate's observation of this
//! cycle, else keeps its last estimate), team mates' pose estimates shared exactly, and each
//! opponent that one of our cameras has in range and field of view estimated for the whole
//! team with noise `opp_sigma` (`camera_hz`; one out of every view keeps its last estimate).

use super::SoccerWorld;
use super::ball::BALL_RADIUS;
use super::player::Side;
use crate::math::{Vector2, wrap_angle};
use crate::model::WVal;
use rand_distr::{Distribution, StandardNormal};

/// One robot's latest measurements.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Percept {
    /// Pose estimate (x, y, theta).
    pub(crate) pose: (f64, f64, f64),
    /// Ball estimate.
    pub(crate) ball: Vector2,
    /// Whether its own camera saw the ball at the last camera cycle.
    pub(crate) ball_seen: bool,
    /// Every player's estimated position, ours then theirs.
    pub(crate) pos: Vec<Vector2>,
}

impl SoccerWorld {
    /// The percept before the first measurement: the truth.
    pub(crate) fn initial_percept(&self, i: usize) -> Percept {
        let b = &self.players[i].body;
        Percept {
            pose: (b.pos.x, b.pos.y, b.theta),
            ball: self.ball.pos,
            ball_seen: true,
            pos: self.players.iter().map(|p| p.body.pos).collect(),
        }
    }

    fn gauss(&mut self, sigma: f64) -> f64 {
        if sigma <= 0.0 {
            return 0.0;
        }
        let z: f64 = StandardNormal.sample(&mut self.rng);
        z * sigma
    }

    /// Takes the measurements due in this step.
    pub(crate) fn sense_step(&mut self) {
        let pose_due = self.steps % self.params.steps_per(self.params.pose_hz) == 0;
        let cam_due = self.steps % self.params.steps_per(self.params.camera_hz) == 0;
        if pose_due {
            for i in 0..self.n_ours {
                let b = self.players[i].body;
                let (sp, sh) = (self.cfg.pose_sigma, self.cfg.heading_sigma);
                let pose = (
                    b.pos.x + self.gauss(sp),
                    b.pos.y + self.gauss(sp),
                    wrap_angle(b.theta + self.gauss(sh)),
                );
                self.percepts[i].pose = pose;
            }
            for i in 0..self.n_ours {
                for j in 0..self.n_ours {
                    let (x, y, _) = self.percepts[j].pose;
                    self.percepts[i].pos[j] = Vector2::new(x, y);
                }
            }
        }
        if cam_due {
            self.camera_step();
        }
    }

    fn camera_step(&mut self) {
        let mut seen: Vec<Option<Vector2>> = Vec::with_capacity(self.n_ours);
        for i in 0..self.n_ours {
            let obs = if self.sees_ball(i) {
                let d = (self.ball.pos - self.players[i].body.pos).norm();
                let s = self.cfg.ball_sigma + self.cfg.ball_sigma_per_m * d;
                Some(self.ball.pos + Vector2::new(self.gauss(s), self.gauss(s)))
            } else {
                None
            };
            seen.push(obs);
        }
        let shared = seen.iter().flatten().next().copied();
        for (i, obs) in seen.iter().enumerate() {
            let pc = &mut self.percepts[i];
            pc.ball_seen = obs.is_some();
            if let Some(b) = obs.or(shared) {
                pc.ball = b;
            }
        }
        let theirs: Vec<usize> = self.team(Side::Theirs).collect();
        for j in theirs {
            let truth = self.players[j].body.pos;
            // The noise is drawn for every opponent, seen or not, so that what the cameras
            // see does not shift the run's random stream.
            let est = truth
                + Vector2::new(
                    self.gauss(self.cfg.opp_sigma),
                    self.gauss(self.cfg.opp_sigma),
                );
            // An opponent no camera of ours sees keeps the team's last estimate.
            if !(0..self.n_ours).any(|i| self.in_view(i, truth)) {
                continue;
            }
            for i in 0..self.n_ours {
                self.percepts[i].pos[j] = est;
            }
        }
    }

    /// Whether `q` is within robot `i`'s camera range and field of view.
    fn in_view(&self, i: usize, q: Vector2) -> bool {
        let b = &self.players[i].body;
        let to = q - b.pos;
        if to.norm() > self.cfg.camera_range {
            return false;
        }
        wrap_angle(to.y.atan2(to.x) - b.theta).abs() <= self.cfg.camera_fov / 2.0
    }

    /// Whether robot `i`'s camera sees the ball: in range, in the field of view, and no
    /// other robot's disc across the line of sight.
    fn sees_ball(&self, i: usize) -> bool {
        if !self.in_view(i, self.ball.pos) {
            return false;
        }
        let b = &self.players[i].body;
        let to = self.ball.pos - b.pos;
        let d = to.norm();
        if self.ball.owner == Some(i) {
            return true;
        }
        let r = self.cfg.robot_radius;
        !self.players.iter().enumerate().any(|(j, p)| {
            j != i && Some(j) != self.ball.owner && {
                let q = p.body.pos - b.pos;
                let u = (q.dot(&to) / (d * d).max(1e-12)).clamp(0.0, 1.0);
                let gap = (q - to * u).norm();
                u > 0.0 && u < 1.0 && gap < r - BALL_RADIUS * 0.5
            }
        })
    }

    /// Robot `i`'s sensed fluents: name, arguments, value.
    pub(crate) fn percept_values(&self, i: usize, out: &mut Vec<(String, Vec<WVal>, WVal)>) {
        let pc = &self.percepts[i];
        let (x, y, t) = pc.pose;
        out.push(("pose".into(), vec![], WVal::Pose(x, y, t)));
        out.push(("ball".into(), vec![], WVal::Vec2(pc.ball.x, pc.ball.y)));
        out.push(("ball_seen".into(), vec![], WVal::Bool(pc.ball_seen)));
        out.push((
            "has_ball".into(),
            vec![],
            WVal::Bool(self.ball.owner == Some(i)),
        ));
        for (j, p) in pc.pos.iter().enumerate() {
            let who = WVal::Sym(self.players[j].name.clone());
            out.push(("pos".into(), vec![who], WVal::Vec2(p.x, p.y)));
        }
        out.push((
            "mode".into(),
            vec![],
            WVal::Sym(self.referee.mode.name().into()),
        ));
        let [f, a] = self.referee.score;
        out.push(("score_for".into(), vec![], WVal::Int(i64::from(f))));
        out.push(("score_against".into(), vec![], WVal::Int(i64::from(a))));
        let owner = match self.ball.owner {
            Some(j) => WVal::Sym(self.players[j].name.clone()),
            None => WVal::None,
        };
        out.push(("ball_owner".into(), vec![], owner));
        let side = self.ball.owner.map(|j| self.players[j].side);
        out.push((
            "we_have_ball".into(),
            vec![],
            WVal::Bool(side == Some(Side::Ours)),
        ));
        out.push((
            "they_have_ball".into(),
            vec![],
            WVal::Bool(side == Some(Side::Theirs)),
        ));
    }
}
