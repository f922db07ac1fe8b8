//! `readylog run`: execute a program online against the symbolic environment.

use super::output::interrupt;
use super::output::trace::{self, Trace};
use clap::Args;
use readylog_lang::ast::{ExprKind, UnOp};
use readylog_lang::check::{Env, Ty, check, load, read_from_disk};
use readylog_lang::{SourceMap, parse_expr};
use readylog_runtime::event::Event;
use readylog_runtime::external::{External, Hello, Wire};
use readylog_runtime::ir::{Named, ProcId, Program};
use readylog_runtime::symbolic::{Scheduled, Symbolic};
use readylog_runtime::{
    ActionCall, Binding, Environment, RunError, RunOptions, Runner, Value, act, compile_bound,
};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use super::env_process::{Limits, Process, Silence, parse_silence};

/// The seed used when `--seed` is not given.
pub const DEFAULT_SEED: u64 = 1;

/// Arguments of `readylog run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// The `.rlg` program to run.
    pub file: PathBuf,
    /// The procedure to run (without parameters; default `main`). Programs only.
    #[arg(long)]
    pub proc: Option<String>,
    /// Seed of the run's random choices (outcomes, `prob`); printed at the start. Default 1,
    /// or the scenario's `seed`.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Stop at this simulated time, in seconds. Default 3600, or the scenario's `duration`.
    #[arg(long, value_name = "T")]
    pub until: Option<f64>,
    /// Stop with an error after this many transitions. Default 1,000,000, or the
    /// scenario's `max_steps`.
    #[arg(long, value_name = "N")]
    pub max_steps: Option<u64>,
    /// The limits that protect the machine (of every robot's program, for a scenario).
    #[command(flatten)]
    pub limits: super::limits::LimitArgs,
    /// An exogenous event: "TIME action(args)", for example "5.0 request(3, lab, hall)". Repeatable.
    /// Programs only (a scenario's world raises its events).
    #[arg(long, value_name = "EVENT", allow_hyphen_values = true)]
    pub exog: Vec<String>,
    /// A file of exogenous events, one "TIME action(args)" per line (`#` starts a comment).
    #[arg(long, value_name = "FILE")]
    pub exog_file: Option<PathBuf>,
    /// Write the trace as JSON lines (schema in docs/trace.md) to this file.
    #[arg(long, value_name = "FILE")]
    pub trace: Option<PathBuf>,
    /// Run against an external environment: a command that speaks the JSON-lines protocol
    /// of docs/protocol.md on its stdin/stdout (a robot, a simulator), instead of the
    /// symbolic environment. The environment raises the exogenous events, so `--exog` and
    /// `--exog-file` do not go with it.
    #[arg(long, value_name = "CMD", conflicts_with_all = ["exog", "exog_file"])]
    pub env: Option<String>,
    /// With `--env`: how long the environment may stay silent, in seconds (`inf`: forever);
    /// by default 10 s for the answer to the handshake and 30 s while an `advance` is
    /// pending (a `time` message is a keep-alive). Silence past it ends the run (exit 1).
    #[arg(long, value_name = "SECONDS", requires = "env", value_parser = parse_silence)]
    pub env_timeout: Option<Silence>,
    /// Print only the summary.
    #[arg(long)]
    pub quiet: bool,
    /// Add each `solve`'s wall-clock planning time (`time_ms`) to its trace line; off by
    /// default, so that traces are deterministic.
    #[arg(long)]
    pub timings: bool,
    /// Scenarios: write a self-contained HTML replay of the run to this file.
    #[arg(long, value_name = "FILE")]
    pub replay: Option<PathBuf>,
    /// Scenarios: write an SVG snapshot of the world to this file (at the end, or `--at T`).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Scenarios: the simulated time of the `--svg` snapshot, in seconds.
    #[arg(long, value_name = "T", requires = "svg")]
    pub at: Option<f64>,
}

/// Loads and checks a program; prints diagnostics and returns `None` on any error.
pub fn load_checked(path: &Path) -> Option<(SourceMap, Env, Program)> {
    let (sources, diags) = super::check::check_path(path);
    if !diags.is_empty() {
        let color = super::check::use_color();
        for d in &diags {
            eprint!("{}", d.render(&sources, color));
        }
        return None;
    }
    compile_file(path, &Binding::default())
}

