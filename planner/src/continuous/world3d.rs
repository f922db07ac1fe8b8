//! The TOML world file of a 3D planning problem: a `[world]` table whose points have three
//! numbers, and `[[box]]`, `[[sphere]]` and `[[cylinder]]` obstacles; errors name the file,
//! line and column, as for 2D worlds.

use super::workspace3d::{Box3, Sphere, VCylinder, Workspace3d};
use super::world::{Ctx, WorldError};
use crate::math::Point3;
use serde::Deserialize;
use std::fmt::Write as _;
use std::path::Path;
use toml::Spanned;

/// A 3D planning problem: a workspace and one query.
#[derive(Clone, Debug)]
pub struct World3d {
    /// The workspace.
    pub workspace: Workspace3d,
    /// The start of the query.
    pub start: Point3,
    /// The goal of the query.
    pub goal: Point3,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    world: RawWorld,
    #[serde(default, rename = "box")]
    boxes: Vec<RawBox>,
    #[serde(default, rename = "sphere")]
    spheres: Vec<RawSphere>,
    #[serde(default, rename = "cylinder")]
    cylinders: Vec<RawCylinder>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWorld {
    min: Spanned<Vec<f64>>,
    max: Spanned<Vec<f64>>,
    #[serde(default)]
    robot_radius: Option<Spanned<f64>>,
    start: Spanned<Vec<f64>>,
    goal: Spanned<Vec<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBox {
    min: Spanned<Vec<f64>>,
    max: Spanned<Vec<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSphere {
    center: Spanned<Vec<f64>>,
    radius: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCylinder {
    base: Spanned<Vec<f64>>,
    radius: Spanned<f64>,
    height: Spanned<f64>,
}

fn point3(cx: &Ctx, v: &Spanned<Vec<f64>>, what: &str) -> Result<Point3, WorldError> {
    match v.get_ref().as_slice() {
        [x, y, z] if [x, y, z].iter().all(|c| super::world::in_range(**c)) => {
            Ok(Point3::new(*x, *y, *z))
        }
        [_, _, _] => Err(cx.range_err(v.span(), super::world::out_of_range(what))),
        other => Err(cx.err(
            v.span(),
            format!(
                "{what} must be a 3D point [x, y, z], found {} numbers",
                other.len()
            ),
        )),
    }
}

/// The dimension of a world file's text: the number of coordinates of `[world].min` (2 or
/// 3; anything else is returned as is, for the 2D parser to report).
#[must_use]
pub fn world_dimension(text: &str) -> usize {
    let v: Option<toml::Table> = toml::from_str(text).ok();
    v.and_then(|t| t.get("world")?.get("min")?.as_array().map(Vec::len))
        .unwrap_or(2)
}

/// Parses a 3D world file's text; `file` names it in error messages.
pub fn parse_world3d(text: &str, file: &str) -> Result<World3d, WorldError> {
    let cx = Ctx { file, text };
    let raw: RawFile = toml::from_str(text)
        .map_err(|e| cx.err(e.span().unwrap_or(0..0), e.message().to_string()))?;
    let w = &raw.world;
    let (min, max) = (point3(&cx, &w.min, "min")?, point3(&cx, &w.max, "max")?);
    if (0..3).any(|i| max[i] <= min[i]) {
        return Err(cx.err(w.max.span(), "max must be above min in every coordinate"));
    }
    let r = match &w.robot_radius {
        Some(r) => cx.positive(r, "robot_radius", true)?,
        None => 0.0,
    };
    let mut ws = Workspace3d::new(min, max, r);
    for b in &raw.boxes {
        let (lo, hi) = (point3(&cx, &b.min, "min")?, point3(&cx, &b.max, "max")?);
        if (0..3).any(|i| hi[i] <= lo[i]) {
            return Err(cx.err(
                b.max.span(),
                "a box's max must be above its min in every coordinate",
            ));
        }
        ws.boxes.push(Box3 { min: lo, max: hi });
    }
    for s in &raw.spheres {
        let center = point3(&cx, &s.center, "center")?;
        ws.spheres.push(Sphere {
            center,
            radius: cx.positive(&s.radius, "radius", false)?,
        });
    }
    for c in &raw.cylinders {
        let base = point3(&cx, &c.base, "base")?;
        let radius = cx.positive(&c.radius, "radius", false)?;
        let height = cx.positive(&c.height, "height", false)?;
        ws.cylinders.push(VCylinder {
            base,
            radius,
            height,
        });
    }
    let start = point3(&cx, &w.start, "start")?;
    let goal = point3(&cx, &w.goal, "goal")?;
    Ok(World3d {
        workspace: ws,
        start,
        goal,
    })
}

/// Reads and parses a 3D world file.
pub fn load_world3d(path: &Path) -> Result<World3d, WorldError> {
    parse_world3d(
        &super::world::read_world_text(path)?,
        &path.display().to_string(),
    )
}

/// Writes a 3D world in the format [`parse_world3d`] reads.
#[must_use]
pub fn world3d_to_toml(w: &World3d, header: &str) -> String {
    let p = |q: &Point3| format!("[{:?}, {:?}, {:?}]", q.x, q.y, q.z);
    let ws = &w.workspace;
    let mut s = String::new();
    for line in header.lines() {
        let _ = writeln!(s, "# {line}");
    }
    let _ = writeln!(
        s,
        "[world]\nmin = {}\nmax = {}\nrobot_radius = {:?}",
        p(&ws.min),
        p(&ws.max),
        ws.robot_radius
    );
    let _ = writeln!(s, "start = {}\ngoal = {}", p(&w.start), p(&w.goal));
    for b in &ws.boxes {
        let _ = writeln!(s, "\n[[box]]\nmin = {}\nmax = {}", p(&b.min), p(&b.max));
    }
    for c in &ws.spheres {
        let _ = writeln!(
            s,
            "\n[[sphere]]\ncenter = {}\nradius = {:?}",
            p(&c.center),
            c.radius
        );
    }
    for c in &ws.cylinders {
        let _ = writeln!(
            s,
            "\n[[cylinder]]\nbase = {}\nradius = {:?}\nheight = {:?}",
            p(&c.base),
            c.radius,
            c.height
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_located_errors() {
        let w = World3d {
            workspace: super::super::workspace3d::city_block(),
            start: Point3::new(2.0, 2.0, 2.0),
            goal: Point3::new(98.0, 98.0, 30.0),
        };
        let text = world3d_to_toml(&w, "city");
        assert_eq!(world_dimension(&text), 3);
        let back = parse_world3d(&text, "c.toml").unwrap();
        assert_eq!(back.workspace.boxes, w.workspace.boxes);
        assert_eq!(back.workspace.cylinders, w.workspace.cylinders);
        assert_eq!(back.workspace.spheres, w.workspace.spheres);
        let bad = text.replacen("radius = 0.4", "radius = -0.4", 1);
        let e = parse_world3d(&bad, "c.toml").unwrap_err();
        assert!(
            e.message.starts_with("radius must be positive") && e.line > 5,
            "{e}"
        );
        let flat = text.replacen("start = [2.0, 2.0, 2.0]", "start = [2.0, 2.0]", 1);
        let e = parse_world3d(&flat, "c.toml").unwrap_err();
        assert_eq!((e.line, e.column), (6, 9), "{e}");
    }
}
