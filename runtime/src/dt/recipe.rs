//! Per remainder, its expansions as a decision tree over the questions they ask of the
//! state (`dt/tape.rs`), so that expanding a configuration again evaluates only its
//! conditions and preconditions instead of walking its statements and interning its
//! successors.
//!
//! An expansion is `Semantics::stop_or_trans` for `solve` (or what [`Recipes::new`] is
//! given: `search` expands by Final, then Trans).
//!
//! The first expansion of a remainder runs the expansion with a tape: the
//! questions asked, in order, with their answers, lead to what it gave (finality and
//! transitions). A later expansion of the same remainder asks the recorded questions in the
//! new state, following the answers, and takes what it finds at the end; an answer never
//! seen before expands directly with a tape again and adds that path. A remainder whose
//! expansion read the state other than by questions (its tape turned opaque) is always
//! expanded directly, as is any configuration where a question fails (the direct expansion
//! then gives the error with its location and backtrace).

use super::expansion::Found;
use super::tape::{Ask, Tape};
use crate::code::ActionCode;
use crate::error::RunError;
use crate::ir::Program;
use crate::node::NodeId;
use crate::state::State;
use crate::trans::{Semantics, Tr};

/// No step yet (a root or a branch not yet taken).
const UNSEEN: u32 = u32::MAX;
/// A root whose expansions are not replayable.
const OPAQUE: u32 = u32::MAX - 1;
/// The most steps kept: past this, new paths are expanded directly and not recorded.
const MAX_STEPS: usize = 1 << 20;

/// A step of a decision tree.
enum Step<'p> {
    /// Ask a question (with the code of its action, for a precondition); the next step by
    /// its answer (false, true).
    Ask {
        ask: Ask,
        code: Option<&'p ActionCode>,
        next: [u32; 2],
    },
    /// What the expansion gives: may stop, transitions, the code of each action among them.
    Leaf {
        fin: bool,
        trs: Vec<Tr>,
        codes: Vec<Option<&'p ActionCode>>,
    },
}

/// Where an expansion's result is.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Got {
    /// In the recipe: [`Recipes::leaf`].
    Leaf(u32),
    /// Expanded directly into the caller's buffer, with its finality.
    Fresh(bool),
}

/// How a remainder is expanded in a state: whether it may stop, and its transitions
/// appended to the buffer.
pub(crate) type Expand<'p> =
    fn(&mut Semantics<'p>, NodeId, &State, &mut Vec<Tr>) -> Result<bool, RunError>;

/// The decision trees of the remainders expanded so far, by remainder.
pub(crate) struct Recipes<'p> {
    roots: Vec<u32>,
    steps: Vec<Step<'p>>,
    expand: Expand<'p>,
}

impl Default for Recipes<'_> {
    /// Recipes of `solve`'s expansion, `Semantics::stop_or_trans`.
    fn default() -> Self {
        Recipes::new(|sem, n, s, buf| sem.stop_or_trans(n, s, buf))
    }
}

/// Where to link a new step: a root, or a branch of a step.
#[derive(Clone, Copy)]
enum Link {
    Root(NodeId),
    Branch(u32, bool),
}

impl<'p> Recipes<'p> {
    /// Recipes of the expansion `expand`.
    pub(crate) fn new(expand: Expand<'p>) -> Self {
        Recipes {
            roots: Vec::new(),
            steps: Vec::new(),
            expand,
        }
    }

