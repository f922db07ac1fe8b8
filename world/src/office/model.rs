//! The office world as a [`WorldModel`]: its signature, skills, sensing, functions and
//! metrics, exactly as `docs/worlds.md` (section Office) lists them.

use super::world::{OfficeWorld, RequestEnd};
use crate::model::{Frame, Scene, Sig, SkillDone, WVal, WorldEvent, WorldModel, WorldSignature};

/// The skills' outcomes (besides `halted`).
const NAV: &[&str] = &["arrived", "blocked", "stuck", "timeout"];

/// The value `path_cost` and `travel_time` report when no route exists.
pub(crate) const NO_ROUTE: f64 = 1e6;

impl OfficeWorld {
    fn room_arg(&self, f: &str, v: &WVal) -> Result<usize, String> {
        let name = v
            .as_sym()
            .ok_or_else(|| format!("`{f}` needs a Room, got {v:?}"))?;
        self.rooms
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| format!("`{f}`: unknown room `{name}`"))
    }

    fn two_rooms(&self, f: &str, args: &[WVal]) -> Result<(usize, usize), String> {
        if args.len() != 2 {
            return Err(format!("`{f}` takes 2 arguments, got {}", args.len()));
        }
        Ok((self.room_arg(f, &args[0])?, self.room_arg(f, &args[1])?))
    }

    /// The served requests' latencies (s), in request order.
    fn latencies(&self) -> Vec<f64> {
        self.requests
            .iter()
            .filter_map(|q| match q.end {
                Some(RequestEnd::Served(t)) => Some(t - q.at),
                _ => None,
            })
            .collect()
    }

    /// Whether every request that will ever come has come.
    fn all_requests_made(&self) -> bool {
        let max = self.cfg.requests.max as usize;
        let poisson = self.cfg.people.count > 0 && self.cfg.people.request_rate > 0.0;
        self.requests.len() >= max || (self.next_scheduled >= self.scheduled.len() && !poisson)
    }
}

/// The `q` quantile of `xs` by the nearest-rank method (0 when empty).
fn quantile(xs: &[f64], q: f64) -> f64 {
    if xs.is_empty() {
        return 0.0;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let rank = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len());
    v[rank - 1]
}

impl WorldModel for OfficeWorld {
    fn signature(&self) -> WorldSignature {
        let robots = self
            .robot_ids
            .iter()
            .map(|&h| self.robots.get(h).expect("live").name.clone());
        let doors = (0..self.door_ids.len()).map(|i| self.door(i).name.clone());
        WorldSignature {
            domains: vec![
                ("Robot".into(), robots.collect()),
                (
                    "Room".into(),
                    self.rooms.iter().map(|r| r.name.clone()).collect(),
                ),
                ("Door".into(), doors.collect()),
            ],
            actions: vec![
                Sig::new("goto", &["Room"], None, NAV),
                Sig::new("goto_pose", &["pose"], None, NAV),
                Sig::new("turn_to", &["real"], None, &["done"]),
                Sig::new("grab", &["int"], None, &["got", "missed"]),
                Sig::new("drop", &["int"], None, &["delivered", "wrong_room"]),
                Sig::new("open_door", &["Door"], None, &["opened", "failed"]),
                Sig::new("wait", &["real"], None, &["done"]),
                Sig::new("give_up", &["int", "text"], None, &["done"]),
            ],
            sensed: vec![
                Sig::new("pose", &[], Some("pose"), &[]),
                Sig::new("here", &[], Some("Room"), &[]),
                Sig::new("carrying", &[], Some("int?"), &[]),
                Sig::new("door_open", &["Door"], Some("bool"), &[]),
                Sig::new("obstacle_near", &[], Some("bool"), &[]),
                Sig::new("min_range", &[], Some("real"), &[]),
            ],
            functions: vec![
                Sig::new("path_cost", &["Room", "Room"], Some("real"), &[]),
                Sig::new("travel_time", &["Room", "Room"], Some("real"), &[]),
                Sig::new("door_open_prob", &["Room", "Room"], Some("real"), &[]),
                Sig::new("grasp_prob", &[], Some("real"), &[]),
            ],
            exogenous: vec![
                Sig::new("request", &["int", "Room", "Room"], None, &[]),
                Sig::new("door_closed", &["Door"], None, &[]),
                Sig::new("door_opened", &["Door"], None, &[]),
            ],
        }
    }

    fn robot_names(&self) -> Vec<String> {
        (0..self.robot_ids.len())
            .map(|i| self.robot(i).name.clone())
            .collect()
    }

