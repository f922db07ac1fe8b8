//! Run-time values: what fluents, locals and expressions hold.

use std::fmt;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

/// A value. Reals compare and hash by their bits, so states can be memoised.
#[derive(Clone, Debug, Default)]
pub enum Value {
    /// `bool`
    Bool(bool),
    /// `int` and integer-range domain members.
    Int(i64),
    /// `real`
    Real(f64),
    /// `text`
    Text(Arc<str>),
    /// A domain symbol, by its index in the program's symbol table.
    Sym(u32),
    /// `vec2`
    Vec2(f64, f64),
    /// `vec3`
    Vec3(f64, f64, f64),
    /// `pose(x, y, theta)`
    Pose(f64, f64, f64),
    /// `list<T>`
    List(Arc<[Value]>),
    /// `none`
    #[default]
    None,
    /// A continuous fluent's trajectory, evaluated at the current time when read.
    Traj(Traj),
}

/// Copies `src` into `dst` (of the same length) value by value: a number, flag or symbol
/// over one of the same kind is overwritten in place, anything else cloned.
pub(crate) fn copy_values(dst: &mut [Value], src: &[Value]) {
    for (d, s) in dst.iter_mut().zip(src) {
        match (d, s) {
            (Value::Int(a), Value::Int(b)) => *a = *b,
            (Value::Bool(a), Value::Bool(b)) => *a = *b,
            (Value::Sym(a), Value::Sym(b)) => *a = *b,
            (Value::Real(a), Value::Real(b)) => *a = *b,
            (d, s) => d.clone_from(s),
        }
    }
}

/// A continuous fluent's value as a function of time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Traj {
    /// `linear(v0, rate)` started at `t0`: v0 + rate * (t - t0).
    Linear {
        /// The value at `t0`.
        v0: f64,
        /// Change per second.
        rate: f64,
        /// When it was assigned.
        t0: f64,
    },
    /// `toward(from, to, speed)` started at `t0`: moves at `speed` and stops at `to`.
    Toward {
        /// The value at `t0`.
        from: f64,
        /// The target.
        to: f64,
        /// Speed, in units per second (non-negative).
        speed: f64,
        /// When it was assigned.
        t0: f64,
    },
}

impl Traj {
    /// The value at time `t`.
    #[must_use]
    pub fn at(&self, t: f64) -> f64 {
        match *self {
            Traj::Linear { v0, rate, t0 } => v0 + rate * (t - t0),
            Traj::Toward {
                from,
                to,
                speed,
                t0,
            } => {
                let d = speed.abs() * (t - t0).max(0.0);
                if (to - from).abs() <= d {
                    to
                } else {
                    from + d * (to - from).signum()
                }
            }
        }
    }

    /// The pieces (start time, value, rate) on which the trajectory is linear, from `t`.
    #[must_use]
    pub fn pieces(&self, t: f64) -> Vec<(f64, f64, f64)> {
        match *self {
            Traj::Linear { rate, .. } => vec![(t, self.at(t), rate)],
            Traj::Toward {
                from,
                to,
                speed,
                t0,
            } => {
                let arrive = if speed > 0.0 {
                    t0 + (to - from).abs() / speed
                } else {
                    f64::INFINITY
                };
                if t >= arrive {
                    vec![(t, to, 0.0)]
                } else {
                    vec![
                        (t, self.at(t), speed.abs() * (to - from).signum()),
                        (arrive, to, 0.0),
                    ]
                }
            }
        }
    }
}

impl Value {
    /// The value as a real, for numbers.
    #[must_use]
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Int(i) => Some(*i as f64),
            Value::Real(r) => Some(*r),
            _ => None,
        }
    }

    /// The value as a bool.
    #[must_use]
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Value::Bool(b) => Some(*b),
            _ => None,
        }
    }

    fn key(&self) -> (u8, [u64; 3]) {
        let b = |x: f64| x.to_bits();
        match self {
            Value::Bool(v) => (0, [u64::from(*v), 0, 0]),
            Value::Int(v) => (1, [*v as u64, 0, 0]),
            Value::Real(v) => (2, [b(*v), 0, 0]),
            Value::Sym(v) => (4, [u64::from(*v), 0, 0]),
            Value::Vec2(x, y) => (5, [b(*x), b(*y), 0]),
            Value::Vec3(x, y, z) => (6, [b(*x), b(*y), b(*z)]),
            Value::Pose(x, y, t) => (7, [b(*x), b(*y), b(*t)]),
            Value::None => (9, [0; 3]),
            Value::Traj(Traj::Linear { v0, rate, t0 }) => (10, [b(*v0), b(*rate), b(*t0)]),
            Value::Traj(Traj::Toward {
                from,
                to,
                speed,
                t0,
            }) => (11, [b(*from), b(*to), b(speed + t0 * 1e-7)]),
            Value::Text(_) | Value::List(_) => (3, [0; 3]),
        }
    }
}

impl PartialEq for Value {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Value::Text(a), Value::Text(b)) => a == b,
            (Value::List(a), Value::List(b)) => a == b,
            (Value::Traj(a), Value::Traj(b)) => a == b,
            _ => self.key() == other.key(),
        }
    }
}

impl Eq for Value {}

impl Hash for Value {
    fn hash<H: Hasher>(&self, state: &mut H) {
        match self {
            Value::Text(t) => t.hash(state),
            Value::List(l) => l.hash(state),
            _ => self.key().hash(state),
        }
    }
}

/// Writes a value as the user wrote it; symbols need the program's names.
pub struct Shown<'a> {
    /// The value.
    pub value: &'a Value,
    /// Symbol names by index.
    pub symbols: &'a [String],
}

impl fmt::Display for Shown<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.value {
            Value::Bool(b) => write!(f, "{b}"),
            Value::Int(i) => write!(f, "{i}"),
            Value::Real(r) => write!(f, "{}", real(*r)),
            Value::Text(t) => write!(f, "{t}"),
            Value::Sym(s) => f.write_str(self.symbols.get(*s as usize).map_or("?", String::as_str)),
            Value::Vec2(x, y) => write!(f, "vec2({}, {})", real(*x), real(*y)),
            Value::Vec3(x, y, z) => write!(f, "vec3({}, {}, {})", real(*x), real(*y), real(*z)),
            Value::Pose(x, y, t) => write!(f, "pose({}, {}, {})", real(*x), real(*y), real(*t)),
            Value::None => f.write_str("none"),
            Value::List(items) => {
                f.write_str("[")?;
                for (i, v) in items.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(
                        f,
                        "{}",
                        Shown {
                            value: v,
                            symbols: self.symbols
                        }
                    )?;
                }
                f.write_str("]")
            }
            Value::Traj(t) => write!(f, "{t:?}"),
        }
    }
}

/// A real printed so that it reads back as a real (`1.0`, not `1`).
#[must_use]
pub fn real(r: f64) -> String {
    let s = format!("{r}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}
