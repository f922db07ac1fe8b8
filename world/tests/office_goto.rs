//! goto on the delivery floor: between rooms, between random free poses, around people,
//! re-routing past closed doors; never through a wall, never over the limits.

mod office_support;

use office_support::*;
use readylog_world::model::{WVal, WorldModel};

#[test]
fn goto_from_the_mailroom_to_office3_arrives() {
    let cfg = config("");
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 1);
    let d = run_skill(&mut w, 0, "goto", &[room("office3")], 200.0, |_| {}).expect("ends");
    assert_eq!(d.outcome, "arrived", "{d:?}");
    eprintln!("t = {:.1} s, metrics {:?}", w.time(), w.metrics());
    let mut out = Vec::new();
    w.sense(0, &mut out);
    assert!(
        out.iter()
            .any(|(n, _, v)| n == "here" && *v == WVal::Sym("office3".into()))
    );
}
