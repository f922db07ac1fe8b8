//! Trans and Final (ConGolog/IndiGolog transition semantics) for every statement.
//!
//! A transition is a step (an action, a silent step, a report, a wait, a coin flip) and the
//! remainder after it. Transitions are enumerated in the order online execution prefers
//! them: the first is what the online interpreter commits to.

use crate::error::RunError;
use crate::eval::Ctx;
use crate::ir::*;
use crate::limits::{STACK_RED_ZONE, STACK_SEGMENT};
use crate::node::{EnvId, Node, NodeId, Nodes};
use crate::plan::Plan;
use crate::state::State;
use crate::value::Value;
use std::sync::Arc;

/// One step of a transition.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// A primitive action with its arguments.
    Action(ActionId, Arc<[Value]>),
    /// A silent step (`test`, a search that starts...).
    Tau,
    /// `report`: values for the trace.
    Report(Arc<[Value]>),
    /// `wait_for`: block until the condition of the statement holds.
    Wait(StmtId, EnvId),
    /// An executing `solve` policy (of the statement given) reached its horizon while the
    /// body could not end there: the rest of the body is dropped (a silent step, for the
    /// trace).
    Cut(StmtId),
    /// `prob p`: `heads` is taken with probability `p`.
    Chance {
        /// The probability of heads.
        p: f64,
        /// Which side this transition takes.
        heads: bool,
    },
}

/// A transition: the step and the remainder after it.
#[derive(Clone, Debug)]
pub struct Tr {
    /// The step.
    pub step: Step,
    /// The remainder.
    pub next: NodeId,
}

/// Something to record in the trace that happened while computing transitions.
#[derive(Clone, Debug, PartialEq)]
pub enum Note {
    /// A search found a plan.
    Planned {
        /// Where the search is.
        loc: Loc,
        /// Number of steps.
        steps: usize,
        /// Nodes expanded.
        nodes: u64,
    },
    /// `solve` computed a policy.
    Solved {
        /// Where the `solve` is.
        loc: Loc,
        /// The expected value.
        value: f64,
        /// The success probability.
        success: f64,
        /// Policy nodes.
        size: usize,
        /// Configurations expanded, table hits, peak table size.
        stats: crate::dt::SolveStats,
        /// Wall-clock planning time, when a clock is set ([`Semantics::set_clock`]).
        time_ms: Option<f64>,
    },
    /// A plan no longer fits the world; searching again.
    Replan {
        /// Where the search is.
        loc: Loc,
        /// Why.
        reason: String,
    },
}

/// The transition semantics of one program, with its node tables and plans.
pub struct Semantics<'p> {
    /// The program.
    pub(crate) prog: &'p Program,
    /// Hash-consed remainders.
    pub(crate) nodes: Nodes,
    /// Plans found by `search`.
    pub(crate) plans: Vec<Plan>,
    /// True while a search explores (nested searches are then plain bodies).
    pub(crate) searching: bool,
    /// Trace notes produced since the last call to `take_notes`.
    pub(crate) notes: Vec<Note>,
    /// The time limit for `wait_for` look-ahead.
    pub(crate) time_limit: f64,
    /// Policies found by `solve`.
    pub(crate) policies: crate::dt::Policies,
    /// Whether `solve` memoises (on by default).
    pub(crate) memo: bool,
    /// A wall clock to time each `solve` with (none by default: traces stay deterministic).
    pub(crate) clock: Option<crate::dt::Clock>,
    /// Online: the outcome of the last action done (`Some(None)` for a deterministic one),
    /// so an executing policy follows the branch of the outcome that happened.
    pub(crate) last_outcome: Option<Option<usize>>,
    /// Online: an exogenous event happened since the last action started (it invalidates
    /// an executing policy's expectations).
    pub(crate) exog_seen: bool,
    /// Per executing `solve` (statement, frame): how often it planned again, and where
    /// (position and state, hashed) it last did.
    pub(crate) replans: rustc_hash::FxHashMap<(StmtId, EnvId), (u32, Option<u64>)>,
    /// How many plans `solve` has made (each is reported once in the notes, unless it was
    /// made only to look at what could run).
    pub(crate) plans_made: u64,
    /// While set, `is_final` answers whether `solve` may stop: a `pconc` branch that can
    /// step takes precedence over stopping ([`Semantics::stop_or_trans`]).
    pub(crate) stop_rule: bool,
    /// While `solve` records an expansion: the questions asked of the state
    /// (`dt/tape.rs`).
    pub(crate) tape: Option<crate::dt::tape::Tape>,
    depth: u32,
    /// Which remainders can never be final (so Final need not be asked of them).
    never_final: crate::plan::never_final::NeverFinal,
    /// What follows the node being expanded (`Nil` at the top): every transition found
    /// has its remainder followed by it. Passing the rest of a sequence down, instead of
    /// appending it to each remainder on the way back, builds remainders that nest to the
    /// right (see [`Nodes::seq`]) at constant cost per level.
    cont: NodeId,
    /// A buffer for the arguments of actions.
    args: Vec<Value>,
    /// The arguments of actions without any, shared.
    no_args: Arc<[Value]>,
}

