//! The `[office]` table: the example in docs/worlds.md loads, and bad values, a missing or
//! malformed map and a malformed layout are errors naming the key or the file and line.

mod office_support;

use office_support::*;
use readylog_world::model::WorldModel;
use readylog_world::office::{OfficeConfig, OfficeWorld};
use readylog_world::params::SimParams;
use std::path::{Path, PathBuf};

fn docs_example() -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/worlds.md");
    let text = std::fs::read_to_string(p).unwrap();
    let office = &text[text.find("## Office").expect("an Office section")..];
    let start = office.find("```toml\n").expect("a toml example") + 8;
    let end = start + office[start..].find("```").unwrap();
    office[start..end].to_string()
}

fn build(cfg: &OfficeConfig, dir: &Path) -> Result<OfficeWorld, String> {
    let robots = [robot("r1", [6.4, 10.0, 0.0])];
    OfficeWorld::new(cfg, &robots, dir, SimParams::default(), 1).map_err(|e| e.to_string())
}

fn error_of(extra: &str) -> String {
    match build(&config(extra), &delivery_dir()) {
        Ok(_) => panic!("accepted: {extra}"),
        Err(e) => e,
    }
}

fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("office_config_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), text).unwrap();
    dir
}

#[test]
fn the_documented_example_loads_and_runs() {
    let table: toml::Table = toml::from_str(&docs_example()).unwrap_or_else(|e| panic!("{e}"));
    let cfg: OfficeConfig = table["office"]
        .clone()
        .try_into()
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(cfg.people.count, 3);
    let mut w = build(&cfg, &delivery_dir()).unwrap_or_else(|e| panic!("{e}"));
    let sig = w.signature();
    assert_eq!(sig.domains[1].1.len(), 14);
    assert_eq!(sig.domains[1].1[0], "mailroom");
    assert_eq!(sig.domains[2].1.len(), 18);
    for _ in 0..300 {
        w.step(0.01);
    }
    let mut ev = Vec::new();
    w.take_events(&mut ev);
    assert_eq!(ev.len(), 1, "the scheduled request at 2 s");
}

#[test]
fn the_documented_defaults_are_the_defaults() {
    let table: toml::Table = toml::from_str(&docs_example()).unwrap();
    let doc: OfficeConfig = table["office"].clone().try_into().unwrap();
    let bare = config("");
    assert_eq!(doc.robot, bare.robot);
    assert_eq!(doc.nav, bare.nav);
    assert!((doc.laser.fov - bare.laser.fov).abs() < 1e-5);
    assert_eq!(
        (doc.laser.beams, doc.laser.range),
        (bare.laser.beams, bare.laser.range)
    );
    assert_eq!(
        (doc.laser.noise, doc.laser.near),
        (bare.laser.noise, bare.laser.near)
    );
    assert_eq!(doc.grasp_success, bare.grasp_success);
    assert_eq!(doc.open_success, bare.open_success);
    assert!((doc.door_reopen_rate - bare.door_reopen_rate).abs() < 1e-6);
    assert_eq!(doc.reach, bare.reach);
    assert_eq!(doc.requests.max, bare.requests.max);
}

#[test]
fn an_unknown_key_is_refused() {
    let e = toml::from_str::<OfficeConfig>("map = \"office.map\"\ncolour = 1\n").unwrap_err();
    assert!(e.to_string().contains("colour"), "{e}");
    let e = toml::from_str::<OfficeConfig>("map = \"m\"\n[nav]\nspeed = 1.0\n").unwrap_err();
    assert!(e.to_string().contains("speed"), "{e}");
}

#[test]
fn bad_values_name_their_key() {
    for (extra, key) in [
        ("resolution = -0.2", "office.resolution"),
        ("grasp_success = 1.5", "office.grasp_success"),
        ("[people]\nspeed = 0.0", "office.people.speed"),
        (
            "[robot.wheels]\nmax_wheel_speed = -1.0",
            "office.robot.wheels",
        ),
        ("[nav]\ncontrol_hz = 0.0", "office.nav"),
        ("[laser]\nbeams = 0", "office.laser"),
        ("[requests]\nmax = 0", "office.requests.max"),
        (
            "[requests]\nscheduled = [{ at = 1.0, from = \"mailroom\", to = \"attic\" }]",
            "office.requests.scheduled[0].to",
        ),
        (
            "[people]\nrooms = [\"lab\", \"cellar\"]",
            "office.people.rooms[1]",
        ),
    ] {
        let e = error_of(extra);
        assert!(e.contains(key), "{extra}: {e}");
    }
}

