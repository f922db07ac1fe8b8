//! Parse plus check of generated programs: a mix of every common form at 1,000, 10,000 and
//! 100,000 lines, and programs of 100,000 lines of one shape each (a long flat procedure,
//! many small functions, a long chain of functions, a long chain of procedures, deep but
//! legal nesting), the target being under a second for each; and a million operators in
//! flat chains of ten thousand.
//! Run with `cargo bench -p readylog-lang --bench parse_check`.
#![expect(
    missing_docs,
    reason = "criterion's macros generate undocumented functions"
)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use readylog_lang::check::{check, load};
use readylog_lang::parser::MAX_NESTING;
use std::fmt::Write;

/// The lines of each one-shape program.
const LINES: usize = 100_000;

/// A program of about `lines` lines: blocks of domains, fluents, functions, stochastic
/// actions and procedures with every common statement form.
fn mixed(lines: usize) -> String {
    let mut s = String::new();
    let mut i = 0;
    while s.lines().count() < lines {
        let _ = write!(
            s,
            "domain D{i} = {{ a{i}, b{i}, c{i} }}\n\
             fluent pos{i}(d: D{i}): int = 0\n\
             fluent on{i}: bool = false\n\
             fn near{i}(d: D{i}): bool = pos{i}(d) >= 1 and pos{i}(d) <= 4 or not on{i}\n\
             action step{i}(d: D{i}) {{\n  requires near{i}(d);\n  outcome ok prob 0.8 {{ pos{i}(d) := pos{i}(d) + 1; }}\n  outcome no prob 0.2 {{ }}\n}}\n\
             action flip{i} {{ effect {{ on{i} := not on{i}; }} }}\n\
             proc run{i}() {{\n  while not on{i} {{\n    choose {{ step{i}(a{i}); }} or {{ flip{i}; }}\n  }}\n  pick d in D{i} where pos{i}(d) < 3 {{ step{i}(d); }}\n  if exists d in D{i}: pos{i}(d) > 2 {{ flip{i}; }} else {{ nil; }}\n}}\n"
        );
        i += 1;
    }
    s
}

const PRELUDE: &str = "fluent x: int = 0\naction a { effect { x := x + 1; } }\n";

/// One procedure of `LINES` statements.
fn flat_procedure() -> String {
    let mut s = format!("{PRELUDE}proc main() {{\n");
    for i in 0..LINES {
        let _ = match i % 4 {
            0 => writeln!(s, "  a;"),
            1 => writeln!(s, "  if x < {i} {{ a; }}"),
            2 => writeln!(s, "  test x >= 0;"),
            _ => writeln!(s, "  while x < {i} {{ a; }}"),
        };
    }
    s.push_str("}\n");
    s
}

/// `LINES` small functions.
fn small_functions() -> String {
    let mut s = String::from(PRELUDE);
    for i in 0..LINES {
        let _ = writeln!(s, "fn f{i}(k: int): int = k * 2 + {i} - x");
    }
    s
}

/// `LINES` functions, each calling the next.
fn function_chain() -> String {
    let mut s = String::from(PRELUDE);
    for i in 0..LINES {
        let _ = writeln!(s, "fn f{i}(): int = f{}() + 1", i + 1);
    }
    let _ = writeln!(s, "fn f{LINES}(): int = 0");
    s
}

/// `LINES` procedures, each calling the next before any step (after an `if` without
/// `else`): the recursion check follows the whole chain.
fn procedure_chain() -> String {
    let mut s = String::from(PRELUDE);
    for i in 0..LINES {
        let _ = writeln!(s, "proc p{i}() {{ if x > {i} {{ a; }} p{}(); }}", i + 1);
    }
    let _ = writeln!(s, "proc p{LINES}() {{ a; }}");
    s
}

/// Procedures nested as deep as the limit allows, one level per line, for `LINES` lines.
fn deep_nesting() -> String {
    let mut s = String::from(PRELUDE);
    let levels = MAX_NESTING - 1;
    let mut i = 0;
    while s.lines().count() < LINES {
        let _ = writeln!(s, "proc p{i}() {{");
        for l in 0..levels {
            let _ = writeln!(s, "{:1$}while x < {l} {{", "", l + 1);
        }
        let _ = writeln!(s, "{:1$}a;", "", levels + 1);
        for l in (0..levels).rev() {
            let _ = writeln!(s, "{:1$}}}", "", l + 1);
        }
        s.push_str("}\n");
        i += 1;
    }
    s
}

/// 100 functions whose bodies are flat chains of 10,000 `+` (ten lines each).
fn operator_chains() -> String {
    let mut s = String::from(PRELUDE);
    for i in 0..100 {
        let _ = write!(s, "fn f{i}(): int = x");
        for l in 0..10_000 {
            let _ = write!(s, " + {l}");
            if l % 1_000 == 999 {
                s.push('\n');
            }
        }
        s.push('\n');
    }
    s
}

fn parse_and_check(text: &str) -> usize {
    let (program, diags) = load("gen.rlg", text.to_string(), &mut |_| Err("none".into()));
    assert!(diags.is_empty(), "{:?}", diags.first());
    let (_, diags) = check(&program);
    assert!(
        diags.is_empty(),
        "generated program must be clean: {:?}",
        diags.first()
    );
    program.files[0].1.decls.len()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("parse_check");
    group.sample_size(10);
    for lines in [1_000, 10_000, 100_000] {
        let text = mixed(lines);
        group.bench_with_input(BenchmarkId::from_parameter(lines), &text, |b, t| {
            b.iter(|| parse_and_check(t))
        });
    }
    group.finish();
    let mut group = c.benchmark_group("shapes_100k_lines");
    group.sample_size(10);
    type Shape = (&'static str, fn() -> String);
    let shapes: [Shape; 6] = [
        ("flat_procedure", flat_procedure),
        ("small_functions", small_functions),
        ("function_chain", function_chain),
        ("procedure_chain", procedure_chain),
        ("deep_nesting", deep_nesting),
        ("operator_chains_1m_operators", operator_chains),
    ];
    for (name, make) in shapes {
        let text = make();
        group.bench_with_input(BenchmarkId::from_parameter(name), &text, |b, t| {
            b.iter(|| parse_and_check(t))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