impl<'p> Semantics<'p> {
    /// After [`Semantics::collect`]: the frames in the replanning budgets renumbered (those
    /// of dropped frames go) and the never-final answers, kept by remainder, forgotten.
    pub(crate) fn renumbered(&mut self, r: &crate::collect::Renumber) {
        self.replans = std::mem::take(&mut self.replans)
            .into_iter()
            .filter_map(|((s, e), v)| r.env(e).map(|e| ((s, e), v)))
            .collect();
        self.never_final = Default::default();
    }

    /// Semantics for a program.
    #[must_use]
    pub fn new(prog: &'p Program) -> Self {
        Semantics {
            prog,
            nodes: Nodes::new(),
            plans: Vec::new(),
            searching: false,
            notes: Vec::new(),
            time_limit: 3600.0,
            policies: crate::dt::Policies::default(),
            memo: true,
            clock: None,
            last_outcome: None,
            exog_seen: false,
            replans: Default::default(),
            plans_made: 0,
            stop_rule: false,
            tape: None,
            depth: 0,
            never_final: Default::default(),
            cont: 0,
            args: Vec::new(),
            no_args: Arc::from(Vec::new()),
        }
    }

    /// Times each `solve` with `clock` (a wall clock makes traces differ between runs:
    /// `--timings` only); `None`, the default, times nothing.
    pub fn set_clock(&mut self, clock: Option<crate::dt::Clock>) {
        self.clock = clock;
    }

    /// How many plans `solve` has made.
    #[must_use]
    pub fn plans_made(&self) -> u64 {
        self.plans_made
    }

    /// The node that runs procedure `p` with arguments.
    pub fn call_node(&mut self, p: ProcId, args: Vec<Value>) -> NodeId {
        let pr = &self.prog.procs[p as usize];
        let mut frame = args;
        frame.resize(pr.locals as usize, Value::None);
        let (body, env) = (pr.body, self.nodes.env(frame));
        self.list(body, 0, env)
    }

    /// The node for a list from `pos`. Each remainder has one form: the last statement of
    /// a list is its statement's node, and a statement followed by the rest of its list is
    /// the list's node (see `trans_list`), so a loop back to the same
    /// configuration comes back to the same node.
    pub fn list(&mut self, list: ListId, pos: u32, env: EnvId) -> NodeId {
        let stmts = &self.prog.lists[list as usize];
        match stmts.len().checked_sub(pos as usize + 1) {
            None => 0,
            Some(0) => self.nodes.intern(Node::Stmt {
                stmt: stmts[pos as usize],
                env,
            }),
            Some(_) => self.nodes.intern(Node::List { list, pos, env }),
        }
    }

    pub(crate) fn frame(&self, env: EnvId) -> Vec<Value> {
        crate::eval::frame_of(self.nodes.env_values(env))
    }

    /// Runs `k` on a frame holding the values of `env` (from the pool of frames).
    pub(crate) fn with_env<T>(&self, env: EnvId, k: impl FnOnce(&mut Vec<Value>) -> T) -> T {
        crate::eval::with_frame(self.nodes.env_values(env), 0, k)
    }

    /// The condition `e` of statement `sid` in frame `env` and state `s` (by its compiled
    /// form when the statement has one).
    pub(crate) fn cond(
        &mut self,
        sid: StmtId,
        e: &Ex,
        env: EnvId,
        s: &State,
    ) -> Result<bool, RunError> {
        let ctx = Ctx::new(self.prog, s);
        let b = match self.prog.code().conds.get(sid as usize) {
            Some(Some(c)) => self.with_env(env, |f| ctx.run_cond(c, f)),
            _ => self.with_env(env, |f| ctx.truth(e, f)),
        }?;
        self.heard_cond(sid, e, env, b);
        Ok(b)
    }

