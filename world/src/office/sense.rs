//! The couriers' laser and door sensing: a scan at the laser rate against walls, closed
//! doors, and the people and other robots its plane cuts; door beliefs refreshed within `door_sense_range`, and a
//! goto told to re-route when a door on its remaining path turns out closed.

use super::skills::Skill;
use super::world::OfficeWorld;
use crate::sensor::scan;

impl OfficeWorld {
    pub(crate) fn sense_laser(&mut self, i: usize) {
        let pose = self.robot(i).body.pose();
        // The scan's plane: half a wheeled robot's height, or the drone's middle; it sees the
        // bodies whose altitudes it cuts.
        let ext = self.extent(i);
        let plane = (ext[0] + ext[1]) / 2.0;
        let cuts = |e: [f64; 2]| e[0] <= plane && plane < e[1];
        let mut discs: Vec<[f64; 3]> = Vec::new();
        if cuts([0.0, self.cfg.people.height]) {
            let pr = self.cfg.people.radius;
            discs.extend(self.people.iter().map(|(_, p)| [p.p[0], p.p[1], pr]));
        }
        for j in 0..self.robot_ids.len() {
            let o = self.robot(j).body.pose();
            if j != i && cuts(self.extent(j)) {
                discs.push([o[0], o[1], self.cfg.robot.radius]);
            }
        }
        let closed = self.closed_rects();
        let mut out = std::mem::take(&mut self.robot_mut(i).scan);
        scan(
            &self.cfg.laser,
            &self.map,
            &closed,
            &discs,
            pose,
            &mut self.rng,
            &mut out,
        );
        let min = out.iter().copied().fold(self.cfg.laser.range, f64::min);
        let c = self.robot_mut(i);
        c.scan = out;
        c.min_range = min;
        self.sense_doors(i);
    }

    fn sense_doors(&mut self, i: usize) {
        let [x, y, _] = self.robot(i).body.pose();
        for d in 0..self.door_ids.len() {
            let door = self.door(d);
            if door.rect.distance(x, y) > self.cfg.door_sense_range {
                continue;
            }
            let bit = 1u64 << d;
            let closed = !door.open;
            let name = door.name.clone();
            let c = self.robot(i);
            if (c.belief & bit != 0) == closed {
                continue;
            }
            let ahead = match &c.skill {
                Some(Skill::Goto(g, _)) if closed => {
                    let t = &g.tracker;
                    let rest = &t.path[t.seg.min(t.path.len())..];
                    self.doors_along(rest).iter().any(|&(k, _)| k == d)
                }
                _ => false,
            };
            let c = self.robot_mut(i);
            c.belief ^= bit;
            if ahead && let Some(Skill::Goto(g, _)) = &mut c.skill {
                g.replan = Some(format!("door {name} closed"));
                g.reroutes.push(name);
            }
        }
    }
}
