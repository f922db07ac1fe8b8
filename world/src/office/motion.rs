//! Moving a courier one physics step: the body proposes where it would be, a contact there
//! ([`super::contact`]) stops it where it is and counts once, else it moves.

use super::body::Body;
use super::contact::Touch;
use super::skills::Skill;
use super::world::OfficeWorld;

impl OfficeWorld {
    /// Moves robot `i` by one step of `dt`, whatever its body.
    pub(super) fn move_robot(&mut self, i: usize, dt: f64) {
        if matches!(self.robot(i).skill, Some(Skill::Goto(..))) {
            self.count_margin(i);
        }
        let mut next = self.robot(i).body;
        match &mut next {
            Body::Ground(b) => {
                let (v, om) = self.robot(i).cmd;
                let m = b.propose(v, om, dt, &mut self.rng);
                b.commit(m);
            }
            Body::Air(d) => d.step(&self.cfg.drone, dt, &mut self.rng),
        }
        let [x, y, _] = next.pose();
        let ext = next.extent(self.cfg.robot.height);
        let touch = self.touch_at(i, [x, y], ext);
        let c = self.robot_mut(i);
        if let Some(t) = touch {
            match &mut c.body {
                Body::Ground(b) => b.stop(),
                Body::Air(d) => d.stop(),
            }
            let first = !c.in_contact;
            c.in_contact = true;
            if first {
                self.counters.collisions += 1;
                if t == Touch::Wall {
                    self.counters.wall_collisions += 1;
                }
            }
            return;
        }
        let [ox, oy, _] = c.body.pose();
        c.body = next;
        c.in_contact = false;
        self.counters.distance += (x - ox).hypot(y - oy);
        if let Some(room) = self.room_at(x, y) {
            self.robot_mut(i).here = room;
        }
    }
}