    /// Whether remainder `n` is final in no state (its structure rules it out).
    pub(crate) fn never_final(&mut self, n: NodeId) -> bool {
        self.never_final.never(self.prog, &self.nodes, n)
    }

    pub(crate) fn loc(&self, stmt: StmtId) -> Loc {
        self.prog.stmts[stmt as usize].1
    }

    /// Appends every transition of `n` in `s` to `out`, in online preference order.
    pub fn trans(&mut self, n: NodeId, s: &State, out: &mut Vec<Tr>) -> Result<(), RunError> {
        let outer = std::mem::take(&mut self.cont);
        let r = self.trans_node(n, s, out);
        self.cont = outer;
        r
    }

    /// Runs `k` with `then` in front of what follows (see [`Semantics::cont`]), which is as
    /// it was again when `k` returns.
    fn then<T>(
        &mut self,
        then: NodeId,
        k: impl FnOnce(&mut Self) -> Result<T, RunError>,
    ) -> Result<T, RunError> {
        let outer = self.cont;
        self.cont = self.nodes.seq(then, outer);
        let r = k(self);
        self.cont = outer;
        r
    }

    /// The remainder `x` followed by what follows the node being expanded.
    fn followed(&mut self, x: NodeId) -> NodeId {
        self.nodes.seq(x, self.cont)
    }

    /// Puts what follows the node being expanded behind the remainders of `out`, found
    /// without it.
    fn wrap_cont(&mut self, out: &mut [Tr]) {
        if self.cont != 0 {
            let cont = self.cont;
            self.wrap(out, |ns, x| ns.seq(x, cont));
        }
    }

    /// Runs `k` one level deeper: the guard of the recursion that a program can make as
    /// deep as it likes (procedure calls, `conc`, `pconc` and `with_ctrl` nodes inside each
    /// other; sequences are walked in loops). Deeper than [`Limits::depth`] is an error; the
    /// stack is grown when less than [`STACK_RED_ZONE`] is left. The depth is one less again
    /// when `k` returns, whatever it returns.
    ///
    /// [`Limits::depth`]: crate::limits::Limits::depth
    pub(crate) fn nested<T>(
        &mut self,
        k: impl FnOnce(&mut Self) -> Result<T, RunError>,
    ) -> Result<T, RunError> {
        if self.depth >= self.prog.limits.depth {
            return Err(self.prog.limits.too_deep());
        }
        self.depth += 1;
        let r = stacker::maybe_grow(STACK_RED_ZONE, STACK_SEGMENT, || k(self));
        self.depth -= 1;
        r
    }

    /// What `trans` gives for the node of `list` from `pos` in frame `env`, without
    /// interning that node.
    fn trans_list_at(
        &mut self,
        list: ListId,
        pos: u32,
        env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        if pos as usize >= self.prog.lists[list as usize].len() {
            return Ok(());
        }
        self.trans_list(list, pos, env, s, out)
    }

    fn wrap(&mut self, out: &mut [Tr], f: impl Fn(&mut Nodes, NodeId) -> NodeId) {
        for t in out {
            t.next = f(&mut self.nodes, t.next);
        }
    }

