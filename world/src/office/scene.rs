//! What the office looks like: the walls as rectangles ([`wall_rects`]), room labels, and
//! frames of every body and door.

use super::skills::Skill;
use super::world::OfficeWorld;
use crate::model::{BodyFrame, BodyKind, DoorFrame, Frame, Label, Scene};
use crate::nav::shapes::wall_rects;

impl OfficeWorld {
    pub(crate) fn make_scene(&self) -> Scene {
        let s = self.map.res;
        let walls = wall_rects(&self.map.grid)
            .into_iter()
            .map(|r| {
                let [x0, y0, x1, y1] = r.map(|v| f64::from(v) * s);
                vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
            })
            .collect();
        let labels = self
            .rooms
            .iter()
            .map(|r| Label {
                text: r.name.clone(),
                at: r.rect.centre(),
            })
            .collect();
        Scene {
            kind: "office".into(),
            width: self.map.width_m(),
            height: self.map.height_m(),
            walls,
            lines: Vec::new(),
            labels,
        }
    }

    pub(crate) fn make_frame(&self) -> Frame {
        let mut bodies = Vec::new();
        for (_, c) in self.robots.iter() {
            let [x, y, theta] = c.body.pose();
            let path = match &c.skill {
                Some(Skill::Goto(g, _)) => {
                    let t = &g.tracker;
                    let mut p = vec![[x, y]];
                    p.extend(t.path.iter().skip(t.seg + 1).copied());
                    p
                }
                _ => Vec::new(),
            };
            bodies.push(BodyFrame {
                name: c.name.clone(),
                kind: BodyKind::Robot,
                x,
                y,
                theta,
                radius: self.cfg.robot.radius,
                team: Some(c.team.clone()),
                action: c.skill.as_ref().map(|s| match c.body.drone() {
                    Some(d) => format!("{} at {:.1} m", s.label(), d.z()),
                    None => s.label(),
                }),
                path,
                program: None,
            });
        }
        for (_, p) in self.people.iter() {
            bodies.push(BodyFrame {
                name: p.name.clone(),
                kind: BodyKind::Person,
                x: p.p[0],
                y: p.p[1],
                theta: p.v[1].atan2(p.v[0]),
                radius: self.cfg.people.radius,
                team: None,
                action: None,
                path: Vec::new(),
                program: None,
            });
        }
        for (_, q) in self.parcels.iter() {
            let [x, y] = q.holder.map_or(q.p, |i| {
                let p = self.robot(i).body.pose();
                [p[0], p[1]]
            });
            bodies.push(BodyFrame {
                name: format!("parcel{}", q.request),
                kind: BodyKind::Parcel,
                x,
                y,
                theta: 0.0,
                radius: 0.15,
                team: None,
                action: None,
                path: Vec::new(),
                program: None,
            });
        }
        let doors = self
            .doors
            .iter()
            .map(|(_, d)| {
                let (a, b) = d.axis();
                DoorFrame {
                    name: d.name.clone(),
                    a,
                    b,
                    open: d.open,
                }
            })
            .collect();
        Frame {
            time: self.time,
            bodies,
            doors,
            score: None,
        }
    }
}
