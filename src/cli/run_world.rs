//! `readylog run SCENARIO.toml`: robots running their programs in a simulated world.

use super::run::{RunArgs, report_failure};
use super::status::StatusLine;
use readylog_runtime::event::Event;
use readylog_world::bind::{self, LoadError, Observer, RunLimits};
use readylog_world::model::Frame;
use readylog_world::render::{LogLine, Recording, frame_at, html, svg};
use readylog_world::scenario::{PrepareError, Scenario, ScenarioErrors};
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

/// Collects what a run shows and writes: event lines, the trace, frames for a replay.
struct Recorder {
    quiet: bool,
    trace: Option<Vec<String>>,
    frames: Option<Vec<Frame>>,
    log: Vec<LogLine>,
    /// Per robot, a wait not yet written (consecutive waits are merged).
    waits: Vec<(String, f64, f64)>,
    status: StatusLine,
}

impl Recorder {
    fn emit(&mut self, robot: &str, e: &Event) {
        let json = (self.trace.is_some() || self.frames.is_some()).then(|| e.to_json());
        if let (Some(t), Some(j)) = (&mut self.trace, &json) {
            let mut j = j.clone();
            if let Some(o) = j.as_object_mut() {
                o.insert("robot".into(), robot.into());
            }
            t.push(j.to_string());
        }
        if self.quiet && self.frames.is_none() {
            return;
        }
        let text = e.text();
        if !self.quiet {
            self.status.clear();
            let _ = writeln!(std::io::stdout(), "{robot:>10} {text}");
        }
        if self.frames.is_some() {
            let time = json
                .as_ref()
                .and_then(|j| j.get("t"))
                .and_then(serde_json::Value::as_f64);
            self.log.push(LogLine {
                time: time.unwrap_or(0.0),
                robot: robot.to_string(),
                text: text.trim_start().to_string(),
            });
        }
    }

    fn flush_wait(&mut self, robot: &str) {
        if let Some(i) = self.waits.iter().position(|w| w.0 == robot) {
            let (r, from, until) = self.waits.remove(i);
            self.emit(&r, &Event::Wait { time: from, until });
        }
    }

    fn flush_all(&mut self) {
        while let Some((r, _, _)) = self.waits.first().cloned() {
            self.flush_wait(&r);
        }
    }
}

impl Observer for Recorder {
    fn event(&mut self, robot: &str, e: &Event) {
        if let Event::Wait { time, until } = e {
            if let Some(w) = self.waits.iter_mut().find(|w| w.0 == robot) {
                if (w.2 - time).abs() < 1e-9 {
                    w.2 = *until;
                    return;
                }
            }
            self.flush_wait(robot);
            self.waits.push((robot.to_string(), *time, *until));
            return;
        }
        self.flush_wait(robot);
        self.emit(robot, e);
    }

    fn frame(&mut self, f: &Frame) {
        if let Some(t) = &mut self.trace {
            let mut j = serde_json::to_value(f).unwrap_or_default();
            if let Some(o) = j.as_object_mut() {
                o.insert("kind".into(), "frame".into());
                o.insert("v".into(), 1.into());
            }
            t.push(j.to_string());
        }
        if let Some(fs) = &mut self.frames {
            fs.push(f.clone());
        }
    }

    fn tick(&mut self, time: f64, status: &str) {
        self.status.show(time, status);
    }