    fn trans_node(&mut self, n: NodeId, s: &State, out: &mut Vec<Tr>) -> Result<(), RunError> {
        match self.nodes.get(n) {
            Node::Nil => Ok(()),
            Node::List { list, pos, env } => self.trans_list(list, pos, env, s, out),
            Node::Stmt { stmt, env } => self.trans_stmt(stmt, env, s, out),
            Node::Seq(a, b) => self.trans_seq(a, b, s, out),
            Node::Conc(a, b) => self.nested(|sem| {
                let start = out.len();
                sem.trans(a, s, out)?;
                sem.wrap(&mut out[start..], |ns, x| conc(ns, x, b));
                let mid = out.len();
                sem.trans(b, s, out)?;
                sem.wrap(&mut out[mid..], |ns, x| conc(ns, a, x));
                sem.wrap_cont(&mut out[start..]);
                Ok(())
            }),
            Node::PConc(a, b) => self.nested(|sem| {
                let start = out.len();
                sem.trans(a, s, out)?;
                sem.wrap(&mut out[start..], |ns, x| pconc(ns, x, b));
                if out.len() == start {
                    sem.trans(b, s, out)?;
                    sem.wrap(&mut out[start..], |ns, x| pconc(ns, a, x));
                }
                sem.wrap_cont(&mut out[start..]);
                Ok(())
            }),
            Node::WithCtrl { stmt, env, body } => self.nested(|sem| {
                let start = out.len();
                sem.trans_with_ctrl(stmt, env, body, s, out)?;
                sem.wrap_cont(&mut out[start..]);
                Ok(())
            }),
            Node::Planned {
                stmt,
                env,
                plan,
                pos,
            } => {
                self.opaque();
                let start = out.len();
                self.trans_planned(stmt, env, plan, pos, s, out)?;
                self.wrap_cont(&mut out[start..]);
                Ok(())
            }
            Node::Policy(pos) => {
                self.opaque();
                let start = out.len();
                self.trans_policy(pos, s, out)?;
                self.wrap_cont(&mut out[start..]);
                Ok(())
            }
        }
    }

    /// Trans of the sequence `a; b`, along its spine (see [`Nodes::seq`]) in a loop: a step
    /// of each part whose parts before it are all final.
    fn trans_seq(
        &mut self,
        mut a: NodeId,
        mut b: NodeId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        loop {
            self.then(b, |sem| sem.trans_node(a, s, out))?;
            if self.never_final(a) || !self.is_final(a, s)? {
                return Ok(());
            }
            match self.nodes.get(b) {
                Node::Seq(x, y) => (a, b) = (x, y),
                _ => return self.trans_node(b, s, out),
            }
        }
    }

    fn trans_with_ctrl(
        &mut self,
        stmt: StmtId,
        env: EnvId,
        body: NodeId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let Stmt::WithCtrl(c, _) = &self.prog.stmts[stmt as usize].0 else {
            return Ok(());
        };
        if self
            .cond(stmt, c, env, s)
            .map_err(|e| e.at(self.loc(stmt)))?
        {
            let start = out.len();
            self.trans(body, s, out)?;
            self.wrap(&mut out[start..], |ns, x| {
                if ns.get(x) == Node::Nil {
                    0
                } else {
                    ns.intern(Node::WithCtrl { stmt, env, body: x })
                }
            });
        }
        Ok(())
    }

    /// Trans of the statements of `list` from `pos`, in a loop over the statements: a step
    /// of the first, and of each later one while those before it are final.
    fn trans_list(
        &mut self,
        list: ListId,
        mut pos: u32,
        mut env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        while let Some(&sid) = self.prog.lists[list as usize].get(pos as usize) {
            pos += 1;
            self.visit(sid);
            if let Stmt::Let(slot, e) = &self.prog.stmts[sid as usize].0 {
                env = self
                    .bind_let(sid, *slot, e, env, s)
                    .map_err(|e| e.at(self.loc(sid)))?;
                continue;
            }
            // The head statement's node is not interned: `trans` and `is_final` of it are
            // `trans_stmt` and `final_stmt`.
            let rest = self.list(list, pos, env);
            let start = out.len();
            self.then(rest, |sem| sem.trans_stmt(sid, env, s, out))?;
            if rest != 0 {
                self.loops_to_list(&mut out[start..], list, pos - 1, env, rest);
            }
            if rest == 0
                || self.never_final.stmt(self.prog, sid)
                || !self.final_stmt(sid, env, s)?
            {
                break;
            }
        }
        Ok(())
    }

    /// A remainder of the statement at `pos` of `list` that is that statement again (a
    /// loop whose body ended) followed by the rest of the list and what follows is this
    /// list's node followed by what follows, so that a loop back to the same configuration
    /// comes back to the same node.
    fn loops_to_list(&mut self, out: &mut [Tr], list: ListId, pos: u32, env: EnvId, rest: NodeId) {
        let stmt = self.prog.lists[list as usize][pos as usize];
        for t in out {
            let Node::Seq(head, tail) = self.nodes.get(t.next) else {
                continue;
            };
            if self.nodes.get(head) == (Node::Stmt { stmt, env })
                && tail == self.nodes.seq(rest, self.cont)
            {
                let again = self.nodes.intern(Node::List { list, pos, env });
                t.next = self.nodes.seq(again, self.cont);
            }
        }
    }

