//! A scenario's world in the REPL: one robot's program (`--robot`, the scenario's first by
//! default) drives the world directly through [`SoloEnv`]; the other robots stand still.
//! The world computes the program's `extern fn`s and senses its `sensed` fluents.

use super::session::Session;
use readylog_lang::check::Env;
use readylog_lang::check::env::NameKind;
use readylog_runtime::ir::{Named, Native, Program};
use readylog_runtime::{Binding, RunError, State};
use readylog_world::bind::SoloEnv;
use readylog_world::bind::convert::Symbols;
use readylog_world::model::{
    Frame, Scene, SkillDone, WVal, WorldEvent, WorldModel, WorldSignature,
};
use readylog_world::scenario::Scenario;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};

/// The world a session is attached to.
pub struct Attached {
    /// The scenario.
    pub scenario: Scenario,
    /// The robot whose program the session runs (its number in the scenario).
    pub robot: usize,
    /// The world, shared with the program's `extern fn`s.
    pub world: Arc<Mutex<Box<dyn WorldModel>>>,
    /// The robot's view of the world (made again for every compiled program).
    pub env: Option<SoloEnv>,
    /// The world's signature (for checking declarations against it).
    pub sig: WorldSignature,
}

/// Loads the scenario at `path` and builds its world with the scenario's seed; returns it,
/// the robot's program file and the binding of its domains and `self`.
pub fn open(path: &Path, robot: Option<&str>) -> Result<(Attached, PathBuf, Binding), String> {
    let scenario = Scenario::load(path).map_err(|e| e.to_string())?;
    let robot = match robot {
        None => 0,
        Some(name) => scenario
            .robots
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| {
                let names: Vec<&str> = scenario.robots.iter().map(|r| r.name.as_str()).collect();
                format!(
                    "the scenario has no robot `{name}` (it has {})",
                    names.join(", ")
                )
            })?,
    };
    let Some(spec) = scenario.robots.get(robot) else {
        return Err("the scenario has no robots".into());
    };
    let world = scenario
        .build_world(scenario.seed)
        .map_err(|e| e.to_string())?;
    let sig = world.signature();
    let binding = Binding {
        domains: sig.domains.iter().cloned().collect(),
        self_name: Some(spec.name.clone()),
    };
    let program = scenario.program_path(spec);
    let attached = Attached {
        scenario,
        robot,
        world: Arc::new(Mutex::new(world)),
        env: None,
        sig,
    };
    Ok((attached, program, binding))
}

impl Attached {
    /// Makes the world compute `prog`'s `extern fn`s, and a new view of the world for it.
    pub fn bind(&mut self, prog: &mut Program, env: &Env) {
        let syms = Arc::new(Symbols::of(prog));
        for (name, (kind, _, _)) in &env.names {
            let NameKind::Fn(i) = kind else { continue };
            let Some(Named::Fn(f)) = prog.names.get(name).copied() else {
                continue;
            };
            if !env.fns[*i].is_extern {
                continue;
            }
            let (world, syms, name, robot) =
                (self.world.clone(), syms.clone(), name.clone(), self.robot);
            prog.fns[f as usize].native = Some(Native(Arc::new(move |args| {
                let v = lock(&world).call(robot, &name, &syms.wvals(args))?;
                syms.value(&v)
            })));
        }
        let params = self.scenario.params;
        self.env = Some(SoloEnv::new(
            Box::new(Shared(self.world.clone())),
            self.robot,
            params,
            prog,
        ));
    }

    /// Writes what the robot senses now into `state`, at the world's time.
    pub fn sense(&mut self, prog: &Program, state: &mut State) -> Result<(), RunError> {
        state.time = lock(&self.world).time();
        match &mut self.env {
            Some(env) => env.sense_into(prog, state),
            None => Ok(()),
        }
    }

    /// Builds the world again from the scenario, with the scenario's seed (for `:reset`).
    pub fn rebuild(&mut self) -> Result<(), String> {
        let seed = self.scenario.seed;
        let fresh = self.scenario.build_world(seed).map_err(|e| e.to_string())?;
        *lock(&self.world) = fresh;
        Ok(())
    }
}

impl Session {
    /// `:world`: the world's time, status and metrics.
    pub fn show_world(&mut self) {
        let Some(w) = &self.world else {
            return self
                .complain("no scenario is loaded: start with `readylog repl SCENARIO.toml`");
        };
        let world = lock(&w.world);
        let names = world.robot_names();
        let me = names.get(w.robot).map_or("?", String::as_str);
        println!(
            "{} world `{}`, robot `{me}` of {}, t = {}",
            w.scenario.kind(),
            w.scenario.path.display(),
            names.join(", "),
            readylog_runtime::value::real(world.time())
        );
        println!("status: {}", world.status());
        for (k, v) in world.metrics() {
            println!("  {k} = {v}");
        }
    }
}

fn lock(w: &Mutex<Box<dyn WorldModel>>) -> MutexGuard<'_, Box<dyn WorldModel>> {
    w.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The shared world as a world model of its own (each call locks it).
struct Shared(Arc<Mutex<Box<dyn WorldModel>>>);

impl WorldModel for Shared {
    fn signature(&self) -> WorldSignature {
        lock(&self.0).signature()
    }
    fn robot_names(&self) -> Vec<String> {
        lock(&self.0).robot_names()
    }
    fn start(&mut self, robot: usize, action: &str, args: &[WVal]) -> Result<(), String> {
        lock(&self.0).start(robot, action, args)
    }
    fn halt(&mut self, robot: usize) {
        lock(&self.0).halt(robot);
    }
    fn step(&mut self, dt: f64) {
        lock(&self.0).step(dt);
    }
    fn time(&self) -> f64 {
        lock(&self.0).time()
    }
    fn take_done(&mut self, robot: usize) -> Option<SkillDone> {
        lock(&self.0).take_done(robot)
    }
    fn sense(&self, robot: usize, out: &mut Vec<(String, Vec<WVal>, WVal)>) {
        lock(&self.0).sense(robot, out);
    }
    fn take_events(&mut self, out: &mut Vec<WorldEvent>) {
        lock(&self.0).take_events(out);
    }
    fn call(&self, robot: usize, name: &str, args: &[WVal]) -> Result<WVal, String> {
        lock(&self.0).call(robot, name, args)
    }
    fn scene(&self) -> Scene {
        lock(&self.0).scene()
    }
    fn frame(&self) -> Frame {
        lock(&self.0).frame()
    }
    fn metrics(&self) -> Vec<(String, f64)> {
        lock(&self.0).metrics()
    }
    fn status(&self) -> String {
        lock(&self.0).status()
    }
    fn finished(&self) -> bool {
        lock(&self.0).finished()
    }
}
