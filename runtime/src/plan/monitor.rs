//! Executing a plan with monitoring: before each step the state the plan expects is compared
//! with the state the world is in, and a deviation makes the search plan again from there.
//!
//! A plan is checked against every fluent (sensed ones included); the clock counts only when
//! the plan depends on it ([`super::timed`]), so an environment whose clock moves while the
//! model's actions take no time does not break a plan that never looks at the time.

use crate::error::RunError;
use crate::ir::StmtId;
use crate::node::{EnvId, Node, NodeId};
use crate::state::State;
use crate::trans::{Note, Semantics, Tr};

/// Why the world no longer fits a plan, if it does not.
fn deviation(expected: &State, actual: &State, timed: bool, pos: u32) -> Option<String> {
    let same_time = expected.time.to_bits() == actual.time.to_bits();
    match (expected.same_fluents(actual), same_time || !timed) {
        (true, true) => None,
        (true, false) => Some(format!(
            "time differs from the plan (it expected {} s after step {pos}, it is {} s), and \
             the plan depends on the time",
            crate::value::real(expected.time),
            crate::value::real(actual.time)
        )),
        (false, _) => Some(format!(
            "the world differs from what the plan expected after step {pos}"
        )),
    }
}

impl Semantics<'_> {
    /// Searches from `(body, s)` for `search` statement `sid` and, when a plan is found, gives
    /// its first step as the transition into the executing plan.
    pub(super) fn plan_from(
        &mut self,
        sid: StmtId,
        env: EnvId,
        body: NodeId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let loc = self.prog.stmts[sid as usize].1;
        let cfg = self.search_config(sid, env, s).map_err(|e| e.at(loc))?;
        let Some(mut plan) = self.search(body, s, cfg).map_err(|e| e.at(loc))? else {
            return Ok(());
        };
        self.notes.push(Note::Planned {
            loc,
            steps: plan.steps.len(),
            nodes: plan.stats.nodes,
        });
        if plan.steps.is_empty() {
            return Ok(());
        }
        plan.timed = self.reads_time(sid);
        let step = plan.steps[0].step.clone();
        self.plans.push(plan);
        let id = (self.plans.len() - 1) as u32;
        let next = self.nodes.intern(Node::Planned {
            stmt: sid,
            env,
            plan: id,
            pos: 1,
        });
        out.push(Tr { step, next });
        Ok(())
    }

    /// The transition of an executing plan at step `pos`: the step, when the world is as the
    /// plan expected; else a new plan from where the world is.
    pub(crate) fn trans_planned(
        &mut self,
        sid: StmtId,
        env: EnvId,
        plan: u32,
        pos: u32,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let p = &self.plans[plan as usize];
        let prev = &p.steps[pos as usize - 1];
        let Some(reason) = deviation(&prev.after, s, p.timed, pos) else {
            if let Some(step) = p.steps.get(pos as usize) {
                let step = step.step.clone();
                let next = self.nodes.intern(Node::Planned {
                    stmt: sid,
                    env,
                    plan,
                    pos: pos + 1,
                });
                out.push(Tr { step, next });
            }
            return Ok(());
        };
        let body = prev.next;
        let loc = self.prog.stmts[sid as usize].1;
        self.notes.push(Note::Replan { loc, reason });
        if self.is_final(body, s)? {
            return Ok(());
        }
        self.plan_from(sid, env, body, s, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_alone_breaks_only_a_plan_that_depends_on_it() {
        let prog = crate::test_program("fluent n: int = 0\nproc main() { }");
        let s = crate::act::initial_state(&prog).unwrap();
        let mut later = s.clone();
        later.time = 2.0;
        assert_eq!(deviation(&s, &later, false, 1), None);
        let why = deviation(&s, &later, true, 1).unwrap();
        assert!(why.starts_with("time differs"), "{why}");
        let mut other = s.clone();
        other.set(&prog, 0, &[], crate::value::Value::Int(1));
        let why = deviation(&s, &other, false, 1).unwrap();
        assert!(why.starts_with("the world differs"), "{why}");
    }
}