#[test]
fn rooms_and_doors_are_checked() {
    let inline = |rooms: &str| -> String {
        let text = format!("map = \"office.map\"\n{rooms}\n");
        let cfg: OfficeConfig = toml::from_str(&text).unwrap();
        build(&cfg, &delivery_dir()).err().expect("refused")
    };
    let e = inline("rooms = [{ name = \"a\", rect = [0.0, 0.0, 2.0, 2.0], goal = [0.1, 0.1] }]");
    assert!(e.contains("office.rooms[0].goal"), "{e}");
    let e = inline("rooms = [{ name = \"a\", rect = [0.0, 0.0, 99.0, 2.0], goal = [1.0, 1.0] }]");
    assert!(e.contains("office.rooms[0].rect"), "{e}");
    let e = inline(
        "rooms = [{ name = \"a\", rect = [0.2, 0.2, 4.0, 4.0], goal = [2.0, 2.0] }]\n\
         doors = [{ name = \"d\", rect = [0.0, 0.0, 0.1, 0.1] }]",
    );
    assert!(
        e.contains("office.doors[0].rect") && e.contains("covers no free"),
        "{e}"
    );
    let e = inline("rooms = []");
    assert!(e.contains("no rooms"), "{e}");
}

#[test]
fn a_missing_map_names_the_file() {
    let e = build(
        &toml::from_str("map = \"nowhere.map\"\nlayout = \"office_rooms.toml\"").unwrap(),
        &delivery_dir(),
    )
    .err()
    .unwrap();
    assert!(e.contains("office.map") && e.contains("nowhere.map"), "{e}");
}

#[test]
fn a_malformed_map_names_the_file_and_line() {
    let dir = scratch(
        "bad.map",
        "type octile\nheight 3\nwidth 4\nmap\n....\n.x..\n....\n",
    );
    let cfg: OfficeConfig = toml::from_str("map = \"bad.map\"").unwrap();
    let e = build(&cfg, &dir).err().unwrap();
    assert!(e.contains("bad.map:6"), "{e}");
}

#[test]
fn a_malformed_layout_names_the_file_and_line() {
    let text = "rooms = [\n  { name = \"a\", rect = [0.2, 0.2, 4.0], goal = [1.0, 1.0] },\n]\n";
    let dir = scratch("rooms.toml", text);
    std::fs::copy(delivery_dir().join("office.map"), dir.join("office.map")).unwrap();
    let cfg: OfficeConfig =
        toml::from_str("map = \"office.map\"\nlayout = \"rooms.toml\"").unwrap();
    let e = build(&cfg, &dir).err().unwrap();
    assert!(e.contains("rooms.toml:2"), "{e}");
}

#[test]
fn a_robot_in_a_wall_is_refused() {
    let cfg = config("");
    let robots = [robot("r1", [0.1, 0.1, 0.0])];
    let e = OfficeWorld::new(&cfg, &robots, &delivery_dir(), SimParams::default(), 1)
        .err()
        .unwrap();
    assert!(e.to_string().contains("robots[0].start"), "{e}");
}

#[test]
fn robots_start_inside_the_map_clear_of_walls_and_of_each_other() {
    let cfg = config("");
    let cases: [(&[[f64; 3]], &str); 5] = [
        (&[[-5.0, -5.0, 0.0]], "outside the 40 x 20 m map"),
        (&[[1e308, 3.0, 0.0]], "outside the 40 x 20 m map"),
        (&[[f64::NAN, 3.0, 0.0]], "outside the 40 x 20 m map"),
        (&[[24.1, 9.7, 0.0]], "in a wall or a closed door"),
        (&[[6.4, 10.0, 0.0], [6.5, 10.0, 0.0]], "overlap robot `r0`"),
    ];
    for (starts, want) in cases {
        let robots: Vec<_> = (0..starts.len())
            .map(|i| robot(&format!("r{i}"), starts[i]))
            .collect();
        let e = OfficeWorld::new(&cfg, &robots, &delivery_dir(), SimParams::default(), 1)
            .err()
            .unwrap_or_else(|| panic!("accepted {starts:?}"));
        let last = format!("robots[{}].start", starts.len() - 1);
        assert_eq!(e.0.len(), 1, "{e}");
        assert_eq!(e.0[0].key, last, "{e}");
        assert!(e.0[0].message.contains(want), "{want}: {e}");
    }
    let robots = [
        robot("a", [-5.0, -5.0, 0.0]),
        robot("b", [6.4, 10.0, 7.0]),
        robot("c", [24.1, 9.7, 0.0]),
    ];
    let e = OfficeWorld::new(&cfg, &robots, &delivery_dir(), SimParams::default(), 1)
        .err()
        .unwrap();
    let keys: Vec<&str> = e.0.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(
        keys,
        ["robots[1].start[2]", "robots[0].start", "robots[2].start"],
        "every robot's problem at once: {e}"
    );
}

#[test]
fn every_bad_value_is_reported_at_once() {
    let cfg = config("resolution = 9.0\n[people]\ncount = 1000\nspeed = 0.0\n");
    let e = build(&cfg, &delivery_dir()).err().unwrap();
    for key in [
        "office.resolution",
        "office.people.count",
        "office.people.speed",
    ] {
        assert!(e.contains(&format!("`{key}` must be in")), "{key}: {e}");
    }
}
