//! Embedding the engine: a Rust program drives a readylog program with its own Environment.
//!
//! The world here is a coffee machine: `brew` takes 30 simulated seconds and fails the first
//! time (the machine reports the outcome `no_water`); a `refill` is then needed. Run with
//! `cargo run -p readylog-runtime --example embed`.

use readylog_lang::check::{check, load};
use readylog_runtime::env::{ActionCall, Environment, Report, Signature};
use readylog_runtime::ir::Program;
use readylog_runtime::{RunError, RunOptions, Runner, State, act, compile};

const PROGRAM: &str = r#"
fluent cups: int = 0
fluent water: bool = true
extern action brew {
  requires water;
  outcome ok prob 0.9 { cups := cups + 1; }
  outcome no_water prob 0.1 { water := false; }
}
extern action refill { effect { water := true; } }
proc main() {
  while cups < 2 {
    if water { brew; } else { refill; }
  }
  report "cups:", cups, "at", now;
}
"#;

/// The coffee machine: decides outcomes itself and keeps its own clock.
struct Machine {
    time: f64,
    brews: u32,
    flight: Option<(String, f64)>,
}

impl Environment for Machine {
    fn signature(&self) -> Signature {
        Signature {
            actions: vec![("brew".into(), vec![]), ("refill".into(), vec![])],
            ..Signature::default()
        }
    }

    fn now(&self) -> f64 {
        self.time
    }

    fn start(&mut self, prog: &Program, _state: &State, call: &ActionCall) -> Result<(), RunError> {
        let name = prog.actions[call.action as usize].name.clone();
        let secs = if name == "brew" { 30.0 } else { 10.0 };
        self.flight = Some((name, self.time + secs));
        Ok(())
    }

    fn advance(
        &mut self,
        _prog: &Program,
        _state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        let Some((name, done)) = self.flight.take() else {
            self.time = until.unwrap_or(self.time);
            return Ok(Vec::new());
        };
        self.time = done;
        let outcome = (name == "brew").then(|| {
            self.brews += 1;
            if self.brews == 1 {
                "no_water".to_string()
            } else {
                "ok".to_string()
            }
        });
        Ok(vec![Report::Done {
            outcome,
            sensed: None,
        }])
    }

    fn halt(&mut self) -> Result<(), RunError> {
        self.flight = None;
        Ok(())
    }

    fn next_event(&self) -> Option<f64> {
        None
    }
}

fn main() -> Result<(), RunError> {
    let (loaded, diags) = load("coffee.rlg", PROGRAM.to_string(), &mut |_| {
        Err("no imports".into())
    });
    assert!(diags.is_empty(), "the program parses");
    let (env, diags) = check(&loaded);
    assert!(diags.is_empty(), "the program checks");
    let prog = compile(&loaded, &env);
    let main = prog
        .proc_named("main")
        .ok_or_else(|| RunError::new("no main"))?;
    let state = act::initial_state(&prog)?;
    let mut machine = Machine {
        time: 0.0,
        brews: 0,
        flight: None,
    };
    let mut runner = Runner::new(&prog, &loaded.sources, main, state, RunOptions::default());
    let mut lines = Vec::new();
    let summary = runner.run(&mut machine, &mut |e| {
        println!("{}", e.text());
        lines.push(e.text());
    })?;
    println!("{} actions, ended at t = {}", summary.actions, summary.time);
    // The machine's first brew failed; the program refilled and brewed twice more.
    assert!(lines.iter().any(|l| l.contains("brew -> no_water")));
    assert!(lines.iter().any(|l| l.contains("report: cups: 2 at 100.0")));
    Ok(())
}

#[test]
fn the_machine_decides_the_outcomes_and_the_program_recovers() -> Result<(), RunError> {
    main()
}
