//! Trace events: what an online run did, for people (one line each) and as JSON lines.

use crate::ir::{Loc, Program};
use crate::value::{Shown, Value, real};
use serde_json::{Value as Json, json};

/// The version of the JSON-lines trace schema (`docs/trace.md`).
pub const TRACE_VERSION: u32 = 1;

/// Something that happened in a run.
#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    /// The run started.
    Start {
        /// The procedure run.
        proc: String,
        /// The seed.
        seed: u64,
    },
    /// A primitive action completed.
    Action {
        /// When it ended.
        time: f64,
        /// When it started.
        start: f64,
        /// `name(args)`.
        action: String,
        /// The outcome, for stochastic actions.
        outcome: Option<String>,
    },
    /// A sensing action returned a value.
    Sensed {
        /// When.
        time: f64,
        /// `fluent(args)`.
        fluent: String,
        /// The value.
        value: String,
    },
    /// An exogenous action happened.
    Exog {
        /// When.
        time: f64,
        /// `name(args)`.
        action: String,
    },
    /// `report`.
    Report {
        /// When.
        time: f64,
        /// The values, space separated.
        text: String,
    },
    /// Time advanced while the program waited.
    Wait {
        /// From.
        time: f64,
        /// To.
        until: f64,
    },
    /// `prob` chose a branch.
    Chance {
        /// When.
        time: f64,
        /// The probability of the first branch.
        p: f64,
        /// Whether the first branch was taken.
        first: bool,
    },
    /// `search` found a plan.
    Plan {
        /// When.
        time: f64,
        /// The line of the `search`.
        line: usize,
        /// Steps in the plan.
        steps: usize,
        /// Nodes expanded.
        nodes: u64,
    },
    /// `solve` computed a policy.
    Solve {
        /// When.
        time: f64,
        /// The line of the `solve`.
        line: usize,
        /// Its expected value.
        value: f64,
        /// Its success probability.
        success: f64,
        /// Policy nodes.
        size: usize,
        /// Configurations expanded.
        nodes: u64,
        /// Transposition-table hits.
        hits: u64,
        /// The largest size of the transposition table.
        peak: usize,
        /// Wall-clock planning time in milliseconds: only with `--timings` (never in a
        /// deterministic trace otherwise).
        time_ms: Option<f64>,
    },
    /// A plan broke and is searched again.
    Replan {
        /// When.
        time: f64,
        /// The line of the `search`.
        line: usize,
        /// Why.
        reason: String,
    },
    /// An executing `solve` policy reached its horizon where the body could not end: the
    /// rest of the body is dropped.
    Cut {
        /// When.
        time: f64,
        /// The line of the `solve`.
        line: usize,
    },
    /// An action in flight was halted by a higher-priority branch.
    Halted {
        /// When.
        time: f64,
        /// `name(args)`.
        action: String,
    },
    /// The run ended.
    End {
        /// When.
        time: f64,
        /// Transitions taken.
        steps: u64,
        /// Actions done.
        actions: u64,
    },
}

/// The last line of every complete trace: how the run ended (`docs/trace.md`). A trace
/// without it is the record of a run that was cut short (the process was killed).
#[derive(Clone, Debug, PartialEq)]
pub struct Exit {
    /// `final`, `time limit`, `failed`, `interrupted` or `internal error`.
    pub ended: String,
    /// The simulated time at the end, when known (not after an internal error).
    pub time: Option<f64>,
    /// What went wrong, for `failed` and `internal error`.
    pub error: Option<String>,
}

impl Exit {
    /// The line as one JSON object (with the schema version); `t` and `error` only when known.
    #[must_use]
    pub fn to_json(&self) -> Json {
        let mut j = json!({"kind": "exit", "ended": self.ended, "v": TRACE_VERSION});
        if let Some(t) = self.time {
            j["t"] = json!(t);
        }
        if let Some(e) = &self.error {
            j["error"] = json!(e);
        }
        j
    }
}

/// `name(a, b)` with values shown as in source.
#[must_use]
pub fn call_text(name: &str, args: &[Value], prog: &Program) -> String {
    if args.is_empty() {
        return name.to_string();
    }
    let shown: Vec<String> = args
        .iter()
        .map(|v| {
            Shown {
                value: v,
                symbols: &prog.symbols,
            }
            .to_string()
        })
        .collect();
    format!("{name}({})", shown.join(", "))
}

/// The 1-based line of a place, given the file texts.
#[must_use]
pub fn line_of(loc: Loc, sources: &readylog_lang::SourceMap) -> usize {
    if loc.file >= sources.files().len() {
        return 0;
    }
    sources.get(loc.file).line_col(loc.span.start).0
}

