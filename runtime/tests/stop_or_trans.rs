//! `stop_or_trans` (what `solve` expands with) against `may_stop_at` then `trans`, on every
//! configuration reachable in a few steps: the same finality, transitions and errors.

mod common;
use readylog_runtime::trans::{Semantics, Step};
use readylog_runtime::{State, act};

const TEXT: &str = "
domain Dir = { left, right }
fluent n: int = 0
fluent k: int = 2
action inc { effect { n := n + 1; } }
action dec { requires n > 0; effect { n := n - 1; } }
action drain { effect { k := k - 1; } }
action coin { outcome up prob 0.5 { n := n + 2; } outcome down prob 0.5 { } }
proc loops() {
  while n < 3 {
    choose { inc; } or { dec; } or { coin; }
  }
}
proc finals() {
  while n < 2 { choose { inc; } or { nil; } }
}
proc errs() {
  while 4 div k > 1 { drain; }
}
proc nested() {
  while n < 4 { while n < 2 { inc; } inc; }
}
proc prio() {
  pconc { whenever n == 1 { dec; } } then { star { inc; } }
}
proc may_end() {
  while n < 3 { star { inc; } coin; }
}
";

type Seen = (bool, Vec<(Step, u32)>);

fn both(sem: &mut Semantics<'_>, n: u32, s: &State) -> [Result<Seen, String>; 2] {
    let split = (|| {
        let fin = sem.may_stop_at(n, s)?;
        let mut out = Vec::new();
        sem.trans(n, s, &mut out)?;
        Ok((fin, out.into_iter().map(|t| (t.step, t.next)).collect()))
    })();
    let mut out = Vec::new();
    let joint = sem
        .stop_or_trans(n, s, &mut out)
        .map(|f| (f, out.into_iter().map(|t| (t.step, t.next)).collect()));
    let msg = |r: Result<Seen, readylog_runtime::RunError>| r.map_err(|e| e.message);
    [msg(split), msg(joint)]
}

#[test]
fn stop_or_trans_is_may_stop_then_trans_on_every_reachable_configuration() {
    let prog = common::compile_str(TEXT).prog;
    let s0 = act::initial_state(&prog).unwrap();
    let (mut checked, mut errors, mut finals, mut both_ways) = (0, 0, 0, 0);
    for name in ["loops", "finals", "errs", "nested", "prio", "may_end"] {
        let mut sem = Semantics::new(&prog);
        let root = sem.call_node(prog.proc_named(name).unwrap(), Vec::new());
        let mut frontier = vec![(root, s0.clone())];
        for _ in 0..6 {
            let mut next = Vec::new();
            for (n, s) in frontier {
                let [split, joint] = both(&mut sem, n, &s);
                assert_eq!(split, joint, "{name}: node {n}");
                checked += 1;
                let Ok((fin, trs)) = split else {
                    errors += 1;
                    continue;
                };
                finals += usize::from(fin);
                both_ways += usize::from(fin && !trs.is_empty());
                let mut out = Vec::new();
                sem.trans(n, &s, &mut out).unwrap();
                for t in out {
                    for (_, s2) in sem.successors(&t, &s).unwrap() {
                        next.push((t.next, s2));
                    }
                }
                assert!(fin || !trs.is_empty() || name == "loops");
            }
            frontier = next;
        }
    }
    // The walk must reach finals, errors and plenty of configurations to mean anything.
    assert!(
        checked > 100 && errors > 0 && finals > 0 && both_ways > 0,
        "{checked} {errors} {finals} {both_ways}"
    );
}
