//! Kinodynamic RRT (LaValle and Kuffner 2001) for a double integrator and a second-order
//! unicycle with speed and acceleration bounds: trees of states grown by random controls
//! held for random durations, integrated by explicit Euler steps.

use super::kdtree::KdTree;
use super::workspace2d::{CheckCounts, Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A robot model. States are `[x, y, a, b]`: for the double integrator `a, b` is the
/// velocity; for the unicycle `a` is the heading and `b` the forward speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    /// `p' = v, v' = u` with `|v| <= v_max`, `|u| <= a_max`.
    DoubleIntegrator {
        /// Speed bound.
        v_max: f64,
        /// Acceleration bound (Euclidean norm).
        a_max: f64,
    },
    /// `x' = v cos(theta), y' = v sin(theta), theta' = omega, v' = u` with
    /// `0 <= v <= v_max`, `|u| <= a_max`, `|omega| <= omega_max`.
    Unicycle {
        /// Speed bound.
        v_max: f64,
        /// Forward acceleration bound.
        a_max: f64,
        /// Turn-rate bound.
        omega_max: f64,
    },
}

/// A state `[x, y, a, b]` (see [`Model`]).
pub(crate) type State = [f64; 4];
/// A control `[u1, u2]`: the acceleration for the double integrator, `[u, omega]` for the
/// unicycle.
pub(crate) type Control = [f64; 2];

impl Model {
    /// One explicit Euler step of length `dt`.
    #[must_use]
    pub(crate) fn step(&self, s: &State, u: &Control, dt: f64) -> State {
        match self {
            Model::DoubleIntegrator { .. } => [
                s[0] + s[2] * dt,
                s[1] + s[3] * dt,
                s[2] + u[0] * dt,
                s[3] + u[1] * dt,
            ],
            Model::Unicycle { .. } => [
                s[0] + s[3] * s[2].cos() * dt,
                s[1] + s[3] * s[2].sin() * dt,
                s[2] + u[1] * dt,
                s[3] + u[0] * dt,
            ],
        }
    }

    /// True when the state's speed is within bounds.
    #[must_use]
    pub(crate) fn state_ok(&self, s: &State) -> bool {
        match *self {
            Model::DoubleIntegrator { v_max, .. } => s[2].hypot(s[3]) <= v_max,
            Model::Unicycle { v_max, .. } => s[3] >= 0.0 && s[3] <= v_max,
        }
    }

    fn sample_control(&self, rng: &mut ChaCha8Rng) -> Control {
        match *self {
            Model::DoubleIntegrator { a_max, .. } => {
                let (r, t) = (
                    a_max * rng.random::<f64>().sqrt(),
                    std::f64::consts::TAU * rng.random::<f64>(),
                );
                [r * t.cos(), r * t.sin()]
            }
            Model::Unicycle {
                a_max, omega_max, ..
            } => [
                a_max * (2.0 * rng.random::<f64>() - 1.0),
                omega_max * (2.0 * rng.random::<f64>() - 1.0),
            ],
        }
    }

    fn sample_state(&self, pos: Point2, rng: &mut ChaCha8Rng) -> State {
        match *self {
            Model::DoubleIntegrator { v_max, .. } => {
                let (r, t) = (
                    v_max * rng.random::<f64>().sqrt(),
                    std::f64::consts::TAU * rng.random::<f64>(),
                );
                [pos.x, pos.y, r * t.cos(), r * t.sin()]
            }
            Model::Unicycle { v_max, .. } => [
                pos.x,
                pos.y,
                std::f64::consts::TAU * rng.random::<f64>(),
                v_max * rng.random::<f64>(),
            ],
        }
    }

    /// The point the nearest-neighbour metric sees: position plus weighted velocity or
    /// heading.
    fn key(&self, s: &State) -> [f64; 4] {
        match self {
            Model::DoubleIntegrator { .. } => [s[0], s[1], 0.5 * s[2], 0.5 * s[3]],
            Model::Unicycle { .. } => [s[0], s[1], 0.5 * s[2].cos(), 0.5 * s[2].sin()],
        }
    }
}

/// Parameters of the kinodynamic RRT.
#[derive(Clone, Debug, PartialEq)]
pub struct KinoParams {
    /// Seed of the ChaCha8 generator. Default 1.
    pub seed: u64,
    /// Iterations (extensions tried). Default 20 000.
    pub budget: u64,
    /// Integration step in seconds (a non-positive or non-finite value means 0.1). Default 0.1.
    pub dt: f64,
    /// Most integration steps one control is held for (drawn from 1 to this; at least 1).
    /// Default 10.
    pub max_steps: u32,
    /// Random controls tried per extension (at least 1); the one ending nearest the sample
    /// wins. Default 8.
    pub controls: u32,
    /// Distance from the goal position that counts as arriving. Default 1.0.
    pub goal_tolerance: f64,
    /// Probability of steering towards the goal. Default 0.1.
    pub goal_bias: f64,
}

