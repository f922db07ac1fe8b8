use super::*;

fn parse(text: &str) -> Result<Scenario, ScenarioErrors> {
    Scenario::parse(Path::new("s.toml"), text.to_string())
}

const ROBOT: &str = "[[robots]]\nname = \"a\"\nstart = [5.0, 9.0, 0.0]\nprogram = \"p.rlg\"\n";

#[test]
fn an_unknown_key_is_an_error_with_its_line() {
    let e = parse("world = \"office\"\nduration = 10.0\ncolour = 3\n").unwrap_err();
    assert_eq!(e.0[0].at.map(|a| a.0), Some(3), "{e}");
    assert!(e.0[0].message.contains("colour"), "{e}");
}

#[test]
fn a_bad_duration_is_an_error_with_its_line_and_column() {
    let e = parse("world = \"office\"\nduration = -1.0\nrobots = []\n").unwrap_err();
    let lines: Vec<_> = e.0.iter().map(|x| x.at).collect();
    assert_eq!(
        lines,
        [Some((1, 1)), Some((2, 1)), Some((3, 1))],
        "sorted by line: {e}"
    );
    let duration = &e.0[1].message;
    assert!(
        duration.starts_with("`duration` must be in [0.01, 1000000]"),
        "{e}"
    );
    assert!(
        e.0[2]
            .message
            .starts_with("`robots` must be in [1, 32], not 0"),
        "{e}"
    );
}

#[test]
fn an_unknown_world_is_named() {
    let text = format!("world = \"moon\"\nduration = 1.0\n{ROBOT}");
    let e = parse(&text).unwrap_err();
    assert!(e.0[0].message.contains("unknown world `moon`"), "{e}");
    assert_eq!(e.0[0].at.map(|a| a.0), Some(1));
}

#[test]
fn every_value_out_of_range_is_reported_at_its_line_and_column() {
    let text = format!(
        "world = \"office\"\nduration = 10.0\n\n[params]\ndt = 1e-9\ncycle_hz = 1e9\n\n\
         {ROBOT}\n[office]\nmap = \"m.map\"\n\n[office.people]\ncount = 10000\n  speed = -1.0\n"
    );
    let e = parse(&text).unwrap_err();
    let got: Vec<_> =
        e.0.iter()
            .map(|x| (x.at, x.message.split(' ').next().unwrap()))
            .collect();
    assert_eq!(
        got,
        [
            (Some((5, 1)), "`params.dt`"),
            (Some((6, 1)), "`params.cycle_hz`"),
            (Some((17, 1)), "`office.people.count`"),
            (Some((18, 3)), "`office.people.speed`"),
        ],
        "{e}"
    );
    assert!(
        e.0[0]
            .hint
            .as_deref()
            .is_some_and(|h| h.contains("physics step")),
        "{e}"
    );
}

#[test]
fn a_start_heading_and_a_request_after_the_end_are_refused() {
    let text = format!(
        "world = \"office\"\nduration = 10.0\n\n{}\n[office]\nmap = \"m.map\"\n\
         requests.scheduled = [{{ at = 2.0, from = \"a\", to = \"b\" }}, {{ at = 20.0, from = \"a\", to = \"b\" }}]\n",
        ROBOT.replace("0.0]", "1e308]")
    );
    let e = parse(&text).unwrap_err();
    assert_eq!(e.0.len(), 2, "{e}");
    assert!(
        e.0[0]
            .message
            .starts_with("`robots[0].start[2]` must be in [-6.2833, 6.2833]"),
        "{e}"
    );
    assert_eq!(e.0[0].at, Some((6, 20)), "{e}");
    assert!(
        e.0[1]
            .message
            .contains("after the scenario's `duration` (10 s)"),
        "{e}"
    );
    assert_eq!(e.0[1].at.map(|a| a.0), Some(11), "{e}");
}

#[test]
fn too_many_robots_are_refused() {
    let robots: String = (0..40)
        .map(|i| ROBOT.replace("\"a\"", &format!("\"r{i}\"")))
        .collect();
    let text =
        format!("world = \"office\"\nduration = 10.0\n{robots}\n[office]\nmap = \"m.map\"\n");
    let e = parse(&text).unwrap_err();
    assert!(
        e.0[0]
            .message
            .starts_with("`robots` must be in [1, 32], not 40"),
        "{e}"
    );
}
