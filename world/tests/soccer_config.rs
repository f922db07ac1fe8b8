//! Bad configurations and robots are refused with an error naming the key.

mod soccer_support;

use readylog_world::params::SimParams;
use readylog_world::soccer::{SoccerConfig, SoccerWorld};

fn err(cfg: &SoccerConfig, robots: &[readylog_world::model::RobotSpec]) -> String {
    match SoccerWorld::new(cfg, robots, SimParams::default(), 1) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_values_name_their_key() {
    let r = soccer_support::robots(3);
    let cases: [(SoccerConfig, &str); 5] = [
        (
            SoccerConfig {
                opponents: 6,
                ..SoccerConfig::default()
            },
            "soccer.opponents",
        ),
        (
            SoccerConfig {
                opp_skill: 1.5,
                ..SoccerConfig::default()
            },
            "soccer.opp_skill",
        ),
        (
            SoccerConfig {
                ball_decel: 0.0,
                ..SoccerConfig::default()
            },
            "soccer.ball_decel",
        ),
        (
            SoccerConfig {
                kick_dir_sigma: -0.1,
                ..SoccerConfig::default()
            },
            "soccer.kick_dir_sigma",
        ),
        (
            SoccerConfig {
                dribble_speed: 9.0,
                ..SoccerConfig::default()
            },
            "soccer.dribble_speed",
        ),
    ];
    for (cfg, key) in cases {
        let e = err(&cfg, &r);
        assert!(e.contains(key), "{key}: {e}");
    }
}

#[test]
fn bad_robots_are_named() {
    let cfg = SoccerConfig::default();
    let mut r = soccer_support::robots(3);
    r[1].model = "diff_drive".into();
    assert!(err(&cfg, &r).contains("`robots[1].model`"));
    let mut r = soccer_support::robots(3);
    r[2].start = [25.0, 3.0, 0.0];
    assert!(err(&cfg, &r).contains("`robots[2].start`"));
    let mut r = soccer_support::robots(3);
    r[2].name = "opp1".into();
    assert!(err(&cfg, &r).contains("opp1"));
    let mut r = soccer_support::robots(2);
    r[1].team = "green".into();
    assert!(err(&cfg, &r).contains("`robots[1].team`"));
    assert!(err(&cfg, &[]).contains("1 to 5 robots"));
}

#[test]
fn the_soccer_table_refuses_unknown_keys() {
    let e = toml::from_str::<SoccerConfig>("opponents = 2\nkick_noise = 0.1").unwrap_err();
    assert!(e.to_string().contains("kick_noise"), "{e}");
}

#[test]
fn starts_on_another_robot_or_an_opponent_are_refused() {
    let cfg = SoccerConfig::default();
    let mut r = soccer_support::robots(2);
    r[1].start = [1.7, 7.1, 0.0];
    assert!(err(&cfg, &r).contains("overlap robot `goalie`"));
    let mut r = soccer_support::robots(1);
    r[0].start = [18.4, 7.0, 0.0];
    assert!(err(&cfg, &r).contains("overlap opponent `opp1`"));
    let mut r = soccer_support::robots(1);
    r[0].start = [5.0, 5.0, 1e308];
    assert!(err(&cfg, &r).contains("`robots[0].start[2]` must be in [-6.2833, 6.2833]"));
}