impl Default for KinoParams {
    fn default() -> Self {
        KinoParams {
            seed: 1,
            budget: 20_000,
            dt: 0.1,
            max_steps: 10,
            controls: 8,
            goal_tolerance: 1.0,
            goal_bias: 0.1,
        }
    }
}

/// A control held for a number of integration steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// The control.
    pub control: Control,
    /// How many steps of `dt` it is held.
    pub steps: u32,
}

/// A kinodynamic plan: controls to apply from the start state, and the states they give.
#[derive(Clone, Debug, PartialEq)]
pub struct KinoPlan {
    /// The start state (the start position at rest, heading 0 for the unicycle).
    pub start: State,
    /// The controls, in order.
    pub segments: Vec<Segment>,
    /// Every integrated state, one per step, from the start.
    pub(crate) states: Vec<State>,
    /// The integration step.
    pub dt: f64,
    /// Iterations used.
    pub(crate) iterations: u64,
    /// Validity checks made.
    pub(crate) checks: CheckCounts,
}

impl KinoPlan {
    /// The positions of every state (a polyline: Euler steps move in straight lines).
    #[must_use]
    pub fn path(&self) -> Vec<Point2> {
        self.states
            .iter()
            .map(|s| Point2::new(s[0], s[1]))
            .collect()
    }
}

struct Node {
    state: State,
    parent: usize,
    seg: Segment,
}

/// Plans from `start` at rest to within `goal_tolerance` of `goal` (any final velocity).
pub fn plan_kino_rrt(
    ws: &Workspace2d,
    model: &Model,
    start: Point2,
    goal: Point2,
    p: &KinoParams,
) -> Result<KinoPlan, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let dt = if p.dt.is_finite() && p.dt > 0.0 {
        p.dt
    } else {
        0.1
    };
    let (max_steps, tries) = (p.max_steps.max(1), p.controls.max(1));
    let ck = Checker::new(ws);
    let mut rng = ChaCha8Rng::seed_from_u64(p.seed);
    let s0: State = [start.x, start.y, 0.0, 0.0];
    let mut kd = KdTree::<4>::new();
    kd.insert(model.key(&s0));
    let mut nodes = vec![Node {
        state: s0,
        parent: 0,
        seg: Segment {
            control: [0.0, 0.0],
            steps: 0,
        },
    }];
    let r = ws.robot_radius;
    for it in 1..=p.budget {
        let pos = if rng.random::<f64>() < p.goal_bias {
            goal
        } else {
            Point2::new(
                rng.random_range(ws.min.x + r..=ws.max.x - r),
                rng.random_range(ws.min.y + r..=ws.max.y - r),
            )
        };
        let target = model.sample_state(pos, &mut rng);
        let Some((near, _)) = kd.nearest(&model.key(&target)) else {
            continue;
        };
        let from = nodes[near].state;
        let mut best: Option<(f64, State, Segment)> = None;
        for _ in 0..tries {
            let u = model.sample_control(&mut rng);
            let steps = rng.random_range(1..=max_steps);
            let Some(end) = rollout(model, &ck, &from, &u, steps, dt) else {
                continue;
            };
            let d: f64 = model
                .key(&end)
                .iter()
                .zip(model.key(&target))
                .map(|(a, b)| (a - b) * (a - b))
                .sum();
            if best.is_none_or(|(b, _, _)| d < b) {
                best = Some((d, end, Segment { control: u, steps }));
            }
        }
        let Some((_, end, seg)) = best else { continue };
        kd.insert(model.key(&end));
        nodes.push(Node {
            state: end,
            parent: near,
            seg,
        });
        if (Point2::new(end[0], end[1]) - goal).norm() <= p.goal_tolerance {
            let mut plan = extract(model, &nodes, nodes.len() - 1, dt, it);
            plan.checks = ck.counts();
            return Ok(plan);
        }
    }
    Err(PlanError::BudgetExhausted {
        budget: format!("{} iterations", p.budget),
    })
}

/// Integrates a held control; `None` if a state breaks the speed bound or a step collides.
fn rollout(
    model: &Model,
    ck: &Checker,
    from: &State,
    u: &Control,
    steps: u32,
    dt: f64,
) -> Option<State> {
    let mut s = *from;
    for _ in 0..steps {
        let next = model.step(&s, u, dt);
        let (a, b) = (Point2::new(s[0], s[1]), Point2::new(next[0], next[1]));
        if !model.state_ok(&next) || !ck.point_valid(&b) || !ck.motion_valid(&a, &b) {
            return None;
        }
        s = next;
    }
    Some(s)
}

fn extract(model: &Model, nodes: &[Node], mut i: usize, dt: f64, iterations: u64) -> KinoPlan {
    let mut segments = Vec::new();
    while i != 0 {
        segments.push(nodes[i].seg);
        i = nodes[i].parent;
    }
    segments.reverse();
    let start = nodes[0].state;
    let mut states = vec![start];
    let mut s = start;
    for seg in &segments {
        for _ in 0..seg.steps {
            s = model.step(&s, &seg.control, dt);
            states.push(s);
        }
    }
    KinoPlan {
        start,
        segments,
        states,
        dt,
        iterations,
        checks: CheckCounts::default(),
    }
}
