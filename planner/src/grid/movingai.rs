//! Loaders for the Moving AI `.map` and `.scen` formats (Sturtevant, "Benchmarks for
//! Grid-Based Pathfinding", IEEE TCIAIG 2012), and the ASCII map body format.
//!
//! Lines may end in LF or CRLF. In a map body `.`, `G` and `S` are free and `@`, `O`, `T`
//! and `W` are blocked. Every malformed input is reported with its file and line.

use super::map::{Cell, Grid};
use std::fmt;
use std::path::Path;

/// A malformed map or scenario file: where and what.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapError {
    /// The file name as given by the caller.
    pub file: String,
    /// The 1-based line, or 0 when the error concerns the whole file (unreadable, empty).
    pub line: usize,
    /// What is wrong, in words.
    pub message: String,
}

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file, self.message)
        } else {
            write!(f, "{}:{}: {}", self.file, self.line, self.message)
        }
    }
}

impl std::error::Error for MapError {}

/// One query of a `.scen` file.
#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    /// The difficulty bucket (the file's first column).
    pub bucket: u32,
    /// The map file the query is for, as written in the file.
    pub map: String,
    /// The map width the file declares.
    pub width: u32,
    /// The map height the file declares.
    pub height: u32,
    /// The start cell.
    pub start: Cell,
    /// The goal cell.
    pub goal: Cell,
    /// The optimal 8-connected length (costs 1 and sqrt 2, no corner cutting).
    pub optimal: f64,
}

fn err(file: &str, line: usize, message: impl Into<String>) -> MapError {
    MapError {
        file: file.to_owned(),
        line,
        message: message.into(),
    }
}

/// The text of a map or scenario file: a regular file of at most
/// [`readylog_input::MAP_LIMIT`] bytes.
fn read(path: &Path) -> Result<String, MapError> {
    readylog_input::read_text(path, readylog_input::MAP_LIMIT)
        .map_err(|e| err(&path.display().to_string(), 0, format!("cannot read: {e}")))
}

/// Reads and parses a Moving AI `.map` file.
///
/// # Errors
/// A [`MapError`] naming the file (and the line) when it cannot be read or is malformed.
pub fn load_map(path: &Path) -> Result<Grid, MapError> {
    parse_map(&read(path)?, &path.display().to_string())
}

/// Reads and parses a Moving AI `.scen` file.
///
/// # Errors
/// A [`MapError`] naming the file and line when it cannot be read or is malformed.
pub fn load_scen(path: &Path) -> Result<Vec<Query>, MapError> {
    parse_scen(&read(path)?, &path.display().to_string())
}

/// Lines without their `\r\n` or `\n`, numbered from 1.
fn lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    // A final line end does not start another line.
    let text = text.strip_suffix('\n').unwrap_or(text);
    text.split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .enumerate()
        .map(|(i, l)| (i + 1, l))
}

fn header_number(file: &str, line: usize, key: &str, value: &str) -> Result<u32, MapError> {
    match value.trim().parse::<u32>() {
        Ok(n) if n > 0 && n <= 1 << 15 => Ok(n),
        _ => Err(err(
            file,
            line,
            format!(
                "`{key}` needs a number from 1 to 32768, found `{}`",
                value.trim()
            ),
        )),
    }
}

/// Parses the text of a Moving AI `.map` file; `file` names it in errors.
///
/// # Errors
/// A [`MapError`] with the line of the first problem.
pub fn parse_map(text: &str, file: &str) -> Result<Grid, MapError> {
    let mut lines = lines(text);
    let (mut width, mut height, mut last) = (None, None, 0);
    loop {
        let Some((n, line)) = lines.next() else {
            return Err(err(file, last, "the header ends before the `map` line"));
        };
        last = n;
        let mut words = line.split_whitespace();
        match (words.next(), words.next()) {
            (Some("type"), Some(_)) => {}
            (Some("height"), Some(v)) => height = Some(header_number(file, n, "height", v)?),
            (Some("width"), Some(v)) => width = Some(header_number(file, n, "width", v)?),
            (Some("map"), None) => break,
            (None, _) => {}
            _ => {
                return Err(err(
                    file,
                    n,
                    format!("expected `type`, `height`, `width` or `map`, found `{line}`"),
                ));
            }
        }
    }
    let width = width.ok_or_else(|| err(file, last, "the header has no `width` line"))?;
    let height = height.ok_or_else(|| err(file, last, "the header has no `height` line"))?;
    parse_rows(lines, width, height, file, last)
}

