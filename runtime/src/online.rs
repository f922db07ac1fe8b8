//! Online execution: commit to the first transition, act through the environment, fold its
//! reports (completions, outcomes, exogenous events, sensing) into the state.

use crate::act;
use crate::env::{ActionCall, Environment, Report};
use crate::error::RunError;
use crate::event::{Event, call_text, line_of};
use crate::ir::*;
use crate::node::{Node, NodeId};
use crate::state::State;
use crate::trans::{Note, Semantics, Step, Tr};
use crate::value::{Shown, Value};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use readylog_lang::SourceMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

pub mod debug;
mod instant;

/// Limits of one run.
#[derive(Clone, Copy, Debug)]
pub struct RunOptions {
    /// Stop at this simulated time (seconds).
    pub until: f64,
    /// Stop after this many transitions.
    pub max_steps: u64,
    /// The seed of the run's RNG (`prob` choices).
    pub seed: u64,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            until: 3600.0,
            max_steps: 1_000_000,
            seed: 1,
        }
    }
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// Transitions taken.
    pub steps: u64,
    /// Actions done.
    pub actions: u64,
    /// Simulated time at the end.
    pub time: f64,
    /// Why it stopped: "final", the limit reached ("time limit"), or "interrupted" (the
    /// flag of [`Runner::cancel_when`] was set).
    pub ended: String,
    /// How often an executing `solve` policy reached its horizon with the rest of the body
    /// dropped.
    pub cuts: u64,
}

/// An online run of one program.
pub struct Runner<'p> {
    /// The semantics (node tables, plans).
    pub(crate) sem: Semantics<'p>,
    /// The engine's view of the world.
    pub(crate) state: State,
    /// What remains of the program.
    pub(crate) node: NodeId,
    opts: RunOptions,
    rng: ChaCha8Rng,
    sources: &'p SourceMap,
    steps: u64,
    actions: u64,
    cuts: u64,
    /// The transitions (and the notes made finding them) that the check for preemption
    /// computed at the configuration an action was halted in, so that the next step does
    /// not compute them again (a `solve` there would plan twice for one break).
    looked: Option<Looked>,
    /// Once set (by another thread: a signal handler), the run stops at the next step.
    cancel: Option<Arc<AtomicBool>>,
    /// The instant the run is at, to find time standing still.
    instant: instant::Instant,
    /// The size of the semantics' tables past which unreachable entries are collected.
    collect_at: usize,
}

/// The smallest table size at which a run collects what it can no longer reach.
const COLLECT_AT_LEAST: usize = 1 << 13;

/// Transitions computed at a configuration: remainder, state, transitions, notes.
type Looked = (NodeId, State, Vec<Tr>, Vec<Note>);

impl<'p> Runner<'p> {
    /// A run of procedure `proc` from `state`.
    #[must_use]
    pub fn new(
        prog: &'p Program,
        sources: &'p SourceMap,
        proc: ProcId,
        state: State,
        opts: RunOptions,
    ) -> Self {
        let mut sem = Semantics::new(prog);
        sem.time_limit = opts.until;
        let node = sem.call_node(proc, Vec::new());
        Runner {
            sem,
            state,
            node,
            opts,
            rng: ChaCha8Rng::seed_from_u64(opts.seed),
            sources,
            steps: 0,
            actions: 0,
            cuts: 0,
            looked: None,
            cancel: None,
            instant: instant::Instant::default(),
            collect_at: COLLECT_AT_LEAST,
        }
    }

    /// Makes [`Runner::run`] stop before its next step once `flag` is set (from another
    /// thread, such as a signal handler), returning the summary so far, ended `interrupted`.
    pub fn cancel_when(&mut self, flag: Arc<AtomicBool>) {
        self.cancel = Some(flag);
    }

