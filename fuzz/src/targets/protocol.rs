//! Env-protocol mutants: the conformance program (`tests/fixtures/protocol.rlg`) run over a
//! scripted [`Link`] whose answers are mutated lines; a violation is a run error that quotes
//! the line and names the rule, never a panic.

use super::Depth;
use super::run::well_formed;
use crate::mutate::{big, edit};
use rand::Rng;
use rand::seq::IndexedRandom;
use rand_chacha::ChaCha8Rng;
use readylog_lang::check::{self as checker, Env, Program as Loaded, load};
use readylog_runtime::external::{Awaiting, External, Hello, Link, LinkError, Wire};
use readylog_runtime::ir::Program;
use readylog_runtime::{RunError, RunOptions, Runner, act, compile, compile_bound};
use serde_json::{Value as Json, json};
use std::collections::VecDeque;
use std::sync::OnceLock;

/// The conformance program of `tests/cli_env`.
const PROGRAM: &str = include_str!("../../../tests/fixtures/protocol.rlg");

/// The first line of every protocol input names the procedure to run.
const PROC: &str = "#proc ";

/// The environment's answer to the handshake (that of `tests/cli_env/harness.rs`).
fn hello() -> Json {
    let s = |name: &str, ty: &str| json!({"name": name, "params": [], "type": ty});
    json!({
        "type": "hello", "version": 1,
        "actions": [
            {"name": "goto", "params": ["Room"]}, {"name": "look", "params": ["Dir"]},
            {"name": "wait", "params": ["real"]},
        ],
        "sensed": [
            s("here", "Room"), s("n", "int"), s("level", "real"), s("note", "text"),
            s("spot", "vec2"), s("point", "vec3"), s("place", "pose"), s("storey", "Floor"),
            s("ints", "list<int>"), s("maybe", "Room?"),
            {"name": "light", "params": ["Dir"], "type": "bool"},
        ],
        "functions": [],
        "domains": [{"name": "Room", "members": ["hall", "lab", "kitchen"]}],
    })
}

/// Answers that make a valid run of each procedure.
fn scripts() -> Vec<(&'static str, Vec<Json>)> {
    let sensed =
        |f: &str, v: Json| json!({"type": "sensed", "t": 0.5, "fluent": f, "args": [], "value": v});
    vec![
        (
            "main",
            vec![
                sensed("here", json!("lab")),
                sensed("ints", json!([1, 2, 3])),
                sensed("place", json!([1.0, 2.0, 0.5])),
                json!({"type": "done", "t": 2.0, "outcome": "arrived"}),
            ],
        ),
        (
            "sense",
            vec![json!({"type": "done", "t": 1.0, "sensed": true})],
        ),
        (
            "local",
            vec![
                json!({"type": "time", "t": 2.0}),
                json!({"type": "time", "t": 3.0}),
            ],
        ),
        (
            "guarded",
            vec![
                json!({"type": "exog", "t": 1.0, "action": "alarm", "args": [2]}),
                json!({"type": "done", "t": 2.0, "outcome": "blocked"}),
            ],
        ),
    ]
}

/// A mutated script: `#proc NAME`, then one answer a line.
#[must_use]
pub fn generate(rng: &mut ChaCha8Rng) -> Vec<u8> {
    let all = scripts();
    let (proc, answers) = all.choose(rng).cloned().unwrap_or(("main", Vec::new()));
    let mut lines: Vec<Vec<u8>> = std::iter::once(hello())
        .chain(answers)
        .map(|j| j.to_string().into_bytes())
        .collect();
    for _ in 0..rng.random_range(1..=4) {
        mutate(&mut lines, rng);
    }
    let mut out = format!("{PROC}{proc}").into_bytes();
    for l in lines {
        out.push(b'\n');
        out.extend(l.into_iter().filter(|&b| b != b'\n'));
    }
    out
}

fn mutate(lines: &mut Vec<Vec<u8>>, rng: &mut ChaCha8Rng) {
    if lines.is_empty() {
        return;
    }
    let i = rng.random_range(0..lines.len());
    match rng.random_range(0..7) {
        0 => drop(lines.remove(i)),
        1 => lines.insert(i, lines[i].clone()),
        2 => {
            let j = rng.random_range(0..lines.len());
            lines.swap(i, j);
        }
        3 => edit::insert_bytes(&mut lines[i], rng),
        4 => edit::delete_range(&mut lines[i], rng),
        _ => {
            if let Ok(mut j) = serde_json::from_slice::<Json>(&lines[i]) {
                mutate_json(&mut j, rng);
                lines[i] = j.to_string().into_bytes();
            }
        }
    }
}

