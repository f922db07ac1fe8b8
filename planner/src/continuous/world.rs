//! The TOML world file of a 2D planning problem (bounds, obstacles, start, goal, robot
//! radius, motion-check resolution), with errors that name the file, line and column.

use super::workspace2d::{MotionCheck, Polygon, Workspace2d};
use crate::math::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;
use std::fmt;
use std::fmt::Write as _;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// A 2D planning problem: a workspace and one query.
#[derive(Clone, Debug)]
pub struct World2d {
    /// The workspace (bounds, obstacles, robot radius, motion check).
    pub workspace: Workspace2d,
    /// The start of the query.
    pub start: Point2,
    /// The goal of the query.
    pub goal: Point2,
}

/// A mistake in a world file, with its position.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WorldError {
    /// The file name as given (or `<input>`).
    pub file: String,
    /// The 1-based line (0 when the error has no position, such as an unreadable file).
    pub line: usize,
    /// The 1-based column.
    pub column: usize,
    /// What is wrong, in the file's words.
    pub message: String,
    /// How to fix it, when there is more to say.
    pub hint: Option<String>,
}

impl fmt::Display for WorldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file, self.message)?;
        } else {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file, self.line, self.column, self.message
            )?;
        }
        if let Some(h) = &self.hint {
            write!(f, "\n  hint: {h}")?;
        }
        Ok(())
    }
}

/// The hint of a number out of a world file's range.
const RANGE_HINT: &str = "world files hold coordinates, radii and sizes within a million units \
                          (docs/planning-continuous.md, \"World files\")";

impl std::error::Error for WorldError {}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    world: Spanned<RawWorld>,
    #[serde(default)]
    circle: Vec<Spanned<RawCircle>>,
    #[serde(default)]
    polygon: Vec<Spanned<RawPolygon>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWorld {
    min: Spanned<Vec<f64>>,
    max: Spanned<Vec<f64>>,
    #[serde(default)]
    robot_radius: Option<Spanned<f64>>,
    #[serde(default)]
    resolution: Option<Spanned<f64>>,
    start: Spanned<Vec<f64>>,
    goal: Spanned<Vec<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCircle {
    center: Spanned<Vec<f64>>,
    radius: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPolygon {
    points: Spanned<Vec<Spanned<Vec<f64>>>>,
}

/// Where a file's text is, to turn byte spans into lines and columns.
pub(super) struct Ctx<'a> {
    pub(super) file: &'a str,
    pub(super) text: &'a str,
}

impl Ctx<'_> {
    pub(super) fn err(&self, span: Range<usize>, message: impl Into<String>) -> WorldError {
        let at = span.start.min(self.text.len());
        let before = &self.text[..at];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        WorldError {
            file: self.file.to_string(),
            line,
            column,
            message: message.into(),
            hint: None,
        }
    }

    /// [`Ctx::err`] with the hint of a number out of range.
    pub(super) fn range_err(&self, span: Range<usize>, message: impl Into<String>) -> WorldError {
        WorldError {
            hint: Some(RANGE_HINT.into()),
            ..self.err(span, message)
        }
    }

    fn point(&self, v: &Spanned<Vec<f64>>, what: &str) -> Result<Point2, WorldError> {
        match v.get_ref().as_slice() {
            [x, y] if in_range(*x) && in_range(*y) => Ok(Point2::new(*x, *y)),
            [_, _] => Err(self.range_err(v.span(), out_of_range(what))),
            other => Err(self.err(
                v.span(),
                format!(
                    "{what} must be a 2D point [x, y], found {} numbers",
                    other.len()
                ),
            )),
        }
    }

    pub(super) fn positive(
        &self,
        v: &Spanned<f64>,
        what: &str,
        allow_zero: bool,
    ) -> Result<f64, WorldError> {
        let x = *v.get_ref();
        let ok = x.is_finite() && (x > 0.0 || (allow_zero && x == 0.0));
        if ok && x <= COORD_RANGE {
            Ok(x)
        } else if ok {
            Err(self.range_err(v.span(), format!("{what} must be at most 1e6, found {x:e}")))
        } else {
            let need = if allow_zero {
                "zero or positive"
            } else {
                "positive"
            };
            Err(self.err(v.span(), format!("{what} must be {need}, found {x}")))
        }
    }
}

