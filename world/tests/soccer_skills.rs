//! Each skill started through `WorldModel::start` ends with a documented outcome, and does
//! what it says.

mod soccer_support;

use readylog_world::math::Vector2;
use readylog_world::model::{SkillDone, WVal, WorldModel};
use readylog_world::soccer::{SoccerConfig, SoccerWorld};

/// Ours at their kick-off poses, the opponents frozen in the far corners (or at `opp`),
/// open play.
fn quiet(opponents: usize) -> SoccerWorld {
    quiet_with(SoccerConfig {
        opponents,
        ..SoccerConfig::default()
    })
}

/// [`quiet`] with a configuration of its own.
fn quiet_with(cfg: SoccerConfig) -> SoccerWorld {
    let opponents = cfg.opponents;
    let mut w = soccer_support::world(&cfg, 3, 1);
    for (k, j) in (3..3 + opponents).enumerate() {
        w.set_scripted(j, false);
        let y = if k % 2 == 0 { 0.5 } else { 13.5 };
        w.place_player(j, Vector2::new(19.5, y), 0.0);
    }
    w.play_on();
    w
}

/// Runs robot `i`'s skill to its end (at most `secs`), checking the outcome is declared.
fn finish(w: &mut SoccerWorld, i: usize, action: &str, args: &[WVal], secs: f64) -> SkillDone {
    w.start(i, action, args).unwrap();
    let sig = w.signature();
    let declared = &sig
        .actions
        .iter()
        .find(|a| a.name == action)
        .unwrap()
        .outcomes;
    for _ in 0..(secs / 0.01) as usize {
        w.step(0.01);
        if let Some(d) = w.take_done(i) {
            assert!(
                declared.contains(&d.outcome),
                "{action}: undeclared {}",
                d.outcome
            );
            return d;
        }
    }
    panic!("{action} did not end in {secs} s");
}

fn sensed(w: &SoccerWorld, i: usize, name: &str) -> WVal {
    let mut out = Vec::new();
    w.sense(i, &mut out);
    out.into_iter().find(|s| s.0 == name).unwrap().2
}

#[test]
fn goto_pose_and_turn_to_arrive() {
    let mut w = quiet(3);
    w.start(1, "goto_pose", &[WVal::Pose(6.0, 3.0, 1.0)])
        .unwrap();
    w.step(0.01);
    let f = w.frame();
    assert_eq!(
        f.bodies[1].action.as_deref(),
        Some("goto_pose(6.00, 3.00, 1.00)")
    );
    assert_eq!(f.bodies[1].path.last(), Some(&[6.0, 3.0]));
    assert_eq!(f.bodies.last().unwrap().name, "ball");
    assert_eq!(f.score, Some([0, 0]));
    let d = finish(&mut w, 1, "goto_pose", &[WVal::Pose(6.0, 3.0, 1.0)], 20.0);
    assert_eq!(d.outcome, "arrived");
    let b = w.bodies()[1];
    assert!((b.pos - Vector2::new(6.0, 3.0)).norm() < 0.1 && (b.theta - 1.0).abs() < 0.1);
    let d = finish(&mut w, 1, "turn_to", &[WVal::Real(-2.0)], 10.0);
    assert_eq!(d.outcome, "done");
    assert!((w.bodies()[1].theta + 2.0).abs() < 0.06);
}

