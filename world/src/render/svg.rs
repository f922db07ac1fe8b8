//! An SVG snapshot of one instant of a run: walls, floor lines, labels, doors, planned paths,
//! bodies, and the time and score above the picture.

use super::escape::xml;
use super::fit::Fit;
use super::style::Style;
use crate::model::{BodyFrame, BodyKind, DoorFrame, Frame, Scene};

/// Pixels along the scene's longer side.
const LONG_SIDE: f64 = 900.0;
/// Pixels around the scene.
const MARGIN: f64 = 20.0;
/// Pixels above the scene for the time and score.
const HEADER: f64 = 30.0;

/// The SVG document of `scene` as `frame` finds it.
#[must_use]
pub fn write_snapshot(scene: &Scene, frame: &Frame) -> String {
    let style = Style::new(&scene.kind, std::slice::from_ref(frame));
    let long = scene.width.max(scene.height);
    let per_metre = if long > 0.0 { LONG_SIDE / long } else { 1.0 };
    let w = scene.width * per_metre + 2.0 * MARGIN;
    let h = scene.height * per_metre + 2.0 * MARGIN;
    let fit = Fit::new(scene.width, scene.height, w, h, MARGIN);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\">\n",
        n(w),
        n(h + HEADER)
    );
    header(&mut s, frame, w);
    s.push_str(&format!(
        "<g transform=\"translate(0 {})\">\n<rect width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
        n(HEADER),
        n(w),
        n(h),
        style.background
    ));
    statics(&mut s, scene, &fit, &style);
    s.push_str("<g id=\"doors\">\n");
    for d in &frame.doors {
        door(&mut s, &fit, &style, d);
    }
    s.push_str("</g>\n<g id=\"paths\">\n");
    for b in frame.bodies.iter().filter(|b| !b.path.is_empty()) {
        path(&mut s, &fit, &style, b);
    }
    s.push_str("</g>\n<g id=\"bodies\">\n");
    for b in &frame.bodies {
        body(&mut s, &fit, &style, b);
    }
    s.push_str("</g>\n</g>\n</svg>\n");
    s
}

/// A number in pixels, to a tenth.
fn n(v: f64) -> String {
    format!("{v:.1}")
}

/// `x1 y1 x2 y2 ...` of world points in pixels.
fn points(fit: &Fit, ps: impl IntoIterator<Item = [f64; 2]>) -> String {
    let each: Vec<String> = ps
        .into_iter()
        .map(|p| {
            let [x, y] = fit.point(p);
            format!("{},{}", n(x), n(y))
        })
        .collect();
    each.join(" ")
}

fn header(s: &mut String, frame: &Frame, w: f64) {
    s.push_str(&format!(
        "<text id=\"time\" x=\"{}\" y=\"20\" font-size=\"14\">t = {:.1} s</text>\n",
        n(MARGIN),
        frame.time
    ));
    if let Some([ours, theirs]) = frame.score {
        s.push_str(&format!(
            "<text id=\"score\" x=\"{}\" y=\"20\" font-size=\"14\" text-anchor=\"end\">{ours} : {theirs}</text>\n",
            n(w - MARGIN)
        ));
    }
}

/// Floor lines, walls and labels.
fn statics(s: &mut String, scene: &Scene, fit: &Fit, style: &Style) {
    s.push_str(&format!(
        "<g id=\"lines\" stroke=\"{}\" stroke-width=\"2\" fill=\"none\">\n",
        style.floor_line
    ));
    for [a, b] in &scene.lines {
        s.push_str(&format!(
            "<polyline points=\"{}\"/>\n",
            points(fit, [*a, *b])
        ));
    }
    s.push_str(&format!("</g>\n<g id=\"walls\" fill=\"{}\">\n", style.wall));
    for wall in &scene.walls {
        s.push_str(&format!(
            "<polygon points=\"{}\"/>\n",
            points(fit, wall.iter().copied())
        ));
    }
    s.push_str(&format!(
        "</g>\n<g id=\"labels\" fill=\"{}\" stroke=\"{}\" stroke-width=\"3\" paint-order=\"stroke\" font-size=\"12\" text-anchor=\"middle\">\n",
        style.label, style.background
    ));
    for l in &scene.labels {
        let [x, y] = fit.point(l.at);
        s.push_str(&format!(
            "<text x=\"{}\" y=\"{}\">{}</text>\n",
            n(x),
            n(y),
            xml(&l.text)
        ));
    }
    s.push_str("</g>\n");
}

