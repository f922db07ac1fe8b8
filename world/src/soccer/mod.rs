//! The soccer world: an 18 x 12 m field, omnidirectional players, a ball and a referee.
//!
//! Our team is the scenario's robots (each runs its own program); the opponents are a
//! built-in scripted team with the same physical limits. Everything a program sees is
//! documented in `docs/worlds.md`, "Soccer".

pub mod ball;
pub mod config;
mod contact;
mod control;
pub mod field;
mod iface;
mod physics;
pub mod player;
mod predict;
pub mod referee;
mod roster;
mod script;
mod sense;
mod shot;
pub mod skill;
mod start;

pub use config::SoccerConfig;

use crate::body::omni::OmniLimits;
use crate::math::Vector2;
use crate::model::{RobotSpec, WorldEvent};
use crate::params::SimParams;
use crate::problem::Problems;
use ball::Ball;
use player::{Player, Side, formation};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use referee::{Mode, Referee};
use roster::Roster;
use sense::Percept;
use skill::BallEvent;

/// How many ball events are kept for reading kick outcomes.
const LOG_KEEP: usize = 256;

/// Counters behind the metrics.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    /// Time our team had the ball (held, or last touched while free), s.
    pub possession_ours: f64,
    /// Time their team had it, s.
    pub possession_theirs: f64,
    /// Passes our team kicked.
    pub passes: u32,
    /// Of those, received by the team mate aimed at.
    pub passes_received: u32,
    /// Robot-robot contacts begun (any two robots).
    pub collisions: u32,
    /// Shots our team kicked.
    pub shots: u32,
}

/// The soccer world. A clone is an independent copy, RNG included (for experiments).
#[derive(Clone)]
pub struct SoccerWorld {
    pub(crate) cfg: SoccerConfig,
    pub(crate) params: SimParams,
    pub(crate) lim: OmniLimits,
    pub(crate) rng: ChaCha8Rng,
    pub(crate) time: f64,
    pub(crate) steps: u64,
    /// Ours first (robot `i` is player `i`), then theirs.
    pub(crate) players: Roster,
    pub(crate) n_ours: usize,
    /// Our team's name (the robots' `team`).
    pub(crate) our_team: String,
    pub(crate) ball: Ball,
    pub(crate) referee: Referee,
    /// The last ball events, with their times.
    pub(crate) log: Vec<(f64, BallEvent)>,
    pub(crate) events: Vec<WorldEvent>,
    pub(crate) percepts: Vec<Percept>,
    pub(crate) stats: Stats,
    /// Which pairs of robots touched in the last step (upper triangle, row-major).
    pub(crate) contacts: Vec<bool>,
}

impl SoccerWorld {
    /// A match about to kick off: our robots at their start poses, the opponents in their
    /// formation, the ball on the centre spot, our kick-off.
    ///
    /// # Errors
    /// Every problem found, each naming its key.
    pub fn new(
        cfg: &SoccerConfig,
        robots: &[RobotSpec],
        params: SimParams,
        seed: u64,
    ) -> Result<SoccerWorld, Problems> {
        let mut p = Problems::default();
        cfg.check(&mut p);
        params.check(&mut p);
        p.into_result()?;
        let mut p = Problems::default();
        start::check_ours(cfg, robots, &mut p);
        p.into_result()?;
        let mut players = our_players(cfg, robots);
        for (k, home) in formation(cfg.opponents, Side::Theirs)
            .into_iter()
            .enumerate()
        {
            let name = format!("opp{}", k + 1);
            let mut p = Player::new(&name, Side::Theirs, home, true);
            p.goalie = k == 0;
            players.push(p);
        }
        let n = players.len();
        let mut w = SoccerWorld {
            lim: cfg.limits(),
            cfg: cfg.clone(),
            params,
            rng: ChaCha8Rng::seed_from_u64(seed),
            time: 0.0,
            steps: 0,
            n_ours: robots.len(),
            our_team: robots[0].team.clone(),
            ball: Ball::at(field::centre()),
            referee: Referee::new(Mode::KickoffOurs),
            log: Vec::new(),
            events: Vec::new(),
            percepts: Vec::new(),
            stats: Stats::default(),
            contacts: vec![false; n * (n.saturating_sub(1)) / 2],
            players: Roster::new(players),
        };
        w.percepts = (0..w.n_ours).map(|i| w.initial_percept(i)).collect();
        w.kickoff(Side::Ours);
        Ok(w)
    }

