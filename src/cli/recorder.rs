//! What a scenario run shows and writes as it goes: event lines on standard output, the
//! trace, the replay's frames and log, the snapshot's frame. Nothing is kept until the end
//! but the one frame a snapshot draws (`output::replay` says where the frames go).

use super::output::replay::Replay;
use super::output::snapshot::Snapshot;
use super::output::trace::Trace;
use super::run::RunArgs;
use super::status::StatusLine;
use readylog_runtime::event::{Event, Exit};
use readylog_world::bind::Observer;
use readylog_world::model::{Frame, Scene};
use readylog_world::render::LogLine;
use std::io::Write;
use std::process::ExitCode;

/// The outputs of one scenario run.
pub struct Recorder {
    quiet: bool,
    trace: Option<Trace>,
    replay: Option<Replay>,
    snapshot: Option<Snapshot>,
    /// Per robot, a wait not yet written (consecutive waits are merged).
    waits: Vec<(String, f64, f64)>,
    /// Per robot, how often a `solve` policy was cut at its horizon.
    cuts: Vec<(String, u64)>,
    status: StatusLine,
}

impl Recorder {
    /// Creates (or empties) every output file `args` names; exit code 2 if one cannot be
    /// written.
    pub fn create(args: &RunArgs) -> Result<Recorder, ExitCode> {
        let trace = args.trace.as_deref().map(Trace::create).transpose()?;
        let replay = args.replay.as_deref().map(Replay::create).transpose()?;
        let at = args.at.unwrap_or(f64::INFINITY);
        let snapshot = args
            .svg
            .as_deref()
            .map(|p| Snapshot::create(p, at))
            .transpose()?;
        Ok(Recorder {
            quiet: args.quiet,
            trace,
            replay,
            snapshot,
            waits: Vec::new(),
            cuts: Vec::new(),
            status: StatusLine::new(),
        })
    }

    /// How often a `solve` policy of `robot` was cut at its horizon (the rest of its body
    /// dropped).
    pub fn cuts(&self, robot: &str) -> u64 {
        self.cuts.iter().find(|c| c.0 == robot).map_or(0, |c| c.1)
    }

    fn count_cut(&mut self, robot: &str) {
        match self.cuts.iter_mut().find(|c| c.0 == robot) {
            Some(c) => c.1 += 1,
            None => self.cuts.push((robot.to_string(), 1)),
        }
    }

    /// Appends a line to the trace, if there is one.
    pub fn trace_line(&self, j: &serde_json::Value) {
        if let Some(t) = &self.trace {
            t.line(&j.to_string());
        }
    }

    /// Writes the waits not yet written and clears the status line: the run is over.
    pub fn end_of_run(&mut self) {
        while let Some((r, _, _)) = self.waits.first().cloned() {
            self.flush_wait(&r);
        }
        self.status.clear();
    }

    /// Closes the trace with `exit`, then writes the replay and the snapshot of `scene`.
    pub fn finish(self, scene: &Scene, exit: &Exit) -> Result<(), ExitCode> {
        if let Some(t) = &self.trace {
            t.close(exit)?;
        }
        if let Some(r) = self.replay {
            r.finish(scene)?;
        }
        if let Some(s) = self.snapshot {
            s.finish(scene)?;
        }
        Ok(())
    }

    /// The run could not start: closes the trace with `exit`; the replay and the snapshot
    /// stay empty (there is nothing to draw).
    pub fn abandon(self, exit: &Exit) {
        if let Some(t) = &self.trace {
            let _ = t.close(exit);
        }
    }

    fn emit(&mut self, robot: &str, e: &Event) {
        let json = (self.trace.is_some() || self.replay.is_some()).then(|| e.to_json());
        if let (Some(t), Some(j)) = (&self.trace, &json) {
            let mut j = j.clone();
            if let Some(o) = j.as_object_mut() {
                o.insert("robot".into(), robot.into());
            }
            t.line(&j.to_string());
        }
        if self.quiet && self.replay.is_none() {
            return;
        }
        let text = e.text();
        if !self.quiet {
            self.status.clear();
            let _ = writeln!(std::io::stdout(), "{robot:>10} {text}");
        }
        if let Some(r) = &mut self.replay {
            let time = json
                .as_ref()
                .and_then(|j| j.get("t"))
                .and_then(serde_json::Value::as_f64);
            r.log(&LogLine {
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
        if let Event::Cut { .. } = e {
            self.count_cut(robot);
        }
        self.flush_wait(robot);
        self.emit(robot, e);
    }

    fn frame(&mut self, f: &Frame) {
        if let Some(t) = &self.trace {
            let mut j = serde_json::to_value(f).unwrap_or_default();
            if let Some(o) = j.as_object_mut() {
                o.insert("kind".into(), "frame".into());
                o.insert("v".into(), 1.into());
            }
            t.line(&j.to_string());
        }
        if let Some(r) = &mut self.replay {
            r.frame(f);
        }
        if let Some(s) = &mut self.snapshot {
            s.frame(f);
        }
    }

    fn tick(&mut self, time: f64, status: &str) {
        self.status.show(time, status);
    }

    fn note(&mut self, robot: &str, time: f64, text: &str) {
        self.flush_wait(robot);
        self.trace_line(
            &serde_json::json!({"kind": "world", "v": 1, "t": time, "robot": robot, "text": text}),
        );
        if !self.quiet {
            self.status.clear();
            let _ = writeln!(
                std::io::stdout(),
                "{robot:>10} {:>8}  world: {text}",
                readylog_runtime::value::real(time)
            );
        }
        if let Some(r) = &mut self.replay {
            r.log(&LogLine {
                time,
                robot: robot.to_string(),
                text: format!("world: {text}"),
            });
        }
    }
}