#[test]
fn intercept_then_dribble_then_pass_is_received() {
    // No unchallenged loss of the ball: the pass is meant to be kicked (with 0.05 per
    // second the aim loses it now and then, depending on the draws).
    let mut w = quiet_with(SoccerConfig {
        opponents: 3,
        dribble_loss_rate: 0.0,
        ..SoccerConfig::default()
    });
    w.place_ball(Vector2::new(9.0, 4.0), Vector2::new(-1.0, 0.5));
    assert_eq!(
        finish(&mut w, 2, "intercept_ball", &[], 15.0).outcome,
        "got"
    );
    assert_eq!(sensed(&w, 2, "has_ball"), WVal::Bool(true));
    assert_eq!(sensed(&w, 2, "we_have_ball"), WVal::Bool(true));
    assert_eq!(sensed(&w, 2, "ball_owner"), WVal::Sym("attacker".into()));
    let to = [WVal::Vec2(11.0, 6.0)];
    assert_eq!(
        finish(&mut w, 2, "dribble_to", &to, 15.0).outcome,
        "arrived"
    );
    assert!(w.ball_holder() == Some(2));
    let p = w
        .call(2, "pass_prob", &[WVal::Sym("defender".into())])
        .unwrap();
    assert!(p.as_f64().unwrap() > 0.8, "{p:?}");
    let d = finish(&mut w, 2, "pass_to", &[WVal::Sym("defender".into())], 15.0);
    assert_eq!(d.outcome, "received");
    assert_eq!(w.ball_holder(), Some(1));
    let m = w.metrics();
    assert_eq!(
        (m[3].1, m[4].1),
        (1.0, 1.0),
        "passes and pass_success: {m:?}"
    );
}

#[test]
fn a_pass_into_an_opponent_is_intercepted() {
    let mut w = quiet(3);
    w.place_player(1, Vector2::new(5.0, 7.0), 0.0);
    w.place_player(2, Vector2::new(11.0, 7.0), std::f64::consts::PI);
    // opp2 stands in the lane, facing the passer.
    w.place_player(4, Vector2::new(8.0, 7.0), std::f64::consts::PI);
    w.give_ball(1);
    let p = w
        .call(1, "pass_prob", &[WVal::Sym("attacker".into())])
        .unwrap();
    // The model keeps a quarter for an interceptor who fails (`PASS_STOP`, fitted over
    // many passes); here the opponent stands in the lane and does stop it.
    assert!(p.as_f64().unwrap() < 0.3, "{p:?}");
    let d = finish(&mut w, 1, "pass_to", &[WVal::Sym("attacker".into())], 15.0);
    assert_eq!(d.outcome, "intercepted");
}

#[test]
fn a_free_shot_from_close_in_is_a_goal() {
    let mut w = quiet(0);
    w.place_player(2, Vector2::new(15.0, 7.5), 0.3);
    w.give_ball(2);
    let p = w.call(2, "shoot_prob", &[]).unwrap().as_f64().unwrap();
    assert!(p > 0.9, "{p}");
    assert_eq!(finish(&mut w, 2, "shoot", &[], 10.0).outcome, "goal");
    assert_eq!(w.score(), [1, 0]);
    let mut ev = Vec::new();
    w.take_events(&mut ev);
    assert!(
        ev.iter()
            .any(|e| e.name == "goal_scored" && e.args == [WVal::Bool(true)])
    );
}

#[test]
fn a_keeper_in_the_goal_lowers_shoot_prob() {
    let prob = |keeper: bool| {
        let mut w = quiet(1);
        w.place_player(2, Vector2::new(13.0, 7.0), 0.0);
        let y = if keeper { 7.0 } else { 0.5 };
        w.place_player(3, Vector2::new(18.6, y), std::f64::consts::PI);
        w.give_ball(2);
        w.call(2, "shoot_prob", &[]).unwrap().as_f64().unwrap()
    };
    let (with, without) = (prob(true), prob(false));
    assert!(with < without - 0.1, "keeper {with}, none {without}");
}

#[test]
fn timed_skills_end_done_and_stand_where_they_should() {
    let mut w = quiet(3);
    w.place_ball(Vector2::new(6.0, 9.0), Vector2::zeros());
    let t0 = w.time();
    assert_eq!(
        finish(&mut w, 1, "wait", &[WVal::Real(1.5)], 5.0).outcome,
        "done"
    );
    assert!((w.time() - t0 - 1.5).abs() < 0.02);
    assert_eq!(
        finish(&mut w, 0, "block_goal", &[WVal::Real(3.0)], 5.0).outcome,
        "done"
    );
    let g = w.bodies()[0].pos;
    assert!(
        (g.x - 1.4).abs() < 0.1 && (g.y - 7.0).abs() < 0.95,
        "goalie at {g:?}"
    );
    assert!(g.y > 7.0, "the goalie leans towards the ball: {g:?}");
    w.place_player(4, Vector2::new(7.0, 4.0), 0.0);
    let d = finish(
        &mut w,
        1,
        "guard",
        &[WVal::Sym("opp2".into()), WVal::Real(4.0)],
        6.0,
    );
    assert_eq!(d.outcome, "done");
    let gd = w.bodies()[1].pos;
    let want =
        Vector2::new(7.0, 4.0) + (Vector2::new(1.0, 7.0) - Vector2::new(7.0, 4.0)).normalize();
    assert!((gd - want).norm() < 0.2, "guard at {gd:?}, want {want:?}");
}