    fn note(&mut self, robot: &str, time: f64, text: &str) {
        self.flush_wait(robot);
        if let Some(t) = &mut self.trace {
            let j = serde_json::json!({"kind": "world", "v": 1, "t": time, "robot": robot, "text": text});
            t.push(j.to_string());
        }
        if !self.quiet {
            self.status.clear();
            let _ = writeln!(
                std::io::stdout(),
                "{robot:>10} {:>8}  world: {text}",
                readylog_runtime::value::real(time)
            );
        }
        if self.frames.is_some() {
            self.log.push(LogLine {
                time,
                robot: robot.to_string(),
                text: format!("world: {text}"),
            });
        }
    }
}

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
    let (world, programs) = match sc.prepare(seed) {
        Ok(x) => x,
        Err(e) => return prepare_failed(e),
    };
    let scene = world.scene();
    let sources: Vec<_> = programs
        .iter()
        .map(|p| (p.name.clone(), p.sources.clone()))
        .collect();
    let wants_frames = args.replay.is_some() || args.svg.is_some();
    let mut rec = Recorder {
        quiet: args.quiet,
        trace: args.trace.as_ref().map(|_| Vec::new()),
        frames: wants_frames.then(Vec::new),
        log: Vec::new(),
        waits: Vec::new(),
        status: StatusLine::new(),
    };
    let duration = args.until.unwrap_or(sc.duration);
    if let Some(t) = &mut rec.trace {
        t.push(
            serde_json::json!({
                "kind": "scenario", "v": 1, "scenario": sc.name, "world": sc.kind(),
                "seed": seed, "duration": duration,
                "robots": sc.robots.iter().map(|r| r.name.clone()).collect::<Vec<_>>(),
            })
            .to_string(),
        );
        let mut j = serde_json::to_value(&scene).unwrap_or_default();
        if let Some(o) = j.as_object_mut() {
            o.insert("kind".into(), "scene".into());
            o.insert("v".into(), 1.into());
        }
        t.push(j.to_string());
    }
    let limits = RunLimits {
        clock: args
            .timings
            .then_some(super::solve::wall_ms as readylog_runtime::dt::Clock),
        ..sc.limits(Some(seed), Some(duration), args.max_steps)
    };
    let result = bind::run(world, programs, sc.params, limits, &mut rec);
    rec.flush_all();
    rec.status.clear();
    let out = match result {
        Ok(o) => o,
        Err(e) => return report_failure(&e, &readylog_lang::SourceMap::new(), &[]),
    };
    if let Some(t) = &mut rec.trace {
        let metrics: serde_json::Map<String, serde_json::Value> = out
            .metrics
            .iter()
            .map(|(k, v)| (k.clone(), (*v).into()))
            .collect();
        t.push(
            serde_json::json!({"kind": "metrics", "v": 1, "t": out.time, "metrics": metrics})
                .to_string(),
        );
    }
    if let Err(code) = write_outputs(args, &rec, scene) {
        return code;
    }
    print_summary(&sc, seed, &out);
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
    ExitCode::from(super::EXIT_OK)
}

fn write_outputs(
    args: &RunArgs,
    rec: &Recorder,
    scene: readylog_world::model::Scene,
) -> Result<(), ExitCode> {
    if let (Some(path), Some(lines)) = (&args.trace, &rec.trace) {
        let mut text = lines.join("\n");
        text.push('\n');
        write_atomic(path, &text, "trace")?;
    }
    let frames = rec.frames.as_deref().unwrap_or(&[]);
    if let Some(path) = &args.svg {
        let at = args.at.unwrap_or(f64::INFINITY);
        let Some(f) = frame_at(frames, at).or(frames.first()) else {
            return Err(super::failed("the run recorded no frame to draw"));
        };
        write_atomic(path, &svg::write_snapshot(&scene, f), "snapshot")?;
    }
    if let Some(path) = &args.replay {
        let recording = Recording {
            scene,
            frames: frames.to_vec(),
            log: rec.log.clone(),
        };
        write_atomic(path, &html::write_replay(&recording), "replay")?;
    }
    Ok(())
}

/// Writes `text` to `path` through a temporary file, so a failure leaves nothing half-written.
fn write_atomic(path: &Path, text: &str, what: &str) -> Result<(), ExitCode> {
    let tmp = path.with_extension("tmp~");
    std::fs::write(&tmp, text)
        .and_then(|()| std::fs::rename(&tmp, path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            super::bad_input(format!(
                "cannot write the {what} to `{}`: {e}",
                path.display()
            ))
        })
}

fn print_summary(sc: &Scenario, seed: u64, out: &bind::Outcome) {
    let mut o = std::io::stdout().lock();
    let _ = writeln!(
        o,
        "summary: {} scenario `{}`, seed {seed}, {} s simulated: {}",
        sc.kind(),
        sc.name,
        readylog_runtime::value::real(out.time),
        out.status
    );
    for (k, v) in &out.metrics {
        let _ = writeln!(o, "  {k:<16} {}", readylog_runtime::value::real(*v));
    }
    for (robot, end) in &out.ends {
        let how = match end {
            Ok(Some(s)) => format!("{} after {} actions", s.ended, s.actions),
            Ok(None) => "running when the scenario ended".to_string(),
            Err(e) => format!("failed: {}", e.message),
        };
        let _ = writeln!(o, "  robot {robot}: {how}");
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
