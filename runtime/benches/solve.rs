#![expect(
    missing_docs,
    reason = "criterion's macros generate undocumented functions"
)]
//! `solve` benchmarks on the grid delivery program of LANGUAGE.md: `deliver` planned with
//! horizons 1..12 with the transposition table and 1..8 without, and with the table at
//! horizons 16, 32 and 64 with the policy made a DAG (what `readylog solve` writes). Each plan
//! starts from fresh node tables, as `readylog solve` does; the nodes expanded are printed
//! beside each group.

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

criterion_group!(benches, memo, no_memo, memo_dag);
criterion_main!(benches);
