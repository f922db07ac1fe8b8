//! Depth-first search over configurations, and iterative deepening on the number of actions
//! (Korf 1985, "Depth-first iterative-deepening: an optimal admissible tree search") built
//! on it.
//!
//! The search keeps one flat list of the children of every configuration on its path and,
//! per configuration on the path, where its children start and which is next: backtracking
//! truncates the list, and the plan is read off the path when a final configuration is found.
//!
//! A configuration is expanded by Final, then Trans, through a recipe per remainder
//! (`dt/recipe.rs`): the conditions and preconditions its first expansion asked, asked
//! again in the new state, lead to the finality and transitions recorded for those answers,
//! without walking statements or interning nodes (remainders that read the state other than
//! by such questions are expanded directly every time).

use super::visited::{Visited, fingerprint};
use super::{Plan, PlanStep, SearchStats, budget_error};
use crate::dt::recipe::{Got, Recipes};
use crate::error::RunError;
use crate::node::NodeId;
use crate::state::State;
use crate::trans::{Semantics, Step, Tr};

/// A configuration on the search path.
#[derive(Clone, Copy)]
struct Frame {
    /// Where its children start in [`Dfs::kids`].
    first: usize,
    /// The child to try next.
    next: usize,
    /// Actions done from the start to this configuration.
    actions: u32,
}

/// How one depth-first pass ended.
enum Pass {
    /// A final configuration: the plan to it.
    Found(Vec<PlanStep>),
    /// Every configuration was expanded; `cut` tells whether the action bound left some out.
    Exhausted { cut: bool },
}

/// One depth-first pass.
struct Dfs<'r, 'p> {
    /// The recipes of the remainders expanded, shared by the passes of one search.
    recipes: &'r mut Recipes<'p>,
    /// A frame for the recipes' questions.
    frame: Vec<crate::value::Value>,
    visited: Visited,
    kids: Vec<PlanStep>,
    path: Vec<Frame>,
    trs: Vec<Tr>,
    /// The most actions a plan may have (iterative deepening), or `u32::MAX`.
    bound: u32,
    cut: bool,
    nodes: u64,
    budget: u64,
}

/// What a search needs of a configuration: whether it is final and, when not, its
/// transitions appended to `out`.
fn final_or_trans(
    sem: &mut Semantics<'_>,
    n: NodeId,
    s: &State,
    out: &mut Vec<Tr>,
) -> Result<bool, RunError> {
    if !sem.never_final(n) && sem.is_final(n, s)? {
        return Ok(true);
    }
    sem.trans(n, s, out)?;
    Ok(false)
}

/// The recipes of a search's expansions ([`final_or_trans`]).
fn recipes<'p>() -> Recipes<'p> {
    Recipes::new(final_or_trans)
}

impl<'r, 'p> Dfs<'r, 'p> {
    fn new(recipes: &'r mut Recipes<'p>, bound: Option<u32>, nodes: u64, budget: u64) -> Self {
        Dfs {
            recipes,
            frame: Vec::new(),
            visited: Visited::new(bound.is_some()),
            kids: Vec::new(),
            path: Vec::new(),
            trs: Vec::new(),
            bound: bound.unwrap_or(u32::MAX),
            cut: false,
            nodes,
            budget,
        }
    }

    /// Runs the pass from `(start, s)`.
    fn run(&mut self, sem: &mut Semantics<'p>, start: NodeId, s: &State) -> Result<Pass, RunError> {
        let (mut n, mut state, mut actions) = (start, s.clone(), 0);
        loop {
            if self.enter(sem, n, &state, actions)? {
                return Ok(Pass::Found(self.plan()));
            }
            match self.next() {
                Some(c) => (n, state, actions) = c,
                None => return Ok(Pass::Exhausted { cut: self.cut }),
            }
        }
    }