    /// The frame `env` with `let` statement `sid`'s value (`e`, by its compiled form) in
    /// `slot`.
    pub(crate) fn bind_let(
        &mut self,
        sid: StmtId,
        slot: u16,
        e: &Ex,
        env: EnvId,
        s: &State,
    ) -> Result<EnvId, RunError> {
        let ctx = Ctx::new(self.prog, s);
        let v = match self.prog.code().lets.get(sid as usize) {
            Some(Some(c)) => self.with_env(env, |f| ctx.run(c, f)),
            _ => self.with_env(env, |f| ctx.eval(e, f)),
        }?;
        let mut frame = self.frame(env);
        if frame.len() <= slot as usize {
            frame.resize(slot as usize + 1, Value::None);
        }
        frame[slot as usize] = v;
        Ok(self.nodes.env(frame))
    }

    fn trans_stmt(
        &mut self,
        sid: StmtId,
        env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let prog = self.prog;
        let (stmt, loc) = &prog.stmts[sid as usize];
        let at = |e: RunError| e.at(*loc);
        self.visit(sid);
        match stmt {
            Stmt::Action(a, _) if prog.code().const_args[sid as usize].is_some() => {
                let args = prog.code().const_args[sid as usize].as_ref();
                let args = args.expect("constant arguments");
                let possible = self.possible(*a, args, s).map_err(at)?;
                self.heard(crate::dt::tape::Ask::Possible(sid), possible);
                if possible {
                    out.push(Tr {
                        step: Step::Action(*a, args.clone()),
                        next: self.cont,
                    });
                }
                Ok(())
            }
            Stmt::Action(a, args) => {
                let mut vals = std::mem::take(&mut self.args);
                vals.clear();
                let r = self
                    .with_env(env, |f| Ctx::new(prog, s).args_into(args, f, &mut vals))
                    .and_then(|()| action_args_fit(prog, *a, &vals))
                    .and_then(|()| self.possible(*a, &vals, s))
                    .map_err(at);
                if let Ok(true) = r {
                    let args = if vals.is_empty() {
                        self.no_args.clone()
                    } else {
                        Arc::from(&vals[..])
                    };
                    out.push(Tr {
                        step: Step::Action(*a, args),
                        next: self.cont,
                    });
                }
                vals.clear();
                self.args = vals;
                r.map(|_| ())
            }
            Stmt::Call(p, args) => {
                let args = self
                    .with_env(env, |f| Ctx::new(prog, s).args(args, f))
                    .and_then(|a| proc_args_fit(prog, *p, &a).map(|()| a))
                    .map_err(at)?;
                let body = self.call_node(*p, args);
                self.nested(|sem| sem.trans_node(body, s, out))
                    .map_err(|e| backtrace(e, prog, *p))
            }
            Stmt::Test(c) => {
                if self.cond(sid, c, env, s).map_err(at)? {
                    out.push(Tr {
                        step: Step::Tau,
                        next: self.cont,
                    });
                }
                Ok(())
            }
            Stmt::If(c, t, e) => {
                let branch = if self.cond(sid, c, env, s).map_err(at)? {
                    Some(*t)
                } else {
                    *e
                };
                match branch {
                    Some(l) => self.trans_list_at(l, 0, env, s, out),
                    None => Ok(()),
                }
            }
            Stmt::While(c, body) => {
                if self.cond(sid, c, env, s).map_err(at)? {
                    self.repeat(sid, *body, env, s, out)?;
                }
                Ok(())
            }
            Stmt::Loop(body) | Stmt::Star(body) => self.repeat(sid, *body, env, s, out),
            Stmt::Whenever(c, body) => {
                if self.cond(sid, c, env, s).map_err(at)? {
                    self.repeat(sid, *body, env, s, out)?;
                }
                Ok(())
            }
            Stmt::Choose(bs) => {
                for b in bs {
                    self.trans_list_at(*b, 0, env, s, out)?;
                }
                Ok(())
            }
            Stmt::Pick(slot, range, cond, body) => self
                .trans_pick(sid, *slot, range, cond.as_ref(), *body, env, s, out)
                .map_err(at),
            Stmt::Conc(_) | Stmt::PConc(_) | Stmt::WithCtrl(..) => {
                let n = self.lift(sid, env);
                self.trans_node(n, s, out)
            }
            Stmt::WaitFor(_) => {
                let start = out.len();
                let me = |sem: &mut Self| sem.nodes.intern(Node::Stmt { stmt: sid, env });
                self.wait_step(sid, env, s, 0, me, out)?;
                self.wrap_cont(&mut out[start..]);
                Ok(())
            }
            Stmt::Prob(p, t, e) => {
                let p = Ctx::new(prog, s)
                    .eval(p, &mut self.frame(env))
                    .map_err(at)?
                    .as_f64()
                    .unwrap_or(f64::NAN);
                if !(0.0..=1.0).contains(&p) {
                    return Err(at(RunError::new(format!(
                        "the probability of `prob` is {p}, outside [0, 1]"
                    ))));
                }
                let heads = self.list(*t, 0, env);
                let heads = self.followed(heads);
                let tails = e.map_or(0, |l| self.list(l, 0, env));
                let tails = self.followed(tails);
                out.push(Tr {
                    step: Step::Chance { p, heads: true },
                    next: heads,
                });
                out.push(Tr {
                    step: Step::Chance { p, heads: false },
                    next: tails,
                });
                Ok(())
            }
            Stmt::Search(..) | Stmt::Solve(..) => {
                let start = out.len();
                match stmt {
                    Stmt::Search(_, body) => self.trans_search(sid, *body, env, s, out)?,
                    Stmt::Solve(_, body) => self.trans_solve(sid, *body, env, s, out)?,
                    _ => {}
                }
                self.wrap_cont(&mut out[start..]);
                Ok(())
            }
            Stmt::Report(es) => {
                let vals = Ctx::new(prog, s)
                    .args(es, &mut self.frame(env))
                    .map_err(at)?;
                out.push(Tr {
                    step: Step::Report(Arc::from(vals)),
                    next: self.cont,
                });
                Ok(())
            }
            Stmt::Let(..) | Stmt::Fail | Stmt::Nil => Ok(()),
        }
    }