#[test]
fn bad_calls_are_refused_and_halt_silences_a_skill() {
    let mut w = quiet(3);
    assert!(w.start(1, "fly", &[]).unwrap_err().contains("fly"));
    assert!(w.start(1, "wait", &[]).unwrap_err().contains("1 argument"));
    assert!(
        w.start(1, "pass_to", &[WVal::Sym("nobody".into())])
            .unwrap_err()
            .contains("nobody")
    );
    assert!(
        w.start(1, "pass_to", &[WVal::Sym("defender".into())])
            .unwrap_err()
            .contains("team mate")
    );
    assert!(
        w.start(1, "pass_to", &[WVal::Sym("opp2".into())])
            .unwrap_err()
            .contains("team mate")
    );
    assert!(w.call(1, "pass_prob", &[WVal::Int(3)]).is_err());
    assert!(
        w.call(1, "no_such_fn", &[])
            .unwrap_err()
            .contains("no_such_fn")
    );
    w.start(1, "wait", &[WVal::Real(0.5)]).unwrap();
    w.halt(1);
    for _ in 0..100 {
        w.step(0.01);
    }
    assert!(w.take_done(1).is_none());
    let cfg = SoccerConfig {
        scripted_ours: true,
        ..SoccerConfig::default()
    };
    let mut s = soccer_support::world(&cfg, 3, 1);
    assert!(
        s.start(0, "wait", &[WVal::Real(1.0)])
            .unwrap_err()
            .contains("scripted_ours")
    );
}

#[test]
fn functions_answer_in_field_terms() {
    let w = quiet(3);
    assert_eq!(w.call(0, "opp_goal", &[]).unwrap(), WVal::Vec2(19.0, 7.0));
    assert_eq!(w.call(0, "own_goal", &[]).unwrap(), WVal::Vec2(1.0, 7.0));
    // The attacker, 1.5 m from the ball on the centre spot, is first to it.
    assert_eq!(
        w.call(0, "our_first_to_ball", &[]).unwrap(),
        WVal::Sym("attacker".into())
    );
    assert_eq!(
        w.call(0, "first_to_ball", &[]).unwrap(),
        WVal::Sym("attacker".into())
    );
    let d = w
        .call(0, "dist_ball", &[WVal::Sym("attacker".into())])
        .unwrap();
    assert!((d.as_f64().unwrap() - 1.5).abs() < 1e-9);
    let t = w
        .call(0, "intercept_time", &[WVal::Sym("attacker".into())])
        .unwrap();
    assert!(
        t.as_f64().unwrap() > 0.3 && t.as_f64().unwrap() < 1.5,
        "{t:?}"
    );
    let WVal::Vec2(x, y) = w.call(0, "free_spot", &[WVal::Vec2(12.0, 7.0)]).unwrap() else {
        panic!("free_spot gives a vec2")
    };
    assert!((Vector2::new(x, y) - Vector2::new(12.0, 7.0)).norm() <= 2.5 + 1e-9);
    assert_eq!(
        w.call(0, "nearest_opp", &[WVal::Vec2(19.0, 1.0)]).unwrap(),
        WVal::Sym("opp1".into())
    );
    let sig = w.signature();
    let player = &sig.domains.iter().find(|d| d.0 == "Player").unwrap().1;
    assert_eq!(
        player,
        &["goalie", "defender", "attacker", "opp1", "opp2", "opp3"]
    );
}
