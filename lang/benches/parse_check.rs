//! Parse plus check of generated programs of 1,000, 10,000 and 100,000 lines.
//! Run with `cargo bench -p readylog-lang --bench parse_check`.
#![expect(
    missing_docs,
    reason = "criterion's macros generate undocumented functions"
)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use readylog_lang::check::{check, load};
use std::fmt::Write;

/// A program of about `lines` lines: blocks of domains, fluents, functions, stochastic
/// actions and procedures with every common statement form.
fn generate(lines: usize) -> String {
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

fn parse_and_check(text: &str) -> usize {
    let (program, diags) = load("gen.rlg", text.to_string(), &mut |_| Err("none".into()));
    assert!(diags.is_empty());
    let (_, diags) = check(&program);
    assert!(diags.is_empty(), "generated program must be clean");
    program.files[0].1.decls.len()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("parse_check");
    group.sample_size(10);
    for lines in [1_000, 10_000, 100_000] {
        let text = generate(lines);
        group.bench_with_input(BenchmarkId::from_parameter(lines), &text, |b, t| {
            b.iter(|| parse_and_check(t))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
