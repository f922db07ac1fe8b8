//! The referee: a goal is scored and a kick-off follows; a ball out gives a restart to the
//! team that did not touch it last; play resumes.

mod soccer_support;

use readylog_world::math::Vector2;
use readylog_world::model::{WVal, WorldEvent, WorldModel};
use readylog_world::soccer::SoccerConfig;
use readylog_world::soccer::referee::Mode;

fn names(ev: &[WorldEvent]) -> Vec<&str> {
    ev.iter().map(|e| e.name.as_str()).collect()
}

#[test]
fn a_goal_is_counted_and_the_other_team_kicks_off() {
    let mut w = soccer_support::world(&SoccerConfig::default(), 3, 1);
    let mut ev = Vec::new();
    w.take_events(&mut ev);
    assert_eq!(names(&ev), ["kickoff"], "the match starts with a kick-off");
    assert_eq!(w.mode(), Mode::KickoffOurs);
    w.play_on();
    w.place_ball(Vector2::new(18.7, 7.3), Vector2::new(3.0, 0.0));
    for _ in 0..50 {
        w.step(0.01);
    }
    assert_eq!(w.score(), [1, 0]);
    ev.clear();
    w.take_events(&mut ev);
    assert_eq!(names(&ev), ["goal_scored", "kickoff"]);
    assert_eq!(ev[0].args, [WVal::Bool(true)]);
    assert_eq!(w.mode(), Mode::KickoffTheirs);
    let (p, _) = w.ball_state();
    assert!(
        (p - Vector2::new(10.0, 7.0)).norm() < 0.5,
        "ball back on the centre spot: {p:?}"
    );
    assert_eq!(w.status(), "blue 1 : 0 red");
    let mut sensed = Vec::new();
    w.sense(0, &mut sensed);
    let mode = sensed.iter().find(|s| s.0 == "mode").unwrap();
    assert_eq!(mode.2, WVal::Sym("kickoff_theirs".into()));
}

#[test]
fn a_ball_over_the_touch_line_is_ours_to_throw_in() {
    let mut w = soccer_support::world(&SoccerConfig::default(), 3, 1);
    w.play_on();
    // Nobody touched it: our restart.
    w.place_ball(Vector2::new(6.0, 1.5), Vector2::new(0.0, -2.0));
    for _ in 0..100 {
        w.step(0.01);
    }
    assert_eq!(w.mode(), Mode::RestartOurs);
    let mut ev = Vec::new();
    w.take_events(&mut ev);
    assert!(names(&ev).contains(&"ball_out"));
    let (p, v) = w.ball_state();
    assert!(
        (p.y - 1.5).abs() < 1e-9 && (p.x - 6.0).abs() < 0.5 && v.norm() < 1e-9,
        "{p:?}"
    );
}

/// In scripted play, every ball out goes to the team that did not touch it last, the ball
/// is placed inside the lines, and play resumes within `restart_time`.
#[test]
fn restarts_in_a_scripted_match_follow_the_last_touch() {
    let mut w = soccer_support::scripted_world(3, 5);
    let mut ev = Vec::new();
    let (mut outs, mut goals) = (0, 0);
    let mut restart_at: Option<f64> = None;
    for _ in 0..60_000 {
        let last = w.last_touch();
        w.step(0.01);
        ev.clear();
        w.take_events(&mut ev);
        for e in &ev {
            if e.name == "ball_out" {
                outs += 1;
                let want = match last {
                    Some(i) if i < 3 => Mode::RestartTheirs,
                    _ => Mode::RestartOurs,
                };
                assert_eq!(w.mode(), want, "restart after a touch by {last:?}");
                let (p, v) = w.ball_state();
                assert!(p.x > 1.0 && p.x < 19.0 && p.y > 1.0 && p.y < 13.0 && v.norm() == 0.0);
                restart_at = Some(w.time());
            }
            goals += u32::from(e.name == "goal_scored");
        }
        if let Some(t) = restart_at {
            if w.mode() == Mode::Play {
                assert!(
                    w.time() - t <= 5.0 + 0.011,
                    "play resumed after {}",
                    w.time() - t
                );
                restart_at = None;
            }
        }
    }
    assert!(outs >= 3, "only {outs} balls out in ten minutes");
    let [f, a] = w.score();
    assert_eq!(goals, f + a);
}
