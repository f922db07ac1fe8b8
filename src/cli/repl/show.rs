//! Printing values, the state, and run-time failures.

use super::migrate::instances;
use readylog_lang::SourceMap;
use readylog_runtime::eval::Ctx;
use readylog_runtime::ir::{FluentId, Program};
use readylog_runtime::value::{Shown, Value, real};
use readylog_runtime::{RunError, State};

/// The most instances `:state` prints of one fluent.
const MAX_INSTANCES: usize = 40;

/// A value as the user writes it (texts in quotes).
pub fn value(v: &Value, prog: &Program) -> String {
    match v {
        Value::Text(t) => format!("{t:?}"),
        v => Shown {
            value: v,
            symbols: &prog.symbols,
        }
        .to_string(),
    }
}

/// `name(args)` with the arguments shown as values.
fn instance(name: &str, args: &[Value], prog: &Program) -> String {
    if args.is_empty() {
        return name.to_string();
    }
    let a: Vec<String> = args.iter().map(|v| value(v, prog)).collect();
    format!("{name}({})", a.join(", "))
}

/// The lines of `:state`: the time, then every fluent (or the one named) with its values.
pub fn state(prog: &Program, s: &State, only: Option<FluentId>) -> Vec<String> {
    let mut out = Vec::new();
    if only.is_none() {
        out.push(format!("time = {}", real(s.time)));
    }
    let ctx = Ctx::new(prog, s);
    for (i, fl) in prog.fluents.iter().enumerate() {
        let f = i as FluentId;
        if only.is_some_and(|o| o != f) {
            continue;
        }
        if fl.arity == 0 {
            let v = ctx
                .fluent(f, &[])
                .map_or_else(|e| format!("<{}>", e.message), |v| value(&v, prog));
            out.push(format!("{} = {v}", fl.name));
            continue;
        }
        let all = instances(prog, s, f);
        let limit = if only.is_some() {
            usize::MAX
        } else {
            MAX_INSTANCES
        };
        if all.is_empty() {
            out.push(format!("{}(..) = its default everywhere", fl.name));
        }
        for (args, v) in all.iter().take(limit) {
            let v = ctx.fluent(f, args).unwrap_or_else(|_| v.clone());
            out.push(format!(
                "{} = {}",
                instance(&fl.name, args, prog),
                value(&v, prog)
            ));
        }
        if all.len() > limit {
            out.push(format!(
                "  ... {} more (`:state {}` prints them all)",
                all.len() - limit,
                fl.name
            ));
        }
        if fl.dense.is_none() && !all.is_empty() {
            out.push(format!("{}(..) = its default elsewhere", fl.name));
        }
    }
    out
}

/// A run-time failure with its place, backtrace and hint, as `readylog run` prints it.
pub fn failure(e: &RunError, sources: &SourceMap) {
    println!("run failed: {}", e.message);
    if let Some(loc) = e.loc {
        if loc.file < sources.files().len() {
            let f = sources.get(loc.file);
            let (line, col) = f.line_col(loc.span.start);
            let text = f.text.lines().nth(line - 1).unwrap_or("");
            println!(
                "  --> {}:{line}:{col}\n   |\n{line:>3}| {text}\n   | {}^",
                f.path,
                " ".repeat(col - 1)
            );
        }
    }
    let procs: Vec<&str> = e
        .backtrace
        .iter()
        .map(String::as_str)
        .filter(|p| !p.starts_with("__"))
        .collect();
    if !procs.is_empty() {
        println!("  in procedure {}", procs.join(", called from "));
    }
    if let Some(h) = &e.hint {
        println!("  hint: {h}");
    }
}
