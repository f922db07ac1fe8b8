//! Executing a `solve` online: plan, follow the policy, branch on what was observed, and
//! plan again from the current state when the world deviates.

use crate::dt::{PolicyNode, SolveConfig, Solver, policy_size};
use crate::error::RunError;
use crate::eval::Ctx;
use crate::ir::*;
use crate::node::{EnvId, Node, NodeId, PolicyPos};
use crate::state::State;
use crate::trans::{Note, Semantics, Step, Tr};
use crate::value::Value;

/// The default node budget of `solve`.
pub const DEFAULT_SOLVE_BUDGET: u64 = 50_000_000;
/// The default replanning budget of `solve`: how often one execution of it may plan again
/// after its policy broke.
pub const DEFAULT_REPLANS: u32 = 100;

impl Semantics<'_> {
    /// The configuration of a `solve` statement in a state.
    pub fn solve_config(
        &self,
        sid: StmtId,
        env: EnvId,
        s: &State,
    ) -> Result<SolveConfig, RunError> {
        let Stmt::Solve(opts, _) = &self.prog.stmts[sid as usize].0 else {
            return Err(RunError::new("not a solve statement"));
        };
        let ctx = Ctx::new(self.prog, s);
        let num = |e: &Option<Ex>| -> Result<Option<f64>, RunError> {
            e.as_ref()
                .map(|e| {
                    ctx.eval(e, &mut self.frame(env))
                        .map(|v| v.as_f64().unwrap_or(f64::NAN))
                })
                .transpose()
        };
        let horizon = num(&opts.horizon)?.unwrap_or(1.0);
        if horizon.is_nan() || horizon < 1.0 {
            return Err(RunError::new(format!(
                "the horizon of `solve` is {horizon}, not a positive integer"
            )));
        }
        let (reward, leaves) = match (&opts.reward, &self.prog.reward) {
            (Some(r), _) => (Some(r.clone()), false),
            (None, Some((leaves, r))) => (Some(r.clone()), *leaves),
            (None, None) => (None, false),
        };
        Ok(SolveConfig {
            horizon: horizon as u32,
            reward,
            leaves,
            discount: num(&opts.discount)?.unwrap_or(1.0),
            budget: num(&opts.budget)?.map_or(DEFAULT_SOLVE_BUDGET, |b| b as u64),
            memo: self.memo,
        })
    }

    /// Counts planning again at `pos` in `s` against the replanning budget of its `solve`
    /// execution; an error once the budget is used up. Planning again at the same position
    /// and state counts once (the runner looks at the same configuration again after an event
    /// halts an action, and that is the same break).
    fn count_replan(&mut self, pos: PolicyPos, s: &State, reason: &str) -> Result<(), RunError> {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        (pos.pol, pos.h, pos.after, s.digest()).hash(&mut h);
        let at = h.finish();
        let key = (pos.stmt, pos.env);
        let (count, last) = self.replans.get(&key).copied().unwrap_or((0, None));
        if last == Some(at) {
            return Ok(());
        }
        let budget = self.replan_budget(pos.stmt, pos.env, s)?;
        if count >= budget {
            return Err(RunError::new(format!(
                "the policy of `solve` broke ({reason}) and its replanning budget of {budget} is used up"
            ))
            .with_hint("the world keeps deviating from the model: make the model fit it, or raise the budget with `solve (horizon: H, replans: N)`"));
        }
        self.replans.insert(key, (count + 1, Some(at)));
        Ok(())
    }

    /// The replanning budget of a `solve` statement in a state (`replans`, or
    /// [`DEFAULT_REPLANS`]).
    fn replan_budget(&self, sid: StmtId, env: EnvId, s: &State) -> Result<u32, RunError> {
        let Stmt::Solve(opts, _) = &self.prog.stmts[sid as usize].0 else {
            return Ok(DEFAULT_REPLANS);
        };
        let Some(e) = &opts.replans else {
            return Ok(DEFAULT_REPLANS);
        };
        match Ctx::new(self.prog, s).eval(e, &mut self.frame(env))? {
            Value::Int(n) if n >= 0 => Ok(u32::try_from(n).unwrap_or(u32::MAX)),
            v => Err(RunError::new(format!(
                "the replanning budget of `solve` is {v:?}, not a non-negative integer"
            ))),
        }
    }

    /// Plans `body` from `s` with `cfg`; records the plan in the notes.
    pub fn plan_policy(
        &mut self,
        sid: StmtId,
        body: NodeId,
        s: &State,
        cfg: SolveConfig,
    ) -> Result<u32, RunError> {
        self.plan(sid, body, s, cfg).map(|(pol, _)| pol)
    }

    /// [`Semantics::plan_policy`], with the plan's success probability.
    fn plan(
        &mut self,
        sid: StmtId,
        body: NodeId,
        s: &State,
        cfg: SolveConfig,
    ) -> Result<(u32, f64), RunError> {
        let loc = self.prog.stmts[sid as usize].1;
        let mut policies = std::mem::take(&mut self.policies);
        let started = self.clock.map(|c| c());
        self.plans_made += 1;
        let sol = Solver::new(self, &mut policies, cfg).solve(body, s);
        let time_ms = self.clock.zip(started).map(|(c, t0)| c() - t0);
        self.policies = policies;
        let sol = sol.map_err(|e| e.at(loc))?;
        let size = policy_size(&self.policies, sol.policy);
        self.notes.push(Note::Solved {
            loc,
            value: sol.value,
            success: sol.success,
            size,
            stats: sol.stats,
            time_ms,
        });
        Ok((sol.policy, sol.success))
    }

    /// The policy is broken at `pos` (`reason` says why): plans `body` again from `s` with
    /// the `h` actions left and follows the new policy. A new policy that cannot succeed
    /// (success probability 0) is a failure of the `solve`, not a plan to wait on.
    fn replan(
        &mut self,
        pos: PolicyPos,
        body: NodeId,
        h: u32,
        s: &State,
        reason: String,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let loc = self.prog.stmts[pos.stmt as usize].1;
        self.count_replan(pos, s, &reason).map_err(|e| e.at(loc))?;
        self.notes.push(Note::Replan { loc, reason });
        let mut cfg = self
            .solve_config(pos.stmt, pos.env, s)
            .map_err(|e| e.at(loc))?;
        cfg.horizon = h;
        let (pol, success) = self.plan(pos.stmt, body, s, cfg)?;
        if success <= 0.0 {
            return Err(RunError::new(
                "`solve` planned again after its policy broke, and no plan succeeds from this state (success probability 0)",
            )
            .at(loc)
            .with_hint("give the body an alternative that can still succeed here, or put the `solve` in a loop that tries again later"));
        }
        self.trans_policy(
            PolicyPos {
                pol,
                h,
                after: false,
                ..pos
            },
            s,
            out,
        )
    }

    /// The silent step of a marker, planned at `before` and leading to `after`, if it is
    /// still a transition of `before` in `s` (its `test` still holds), with `before`
    /// explored as planning explores it: a `report` with its values in `s`.
    fn marker_step(
        &mut self,
        before: NodeId,
        after: NodeId,
        s: &State,
    ) -> Result<Option<Step>, RunError> {
        let was = std::mem::replace(&mut self.searching, true);
        let mut trs = Vec::new();
        let r = self.trans(before, s, &mut trs);
        self.searching = was;
        r?;
        Ok(trs
            .into_iter()
            .find(|t| matches!(t.step, Step::Tau | Step::Report(_)) && t.next == after)
            .map(|t| t.step))
    }

    pub(crate) fn trans_solve(
        &mut self,
        sid: StmtId,
        body: ListId,
        env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let node = self.list(body, 0, env);
        if self.searching {
            return self.trans(node, s, out);
        }
        let cfg = self
            .solve_config(sid, env, s)
            .map_err(|e| e.at(self.prog.stmts[sid as usize].1))?;
        let h = cfg.horizon;
        let pol = self.plan_policy(sid, node, s, cfg)?;
        // A new execution of the statement: its replanning budget starts afresh.
        self.replans.remove(&(sid, env));
        if self.policies.nodes[pol as usize] == PolicyNode::Stop {
            // The policy stops at once: the statement is done in one silent step.
            out.push(Tr {
                step: Step::Tau,
                next: 0,
            });
            return Ok(());
        }
        self.trans_policy(
            PolicyPos {
                stmt: sid,
                env,
                pol,
                h,
                after: false,
            },
            s,
            out,
        )
    }

    fn at(&mut self, pos: PolicyPos) -> NodeId {
        self.nodes.intern(Node::Policy(pos))
    }

    pub(crate) fn trans_policy(
        &mut self,
        pos: PolicyPos,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        match self.policies.nodes[pos.pol as usize].clone() {
            PolicyNode::Stop | PolicyNode::Fail | PolicyNode::Horizon => Ok(()),
            PolicyNode::Marker(next) => {
                let mut step = Step::Tau;
                if let Some((before, after)) = self.policies.mark(pos.pol) {
                    match self.marker_step(before, after, s)? {
                        Some(now) => step = now,
                        None => {
                            let reason =
                                "a `test` the policy relies on no longer holds".to_string();
                            return self.replan(pos, before, pos.h, s, reason, out);
                        }
                    }
                }
                // A `report` in the body is done when the policy reaches it.
                let next = self.at(PolicyPos { pol: next, ..pos });
                out.push(Tr { step, next });
                Ok(())
            }
            PolicyNode::Chance { p, heads, tails } => {
                let h = self.at(PolicyPos { pol: heads, ..pos });
                let t = self.at(PolicyPos { pol: tails, ..pos });
                out.push(Tr {
                    step: Step::Chance { p, heads: true },
                    next: h,
                });
                out.push(Tr {
                    step: Step::Chance { p, heads: false },
                    next: t,
                });
                Ok(())
            }
            PolicyNode::Wait { step, next, .. } => {
                let Step::Wait(stmt, env) = step else {
                    return Ok(());
                };
                let next = self.at(PolicyPos { pol: next, ..pos });
                self.wait_step(stmt, env, s, next, |sem| sem.at(pos), out)
            }
            PolicyNode::Act { action, args, .. } if !pos.after => {
                let next = self.at(PolicyPos { after: true, ..pos });
                out.push(Tr {
                    step: Step::Action(action, args),
                    next,
                });
                Ok(())
            }
            PolicyNode::Act { branches, .. } if pos.h <= 1 => {
                // The plan ends at its horizon: every branch leads to a `Horizon` leaf.
                let body = branches.first().map_or(0, |b| b.node);
                if !self.is_final(body, s)? {
                    let end = self.at(PolicyPos {
                        pol: branches[0].next,
                        h: 0,
                        after: false,
                        ..pos
                    });
                    out.push(Tr {
                        step: Step::Cut(pos.stmt),
                        next: end,
                    });
                }
                Ok(())
            }
            PolicyNode::Act { branches, .. } => {
                let h = pos.h - 1;
                // The branch whose expected state is the state now; in a world whose sensed
                // values differ from any model's (noise, motion), the branch of the outcome
                // that happened, unless an exogenous event has changed the world since.
                let by_outcome = |b: &&crate::dt::Branch| {
                    !self.exog_seen
                        && self.last_outcome.is_some_and(|o| o == b.outcome)
                        && b.after.same_unsensed(self.prog, s)
                };
                let found = branches.iter().find(|b| b.after == *s);
                if let Some(b) = found.or_else(|| branches.iter().find(by_outcome)) {
                    return self.trans_policy(
                        PolicyPos {
                            pol: b.next,
                            h,
                            after: false,
                            ..pos
                        },
                        s,
                        out,
                    );
                }
                let body = branches.first().map_or(0, |b| b.node);
                if self.is_final(body, s)? {
                    return Ok(());
                }
                let reason = "the world differs from every outcome the policy expected".into();
                self.replan(pos, body, h, s, reason, out)
            }
        }
    }

    pub(crate) fn policy_final(&mut self, pos: PolicyPos, s: &State) -> Result<bool, RunError> {
        Ok(match &self.policies.nodes[pos.pol as usize] {
            PolicyNode::Stop | PolicyNode::Horizon => true,
            PolicyNode::Act { branches, .. } if pos.after => {
                let body = branches.first().map_or(0, |b| b.node);
                if pos.h <= 1 {
                    // At the horizon: final only if the body may end here (else the cut
                    // is a step of its own, for the trace).
                    return self.is_final(body, s);
                }
                let h = pos.h - 1;
                match branches.iter().find(|b| b.after == *s).map(|b| b.next) {
                    Some(next) => self.policy_final(
                        PolicyPos {
                            pol: next,
                            h,
                            after: false,
                            ..pos
                        },
                        s,
                    )?,
                    None => self.is_final(body, s)?,
                }
            }
            _ => false,
        })
    }
}