/// Replaces one value somewhere in `j` by an edge value.
fn mutate_json(j: &mut Json, rng: &mut ChaCha8Rng) {
    let deeper = match j {
        Json::Object(m) if !m.is_empty() && rng.random_bool(0.7) => {
            let k = rng.random_range(0..m.len());
            m.values_mut().nth(k)
        }
        Json::Array(a) if !a.is_empty() && rng.random_bool(0.7) => {
            let k = rng.random_range(0..a.len());
            a.get_mut(k)
        }
        _ => None,
    };
    match deeper {
        Some(d) => mutate_json(d, rng),
        None => *j = edge_value(rng),
    }
}

fn edge_value(rng: &mut ChaCha8Rng) -> Json {
    match rng.random_range(0..14) {
        0 => json!(1e308),
        1 => json!(-1.0),
        2 => json!(u64::MAX),
        3 => json!(i64::MIN),
        4 => json!(-0.0),
        5 => json!(9_007_199_254_740_993u64),
        6 => json!(""),
        7 => json!("x".repeat(100_000)),
        8 => Json::Null,
        9 => json!(true),
        10 => json!([]),
        11 => json!({}),
        12 => serde_json::from_str(&big::wrap("[", "1", "]", 100)).unwrap_or(Json::Null),
        _ => json!(
            ["hello", "done", "exog", "time", "sensed", "start", "bye"][rng.random_range(0..7)]
        ),
    }
}

/// The conformance program loaded and checked, once.
fn program() -> &'static (Env, Loaded) {
    static P: OnceLock<(Env, Loaded)> = OnceLock::new();
    P.get_or_init(|| {
        let (loaded, _) = load("protocol.rlg", PROGRAM.to_string(), &mut |_| {
            Err("none".into())
        });
        (checker::check(&loaded).0, loaded)
    })
}

/// The protocol oracle.
///
/// # Errors
/// A violation reported without the line it was in or the rule it broke.
pub fn check(input: &str) -> Result<Depth, String> {
    let mut lines = input.split('\n');
    let proc = lines
        .next()
        .and_then(|l| l.strip_prefix(PROC))
        .unwrap_or("main");
    let link = Script(lines.map(str::to_string).collect());
    match exchange(Box::new(link), proc) {
        Ok(()) => Ok(Depth::Deep),
        Err(e) => quoted(&e).map(|()| Depth::Deep),
    }
}

/// A protocol error quotes its line and names its rule.
fn quoted(e: &RunError) -> Result<(), String> {
    well_formed(e)?;
    let broke = e.message.contains("broke the protocol");
    let hint = e.hint.as_deref().unwrap_or("");
    if broke && !(e.message.contains("from the environment: ") && hint.contains("rule")) {
        return Err(format!(
            "a violation without its line or rule: {} ({hint})",
            e.message
        ));
    }
    Ok(())
}

/// The handshake and a run of `proc` over `link`, as `readylog run --env` does them.
fn exchange(link: Box<dyn Link>, proc: &str) -> Result<(), RunError> {
    let (env, loaded) = program();
    let mut wire = Wire::new(link);
    let hello = Hello::exchange(&mut wire)?;
    let binding = hello.binding(env)?;
    let prog: Program = if binding.domains.is_empty() {
        compile(loaded, env)
    } else {
        compile_bound(loaded, env, &binding)
    };
    let mut world = External::new(wire, hello, &prog, env)?;
    let state = act::initial_state(&prog)?;
    let Some(p) = prog.proc_named(proc) else {
        return Ok(());
    };
    let opts = RunOptions {
        until: 1000.0,
        max_steps: 300,
        seed: 7,
    };
    let mut runner = Runner::new(&prog, &loaded.sources, p, state, opts);
    runner.run(&mut world, &mut |e| drop(e.to_json()))?;
    Ok(())
}

/// Answers from a list; what the engine sends is dropped.
struct Script(VecDeque<String>);

impl Link for Script {
    fn send(&mut self, _: &str) -> Result<(), LinkError> {
        Ok(())
    }

    fn recv(&mut self, _: Awaiting) -> Result<String, LinkError> {
        self.0
            .pop_front()
            .ok_or(LinkError::Closed("the script ended".into()))
    }
}