/// Loads, checks and compiles a program known to check clean, bound to `binding`.
fn compile_file(path: &Path, binding: &Binding) -> Option<(SourceMap, Env, Program)> {
    let text = read_from_disk(path).ok()?;
    let (loaded, _) = load(&path.display().to_string(), text, &mut read_from_disk);
    let (env, _) = check(&loaded);
    let prog = compile_bound(&loaded, &env, binding);
    Some((loaded.sources, env, prog))
}

/// A program with everything needed to run or plan its procedure `name`, which must take no
/// parameters; on any problem the diagnostics or message are printed and the exit code is
/// returned. `verb` names the subcommand in the message.
pub fn load_proc(
    path: &Path,
    name: &str,
    verb: &str,
) -> Result<(SourceMap, Env, Program, ProcId), ExitCode> {
    let Some((sources, env, prog)) = load_checked(path) else {
        return Err(ExitCode::from(super::EXIT_BAD_INPUT));
    };
    let Some(proc) = prog.proc_named(name) else {
        return Err(super::bad_input(no_such_proc(path, &prog, name)));
    };
    if prog.procs[proc as usize].arity > 0 {
        return Err(super::bad_input(format!(
            "procedure `{name}` takes parameters; `{verb}` needs a procedure without any"
        )));
    }
    Ok((sources, env, prog, proc))
}

/// "FILE has no procedure NAME", with the nearest name and the procedures there are.
fn no_such_proc(path: &Path, prog: &Program, name: &str) -> String {
    let names: Vec<&str> = prog.procs.iter().map(|p| p.name.as_str()).collect();
    let mut msg = format!("`{}` has no procedure `{name}`", path.display());
    if let Some(near) = readylog_lang::check::did_you_mean(name, names.iter().copied()) {
        msg.push_str(&format!(" (did you mean `{near}`?)"));
    }
    if names.is_empty() {
        msg.push_str("; it declares no procedures");
    } else {
        msg.push_str(&format!(
            "; its procedures: {}",
            super::suggest::list(&names, 20)
        ));
    }
    msg
}

/// The first flag given that only programs take, for a scenario.
fn program_only_flag(args: &RunArgs) -> Option<&'static str> {
    [
        (args.proc.is_some(), "--proc"),
        (!args.exog.is_empty(), "--exog"),
        (args.exog_file.is_some(), "--exog-file"),
        (args.env.is_some(), "--env"),
    ]
    .into_iter()
    .find_map(|(given, flag)| given.then_some(flag))
}

