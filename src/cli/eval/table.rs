//! What `eval` prints and writes: the table or JSON of one scenario's metrics, or of two
//! scenarios side by side with their paired difference; the CSV of every run.

use super::Rows;
use super::stats::{paired, summarise};
use readylog_world::scenario::Scenario;
use serde_json::{Value, json};
use std::io::Write;
use std::ops::RangeInclusive;

/// A metric's mean, standard deviation and interval half-width.
type Stat = (f64, f64, f64);

/// Prints the results of `eval` over `seeds`: one scenario's table (or JSON), or two
/// scenarios' side by side with the difference.
pub fn print(scenarios: &[Scenario], seeds: &RangeInclusive<u64>, all: &[Rows], json: bool) {
    let runs = seeds.end() - seeds.start() + 1;
    let text = match (scenarios, all) {
        ([sc], [rows]) if json => one_json(sc, seeds, &summarise(rows)).to_string() + "\n",
        ([sc], [rows]) => one_table(sc, seeds, &summarise(rows)),
        ([a, b], [ra, rb]) => {
            let stats = (summarise(ra), summarise(rb), paired(ra, rb));
            if json {
                compare_json(a, b, seeds, &stats).to_string() + "\n"
            } else {
                compare_table(a, b, seeds, &stats)
            }
        }
        _ => format!("{runs} runs\n"),
    };
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
}

fn stat_json(s: &Stat) -> Value {
    json!({"mean": s.0, "std": s.1, "ci95": s.2})
}

fn one_json(sc: &Scenario, seeds: &RangeInclusive<u64>, stats: &[(String, Stat)]) -> Value {
    let metrics: serde_json::Map<String, Value> = stats
        .iter()
        .map(|(k, s)| (k.clone(), stat_json(s)))
        .collect();
    json!({
        "scenario": sc.name,
        "runs": seeds.end() - seeds.start() + 1,
        "seeds": [seeds.start(), seeds.end()],
        "metrics": metrics,
    })
}

fn heading(seeds: &RangeInclusive<u64>) -> String {
    let runs = seeds.end() - seeds.start() + 1;
    format!("{runs} runs (seeds {}..{})", seeds.start(), seeds.end())
}

fn one_table(sc: &Scenario, seeds: &RangeInclusive<u64>, stats: &[(String, Stat)]) -> String {
    let mut o = format!("{} scenario `{}`, {}\n", sc.kind(), sc.name, heading(seeds));
    o += &format!(
        "{:<16} {:>12} {:>12} {:>12}\n",
        "metric", "mean", "std", "ci95 (+-)"
    );
    for (k, (m, s, c)) in stats {
        o += &format!("{k:<16} {m:>12.4} {s:>12.4} {c:>12.4}\n");
    }
    o
}

/// The statistics of the first scenario, the second, and their paired difference.
type Compared = (
    Vec<(String, Stat)>,
    Vec<(String, Stat)>,
    Vec<(String, Stat)>,
);

fn compare_json(a: &Scenario, b: &Scenario, seeds: &RangeInclusive<u64>, c: &Compared) -> Value {
    let metrics: serde_json::Map<String, Value> = c
        .2
        .iter()
        .map(|(k, d)| {
            let of =
                |s: &[(String, Stat)]| s.iter().find(|(j, _)| j == k).map(|(_, s)| stat_json(s));
            (
                k.clone(),
                json!({"a": of(&c.0), "b": of(&c.1), "diff": stat_json(d)}),
            )
        })
        .collect();
    json!({
        "scenarios": [a.name, b.name],
        "runs": seeds.end() - seeds.start() + 1,
        "seeds": [seeds.start(), seeds.end()],
        "metrics": metrics,
    })
}

fn compare_table(a: &Scenario, b: &Scenario, seeds: &RangeInclusive<u64>, c: &Compared) -> String {
    let mut o = format!(
        "`{}` (a) against `{}` (b), {}, the same seeds for both\n",
        a.name,
        b.name,
        heading(seeds)
    );
    o += &format!(
        "{:<16} {:>12} {:>12} {:>12} {:>12}\n",
        "metric", "a mean", "b mean", "b - a", "ci95 (+-)"
    );
    for (k, (d, _, ci)) in &c.2 {
        let mean = |s: &[(String, Stat)]| {
            s.iter()
                .find(|(j, _)| j == k)
                .map_or(f64::NAN, |(_, s)| s.0)
        };
        o += &format!(
            "{k:<16} {:>12.4} {:>12.4} {d:>12.4} {ci:>12.4}\n",
            mean(&c.0),
            mean(&c.1)
        );
    }
    o
}

/// Every run's metrics as CSV: `seed`, then (comparing) `scenario`, then the metrics.
pub fn write_csv(
    mut file: std::fs::File,
    scenarios: &[Scenario],
    first: u64,
    all: &[Rows],
) -> std::io::Result<()> {
    let names: Vec<&str> = all
        .first()
        .and_then(|rows| rows.first())
        .map_or(Vec::new(), |r| r.iter().map(|(k, _)| k.as_str()).collect());
    let comparing = scenarios.len() > 1;
    let mut text = String::from(if comparing { "seed,scenario" } else { "seed" });
    for k in &names {
        text.push(',');
        text.push_str(k);
    }
    text.push('\n');
    for (sc, rows) in scenarios.iter().zip(all) {
        for (seed, r) in (first..).zip(rows) {
            text.push_str(&seed.to_string());
            if comparing {
                text.push(',');
                text.push_str(&sc.name);
            }
            for (_, v) in r {
                text.push_str(&format!(",{v}"));
            }
            text.push('\n');
        }
    }
    file.write_all(text.as_bytes())
}