    /// Expands `(n, s)` unless it was expanded before: true when it is final, else its
    /// children go on the path.
    fn enter(
        &mut self,
        sem: &mut Semantics<'p>,
        n: NodeId,
        s: &State,
        actions: u32,
    ) -> Result<bool, RunError> {
        if !self.visited.first_visit(fingerprint(n, s), actions) {
            return Ok(false);
        }
        let got = self
            .recipes
            .stop_or_trans(sem, n, s, &mut self.trs, &mut self.frame)?;
        let (fin, trs) = match got {
            Got::Leaf(i) => {
                let (fin, trs, _) = self.recipes.leaf(i);
                (fin, trs)
            }
            Got::Fresh(fin) => (fin, &self.trs[..]),
        };
        if fin {
            return Ok(true);
        }
        self.nodes += 1;
        if self.nodes > self.budget {
            return Err(budget_error(self.budget));
        }
        let first = self.kids.len();
        for t in trs {
            successors(sem, t, s, &mut self.kids)?;
        }
        self.path.push(Frame {
            first,
            next: first,
            actions,
        });
        Ok(false)
    }

    /// The next configuration to enter, backtracking over configurations whose children
    /// are all tried; `None` when the whole space is.
    fn next(&mut self) -> Option<(NodeId, State, u32)> {
        loop {
            let f = self.path.last_mut()?;
            if f.next < self.kids.len() {
                let k = &self.kids[f.next];
                f.next += 1;
                let actions = f.actions + u32::from(matches!(k.step, Step::Action(..)));
                if actions > self.bound {
                    self.cut = true;
                    continue;
                }
                return Some((k.next, k.after.clone(), actions));
            }
            self.kids.truncate(f.first);
            self.path.pop();
        }
    }

    /// The steps from the start to the configuration entered last.
    fn plan(&self) -> Vec<PlanStep> {
        self.path
            .iter()
            .map(|f| self.kids[f.next - 1].clone())
            .collect()
    }

    fn stats(&self, rounds: u32) -> SearchStats {
        SearchStats {
            nodes: self.nodes,
            rounds,
            table_bytes: self.visited.bytes(),
        }
    }
}

/// Appends the children of transition `t` from `s` to `kids`.
fn successors(
    sem: &mut Semantics<'_>,
    t: &Tr,
    s: &State,
    kids: &mut Vec<PlanStep>,
) -> Result<(), RunError> {
    sem.each_successor(t, s, |outcome, after| {
        kids.push(PlanStep {
            step: t.step.clone(),
            outcome,
            next: t.next,
            after,
        });
    })
}

impl<'p> Semantics<'p> {
    /// Depth-first search from `(start, s)` within `budget` expansions.
    pub(super) fn search_dfs(
        &mut self,
        start: NodeId,
        s: &State,
        budget: u64,
    ) -> Result<Option<Plan>, RunError> {
        let mut recipes = recipes();
        let mut dfs = Dfs::new(&mut recipes, None, 0, budget);
        Ok(match dfs.run(self, start, s)? {
            Pass::Found(steps) => Some(plan(s, steps, dfs.stats(1))),
            Pass::Exhausted { .. } => None,
        })
    }

    /// Iterative deepening from `(start, s)`: depth-first passes allowing 0, 1, 2... actions,
    /// until one finds a final configuration (whose plan then has the fewest actions) or
    /// one exhausts the space without cutting anything; `budget` bounds all passes together.
    pub(super) fn search_shortest(
        &mut self,
        start: NodeId,
        s: &State,
        budget: u64,
    ) -> Result<Option<Plan>, RunError> {
        let (mut nodes, mut bytes) = (0, 0);
        let mut recipes = recipes();
        for bound in 0..=u32::MAX {
            let mut dfs = Dfs::new(&mut recipes, Some(bound), nodes, budget);
            let pass = dfs.run(self, start, s)?;
            let mut stats = dfs.stats(bound + 1);
            bytes = bytes.max(stats.table_bytes);
            stats.table_bytes = bytes;
            nodes = stats.nodes;
            match pass {
                Pass::Found(steps) => return Ok(Some(plan(s, steps, stats))),
                Pass::Exhausted { cut: false } => return Ok(None),
                Pass::Exhausted { cut: true } => {}
            }
        }
        Ok(None)
    }
}

