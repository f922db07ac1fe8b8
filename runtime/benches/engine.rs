#![expect(
    missing_docs,
    reason = "criterion's macros generate undocumented functions"
)]
//! Engine benchmarks: online transitions per second on a long deterministic loop, and
//! `search` on blocks world (3..10 blocks, all on the table to one tower) and on an
//! elevator (3..10 lit floors out of 10, a tour within the optimal number of moves).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use readylog_lang::check::{check, load};
use readylog_runtime::event::Event;
use readylog_runtime::ir::Program;
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::{RunOptions, Runner, act, compile};
use std::fmt::Write as _;
use std::time::Duration;

struct Compiled {
    prog: Program,
    sources: readylog_lang::SourceMap,
}

fn compile_str(text: &str) -> Compiled {
    let (loaded, diags) = load("bench.rlg", text.to_string(), &mut |_| {
        Err("no imports".into())
    });
    assert!(diags.is_empty(), "{diags:?}");
    let (env, diags) = check(&loaded);
    assert!(diags.is_empty(), "{diags:?}\n{text}");
    let prog = compile(&loaded, &env);
    Compiled {
        prog,
        sources: loaded.sources,
    }
}

/// Runs `main`; returns the search nodes reported by `Event::Plan` (summed) and the actions.
fn run(c: &Compiled) -> (u64, u64) {
    let proc = c.prog.proc_named("main").expect("main");
    let state = act::initial_state(&c.prog).expect("initial state");
    let opts = RunOptions {
        until: 1.0e9,
        max_steps: 10_000_000,
        seed: 1,
    };
    let mut world = Symbolic::new(state.clone(), 1, Vec::new());
    let mut runner = Runner::new(&c.prog, &c.sources, proc, state, opts);
    let mut nodes = 0;
    let s = runner
        .run(&mut world, &mut |e| {
            if let Event::Plan { nodes: n, .. } = e {
                nodes += n;
            }
        })
        .unwrap_or_else(|e| panic!("{}", e.message));
    assert_eq!(s.ended, "final");
    (nodes, s.actions)
}

fn online_loop(c: &mut Criterion) {
    let n = 1_000_000u64;
    let prog = compile_str(&format!(
        "fluent n: int = 0
         action inc {{ effect {{ n := n + 1; }} }}
         proc main() {{ while n < {n} {{ inc; }} }}"
    ));
    let mut g = c.benchmark_group("online");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.throughput(Throughput::Elements(n));
    g.bench_function("while_inc_1e6", |b| {
        b.iter(|| {
            let (_, actions) = run(&prog);
            assert_eq!(actions, n);
        });
    });
    g.finish();
}

/// The unconstrained body: any clear block onto any clear block or the table, all blocks
/// starting on the table. Depth-first search returns its first plan, which wanders.
fn blocks_free_program(k: usize) -> String {
    let names: Vec<String> = (1..=k).map(|i| format!("b{i}")).collect();
    let mut goal = Vec::new();
    for w in names.windows(2) {
        goal.push(format!("on({}) == {}", w[0], w[1]));
    }
    let mut t = String::new();
    let _ = write!(
        t,
        "domain Block = {{ {} }}
         fluent on(x: Block): Block? = none
         fn clear(x: Block): bool = not (exists y in Block: on(y) == x)
         fn goal(): bool = {}
         action move(x: Block, y: Block) {{
           requires x != y and clear(x) and clear(y);
           effect {{ on(x) := y; }}
         }}
         action to_table(x: Block) {{ requires clear(x) and on(x) != none; effect {{ on(x) := none; }} }}
         proc main() {{
           search (budget: 5000000) {{
             while not goal() {{
               pick x in Block where clear(x) {{
                 choose {{ pick y in Block where clear(y) {{ move(x, y); }} }} or {{ to_table(x); }}
               }}
             }}
           }}
         }}",
        names.join(", "),
        goal.join(" and ")
    );
    t
}

