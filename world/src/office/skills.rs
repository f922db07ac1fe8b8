//! The couriers' skills: starting one from a program's call (checking its arguments), and
//! ending the timed ones (grab, drop, open_door, wait, give_up) with their outcomes.

use super::world::{OfficeWorld, RequestEnd};
use crate::model::{SkillDone, WVal, WorldEvent};
use crate::nav::goto::Goto;
use rand::Rng;

/// Seconds a grasp takes.
pub(crate) const GRAB_TIME: f64 = 2.0;
/// Seconds putting a parcel down takes.
pub(crate) const DROP_TIME: f64 = 1.0;
/// Seconds an attempt to open a door takes.
pub(crate) const OPEN_TIME: f64 = 3.0;

/// A skill in flight.
#[derive(Clone, Debug)]
pub(crate) enum Skill {
    /// `goto` or `goto_pose`, with what it was called for.
    Goto(Box<Goto>, String),
    /// `turn_to(theta)`.
    Turn(f64),
    /// A skill that ends at a time.
    Timed(Timed, f64),
}

/// The skills that end at a time, with their arguments.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Timed {
    /// `grab(r)`.
    Grab(u32),
    /// `drop(r)`.
    Drop(u32),
    /// `open_door(d)`: the door's index and name.
    Open(usize, String),
    /// `wait(d)`.
    Wait,
    /// `give_up(r, why)`.
    GiveUp(u32, String),
}

impl Skill {
    /// The name shown in frames.
    #[must_use]
    pub(crate) fn label(&self) -> String {
        match self {
            Skill::Goto(_, what) => what.clone(),
            Skill::Turn(t) => format!("turn_to({t:.2})"),
            Skill::Timed(t, _) => match t {
                Timed::Grab(r) => format!("grab({r})"),
                Timed::Drop(r) => format!("drop({r})"),
                Timed::Open(_, name) => format!("open_door({name})"),
                Timed::Wait => "wait".into(),
                Timed::GiveUp(r, _) => format!("give_up({r})"),
            },
        }
    }
}

fn done(outcome: &str, reason: Option<String>) -> SkillDone {
    SkillDone {
        outcome: outcome.into(),
        sensed: None,
        reason,
    }
}

fn arity(action: &str, args: &[WVal], n: usize) -> Result<(), String> {
    if args.len() == n {
        Ok(())
    } else {
        Err(format!(
            "`{action}` takes {n} argument(s), got {}",
            args.len()
        ))
    }
}

fn number(action: &str, v: &WVal) -> Result<f64, String> {
    v.as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| format!("`{action}` needs a number, got {v:?}"))
}

fn request_no(action: &str, v: &WVal) -> Result<u32, String> {
    match v {
        WVal::Int(i) if *i >= 1 && *i <= i64::from(u32::MAX) => Ok(*i as u32),
        _ => Err(format!(
            "`{action}` needs a request number 1, 2, ..., got {v:?}"
        )),
    }
}

impl OfficeWorld {
    /// Parses a call into a skill.
    pub(crate) fn make_skill(&self, action: &str, args: &[WVal]) -> Result<Skill, String> {
        let now = self.time;
        match action {
            "goto" => {
                arity(action, args, 1)?;
                let name = args[0].as_sym().ok_or("`goto` needs a Room")?;
                let room = self
                    .rooms
                    .iter()
                    .position(|r| r.name == name)
                    .ok_or_else(|| format!("`goto`: unknown room `{name}`"))?;
                let g = Goto::new(self.rooms[room].goal, None);
                Ok(Skill::Goto(Box::new(g), format!("goto({name})")))
            }
            "goto_pose" => {
                arity(action, args, 1)?;
                let WVal::Pose(x, y, th) = args[0] else {
                    return Err(format!("`goto_pose` needs a pose, got {:?}", args[0]));
                };
                let g = Goto::new([x, y], Some(th));
                Ok(Skill::Goto(
                    Box::new(g),
                    format!("goto_pose({x:.2}, {y:.2})"),
                ))
            }
            "turn_to" => {
                arity(action, args, 1)?;
                Ok(Skill::Turn(number(action, &args[0])?))
            }
            "grab" | "drop" => {
                arity(action, args, 1)?;
                let r = request_no(action, &args[0])?;
                Ok(if action == "grab" {
                    Skill::Timed(Timed::Grab(r), now + GRAB_TIME)
                } else {
                    Skill::Timed(Timed::Drop(r), now + DROP_TIME)
                })
            }
            "open_door" => {
                arity(action, args, 1)?;
                let name = args[0].as_sym().ok_or("`open_door` needs a Door")?;
                let d = (0..self.door_ids.len())
                    .find(|&i| self.door(i).name == name)
                    .ok_or_else(|| format!("`open_door`: unknown door `{name}`"))?;
                Ok(Skill::Timed(Timed::Open(d, name.into()), now + OPEN_TIME))
            }
            "wait" => {
                arity(action, args, 1)?;
                let d = number(action, &args[0])?;
                if d < 0.0 {
                    return Err(format!("`wait` needs a duration of 0 or more, got {d}"));
                }
                Ok(Skill::Timed(Timed::Wait, now + d))
            }
            "give_up" => {
                arity(action, args, 2)?;
                let r = request_no(action, &args[0])?;
                let why = match &args[1] {
                    WVal::Text(t) => t.clone(),
                    other => return Err(format!("`give_up` needs a text reason, got {other:?}")),
                };
                Ok(Skill::Timed(Timed::GiveUp(r, why), now))
            }
            _ => Err(format!("the office world has no skill `{action}`")),
        }
    }

