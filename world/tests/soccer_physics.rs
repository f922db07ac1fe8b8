//! Physics against known answers: limits are never exceeded, the ball follows the friction
//! law, kicks have the configured noise, a shot's frequency of goals matches `shoot_prob`.

mod soccer_support;

use readylog_world::math::Vector2;
use readylog_world::model::{WVal, WorldModel};
use readylog_world::soccer::SoccerConfig;
use readylog_world::soccer::SoccerWorld;

#[test]
fn no_robot_exceeds_its_limits_in_a_five_a_side_match() {
    let mut w = soccer_support::scripted_world(5, 3);
    let lim = w.limits();
    let dt = 0.01;
    let mut prev = w.bodies();
    let mut score = w.score();
    for _ in 0..12_000 {
        w.step(dt);
        let now = w.bodies();
        let kickoff = w.score() != score;
        score = w.score();
        for (i, (a, b)) in prev.iter().zip(&now).enumerate() {
            assert!(
                b.vel.norm() <= lim.max_speed + 1e-9,
                "speed {}",
                b.vel.norm()
            );
            assert!(b.omega.abs() <= lim.max_turn_rate + 1e-9);
            if !w.in_contact(i) && !kickoff {
                let dv = (b.vel - a.vel).norm();
                assert!(
                    dv <= lim.max_accel * dt + 1e-9,
                    "player {i} accelerated {dv}"
                );
                assert!((b.omega - a.omega).abs() <= lim.max_turn_accel * dt + 1e-9);
            }
            assert!(b.pos.x >= 0.0 && b.pos.x <= 20.0 && b.pos.y >= 0.0 && b.pos.y <= 14.0);
        }
        prev = now;
    }
    assert!(w.stats().collisions > 0, "ten robots never touched");
}

/// A world whose players all stand still (none scripted), the ball free.
fn still_world(cfg: &SoccerConfig, seed: u64) -> SoccerWorld {
    let mut w = soccer_support::world(cfg, 3, seed);
    for j in 3..3 + cfg.opponents {
        w.set_scripted(j, false);
    }
    w.play_on();
    w
}

#[test]
fn the_ball_slows_by_the_friction_law() {
    let cfg = SoccerConfig::default();
    let mut w = still_world(&cfg, 1);
    let (x0, v0) = (Vector2::new(9.0, 2.0), 2.0);
    w.place_ball(x0, Vector2::new(v0, 0.0));
    let a = cfg.ball_decel;
    for k in 1..=600 {
        w.step(0.01);
        let t = f64::from(k) * 0.01;
        let (p, v) = w.ball_state();
        let stop = v0 / a;
        let (want_v, want_x) = if t < stop {
            (v0 - a * t, v0 * t - 0.5 * a * t * t)
        } else {
            (0.0, v0 * v0 / (2.0 * a))
        };
        assert!((v.x - want_v).abs() < 1e-9, "t={t}: v {} != {want_v}", v.x);
        assert!(
            (p.x - x0.x - want_x).abs() < 1e-9,
            "t={t}: x {} != {want_x}",
            p.x - x0.x
        );
        assert_eq!(v.y, 0.0);
    }
    // 2 m/s at 0.5 m/s² rolls 4 m in 4 s.
    assert!((w.ball_state().0.x - 13.0).abs() < 1e-9);
}

/// Our robot 1 at (5, 7) facing +x holding the ball, robot 2 at (10, 7), the goalie out of
/// the way, opponents `opponents` frozen in the far corners.
fn kick_world(cfg: &SoccerConfig, seed: u64) -> SoccerWorld {
    let mut w = still_world(cfg, seed);
    w.place_player(0, Vector2::new(3.0, 12.5), 0.0);
    w.place_player(1, Vector2::new(5.0, 7.0), 0.0);
    w.place_player(2, Vector2::new(10.0, 7.0), std::f64::consts::PI);
    for (k, j) in (3..3 + cfg.opponents).enumerate() {
        let y = if k % 2 == 0 { 0.5 } else { 13.5 };
        w.place_player(j, Vector2::new(19.5, y), 0.0);
    }
    w.give_ball(1);
    w
}

fn mean_sd(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    let v = xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, v.sqrt())
}

#[test]
fn kicks_have_the_configured_direction_and_power_noise() {
    let cfg = SoccerConfig {
        opponents: 0,
        kick_dir_sigma: 0.08,
        kick_power_sigma: 0.1,
        motion_noise: 0.0,
        ..SoccerConfig::default()
    };
    let (mut dirs, mut ratios) = (Vec::new(), Vec::new());
    for seed in 1..=400 {
        let mut w = kick_world(&cfg, seed);
        let spot = w.ball_state().0;
        // The pass speed that arrives with pass_arrive_speed at the receiver.
        let d = (Vector2::new(10.0, 7.0) - spot).norm();
        let want = (cfg.pass_arrive_speed.powi(2) + 2.0 * cfg.ball_decel * d).sqrt();
        w.start(1, "pass_to", &[WVal::Sym("attacker".into())])
            .unwrap();
        while w.ball_holder() == Some(1) {
            w.step(0.01);
        }
        let (_, v) = w.ball_state();
        dirs.push(v.y.atan2(v.x));
        ratios.push(v.norm() / want);
    }
    let (md, sd) = mean_sd(&dirs);
    let (mr, sr) = mean_sd(&ratios);
    // n = 400: the mean within 3 standard errors, the deviation within 15%.
    assert!(md.abs() < 3.0 * 0.08 / 20.0, "direction mean {md}");
    assert!((sd / 0.08 - 1.0).abs() < 0.15, "direction sd {sd}");
    assert!(
        (mr - 1.0).abs() < 3.0 * 0.1 / 20.0 + 0.01,
        "power mean {mr}"
    );
    assert!((sr / 0.1 - 1.0).abs() < 0.15, "power sd {sr}");
}

#[test]
fn goals_from_a_free_shot_come_as_often_as_shoot_prob_says() {
    let cfg = SoccerConfig {
        opponents: 0,
        kick_dir_sigma: 0.12,
        ..SoccerConfig::default()
    };
    let n: u32 = 300;
    let mut goals = 0;
    let mut pred = 0.0;
    for seed in 1..=u64::from(n) {
        let mut w = kick_world(&cfg, seed);
        w.place_player(2, Vector2::new(10.0, 1.5), 0.0);
        pred += w.call(1, "shoot_prob", &[]).unwrap().as_f64().unwrap();
        w.start(1, "shoot", &[]).unwrap();
        let outcome = loop {
            w.step(0.01);
            if let Some(d) = w.take_done(1) {
                break d.outcome;
            }
        };
        assert!(outcome == "goal" || outcome == "missed", "{outcome}");
        goals += u32::from(outcome == "goal");
    }
    let p = pred / f64::from(n);
    let f = f64::from(goals) / f64::from(n);
    let se = (p * (1.0 - p) / f64::from(n)).sqrt();
    // About 14 m with 0.12 rad of noise: roughly two shots in five go in.
    assert!(p > 0.25 && p < 0.6, "shoot_prob {p}");
    assert!((p - f).abs() < 3.0 * se, "shoot_prob {p}, goals {f}");
}