impl Event {
    /// The event as one JSON object (with the schema version).
    #[must_use]
    pub fn to_json(&self) -> Json {
        let mut j = match self {
            Event::Start { proc, seed } => json!({"kind": "start", "proc": proc, "seed": seed}),
            Event::Action {
                time,
                start,
                action,
                outcome,
            } => {
                json!({"kind": "action", "t": time, "start": start, "action": action, "outcome": outcome})
            }
            Event::Sensed {
                time,
                fluent,
                value,
            } => json!({"kind": "sensed", "t": time, "fluent": fluent, "value": value}),
            Event::Exog { time, action } => json!({"kind": "exog", "t": time, "action": action}),
            Event::Report { time, text } => json!({"kind": "report", "t": time, "text": text}),
            Event::Wait { time, until } => json!({"kind": "wait", "t": time, "until": until}),
            Event::Chance { time, p, first } => {
                json!({"kind": "chance", "t": time, "p": p, "first": first})
            }
            Event::Plan {
                time,
                line,
                steps,
                nodes,
            } => {
                json!({"kind": "plan", "t": time, "line": line, "steps": steps, "nodes": nodes})
            }
            Event::Solve {
                time,
                line,
                value,
                success,
                size,
                nodes,
                hits,
                peak,
                time_ms,
            } => {
                let mut o = json!({
                    "kind": "solve", "t": time, "line": line, "value": value, "success": success,
                    "size": size, "nodes": nodes, "hits": hits, "peak": peak
                });
                if let Some(ms) = time_ms {
                    o["time_ms"] = json!(ms);
                }
                o
            }
            Event::Replan { time, line, reason } => {
                json!({"kind": "replan", "t": time, "line": line, "reason": reason})
            }
            Event::Cut { time, line } => json!({"kind": "cut", "t": time, "line": line}),
            Event::Halted { time, action } => {
                json!({"kind": "halted", "t": time, "action": action})
            }
            Event::End {
                time,
                steps,
                actions,
            } => json!({"kind": "end", "t": time, "steps": steps, "actions": actions}),
        };
        j["v"] = json!(TRACE_VERSION);
        j
    }

    /// The event as one line for people.
    #[must_use]
    pub fn text(&self) -> String {
        let t = |x: &f64| format!("{:>8}", real(*x));
        match self {
            Event::Start { proc, seed } => format!("{:>8}  start {proc} (seed {seed})", "0.0"),
            Event::Action {
                time,
                start,
                action,
                outcome,
            } => {
                let o = outcome
                    .as_ref()
                    .map_or(String::new(), |o| format!(" -> {o}"));
                let d = if time > start {
                    format!(" (from {})", real(*start))
                } else {
                    String::new()
                };
                format!("{}  {action}{o}{d}", t(time))
            }
            Event::Sensed {
                time,
                fluent,
                value,
            } => format!("{}  sensed {fluent} = {value}", t(time)),
            Event::Exog { time, action } => format!("{}  exogenous {action}", t(time)),
            Event::Report { time, text } => format!("{}  report: {text}", t(time)),
            Event::Wait { time, until } => format!("{}  wait until {}", t(time), real(*until)),
            Event::Chance { time, p, first } => {
                format!(
                    "{}  prob {p}: {} branch",
                    t(time),
                    if *first { "first" } else { "second" }
                )
            }
            Event::Plan {
                time,
                line,
                steps,
                nodes,
            } => {
                format!(
                    "{}  search (line {line}): plan of {steps} steps, {nodes} nodes",
                    t(time)
                )
            }
            Event::Solve {
                time,
                line,
                value,
                success,
                size,
                nodes,
                time_ms,
                ..
            } => format!(
                "{}  solve (line {line}): value {value:.4}, success {success:.4}, policy of {size} nodes, {nodes} expanded{}",
                t(time),
                time_ms.map_or(String::new(), |ms| format!(", {ms:.3} ms"))
            ),
            Event::Replan { time, line, reason } => {
                format!("{}  replan (line {line}): {reason}", t(time))
            }
            Event::Cut { time, line } => format!(
                "{}  solve (line {line}): policy done at the horizon; the rest of the body is dropped",
                t(time)
            ),
            Event::Halted { time, action } => format!("{}  halted {action}", t(time)),
            Event::End {
                time,
                steps,
                actions,
            } => format!("{}  end: {actions} actions, {steps} steps", t(time)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exit_line_has_a_time_and_an_error_only_when_known() {
        let done = Exit {
            ended: "final".into(),
            time: Some(2.5),
            error: None,
        };
        assert_eq!(
            done.to_json().to_string(),
            r#"{"ended":"final","kind":"exit","t":2.5,"v":1}"#
        );
        let crash = Exit {
            ended: "internal error".into(),
            time: None,
            error: Some("boom".into()),
        };
        assert_eq!(
            crash.to_json().to_string(),
            r#"{"ended":"internal error","error":"boom","kind":"exit","v":1}"#
        );
    }
}