    /// Ends timed skill `t` of robot `i`.
    pub(crate) fn finish_timed(&mut self, i: usize, t: Timed) -> SkillDone {
        match t {
            Timed::Grab(r) => self.grab(i, r),
            Timed::Drop(r) => self.put_down(i, r),
            Timed::Open(d, _) => self.open(i, d),
            Timed::Wait => done("done", None),
            Timed::GiveUp(r, why) => self.give_up(i, r, why),
        }
    }

    fn parcel_of(&self, r: u32) -> Option<crate::arena::Handle> {
        self.requests
            .get((r as usize).checked_sub(1)?)
            .map(|q| q.parcel)
            .filter(|h| self.parcels.get(*h).is_some())
    }

    fn grab(&mut self, i: usize, r: u32) -> SkillDone {
        let [x, y, _] = self.robot(i).body.pose();
        if let Some(c) = self.robot(i).carrying {
            return done("missed", Some(format!("already carrying request {c}")));
        }
        let Some(h) = self.parcel_of(r) else {
            return done("missed", Some(format!("no parcel for request {r}")));
        };
        let p = self.parcels.get(h).expect("live parcel").clone();
        if let Some(k) = p.holder {
            let who = self.robot(k).name.clone();
            return done("missed", Some(format!("{who} holds parcel {r}")));
        }
        if (p.p[0] - x).hypot(p.p[1] - y) > self.cfg.reach {
            return done("missed", Some(format!("parcel {r} is out of reach")));
        }
        if !self.rng.random_bool(self.cfg.grasp_success) {
            return done("missed", Some("the grasp slipped".into()));
        }
        self.parcels.get_mut(h).expect("live parcel").holder = Some(i);
        self.robot_mut(i).carrying = Some(r);
        done("got", None)
    }

    fn put_down(&mut self, i: usize, r: u32) -> SkillDone {
        let [x, y, _] = self.robot(i).body.pose();
        if self.robot(i).carrying != Some(r) {
            return done("wrong_room", Some(format!("not carrying request {r}")));
        }
        self.robot_mut(i).carrying = None;
        let h = self.parcel_of(r).expect("a carried parcel lives");
        let q = &self.requests[r as usize - 1];
        if self.rooms[q.to].rect.contains(x, y) && q.end.is_none() {
            self.parcels.remove(h);
            self.requests[r as usize - 1].end = Some(RequestEnd::Served(self.time));
            return done("delivered", None);
        }
        let p = self.parcels.get_mut(h).expect("live parcel");
        p.holder = None;
        p.p = [x, y];
        let to = self.rooms[q.to].name.clone();
        done("wrong_room", Some(format!("request {r} goes to {to}")))
    }

    fn open(&mut self, i: usize, d: usize) -> SkillDone {
        let [x, y, _] = self.robot(i).body.pose();
        let door = self.door(d);
        let (name, open) = (door.name.clone(), door.open);
        if door.rect.distance(x, y) > self.cfg.reach {
            return done("failed", Some(format!("{name} is out of reach")));
        }
        if !open {
            if !self.rng.random_bool(self.cfg.open_success) {
                return done("failed", Some(format!("{name} did not open")));
            }
            self.flip_door(d);
        }
        self.robot_mut(i).belief &= !(1 << d);
        done("opened", None)
    }

    fn give_up(&mut self, i: usize, r: u32, why: String) -> SkillDone {
        if self.robot(i).carrying == Some(r) {
            let [x, y, _] = self.robot(i).body.pose();
            self.robot_mut(i).carrying = None;
            if let Some(h) = self.parcel_of(r) {
                let p = self.parcels.get_mut(h).expect("live parcel");
                p.holder = None;
                p.p = [x, y];
            }
        }
        if let Some(q) = self.requests.get_mut((r as usize).wrapping_sub(1))
            && q.end.is_none()
        {
            q.end = Some(RequestEnd::GivenUp(why.clone()));
            self.counters.failures += 1;
            self.failures.push((r, why));
        }
        done("done", None)
    }

    /// Opens a closed door or closes an open one, draws its next change and raises the event.
    pub(crate) fn flip_door(&mut self, d: usize) {
        let h = self.door_ids[d];
        let door = self.doors.get_mut(h).expect("doors are never removed");
        door.open = !door.open;
        let rate = if door.open {
            door.close_rate
        } else {
            door.reopen_rate
        };
        let name = door.name.clone();
        let open = door.open;
        let wait = super::world::exp_wait(&mut self.rng, rate);
        self.doors.get_mut(h).expect("live door").next_flip = self.time + wait;
        self.events.push(WorldEvent {
            robot: None,
            name: if open { "door_opened" } else { "door_closed" }.into(),
            args: vec![WVal::Sym(name)],
        });
    }
}
