#![expect(
    missing_docs,
    reason = "criterion's macros generate undocumented functions"
)]
//! `solve` benchmarks on the grid delivery program of LANGUAGE.md: `deliver` planned with
//! horizons 1..12 with the transposition table and 1..8 without, and with the table at
//! horizons 16, 32 and 64 with the policy made a DAG (what `readylog solve` writes). Each plan
//! starts from fresh node tables, as `readylog solve` does; the nodes expanded are printed
//! beside each group. `hand_written_delivery` is the limit to measure against: the same tree
//! searched by a function written for this one domain, states as five integers.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use readylog_lang::check::{check, load};
use readylog_runtime::dt::{Policies, PolicyDag, SolveConfig, Solver};
use readylog_runtime::ir::Program;
use readylog_runtime::trans::Semantics;
use readylog_runtime::{State, act, compile};
use std::time::Duration;

const DELIVERY: &str = include_str!("../../programs/classic/grid_delivery.rlg");

fn delivery() -> (Program, State) {
    let (loaded, d) = load("grid_delivery.rlg", DELIVERY.to_string(), &mut |_| {
        Err("no imports".into())
    });
    assert!(d.is_empty(), "{d:?}");
    let (env, d) = check(&loaded);
    assert!(d.is_empty(), "{d:?}");
    let prog = compile(&loaded, &env);
    let s0 = act::initial_state(&prog).expect("initial state");
    (prog, s0)
}

/// Plans `deliver` with horizon `h`; returns the value and the nodes expanded.
fn plan(prog: &Program, s0: &State, h: u32, memo: bool) -> (f64, u64) {
    let (value, nodes, _) = plan_dag(prog, s0, h, memo, false);
    (value, nodes)
}

/// [`plan`], and the policy's distinct nodes when `dag` asks for the DAG (else 0).
fn plan_dag(prog: &Program, s0: &State, h: u32, memo: bool, dag: bool) -> (f64, u64, usize) {
    let mut sem = Semantics::new(prog);
    let node = sem.call_node(prog.proc_named("deliver").expect("deliver"), Vec::new());
    let cfg = SolveConfig {
        horizon: h,
        reward: prog.reward.clone().map(|(_, r)| r),
        leaves: false,
        discount: 1.0,
        budget: u64::MAX,
        memo,
    };
    let mut policies = Policies::default();
    let sol = Solver::new(&mut sem, &mut policies, cfg)
        .solve(node, s0)
        .expect("solve");
    let size = if dag {
        PolicyDag::new(&policies, sol.policy).len()
    } else {
        0
    };
    (sol.value, sol.stats.nodes, size)
}

fn group(c: &mut Criterion, name: &str, horizons: std::ops::RangeInclusive<u32>, memo: bool) {
    let (prog, s0) = delivery();
    let mut g = c.benchmark_group(name);
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for h in horizons {
        let (value, nodes) = plan(&prog, &s0, h, memo);
        eprintln!("{name}/{h}: {nodes} nodes, value {value}");
        g.throughput(Throughput::Elements(nodes));
        g.bench_with_input(BenchmarkId::from_parameter(h), &h, |b, &h| {
            b.iter(|| plan(&prog, &s0, h, memo));
        });
    }
    g.finish();
}

fn memo(c: &mut Criterion) {
    group(c, "solve_delivery_memo", 1..=12, true);
}

fn no_memo(c: &mut Criterion) {
    group(c, "solve_delivery_no_memo", 1..=8, false);
}

fn memo_dag(c: &mut Criterion) {
    let (prog, s0) = delivery();
    let mut g = c.benchmark_group("solve_delivery_memo_dag");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for h in [16, 32, 64] {
        let (value, nodes, size) = plan_dag(&prog, &s0, h, true, true);
        eprintln!("solve_delivery_memo_dag/{h}: {nodes} nodes, value {value}, {size} policy nodes");
        g.throughput(Throughput::Elements(nodes));
        g.bench_with_input(BenchmarkId::from_parameter(h), &h, |b, &h| {
            b.iter(|| plan_dag(&prog, &s0, h, true, true));
        });
    }
    g.finish();
}

/// The grid delivery state: robot x, y, holding, parcel x, y.
type Cell = (i8, i8, bool, i8, i8);

fn delivered(s: Cell) -> bool {
    s.3 == 3 && s.4 == 3 && !s.2
}

fn reward(s: Cell) -> f64 {
    if delivered(s) { 100.0 } else { -1.0 }
}

/// Q of `while not delivered() { choose { move(d) ... pickup; drop; } }` with `h` actions
/// left, DTGolog's tree search written by hand: every configuration counted in `nodes` as
/// `solve` counts it, alternatives in the program's order, ties to the first.
fn hand_q(s: Cell, h: u32, nodes: &mut u64) -> f64 {
    *nodes += 1;
    if h == 0 || delivered(s) {
        return 0.0;
    }
    let (rx, ry, holding, px, py) = s;
    let v = |t: Cell, nodes: &mut u64| reward(t) + hand_q(t, h - 1, nodes);
    let mut best = f64::NEG_INFINITY;
    for (dx, dy) in [(0, 1), (0, -1), (1, 0), (-1, 0)] {
        let (x, y) = (rx + dx, ry + dy);
        if (1..=4).contains(&x) && (1..=4).contains(&y) {
            let q = 0.8 * v((x, y, holding, px, py), nodes) + 0.2 * v(s, nodes);
            best = best.max(q);
        }
    }
    if rx == px && ry == py && !holding {
        best = best.max(0.9 * v((rx, ry, true, px, py), nodes) + 0.1 * v(s, nodes));
    }
    if holding {
        best = best.max(v((rx, ry, false, rx, ry), nodes));
    }
    best
}

fn hand_written(c: &mut Criterion) {
    let (prog, s0) = delivery();
    let start: Cell = (1, 1, false, 2, 2);
    let mut g = c.benchmark_group("hand_written_delivery");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for h in [6, 8] {
        let mut nodes = 0;
        let value = reward(start) + hand_q(start, h, &mut nodes);
        let (want, want_nodes) = plan(&prog, &s0, h, false);
        assert_eq!(
            nodes, want_nodes,
            "the hand-written search visits solve's tree"
        );
        assert!((value - want).abs() < 1e-9, "{value} vs {want}");
        eprintln!("hand_written_delivery/{h}: {nodes} nodes, value {value}");
        g.throughput(Throughput::Elements(nodes));
        g.bench_with_input(BenchmarkId::from_parameter(h), &h, |b, &h| {
            b.iter(|| hand_q(std::hint::black_box(start), h, &mut 0));
        });
    }
    g.finish();
}

criterion_group!(benches, memo, no_memo, memo_dag, hand_written);
criterion_main!(benches);
