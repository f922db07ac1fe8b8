//! The soccer world as a [`WorldModel`]: its signature, skills started from names and
//! values, world functions, frames and metrics.

use super::SoccerWorld;
use super::field;
use super::player::Side;
use super::referee::Mode;
use super::skill::{Skill, SkillKind};
use crate::math::Vector2;
use crate::model::{
    BodyFrame, BodyKind, Frame, Scene, Sig, SkillDone, WVal, WorldEvent, WorldModel, WorldSignature,
};

/// Every skill: name, parameter types, outcomes.
const ACTIONS: [(&str, &[&str], &[&str]); 9] = [
    ("goto_pose", &["pose"], &["arrived", "timeout"]),
    ("turn_to", &["real"], &["done"]),
    ("intercept_ball", &[], &["got", "lost", "timeout"]),
    ("dribble_to", &["vec2"], &["arrived", "lost"]),
    (
        "pass_to",
        &["Player"],
        &["received", "intercepted", "missed"],
    ),
    ("shoot", &[], &["goal", "saved", "missed"]),
    ("wait", &["real"], &["done"]),
    ("block_goal", &["real"], &["got", "done"]),
    ("guard", &["Player", "real"], &["got", "done"]),
];

/// Every sensed fluent: name, parameter types, type.
const SENSED: [(&str, &[&str], &str); 11] = [
    ("pose", &[], "pose"),
    ("ball", &[], "vec2"),
    ("ball_seen", &[], "bool"),
    ("has_ball", &[], "bool"),
    ("pos", &["Player"], "vec2"),
    ("mode", &[], "Mode"),
    ("score_for", &[], "int"),
    ("score_against", &[], "int"),
    ("ball_owner", &[], "Player?"),
    ("we_have_ball", &[], "bool"),
    ("they_have_ball", &[], "bool"),
];

/// Every function: name, parameter types, type.
const FUNCTIONS: [(&str, &[&str], &str); 13] = [
    ("pass_prob", &["Player"], "real"),
    ("shoot_prob", &[], "real"),
    ("shoot_prob_from", &["vec2"], "real"),
    ("dribble_prob", &["vec2"], "real"),
    ("intercept_time", &["Player"], "real"),
    ("dist_ball", &["Player"], "real"),
    ("free_spot", &["vec2"], "vec2"),
    ("lane_free", &["vec2", "vec2"], "real"),
    ("opp_goal", &[], "vec2"),
    ("own_goal", &[], "vec2"),
    ("first_to_ball", &[], "Player"),
    ("our_first_to_ball", &[], "Robot"),
    ("nearest_opp", &["vec2"], "Player"),
];

fn arity(name: &str, args: &[WVal], n: usize) -> Result<(), String> {
    if args.len() == n {
        Ok(())
    } else {
        Err(format!(
            "`{name}` takes {n} argument(s), not {}",
            args.len()
        ))
    }
}

fn real(name: &str, v: &WVal) -> Result<f64, String> {
    v.as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| format!("`{name}` expects a finite number, not {v:?}"))
}

fn vec2(name: &str, v: &WVal) -> Result<Vector2, String> {
    match v {
        WVal::Vec2(x, y) if x.is_finite() && y.is_finite() => Ok(Vector2::new(*x, *y)),
        _ => Err(format!("`{name}` expects a vec2, not {v:?}")),
    }
}

fn v2(p: Vector2) -> WVal {
    WVal::Vec2(p.x, p.y)
}

impl SoccerWorld {
    fn player_arg(&self, name: &str, v: &WVal) -> Result<usize, String> {
        let s = v
            .as_sym()
            .ok_or_else(|| format!("`{name}` expects a Player, not {v:?}"))?;
        self.players
            .iter()
            .position(|p| p.name == s)
            .ok_or_else(|| format!("`{name}`: `{s}` is not a Player"))
    }