/// Runs `readylog run`.
pub fn run(args: &RunArgs) -> ExitCode {
    if super::kind::of(&args.file) == super::kind::Kind::Scenario {
        if let Some(flag) = program_only_flag(args) {
            return super::bad_input(format!(
                "{flag} is for programs (.rlg); a scenario's robots run the programs it names \
                 (`program = ...`) in its world, which raises the events"
            ));
        }
        return super::run_world::run(args);
    }
    if args.replay.is_some() || args.svg.is_some() {
        return super::bad_input(
            "--replay and --svg draw a world: run a scenario (`readylog run SCENARIO.toml`)",
        );
    }
    let seed = args.seed.unwrap_or(DEFAULT_SEED);
    let until = args.until.unwrap_or(3600.0);
    let name = args.proc.as_deref().unwrap_or("main");
    let (sources, env, mut prog, proc) = match load_proc(&args.file, name, "run") {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    args.limits.apply(&mut prog);
    let mut schedule = Vec::new();
    for spec in &args.exog {
        match parse_event(spec, &prog, &env) {
            Ok(e) => schedule.push(e),
            Err(msg) => return super::bad_input(format!("--exog \"{spec}\": {msg}")),
        }
    }
    if let Some(f) = &args.exog_file {
        match read_event_file(f, &prog, &env) {
            Ok(mut evs) => schedule.append(&mut evs),
            Err(msg) => return super::bad_input(msg),
        }
    }
    if until.is_nan() || until < 0.0 {
        return super::bad_input("--until must be a non-negative number of seconds");
    }
    let trace = match args.trace.as_deref().map(Trace::create).transpose() {
        Ok(t) => t,
        Err(code) => return code,
    };
    let cancel = interrupt::install();
    let external = match &args.env {
        None => None,
        Some(cmd) => match connect(args, cmd, &env, &mut prog, &sources, trace.as_ref()) {
            Ok(e) => Some(e),
            Err(code) => return code,
        },
    };
    let state = match act::initial_state(&prog) {
        Ok(s) => s,
        Err(e) => return failed_before_start(trace.as_ref(), &e, &sources),
    };
    let opts = RunOptions {
        until,
        max_steps: args.max_steps.unwrap_or(1_000_000),
        seed,
    };
    let mut world: Box<dyn Environment> = match external {
        None => Box::new(Symbolic::new(state.clone(), seed, schedule)),
        Some(e) => Box::new(e),
    };
    let mut runner = Runner::new(&prog, &sources, proc, state, opts);
    runner.cancel_when(cancel);
    if args.timings {
        runner
            .semantics_mut()
            .set_clock(Some(super::solve::wall_ms));
    }
    let quiet = args.quiet;
    let mut out = std::io::stdout().lock();
    let result = {
        let mut sink = |e: &Event| {
            if let Some(t) = &trace {
                t.line(&e.to_json().to_string());
            }
            if !quiet {
                let _ = writeln!(out, "{}", e.text());
            }
        };
        sink(&Event::Start {
            proc: name.to_string(),
            seed,
        });
        runner.run(world.as_mut(), &mut sink)
    };
    drop(out);
    let exit = match &result {
        Ok(s) => trace::ended(&s.ended, s.time),
        Err(e) => trace::failed(Some(runner.state().time), e.message.clone()),
    };
    if let Some(Err(code)) = trace.map(|t| t.close(&exit)) {
        return code;
    }
    match result {
        Ok(s) => {
            let cuts = match s.cuts {
                0 => String::new(),
                1 => ", 1 solve policy cut at its horizon".to_string(),
                n => format!(", {n} solve policies cut at their horizon"),
            };
            let _ = writeln!(
                std::io::stdout(),
                "summary: {} after {} actions, {} steps, at t = {}{cuts}",
                s.ended,
                s.actions,
                s.steps,
                readylog_runtime::value::real(s.time)
            );
            if s.ended == interrupt::INTERRUPTED {
                return super::failed("run interrupted");
            }
            ExitCode::from(super::EXIT_OK)
        }
        Err(e) => report_failure(&e, &sources, &e.backtrace),
    }
}

/// A failure before the first step: the trace (already created) is closed `failed`.
fn failed_before_start(trace: Option<&Trace>, e: &RunError, sources: &SourceMap) -> ExitCode {
    if let Some(Err(code)) = trace.map(|t| t.close(&trace::failed(Some(0.0), e.message.clone()))) {
        return code;
    }
    report_failure(e, sources, &[])
}

/// Starts the `--env` process and does the handshake (a command that cannot be started is
/// bad input); when the environment declares the members of `extern domain`s, the program
/// is compiled again with them. A failure closes the trace `failed`.
fn connect(
    args: &RunArgs,
    cmd: &str,
    env: &Env,
    prog: &mut Program,
    sources: &SourceMap,
    trace: Option<&Trace>,
) -> Result<External, ExitCode> {
    let failed = |e: RunError| failed_before_start(trace, &e, sources);
    let process = Process::spawn(cmd, Limits::new(args.env_timeout)).map_err(|msg| {
        if let Some(t) = trace {
            let _ = t.close(&trace::failed(Some(0.0), msg.clone()));
        }
        super::bad_input(msg)
    })?;
    let mut wire = Wire::new(Box::new(process));
    let hello = Hello::exchange(&mut wire).map_err(failed)?;
    let binding = hello.binding(env).map_err(failed)?;
    if !binding.domains.is_empty() {
        let (_, _, bound) = compile_file(&args.file, &binding)
            .ok_or_else(|| super::bad_input(format!("cannot read `{}`", args.file.display())))?;
        *prog = bound;
    }
    External::new(wire, hello, prog, env).map_err(failed)
}

/// Prints a run-time failure with its place and backtrace; exit code 1.
pub fn report_failure(e: &RunError, sources: &SourceMap, backtrace: &[String]) -> ExitCode {
    eprintln!("readylog: run failed: {}", e.message);
    if let Some(loc) = e.loc {
        if loc.file < sources.files().len() {
            let f = sources.get(loc.file);
            let (line, col) = f.line_col(loc.span.start);
            let text = f.text.lines().nth(line - 1).unwrap_or("");
            eprintln!(
                "  --> {}:{line}:{col}\n   |\n{line:>3}| {text}\n   | {}^",
                f.path,
                " ".repeat(col - 1)
            );
        }
    }
    if !backtrace.is_empty() {
        eprintln!("  in procedure {}", backtrace.join(", called from "));
    }
    if let Some(h) = &e.hint {
        eprintln!("  hint: {h}");
    }
    ExitCode::from(super::EXIT_FAILED)
}

fn read_event_file(path: &Path, prog: &Program, env: &Env) -> Result<Vec<Scheduled>, String> {
    let text =
        read_from_disk(path).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let ev = parse_event(line, prog, env)
            .map_err(|m| format!("{}:{}: {m}", path.display(), i + 1))?;
        out.push(ev);
    }
    Ok(out)
}