/// The largest magnitude of a coordinate, radius or size in a world file: a million units
/// (1000 km in metres) holds rooms to cities, and keeps every squared distance exact to far
/// below a unit and far from overflowing (see [`super::sanity`]).
pub const COORD_RANGE: f64 = 1e6;

pub(super) fn in_range(x: f64) -> bool {
    x.is_finite() && x.abs() <= COORD_RANGE
}

pub(super) fn out_of_range(what: &str) -> String {
    format!("{what} must be finite numbers in [-1e6, 1e6]")
}

/// Parses a world file's text; `file` names it in error messages.
pub fn parse_world(text: &str, file: &str) -> Result<World2d, WorldError> {
    let cx = Ctx { file, text };
    let raw: RawFile = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        cx.err(span, e.message().to_string())
    })?;
    let w = raw.world.get_ref();
    let min = cx.point(&w.min, "min")?;
    let max = cx.point(&w.max, "max")?;
    if max.x <= min.x || max.y <= min.y {
        return Err(cx.err(w.max.span(), "max must be above and to the right of min"));
    }
    let radius = match &w.robot_radius {
        Some(r) => cx.positive(r, "robot_radius", true)?,
        None => 0.0,
    };
    let mut ws = Workspace2d::new(min, max, radius);
    if let Some(res) = &w.resolution {
        let resolution = cx.positive(res, "resolution", false)?;
        let diagonal = (max - min).norm();
        if resolution < diagonal / super::sanity::MAX_STATES_ACROSS {
            let message = format!(
                "resolution must be at least the diagonal ({diagonal}) / 10^6, found {resolution}: \
                 a motion across the world would test more than a million states"
            );
            return Err(cx.range_err(res.span(), message));
        }
        ws.motion = MotionCheck::Discrete { resolution };
    }
    for c in &raw.circle {
        let c = c.get_ref();
        let center = cx.point(&c.center, "center")?;
        ws.circles.push(super::Circle {
            center,
            radius: cx.positive(&c.radius, "radius", false)?,
        });
    }
    for p in &raw.polygon {
        let pts = p.get_ref().points.get_ref();
        let vertices = pts
            .iter()
            .map(|v| cx.point(v, "a polygon point"))
            .collect::<Result<Vec<_>, _>>()?;
        let poly = Polygon::new(&vertices).ok_or_else(|| {
            cx.err(
                p.get_ref().points.span(),
                "a polygon needs at least three points forming a convex polygon (split concave shapes into convex pieces)",
            )
        })?;
        ws.polygons.push(poly);
    }
    let start = cx.point(&w.start, "start")?;
    let goal = cx.point(&w.goal, "goal")?;
    Ok(World2d {
        workspace: ws,
        start,
        goal,
    })
}

/// The text of a world file: a regular file of at most [`readylog_input::TEXT_LIMIT`] bytes.
pub(super) fn read_world_text(path: &Path) -> Result<String, WorldError> {
    readylog_input::read_text(path, readylog_input::TEXT_LIMIT).map_err(|e| WorldError {
        file: path.display().to_string(),
        line: 0,
        column: 0,
        message: format!("cannot read the world file: {e}"),
        hint: Some("check the path".into()),
    })
}

/// Reads and parses a world file.
pub fn load_world(path: &Path) -> Result<World2d, WorldError> {
    parse_world(&read_world_text(path)?, &path.display().to_string())
}

/// Writes a world in the file format that [`parse_world`] reads (numbers printed exactly).
#[must_use]
pub fn world_to_toml(w: &World2d, header: &str) -> String {
    let ws = &w.workspace;
    let mut s = String::new();
    for line in header.lines() {
        let _ = writeln!(s, "# {line}");
    }
    let _ = writeln!(s, "[world]");
    let _ = writeln!(s, "min = [{:?}, {:?}]", ws.min.x, ws.min.y);
    let _ = writeln!(s, "max = [{:?}, {:?}]", ws.max.x, ws.max.y);
    let _ = writeln!(s, "robot_radius = {:?}", ws.robot_radius);
    if let MotionCheck::Discrete { resolution } = ws.motion {
        let _ = writeln!(s, "resolution = {resolution:?}");
    }
    let _ = writeln!(s, "start = [{:?}, {:?}]", w.start.x, w.start.y);
    let _ = writeln!(s, "goal = [{:?}, {:?}]", w.goal.x, w.goal.y);
    for c in &ws.circles {
        let _ = writeln!(
            s,
            "\n[[circle]]\ncenter = [{:?}, {:?}]\nradius = {:?}",
            c.center.x, c.center.y, c.radius
        );
    }
    for p in &ws.polygons {
        let pts: Vec<String> = p
            .vertices()
            .iter()
            .map(|v| format!("[{:?}, {:?}]", v.x, v.y))
            .collect();
        let _ = writeln!(s, "\n[[polygon]]\npoints = [{}]", pts.join(", "));
    }
    s
}

