//! Whole scripted matches: goals are scored, the referee restarts, the metrics add up.

mod soccer_support;

use readylog_world::model::WorldModel;
use soccer_support::scripted_match;

#[test]
fn a_scripted_match_has_goals_and_consistent_metrics() {
    let w = scripted_match(3, 300.0, 1);
    let m = w.metrics();
    let names: Vec<&str> = m.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "goals_for",
            "goals_against",
            "possession",
            "passes",
            "pass_success",
            "collisions"
        ]
    );
    let [f, a] = w.score();
    assert!(f + a >= 1, "no goal in five minutes: {}", w.status());
    assert_eq!(m[0].1, f64::from(f));
    assert_eq!(m[1].1, f64::from(a));
    assert!((0.0..=1.0).contains(&m[2].1));
    assert!((0.0..=1.0).contains(&m[4].1));
    assert_eq!(w.status(), format!("blue {f} : {a} red"));
    let s = w.stats();
    assert!(s.passes_received <= s.passes);
    assert!(!w.finished());
}
