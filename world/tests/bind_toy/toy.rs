//! A toy world for testing the binding: rooms on a line, robots that drive between them at
//! 1 m/s, requests at fixed times, a `deliver` skill that counts deliveries per request.

use readylog_world::model::*;
use std::sync::{Arc, Mutex};

/// Rooms and their positions on the line.
pub const ROOMS: [(&str, f64); 3] = [("a", 0.0), ("b", 10.0), ("c", 20.0)];

struct Bot {
    name: String,
    x: f64,
    skill: Option<(String, f64)>,
    done: Option<SkillDone>,
}

/// The toy world.
pub struct Toy {
    time: f64,
    bots: Vec<Bot>,
    requests: Vec<(f64, i64, &'static str, &'static str)>,
    raised: usize,
    events: Vec<WorldEvent>,
    /// Deliveries by request number, with who delivered (shared with the test).
    pub delivered: Arc<Mutex<Vec<(i64, String)>>>,
}

impl Toy {
    /// A toy world with `n` robots at room `a` and the given requests (time, r, from, to).
    pub fn new(n: usize, requests: Vec<(f64, i64, &'static str, &'static str)>) -> Self {
        Toy {
            time: 0.0,
            bots: (0..n)
                .map(|i| Bot {
                    name: format!("r{}", i + 1),
                    x: 0.0,
                    skill: None,
                    done: None,
                })
                .collect(),
            requests,
            raised: 0,
            events: Vec::new(),
            delivered: Arc::default(),
        }
    }
}

fn room_x(name: &str) -> Option<f64> {
    ROOMS.iter().find(|(n, _)| *n == name).map(|(_, x)| *x)
}

fn here(x: f64) -> &'static str {
    ROOMS
        .iter()
        .min_by(|p, q| (p.1 - x).abs().total_cmp(&(q.1 - x).abs()))
        .map(|(n, _)| *n)
        .unwrap_or("a")
}

impl WorldModel for Toy {
    fn signature(&self) -> WorldSignature {
        WorldSignature {
            domains: vec![
                (
                    "Robot".into(),
                    self.bots.iter().map(|b| b.name.clone()).collect(),
                ),
                (
                    "Room".into(),
                    ROOMS.iter().map(|(n, _)| n.to_string()).collect(),
                ),
            ],
            actions: vec![
                Sig::new("goto", &["Room"], None, &["arrived"]),
                Sig::new("deliver", &["int"], None, &["delivered", "late"]),
                Sig::new("wait", &["real"], None, &["done"]),
            ],
            sensed: vec![
                Sig::new("here", &[], Some("Room"), &[]),
                Sig::new("x", &[], Some("real"), &[]),
            ],
            functions: vec![Sig::new("path_cost", &["Room", "Room"], Some("real"), &[])],
            exogenous: vec![Sig::new("request", &["int", "Room", "Room"], None, &[])],
        }
    }
    fn robot_names(&self) -> Vec<String> {
        self.bots.iter().map(|b| b.name.clone()).collect()
    }
    fn start(&mut self, robot: usize, action: &str, args: &[WVal]) -> Result<(), String> {
        let b = &mut self.bots[robot];
        match (action, args) {
            ("goto", [WVal::Sym(r)]) => {
                let x = room_x(r).ok_or(format!("no room `{r}`"))?;
                b.skill = Some(("goto".into(), x));
            }
            ("wait", [v]) => b.skill = Some(("wait".into(), self.time + v.as_f64().unwrap_or(0.0))),
            ("deliver", [WVal::Int(r)]) => {
                self.delivered.lock().unwrap().push((*r, b.name.clone()));
                b.done = Some(SkillDone {
                    outcome: "delivered".into(),
                    sensed: None,
                    reason: None,
                });
            }
            _ => {
                return Err(format!(
                    "the toy world has no skill `{action}` for {args:?}"
                ));
            }
        }
        Ok(())
    }
    fn halt(&mut self, robot: usize) {
        self.bots[robot].skill = None;
    }
    fn step(&mut self, dt: f64) {
        self.time += dt;
        while let Some(&(t, r, a, b)) = self.requests.get(self.raised) {
            if t > self.time + 1e-9 {
                break;
            }
            self.raised += 1;
            self.events.push(WorldEvent {
                robot: None,
                name: "request".into(),
                args: vec![WVal::Int(r), WVal::Sym(a.into()), WVal::Sym(b.into())],
            });
        }
        for b in &mut self.bots {
            let Some((kind, target)) = b.skill.clone() else {
                continue;
            };
            let finished = if kind == "goto" {
                let d = target - b.x;
                b.x += d.clamp(-dt, dt);
                (target - b.x).abs() < 1e-9
            } else {
                self.time + 1e-9 >= target
            };
            if finished {
                b.skill = None;
                let outcome = if kind == "goto" { "arrived" } else { "done" };
                b.done = Some(SkillDone {
                    outcome: outcome.into(),
                    sensed: None,
                    reason: None,
                });
            }
        }
    }
    fn time(&self) -> f64 {
        self.time
    }
    fn take_done(&mut self, robot: usize) -> Option<SkillDone> {
        self.bots[robot].done.take()
    }
    fn sense(&self, robot: usize, out: &mut Vec<(String, Vec<WVal>, WVal)>) {
        let b = &self.bots[robot];
        out.push(("here".into(), vec![], WVal::Sym(here(b.x).into())));
        out.push(("x".into(), vec![], WVal::Real(b.x)));
    }
    fn take_events(&mut self, out: &mut Vec<WorldEvent>) {
        out.append(&mut self.events);
    }
    fn call(&self, _robot: usize, name: &str, args: &[WVal]) -> Result<WVal, String> {
        match (name, args) {
            ("path_cost", [WVal::Sym(a), WVal::Sym(b)]) => Ok(WVal::Real(
                (room_x(a).ok_or("room")? - room_x(b).ok_or("room")?).abs(),
            )),
            _ => Err(format!("no function `{name}`")),
        }
    }
    fn scene(&self) -> Scene {
        Scene::default()
    }
    fn frame(&self) -> Frame {
        Frame {
            time: self.time,
            bodies: self
                .bots
                .iter()
                .map(|b| BodyFrame {
                    name: b.name.clone(),
                    kind: BodyKind::Robot,
                    x: b.x,
                    y: 0.0,
                    theta: 0.0,
                    radius: 0.3,
                    team: None,
                    action: None,
                    path: Vec::new(),
                    program: None,
                })
                .collect(),
            doors: Vec::new(),
            score: None,
        }
    }
    fn metrics(&self) -> Vec<(String, f64)> {
        vec![(
            "delivered".into(),
            self.delivered.lock().unwrap().len() as f64,
        )]
    }
    fn status(&self) -> String {
        format!("delivered {}", self.delivered.lock().unwrap().len())
    }
    fn finished(&self) -> bool {
        self.raised == self.requests.len()
            && self.delivered.lock().unwrap().len() >= self.requests.len()
    }
}