    /// The counters behind the metrics.
    #[must_use]
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// The score: ours, theirs.
    #[must_use]
    pub fn score(&self) -> [u32; 2] {
        self.referee.score
    }

    /// The referee's mode.
    #[must_use]
    pub fn mode(&self) -> Mode {
        self.referee.mode
    }

    /// The ball: position and velocity.
    #[must_use]
    pub fn ball_state(&self) -> (Vector2, Vector2) {
        (self.ball.pos, self.ball.vel)
    }

    /// Every player's position, heading and velocity, ours first.
    #[must_use]
    pub fn bodies(&self) -> Vec<crate::body::omni::OmniBody> {
        self.players.iter().map(|p| p.body).collect()
    }

    /// The player holding the ball, by index.
    #[must_use]
    pub fn ball_holder(&self) -> Option<usize> {
        self.ball.owner
    }

    /// The last player to touch the ball, by index.
    #[must_use]
    pub fn last_touch(&self) -> Option<usize> {
        self.ball.last_touch
    }

    /// The robots' physical limits.
    #[must_use]
    pub fn limits(&self) -> OmniLimits {
        self.lim
    }

    /// Whether player `i` touched another robot or the scene's edge in the last step
    /// (contacts may stop it faster than its acceleration limit).
    #[must_use]
    pub fn in_contact(&self, i: usize) -> bool {
        self.players[i].in_contact
    }

    /// Puts the ball at `pos` with velocity `vel`, free, touched by no one (for tests and
    /// experiments).
    pub fn place_ball(&mut self, pos: Vector2, vel: Vector2) {
        self.ball = Ball::at(pos);
        self.ball.vel = vel;
    }

    /// Puts player `i` at rest at `pos` heading `theta` (for tests and experiments).
    pub fn place_player(&mut self, i: usize, pos: Vector2, theta: f64) {
        self.players[i].body = crate::body::omni::OmniBody::at(pos.x, pos.y, theta);
    }

    /// Gives the ball to player `i` (for tests and experiments).
    pub fn give_ball(&mut self, i: usize) {
        self.ball.owner = Some(i);
        self.ball.last_touch = Some(i);
        self.ball.pos = self.players[i].ball_spot(self.cfg.robot_radius);
        self.ball.vel = self.players[i].body.vel;
    }

    /// Ends the kick-off or restart at once: play on (for tests and experiments).
    pub fn play_on(&mut self) {
        self.referee.set(Mode::Play, self.time);
    }

    /// Freezes or frees the scripted tactics of player `i` (a frozen player runs only the
    /// skills started for it, like one of ours: for tests and experiments).
    pub fn set_scripted(&mut self, i: usize, scripted: bool) {
        self.players[i].scripted = scripted;
        if !scripted {
            self.players[i].skill = None;
        }
    }

    /// Appends a ball event to the log.
    pub(crate) fn note(&mut self, e: BallEvent) {
        if self.log.len() >= LOG_KEEP {
            self.log.drain(..LOG_KEEP / 2);
        }
        self.log.push((self.time, e));
    }

    /// The ball events strictly after time `t`, in order.
    pub(crate) fn events_after(&self, t: f64) -> Vec<BallEvent> {
        let k = self.log.partition_point(|(s, _)| *s <= t);
        self.log[k..].iter().map(|(_, e)| *e).collect()
    }

    /// The name of team `side`.
    pub(crate) fn team_name(&self, side: Side) -> &str {
        match side {
            Side::Ours => &self.our_team,
            Side::Theirs => &self.cfg.opp_team,
        }
    }

    /// The indices of team `side`.
    pub(crate) fn team(&self, side: Side) -> std::ops::Range<usize> {
        match side {
            Side::Ours => 0..self.n_ours,
            Side::Theirs => self.n_ours..self.players.len(),
        }
    }
}

/// Our players at their starts (checked by [`start::check_ours`]).
fn our_players(cfg: &SoccerConfig, robots: &[RobotSpec]) -> Vec<Player> {
    let mut out: Vec<Player> = Vec::new();
    for (k, r) in robots.iter().enumerate() {
        let pos = Vector2::new(r.start[0], r.start[1]);
        let mut p = Player::new(&r.name, Side::Ours, (pos, r.start[2]), cfg.scripted_ours);
        p.goalie = k == 0;
        out.push(p);
    }
    out
}
