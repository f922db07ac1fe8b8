//! Probabilistic outcomes against their configured probabilities: grasps over many trials,
//! and opening a closed door, within four standard errors.

mod office_support;

use office_support::*;
use readylog_world::model::WVal;

fn within(hits: u32, n: u32, p: f64) {
    let freq = f64::from(hits) / f64::from(n);
    let se = (p * (1.0 - p) / f64::from(n)).sqrt();
    assert!(
        (freq - p).abs() < 4.0 * se,
        "{hits}/{n} = {freq}, configured {p}"
    );
}

#[test]
fn grasp_frequency_matches_grasp_success() {
    let p = 0.7;
    let cfg = config(&format!(
        "grasp_success = {p}\n[robot]\npose_noise = 0.0\n\
         [requests]\nscheduled = [{{ at = 0.0, from = \"mailroom\", to = \"lab\" }}]\n"
    ));
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 5);
    let (n, mut got) = (800, 0);
    for _ in 0..n {
        let d = run_skill(&mut w, 0, "grab", &[WVal::Int(1)], 5.0, |_| {}).unwrap();
        if d.outcome == "got" {
            got += 1;
            // Put it back (the mailroom is the wrong room): it stays within reach.
            let d = run_skill(&mut w, 0, "drop", &[WVal::Int(1)], 5.0, |_| {}).unwrap();
            assert_eq!(d.outcome, "wrong_room");
        } else {
            assert_eq!(d.reason.as_deref(), Some("the grasp slipped"));
        }
    }
    within(got, n, p);
}

#[test]
fn open_door_frequency_matches_open_success() {
    let p = 0.6;
    let (n, mut opened) = (300, 0);
    for seed in 0..n {
        let cfg = config(&format!("open_success = {p}\ndoor_reopen_rate = 0.0\n"));
        let mut w = world(&cfg, &[robot("r1", [6.4, 8.0, -1.57])], u64::from(seed));
        w.set_door_open("d_mailroom_s", false).unwrap();
        let d = run_skill(
            &mut w,
            0,
            "open_door",
            &[WVal::Sym("d_mailroom_s".into())],
            5.0,
            |_| {},
        )
        .unwrap();
        if d.outcome == "opened" {
            opened += 1;
            assert_eq!(w.door_is_open("d_mailroom_s"), Some(true));
        } else {
            assert_eq!(w.door_is_open("d_mailroom_s"), Some(false));
        }
    }
    within(opened, n, p);
}
