//! What `trans` and `final` ask of a state while `solve` expands a configuration.
//!
//! For most statements, what `Semantics::stop_or_trans` gives at a remainder depends on
//! the state only through the conditions it evaluates (`test`, `if`, `while`, ...) and the
//! actions it finds possible, asked in an order fixed by the answers so far. While a tape
//! is set, those questions and answers are recorded; a statement that reads the state in
//! any other way (arguments computed from fluents, `let`, `pick`, `prob`, `wait_for`,
//! `search`, an executing plan or policy...) makes the tape opaque: its expansion cannot
//! be replayed from the answers alone (see `dt/recipe.rs`).

use crate::error::RunError;
use crate::ir::{Program, Stmt, StmtId};
use crate::node::EnvId;
use crate::state::State;
use crate::trans::Semantics;

/// A question an expansion asks of the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Ask {
    /// The condition of statement `sid` in frame `env` (`Semantics::cond`).
    Cond(StmtId, EnvId),
    /// Whether the action of action statement `sid`, whose arguments are constants, is
    /// possible (`Semantics::possible`).
    Possible(StmtId),
}

/// The questions asked so far with their answers, in order.
#[derive(Debug, Default)]
pub(crate) struct Tape {
    /// The questions and answers.
    pub asks: Vec<(Ask, bool)>,
    /// Something read the state other than by a question.
    pub opaque: bool,
}

impl Ask {
    /// The answer in `s` (as the expansion that asked it computed it); `f` is a frame to
    /// use (any contents).
    /// `code` is the question's action's code, as [`Ask::code`] gives it.
    pub(crate) fn answer(
        self,
        sem: &mut Semantics<'_>,
        s: &State,
        f: &mut Vec<crate::value::Value>,
        code: Option<&crate::code::ActionCode>,
    ) -> Result<bool, RunError> {
        let prog = sem.prog;
        match self {
            Ask::Cond(sid, env) => {
                match (cond_of(prog, sid), prog.code().conds.get(sid as usize)) {
                    (Some(_), Some(Some(c))) if sem.tape.is_none() => {
                        // What `Semantics::cond` computes (nothing to record), in `f`.
                        f.clear();
                        f.extend_from_slice(sem.nodes.env_values(env));
                        crate::eval::Ctx::new(prog, s).run_cond(c, f)
                    }
                    (Some(c), _) => sem.cond(sid, c, env, s),
                    (None, _) => Err(RunError::new("a recorded condition has no statement")),
                }
            }
            Ask::Possible(sid) => match (&prog.stmts[sid as usize].0, const_args(prog, sid)) {
                (Stmt::Action(a, _), Some(args)) => {
                    crate::act::Call::with_code(prog, *a, args, code).can_do_in(s, f)
                }
                _ => Err(RunError::new("a recorded action has no constant arguments")),
            },
        }
    }
}

impl Ask {
    /// The code of the action a precondition question asks about (none for a condition).
    pub(crate) fn code(self, prog: &Program) -> Option<&crate::code::ActionCode> {
        match (self, self.possible_args(prog)) {
            (Ask::Possible(sid), Some(args)) => match &prog.stmts[sid as usize].0 {
                Stmt::Action(a, _) => crate::act::code_of(prog, *a, args),
                _ => None,
            },
            _ => None,
        }
    }

    /// The constant arguments of a precondition question's action.
    fn possible_args(self, prog: &Program) -> Option<&std::sync::Arc<[crate::value::Value]>> {
        match self {
            Ask::Possible(sid) => const_args(prog, sid),
            Ask::Cond(..) => None,
        }
    }
}

/// The condition of statement `sid`, for the kinds whose condition `Semantics::cond`
/// evaluates.
fn cond_of(prog: &Program, sid: StmtId) -> Option<&crate::ir::Ex> {
    match &prog.stmts[sid as usize].0 {
        Stmt::Test(c) | Stmt::If(c, ..) | Stmt::While(c, _) | Stmt::Whenever(c, _) => Some(c),
        Stmt::WithCtrl(c, _) => Some(c),
        _ => None,
    }
}

/// The shared constant arguments of action statement `sid`, if it has them.
fn const_args(prog: &Program, sid: StmtId) -> Option<&std::sync::Arc<[crate::value::Value]>> {
    prog.code().const_args[sid as usize].as_ref()
}

/// Whether `trans` and `final` of statement `sid` read the state only by questions (and
/// by the statements below it, checked as they are reached): a call does when its
/// arguments read only the frame.
fn replayable(prog: &Program, sid: StmtId) -> bool {
    match &prog.stmts[sid as usize].0 {
        Stmt::Action(..) => const_args(prog, sid).is_some(),
        Stmt::Call(_, args) => args.iter().all(reads_only_locals),
        Stmt::Nil
        | Stmt::Fail
        | Stmt::Test(_)
        | Stmt::If(..)
        | Stmt::While(..)
        | Stmt::Loop(_)
        | Stmt::Star(_)
        | Stmt::Whenever(..)
        | Stmt::Choose(_)
        | Stmt::Conc(_)
        | Stmt::PConc(_)
        | Stmt::WithCtrl(..) => true,
        Stmt::Let(..)
        | Stmt::Pick(..)
        | Stmt::WaitFor(_)
        | Stmt::Prob(..)
        | Stmt::Search(..)
        | Stmt::Solve(..)
        | Stmt::Report(_) => false,
    }
}

/// Whether `e` reads nothing but locals and constants, so that its value is fixed by the
/// frame (walked with an explicit stack: expressions nest deeply).
fn reads_only_locals(e: &crate::ir::Ex) -> bool {
    use crate::ir::Ex;
    let mut todo = vec![e];
    while let Some(e) = todo.pop() {
        match e {
            Ex::Const(_) | Ex::Local(_) => {}
            Ex::Not(a) | Ex::Neg(a) => todo.push(a),
            Ex::And(a, b) | Ex::Or(a, b) | Ex::Bin(_, a, b) => todo.extend([&**a, &**b]),
            Ex::If(c, a, b) => todo.extend([&**c, &**a, &**b]),
            _ => return false,
        }
    }
    true
}

impl Semantics<'_> {
    /// Records the answer to a question, while a tape is set.
    pub(crate) fn heard(&mut self, ask: Ask, answer: bool) {
        if let Some(t) = &mut self.tape {
            t.asks.push((ask, answer));
        }
    }

    /// Records that the condition `e` of statement `sid` was `answer`; the tape turns
    /// opaque when `e` is not the statement's own condition.
    pub(crate) fn heard_cond(&mut self, sid: StmtId, e: &crate::ir::Ex, env: EnvId, answer: bool) {
        if self.tape.is_some() {
            match cond_of(self.prog, sid) {
                Some(c) if std::ptr::eq(c, e) => self.heard(Ask::Cond(sid, env), answer),
                _ => self.opaque(),
            }
        }
    }

    /// Marks the tape opaque: the expansion read the state other than by a question.
    pub(crate) fn opaque(&mut self) {
        if let Some(t) = &mut self.tape {
            t.opaque = true;
        }
    }

    /// Marks the tape opaque when statement `sid` reads the state other than by questions.
    pub(crate) fn visit(&mut self, sid: StmtId) {
        if self.tape.is_some() && !replayable(self.prog, sid) {
            self.opaque();
        }
    }
}