/// Parses an ASCII map body without a header (the map format of scenarios): one row a line,
/// all rows as long as the first, trailing blank lines ignored. `first_line` is the line
/// number of the first row in `file`, for error messages.
///
/// # Errors
/// A [`MapError`] at the first row of the wrong length or the first unknown character.
pub fn parse_ascii(text: &str, file: &str, first_line: usize) -> Result<Grid, MapError> {
    let rows: Vec<(usize, &str)> = lines(text).map(|(n, l)| (n + first_line - 1, l)).collect();
    let height = rows
        .iter()
        .rposition(|(_, l)| !l.trim().is_empty())
        .map_or(0, |i| i + 1);
    if height == 0 {
        return Err(err(file, first_line, "the map has no rows"));
    }
    let width = rows[0].1.len();
    if width == 0 || width > 1 << 15 || height > 1 << 15 {
        return Err(err(
            file,
            first_line,
            "the map must have 1 to 32768 rows and columns",
        ));
    }
    parse_rows(
        rows.into_iter(),
        width as u32,
        height as u32,
        file,
        first_line - 1,
    )
}

fn parse_rows<'a>(
    mut lines: impl Iterator<Item = (usize, &'a str)>,
    width: u32,
    height: u32,
    file: &str,
    mut last: usize,
) -> Result<Grid, MapError> {
    // Grown row by row: a header may promise more rows than the file has.
    let mut cells = Vec::new();
    for row in 0..height {
        let Some((n, line)) = lines.next() else {
            return Err(err(
                file,
                last,
                format!("the map ends after {row} of its {height} rows"),
            ));
        };
        last = n;
        let len = line.chars().count();
        if len != width as usize {
            return Err(err(
                file,
                n,
                format!("row {row} has {len} cells, the map is {width} wide"),
            ));
        }
        for (col, c) in line.chars().enumerate() {
            cells.push(match c {
                '.' | 'G' | 'S' => true,
                '@' | 'O' | 'T' | 'W' => false,
                _ => {
                    return Err(err(
                        file,
                        n,
                        format!(
                            "unknown cell `{c}` in column {} (free: . G S; blocked: @ O T W)",
                            col + 1
                        ),
                    ));
                }
            });
        }
    }
    if let Some((n, _)) = lines.find(|(_, l)| !l.trim().is_empty()) {
        return Err(err(
            file,
            n,
            format!("text after the last of the {height} rows"),
        ));
    }
    Ok(Grid::from_fn(width, height, |x, y| {
        cells[(y * width + x) as usize]
    }))
}

fn field<T: std::str::FromStr>(
    file: &str,
    n: usize,
    words: &[&str],
    i: usize,
    what: &str,
) -> Result<T, MapError> {
    words[i].parse().map_err(|_| {
        err(
            file,
            n,
            format!("{what} (column {}) is not a number: `{}`", i + 1, words[i]),
        )
    })
}