fn plan(s: &State, steps: Vec<PlanStep>, stats: SearchStats) -> Plan {
    Plan {
        start: s.clone(),
        steps,
        stats,
        timed: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_program as program;

    /// The plan (its steps) and the configurations expanded by a depth-first search that
    /// expands every configuration directly, in [`Dfs`]'s order.
    fn direct_dfs(sem: &mut Semantics<'_>, start: NodeId, s: &State) -> (Vec<String>, u64) {
        let mut visited = std::collections::HashSet::new();
        let mut path: Vec<(Vec<PlanStep>, usize)> = Vec::new();
        let (mut n, mut st, mut nodes) = (start, s.clone(), 0);
        loop {
            if visited.insert(fingerprint(n, &st)) {
                let mut trs = Vec::new();
                if final_or_trans(sem, n, &st, &mut trs).unwrap() {
                    let plan = path.iter().map(|(k, i)| format!("{:?}", k[*i - 1].step));
                    return (plan.collect(), nodes);
                }
                nodes += 1;
                let mut kids = Vec::new();
                for t in &trs {
                    successors(sem, t, &st, &mut kids).unwrap();
                }
                path.push((kids, 0));
            }
            loop {
                let Some((kids, i)) = path.last_mut() else {
                    return (Vec::new(), nodes);
                };
                if let Some(k) = kids.get(*i) {
                    (n, st) = (k.next, k.after.clone());
                    *i += 1;
                    break;
                }
                path.pop();
            }
        }
    }

    /// The plan and configurations expanded of `search_dfs` (by recipes).
    fn by_recipes(sem: &mut Semantics<'_>, start: NodeId, s: &State) -> (Vec<String>, u64) {
        let plan = sem.search_dfs(start, s, u64::MAX).unwrap();
        let plan = plan.expect("a plan");
        let steps = plan.steps.iter().map(|k| format!("{:?}", k.step));
        (steps.collect(), plan.stats.nodes)
    }

    #[test]
    fn searching_by_recipes_expands_what_direct_expansion_does() {
        let bodies = [
            "while k < 3 { choose { up; } or { if on { down; } else { flip; } } } test on;",
            "star { conc { up; } and { if k > 1 { down; } } } test k == 1;",
            "pconc { whenever on { flip; } } then { while k < 2 { up; } } test k == 2 and not on;",
            "while k < 3 { let j = k + 1; up; } test k == 3;",
            "pick d in Two { if d == k { up; } else { flip; } } star { up; } test k == 3;",
            "go(3); go(1); test not on and k == 1;",
        ];
        for body in bodies {
            let prog = program(&format!(
                "domain Two = 0..1
                 fluent k: int = 0
                 fluent on: bool = false
                 action up {{ requires k < 3; effect {{ k := k + 1; }} }}
                 action down {{ requires k > 0; effect {{ k := k - 1; }} }}
                 action flip {{ effect {{ on := not on; }} }}
                 proc go(n: int) {{ while k != n {{ if k < n {{ up; }} else {{ down; }} }} flip; }}
                 proc main() {{ {body} }}"
            ));
            let s = crate::act::initial_state(&prog).unwrap();
            let main = prog.proc_named("main").unwrap();
            let (mut a, mut b) = (Semantics::new(&prog), Semantics::new(&prog));
            let (na, nb) = (a.call_node(main, Vec::new()), b.call_node(main, Vec::new()));
            let want = direct_dfs(&mut a, na, &s);
            assert!(!want.0.is_empty(), "{body}");
            assert_eq!(by_recipes(&mut b, nb, &s), want, "{body}");
        }
    }
}
