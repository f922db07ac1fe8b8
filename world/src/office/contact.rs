//! Contacts of a courier's footprint disc, by parry queries: with the walls and closed doors
//! (the floor's [`crate::nav::shapes::WallShapes`], full height), and with people and other
//! robots whose altitudes overlap its own (a drone passes over what is lower than it). A
//! contact stops the robot where it is; the step counts it once in `collisions`.

use super::body::overlap;
use super::world::OfficeWorld;
use crate::nav::shapes::contact_disc_disc;

/// What a robot's disc would touch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Touch {
    /// A wall, a closed door or the map's edge.
    Wall,
    /// A person.
    Person,
    /// Another robot.
    Robot,
}

impl OfficeWorld {
    /// The altitudes robot `j` occupies.
    pub(crate) fn extent(&self, j: usize) -> [f64; 2] {
        self.robot(j).body.extent(self.cfg.robot.height)
    }

    /// What robot `i`'s footprint would touch if it stood at `p` occupying altitudes `ext`:
    /// walls first (they are full height), then people, then robots at overlapping altitudes.
    pub(crate) fn touch_at(&self, i: usize, p: [f64; 2], ext: [f64; 2]) -> Option<Touch> {
        let r = self.cfg.robot.radius;
        if self.map.disc_hits(p[0], p[1], r, &self.closed_rects()) {
            return Some(Touch::Wall);
        }
        let me = [p[0], p[1], r];
        let pr = self.cfg.people.radius;
        if overlap(ext, [0.0, self.cfg.people.height])
            && self
                .people
                .iter()
                .any(|(_, q)| contact_disc_disc(me, [q.p[0], q.p[1], pr]).is_some())
        {
            return Some(Touch::Person);
        }
        let robot = (0..self.robot_ids.len()).any(|j| {
            let o = self.robot(j).body.pose();
            j != i
                && overlap(ext, self.extent(j))
                && contact_disc_disc(me, [o[0], o[1], r]).is_some()
        });
        robot.then_some(Touch::Robot)
    }

    /// Counts a navigating step of robot `i`, and whether it is within the safety margin of
    /// a walking person (a drone flying at least the margin above people keeps it).
    pub(crate) fn count_margin(&mut self, i: usize) {
        self.counters.nav_steps += 1;
        let [cx, cy, _] = self.robot(i).body.pose();
        let margin = self.cfg.nav.safety_margin;
        if self.extent(i)[0] - self.cfg.people.height >= margin {
            return;
        }
        let gap = self.cfg.robot.radius + self.cfg.people.radius + margin;
        if self
            .people
            .iter()
            .any(|(_, p)| (p.p[0] - cx).hypot(p.p[1] - cy) < gap)
        {
            self.counters.margin_violations += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::RobotSpec;
    use crate::office::OfficeConfig;
    use crate::params::SimParams;
    use std::path::PathBuf;

    fn world(starts: &[[f64; 3]], people: usize) -> OfficeWorld {
        let text = format!(
            "map = \"office.map\"\nlayout = \"office_rooms.toml\"\n\
             [people]\ncount = {people}\n[robot.wheels]\nnoise = 0.0\n"
        );
        let cfg: OfficeConfig = toml::from_str(&text).unwrap();
        let robots: Vec<RobotSpec> = starts
            .iter()
            .enumerate()
            .map(|(i, &start)| RobotSpec {
                name: format!("r{i}"),
                model: "diff_drive".into(),
                start,
                team: "blue".into(),
                program: "courier.rlg".into(),
                proc: "main".into(),
            })
            .collect();
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../programs/delivery");
        OfficeWorld::new(&cfg, &robots, &dir, SimParams::default(), 1).unwrap()
    }

    /// Drives robot 0 straight ahead at 0.5 m/s (no controller) for `steps` steps.
    fn ram(w: &mut OfficeWorld, steps: usize) {
        for _ in 0..steps {
            w.robot_mut(0).cmd = (0.5, 0.0);
            w.move_robot(0, 0.01);
        }
    }

    #[test]
    fn a_robot_driven_into_a_wall_stops_at_it_and_counts_one_contact() {
        // The shelf along the mailroom's west wall has its face at x = 3.2.
        let mut w = world(&[[4.0, 10.0, std::f64::consts::PI]], 0);
        ram(&mut w, 400);
        let [x, _, _] = w.robot_pose(0);
        assert!(x - 0.25 >= 3.2 && x - 0.25 < 3.22, "{x}");
        assert_eq!(w.robot_wheels(0), [0.0, 0.0]);
        assert_eq!(w.counters().collisions, 1, "one contact, held");
        assert_eq!(w.counters().wall_collisions, 1);
        // The contact is parry's: the disc one step further would overlap the wall.
        let k = w
            .map
            .disc_contact(x - 0.01, 10.0, 0.25, &[])
            .expect("contact");
        assert!(k.dist < 0.0 && k.normal1.x < -0.99, "{k:?}");
    }

    #[test]
    fn a_closed_door_is_a_wall() {
        // d_mailroom_s spans y 7.0-7.2 below the mailroom; the robot drives south into it.
        let mut w = world(&[[6.4, 8.0, -std::f64::consts::FRAC_PI_2]], 0);
        w.set_door_open("d_mailroom_s", false).unwrap();
        ram(&mut w, 400);
        let y = w.robot_pose(0)[1];
        assert!(y - 0.25 >= 7.2 && y - 0.25 < 7.22, "{y}");
        assert_eq!(w.counters().wall_collisions, 1);
    }

    #[test]
    fn robots_and_people_are_discs_that_stop_a_robot() {
        let mut w = world(&[[5.0, 10.0, 0.0], [6.0, 10.0, 0.0]], 0);
        ram(&mut w, 300);
        let gap = w.robot_pose(1)[0] - w.robot_pose(0)[0];
        assert!((0.5..0.52).contains(&gap), "{gap}");
        assert_eq!(w.counters().collisions, 1);
        assert_eq!(w.counters().wall_collisions, 0);
        assert_eq!(w.touch_at(0, [5.6, 10.0], [0.0, 0.5]), Some(Touch::Robot));

        let mut w = world(&[[5.0, 10.0, 0.0]], 1);
        let h = w.people.iter().next().map(|(h, _)| h).unwrap();
        w.people.get_mut(h).unwrap().p = [6.0, 10.0];
        ram(&mut w, 300);
        let gap = 6.0 - w.robot_pose(0)[0];
        assert!((0.5..0.52).contains(&gap), "{gap}");
        assert_eq!(w.counters().collisions, 1);
        assert_eq!(w.touch_at(0, [5.6, 10.0], [0.0, 0.5]), Some(Touch::Person));
    }
}
