//! How long the REPL takes to answer a query against a loaded program of 1,000
//! declarations (the target is under 10 ms), measured through its standard input and output
//! as a script would use it: one `readylog repl` process, one query line in, one answer
//! line out. The program's loading is outside the measurement.
//!
//! `cargo bench --bench repl -- --warm-up-time 1 --measurement-time 3`
#![expect(
    missing_docs,
    reason = "criterion_group! generates an undocumented public function"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

/// A program of 1,000 declarations: 250 each of fluents, functions, actions and procedures.
fn program() -> String {
    let mut text = String::from("domain Room = { r0, r1, r2, r3 }\n");
    for i in 0..250 {
        text.push_str(&format!("fluent f{i}: int = {i}\n"));
        text.push_str(&format!("fn g{i}(x: int): int = x + f{i}\n"));
        text.push_str(&format!(
            "action a{i}(r: Room) {{ requires f{i} >= 0; effect {{ f{i} := f{i} + 1; }} }}\n"
        ));
        text.push_str(&format!(
            "proc p{i}() {{ a{i}(r0); if f{i} > 3 {{ a{i}(r1); }} }}\n"
        ));
    }
    text
}

fn bench(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("readylog-bench-repl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("big.rlg");
    std::fs::write(&file, program()).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .arg("repl")
        .arg(&file)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let mut output = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    let mut ask = |query: &str, expect: &str| {
        writeln!(input, "{query}").unwrap();
        input.flush().unwrap();
        line.clear();
        output.read_line(&mut line).unwrap();
        assert_eq!(line.trim_end(), expect, "the answer to `{query}`");
    };
    ask("g249(1) + f17", "267 : int");
    c.bench_function("repl query, 1000 declarations", |b| {
        b.iter(|| ask("g249(1) + f17 * 2", "284 : int"))
    });
    c.bench_function("repl quantified query, 1000 declarations", |b| {
        b.iter(|| ask("count r in Room: f3 + g10(0) > 12", "4 : int"))
    });
    drop(input);
    let _ = child.wait();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench);
criterion_main!(benches);
