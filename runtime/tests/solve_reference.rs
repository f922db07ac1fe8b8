//! `solve` values against an independent explicit-state expectimax of the grid delivery MDP
//! (LANGUAGE.md section 1), with and without discount, and memo against no-memo (identical
//! values and policies).

mod solve_common;

use readylog_runtime::dt::policy_size;
use solve_common::{plan, plan_both, same_policy};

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

/// DTGolog's value of `while not delivered() { choose ... }` with `h` actions left, each
/// later step discounted by `g`.
fn reference_discounted(s: S, h: u32, g: f64) -> f64 {
    if delivered(s) || h == 0 {
        return reward(s);
    }
    let best = actions(s)
        .into_iter()
        .map(|outs| {
            outs.iter()
                .map(|(p, t)| p * g * reference_discounted(*t, h - 1, g))
                .sum::<f64>()
        })
        .fold(f64::NEG_INFINITY, f64::max);
    reward(s) + best
}

fn reference(s: S, h: u32) -> f64 {
    reference_discounted(s, h, 1.0)
}

fn engine(h: u32, memo: bool) -> (f64, f64, u64) {
    let p = plan(DELIVERY, "deliver", h, memo);
    (p.value, p.success, p.nodes)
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
fn discounted_values_match_the_discounted_expectimax() {
    // Without memo, horizon 8 takes too long for a debug build; 3 and 6 compare both.
    let prog = solve_common::compiled(DELIVERY);
    let mut sem = readylog_runtime::trans::Semantics::new(&prog);
    let cfg = solve_common::config(&prog, 8, true, 0.9);
    let eight = solve_common::solve(&prog, &mut sem, "deliver", cfg).unwrap();
    let r = reference_discounted((1, 1, false, 2, 2), 8, 0.9);
    assert!(
        (eight.value - r).abs() < 1e-9,
        "H=8: engine {}, reference {r}",
        eight.value
    );
    for h in [3, 6] {
        let (a, b) = plan_both(DELIVERY, "deliver", h, 0.9);
        let r = reference_discounted((1, 1, false, 2, 2), h, 0.9);
        assert!(
            (a.value - r).abs() < 1e-9,
            "H={h}: engine {}, reference {r}",
            a.value
        );
        assert_eq!(
            a.value.to_bits(),
            b.value.to_bits(),
            "H={h}: memo and no memo"
        );
        assert!(same_policy(&a.policies, a.root, &b.policies, b.root));
        assert!((a.value - reference((1, 1, false, 2, 2), h)).abs() > 1e-6);
    }
}

#[test]
fn memo_and_no_memo_give_identical_values_and_policies() {
    for h in 1..=6 {
        let (a, b) = plan_both(DELIVERY, "deliver", h, 1.0);
        assert_eq!(a.value.to_bits(), b.value.to_bits(), "H={h}");
        assert_eq!(a.success.to_bits(), b.success.to_bits(), "H={h}");
        assert!(
            same_policy(&a.policies, a.root, &b.policies, b.root),
            "H={h}: policies differ"
        );
        assert_eq!(
            policy_size(&a.policies, a.root),
            policy_size(&b.policies, b.root)
        );
        assert!(
            a.nodes <= b.nodes,
            "H={h}: memo {} vs no memo {}",
            a.nodes,
            b.nodes
        );
    }
}
