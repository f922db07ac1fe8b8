//! `readylog run SCENARIO.toml`: robots running their programs in a simulated world.

use super::output::{interrupt, trace};
use super::recorder::Recorder;
use super::run::{RunArgs, report_failure};
use readylog_runtime::event::Exit;
use readylog_world::bind::{self, LoadError, RunLimits};
use readylog_world::model::Scene;
use readylog_world::scenario::{PrepareError, Scenario, ScenarioErrors};
use std::io::Write;
use std::process::ExitCode;

/// Runs `readylog run SCENARIO.toml`.
pub fn run(args: &RunArgs) -> ExitCode {
    let sc = match Scenario::load(&args.file) {
        Ok(s) => s,
        Err(e) => return scenario_failed(&e),
    };
    if let Some(u) = args.until {
        if let Err(m) = sc.check_until(u) {
            return super::bad_input(m);
        }
    }
    if args.max_steps == Some(0) {
        return super::bad_input("--max-steps must be at least 1");
    }
    let seed = args.seed.unwrap_or(sc.seed);
    let (world, mut programs) = match sc.prepare(seed) {
        Ok(x) => x,
        Err(e) => return prepare_failed(e),
    };
    for p in &mut programs {
        args.limits.apply(&mut p.prog);
    }
    let scene = world.scene();
    let sources: Vec<_> = programs
        .iter()
        .map(|p| (p.name.clone(), p.sources.clone()))
        .collect();
    let mut rec = match Recorder::create(args) {
        Ok(r) => r,
        Err(code) => return code,
    };
    let cancel = interrupt::install();
    let duration = args.until.unwrap_or(sc.duration);
    trace_header(&rec, &sc, seed, duration, &scene);
    let limits = RunLimits {
        clock: args
            .timings
            .then_some(super::solve::wall_ms as readylog_runtime::dt::Clock),
        cancel: Some(cancel),
        ..sc.limits(Some(seed), Some(duration), args.max_steps)
    };
    let result = bind::run(world, programs, sc.params, limits, &mut rec);
    rec.end_of_run();
    let out = match result {
        Ok(o) => o,
        Err(e) => {
            rec.abandon(&trace::failed(None, e.message.clone()));
            return report_failure(&e, &readylog_lang::SourceMap::new(), &[]);
        }
    };
    let metrics: serde_json::Map<String, serde_json::Value> = out
        .metrics
        .iter()
        .map(|(k, v)| (k.clone(), (*v).into()))
        .collect();
    rec.trace_line(
        &serde_json::json!({"kind": "metrics", "v": 1, "t": out.time, "metrics": metrics}),
    );
    let cuts: Vec<u64> = out.ends.iter().map(|(r, _)| rec.cuts(r)).collect();
    if let Err(code) = rec.finish(&scene, &exit_of(&out)) {
        return code;
    }
    print_summary(&sc, seed, &out, &cuts);
    for (robot, end) in &out.ends {
        if let Err(e) = end {
            eprintln!("readylog: robot `{robot}`:");
            let src = sources.iter().find(|s| s.0 == *robot).map(|s| &s.1);
            return report_failure(
                e,
                src.unwrap_or(&readylog_lang::SourceMap::new()),
                &e.backtrace,
            );
        }
    }
    if out.interrupted {
        return super::failed("run interrupted");
    }
    ExitCode::from(super::EXIT_OK)
}

/// The trace's first two lines: what runs (`scenario`) and what does not move (`scene`).
fn trace_header(rec: &Recorder, sc: &Scenario, seed: u64, duration: f64, scene: &Scene) {
    rec.trace_line(&serde_json::json!({
        "kind": "scenario", "v": 1, "scenario": sc.name, "world": sc.kind(),
        "seed": seed, "duration": duration,
        "robots": sc.robots.iter().map(|r| r.name.clone()).collect::<Vec<_>>(),
    }));
    let mut j = serde_json::to_value(scene).unwrap_or_default();
    if let Some(o) = j.as_object_mut() {
        o.insert("kind".into(), "scene".into());
        o.insert("v".into(), 1.into());
    }
    rec.trace_line(&j);
}

/// How the run ended, for the trace's `exit` line: `interrupted`, `failed` (the first robot
/// whose program failed), or `final`.
fn exit_of(out: &bind::Outcome) -> Exit {
    if out.interrupted {
        return interrupt::exit(Some(out.time));
    }
    let failure = out.ends.iter().find_map(|(robot, end)| {
        end.as_ref()
            .err()
            .map(|e| format!("robot `{robot}`: {}", e.message))
    });
    match failure {
        Some(error) => trace::failed(Some(out.time), error),
        None => trace::ended("final", out.time),
    }
}

/// Prints the summary: the metrics, and how each robot's program ended (with `cuts[i]`, the
/// `solve` policies of robot `i` cut at their horizon).
fn print_summary(sc: &Scenario, seed: u64, out: &bind::Outcome, cuts: &[u64]) {
    let mut o = std::io::stdout().lock();
    let _ = writeln!(
        o,
        "summary: {} scenario `{}`, seed {seed}, {} s simulated{}: {}",
        sc.kind(),
        sc.name,
        readylog_runtime::value::real(out.time),
        if out.interrupted {
            " (interrupted)"
        } else {
            ""
        },
        out.status
    );
    for (k, v) in &out.metrics {
        let _ = writeln!(o, "  {k:<16} {}", readylog_runtime::value::real(*v));
    }
    for (i, (robot, end)) in out.ends.iter().enumerate() {
        let how = match end {
            Ok(Some(s)) => format!("{} after {} actions", s.ended, s.actions),
            Ok(None) if out.interrupted => "running when the run was interrupted".to_string(),
            Ok(None) => "running when the scenario ended".to_string(),
            Err(e) => format!("failed: {}", e.message),
        };
        let cut = match cuts.get(i).copied().unwrap_or(0) {
            0 => String::new(),
            1 => "; 1 solve policy cut at its horizon".to_string(),
            n => format!("; {n} solve policies cut at their horizon"),
        };
        let _ = writeln!(o, "  robot {robot}: {how}{cut}");
    }
}

/// Prints every problem of a scenario, each as an error; exit code 2.
pub fn scenario_failed(e: &ScenarioErrors) -> ExitCode {
    for one in &e.0 {
        eprintln!("readylog: error: {one}");
    }
    ExitCode::from(super::EXIT_BAD_INPUT)
}

/// Prints why a scenario could not start; exit code 2.
pub fn prepare_failed(e: PrepareError) -> ExitCode {
    match e {
        PrepareError::Scenario(e) => scenario_failed(&e),
        PrepareError::Program(robot, LoadError::Message(m)) => {
            super::bad_input(format!("robot `{robot}`: {m}"))
        }
        PrepareError::Program(robot, LoadError::Diagnostics(sources, diags)) => {
            let color = super::check::use_color();
            for d in &diags {
                eprint!("{}", d.render(&sources, color));
            }
            eprintln!(
                "readylog: error: robot `{robot}`'s program does not fit the world ({} error{})",
                diags.len(),
                if diags.len() == 1 { "" } else { "s" }
            );
            ExitCode::from(super::EXIT_BAD_INPUT)
        }
    }
}
