//! The ranges of the scenario keys (`world/src/ranges/`) are the table of
//! `docs/scenarios.md`, their documented defaults are the code's, and every key a check
//! looks up is in the table. Rewrite the docs table with
//! `READYLOG_REGENERATE=1 cargo test -p readylog-world --test scenario_ranges`.

use readylog_world::params::SimParams;
use readylog_world::ranges;
use readylog_world::scenario::{Scenario, WorldConfig};
use readylog_world::soccer::SoccerConfig;
use std::path::Path;

const BEGIN: &str = "<!-- ranges: begin (generated from world/src/ranges/) -->\n";
const END: &str = "<!-- ranges: end -->\n";

fn table() -> String {
    let mut s = String::from("| key | meaning | default | range | why |\n|---|---|---|---|---|\n");
    for r in ranges::all() {
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} |\n",
            r.key,
            r.meaning,
            r.default,
            r.range_text(),
            r.why
        ));
    }
    s
}

#[test]
fn the_table_in_the_docs_is_the_table_of_ranges() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/scenarios.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let start = text.find(BEGIN).expect("the begin marker") + BEGIN.len();
    let end = start + text[start..].find(END).expect("the end marker");
    if std::env::var_os("READYLOG_REGENERATE").is_some() {
        let new = format!("{}{}{}", &text[..start], table(), &text[end..]);
        std::fs::write(&path, new).unwrap();
        return;
    }
    assert_eq!(
        text[start..end],
        table(),
        "docs/scenarios.md is stale: READYLOG_REGENERATE=1 cargo test -p readylog-world --test scenario_ranges"
    );
}

const ROBOT: &str = "[[robots]]\nname = \"a\"\nstart = [5.0, 9.0, 0.0]\nprogram = \"p.rlg\"\n";

/// A scenario of `world` with `top` at its top level and `table` in its world's table.
fn parse(world: &str, top: &str, table: &str) -> Scenario {
    let body = if world == "office" {
        "map = \"m.map\"\n"
    } else {
        ""
    };
    let text =
        format!("world = \"{world}\"\nduration = 10.0\n{top}\n{ROBOT}\n[{world}]\n{body}{table}\n");
    Scenario::parse(Path::new("s.toml"), text.clone()).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

type Parts = (u64, u64, SimParams, String);

fn parts(s: &Scenario) -> Parts {
    let world = match &s.world {
        WorldConfig::Office(o) => format!("{o:?}"),
        WorldConfig::Soccer(c) => format!("{c:?}"),
    };
    (s.seed, s.max_steps, s.params, world)
}

#[test]
fn documented_defaults_are_the_defaults() {
    let mut tested = 0;
    for r in ranges::all() {
        if r.default.parse::<f64>().is_err() || r.key.contains('[') {
            continue;
        }
        let (world, rest) = match r.key.split_once('.') {
            Some((w @ ("office" | "soccer"), rest)) => (w, rest),
            _ => ("office", r.key),
        };
        let line = format!("{rest} = {}", r.default);
        let (top, table) = if r.key.starts_with(world) {
            (String::new(), line)
        } else {
            (line, String::new())
        };
        let with = parts(&parse(world, &top, &table));
        assert_eq!(with, parts(&parse(world, "", "")), "{}", r.key);
        tested += 1;
    }
    assert!(tested > 80, "{tested} defaults tested");
}

#[test]
fn every_key_a_check_looks_up_is_in_the_table() {
    // In tests a key missing from the table fails a debug assertion.
    let office = parse(
        "office",
        "",
        "doors = [{ name = \"d\", rect = [0, 0, 1, 1], close_rate = 0.5, reopen_rate = 0.5 }]\n\
         requests.scheduled = [{ at = 1.0, from = \"a\", to = \"b\" }]\n",
    );
    assert!(matches!(office.world, WorldConfig::Office(_)));
    assert!(SoccerConfig::default().validate().is_ok());
    assert!(SimParams::default().validate().is_ok());
}
