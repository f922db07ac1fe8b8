//! The rewards `solve` collects: R(s) of each state reached, by the reward compiled as a
//! number where it has that form, memoised per state with memo.

use super::{Solver, nan};
use crate::error::RunError;
use crate::eval::Ctx;
use crate::state::State;

impl Solver<'_, '_> {
    /// The reward a state reached by an action adds: R(s), or 0 with `reward leaves`
    /// (then the leaves count it, in `expand`).
    pub(super) fn inner_reward(&mut self, s: &State) -> Result<f64, RunError> {
        if self.cfg.leaves {
            Ok(0.0)
        } else {
            self.reward(s)
        }
    }

    /// R(s).
    pub(super) fn reward(&mut self, s: &State) -> Result<f64, RunError> {
        let Some(r) = &self.reward else {
            return Ok(0.0);
        };
        if self.cfg.memo {
            if let Some(v) = self.rewards.get(s) {
                return Ok(*v);
            }
        }
        self.stats.rewards += 1;
        if !self.frame.is_empty() {
            self.frame.clear();
        }
        let ctx = Ctx::new(self.sem.prog, s);
        let fast = self
            .reward_num
            .as_ref()
            .and_then(|n| n(&ctx, &mut self.frame, 0));
        let v = match fast {
            Some(v) => v,
            None => {
                self.frame.clear();
                ctx.run(r, &mut self.frame)?
                    .as_f64()
                    .ok_or_else(|| RunError::new("the reward is not a number"))?
            }
        };
        if v.is_nan() {
            return Err(nan::nan_reward(self.sem.prog, s));
        }
        if self.cfg.memo {
            self.rewards.insert(s.clone(), v);
        }
        Ok(v)
    }

    /// The reward a leaf adds: R(s) with `reward leaves`, else 0 (its state's reward was
    /// counted when it was reached).
    pub(super) fn leaf_q(&mut self, s: &State) -> Result<f64, RunError> {
        if self.cfg.leaves {
            self.reward(s)
        } else {
            Ok(0.0)
        }
    }

    /// R(after) as [`Solver::inner_reward`] gives it, for a successor of a configuration in
    /// state `s`. Without memo, a successor that is `s` itself (an outcome without effects)
    /// takes the value worked out for an earlier such successor of the same expansion
    /// (`here`), and is counted in the statistics as each reward taken is: the reward is a
    /// function of the state, so it is the value (and, first, the error) evaluating it again
    /// would give.
    pub(super) fn successor_reward(
        &mut self,
        after: &State,
        s: &State,
        here: &mut Option<f64>,
    ) -> Result<f64, RunError> {
        if self.cfg.memo || self.cfg.leaves || !after.same_as(s) {
            return self.inner_reward(after);
        }
        match *here {
            Some(v) => {
                self.stats.rewards += u64::from(self.reward.is_some());
                Ok(v)
            }
            None => {
                let v = self.reward(after)?;
                *here = Some(v);
                Ok(v)
            }
        }
    }
}