/// The benchmark world of issue 6: `[0,100]^2` with `n` circles (centres uniform, radii
/// uniform in [2, 6], none within 1 of the start (1,1) or goal (99,99)), a point robot and
/// motions checked every 0.71 units. The same seed gives the same world.
#[must_use]
pub fn random_circles_world(seed: u64, n: usize) -> World2d {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let start = Point2::new(1.0, 1.0);
    let goal = Point2::new(99.0, 99.0);
    let mut ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(100.0, 100.0), 0.0);
    ws.motion = MotionCheck::Discrete { resolution: 0.71 };
    while ws.circles.len() < n {
        // Rounded to 1e-3 so the file is short and reads back exactly the same world.
        let round = |x: f64| (x * 1000.0).round() / 1000.0;
        let center = Point2::new(
            round(rng.random_range(0.0..100.0)),
            round(rng.random_range(0.0..100.0)),
        );
        let radius = round(rng.random_range(2.0..6.0));
        if (center - start).norm() > radius + 1.0 && (center - goal).norm() > radius + 1.0 {
            ws.circles.push(super::Circle { center, radius });
        }
    }
    World2d {
        workspace: ws,
        start,
        goal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = "[world]\nmin = [0, 0]\nmax = [10, 10]\nrobot_radius = 0.5\nstart = [1, 1]\ngoal = [9, 9]\n\n[[circle]]\ncenter = [5, 5]\nradius = 1\n\n[[polygon]]\npoints = [[2, 6], [4, 6], [3, 8]]\n";

    #[test]
    fn parses_a_good_file() {
        let w = parse_world(GOOD, "good.toml").unwrap();
        assert_eq!(w.workspace.circles.len(), 1);
        assert_eq!(w.workspace.polygons.len(), 1);
        assert_eq!(w.workspace.motion, MotionCheck::Exact);
        assert_eq!(w.goal, Point2::new(9.0, 9.0));
    }

    #[test]
    fn errors_name_file_line_and_column() {
        let bad = GOOD.replace("radius = 1\n", "radius = -1\n");
        let e = parse_world(&bad, "w.toml").unwrap_err();
        assert_eq!((e.line, e.column), (10, 10), "{e}");
        assert!(
            e.to_string()
                .starts_with("w.toml:10:10: radius must be positive"),
            "{e}"
        );

        let concave = GOOD.replace("[3, 8]]", "[3, 8], [3, 7]]");
        let e = parse_world(&concave, "w.toml").unwrap_err();
        assert_eq!(e.line, 13, "{e}");
        assert!(e.message.contains("convex"), "{e}");

        let three = GOOD.replace("start = [1, 1]", "start = [1, 1, 1]");
        let e = parse_world(&three, "w.toml").unwrap_err();
        assert_eq!((e.line, e.column), (5, 9), "{e}");

        let typo = GOOD.replace("radius = 1\n", "radiu = 1\n");
        let e = parse_world(&typo, "w.toml").unwrap_err();
        assert_eq!(e.line, 10, "{e}");
        assert!(e.message.contains("radiu"), "{e}");

        let syntax = GOOD.replace("goal = [9, 9]", "goal = [9, 9");
        assert!(parse_world(&syntax, "w.toml").unwrap_err().line >= 6);
    }

    #[test]
    fn write_then_read_is_the_same_world() {
        let w = random_circles_world(7, 20);
        let back = parse_world(&world_to_toml(&w, "test"), "x").unwrap();
        assert_eq!(back.workspace.circles, w.workspace.circles);
        assert_eq!(back.workspace.motion, w.workspace.motion);
        assert_eq!((back.start, back.goal), (w.start, w.goal));
    }
}