    /// What the expansion gives at `(n, s)`: a leaf of the recipe, or the result expanded
    /// into `buf`; `frame` is a frame for the questions.
    pub(crate) fn stop_or_trans(
        &mut self,
        sem: &mut Semantics<'p>,
        n: NodeId,
        s: &State,
        buf: &mut Vec<Tr>,
        frame: &mut Vec<crate::value::Value>,
    ) -> Result<Got, RunError> {
        let mut at = self.roots.get(n as usize).copied().unwrap_or(UNSEEN);
        if at == OPAQUE {
            return direct(self.expand, sem, n, s, buf);
        }
        while at != UNSEEN {
            match &self.steps[at as usize] {
                Step::Leaf { .. } => return Ok(Got::Leaf(at)),
                Step::Ask { ask, code, next } => match ask.answer(sem, s, frame, *code) {
                    Ok(b) => at = next[usize::from(b)],
                    Err(_) => return direct(self.expand, sem, n, s, buf),
                },
            }
        }
        self.record(sem, n, s, buf)
    }

    /// The finality, transitions and action codes of leaf `i`.
    pub(crate) fn leaf(&self, i: u32) -> Found<'_, 'p> {
        match &self.steps[i as usize] {
            Step::Leaf { fin, trs, codes } => (*fin, trs, codes),
            Step::Ask { .. } => (false, &[], &[]),
        }
    }

    /// Expands `(n, s)` with a tape and adds its path.
    fn record(
        &mut self,
        sem: &mut Semantics<'p>,
        n: NodeId,
        s: &State,
        buf: &mut Vec<Tr>,
    ) -> Result<Got, RunError> {
        buf.clear();
        let was = sem.tape.replace(Tape::default());
        let r = (self.expand)(sem, n, s, buf);
        let tape = std::mem::replace(&mut sem.tape, was).unwrap_or_default();
        let fin = r?;
        if tape.opaque {
            self.set_root(n, OPAQUE);
            return Ok(Got::Fresh(fin));
        }
        if self.steps.len() + tape.asks.len() >= MAX_STEPS {
            return Ok(Got::Fresh(fin));
        }
        Ok(match self.insert(sem.prog, n, &tape.asks, (fin, buf)) {
            Some(i) => Got::Leaf(i),
            None => Got::Fresh(fin),
        })
    }

    /// Adds the path of `asks` from the root of `n` to a new leaf; `None` (and the root
    /// made opaque) when the path does not fit the tree, which a deterministic expansion
    /// never does.
    fn insert(
        &mut self,
        prog: &'p Program,
        n: NodeId,
        asks: &[(Ask, bool)],
        (fin, trs): (bool, &[Tr]),
    ) -> Option<u32> {
        let mut link = Link::Root(n);
        let mut at = self.roots.get(n as usize).copied().unwrap_or(UNSEEN);
        let mut k = 0;
        while at != UNSEEN {
            match (&self.steps[at as usize], asks.get(k)) {
                (Step::Ask { ask, next, .. }, Some(&(q, b))) if *ask == q => {
                    link = Link::Branch(at, b);
                    at = next[usize::from(b)];
                    k += 1;
                }
                _ => {
                    self.set_root(n, OPAQUE);
                    return None;
                }
            }
        }
        for &(ask, b) in &asks[k..] {
            let code = ask.code(prog);
            let next = [UNSEEN; 2];
            let i = self.push(link, Step::Ask { ask, code, next });
            link = Link::Branch(i, b);
        }
        let codes = trs.iter().map(|t| action_code(prog, t)).collect();
        let trs = trs.to_vec();
        Some(self.push(link, Step::Leaf { fin, trs, codes }))
    }

    /// Adds a step where `link` points.
    fn push(&mut self, link: Link, step: Step<'p>) -> u32 {
        let i = self.steps.len() as u32;
        self.steps.push(step);
        match link {
            Link::Root(n) => self.set_root(n, i),
            Link::Branch(at, b) => {
                if let Step::Ask { next, .. } = &mut self.steps[at as usize] {
                    next[usize::from(b)] = i;
                }
            }
        }
        i
    }

    fn set_root(&mut self, n: NodeId, v: u32) {
        let n = n as usize;
        if self.roots.len() <= n {
            self.roots.resize(n + 1, UNSEEN);
        }
        self.roots[n] = v;
    }
}

