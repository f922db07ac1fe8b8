//! A small synthetic recording for the render tests: a 10 x 6 m box room split by a wall whose
//! door closes at 6 s, two robots crossing it (one scripted), a ball rolling, a person and a
//! parcel, a goal at 8 s, and a log line that tries to close the `<script>` it is embedded in.
//! Also included by the root crate's `tests/replay_browser.rs`.

use readylog_world::model::{BodyFrame, BodyKind, DoorFrame, Frame, Label, Scene};
use readylog_world::render::{LogLine, Recording};

/// Frames per second of the sample.
const RATE: f64 = 10.0;
/// Its duration (s).
const DURATION: f64 = 10.0;

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

fn scene() -> Scene {
    Scene {
        kind: "office".into(),
        width: 10.0,
        height: 6.0,
        walls: vec![
            rect(0.0, 0.0, 10.0, 0.1),
            rect(0.0, 5.9, 10.0, 6.0),
            rect(0.0, 0.0, 0.1, 6.0),
            rect(9.9, 0.0, 10.0, 6.0),
            rect(4.95, 0.0, 5.05, 2.5),
            rect(4.95, 3.5, 5.05, 6.0),
        ],
        lines: vec![[[1.0, 3.0], [9.0, 3.0]]],
        labels: vec![
            Label {
                text: "west & <lab>".into(),
                at: [2.5, 5.0],
            },
            Label {
                text: "east".into(),
                at: [7.5, 5.0],
            },
        ],
    }
}

fn body(name: &str, kind: BodyKind, at: [f64; 3], radius: f64) -> BodyFrame {
    BodyFrame {
        name: name.into(),
        kind,
        x: at[0],
        y: at[1],
        theta: at[2],
        radius,
        team: None,
        action: None,
        path: Vec::new(),
        program: None,
    }
}

fn frame(t: f64) -> Frame {
    let mut r1 = body("r1", BodyKind::Robot, [1.0 + 0.8 * t, 3.0, 0.0], 0.3);
    r1.team = Some("blue".into());
    r1.action = Some(format!(
        "goto(east) {}",
        if t < 6.0 {
            "<in flight>"
        } else {
            "& re-routing"
        }
    ));
    r1.path = vec![[5.0, 3.0], [9.0, 3.0]];
    r1.program = Some("courier.rlg:12".into());
    let mut r2 = body(
        "r2",
        BodyKind::Scripted,
        [9.0 - 0.5 * t, 2.0, std::f64::consts::PI],
        0.3,
    );
    r2.team = Some("red".into());
    let ball = body(
        "ball",
        BodyKind::Ball,
        [2.0 + 0.3 * t, 1.0 + 0.2 * t, 0.0],
        0.11,
    );
    let person = body("ann", BodyKind::Person, [8.0, 1.0 + 0.3 * t, 1.57], 0.25);
    let parcel = body("parcel1", BodyKind::Parcel, [2.0, 4.5, 0.3], 0.15);
    Frame {
        time: t,
        bodies: vec![r1, r2, ball, person, parcel],
        doors: vec![DoorFrame {
            name: "d1".into(),
            a: [5.0, 2.5],
            b: [5.0, 3.5],
            open: t < 6.0,
        }],
        score: Some(if t < 8.0 { [0, 0] } else { [1, 0] }),
    }
}

fn line(time: f64, robot: &str, text: &str) -> LogLine {
    LogLine {
        time,
        robot: robot.into(),
        text: text.into(),
    }
}

/// The sample recording: 101 frames from 0 to 10 s, final score 1 : 0, door `d1` closed from
/// 6 s, five log lines.
pub fn sample_recording() -> Recording {
    let n = (DURATION * RATE) as usize;
    Recording {
        scene: scene(),
        frames: (0..=n).map(|i| frame(i as f64 / RATE)).collect(),
        log: vec![
            line(0.0, "r1", "start goto(east)"),
            line(6.0, "", "exog door_closed(d1)"),
            line(
                6.0,
                "r1",
                "replan: </script><script>document.body.dataset.ready='broken'</script>",
            ),
            line(8.0, "", "exog goal(blue)"),
            line(10.0, "r1", "goto(east) done: arrived"),
        ],
    }
}
