//! `wait_for` on `now` in a scenario wakes the program at the first step at or after the
//! instant it asks for, in every world (office, drone, soccer). It once hung: the scheduler
//! answered a deadline up to 1e-9 s early, so `wait_for now > 0.5` (which asks for the
//! double after 0.5) was woken at 0.5, found its condition false and asked again, forever.
//! And an office with nothing to do (no people, no requests) once ended the run at 0 s
//! before the program's wait was over.

use readylog_runtime::event::Event;
use readylog_world::bind::{Observer, Outcome};
use readylog_world::scenario::Scenario;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

#[derive(Default)]
struct Reports(Vec<(f64, String)>);

impl Observer for Reports {
    fn event(&mut self, _robot: &str, e: &Event) {
        if let Event::Report { time, text } = e {
            self.0.push((*time, text.clone()));
        }
    }
}

fn delivery(file: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/delivery");
    p.join(file).display().to_string()
}

/// The office table with `extra` lines, the map and layout of the shipped floor.
fn office(extra: &str) -> String {
    format!(
        "[office]\nmap = {:?}\nlayout = {:?}\n{extra}",
        delivery("office.map"),
        delivery("office_rooms.toml")
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("scenario_wait_now_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `program` as robot `r1` (model `model`, at `start`) in a scenario of `world` with
/// table `table`, for at most 5 simulated seconds; the reports and the outcome. A hang
/// guard (not a timing) fails the test if the run does not return.
fn run(
    name: &str,
    world: &str,
    model: &str,
    start: &str,
    table: &str,
    program: &str,
) -> (Vec<(f64, String)>, Outcome) {
    let dir = scratch(name);
    std::fs::write(dir.join("p.rlg"), program).unwrap();
    let text = format!(
        "world = \"{world}\"\nduration = 5.0\n\n[[robots]]\nname = \"r1\"\nmodel = \"{model}\"\n\
         start = {start}\nprogram = \"p.rlg\"\n\n{table}\n"
    );
    let path = dir.join("s.toml");
    std::fs::write(&path, text).unwrap();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let sc = Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let mut log = Reports::default();
        let out = match sc.run(None, None, &mut log) {
            Ok(r) => r.unwrap_or_else(|e| panic!("{e:?}")),
            Err(e) => panic!("{e:?}"),
        };
        let _ = tx.send((log.0, out));
    });
    rx.recv_timeout(Duration::from_secs(120))
        .unwrap_or_else(|_| panic!("{name}: the run did not return"))
}

const AFTER: &str = "proc main() {\n  wait_for now > 0.5;\n  report \"after\";\n}\n";

fn assert_woken_after(name: &str, reports: &[(f64, String)], out: &Outcome, at: f64) {
    assert_eq!(reports, &[(at, "after".to_string())], "{name}");
    let end = &out.ends[0].1;
    assert!(
        matches!(end, Ok(Some(_))),
        "{name}: the program ended: {end:?}"
    );
    assert_eq!(
        out.time, at,
        "{name}: the run ends when its one program ends"
    );
}

#[test]
fn an_office_with_people_and_requests_wakes_the_program_after_half_a_second() {
    let table = office(
        "[office.people]\ncount = 2\n\n[office.requests]\n\
         scheduled = [{ at = 2.0, from = \"mailroom\", to = \"lab\" }]\n",
    );
    let (r, out) = run(
        "busy",
        "office",
        "diff_drive",
        "[5.0, 9.0, 0.0]",
        &table,
        AFTER,
    );
    // 10 ms steps: the first step after 0.5 s.
    assert_woken_after("busy office", &r, &out, 0.51);
}

#[test]
fn an_office_with_nothing_to_do_still_runs_the_program() {
    let (r, out) = run(
        "empty",
        "office",
        "diff_drive",
        "[5.0, 9.0, 0.0]",
        &office(""),
        AFTER,
    );
    assert_woken_after("empty office", &r, &out, 0.51);
}

#[test]
fn a_drone_in_an_empty_office_is_woken_too() {
    let (r, out) = run(
        "drone",
        "office",
        "multirotor",
        "[5.0, 9.0, 0.0]",
        &office(""),
        AFTER,
    );
    assert_woken_after("drone", &r, &out, 0.51);
}

#[test]
fn a_soccer_player_is_woken_after_half_a_second() {
    let (r, out) = run(
        "soccer",
        "soccer",
        "omni",
        "[5.0, 6.0, 0.0]",
        "[soccer]\n",
        AFTER,
    );
    assert_woken_after("soccer", &r, &out, 0.51);
}

#[test]
fn a_deadline_on_a_step_is_answered_at_that_step() {
    let at = "proc main() {\n  wait_for now >= 0.5;\n  report \"at\";\n}\n";
    let (r, _) = run(
        "exact",
        "office",
        "diff_drive",
        "[5.0, 9.0, 0.0]",
        &office(""),
        at,
    );
    assert_eq!(r, [(0.5, "at".to_string())]);
}

#[test]
fn a_deadline_just_above_a_step_is_answered_at_the_next_step() {
    // 0.2 + 0.1 is 0.30000000000000004, above the step at 0.3 s by less than 1e-9.
    let program = "fluent t0: real = 0.2\n\nproc main() {\n  wait_for now >= t0 + 0.1;\n  \
                   report \"late\";\n}\n";
    let (r, _) = run(
        "rounding",
        "office",
        "diff_drive",
        "[5.0, 9.0, 0.0]",
        &office(""),
        program,
    );
    assert_eq!(r, [(0.31, "late".to_string())]);
}

#[test]
fn a_program_waiting_for_nothing_in_an_idle_office_ends_the_run_at_once() {
    // The world has nothing to do and the program waits for an event that cannot come.
    let program = "proc main() {\n  wait_for false;\n}\n";
    let (r, out) = run(
        "idle",
        "office",
        "diff_drive",
        "[5.0, 9.0, 0.0]",
        &office(""),
        program,
    );
    assert!(r.is_empty());
    assert_eq!(out.time, 0.0);
    assert!(matches!(out.ends[0].1, Ok(None)), "{:?}", out.ends);
}
