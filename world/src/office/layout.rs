//! Loading the floor: the map file (flipped so y points up), the rooms and doors from the
//! `[office]` table or its `layout` file, each checked with an error that names the key.

use super::config::{DoorConfig, Layout, OfficeConfig, RoomConfig};
use crate::nav::floor::{FloorMap, Rect};
use readylog_planner::grid::{Cell, Grid, load_map};
use std::path::Path;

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

/// Reads the map file: Moving AI format, the file's last row at y = 0.
///
/// # Errors
/// The file and line of what is wrong, after the key `office.map`.
pub fn load_floor(cfg: &OfficeConfig, base_dir: &Path) -> Result<FloorMap, String> {
    let path = base_dir.join(&cfg.map);
    let g = load_map(&path).map_err(|e| format!("`office.map`: {e}"))?;
    let h = g.height();
    let flipped = Grid::from_fn(g.width(), h, |x, y| g.is_free((x, h - 1 - y)));
    Ok(FloorMap::new(flipped, cfg.resolution))
}

/// The rooms and doors, from the table or its `layout` file.
///
/// # Errors
/// A key (`office.rooms[2].goal`) or file with line that is wrong.
pub fn load_layout(
    cfg: &OfficeConfig,
    base_dir: &Path,
) -> Result<(Vec<RoomConfig>, Vec<DoorConfig>, String), String> {
    let Some(file) = &cfg.layout else {
        return Ok((cfg.rooms.clone(), cfg.doors.clone(), "office".into()));
    };
    if !cfg.rooms.is_empty() || !cfg.doors.is_empty() {
        return Err(
            "`office.layout` names a file, so `office.rooms` and `office.doors` must be empty"
                .into(),
        );
    }
    let path = base_dir.join(file);
    let shown = path.display().to_string();
    let text = readylog_input::read_text(&path, readylog_input::TEXT_LIMIT)
        .map_err(|e| format!("`office.layout`: {shown}: {e}"))?;
    let layout: Layout = toml::from_str(&text).map_err(|e| {
        let line = e
            .span()
            .map_or(0, |s| text[..s.start].matches('\n').count() + 1);
        format!("{shown}:{line}: {}", e.message())
    })?;
    Ok((layout.rooms, layout.doors, shown))
}

fn rect_of(v: [f64; 4]) -> Rect {
    Rect {
        x0: v[0],
        y0: v[1],
        x1: v[2],
        y1: v[3],
    }
}

fn check_rect(key: &str, r: [f64; 4], map: &FloorMap) -> Result<Rect, String> {
    let ok = r.iter().all(|v| v.is_finite())
        && r[0] < r[2]
        && r[1] < r[3]
        && r[0] >= 0.0
        && r[1] >= 0.0
        && r[2] <= map.width_m()
        && r[3] <= map.height_m();
    if ok {
        Ok(rect_of(r))
    } else {
        Err(format!(
            "`{key}.rect` = {r:?} must be [x0, y0, x1, y1] with x0 < x1, y0 < y1 inside the \
             {} x {} m map",
            map.width_m(),
            map.height_m()
        ))
    }
}

fn check_name(key: &str, name: &str, seen: &[String]) -> Result<(), String> {
    let ident = name.chars().next().is_some_and(char::is_alphabetic)
        && name.chars().all(|c| c.is_alphanumeric() || c == '_');
    if !ident {
        return Err(format!("`{key}.name` = `{name}` is not an identifier"));
    }
    if seen.iter().any(|s| s == name) {
        return Err(format!("`{key}.name`: `{name}` is named twice"));
    }
    Ok(())
}

/// Checks the rooms: names unique identifiers, rectangles in the map, goals inside their
/// room and free for a disc of radius `clear`.
///
/// # Errors
/// The key of the first bad room.
pub fn rooms(
    list: &[RoomConfig],
    map: &FloorMap,
    clear: f64,
    table: &str,
) -> Result<Vec<Room>, String> {
    if list.is_empty() {
        return Err(format!(
            "`{table}` has no rooms: the `Room` domain needs at least one"
        ));
    }
    let mut names = Vec::new();
    let mut out = Vec::new();
    for (i, r) in list.iter().enumerate() {
        let key = format!("{table}.rooms[{i}]");
        check_name(&key, &r.name, &names)?;
        let rect = check_rect(&key, r.rect, map)?;
        let [gx, gy] = r.goal;
        if !rect.contains(gx, gy) {
            return Err(format!("`{key}.goal` = {:?} lies outside its rect", r.goal));
        }
        if map.disc_hits(gx, gy, clear, &[]) {
            return Err(format!(
                "`{key}.goal` = {:?} is within {clear} m of a wall (room `{}`)",
                r.goal, r.name
            ));
        }
        names.push(r.name.clone());
        out.push(Room {
            name: r.name.clone(),
            rect,
            goal: r.goal,
        });
    }
    Ok(out)
}

/// Checks the doors: names unique identifiers, rectangles covering at least one free cell;
/// rates default to the table's.
///
/// # Errors
/// The key of the first bad door.
pub fn doors(
    list: &[DoorConfig],
    cfg: &OfficeConfig,
    map: &FloorMap,
    table: &str,
) -> Result<Vec<Door>, String> {
    if list.len() > 64 {
        return Err(format!(
            "`{table}.doors`: at most 64 doors, not {}",
            list.len()
        ));
    }
    let mut names = Vec::new();
    let mut out = Vec::new();
    for (i, d) in list.iter().enumerate() {
        let key = format!("{table}.doors[{i}]");
        check_name(&key, &d.name, &names)?;
        let rect = check_rect(&key, d.rect, map)?;
        let cells: Vec<Cell> = map
            .cells_in(&rect)
            .into_iter()
            .filter(|&c| map.grid.is_free(c))
            .collect();
        let Some(first) = cells.first() else {
            return Err(format!("`{key}.rect` covers no free map cell"));
        };
        let mut bbox = map.cell_rect(*first);
        for &c in &cells {
            let r = map.cell_rect(c);
            bbox = Rect {
                x0: bbox.x0.min(r.x0),
                y0: bbox.y0.min(r.y0),
                x1: bbox.x1.max(r.x1),
                y1: bbox.y1.max(r.y1),
            };
        }
        let close_rate = d.close_rate.unwrap_or(cfg.door_close_rate);
        let reopen_rate = d.reopen_rate.unwrap_or(cfg.door_reopen_rate);
        for (k, v) in [("close_rate", close_rate), ("reopen_rate", reopen_rate)] {
            if !(v.is_finite() && (0.0..=10.0).contains(&v)) {
                return Err(format!("`{key}.{k}` must be in [0, 10], not {v}"));
            }
        }
        names.push(d.name.clone());
        out.push(Door {
            name: d.name.clone(),
            cells,
            rect: bbox,
            open: d.open && !cfg.closed.contains(&d.name),
            close_rate,
            reopen_rate,
            next_flip: f64::INFINITY,
        });
    }
    if let Some(bad) = cfg.closed.iter().find(|c| !names.contains(c)) {
        return Err(format!(
            "`office.closed`: unknown door `{bad}` (doors: {})",
            names.join(", ")
        ));
    }
    Ok(out)
}

/// The index of a room by name; the error names the key and lists the rooms.
///
/// # Errors
/// An unknown name.
pub fn room_index(rooms: &[Room], key: &str, name: &str) -> Result<usize, String> {
    rooms.iter().position(|r| r.name == name).ok_or_else(|| {
        let all: Vec<&str> = rooms.iter().map(|r| r.name.as_str()).collect();
        format!("`{key}`: unknown room `{name}` (rooms: {})", all.join(", "))
    })
}
