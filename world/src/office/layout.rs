//! Loading the floor: the map file (flipped so y points up, at most [`MAX_CELLS`] cells),
//! and the rooms and doors from the `[office]` table or its `layout` file ([`Source`]);
//! they are checked in [`super::layout_check`].

use super::config::{DoorConfig, Layout, OfficeConfig, RoomConfig};
use crate::nav::floor::{FloorMap, Rect};
use crate::problem::{Place, Problem, Problems};
use readylog_planner::grid::{Cell, Grid, load_map};
use std::path::Path;

/// The most cells an office map may have (1000 x 1000; the shipped floor has 200 x 100):
/// the floor keeps a clearance field sixteen times finer than the map.
pub const MAX_CELLS: u64 = 1_000_000;

/// A named room.
#[derive(Clone, Debug, PartialEq)]
pub struct Room {
    /// Its name.
    pub name: String,
    /// Its extent.
    pub rect: Rect,
    /// Where `goto` takes a robot and parcels wait.
    pub goal: [f64; 2],
}

/// A door and its random process.
#[derive(Clone, Debug, PartialEq)]
pub struct Door {
    /// Its name.
    pub name: String,
    /// The cells it blocks when closed.
    pub cells: Vec<Cell>,
    /// The squares of those cells as one rectangle (their bounding box).
    pub rect: Rect,
    /// Open now.
    pub open: bool,
    /// Closing rate (1/s).
    pub close_rate: f64,
    /// Reopening rate (1/s).
    pub reopen_rate: f64,
    /// When it next changes by chance (s), infinite when its rate is 0.
    pub next_flip: f64,
}

impl Door {
    /// The probability that the door is open `t` seconds from now given it is `open` now
    /// (the two-state Markov chain of its rates).
    #[must_use]
    pub fn open_prob(&self, open: bool, t: f64) -> f64 {
        let (c, o) = (self.close_rate, self.reopen_rate);
        let s = c + o;
        if s <= 0.0 {
            return if open { 1.0 } else { 0.0 };
        }
        let decay = (-s * t.max(0.0)).exp();
        let stationary = o / s;
        if open {
            stationary + (c / s) * decay
        } else {
            stationary * (1.0 - decay)
        }
    }

    /// The door's long axis (for drawing).
    #[must_use]
    pub fn axis(&self) -> ([f64; 2], [f64; 2]) {
        let r = &self.rect;
        let (cx, cy) = ((r.x0 + r.x1) / 2.0, (r.y0 + r.y1) / 2.0);
        if r.x1 - r.x0 >= r.y1 - r.y0 {
            ([r.x0, cy], [r.x1, cy])
        } else {
            ([cx, r.y0], [cx, r.y1])
        }
    }
}

/// Reads the map file: Moving AI format, the file's last row at y = 0, at most
/// [`MAX_CELLS`] cells.
///
/// # Errors
/// About `office.map`: the file and line of what is wrong, or a map too large.
pub fn load_floor(cfg: &OfficeConfig, base_dir: &Path) -> Result<FloorMap, Problems> {
    let path = base_dir.join(&cfg.map);
    let g = load_map(&path).map_err(|e| {
        let place = (e.line > 0).then(|| Place {
            file: e.file.clone(),
            line: e.line,
            column: 0,
        });
        let message = match place {
            Some(_) => format!("`office.map`: {}", e.message),
            None => format!("`office.map`: {e}"),
        };
        one(
            "office.map",
            message,
            Some("`map` is a Moving AI `.map` file relative to the scenario".into()),
            place,
        )
    })?;
    let (w, h) = (g.width(), g.height());
    if u64::from(w) * u64::from(h) > MAX_CELLS {
        return Err(one(
            "office.map",
            format!("`office.map`: the map has {w} x {h} cells, more than {MAX_CELLS}"),
            Some("an office map may have at most 10^6 cells; use a coarser map".into()),
            None,
        ));
    }
    let flipped = Grid::from_fn(w, h, |x, y| g.is_free((x, h - 1 - y)));
    Ok(FloorMap::new(flipped, cfg.resolution))
}

fn one(key: &str, message: String, hint: Option<String>, place: Option<Place>) -> Problems {
    Problems(vec![Problem {
        key: key.to_string(),
        message,
        hint,
        place,
    }])
}

/// Where the rooms and doors are written: in the `[office]` table, or in its `layout` file.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// The scenario's `[office]` table.
    Table,
    /// A layout file: its name as shown and its text.
    File {
        /// The file, as shown.
        shown: String,
        /// Its text, to find a key's line.
        text: String,
    },
}

impl Source {
    /// How `local` (`rooms[2].goal`) is named in messages: `office.rooms[2].goal` in the
    /// table, `rooms[2].goal` in a layout file.
    #[must_use]
    pub fn key(&self, local: &str) -> String {
        match self {
            Source::Table => format!("office.{local}"),
            Source::File { .. } => local.to_string(),
        }
    }

    /// A problem about `local`: keyed in the scenario, or placed in the layout file.
    #[must_use]
    pub fn problem(&self, local: &str, message: String, hint: Option<String>) -> Problem {
        match self {
            Source::Table => Problem {
                key: format!("office.{local}"),
                message,
                hint,
                place: None,
            },
            Source::File { shown, text } => {
                let (line, column) = crate::spans::locate_key(text, local).unwrap_or((0, 0));
                Problem {
                    key: "office.layout".into(),
                    message,
                    hint,
                    place: Some(Place {
                        file: shown.clone(),
                        line,
                        column,
                    }),
                }
            }
        }
    }
}

/// The rooms and doors, from the table or its `layout` file, and where they came from.
///
/// # Errors
/// A layout file that cannot be read or parsed (its file and line), or a layout beside
/// rooms or doors in the table.
pub fn load_layout(
    cfg: &OfficeConfig,
    base_dir: &Path,
) -> Result<(Vec<RoomConfig>, Vec<DoorConfig>, Source), Problems> {
    let Some(file) = &cfg.layout else {
        return Ok((cfg.rooms.clone(), cfg.doors.clone(), Source::Table));
    };
    if !cfg.rooms.is_empty() || !cfg.doors.is_empty() {
        return Err(Problems::from(
            "`office.layout` names a file, so `office.rooms` and `office.doors` must be empty"
                .to_string(),
        ));
    }
    let path = base_dir.join(file);
    let shown = path.display().to_string();
    let text = readylog_input::read_text(&path, readylog_input::TEXT_LIMIT)
        .map_err(|e| Problems::from(format!("`office.layout`: {shown}: {e}")))?;
    let layout: Layout = toml::from_str(&text).map_err(|e| {
        let (line, column) = e
            .span()
            .map_or((0, 0), |s| crate::spans::line_col(&text, s.start));
        let place = Place {
            file: shown.clone(),
            line,
            column,
        };
        one(
            "office.layout",
            e.message().trim().to_string(),
            None,
            Some(place),
        )
    })?;
    Ok((layout.rooms, layout.doors, Source::File { shown, text }))
}
