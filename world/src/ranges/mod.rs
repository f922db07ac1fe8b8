//! The documented range of every numeric key of a scenario: its top level, `[params]`,
//! `[[robots]]`, the office (with its people, requests, doors, robots, navigation, drones
//! and laser) and the soccer field. Checks ([`crate::problem::Problems::range`]) and the
//! table of `docs/scenarios.md` both come from here; a test keeps the two equal.

mod office;
mod scenario;
mod soccer;

/// A full turn (rad) with room for a rounded 6.2832: the bound of angles that may be a turn.
pub const FULL_TURN: f64 = std::f64::consts::TAU + 1e-4;

/// Half a turn (rad) with room for a rounded 3.1416.
pub const HALF_TURN: f64 = std::f64::consts::PI + 1e-4;

/// One numeric key, what it means, its default and the values it may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeyRange {
    /// The dotted key from the scenario's top; `[]` stands for any index
    /// (`office.requests.scheduled[].at`).
    pub key: &'static str,
    /// What it is, with its unit.
    pub meaning: &'static str,
    /// Its default as written in a scenario; `-` when it must be given.
    pub default: &'static str,
    /// The smallest value accepted.
    pub lo: f64,
    /// The largest value accepted.
    pub hi: f64,
    /// Why the range is what it is.
    pub why: &'static str,
}

/// A key's entry (`const`, so the tables stay one line a key).
pub(crate) const fn key(
    key: &'static str,
    meaning: &'static str,
    default: &'static str,
    (lo, hi): (f64, f64),
    why: &'static str,
) -> KeyRange {
    KeyRange {
        key,
        meaning,
        default,
        lo,
        hi,
        why,
    }
}

impl KeyRange {
    /// The range as the docs and errors show it: `[0.0001, 0.1]`.
    #[must_use]
    pub fn range_text(&self) -> String {
        format!("[{}, {}]", number(self.lo), number(self.hi))
    }

    /// The hint of an error about this key: its meaning and why its range is what it is.
    #[must_use]
    pub fn hint(&self) -> String {
        format!("{}: {}", self.meaning, self.why)
    }
}

/// A bound as a person writes it: `0.0001`, `1000000`, `6.2833`, `9.2e18`.
#[must_use]
pub fn number(v: f64) -> String {
    if v.abs() >= 1e7 {
        return format!("{v:e}");
    }
    let s = format!("{v}");
    if s.len() > 8 { format!("{v:.4}") } else { s }
}

/// Every documented key, in the order of `docs/scenarios.md`.
pub fn all() -> impl Iterator<Item = &'static KeyRange> {
    scenario::KEYS
        .iter()
        .chain(office::KEYS)
        .chain(soccer::KEYS)
}

/// The entry of `key`, indices written out or not (`office.doors[3].close_rate`).
#[must_use]
pub fn find(key: &str) -> Option<&'static KeyRange> {
    let general = without_indices(key);
    all().find(|r| r.key == general)
}

/// `a[3].b[12]` as `a[].b[]`.
fn without_indices(key: &str) -> String {
    let mut out = String::with_capacity(key.len());
    let mut in_index = false;
    for c in key.chars() {
        match c {
            '[' => {
                in_index = true;
                out.push('[');
            }
            ']' => {
                in_index = false;
                out.push(']');
            }
            _ if in_index => {}
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_found_with_or_without_indices() {
        assert_eq!(find("params.dt").map(|r| r.key), Some("params.dt"));
        let at = find("office.requests.scheduled[12].at").map(|r| r.key);
        assert_eq!(at, Some("office.requests.scheduled[].at"));
        assert!(find("office.nothing").is_none());
    }

    #[test]
    fn every_range_is_ordered_every_key_once_and_every_default_inside() {
        let keys: Vec<&str> = all().map(|r| r.key).collect();
        for (i, r) in all().enumerate() {
            assert!(r.lo <= r.hi, "{}", r.key);
            assert!(!keys[..i].contains(&r.key), "{} twice", r.key);
            if let Ok(d) = r.default.parse::<f64>() {
                assert!(d >= r.lo && d <= r.hi, "{}: default {d} outside", r.key);
            }
        }
    }

    #[test]
    fn bounds_read_as_written() {
        assert_eq!(number(0.0001), "0.0001");
        assert_eq!(number(1e6), "1000000");
        assert_eq!(number(FULL_TURN), "6.2833");
        assert_eq!(number(1e12), "1e12");
    }
}
