//! What the office looks like: the walls as rectangles (blocked cells merged row by row,
//! then equal runs merged down the rows), room labels, and frames of every body and door.

use super::skills::Skill;
use super::world::OfficeWorld;
use crate::model::{BodyFrame, BodyKind, DoorFrame, Frame, Label, Scene};
use crate::nav::floor::FloorMap;

/// The blocked cells of the floor as rectangles `[x0, y0, x1, y1]` in cells: maximal runs of
/// each row, a run extended upwards while the next row has the same run.
#[must_use]
pub fn wall_rects(map: &FloorMap) -> Vec<[u32; 4]> {
    let g = &map.grid;
    let mut open: Vec<[u32; 4]> = Vec::new();
    let mut done = Vec::new();
    for y in 0..g.height() {
        let mut runs = Vec::new();
        let mut x = 0;
        while x < g.width() {
            if g.is_free((x, y)) {
                x += 1;
                continue;
            }
            let x0 = x;
            while x < g.width() && !g.is_free((x, y)) {
                x += 1;
            }
            runs.push((x0, x));
        }
        let mut next = Vec::new();
        for r in open.drain(..) {
            if let Some(i) = runs.iter().position(|&(a, b)| a == r[0] && b == r[2]) {
                runs.remove(i);
                next.push([r[0], r[1], r[2], y + 1]);
            } else {
                done.push(r);
            }
        }
        next.extend(runs.into_iter().map(|(a, b)| [a, y, b, y + 1]));
        open = next;
    }
    done.extend(open);
    done.sort_unstable_by_key(|r| (r[1], r[0]));
    done
}

impl OfficeWorld {
    pub(crate) fn make_scene(&self) -> Scene {
        let s = self.map.res;
        let walls = wall_rects(&self.map)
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
            let [x, y, theta] = c.body.pose;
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
                action: c.skill.as_ref().map(Skill::label),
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
                let p = self.robot(i).body.pose;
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

#[cfg(test)]
mod tests {
    use super::*;
    use readylog_planner::grid::Grid;

    #[test]
    fn wall_rects_cover_exactly_the_blocked_cells() {
        let g = Grid::from_fn(12, 9, |x, y| {
            !(x == 0 || y == 0 || (x == 5 && y < 6) || (x > 7 && y == 4))
        });
        let map = FloorMap::new(g.clone(), 0.5);
        let rects = wall_rects(&map);
        let mut count = 0;
        for y in 0..9 {
            for x in 0..12 {
                let n = rects
                    .iter()
                    .filter(|r| x >= r[0] && x < r[2] && y >= r[1] && y < r[3])
                    .count();
                assert_eq!(n, usize::from(!g.is_free((x, y))), "{x},{y}");
                count += n;
            }
        }
        assert!(rects.len() < count);
    }
}