/// Blocks `1..k` start as one reversed tower (`i` on `i - 1`) and must end as the tower
/// `i` on `i + 1`. The body is the classic goal-directed Golog one: move a clear block that
/// is not yet in place to the table, or onto its goal support once that support is in
/// place; `search` finds the order.
fn blocks_program(k: usize) -> String {
    format!(
        "domain Blk = 1..{k}
         fluent on(x: Blk): Blk? = none
         {inits}
         fn clear(x: Blk): bool = not (exists y in Blk: on(y) == x)
         fn placed(i: Blk): bool = if i == {k} then on(i) == none else on(i) == i + 1
         fn done(i: Blk): bool = forall j in Blk: j < i or placed(j)
         fn goal(): bool = forall j in Blk: placed(j)
         action move(x: Blk, y: Blk) {{
           requires x != y and clear(x) and clear(y);
           effect {{ on(x) := y; }}
         }}
         action to_table(x: Blk) {{ requires clear(x) and on(x) != none; effect {{ on(x) := none; }} }}
         proc main() {{
           search (budget: 5000000) {{
             while not goal() {{
               pick x in Blk where clear(x) and not done(x) {{
                 choose {{
                   pick y in Blk where y == x + 1 and clear(y) and done(y) {{ move(x, y); }}
                 }} or {{
                   to_table(x);
                 }}
               }}
             }}
           }}
         }}",
        inits = (2..=k).map(|i| format!("init on({i}) = {};", i - 1)).collect::<Vec<_>>().join(" ")
    )
}

/// `lit` floors lit out of 10, spread out; the elevator starts at floor 5 and must serve
/// them within the optimal number of moves.
fn elevator_program(lit: usize) -> String {
    let floors: Vec<i64> = [1, 10, 3, 8, 2, 9, 4, 7, 6, 5][..lit].to_vec();
    let start = 5i64;
    let lo = *floors.iter().min().unwrap_or(&start);
    let hi = *floors.iter().max().unwrap_or(&start);
    let lo = lo.min(start);
    let hi = hi.max(start);
    let limit = (hi - lo) + (start - lo).min(hi - start);
    let mut t = String::new();
    let _ = write!(
        t,
        "domain Floor = 1..10
         fluent at: Floor = {start}
         fluent moves: int = 0
         fluent light(n: Floor): bool = false
         {}
         fn some_light(): bool = exists n in Floor: light(n)
         action go(f: Floor) {{ effect {{ moves := moves + abs(f - at); at := f; }} }}
         action turn_off(f: Floor) {{ requires light(f) and at == f; effect {{ light(f) := false; }} }}
         proc main() {{
           search (budget: 5000000) {{
             while some_light() {{
               pick f in Floor where light(f) {{ go(f); test moves <= {limit}; turn_off(f); }}
             }}
           }}
         }}",
        floors
            .iter()
            .map(|f| format!("init light({f}) = true;"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    t
}

fn search_group(
    c: &mut Criterion,
    group: &str,
    sizes: std::ops::RangeInclusive<usize>,
    f: fn(usize) -> String,
) {
    let mut g = c.benchmark_group(group);
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for k in sizes {
        let prog = compile_str(&f(k));
        let (nodes, actions) = run(&prog);
        eprintln!("{group}/{k}: {nodes} search nodes, plan of {actions} actions");
        g.throughput(Throughput::Elements(nodes.max(1)));
        g.bench_with_input(BenchmarkId::from_parameter(k), &prog, |b, p| {
            b.iter(|| run(p));
        });
    }
    g.finish();
}

fn blocks(c: &mut Criterion) {
    search_group(c, "search_blocks", 3..=10, blocks_program);
    // Beyond 7 blocks the first plan depth-first search finds for the unconstrained body
    // grows past 240,000 moves, so this group stops at 7.
    search_group(c, "search_blocks_free", 3..=7, blocks_free_program);
}

fn elevator(c: &mut Criterion) {
    search_group(c, "search_elevator", 3..=10, elevator_program);
}

criterion_group!(benches, online_loop, blocks, elevator);
criterion_main!(benches);
