//! The scheduler: one world, one program thread per robot, stepped in one deterministic
//! order. Program threads run one at a time (the others wait for the scheduler's answer), so
//! a run does not depend on thread timing; planning takes no simulated time.

use super::convert::instance_key;
use super::link::{SharedWrite, ToRobot, ToWorld, WReport};
use super::shared::{Applied, Table};
use crate::model::{Frame, WVal, WorldEvent, WorldModel};
use crate::params::SimParams;
use readylog_runtime::event::Event;
use readylog_runtime::{RunError, Summary};
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender};
use std::sync::{Arc, Mutex, MutexGuard};

/// Hooks a run calls as it goes; `()` does nothing.
pub trait Observer {
    /// A program event of robot `robot`.
    fn event(&mut self, _robot: &str, _e: &Event) {}
    /// A world frame (at the frame rate).
    fn frame(&mut self, _f: &Frame) {}
    /// Once per program cycle: the simulated time and the world's status line.
    fn tick(&mut self, _time: f64, _status: &str) {}
    /// What the world says about robot `robot`'s skill at `time` (why it failed).
    fn note(&mut self, _robot: &str, _time: f64, _text: &str) {}
}

impl Observer for () {}

/// How a robot's program is doing.
#[derive(Debug)]
enum Phase {
    /// Running (the scheduler waits for its next message).
    Running,
    /// Waiting for something to happen, or time `until`.
    Waiting(Option<f64>),
    /// Its program ended.
    Finished(Result<Option<Summary>, RunError>),
}

/// The scheduler's view of one robot.
struct Slot {
    name: String,
    team: String,
    tx: Sender<ToRobot>,
    phase: Phase,
    queue: Vec<WReport>,
    /// A program-local action in flight ends at this time.
    local_until: Option<f64>,
    /// A skill is in flight.
    busy: bool,
    /// The action text in flight and where in the program it is, for frames.
    action: Option<String>,
    /// The sensed values last delivered.
    sensed: HashMap<String, WVal>,
}

impl Slot {
    /// Whether this robot's program can still act before `duration` without an event from
    /// the world: a skill or a program-local action is in flight, a report waits for it, or
    /// it waits for a time within the run (a `wait_for` on `now`; a wait that only ends
    /// past the run asks for a time after `duration`).
    fn can_act(&self, duration: f64) -> bool {
        match self.phase {
            Phase::Finished(_) => false,
            Phase::Running => true,
            Phase::Waiting(until) => {
                self.busy
                    || self.local_until.is_some()
                    || !self.queue.is_empty()
                    || until.is_some_and(|u| u <= duration)
            }
        }
    }
}

/// What a run produced.
#[derive(Debug)]
pub struct Outcome {
    /// Simulated time at the end.
    pub time: f64,
    /// Each robot's end: its summary, `None` when the scenario ended first, or its error.
    pub ends: Vec<(String, Result<Option<Summary>, RunError>)>,
    /// The world's metrics at the end.
    pub metrics: Vec<(String, f64)>,
    /// The world's status line at the end.
    pub status: String,
    /// The run was stopped by its cancel flag (`RunLimits::cancel`) before its end.
    pub interrupted: bool,
}

/// The scheduler of one run.
pub(crate) struct Sched<'o> {
    world: Arc<Mutex<Box<dyn WorldModel>>>,
    slots: Vec<Slot>,
    rx: Receiver<(usize, ToWorld)>,
    teams: Table,
    /// Shared writes to deliver at the next cycle: (team, writer, report).
    pending: Vec<(String, Option<usize>, usize, WReport)>,
    params: SimParams,
    observer: &'o mut dyn Observer,
    now: f64,
}

impl<'o> Sched<'o> {
    pub(crate) fn new(
        world: Arc<Mutex<Box<dyn WorldModel>>>,
        robots: Vec<(String, String, Sender<ToRobot>)>,
        rx: Receiver<(usize, ToWorld)>,
        params: SimParams,
        observer: &'o mut dyn Observer,
    ) -> Self {
        let now = lock(&world).time();
        let slots = robots
            .into_iter()
            .map(|(name, team, tx)| Slot {
                name,
                team,
                tx,
                phase: Phase::Running,
                queue: Vec::new(),
                local_until: None,
                busy: false,
                action: None,
                sensed: HashMap::new(),
            })
            .collect();
        Sched {
            world,
            slots,
            rx,
            teams: Table::default(),
            pending: Vec::new(),
            params,
            observer,
            now,
        }
    }

