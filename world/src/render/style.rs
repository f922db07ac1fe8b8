//! The colours of a picture, shared by the HTML replay (embedded as JSON) and the SVG
//! snapshot, so both draw a run alike.

use serde::Serialize;

use crate::model::{BodyKind, Frame};

/// Colours for teams not named by a colour word, in order of first appearance.
const SPARE: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf",
];

/// What a picture is drawn with, as CSS colours.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Style {
    /// The floor.
    pub background: String,
    /// Lines on the floor.
    pub floor_line: String,
    /// Walls and furniture.
    pub wall: String,
    /// Labels.
    pub label: String,
    /// An open door (drawn dashed and thin).
    pub door_open: String,
    /// A closed door (drawn solid and thick).
    pub door_closed: String,
    /// The ball.
    pub ball: String,
    /// People.
    pub person: String,
    /// Parcels.
    pub parcel: String,
    /// Robots without a team.
    pub robot: String,
    /// Each team's colour, `[team, colour]`, in order of first appearance.
    pub teams: Vec<[String; 2]>,
}

impl Style {
    /// The style of a scene of `kind` (`soccer` has a green field) whose frames are `frames`.
    #[must_use]
    pub fn new(kind: &str, frames: &[Frame]) -> Self {
        let teams = frames
            .iter()
            .flat_map(|f| &f.bodies)
            .filter_map(|b| b.team.as_deref());
        Self::of_teams(kind, teams)
    }

    /// The style of a scene of `kind` whose bodies are in `teams` (in order of first
    /// appearance; repeats are ignored): [`Style::new`] without keeping the frames.
    #[must_use]
    pub fn of_teams<'t>(kind: &str, teams: impl IntoIterator<Item = &'t str>) -> Self {
        let soccer = kind == "soccer";
        let s = |c: &str| c.to_string();
        Style {
            background: s(if soccer { "#3f8f3f" } else { "#f6f3ec" }),
            floor_line: s(if soccer { "#f4f4f4" } else { "#c9c2b4" }),
            wall: s("#4a4a4a"),
            label: s(if soccer { "#ffffff" } else { "#6b6255" }),
            door_open: s("#5aa05a"),
            door_closed: s("#c0392b"),
            ball: s("#ff8c1a"),
            person: s("#c98b5b"),
            parcel: s("#a0703c"),
            robot: s("#555555"),
            teams: team_colours(teams),
        }
    }

    /// The colour of `team`, or the robot colour for a team not in [`Style::teams`].
    #[must_use]
    pub fn team(&self, team: Option<&str>) -> &str {
        team.and_then(|t| self.teams.iter().find(|[name, _]| name == t))
            .map_or(&self.robot, |[_, colour]| colour)
    }

    /// The fill of a body of `kind` in `team`.
    #[must_use]
    pub fn body(&self, kind: BodyKind, team: Option<&str>) -> &str {
        match kind {
            BodyKind::Robot | BodyKind::Scripted => self.team(team),
            BodyKind::Ball => &self.ball,
            BodyKind::Person => &self.person,
            BodyKind::Parcel => &self.parcel,
        }
    }
}

/// The colour of each of `teams`: a colour word names its own colour (`blue`, `red`, ...),
/// any other team takes the next spare colour.
fn team_colours<'t>(teams: impl IntoIterator<Item = &'t str>) -> Vec<[String; 2]> {
    let mut out: Vec<[String; 2]> = Vec::new();
    let mut spare = 0;
    for team in teams {
        if out.iter().any(|[name, _]| name == team) {
            continue;
        }
        let colour = named_colour(team).unwrap_or_else(|| {
            spare += 1;
            SPARE[(spare - 1) % SPARE.len()]
        });
        out.push([team.to_string(), colour.to_string()]);
    }
    out
}

/// The colour of a team named by a colour word.
fn named_colour(team: &str) -> Option<&'static str> {
    Some(match team {
        "blue" => "#1f6fd1",
        "red" => "#d63a2f",
        "yellow" => "#e6c619",
        "green" => "#2e9e44",
        "orange" => "#f08a24",
        "purple" => "#8e44ad",
        "cyan" => "#17b3c9",
        "magenta" => "#d13fa6",
        "black" => "#222222",
        "white" => "#fafafa",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::BodyFrame;

    fn frame(teams: &[&str]) -> Frame {
        let body = |t: &&str| BodyFrame {
            name: format!("r_{t}"),
            kind: BodyKind::Robot,
            x: 0.0,
            y: 0.0,
            theta: 0.0,
            radius: 0.3,
            team: Some((*t).to_string()),
            action: None,
            path: Vec::new(),
            program: None,
        };
        Frame {
            time: 0.0,
            bodies: teams.iter().map(body).collect(),
            doors: Vec::new(),
            score: None,
        }
    }

    #[test]
    fn colour_words_keep_their_colour_and_others_take_distinct_spares() {
        let style = Style::new("soccer", &[frame(&["ours", "red", "theirs", "ours"])]);
        let names: Vec<&str> = style.teams.iter().map(|[n, _]| n.as_str()).collect();
        assert_eq!(names, ["ours", "red", "theirs"]);
        assert_eq!(style.team(Some("red")), "#d63a2f");
        assert_eq!(style.team(Some("ours")), SPARE[0]);
        assert_eq!(style.team(Some("theirs")), SPARE[1]);
        assert_eq!(style.team(Some("nobody")), style.robot);
        assert_eq!(style.body(BodyKind::Ball, Some("red")), style.ball);
    }
}