    /// How a skill is shown in frames.
    pub(crate) fn label(&self, k: &SkillKind) -> String {
        match k {
            SkillKind::Goto { to, theta } => {
                format!("goto_pose({:.2}, {:.2}, {:.2})", to.x, to.y, theta)
            }
            SkillKind::Turn { theta } => format!("turn_to({theta:.2})"),
            SkillKind::Dribble { to } => format!("dribble_to({:.2}, {:.2})", to.x, to.y),
            SkillKind::Pass { to, .. } => format!("pass_to({})", self.players[*to].name),
            SkillKind::Guard { who } => format!("guard({})", self.players[*who].name),
            other => other.name().to_string(),
        }
    }

    /// Where player `i`'s skill is heading, drawn as a path from the robot: the pose of
    /// `goto_pose`, the target of `dribble_to`, the interception point of `intercept_ball`.
    fn skill_path(&self, i: usize) -> Vec<[f64; 2]> {
        let p = &self.players[i];
        let to = match p.skill.as_ref().map(|s| &s.kind) {
            Some(SkillKind::Goto { to, .. } | SkillKind::Dribble { to }) => *to,
            Some(SkillKind::Intercept) => self.intercept(i).1,
            _ => return Vec::new(),
        };
        vec![[p.body.pos.x, p.body.pos.y], [to.x, to.y]]
    }

    /// The skill `action(args)` for robot `i` and how long it may take (s).
    fn make_skill(
        &self,
        i: usize,
        action: &str,
        args: &[WVal],
    ) -> Result<(SkillKind, f64), String> {
        let n = ACTIONS
            .iter()
            .find(|a| a.0 == action)
            .ok_or_else(|| format!("the soccer world has no skill `{action}`"))?
            .1
            .len();
        arity(action, args, n)?;
        let b = &self.players[i].body;
        let vmax = self.lim.max_speed;
        Ok(match action {
            "goto_pose" => match args[0] {
                WVal::Pose(x, y, t) if x.is_finite() && y.is_finite() && t.is_finite() => {
                    let to = field::clamp_to_scene(Vector2::new(x, y), self.cfg.robot_radius);
                    (
                        SkillKind::Goto { to, theta: t },
                        4.0 + 2.0 * (to - b.pos).norm() / vmax,
                    )
                }
                ref v => return Err(format!("`goto_pose` expects a pose, not {v:?}")),
            },
            "turn_to" => (
                SkillKind::Turn {
                    theta: real(action, &args[0])?,
                },
                5.0,
            ),
            "intercept_ball" => (SkillKind::Intercept, 10.0),
            "dribble_to" => {
                let to = vec2(action, &args[0])?;
                (
                    SkillKind::Dribble { to },
                    4.0 + 2.0 * (to - b.pos).norm() / self.cfg.dribble_speed,
                )
            }
            "pass_to" => {
                let to = self.player_arg(action, &args[0])?;
                if to == i || self.players[to].side != self.players[i].side {
                    return Err(format!(
                        "`pass_to`: `{}` is not a team mate of `{}`",
                        self.players[to].name, self.players[i].name
                    ));
                }
                (SkillKind::Pass { to, kicked: None }, 4.0)
            }
            "shoot" => (
                SkillKind::Shoot {
                    aim: self.best_shot(i).0,
                    kicked: None,
                },
                4.0,
            ),
            "wait" | "block_goal" => {
                let d = real(action, &args[0])?;
                if d < 0.0 {
                    return Err(format!("`{action}` needs a duration at least 0, not {d}"));
                }
                (
                    if action == "wait" {
                        SkillKind::Wait
                    } else {
                        SkillKind::Block
                    },
                    d,
                )
            }
            _ => {
                let who = self.player_arg(action, &args[0])?;
                let d = real(action, &args[1])?.max(0.0);
                (SkillKind::Guard { who }, d)
            }
        })
    }