    /// Runs until `duration`, until every program ended, until the world has nothing left to
    /// do while no program can act by itself, or until `cancel` is set (checked before every
    /// world step).
    pub(crate) fn run(mut self, duration: f64, cancel: Option<&AtomicBool>) -> Outcome {
        for i in 0..self.slots.len() {
            self.sense(i);
            self.slots[i].queue.clear();
            self.resume(i, ToRobot::Ok);
        }
        let per_cycle = self.params.steps_per(self.params.cycle_hz);
        let per_frame = self.params.steps_per(self.params.frame_hz);
        self.emit_frame();
        let mut k: u64 = 0;
        let mut events = Vec::new();
        let mut interrupted = false;
        while self.now < duration - 1e-9 && !self.all_finished() && !self.quiet_end(duration) {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                interrupted = true;
                break;
            }
            self.now = {
                let mut w = lock(&self.world);
                w.step(self.params.dt);
                w.take_events(&mut events);
                w.time()
            };
            k += 1;
            for e in events.drain(..) {
                self.exog(e);
            }
            if k % per_cycle == 0 {
                self.cycle();
            }
            for i in 0..self.slots.len() {
                self.wake(i);
            }
            if k % per_frame == 0 {
                self.emit_frame();
            }
        }
        self.finish(interrupted)
    }

    fn all_finished(&self) -> bool {
        self.slots
            .iter()
            .all(|s| matches!(s.phase, Phase::Finished(_)))
    }

    /// Whether the run is over before its duration: the world has nothing left to do and
    /// no program can do anything more by itself (see [`Slot::can_act`]), nor is a
    /// teammate's shared write on its way.
    fn quiet_end(&self, duration: f64) -> bool {
        self.pending.is_empty()
            && !self.slots.iter().any(|s| s.can_act(duration))
            && lock(&self.world).finished()
    }

    fn exog(&mut self, e: WorldEvent) {
        for (i, s) in self.slots.iter_mut().enumerate() {
            if e.robot.is_none_or(|r| r == i) {
                s.queue.push(WReport::Exog(e.name.clone(), e.args.clone()));
            }
        }
    }

    /// A program cycle: sensed values that changed, teammates' shared writes, the status.
    fn cycle(&mut self) {
        for i in 0..self.slots.len() {
            self.sense(i);
        }
        for (team, only, writer, r) in std::mem::take(&mut self.pending) {
            for (i, s) in self.slots.iter_mut().enumerate() {
                let to = match only {
                    Some(o) => i == o,
                    None => i != writer && s.team == team,
                };
                if to {
                    s.queue.push(r.clone());
                }
            }
        }
        let status = lock(&self.world).status();
        self.observer.tick(self.now, &status);
    }

    fn sense(&mut self, i: usize) {
        let mut out = Vec::new();
        lock(&self.world).sense(i, &mut out);
        let s = &mut self.slots[i];
        for (name, args, v) in out {
            let key = instance_key(&name, &args);
            if s.sensed.get(&key) != Some(&v) {
                s.sensed.insert(key, v.clone());
                s.queue.push(WReport::Sensed(name, args, v));
            }
        }
    }

    /// Answers a waiting robot when something is there for it, and lets it run.
    fn wake(&mut self, i: usize) {
        let Phase::Waiting(until) = self.slots[i].phase else {
            return;
        };
        if let Some(reports) = self.deliverable(i, until) {
            self.resume(i, ToRobot::Reports(self.now, reports));
        }
    }

    fn deliverable(&mut self, i: usize, until: Option<f64>) -> Option<Vec<WReport>> {
        let now = self.now;
        let s = &mut self.slots[i];
        if s.local_until.is_some_and(|t| t <= now + 1e-9) {
            s.local_until = None;
            s.action = None;
            s.queue.push(WReport::Done {
                outcome: None,
                sensed: None,
            });
        } else if s.busy {
            if let Some(d) = lock(&self.world).take_done(i) {
                if let Some(why) = &d.reason {
                    let skill = s.action.as_deref().unwrap_or("the skill");
                    let text = format!("{skill}: {}: {why}", d.outcome);
                    self.observer.note(&s.name, now, &text);
                }
                s.busy = false;
                s.action = None;
                s.queue.push(WReport::Done {
                    outcome: Some(d.outcome),
                    sensed: d.sensed,
                });
            }
        }
        // A deadline is answered at the first step at or after it, never before: a program
        // answered before its time (`wait_for now > 0.5` asks for the double after 0.5)
        // would find its condition still false and ask for the same instant again, forever.
        // So a program asking for its time limit plus 1e-9 ("past the end") is not answered
        // at the limit itself, the run's last step.
        if !s.queue.is_empty() || until.is_some_and(|u| u <= now) {
            return Some(std::mem::take(&mut s.queue));
        }
        None
    }

    /// Sends `m` to robot `i` and serves it until it waits or ends.
    fn resume(&mut self, i: usize, m: ToRobot) {
        if matches!(self.slots[i].phase, Phase::Finished(_)) {
            return;
        }
        self.slots[i].phase = Phase::Running;
        let _ = self.slots[i].tx.send(m);
        loop {
            let Ok((from, msg)) = self.rx.recv() else {
                self.slots[i].phase = Phase::Finished(Err(RunError::new(
                    "internal error: a robot's program thread stopped without a word",
                )));
                return;
            };
            debug_assert_eq!(from, i, "only the resumed robot runs");
            match msg {
                ToWorld::Event(e) => self.observer.event(&self.slots[i].name, &e),
                ToWorld::Start {
                    action,
                    args,
                    local,
                    at,
                } => {
                    let answer = self.start(i, &action, &args, local, at);
                    let _ = self.slots[i].tx.send(answer);
                }
                ToWorld::Halt => {
                    let s = &mut self.slots[i];
                    if s.busy {
                        lock(&self.world).halt(i);
                    }
                    s.busy = false;
                    s.local_until = None;
                    s.action = None;
                    let _ = s.tx.send(ToRobot::Ok);
                }
                ToWorld::Advance { until, writes } => {
                    self.writes(i, writes);
                    if let Some(r) = self.deliverable(i, until) {
                        let _ = self.slots[i].tx.send(ToRobot::Reports(self.now, r));
                    } else {
                        self.slots[i].phase = Phase::Waiting(until);
                        return;
                    }
                }
                ToWorld::Finished(r) => {
                    self.slots[i].phase = Phase::Finished(r);
                    return;
                }
            }
        }
    }

    fn start(
        &mut self,
        i: usize,
        action: &str,
        args: &[WVal],
        local: Option<f64>,
        at: Option<String>,
    ) -> ToRobot {
        let mut text = format!(
            "{action}({})",
            args.iter().map(show).collect::<Vec<_>>().join(", ")
        );
        if let Some(at) = at {
            text = format!("{text} at {at}");
        }
        let s = &mut self.slots[i];
        match local {
            Some(d) => s.local_until = Some(self.now + d.max(0.0)),
            None => {
                if let Err(m) = lock(&self.world).start(i, action, args) {
                    return ToRobot::Failed(m);
                }
                s.busy = true;
            }
        }
        s.action = Some(text);
        ToRobot::Ok
    }

    fn writes(&mut self, i: usize, writes: Vec<SharedWrite>) {
        let team = self.slots[i].team.clone();
        for w in writes {
            match self.teams.write(&team, &w) {
                Applied::Accepted => self.pending.push((
                    team.clone(),
                    None,
                    i,
                    WReport::Sensed(w.name, w.args, w.value),
                )),
                Applied::Refused(cur) => self.pending.push((
                    team.clone(),
                    Some(i),
                    i,
                    WReport::Sensed(w.name, w.args, cur),
                )),
            }
        }
    }

    fn emit_frame(&mut self) {
        let mut f = lock(&self.world).frame();
        for b in &mut f.bodies {
            if let Some(s) = self.slots.iter().find(|s| s.name == b.name) {
                b.program.clone_from(&s.action);
            }
        }
        self.observer.frame(&f);
    }

    /// Stops every program still running and collects the ends.
    fn finish(mut self, interrupted: bool) -> Outcome {
        self.emit_frame();
        for s in &mut self.slots {
            if matches!(s.phase, Phase::Waiting(_)) {
                let _ = s.tx.send(ToRobot::Stop);
                s.phase = Phase::Running;
            }
        }
        // Each stopped program answers with `Finished`; events may come before it.
        while self.slots.iter().any(|s| matches!(s.phase, Phase::Running)) {
            let Ok((from, msg)) = self.rx.recv() else {
                break;
            };
            match msg {
                ToWorld::Event(e) => self.observer.event(&self.slots[from].name, &e),
                ToWorld::Finished(r) => self.slots[from].phase = Phase::Finished(r),
                _ => {
                    let _ = self.slots[from].tx.send(ToRobot::Stop);
                }
            }
        }
        let w = lock(&self.world);
        Outcome {
            time: self.now,
            metrics: w.metrics(),
            status: w.status(),
            interrupted,
            ends: self
                .slots
                .into_iter()
                .map(|s| {
                    let end = match s.phase {
                        Phase::Finished(r) => r,
                        _ => Ok(None),
                    };
                    (s.name, end)
                })
                .collect(),
        }
    }
}

/// Locks the world; a poisoned lock (a panic elsewhere) still gives the world.
pub(crate) fn lock(w: &Mutex<Box<dyn WorldModel>>) -> MutexGuard<'_, Box<dyn WorldModel>> {
    w.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn show(v: &WVal) -> String {
    match v {
        WVal::Bool(b) => b.to_string(),
        WVal::Int(i) => i.to_string(),
        WVal::Real(r) => format!("{r}"),
        WVal::Text(t) => format!("{t:?}"),
        WVal::Sym(s) => s.clone(),
        WVal::Vec2(x, y) => format!("vec2({x}, {y})"),
        WVal::Pose(x, y, t) => format!("pose({x}, {y}, {t})"),
        WVal::None => "none".into(),
        WVal::List(items) => format!(
            "[{}]",
            items.iter().map(show).collect::<Vec<_>>().join(", ")
        ),
    }
}
