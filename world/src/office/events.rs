//! What happens to the office by itself: requests that are due (scheduled, or a person's
//! Poisson request) and doors that close or reopen by chance.

use super::world::{OfficeWorld, Parcel, Request, exp_wait};
use crate::model::{WVal, WorldEvent};
use rand::Rng;

impl OfficeWorld {
    fn create_request(&mut self, from: usize, to: usize) {
        if self.requests.len() >= self.cfg.requests.max as usize {
            return;
        }
        let id = self.requests.len() as u32 + 1;
        let g = self.rooms[from].goal;
        let a = f64::from(id) * 2.4;
        let p = [g[0] + 0.4 * a.cos(), g[1] + 0.4 * a.sin()];
        let parcel = self.parcels.insert(Parcel {
            request: id,
            p,
            holder: None,
        });
        self.requests.push(Request {
            id,
            from,
            to,
            at: self.time,
            parcel,
            end: None,
        });
        self.events.push(WorldEvent {
            robot: None,
            name: "request".into(),
            args: vec![
                WVal::Int(i64::from(id)),
                WVal::Sym(self.rooms[from].name.clone()),
                WVal::Sym(self.rooms[to].name.clone()),
            ],
        });
    }

    pub(crate) fn requests_due(&mut self) {
        while let Some(&(at, a, b)) = self.scheduled.get(self.next_scheduled) {
            if at > self.time + 1e-9 {
                break;
            }
            self.next_scheduled += 1;
            self.create_request(a, b);
        }
        let rate = self.cfg.people.request_rate;
        let handles: Vec<_> = self.people.iter().map(|(h, _)| h).collect();
        for h in handles {
            let p = self.people.get(h).expect("live person");
            if p.next_request > self.time {
                continue;
            }
            let from = p.room;
            let wait = exp_wait(&mut self.rng, rate);
            self.people.get_mut(h).expect("live person").next_request += wait;
            let to: Vec<usize> = self
                .request_rooms
                .iter()
                .copied()
                .filter(|&r| r != from)
                .collect();
            if !to.is_empty() {
                let b = to[self.rng.random_range(0..to.len())];
                self.create_request(from, b);
            }
        }
    }

    pub(crate) fn doors_due(&mut self) {
        for d in 0..self.door_ids.len() {
            let door = self.door(d);
            if door.next_flip > self.time {
                continue;
            }
            if door.open {
                let rect = door.rect;
                let rr = self.cfg.robot.radius + 0.05;
                let pr = self.cfg.people.radius + 0.05;
                let busy = self
                    .robots
                    .iter()
                    .any(|(_, c)| rect.distance(c.body.pose()[0], c.body.pose()[1]) < rr)
                    || self
                        .people
                        .iter()
                        .any(|(_, p)| rect.distance(p.p[0], p.p[1]) < pr);
                if busy {
                    let h = self.door_ids[d];
                    self.doors.get_mut(h).expect("live door").next_flip = self.time + 1.0;
                    continue;
                }
            }
            self.flip_door(d);
        }
    }
}