/// The code of a transition's action (none for other steps).
fn action_code<'p>(prog: &'p Program, t: &Tr) -> Option<&'p ActionCode> {
    match &t.step {
        crate::trans::Step::Action(a, args) => crate::act::code_of(prog, *a, args),
        _ => None,
    }
}

/// The expansion into `buf`, without a tape.
fn direct<'p>(
    expand: Expand<'p>,
    sem: &mut Semantics<'p>,
    n: NodeId,
    s: &State,
    buf: &mut Vec<Tr>,
) -> Result<Got, RunError> {
    buf.clear();
    expand(sem, n, s, buf).map(Got::Fresh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_program as program;
    use crate::value::Value;

    /// A remainder's expansion by its recipe, with the steps' remainders.
    fn by_recipe<'p>(
        r: &mut Recipes<'p>,
        sem: &mut Semantics<'p>,
        n: NodeId,
        s: &State,
    ) -> Result<(bool, Vec<String>), String> {
        let (mut buf, mut frame) = (Vec::new(), Vec::new());
        let got = r.stop_or_trans(sem, n, s, &mut buf, &mut frame);
        let (fin, trs) = match got.map_err(|e| e.message)? {
            Got::Leaf(i) => (r.leaf(i).0, r.leaf(i).1.to_vec()),
            Got::Fresh(fin) => (fin, buf),
        };
        Ok((fin, trs.iter().map(|t| format!("{t:?}")).collect()))
    }

    /// The same, expanded directly.
    fn direct(
        sem: &mut Semantics<'_>,
        n: NodeId,
        s: &State,
    ) -> Result<(bool, Vec<String>), String> {
        let mut buf = Vec::new();
        let fin = sem.stop_or_trans(n, s, &mut buf).map_err(|e| e.message)?;
        Ok((fin, buf.iter().map(|t| format!("{t:?}")).collect()))
    }

    #[test]
    fn replayed_expansions_are_the_direct_ones_in_every_state() {
        let bodies = [
            "while k < 3 { choose { up; } or { if on { down; } else { flip; } } or { test(k == 1); } }",
            "loop { conc { up; } and { if k > 0 { down; } } } ",
            "pconc { whenever on { flip; } } then { while k < 2 { up; } }",
            "while k < 3 { let j = k + 1; up; }",
            "while k < 3 { up; let j = k + 1; if j > 2 { down; } }",
            "pick d in Two { if d == k { up; } else { down; } }",
            "star { up; } down;",
            "if 10 div (k - 1) > 0 { up; } else { down; }",
        ];
        for body in bodies {
            let prog = program(&format!(
                "domain Two = 0..1
                 fluent k: int = 0
                 fluent on: bool = false
                 action up {{ requires k < 3; effect {{ k := k + 1; }} }}
                 action down {{ requires k > 0; effect {{ k := k - 1; }} }}
                 action flip {{ effect {{ on := not on; }} }}
                 proc main() {{ {body} }}"
            ));
            let mut sem = Semantics::new(&prog);
            let n = sem.call_node(prog.proc_named("main").unwrap(), Vec::new());
            let s0 = crate::act::initial_state(&prog).unwrap();
            let mut r = Recipes::default();
            // Twice over every state: recorded the first time, replayed the second.
            for _ in 0..2 {
                for k in -1..4 {
                    for on in [false, true] {
                        let mut s = s0.clone();
                        s.set(&prog, 0, &[], Value::Int(k));
                        s.set(&prog, 1, &[], Value::Bool(on));
                        let want = direct(&mut sem, n, &s);
                        assert_eq!(
                            by_recipe(&mut r, &mut sem, n, &s),
                            want,
                            "{body} at {k}, {on}"
                        );
                    }
                }
            }
            // Opaque where the first expansion reads the state other than by questions.
            let replayed = !body.contains("{ let") && !body.contains("pick");
            assert_eq!(r.roots.get(n as usize) != Some(&OPAQUE), replayed, "{body}");
        }
    }
}