/// Parses "TIME action(args)" into a scheduled exogenous event.
pub fn parse_event(spec: &str, prog: &Program, env: &Env) -> Result<Scheduled, String> {
    let spec = spec.trim();
    let (time, call) = spec
        .split_once(char::is_whitespace)
        .ok_or("expected \"TIME action(args)\"")?;
    let time: f64 = time
        .parse()
        .map_err(|_| format!("`{time}` is not a time in seconds"))?;
    if time.is_nan() || time < 0.0 {
        return Err("the time must be non-negative".into());
    }
    let expr = parse_expr(0, call.trim())
        .map_err(|_| format!("`{}` is not an action call", call.trim()))?;
    let (name, args) = match &expr.node {
        ExprKind::Call { name, args } => (name.node.clone(), args.clone()),
        ExprKind::Name(n) => (n.clone(), Vec::new()),
        _ => return Err(format!("`{}` is not an action call", call.trim())),
    };
    let Some(Named::Action(a)) = prog.names.get(&name).copied() else {
        return Err(format!("`{name}` is not an action of this program"));
    };
    if !prog.actions[a as usize].is_exogenous {
        return Err(format!("`{name}` is not an exogenous action"));
    }
    let params = &env.actions[a as usize].params;
    if params.len() != args.len() {
        return Err(format!(
            "`{name}` takes {} arguments, not {}",
            params.len(),
            args.len()
        ));
    }
    let mut vals = Vec::new();
    for ((pname, ty), e) in params.iter().zip(&args) {
        let v = literal(&e.node, prog)
            .ok_or_else(|| format!("argument `{pname}` must be a constant"))?;
        if let Ty::Domain(d, dname) = ty {
            let dom = &prog.domains[*d];
            if dom.position(&v).is_none() && !dom.is_empty() {
                return Err(format!(
                    "argument `{pname}` is not a member of domain `{dname}`"
                ));
            }
        }
        vals.push(v);
    }
    Ok(Scheduled {
        time,
        call: ActionCall {
            action: a,
            args: Arc::from(vals),
        },
    })
}

fn literal(e: &ExprKind, prog: &Program) -> Option<Value> {
    Some(match e {
        ExprKind::Int(i) => Value::Int(*i),
        ExprKind::Real(r) => Value::Real(*r),
        ExprKind::Bool(b) => Value::Bool(*b),
        ExprKind::Text(t) => Value::Text(Arc::from(t.as_str())),
        ExprKind::None => Value::None,
        ExprKind::Unary {
            op: UnOp::Neg,
            expr,
        } => match literal(&expr.node, prog)? {
            Value::Int(i) => Value::Int(-i),
            Value::Real(r) => Value::Real(-r),
            _ => return None,
        },
        ExprKind::Name(n) => match prog.names.get(n) {
            Some(Named::Symbol(s)) => Value::Sym(*s),
            _ => return None,
        },
        _ => return None,
    })
}
