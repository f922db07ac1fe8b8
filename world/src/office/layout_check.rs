//! Checking the rooms and doors against the map: names unique identifiers, rectangles
//! inside the map, goals inside their room and clear of walls, doors over free cells, door
//! rates in range. Every problem is reported, each keyed or placed by its [`Source`].

use super::config::{DoorConfig, OfficeConfig, RoomConfig};
use super::layout::{Door, Room, Source};
use crate::nav::floor::{FloorMap, Rect};
use crate::problem::Problems;
use readylog_planner::grid::Cell;

/// The most doors (a robot's belief about them is a 64-bit mask).
pub const MAX_DOORS: usize = 64;

fn rect_of(v: [f64; 4]) -> Rect {
    Rect {
        x0: v[0],
        y0: v[1],
        x1: v[2],
        y1: v[3],
    }
}

/// The rectangle of `local` (`rooms[2]`), when it is ordered and inside the map.
fn check_rect(
    local: &str,
    r: [f64; 4],
    map: &FloorMap,
    src: &Source,
    p: &mut Problems,
) -> Option<Rect> {
    let ok = r.iter().all(|v| v.is_finite())
        && r[0] < r[2]
        && r[1] < r[3]
        && r[0] >= 0.0
        && r[1] >= 0.0
        && r[2] <= map.width_m()
        && r[3] <= map.height_m();
    if ok {
        return Some(rect_of(r));
    }
    let key = src.key(&format!("{local}.rect"));
    let message = format!("`{key}` = {r:?} must be [x0, y0, x1, y1] with x0 < x1, y0 < y1");
    let hint = format!("inside the {} x {} m map", map.width_m(), map.height_m());
    p.0.push(src.problem(&format!("{local}.rect"), message, Some(hint)));
    None
}

fn check_name(local: &str, name: &str, seen: &[String], src: &Source, p: &mut Problems) {
    let ident = name.chars().next().is_some_and(char::is_alphabetic)
        && name.chars().all(|c| c.is_alphanumeric() || c == '_');
    let key = src.key(&format!("{local}.name"));
    let message = if !ident {
        format!("`{key}` = `{name}` is not an identifier")
    } else if seen.iter().any(|s| s == name) {
        format!("`{key}`: `{name}` is named twice")
    } else {
        return;
    };
    p.0.push(src.problem(&format!("{local}.name"), message, None));
}

/// Checks the rooms: names unique identifiers, rectangles in the map, goals inside their
/// room and free for a disc of radius `clear`.
///
/// # Errors
/// Every bad room.
pub fn rooms(
    list: &[RoomConfig],
    map: &FloorMap,
    clear: f64,
    src: &Source,
) -> Result<Vec<Room>, Problems> {
    let mut p = Problems::default();
    if list.is_empty() {
        let message = format!(
            "`{}` has no rooms: the `Room` domain needs at least one",
            src.key("rooms")
        );
        p.0.push(src.problem("rooms", message, None));
    }
    let mut names = Vec::new();
    let mut out = Vec::new();
    for (i, r) in list.iter().enumerate() {
        let local = format!("rooms[{i}]");
        check_name(&local, &r.name, &names, src, &mut p);
        names.push(r.name.clone());
        let Some(rect) = check_rect(&local, r.rect, map, src, &mut p) else {
            continue;
        };
        let [gx, gy] = r.goal;
        let goal = format!("{local}.goal");
        let key = src.key(&goal);
        if !rect.contains(gx, gy) {
            p.0.push(src.problem(
                &goal,
                format!("`{key}` = {:?} lies outside its rect", r.goal),
                None,
            ));
        } else if map.disc_hits(gx, gy, clear, &[]) {
            let message = format!(
                "`{key}` = {:?} is within {clear} m of a wall (room `{}`)",
                r.goal, r.name
            );
            p.0.push(src.problem(&goal, message, Some("a robot must fit on the goal".into())));
        }
        out.push(Room {
            name: r.name.clone(),
            rect,
            goal: r.goal,
        });
    }
    p.into_result().map(|()| out)
}

/// The free cells of `rect` and the bounding box of their squares, `None` without any.
fn door_cells(map: &FloorMap, rect: &Rect) -> Option<(Vec<Cell>, Rect)> {
    let cells: Vec<Cell> = map
        .cells_in(rect)
        .into_iter()
        .filter(|&c| map.grid.is_free(c))
        .collect();
    let mut bbox = map.cell_rect(*cells.first()?);
    for &c in &cells {
        let r = map.cell_rect(c);
        bbox = Rect {
            x0: bbox.x0.min(r.x0),
            y0: bbox.y0.min(r.y0),
            x1: bbox.x1.max(r.x1),
            y1: bbox.y1.max(r.y1),
        };
    }
    Some((cells, bbox))
}

/// Checks door `i`'s own rates (`office.doors[].close_rate`, `reopen_rate`), named as
/// written in its source.
fn check_rates(i: usize, d: &DoorConfig, src: &Source, p: &mut Problems) {
    for (k, v) in [("close_rate", d.close_rate), ("reopen_rate", d.reopen_rate)] {
        let Some(v) = v else { continue };
        let mut one = Problems::default();
        one.range(&format!("office.doors[{i}].{k}"), v);
        for q in one.0 {
            let local = format!("doors[{i}].{k}");
            let message = q.message.replace(&q.key, &src.key(&local));
            p.0.push(src.problem(&local, message, q.hint));
        }
    }
}

/// Checks the doors: at most [`MAX_DOORS`], names unique identifiers, rectangles covering at
/// least one free cell, rates in range (by default the table's).
///
/// # Errors
/// Every bad door, and unknown doors in `office.closed`.
pub fn doors(
    list: &[DoorConfig],
    cfg: &OfficeConfig,
    map: &FloorMap,
    src: &Source,
) -> Result<Vec<Door>, Problems> {
    let mut p = Problems::default();
    if list.len() > MAX_DOORS {
        let message = format!(
            "`{}`: at most {MAX_DOORS} doors, not {}",
            src.key("doors"),
            list.len()
        );
        p.0.push(src.problem("doors", message, None));
    }
    let mut names = Vec::new();
    let mut out = Vec::new();
    for (i, d) in list.iter().enumerate() {
        let local = format!("doors[{i}]");
        check_name(&local, &d.name, &names, src, &mut p);
        names.push(d.name.clone());
        check_rates(i, d, src, &mut p);
        let Some(rect) = check_rect(&local, d.rect, map, src, &mut p) else {
            continue;
        };
        let Some((cells, bbox)) = door_cells(map, &rect) else {
            let key = src.key(&format!("{local}.rect"));
            p.0.push(src.problem(
                &format!("{local}.rect"),
                format!("`{key}` covers no free map cell"),
                None,
            ));
            continue;
        };
        out.push(Door {
            name: d.name.clone(),
            cells,
            rect: bbox,
            open: d.open && !cfg.closed.contains(&d.name),
            close_rate: d.close_rate.unwrap_or(cfg.door_close_rate),
            reopen_rate: d.reopen_rate.unwrap_or(cfg.door_reopen_rate),
            next_flip: f64::INFINITY,
        });
    }
    for (i, bad) in cfg
        .closed
        .iter()
        .enumerate()
        .filter(|(_, c)| !names.contains(c))
    {
        let message = format!(
            "`office.closed[{i}]`: unknown door `{bad}` (doors: {})",
            names.join(", ")
        );
        p.push(&format!("office.closed[{i}]"), message, None);
    }
    p.into_result().map(|()| out)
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
