//! Final: whether a configuration may legally stop here.

use crate::error::RunError;
use crate::ir::*;
use crate::node::{EnvId, Node, NodeId};
use crate::state::State;
use crate::trans::Semantics;

impl Semantics<'_> {
    /// Whether `n` is final in `s`.
    pub fn is_final(&mut self, n: NodeId, s: &State) -> Result<bool, RunError> {
        match self.nodes.get(n) {
            Node::Nil => Ok(true),
            Node::List { list, pos, env } => self.final_list(list, pos, env, s),
            Node::Stmt { stmt, env } => self.final_stmt(stmt, env, s),
            Node::Seq(a, b) => self.final_seq(a, b, s),
            Node::Conc(a, b) => self.nested(|sem| Ok(sem.is_final(a, s)? && sem.is_final(b, s)?)),
            Node::PConc(a, b) => self.nested(|sem| {
                Ok((sem.is_interrupt(a) || sem.is_final(a, s)?)
                    && !(sem.stop_rule && sem.can_step(a, s)?)
                    && (sem.is_interrupt(b) || sem.is_final(b, s)?))
            }),
            Node::WithCtrl { body, .. } => self.nested(|sem| sem.is_final(body, s)),
            Node::Policy(pos) => {
                self.opaque();
                self.policy_final(pos, s)
            }
            Node::Planned { plan, pos, .. } => {
                self.opaque();
                let p = &self.plans[plan as usize];
                Ok(pos as usize >= p.steps.len())
            }
        }
    }

    /// Whether `solve` may stop at `n` in `s`, with every transition of `n` appended to `out`
    /// (final or not): a `while` at the head evaluates its condition once for both.
    ///
    /// Stopping is ConGolog's Final, except that a `pconc` branch that can step takes
    /// precedence over stopping as it does over the branches below it: a `pconc` whose
    /// higher branch (an enabled `whenever` included) can step may not stop.
    pub fn stop_or_trans(
        &mut self,
        n: NodeId,
        s: &State,
        out: &mut Vec<crate::trans::Tr>,
    ) -> Result<bool, RunError> {
        if let Node::Stmt { stmt, env } = self.nodes.get(n) {
            if let (Stmt::While(c, body), loc) = &self.prog.stmts[stmt as usize] {
                if !self.cond(stmt, c, env, s).map_err(|e| e.at(*loc))? {
                    return Ok(true);
                }
                let fin = self.may_stop(|sem| sem.final_list(*body, 0, env, s))?;
                self.repeat_nested(stmt, *body, env, s, out)?;
                return Ok(fin);
            }
        }
        let fin = self.may_stop(|sem| sem.is_final(n, s))?;
        self.trans(n, s, out)?;
        Ok(fin)
    }

    /// Whether `solve` may stop at `n` in `s` (see [`Semantics::stop_or_trans`]).
    pub fn may_stop_at(&mut self, n: NodeId, s: &State) -> Result<bool, RunError> {
        self.may_stop(|sem| sem.is_final(n, s))
    }

    /// Runs the finality test `k` under `solve`'s stopping rule.
    fn may_stop(
        &mut self,
        k: impl FnOnce(&mut Self) -> Result<bool, RunError>,
    ) -> Result<bool, RunError> {
        let was = std::mem::replace(&mut self.stop_rule, true);
        let r = k(self);
        self.stop_rule = was;
        r
    }

    /// Whether `n` has a transition in `s` (under plain ConGolog Final).
    fn can_step(&mut self, n: NodeId, s: &State) -> Result<bool, RunError> {
        let was = std::mem::replace(&mut self.stop_rule, false);
        let mut out = Vec::new();
        let r = self.trans(n, s, &mut out);
        self.stop_rule = was;
        r.map(|()| !out.is_empty())
    }

    /// Whether the sequence `a; b` is final: every part of its spine is (in a loop).
    fn final_seq(&mut self, mut a: NodeId, mut b: NodeId, s: &State) -> Result<bool, RunError> {
        loop {
            if !self.is_final(a, s)? {
                return Ok(false);
            }
            match self.nodes.get(b) {
                Node::Seq(x, y) => (a, b) = (x, y),
                _ => return self.is_final(b, s),
            }
        }
    }

    /// Whether the node of `list` from `pos` in frame `env` is final, without interning it
    /// (nor its head statement's node): every statement from `pos` on is, in a loop. A `let`
    /// is final; what follows is read with its name bound, as `trans` reads it.
    pub(crate) fn final_list(
        &mut self,
        list: ListId,
        pos: u32,
        mut env: EnvId,
        s: &State,
    ) -> Result<bool, RunError> {
        let prog = self.prog;
        let rest = prog.lists[list as usize].get(pos as usize..).unwrap_or(&[]);
        for &sid in rest {
            if let Stmt::Let(slot, e) = &prog.stmts[sid as usize].0 {
                self.visit(sid);
                env = self
                    .bind_let(sid, *slot, e, env, s)
                    .map_err(|e| e.at(prog.stmts[sid as usize].1))?;
            } else if !self.final_stmt(sid, env, s)? {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// A branch that is only `whenever`s waiting for their conditions.
    pub(crate) fn is_interrupt(&self, n: NodeId) -> bool {
        match self.nodes.get(n) {
            Node::Stmt { stmt, .. } => {
                matches!(self.prog.stmts[stmt as usize].0, Stmt::Whenever(..))
            }
            Node::List { list, pos, .. } => self.prog.lists[list as usize][pos as usize..]
                .iter()
                .all(|s| matches!(self.prog.stmts[*s as usize].0, Stmt::Whenever(..))),
            Node::PConc(a, b) | Node::Conc(a, b) => self.is_interrupt(a) && self.is_interrupt(b),
            _ => false,
        }
    }

    pub(crate) fn final_stmt(
        &mut self,
        sid: StmtId,
        env: EnvId,
        s: &State,
    ) -> Result<bool, RunError> {
        let prog = self.prog;
        let (stmt, loc) = &prog.stmts[sid as usize];
        let at = |e: RunError| e.at(*loc);
        self.visit(sid);
        match stmt {
            Stmt::Nil | Stmt::Star(_) => Ok(true),
            Stmt::Action(..)
            | Stmt::Test(_)
            | Stmt::WaitFor(_)
            | Stmt::Prob(..)
            | Stmt::Report(_)
            | Stmt::Fail => Ok(false),
            Stmt::Whenever(..) => Ok(false),
            Stmt::Let(..) => Ok(true),
            Stmt::Call(p, args) => {
                let args = crate::eval::Ctx::new(prog, s)
                    .args(args, &mut self.frame(env))
                    .and_then(|a| crate::trans::proc_args_fit(prog, *p, &a).map(|()| a))
                    .map_err(at)?;
                let body = self.call_node(*p, args);
                self.nested(|sem| sem.is_final(body, s))
            }
            Stmt::If(c, t, e) => {
                let branch = if self.cond(sid, c, env, s).map_err(at)? {
                    Some(*t)
                } else {
                    *e
                };
                match branch {
                    Some(l) => self.final_list(l, 0, env, s),
                    None => Ok(true),
                }
            }
            Stmt::While(c, body) => {
                if !self.cond(sid, c, env, s).map_err(at)? {
                    return Ok(true);
                }
                self.final_list(*body, 0, env, s)
            }
            // Online, a `solve` always takes a step (its policy's first, or a silent one when
            // the policy stops at once), so the statements after it are not planned too.
            Stmt::Solve(..) if !self.searching => Ok(false),
            Stmt::Loop(body) | Stmt::Search(_, body) | Stmt::Solve(_, body) => {
                self.final_list(*body, 0, env, s)
            }
            Stmt::Choose(bs) => {
                for b in bs {
                    if self.final_list(*b, 0, env, s)? {
                        return Ok(true);
                    }
                }
                Ok(false)
            }
            Stmt::Pick(slot, range, cond, body) => {
                for env2 in self
                    .pick_envs(sid, *slot, range, cond.as_ref(), env, s)
                    .map_err(at)?
                {
                    let n = self.list(*body, 0, env2);
                    if self.is_final(n, s)? {
                        return Ok(true);
                    }
                }
                Ok(false)
            }
            Stmt::Conc(_) | Stmt::PConc(_) | Stmt::WithCtrl(..) => {
                let n = self.lift(sid, env);
                self.is_final(n, s)
            }
        }
    }
}
