//! `solve` values against an independent explicit-state expectimax of the grid delivery MDP
//! (LANGUAGE.md section 1), and memo against no-memo.

use readylog_lang::check::{check, load};
use readylog_runtime::dt::{Policies, SolveConfig, Solver};
use readylog_runtime::trans::Semantics;
use readylog_runtime::{act, compile};

const DELIVERY: &str = include_str!("../../programs/classic/grid_delivery.rlg");

/// (rx, ry, holding, px, py)
type S = (i64, i64, bool, i64, i64);

fn delivered(s: S) -> bool {
    s.3 == 3 && s.4 == 3 && !s.2
}

fn reward(s: S) -> f64 {
    if delivered(s) { 100.0 } else { -1.0 }
}

fn inside(x: i64, y: i64) -> bool {
    (1..=4).contains(&x) && (1..=4).contains(&y)
}

/// The successors of each possible action, in the program's `choose` order:
/// move north, south, east, west, pickup, drop.
fn actions(s: S) -> Vec<Vec<(f64, S)>> {
    let (rx, ry, holding, px, py) = s;
    let mut out = Vec::new();
    for (dx, dy) in [(0, 1), (0, -1), (1, 0), (-1, 0)] {
        if inside(rx + dx, ry + dy) {
            out.push(vec![(0.8, (rx + dx, ry + dy, holding, px, py)), (0.2, s)]);
        }
    }
    if rx == px && ry == py && !holding {
        out.push(vec![(0.9, (rx, ry, true, px, py)), (0.1, s)]);
    }
    if holding {
        out.push(vec![(1.0, (rx, ry, false, rx, ry))]);
    }
    out
}

/// DTGolog's value of `while not delivered() { choose ... }` with `h` actions left.
fn reference(s: S, h: u32) -> f64 {
    if delivered(s) || h == 0 {
        return reward(s);
    }
    let best = actions(s)
        .into_iter()
        .map(|outs| {
            outs.iter()
                .map(|(p, t)| p * reference(*t, h - 1))
                .sum::<f64>()
        })
        .fold(f64::NEG_INFINITY, f64::max);
    reward(s) + best
}

fn engine(h: u32, memo: bool) -> (f64, f64, u64) {
    let (loaded, d) = load("grid_delivery.rlg", DELIVERY.to_string(), &mut |_| {
        Err("none".into())
    });
    assert!(d.is_empty());
    let (env, d) = check(&loaded);
    assert!(d.is_empty());
    let prog = compile(&loaded, &env);
    let state = act::initial_state(&prog).unwrap();
    let mut sem = Semantics::new(&prog);
    let node = sem.call_node(prog.proc_named("deliver").unwrap(), Vec::new());
    let reward = prog.reward.clone().map(|(_, r)| r);
    let cfg = SolveConfig {
        horizon: h,
        reward,
        leaves: false,
        discount: 1.0,
        budget: 10_000_000,
        memo,
    };
    let mut policies = Policies::default();
    let sol = Solver::new(&mut sem, &mut policies, cfg)
        .solve(node, &state)
        .unwrap();
    (sol.value, sol.success, sol.stats.nodes)
}

#[test]
fn horizons_one_to_five_are_minus_h_plus_one_with_certain_success() {
    for h in 1..=5 {
        let (v, p, _) = engine(h, true);
        assert!((v + f64::from(h + 1)).abs() < 1e-9, "H={h}: {v}");
        assert_eq!(p, 1.0);
    }
}

#[test]
fn values_match_an_explicit_state_expectimax() {
    for h in 1..=8 {
        let (v, _, _) = engine(h, true);
        let r = reference((1, 1, false, 2, 2), h);
        assert!((v - r).abs() < 1e-9, "H={h}: engine {v}, reference {r}");
    }
}

#[test]
fn memo_and_no_memo_agree_and_memo_expands_fewer_nodes() {
    for h in 1..=5 {
        let (a, pa, na) = engine(h, true);
        let (b, pb, nb) = engine(h, false);
        assert_eq!(a.to_bits(), b.to_bits(), "H={h}");
        assert_eq!(pa, pb);
        assert!(na <= nb, "H={h}: memo {na} vs no memo {nb}");
    }
}
