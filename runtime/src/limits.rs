//! The limits that protect the machine rather than budget the program: how deep Trans and
//! Final may nest, and how many values one enumeration of a domain may visit. Each has a
//! default, a command-line option to raise it, and an error that names both.

use crate::domain::Domain;
use crate::error::RunError;

/// At every level of [`Limits::depth`], Trans and Final make sure that at least this many
/// bytes of stack are left, and continue on a new stack segment of [`STACK_SEGMENT`] bytes
/// when not, so any depth up to the limit fits any thread's stack. It holds a level with
/// room for what the deepest level evaluates; `runtime/tests/limits.rs` measures a level
/// and checks the bound.
pub const STACK_RED_ZONE: usize = 256 * 1024;
/// The size of a stack segment added when less than [`STACK_RED_ZONE`] is left.
pub const STACK_SEGMENT: usize = 4 * 1024 * 1024;

/// The default of [`Limits::depth`].
pub const DEFAULT_DEPTH: u32 = 2_000;
/// The default of [`Limits::enumerate`].
pub const DEFAULT_ENUMERATE: u64 = 1_000_000;
/// The default of [`Limits::instant`].
pub const DEFAULT_INSTANT: u64 = 100_000;

/// Limits of evaluating a program, kept in its [`Program`](crate::ir::Program): set them
/// before running it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// How many procedure calls and nested `conc`, `pconc` and `with_ctrl` branches one
    /// computation of Trans or Final may be inside at once (`--max-depth`; default
    /// [`DEFAULT_DEPTH`]). A procedure that does an action before calling itself again is
    /// not inside that call any more when the call runs, so it needs no depth.
    pub depth: u32,
    /// How many values one `pick`, quantifier, aggregate or `for` effect may enumerate from a
    /// domain (`--max-enumerate`; default [`DEFAULT_ENUMERATE`]).
    pub enumerate: u64,
    /// How many transitions an online run may take at one simulated instant while a
    /// `wait_for` waits (`--max-instant-steps`; default [`DEFAULT_INSTANT`]): more means
    /// time stands still, typically a loop of actions without duration beside a wait.
    pub instant: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            depth: DEFAULT_DEPTH,
            enumerate: DEFAULT_ENUMERATE,
            instant: DEFAULT_INSTANT,
        }
    }
}

impl Limits {
    /// Ok when `dom` may be enumerated; else the error naming the domain and the limit.
    pub fn enumerable(&self, dom: &Domain) -> Result<(), RunError> {
        if dom.len() <= self.enumerate {
            return Ok(());
        }
        Err(RunError::new(format!(
            "enumerating domain {} would visit {} values, more than the enumeration limit of {}",
            dom.describe(),
            dom.len(),
            self.enumerate
        ))
        .with_hint("raise the limit with `--max-enumerate N`, or range over a smaller domain"))
    }

    /// The error of a run that took more than [`Limits::instant`] transitions at time `t`
    /// while a `wait_for` waited; `last` names the last action done then, if any.
    #[must_use]
    pub fn time_stands_still(&self, t: f64, last: Option<&str>) -> RunError {
        let why = match last {
            Some(a) => format!("; the last action done, `{a}`, takes no time"),
            None => "; no action was done".to_string(),
        };
        RunError::new(format!(
            "time stands still: more than {} steps at t = {} while a `wait_for` waits{why}",
            self.instant,
            crate::value::real(t)
        ))
        .with_hint(
            "give the actions of the loop a `duration` that lets time pass, or raise the \
             limit with `--max-instant-steps N`",
        )
    }

    /// The error of Trans or Final nested deeper than [`Limits::depth`].
    #[must_use]
    pub fn too_deep(&self) -> RunError {
        RunError::new(format!(
            "the program is nested deeper than the depth limit of {} procedure calls and \
             concurrent branches",
            self.depth
        ))
        .with_hint(
            "raise the limit with `--max-depth N`; a procedure that calls itself before doing \
             an action nests one level per call (do the action first)",
        )
    }
}