    fn call_fn(&self, i: usize, name: &str, args: &[WVal]) -> Result<WVal, String> {
        let n = FUNCTIONS
            .iter()
            .find(|f| f.0 == name)
            .ok_or_else(|| format!("the soccer world has no function `{name}`"))?
            .1
            .len();
        arity(name, args, n)?;
        let side = self.players[i].side;
        let sym = |j: usize| WVal::Sym(self.players[j].name.clone());
        Ok(match name {
            "pass_prob" => WVal::Real(self.pass_prob(i, self.player_arg(name, &args[0])?)),
            "shoot_prob" => WVal::Real(self.best_shot(i).1),
            "shoot_prob_from" => WVal::Real(self.shoot_prob_from(i, vec2(name, &args[0])?)),
            "dribble_prob" => WVal::Real(self.dribble_prob(i, vec2(name, &args[0])?)),
            "intercept_time" => WVal::Real(self.intercept(self.player_arg(name, &args[0])?).0),
            "dist_ball" => {
                let j = self.player_arg(name, &args[0])?;
                WVal::Real((self.players[j].body.pos - self.ball.pos).norm())
            }
            "free_spot" => v2(self.free_spot(i, vec2(name, &args[0])?)),
            "lane_free" => {
                let (a, b) = (vec2(name, &args[0])?, vec2(name, &args[1])?);
                let d = (b - a).norm();
                let s = super::ball::speed_for(d, self.cfg.pass_arrive_speed, self.cfg.ball_decel)
                    .min(self.cfg.kick_speed);
                WVal::Real(self.lane_clear(
                    a,
                    b,
                    s,
                    side.other(),
                    (0.0, super::predict::MARGIN_SHIFT),
                ))
            }
            "opp_goal" => v2(side.attacked_goal()),
            "own_goal" => v2(side.own_goal()),
            "first_to_ball" => {
                let a = self.first_to_ball(Side::Ours, true);
                let b = self.first_to_ball(Side::Theirs, true);
                let best = [a, b]
                    .into_iter()
                    .flatten()
                    .min_by(|x, y| self.intercept(*x).0.total_cmp(&self.intercept(*y).0))
                    .unwrap_or(i);
                sym(best)
            }
            "our_first_to_ball" => sym(self.first_to_ball(Side::Ours, true).unwrap_or(i)),
            _ => {
                let p = vec2(name, &args[0])?;
                let best = self
                    .team(side.other())
                    .min_by(|a, b| {
                        let da = (self.players[*a].body.pos - p).norm();
                        let db = (self.players[*b].body.pos - p).norm();
                        da.total_cmp(&db)
                    })
                    .ok_or("`nearest_opp`: there are no opponents")?;
                sym(best)
            }
        })
    }
}

fn sigs3(t: &[(&str, &[&str], &str)]) -> Vec<Sig> {
    t.iter()
        .map(|(n, p, ty)| Sig::new(n, p, Some(ty), &[]))
        .collect()
}

impl WorldModel for SoccerWorld {
    fn signature(&self) -> WorldSignature {
        let names = |r: std::ops::Range<usize>| r.map(|j| self.players[j].name.clone()).collect();
        WorldSignature {
            domains: vec![
                ("Robot".into(), names(0..self.n_ours)),
                ("Player".into(), names(0..self.players.len())),
                (
                    "Mode".into(),
                    Mode::ALL.iter().map(|m| m.name().to_string()).collect(),
                ),
            ],
            actions: ACTIONS
                .iter()
                .map(|(n, p, o)| Sig::new(n, p, None, o))
                .collect(),
            sensed: sigs3(&SENSED),
            functions: sigs3(&FUNCTIONS),
            exogenous: vec![
                Sig::new("kickoff", &[], None, &[]),
                Sig::new("goal_scored", &["bool"], None, &[]),
                Sig::new("ball_out", &[], None, &[]),
            ],
        }
    }

    fn robot_names(&self) -> Vec<String> {
        self.players
            .iter()
            .take(self.n_ours)
            .map(|p| p.name.clone())
            .collect()
    }