    fn start(&mut self, robot: usize, action: &str, args: &[WVal]) -> Result<(), String> {
        if robot >= self.robot_ids.len() {
            return Err(format!("no robot number {robot}"));
        }
        let skill = self.make_skill(action, args)?;
        let c = self.robot_mut(robot);
        c.skill = Some(skill);
        c.done = None;
        c.cmd = (0.0, 0.0);
        Ok(())
    }

    fn halt(&mut self, robot: usize) {
        if robot < self.robot_ids.len() {
            let c = self.robot_mut(robot);
            c.skill = None;
            c.cmd = (0.0, 0.0);
        }
    }

    fn step(&mut self, dt: f64) {
        self.advance(dt);
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn take_done(&mut self, robot: usize) -> Option<SkillDone> {
        (robot < self.robot_ids.len())
            .then(|| self.robot_mut(robot).done.take())
            .flatten()
    }

    fn sense(&self, robot: usize, out: &mut Vec<(String, Vec<WVal>, WVal)>) {
        if robot >= self.robot_ids.len() {
            return;
        }
        let c = self.robot(robot);
        let [x, y, th] = c.sensed;
        out.push(("pose".into(), vec![], WVal::Pose(x, y, th)));
        out.push((
            "here".into(),
            vec![],
            WVal::Sym(self.rooms[c.here].name.clone()),
        ));
        let carrying = c.carrying.map_or(WVal::None, |r| WVal::Int(i64::from(r)));
        out.push(("carrying".into(), vec![], carrying));
        for d in 0..self.door_ids.len() {
            let open = c.belief & (1 << d) == 0;
            let name = WVal::Sym(self.door(d).name.clone());
            out.push(("door_open".into(), vec![name], WVal::Bool(open)));
        }
        let near = c.min_range < self.cfg.laser.near;
        out.push(("obstacle_near".into(), vec![], WVal::Bool(near)));
        out.push(("min_range".into(), vec![], WVal::Real(c.min_range)));
    }

    fn take_events(&mut self, out: &mut Vec<WorldEvent>) {
        out.append(&mut self.events);
    }

    fn call(&self, robot: usize, name: &str, args: &[WVal]) -> Result<WVal, String> {
        let belief = self
            .robot_ids
            .get(robot)
            .map_or(0, |_| self.robot(robot).belief);
        match name {
            "path_cost" | "travel_time" => {
                let (a, b) = self.two_rooms(name, args)?;
                let m = self.route_cost(belief, a, b);
                let m = if m.is_finite() { m } else { NO_ROUTE };
                Ok(WVal::Real(if name == "path_cost" || m >= NO_ROUTE {
                    m
                } else {
                    m / self.cfg.nav.cruise_speed
                }))
            }
            "door_open_prob" => {
                let (a, b) = self.two_rooms(name, args)?;
                Ok(WVal::Real(self.route_open_prob(belief, a, b)))
            }
            "grasp_prob" => {
                if !args.is_empty() {
                    return Err("`grasp_prob` takes no arguments".into());
                }
                Ok(WVal::Real(self.cfg.grasp_success))
            }
            _ => Err(format!("the office world has no function `{name}`")),
        }
    }

    fn scene(&self) -> Scene {
        self.make_scene()
    }

    fn frame(&self) -> Frame {
        self.make_frame()
    }

    fn metrics(&self) -> Vec<(String, f64)> {
        let n = self.requests.len() as f64;
        let lat = self.latencies();
        let served = lat.len() as f64;
        let mean = if lat.is_empty() {
            0.0
        } else {
            lat.iter().sum::<f64>() / served
        };
        let k = &self.counters;
        [
            ("requests", n),
            ("served", served),
            ("served_ratio", if n > 0.0 { served / n } else { 0.0 }),
            ("latency_mean", mean),
            ("latency_p95", quantile(&lat, 0.95)),
            ("distance", k.distance),
            ("collisions", k.collisions as f64),
            ("failures", k.failures as f64),
            ("reroutes", k.reroutes as f64),
        ]
        .into_iter()
        .map(|(a, b)| (a.to_string(), b))
        .collect()
    }

    fn status(&self) -> String {
        let served = self.latencies().len();
        format!("served {served}/{}", self.requests.len())
    }

    fn finished(&self) -> bool {
        self.all_requests_made() && self.requests.iter().all(|q| q.end.is_some())
    }
}

#[cfg(test)]
mod tests {
    use super::quantile;

    #[test]
    fn nearest_rank_quantile() {
        let xs = [5.0, 1.0, 3.0, 2.0, 4.0];
        assert_eq!(quantile(&xs, 0.95), 5.0);
        assert_eq!(quantile(&xs, 0.5), 3.0);
        assert_eq!(quantile(&[], 0.5), 0.0);
    }
}