fn door(s: &mut String, fit: &Fit, style: &Style, d: &DoorFrame) {
    let (colour, look) = if d.open {
        (
            &style.door_open,
            "stroke-width=\"2\" stroke-dasharray=\"4 3\"",
        )
    } else {
        (&style.door_closed, "stroke-width=\"5\"")
    };
    s.push_str(&format!(
        "<polyline class=\"door {}\" data-name=\"{}\" points=\"{}\" stroke=\"{colour}\" {look}/>\n",
        if d.open { "open" } else { "closed" },
        xml(&d.name),
        points(fit, [d.a, d.b])
    ));
}

fn path(s: &mut String, fit: &Fit, style: &Style, b: &BodyFrame) {
    let from = std::iter::once([b.x, b.y]).chain(b.path.iter().copied());
    s.push_str(&format!(
        "<polyline class=\"path\" data-name=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" stroke-dasharray=\"6 4\" opacity=\"0.8\"/>\n",
        xml(&b.name),
        points(fit, from),
        style.body(b.kind, b.team.as_deref())
    ));
}

/// The name of a body kind, as in traces.
fn kind_name(kind: BodyKind) -> &'static str {
    match kind {
        BodyKind::Robot => "robot",
        BodyKind::Scripted => "scripted",
        BodyKind::Ball => "ball",
        BodyKind::Person => "person",
        BodyKind::Parcel => "parcel",
    }
}

fn body(s: &mut String, fit: &Fit, style: &Style, b: &BodyFrame) {
    let [cx, cy] = fit.point([b.x, b.y]);
    let r = fit.length(b.radius).max(2.0);
    let fill = style.body(b.kind, b.team.as_deref());
    let name = xml(&b.name);
    let doing = b.action.as_deref().map(|a| format!(": {}", xml(a)));
    s.push_str(&format!(
        "<g class=\"body {}\" data-name=\"{name}\"><title>{name}{}</title>",
        kind_name(b.kind),
        doing.unwrap_or_default()
    ));
    let (x, y, r2) = (n(cx), n(cy), n(r));
    match b.kind {
        BodyKind::Parcel => s.push_str(&format!(
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{fill}\" stroke=\"#222\" transform=\"rotate({:.1} {x} {y})\"/>",
            n(cx - r),
            n(cy - r),
            n(2.0 * r),
            n(2.0 * r),
            -b.theta.to_degrees()
        )),
        BodyKind::Scripted => s.push_str(&format!(
            "<circle cx=\"{x}\" cy=\"{y}\" r=\"{r2}\" fill=\"{fill}\" fill-opacity=\"0.75\" stroke=\"#222\" stroke-width=\"1.5\" stroke-dasharray=\"3 2\"/>"
        )),
        _ => s.push_str(&format!(
            "<circle cx=\"{x}\" cy=\"{y}\" r=\"{r2}\" fill=\"{fill}\" stroke=\"#222\" stroke-width=\"1.5\"/>"
        )),
    }
    if matches!(b.kind, BodyKind::Robot | BodyKind::Scripted) {
        s.push_str(&format!(
            "<line x1=\"{x}\" y1=\"{y}\" x2=\"{}\" y2=\"{}\" stroke=\"#fff\" stroke-width=\"2\"/><text x=\"{x}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\" fill=\"#111\">{name}</text>",
            n(cx + r * b.theta.cos()),
            n(cy - r * b.theta.sin()),
            n(cy - r - 3.0)
        ));
    }
    s.push_str("</g>\n");
}
