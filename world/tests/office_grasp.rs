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
    let cfg = config(&format!("open_success = {p}\ndoor_reopen_rate = 0.0\n"));
    let mut w = world(&cfg, &[robot("r1", [6.4, 8.0, -1.57])], 9);
    let (n, mut opened) = (400, 0);
    let door = WVal::Sym("d_mailroom_s".into());
    for _ in 0..n {
        w.set_door_open("d_mailroom_s", false).unwrap();
        let d = run_skill(
            &mut w,
            0,
            "open_door",
            std::slice::from_ref(&door),
            5.0,
            |_| {},
        )
        .unwrap();
        let open = w.door_is_open("d_mailroom_s");
        if d.outcome == "opened" {
            opened += 1;
            assert_eq!(open, Some(true));
        } else {
            assert_eq!(open, Some(false));
            assert_eq!(d.reason.as_deref(), Some("d_mailroom_s did not open"));
        }
    }
    within(opened, n, p);
}
