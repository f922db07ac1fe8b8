//! The SVG snapshot is well-formed XML and draws every body, door, path and label of its frame.

mod render_support;

use readylog_world::model::Frame;
use readylog_world::render::frame_at;
use readylog_world::render::svg::write_snapshot;
use render_support::sample_recording;
use roxmltree::{Document, Node};

fn snapshot_at(t: f64) -> (String, Frame) {
    let rec = sample_recording();
    let frame = frame_at(&rec.frames, t).expect("a frame").clone();
    (write_snapshot(&rec.scene, &frame), frame)
}

fn by_id<'a>(doc: &'a Document<'a>, id: &str) -> Node<'a, 'a> {
    doc.descendants()
        .find(|n| n.attribute("id") == Some(id))
        .unwrap_or_else(|| panic!("no element {id}"))
}

fn num(n: Node, attr: &str) -> f64 {
    n.attribute(attr).unwrap().parse().unwrap()
}

/// The `g.body` element of `name`.
fn body<'a>(doc: &'a Document<'a>, name: &str) -> Node<'a, 'a> {
    doc.descendants()
        .find(|n| {
            n.has_tag_name("g")
                && n.attribute("class").is_some_and(|c| c.starts_with("body "))
                && n.attribute("data-name") == Some(name)
        })
        .unwrap_or_else(|| panic!("no body {name}"))
}

#[test]
fn the_snapshot_is_svg_with_every_body_of_its_frame() {
    let (svg, frame) = snapshot_at(4.0);
    let doc = Document::parse(&svg).expect("well-formed XML");
    let root = doc.root_element();
    assert!(root.has_tag_name(("http://www.w3.org/2000/svg", "svg")));
    for b in &frame.bodies {
        let kind = serde_json::to_value(b.kind).unwrap();
        let class = format!("body {}", kind.as_str().unwrap());
        assert_eq!(body(&doc, &b.name).attribute("class"), Some(class.as_str()));
    }
    let bodies = doc
        .descendants()
        .filter(|n| n.attribute("class").is_some_and(|c| c.starts_with("body ")))
        .count();
    assert_eq!(bodies, frame.bodies.len());
}

#[test]
fn the_door_is_drawn_open_then_closed() {
    for (t, class) in [(3.0, "door open"), (7.0, "door closed")] {
        let (svg, _) = snapshot_at(t);
        let doc = Document::parse(&svg).unwrap();
        let door = doc
            .descendants()
            .find(|n| n.attribute("data-name") == Some("d1"))
            .expect("door d1");
        assert_eq!(door.attribute("class"), Some(class), "at {t}");
    }
}

#[test]
fn time_and_score_are_written_above_the_scene() {
    let (svg, _) = snapshot_at(9.05);
    let doc = Document::parse(&svg).unwrap();
    assert_eq!(by_id(&doc, "time").text(), Some("t = 9.0 s"));
    assert_eq!(by_id(&doc, "score").text(), Some("1 : 0"));
    let (svg, _) = snapshot_at(3.0);
    let doc = Document::parse(&svg).unwrap();
    assert_eq!(by_id(&doc, "score").text(), Some("0 : 0"));
}

#[test]
fn labels_are_escaped_and_read_back() {
    let (svg, _) = snapshot_at(0.0);
    let doc = Document::parse(&svg).unwrap();
    let labels: Vec<&str> = by_id(&doc, "labels")
        .children()
        .filter_map(|n| n.text())
        .filter(|t| !t.trim().is_empty())
        .collect();
    assert_eq!(labels, ["west & <lab>", "east"]);
    let r1 = body(&doc, "r1");
    let title = r1.children().find(|n| n.has_tag_name("title")).unwrap();
    assert_eq!(title.text(), Some("r1: goto(east) <in flight>"));
}

#[test]
fn a_planned_path_starts_at_its_robot_and_headings_point_the_right_way() {
    let (svg, _) = snapshot_at(2.0);
    let doc = Document::parse(&svg).unwrap();
    let disc = |name: &str| {
        let c = body(&doc, name)
            .children()
            .find(|n| n.has_tag_name("circle"))
            .unwrap();
        (num(c, "cx"), num(c, "cy"))
    };
    let heading = |name: &str| {
        let l = body(&doc, name)
            .children()
            .find(|n| n.has_tag_name("line"))
            .unwrap();
        num(l, "x2") - num(l, "x1")
    };
    let path = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("path"))
        .expect("r1's path");
    assert_eq!(path.attribute("data-name"), Some("r1"));
    let (cx, cy) = disc("r1");
    let first = path.attribute("points").unwrap().split(' ').next().unwrap();
    assert_eq!(first, format!("{cx:.1},{cy:.1}"));
    assert_eq!(path.attribute("points").unwrap().split(' ').count(), 3);
    assert!(heading("r1") > 0.0, "r1 faces east");
    assert!(heading("r2") < 0.0, "r2 faces west");
}

#[test]
fn every_body_is_inside_the_picture() {
    let (svg, _) = snapshot_at(10.0);
    let doc = Document::parse(&svg).unwrap();
    let root = doc.root_element();
    let (w, h) = (num(root, "width"), num(root, "height"));
    for c in doc.descendants().filter(|n| n.has_tag_name("circle")) {
        let (x, y) = (num(c, "cx"), num(c, "cy"));
        assert!(
            (0.0..=w).contains(&x) && (0.0..=h).contains(&y),
            "({x}, {y})"
        );
    }
}