    /// The semantics the run steps with (its node tables, plans and counters).
    #[must_use]
    pub fn semantics(&self) -> &Semantics<'p> {
        &self.sem
    }

    /// The semantics, to set what a run may change before it starts
    /// ([`Semantics::set_clock`]).
    pub fn semantics_mut(&mut self) -> &mut Semantics<'p> {
        &mut self.sem
    }

    /// The engine's view of the world now.
    #[must_use]
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Replaces the engine's view of the world between steps (a REPL applying an exogenous
    /// event to a paused run).
    pub fn set_state(&mut self, state: State) {
        self.state = state;
    }

    fn cancelled(&self) -> bool {
        self.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
    }

    fn prog(&self) -> &'p Program {
        self.sem.prog
    }

    /// Runs to the end, giving every event to `sink`.
    pub fn run(
        &mut self,
        env: &mut dyn Environment,
        sink: &mut dyn FnMut(&Event),
    ) -> Result<Summary, RunError> {
        self.run_loop(env, sink).map_err(|mut e| {
            // A failure names the procedures it happened in.
            if e.backtrace.is_empty() {
                e.backtrace = self.owners(self.node);
            }
            e
        })
    }

    /// Collects the semantics' tables once they hold more than `n` entries (and again at
    /// twice what stays): by default 8,192, so only long runs ever collect.
    pub fn collect_above(&mut self, n: usize) {
        self.collect_at = n;
    }

    /// Between two steps: drops what the current remainder no longer reaches once the tables
    /// have grown past the threshold ([`Semantics::collect`]).
    fn maybe_collect(&mut self) {
        if self.looked.is_some() || self.sem.table_size() <= self.collect_at {
            return;
        }
        let mut roots = [self.node];
        self.sem.collect(&mut roots);
        self.node = roots[0];
        self.collect_at = self.collect_at.max(2 * self.sem.table_size());
    }

    fn run_loop(
        &mut self,
        env: &mut dyn Environment,
        sink: &mut dyn FnMut(&Event),
    ) -> Result<Summary, RunError> {
        loop {
            self.maybe_collect();
            if self.cancelled() {
                return Ok(self.summary("interrupted"));
            }
            if self.steps >= self.opts.max_steps {
                return Err(RunError::new(format!(
                    "the run used up its budget of {} steps",
                    self.opts.max_steps
                ))
                .with_hint("raise it with `--max-steps N`"));
            }
            if self.state.time > self.opts.until {
                return Ok(self.summary("time limit"));
            }
            let trs = self.transitions()?;
            self.flush_notes(sink);
            if let Some(i) = trs.iter().position(|t| !matches!(t.step, Step::Wait(..))) {
                let i = self.choose(&trs, i);
                self.instant
                    .step(self.prog(), self.state.time, &trs, &trs[i])?;
                self.take(trs[i].clone(), env, sink)?;
                continue;
            }
            if trs.is_empty() && self.sem.is_final(self.node, &self.state)? {
                let s = self.summary("final");
                sink(&Event::End {
                    time: s.time,
                    steps: s.steps,
                    actions: s.actions,
                });
                return Ok(s);
            }
            if !self.wait(&trs, env, sink)? {
                return Err(self.stuck(&trs));
            }
        }
    }

    /// For a `prob`, flip the coin; otherwise the first transition.
    fn choose(&mut self, trs: &[Tr], i: usize) -> usize {
        if let Step::Chance { p, heads: true } = trs[i].step {
            if self.rng.random::<f64>() >= p && i + 1 < trs.len() {
                return i + 1;
            }
        }
        i
    }

    fn take(
        &mut self,
        t: Tr,
        env: &mut dyn Environment,
        sink: &mut dyn FnMut(&Event),
    ) -> Result<(), RunError> {
        self.steps += 1;
        match &t.step {
            Step::Action(a, args) => return self.act(*a, args.clone(), t.next, env, sink),
            Step::Report(vals) => {
                let prog = self.prog();
                let text: Vec<String> = vals
                    .iter()
                    .map(|v| match v {
                        Value::Text(s) => s.to_string(),
                        v => Shown {
                            value: v,
                            symbols: &prog.symbols,
                        }
                        .to_string(),
                    })
                    .collect();
                sink(&Event::Report {
                    time: self.state.time,
                    text: crate::event::join_report(text),
                });
            }
            Step::Chance { p, heads } => sink(&Event::Chance {
                time: self.state.time,
                p: *p,
                first: *heads,
            }),
            Step::Cut(stmt) => {
                self.cuts += 1;
                sink(&Event::Cut {
                    time: self.state.time,
                    line: line_of(self.prog().stmts[*stmt as usize].1, self.sources),
                });
            }
            Step::Tau | Step::Wait(..) => {}
        }
        self.node = t.next;
        Ok(())
    }

    fn act(
        &mut self,
        a: ActionId,
        args: std::sync::Arc<[Value]>,
        next: NodeId,
        env: &mut dyn Environment,
        sink: &mut dyn FnMut(&Event),
    ) -> Result<(), RunError> {
        let prog = self.prog();
        let call = ActionCall {
            action: a,
            args: args.clone(),
        };
        let started = self.state.time;
        let start_state = self.state.clone();
        let before = self.node;
        self.sem.exog_seen = false;
        if let (Some(loc), _) = self.frontier(before, &mut Vec::new(), 0) {
            let path = std::path::Path::new(&self.sources.get(loc.file).path);
            let file = path
                .file_name()
                .map_or(path.as_os_str(), |f| f)
                .to_string_lossy();
            env.position(&format!("{file}:{}", line_of(loc, self.sources)));
        }
        env.start(prog, &self.state, &call)?;
        loop {
            let mut sensed = false;
            for r in env.advance(prog, &self.state, None)? {
                match r {
                    Report::Done { outcome, sensed } => {
                        self.done(
                            a,
                            &args,
                            outcome.as_deref(),
                            sensed,
                            (started, &start_state),
                            env.now(),
                            sink,
                        )?;
                        self.node = next;
                        return Ok(());
                    }
                    Report::Exog(ev) => {
                        self.exog(&ev, env.now(), sink)?;
                        if self.preempted(before, &call, true)? {
                            env.halt()?;
                            sink(&Event::Halted {
                                time: self.state.time,
                                action: call_text(&prog.actions[a as usize].name, &args, prog),
                            });
                            return Ok(());
                        }
                    }
                    Report::Sensed(f, fargs, v) => {
                        sensed |= self.state.set(prog, f, &fargs, v);
                    }
                }
            }
            // A sensed change may wake a `whenever` of higher priority: halt for it.
            if sensed && self.preempted(before, &call, false)? {
                env.halt()?;
                sink(&Event::Halted {
                    time: env.now().max(self.state.time),
                    action: call_text(&prog.actions[a as usize].name, &args, prog),
                });
                return Ok(());
            }
        }
    }

    /// Whether, after an event, a higher-priority branch can act instead of the action in
    /// flight (its first transition is no longer this action). After an exogenous event
    /// (`strict`) another call of the same action counts as another action; after a sensed
    /// change it does not, so an action whose arguments read a sensed fluent is not restarted
    /// every cycle.
    fn preempted(
        &mut self,
        before: NodeId,
        call: &ActionCall,
        strict: bool,
    ) -> Result<bool, RunError> {
        let mut trs = Vec::new();
        let notes = self.sem.notes.len();
        self.sem.trans(before, &self.state, &mut trs)?;
        // A look at what could run instead is not a plan to report; when the action is
        // halted, the next step starts here, with these transitions and their notes.
        let made = self.sem.notes.split_off(notes);
        let preempted = match trs.first() {
            Some(t) => !matches!(&t.step, Step::Action(a, args)
                if *a == call.action && (!strict || *args == call.args)),
            None => false,
        };
        if preempted {
            self.looked = Some((before, self.state.clone(), trs, made));
        }
        Ok(preempted)
    }

    #[allow(clippy::too_many_arguments)]
    fn done(
        &mut self,
        a: ActionId,
        args: &[Value],
        outcome: Option<&str>,
        sensed: Option<Value>,
        (started, start): (f64, &State),
        now: f64,
        sink: &mut dyn FnMut(&Event),
    ) -> Result<(), RunError> {
        let prog = self.prog();
        let action = &prog.actions[a as usize];
        let idx = self.outcome_index(a, args, outcome)?;
        self.sem.last_outcome = Some(idx);
        // Effects are evaluated in the state the action started in, then laid over the state
        // now (which may hold newer sensed values and exogenous effects).
        let after = act::apply(prog, start, a, args, idx)?;
        let mut s = self.state.clone();
        s.overlay(start, &after);
        s.time = now;
        self.state = s;
        self.actions += 1;
        let name = call_text(&action.name, args, prog);
        let outcome = idx.map(|i| action.outcomes[i].name.clone());
        sink(&Event::Action {
            time: now,
            start: started,
            action: name,
            outcome,
        });
        if let (Some(v), Some((f, fargs))) = (sensed, &action.senses) {
            let mut frame = args.to_vec();
            frame.resize(action.locals as usize, Value::None);
            let fargs = crate::eval::Ctx::new(prog, &self.state).args(fargs, &mut frame)?;
            let shown = Shown {
                value: &v,
                symbols: &prog.symbols,
            }
            .to_string();
            sink(&Event::Sensed {
                time: now,
                fluent: call_text(&prog.fluents[*f as usize].name, &fargs, prog),
                value: shown,
            });
            self.state.set(prog, *f, &fargs, v);
        }
        Ok(())
    }

    /// The outcome that happened: named by the environment, or recognised by the outcomes'
    /// `observe` conditions (an outcome without one is the fallback).
    fn outcome_index(
        &self,
        a: ActionId,
        args: &[Value],
        named: Option<&str>,
    ) -> Result<Option<usize>, RunError> {
        let action = &self.prog().actions[a as usize];
        if action.outcomes.is_empty() {
            return Ok(None);
        }
        if let Some(n) = named {
            return action
                .outcomes
                .iter()
                .position(|o| o.name == n)
                .map(Some)
                .ok_or_else(|| {
                    RunError::new(format!(
                        "the environment reported outcome `{n}`, which `{}` does not declare",
                        action.name
                    ))
                });
        }
        let ctx = crate::eval::Ctx::new(self.prog(), &self.state);
        let mut fallback = None;
        for (i, o) in action.outcomes.iter().enumerate() {
            match &o.observe {
                Some(c) => {
                    let mut frame = args.to_vec();
                    frame.resize(action.locals as usize, Value::None);
                    if ctx.truth(c, &mut frame)? {
                        return Ok(Some(i));
                    }
                }
                None => fallback = fallback.or(Some(i)),
            }
        }
        fallback.map(Some).ok_or_else(|| {
            RunError::new(format!(
                "no outcome of `{}` matches what was observed",
                action.name
            ))
        })
    }

    fn exog(
        &mut self,
        ev: &ActionCall,
        now: f64,
        sink: &mut dyn FnMut(&Event),
    ) -> Result<(), RunError> {
        let prog = self.prog();
        let mut s = act::apply(prog, &self.state, ev.action, &ev.args, None)?;
        s.time = now;
        self.state = s;
        self.sem.exog_seen = true;
        sink(&Event::Exog {
            time: now,
            action: call_text(&prog.actions[ev.action as usize].name, &ev.args, prog),
        });
        Ok(())
    }

    /// Blocked or waiting: advance time to the earliest `wait_for` instant or the next event.
    fn wait(
        &mut self,
        trs: &[Tr],
        env: &mut dyn Environment,
        sink: &mut dyn FnMut(&Event),
    ) -> Result<bool, RunError> {
        let prog = self.prog();
        let open_world = env.next_event() == Some(f64::INFINITY);
        let mut target = env.next_event().unwrap_or(f64::INFINITY);
        for t in trs {
            if let Step::Wait(stmt, env_id) = &t.step {
                let Stmt::WaitFor(c) = &prog.stmts[*stmt as usize].0 else {
                    continue;
                };
                let frame = self.sem.frame(*env_id);
                if let Some(at) =
                    crate::wait::earliest(prog, &self.state, c, &frame, self.opts.until)?
                {
                    target = target.min(at);
                }
            }
        }
        if !target.is_finite() {
            if trs.is_empty() && !open_world {
                return Ok(false);
            }
            if !open_world {
                self.waits_can_end(trs)?;
            }
            // A `wait_for` that holds only after the time limit: the run ends at the limit.
            target = self.opts.until + 1e-9;
        }
        let from = self.state.time;
        let target = target.min(self.opts.until + 1e-9);
        for r in env.advance(prog, &self.state, Some(target))? {
            match r {
                Report::Exog(ev) => self.exog(&ev, env.now(), sink)?,
                Report::Sensed(f, a, v) => {
                    self.state.set(prog, f, &a, v);
                }
                Report::Done { .. } => {}
            }
        }
        self.state.time = env.now().max(self.state.time);
        if self.state.time > from {
            sink(&Event::Wait {
                time: from,
                until: self.state.time,
            });
        }
        Ok(true)
    }

    /// With no event due and no instant found at which a waited condition holds: an error
    /// when no waited condition can change with time (it never becomes true), or when the
    /// run has no time limit to end at (`--until inf`).
    fn waits_can_end(&self, trs: &[Tr]) -> Result<(), RunError> {
        let prog = self.prog();
        let waits: Vec<(&Ex, Loc)> = trs
            .iter()
            .filter_map(|t| match &t.step {
                Step::Wait(stmt, _) => match &prog.stmts[*stmt as usize] {
                    (Stmt::WaitFor(c), loc) => Some((c, *loc)),
                    _ => None,
                },
                _ => None,
            })
            .collect();
        let Some(&(_, loc)) = waits.first() else {
            return Ok(());
        };
        let timed = waits
            .iter()
            .any(|(c, _)| crate::wait::changes_with_time(prog, &self.state, c));
        if !timed {
            return Err(RunError::new(
                "no legal execution: the `wait_for` can never become true: no event is due \
                 and nothing in its condition changes with time",
            )
            .at(loc)
            .with_hint(
                "a `wait_for` ends by an exogenous event, a sensed value or time (`now`, a \
                 moving continuous fluent); this one waits for none of them",
            ));
        }
        if self.opts.until.is_infinite() {
            return Err(RunError::new(
                "the `wait_for` never holds: no instant at which its condition becomes true \
                 was found, and `--until inf` gives the run no time limit to end at",
            )
            .at(loc)
            .with_hint("give the run a time limit with `--until T`"));
        }
        Ok(())
    }

    /// The transitions of the configuration now, with their notes in `sem.notes`: those the
    /// preemption check computed here, if it did.
    fn transitions(&mut self) -> Result<Vec<Tr>, RunError> {
        if let Some((n, s, trs, notes)) = self.looked.take() {
            if n == self.node && s == self.state {
                self.sem.notes.extend(notes);
                return Ok(trs);
            }
        }
        let mut trs = Vec::new();
        self.sem.trans(self.node, &self.state, &mut trs)?;
        Ok(trs)
    }

    fn flush_notes(&mut self, sink: &mut dyn FnMut(&Event)) {
        let time = self.state.time;
        for n in std::mem::take(&mut self.sem.notes) {
            sink(&match n {
                Note::Planned { loc, steps, nodes } => Event::Plan {
                    time,
                    line: line_of(loc, self.sources),
                    steps,
                    nodes,
                },
                Note::Solved {
                    loc,
                    value,
                    success,
                    size,
                    stats,
                    time_ms,
                } => Event::Solve {
                    time,
                    line: line_of(loc, self.sources),
                    value,
                    success,
                    size,
                    nodes: stats.nodes,
                    hits: stats.cache_hits,
                    peak: stats.peak_table,
                    time_ms,
                },
                Note::Replan { loc, reason } => Event::Replan {
                    time,
                    line: line_of(loc, self.sources),
                    reason,
                },
            });
        }
    }

    fn summary(&self, ended: &str) -> Summary {
        Summary {
            steps: self.steps,
            actions: self.actions,
            time: self.state.time,
            ended: ended.to_string(),
            cuts: self.cuts,
        }
    }

    /// The error for a program with no legal step: where it is and why.
    fn stuck(&mut self, trs: &[Tr]) -> RunError {
        let mut callees = Vec::new();
        let (loc, why) = self.frontier(self.node, &mut callees, 0);
        let mut e = RunError::new(format!(
            "no legal execution: the program is stuck{}",
            why.map_or(String::new(), |w| format!(": {w}"))
        ));
        if let Some(loc) = loc {
            e = e.at(loc);
        }
        callees.reverse();
        callees.extend(self.owners(self.node));
        callees.dedup();
        e.backtrace = callees;
        if !trs.is_empty() {
            e = e.with_hint(
                "a `wait_for` condition never becomes true within the time limit (`--until`)",
            );
        } else if e.hint.is_none() {
            e = e.with_hint(
                "a `requires`, `test` or `pick` found nothing true and no exogenous event is due",
            );
        }
        e
    }

    /// The first statement of a remainder and, when it is an action or test, why it cannot go.
    fn frontier(
        &mut self,
        n: NodeId,
        callees: &mut Vec<String>,
        depth: u32,
    ) -> (Option<Loc>, Option<String>) {
        if depth > 64 {
            return (None, None);
        }
        let prog = self.prog();
        match self.sem.nodes.get(n) {
            Node::List { list, pos, env } => {
                let sid = prog.lists[list as usize][pos as usize];
                let head = self.sem.nodes.intern(Node::Stmt { stmt: sid, env });
                self.frontier(head, callees, depth + 1)
            }
            Node::Stmt { stmt, env } => {
                let (s, loc) = &prog.stmts[stmt as usize];
                if let Stmt::Call(p, args) = s {
                    let frame = &mut self.sem.frame(env);
                    if let Ok(args) = crate::eval::Ctx::new(prog, &self.state).args(args, frame) {
                        callees.push(prog.procs[*p as usize].name.clone());
                        let body = self.sem.call_node(*p, args);
                        return self.frontier(body, callees, depth + 1);
                    }
                }
                let why = match s {
                    Stmt::Action(a, args) => {
                        let frame = &mut self.sem.frame(env);
                        let args = crate::eval::Ctx::new(prog, &self.state)
                            .args(args, frame)
                            .unwrap_or_default();
                        Some(format!(
                            "the `requires` of `{}` is false",
                            call_text(&prog.actions[*a as usize].name, &args, prog)
                        ))
                    }
                    Stmt::Test(_) => Some("the `test` is false".to_string()),
                    Stmt::Fail => Some("`fail` reached".to_string()),
                    Stmt::Search(..) => {
                        Some("`search` found no execution to a final state".to_string())
                    }
                    _ => None,
                };
                (Some(*loc), why)
            }
            Node::Seq(a, _)
            | Node::Conc(a, _)
            | Node::PConc(a, _)
            | Node::WithCtrl { body: a, .. } => self.frontier(a, callees, depth + 1),
            Node::Planned { stmt, .. } | Node::Policy(crate::node::PolicyPos { stmt, .. }) => {
                (Some(prog.stmts[stmt as usize].1), None)
            }
            Node::Nil => (None, None),
        }
    }

    /// The procedures a remainder is inside, innermost first (at most 64): those of its
    /// first part, then the first procedure of each later part of its sequences. Walked in
    /// loops, so a remainder a million calls deep costs no stack.
    fn owners(&self, n: NodeId) -> Vec<String> {
        let nodes = &self.sem.nodes;
        // Down to the innermost first part, keeping the rest of each sequence on the way.
        let mut rests = Vec::new();
        let mut head = n;
        loop {
            match nodes.get(head) {
                Node::Seq(a, b) => {
                    rests.push(b);
                    head = a;
                }
                Node::Conc(a, _) | Node::PConc(a, _) | Node::WithCtrl { body: a, .. } => head = a,
                _ => break,
            }
        }
        let mut out: Vec<String> = self.owner(head).into_iter().collect();
        for rest in rests.into_iter().rev() {
            let mut part = rest;
            loop {
                let (first, next) = match nodes.get(part) {
                    Node::Seq(a, b) => (a, Some(b)),
                    _ => (part, None),
                };
                if let Some(p) = self.first_owner(first) {
                    if out.last() != Some(&p) {
                        out.push(p);
                    }
                }
                if out.len() >= 64 {
                    return out;
                }
                match next {
                    Some(b) => part = b,
                    None => break,
                }
            }
        }
        out
    }

    /// The innermost procedure of a part of a remainder: that of its first part.
    fn first_owner(&self, mut n: NodeId) -> Option<String> {
        loop {
            match self.sem.nodes.get(n) {
                Node::Seq(a, _)
                | Node::Conc(a, _)
                | Node::PConc(a, _)
                | Node::WithCtrl { body: a, .. } => n = a,
                _ => return self.owner(n),
            }
        }
    }

    /// The procedure a remainder that is not a sequence nor concurrent branches is in.
    fn owner(&self, n: NodeId) -> Option<String> {
        let prog = self.prog();
        let list = match self.sem.nodes.get(n) {
            Node::List { list, .. } => list,
            // An executing policy: the procedure of its `solve` statement; a statement alone
            // (the last of its list, or a loop again): its list's procedure.
            Node::Policy(crate::node::PolicyPos { stmt, .. }) | Node::Stmt { stmt, .. } => {
                prog.lists.iter().position(|l| l.contains(&stmt))? as ListId
            }
            _ => return None,
        };
        let p = prog.list_owner.get(list as usize).copied().flatten()?;
        Some(prog.procs[p as usize].name.clone())
    }
}