    /// The transition of `wait_for` statement `sid` in frame `env`, for the statement and
    /// for a policy's wait node alike: a silent step to `done` when its condition holds in
    /// `s`, else a wait whose remainder is `waiting` (made only then).
    pub(crate) fn wait_step(
        &mut self,
        sid: StmtId,
        env: EnvId,
        s: &State,
        done: NodeId,
        waiting: impl FnOnce(&mut Self) -> NodeId,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let (Stmt::WaitFor(c), loc) = &self.prog.stmts[sid as usize] else {
            return Ok(());
        };
        if self.cond(sid, c, env, s).map_err(|e| e.at(*loc))? {
            out.push(Tr {
                step: Step::Tau,
                next: done,
            });
        } else {
            let me = waiting(self);
            out.push(Tr {
                step: Step::Wait(sid, env),
                next: me,
            });
        }
        Ok(())
    }

    /// Whether action `a` can be done: `requires` holds and, for a stochastic action, some
    /// outcome is possible.
    pub fn possible(&self, a: ActionId, args: &[Value], s: &State) -> Result<bool, RunError> {
        let call = crate::act::Call::new(self.prog, a, args);
        if !call.possible(s)? {
            return Ok(false);
        }
        if self.prog.actions[a as usize].outcomes.is_empty() {
            return Ok(true);
        }
        let mut some = false;
        call.each_outcome(s, |_, _| some = true)?;
        Ok(some)
    }

    /// What `trans` gives for a `while` whose condition holds ([`Semantics::repeat`]).
    pub(crate) fn repeat_nested(
        &mut self,
        sid: StmtId,
        body: ListId,
        env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let outer = std::mem::take(&mut self.cont);
        let r = self.repeat(sid, body, env, s, out);
        self.cont = outer;
        r
    }

    /// The body once more, then the statement again (`while`, `loop`, `star`, `whenever`).
    fn repeat(
        &mut self,
        sid: StmtId,
        body: ListId,
        env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let again = self.nodes.intern(Node::Stmt { stmt: sid, env });
        self.then(again, |sem| sem.trans_list_at(body, 0, env, s, out))
    }

    #[allow(clippy::too_many_arguments)]
    fn trans_pick(
        &mut self,
        sid: StmtId,
        slot: u16,
        range: &Range,
        cond: Option<&Ex>,
        body: ListId,
        env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        for env2 in self.pick_envs(sid, slot, range, cond, env, s)? {
            self.trans_list_at(body, 0, env2, s, out)?;
        }
        Ok(())
    }

