//! Deep expressions on a stack that grows.
//!
//! The checker lets an expression nest 10,000 operators (a chain `1 + 1 + ...` nests one
//! per operator), and compiled code calls one closure per level, so a deep expression needs
//! more stack than the places that evaluate it (deep inside `solve` or Trans) may have left.
//! Every [`GROW_EVERY`]th level of an expression's tree, compiling (the IR and the compiled
//! code) and evaluating check
//! that [`RED_ZONE`] bytes of stack are left and continue on a new segment otherwise.
//! Expressions less deep than that, nearly all of them, run exactly as before.

use std::cell::Cell;

/// Levels of nesting between two checks of the stack.
pub(crate) const GROW_EVERY: u32 = 64;
/// The stack a check asks for: room for [`GROW_EVERY`] levels, with a wide margin.
const RED_ZONE: usize = 256 * 1024;
/// The size of a new stack segment.
const SEGMENT: usize = 4 * 1024 * 1024;

thread_local! {
    /// How deep in an expression's tree the compiler is.
    static LEVEL: Cell<u32> = const { Cell::new(0) };
}

/// Runs `f` (compiling one level of an expression) one level deeper; returns what it made
/// and whether this level is one where evaluation checks the stack.
pub(crate) fn level<T>(f: impl FnOnce() -> T) -> (T, bool) {
    let depth = LEVEL.with(|l| {
        let d = l.get() + 1;
        l.set(d);
        d
    });
    let check = depth % GROW_EVERY == 0;
    let made = if check { grow(f) } else { f() };
    LEVEL.with(|l| l.set(depth - 1));
    (made, check)
}

/// Runs `f` with at least [`RED_ZONE`] bytes of stack.
#[inline]
pub(crate) fn grow<T>(f: impl FnOnce() -> T) -> T {
    stacker::maybe_grow(RED_ZONE, SEGMENT, f)
}