    fn start(&mut self, robot: usize, action: &str, args: &[WVal]) -> Result<(), String> {
        if robot >= self.n_ours {
            return Err(format!("there is no robot {robot}"));
        }
        if self.players[robot].scripted {
            return Err("our team is scripted (`soccer.scripted_ours` = true)".into());
        }
        let (kind, limit) = self.make_skill(robot, action, args)?;
        let label = self.label(&kind);
        let p = &mut self.players[robot];
        p.done = None;
        p.skill = Some(Skill {
            kind,
            started: self.time,
            deadline: self.time + limit,
            label,
        });
        Ok(())
    }

    fn halt(&mut self, robot: usize) {
        if let Some(p) = self.players.get_mut(robot) {
            p.skill = None;
            p.done = None;
        }
    }

    fn step(&mut self, dt: f64) {
        self.think_all();
        self.control_all();
        // Time from the integer step count, not a running sum: no rounding drift.
        self.time = crate::params::step_time(self.steps + 1, dt);
        self.physics_step(dt);
        self.referee_step();
        self.steps += 1;
        self.sense_step();
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn take_done(&mut self, robot: usize) -> Option<SkillDone> {
        if self.players.get(robot)?.scripted {
            return None;
        }
        self.players[robot].done.take()
    }

    fn sense(&self, robot: usize, out: &mut Vec<(String, Vec<WVal>, WVal)>) {
        if robot < self.n_ours {
            self.percept_values(robot, out);
        }
    }

    fn take_events(&mut self, out: &mut Vec<WorldEvent>) {
        out.append(&mut self.events);
    }

    fn call(&self, robot: usize, name: &str, args: &[WVal]) -> Result<WVal, String> {
        if robot >= self.n_ours {
            return Err(format!("there is no robot {robot}"));
        }
        self.call_fn(robot, name, args)
    }

    fn scene(&self) -> Scene {
        field::scene()
    }

    fn frame(&self) -> Frame {
        let r = self.cfg.robot_radius;
        let mut bodies: Vec<BodyFrame> = self
            .players
            .iter()
            .enumerate()
            .map(|(i, p)| BodyFrame {
                name: p.name.clone(),
                kind: if p.side == Side::Ours {
                    BodyKind::Robot
                } else {
                    BodyKind::Scripted
                },
                x: p.body.pos.x,
                y: p.body.pos.y,
                theta: p.body.theta,
                radius: r,
                team: Some(self.team_name(p.side).to_string()),
                action: p.skill.as_ref().map(|s| s.label.clone()),
                path: self.skill_path(i),
                program: None,
            })
            .collect();
        bodies.push(BodyFrame {
            name: "ball".into(),
            kind: BodyKind::Ball,
            x: self.ball.pos.x,
            y: self.ball.pos.y,
            theta: 0.0,
            radius: super::ball::BALL_RADIUS,
            team: None,
            action: None,
            path: Vec::new(),
            program: None,
        });
        Frame {
            time: self.time,
            bodies,
            doors: Vec::new(),
            score: Some(self.referee.score),
        }
    }

    fn metrics(&self) -> Vec<(String, f64)> {
        let s = &self.stats;
        let held = s.possession_ours + s.possession_theirs;
        let pass_success = if s.passes == 0 {
            0.0
        } else {
            f64::from(s.passes_received) / f64::from(s.passes)
        };
        vec![
            ("goals_for".into(), f64::from(self.referee.score[0])),
            ("goals_against".into(), f64::from(self.referee.score[1])),
            (
                "possession".into(),
                if held > 0.0 {
                    s.possession_ours / held
                } else {
                    0.5
                },
            ),
            ("passes".into(), f64::from(s.passes)),
            ("pass_success".into(), pass_success),
            ("collisions".into(), f64::from(s.collisions)),
        ]
    }

    fn status(&self) -> String {
        let [f, a] = self.referee.score;
        format!(
            "{} {f} : {a} {}",
            self.team_name(Side::Ours),
            self.team_name(Side::Theirs)
        )
    }

    fn finished(&self) -> bool {
        false
    }
}