    /// The frames of `pick` statement `sid`, one per value that passes the filter (by its
    /// compiled form), in domain order.
    pub(crate) fn pick_envs(
        &mut self,
        sid: StmtId,
        slot: u16,
        range: &Range,
        cond: Option<&Ex>,
        env: EnvId,
        s: &State,
    ) -> Result<Vec<EnvId>, RunError> {
        let ctx = Ctx::new(self.prog, s);
        let mut frame = self.frame(env);
        if frame.len() <= slot as usize {
            frame.resize(slot as usize + 1, Value::None);
        }
        let items = ctx.range(range, &mut frame)?;
        let mut envs = Vec::new();
        let compiled = self
            .prog
            .code()
            .conds
            .get(sid as usize)
            .and_then(Option::as_ref);
        // The filter runs on a copy (it may write slots of its own) from the pool of frames.
        for v in items {
            frame[slot as usize] = v;
            let pass = match (cond, compiled) {
                (None, _) => true,
                (Some(_), Some(c)) => crate::eval::with_frame(&frame, 0, |f| ctx.run_cond(c, f))?,
                (Some(c), None) => crate::eval::with_frame(&frame, 0, |f| ctx.truth(c, f))?,
            };
            if pass {
                envs.push(self.nodes.env_of(&frame));
            }
        }
        Ok(envs)
    }

    /// The node form of a `conc`, `pconc` or `with_ctrl` statement.
    pub(crate) fn lift(&mut self, sid: StmtId, env: EnvId) -> NodeId {
        match &self.prog.stmts[sid as usize].0 {
            Stmt::Conc(bs) | Stmt::PConc(bs) => {
                let pri = matches!(self.prog.stmts[sid as usize].0, Stmt::PConc(_));
                let nodes: Vec<NodeId> = bs.iter().map(|b| self.list(*b, 0, env)).collect();
                let mut acc = *nodes.last().unwrap_or(&0);
                for n in nodes.iter().rev().skip(1) {
                    acc = self.nodes.intern(if pri {
                        Node::PConc(*n, acc)
                    } else {
                        Node::Conc(*n, acc)
                    });
                }
                acc
            }
            Stmt::WithCtrl(_, body) => {
                let body = self.list(*body, 0, env);
                self.nodes.intern(Node::WithCtrl {
                    stmt: sid,
                    env,
                    body,
                })
            }
            _ => self.nodes.intern(Node::Stmt { stmt: sid, env }),
        }
    }
}

fn conc(ns: &mut Nodes, a: NodeId, b: NodeId) -> NodeId {
    match (ns.get(a), ns.get(b)) {
        (Node::Nil, _) => b,
        (_, Node::Nil) => a,
        _ => ns.intern(Node::Conc(a, b)),
    }
}

fn pconc(ns: &mut Nodes, a: NodeId, b: NodeId) -> NodeId {
    // Only both-nil collapses: a `whenever` left alone must stay a `pconc` branch (final),
    // not become a bare `whenever` (never final).
    match (ns.get(a), ns.get(b)) {
        (Node::Nil, Node::Nil) => a,
        _ => ns.intern(Node::PConc(a, b)),
    }
}

/// Ok when the arguments of action `a` fit the range domains of its parameters.
fn action_args_fit(prog: &Program, a: ActionId, args: &[Value]) -> Result<(), RunError> {
    let act = &prog.actions[a as usize];
    if act.ranged.is_empty() {
        return Ok(());
    }
    let callee = || format!("action `{}`", act.name);
    crate::bounds::check_args(prog, callee, &act.ranged, args)
}

/// Ok when the arguments of procedure `p` fit the range domains of its parameters.
pub(crate) fn proc_args_fit(prog: &Program, p: ProcId, args: &[Value]) -> Result<(), RunError> {
    let pr = &prog.procs[p as usize];
    if pr.ranged.is_empty() {
        return Ok(());
    }
    let callee = || format!("procedure `{}`", pr.name);
    crate::bounds::check_args(prog, callee, &pr.ranged, args)
}

/// Adds a procedure to an error's backtrace.
pub(crate) fn backtrace(mut e: RunError, prog: &Program, p: ProcId) -> RunError {
    if e.backtrace.len() < 64 {
        e.backtrace.push(prog.procs[p as usize].name.clone());
    }
    e
}