/// Parses the text of a Moving AI `.scen` file (`version 1`, then one query a line);
/// `file` names it in errors.
///
/// # Errors
/// A [`MapError`] at the first malformed line, or a start or goal outside the declared map.
pub fn parse_scen(text: &str, file: &str) -> Result<Vec<Query>, MapError> {
    let mut queries = Vec::new();
    for (n, line) in lines(text) {
        let words: Vec<&str> = line.split_whitespace().collect();
        if words.is_empty() {
            continue;
        }
        if n == 1 && words[0] == "version" {
            continue;
        }
        if words.len() != 9 {
            return Err(err(
                file,
                n,
                format!(
                    "expected 9 columns (bucket map width height start_x start_y goal_x goal_y \
                     optimal), found {}",
                    words.len()
                ),
            ));
        }
        let q = Query {
            bucket: field(file, n, &words, 0, "the bucket")?,
            map: words[1].to_owned(),
            width: field(file, n, &words, 2, "the width")?,
            height: field(file, n, &words, 3, "the height")?,
            start: (
                field(file, n, &words, 4, "start x")?,
                field(file, n, &words, 5, "start y")?,
            ),
            goal: (
                field(file, n, &words, 6, "goal x")?,
                field(file, n, &words, 7, "goal y")?,
            ),
            optimal: field(file, n, &words, 8, "the optimal length")?,
        };
        let inside = |(x, y): Cell| x < q.width && y < q.height;
        if !inside(q.start) || !inside(q.goal) {
            return Err(err(
                file,
                n,
                format!(
                    "start or goal lies outside the {} x {} map",
                    q.width, q.height
                ),
            ));
        }
        if !(q.optimal.is_finite() && q.optimal >= 0.0) {
            return Err(err(file, n, "the optimal length must be a number >= 0"));
        }
        queries.push(q);
    }
    Ok(queries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crlf_map_with_all_cell_kinds() {
        let text = "type octile\r\nheight 2\r\nwidth 4\r\nmap\r\n.GS@\r\nOTW.\r\n";
        let g = parse_map(text, "m.map").unwrap();
        assert_eq!((g.width(), g.height()), (4, 2));
        let free: Vec<bool> = (0..8).map(|i| g.is_free((i % 4, i / 4))).collect();
        assert_eq!(free, [true, true, true, false, false, false, false, true]);
    }

    #[test]
    fn short_row_names_file_and_line() {
        let text = "type octile\nheight 2\nwidth 3\nmap\n...\n..\n";
        let e = parse_map(text, "m.map").unwrap_err();
        assert_eq!(
            e.to_string(),
            "m.map:6: row 1 has 2 cells, the map is 3 wide"
        );
    }

    #[test]
    fn unknown_cell_and_missing_rows_and_bad_header() {
        let e = parse_map("type octile\nheight 1\nwidth 2\nmap\n.x\n", "a").unwrap_err();
        assert_eq!(e.line, 5);
        assert!(e.message.contains("`x` in column 2"), "{e}");
        let e = parse_map("type octile\nheight 3\nwidth 2\nmap\n..\n", "b").unwrap_err();
        assert_eq!(
            (e.line, e.message.as_str()),
            (5, "the map ends after 1 of its 3 rows")
        );
        let e = parse_map("type octile\nheight x\n", "c").unwrap_err();
        assert_eq!(e.line, 2);
        let e = parse_map("type octile\nheight 2\nmap\n", "d").unwrap_err();
        assert!(e.message.contains("no `width`"), "{e}");
        let e = parse_map("type octile\nheight 1\nwidth 1\nmap\n.\n@\n", "e").unwrap_err();
        assert_eq!(e.line, 6);
    }

    #[test]
    fn a_huge_header_with_a_short_body_is_an_error_not_an_allocation() {
        let e = parse_map("type octile\nheight 32768\nwidth 32768\nmap\n@\n", "h").unwrap_err();
        assert_eq!(e.line, 5);
        let e = parse_map("type octile\nheight 40000\nwidth 2\nmap\n", "h").unwrap_err();
        assert!(e.message.contains("1 to 32768"), "{e}");
    }

    #[test]
    fn scen_with_zero_length_query_and_crlf() {
        let text = "version 1\r\n0\tm.map\t4\t2\t0\t0\t3\t1\t3.41421356\r\n1\tm.map\t4\t2\t1\t1\t1\t1\t0\r\n";
        let q = parse_scen(text, "m.scen").unwrap();
        assert_eq!(q.len(), 2);
        assert_eq!((q[0].start, q[0].goal), ((0, 0), (3, 1)));
        assert!((q[0].optimal - 3.41421356).abs() < 1e-12);
        assert_eq!((q[1].start, q[1].goal, q[1].optimal), ((1, 1), (1, 1), 0.0));
    }

    #[test]
    fn malformed_scen_lines_name_the_line() {
        let e = parse_scen("version 1\n0\tm\t4\t2\t0\t0\t3\n", "s").unwrap_err();
        assert_eq!(e.line, 2);
        let e = parse_scen("version 1\n0\tm\t4\t2\t0\t0\t3\tz\t1\n", "s").unwrap_err();
        assert!(e.to_string().starts_with("s:2: goal y (column 8)"), "{e}");
        let e = parse_scen("version 1\n\n0\tm\t4\t2\t9\t0\t3\t1\t1\n", "s").unwrap_err();
        assert_eq!(e.line, 3);
    }

    #[test]
    fn ascii_body_reports_lines_from_its_offset() {
        let g = parse_ascii("..@\n.T.\n\n", "w.toml", 10).unwrap();
        assert_eq!((g.width(), g.height()), (3, 2));
        assert!(!g.is_free((1, 1)));
        let e = parse_ascii("...\n..\n", "w.toml", 10).unwrap_err();
        assert_eq!(e.line, 11);
    }
}
