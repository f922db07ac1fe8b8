//! Binding programs to a world: each robot's program runs in its own engine with its own
//! view of the world (an [`readylog_runtime::Environment`]); all of them step in one world in
//! a deterministic order (see [`sched`]).
//!
//! - Skills: an `extern action` starts the world's skill of that name; the world reports its
//!   outcome by name (an outcome the program does not model is left to its `observe`
//!   conditions). A program's own actions complete after their modelled `duration`.
//! - Sensed fluents are refreshed every program cycle (`SimParams::cycle_hz`) with the
//!   values that changed. `extern fn`s are computed by the world.
//! - Shared fluents are held by the world per team: an assignment becomes visible to
//!   teammates at their next cycle. Within a cycle the first writer wins; a later write to an
//!   instance that changed since its writer last saw it is refused, and the writer learns the
//!   team's value at its next cycle (so two robots cannot both claim one request).

pub mod check;
pub mod convert;
mod link;
mod load;
pub mod sched;
pub mod shared;
pub mod solo;

pub use link::STOPPED;
pub use load::{LoadError, RobotProgram, load_program};
pub use sched::{Observer, Outcome};
pub use solo::SoloEnv;

use crate::model::WorldModel;
use crate::params::SimParams;
use convert::Symbols;
use link::{RobotEnv, ToRobot, ToWorld, forward};
use readylog_runtime::env::Signature;
use readylog_runtime::ir::Native;
use readylog_runtime::{Report, RunError, RunOptions, Runner, State, act};
use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::sync::{Arc, Mutex};

/// Limits and seed of a world run.
#[derive(Clone, Debug)]
pub struct RunLimits {
    /// Simulated seconds.
    pub duration: f64,
    /// The run's seed (the world's RNG; each program's `prob` choices derive from it).
    pub seed: u64,
    /// Transitions each program may take.
    pub max_steps: u64,
    /// A wall clock to time each `solve` with (`--timings`); `None` keeps traces deterministic.
    pub clock: Option<readylog_runtime::dt::Clock>,
    /// Once set (by the embedder: a signal handler), the run stops at the next world step as
    /// at its end ([`Outcome::interrupted`]); the world never reads signals itself.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// Runs every robot's program in `world` until the duration, until every program's end, or
/// until the world has nothing left to do ([`WorldModel::finished`]) while no program can act
/// by itself (no skill or local action in flight, no wait for a time within the run).
/// `robots` are in the world's robot order.
pub fn run(
    world: Box<dyn WorldModel>,
    mut robots: Vec<RobotProgram>,
    params: SimParams,
    limits: RunLimits,
    observer: &mut dyn Observer,
) -> Result<Outcome, RunError> {
    let world = Arc::new(Mutex::new(world));
    let mut states = Vec::new();
    for (i, r) in robots.iter_mut().enumerate() {
        install_natives(&world, i, r);
        states.push(initial_state(&world, i, r)?);
    }
    let (tx, rx) = mpsc::channel::<(usize, ToWorld)>();
    let robots = &robots;
    std::thread::scope(|scope| {
        let mut links = Vec::new();
        for (i, (r, state)) in robots.iter().zip(states).enumerate() {
            let (rtx, rrx) = mpsc::channel::<ToRobot>();
            links.push((r.name.clone(), r.team.clone(), rtx));
            let tx = tx.clone();
            let seed = limits
                .seed
                .wrapping_mul(0x9E37_79B9_7F4A_7C15)
                .wrapping_add(i as u64 + 1);
            let opts = RunOptions {
                until: limits.duration,
                max_steps: limits.max_steps,
                seed,
            };
            let clock = limits.clock;
            scope.spawn(move || robot_main(i, r, state, (opts, clock), tx, rrx));
        }
        drop(tx);
        let sched = sched::Sched::new(Arc::clone(&world), links, rx, params, observer);
        Ok(sched.run(limits.duration, limits.cancel.as_deref()))
    })
}

/// One robot's program thread: waits for the scheduler's go, runs, says how it ended.
fn robot_main(
    i: usize,
    r: &RobotProgram,
    state: State,
    (opts, clock): (RunOptions, Option<readylog_runtime::dt::Clock>),
    tx: mpsc::Sender<(usize, ToWorld)>,
    rx: mpsc::Receiver<ToRobot>,
) {
    if !matches!(rx.recv(), Ok(ToRobot::Ok)) {
        let _ = tx.send((i, ToWorld::Finished(Ok(None))));
        return;
    }
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let mut env = RobotEnv::new(i, tx.clone(), rx, &r.prog, &state, Signature::default());
        let mut runner = Runner::new(&r.prog, &r.sources, r.proc, state, opts);
        runner.sem.clock = clock;
        match runner.run(&mut env, &mut |e| forward(&tx, i, e)) {
            Ok(s) => Ok(Some(s)),
            Err(e) if e.message == STOPPED => Ok(None),
            Err(e) => Err(e),
        }
    }));
    let end = result.unwrap_or_else(|_| {
        Err(RunError::new(format!(
            "internal error: the program of `{}` panicked",
            r.name
        )))
    });
    let _ = tx.send((i, ToWorld::Finished(end)));
}

/// The world computes the program's `extern fn`s.
fn install_natives(world: &Arc<Mutex<Box<dyn WorldModel>>>, robot: usize, r: &mut RobotProgram) {
    let syms = Arc::new(Symbols::of(&r.prog));
    for f in &mut r.prog.fns {
        if !r.extern_fns.contains(&f.name) {
            continue;
        }
        let (world, syms, name) = (Arc::clone(world), Arc::clone(&syms), f.name.clone());
        f.native = Some(Native(Arc::new(move |args| {
            let v = sched::lock(&world).call(robot, &name, &syms.wvals(args))?;
            syms.value(&v)
        })));
    }
}

/// The program's initial state with the world's sensed values written in.
fn initial_state(
    world: &Arc<Mutex<Box<dyn WorldModel>>>,
    robot: usize,
    r: &RobotProgram,
) -> Result<State, RunError> {
    let mut state = act::initial_state(&r.prog)?;
    let mut sensed = Vec::new();
    let w = sched::lock(world);
    w.sense(robot, &mut sensed);
    state.time = w.time();
    let syms = Symbols::of(&r.prog);
    for (name, args, v) in sensed {
        let report = syms
            .sensed(&r.prog, &name, &args, &v)
            .map_err(|m| RunError::new(format!("the world's `{name}` for `{}`: {m}", r.name)))?;
        if let Some(Report::Sensed(f, args, v)) = report {
            state.set(&r.prog, f, &args, v);
        }
    }
    Ok(state)
}
