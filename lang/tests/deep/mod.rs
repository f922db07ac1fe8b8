//! Generated programs of the shapes that used to exhaust the stack (issue 16), at a chosen
//! size: nesting shapes by their levels of nesting, chains by their number of operators.

#![allow(
    dead_code,
    reason = "each test file uses a different subset of the shapes"
)]

use readylog_lang::parser::{MAX_EXPR_DEPTH, MAX_NESTING};

/// Declarations every shape may use.
pub const PRELUDE: &str = "fluent x: int = 0\nfluent o: int? = none\nfluent p: vec2 = vec2(1.0, 2.0)\n\
    domain D = { d1, d2 }\naction a { effect { x := x + 1; } }\n";

/// The deepest nesting the limit accepts.
pub const UNDER: usize = MAX_NESTING;
/// Far past the nesting limit.
pub const OVER: usize = 10_000;

/// The longest chain the limit accepts (a chain of n operators nests n of them).
pub const CHAIN_UNDER: usize = MAX_EXPR_DEPTH;
/// Far past the depth limit.
pub const CHAIN_OVER: usize = 100_000;

/// A shape: its name and how to make it with `n` levels (or operators).
pub type Shape = (&'static str, fn(usize) -> String);

/// The nesting shapes; each has `n` levels counting the procedure's or the effect's block.
pub const NESTING: &[Shape] = &[
    ("nested while", nested_while),
    ("nested choose", nested_choose),
    ("nested if", nested_if),
    ("else if chain", else_if_chain),
    ("parentheses", parentheses),
    ("nested calls", nested_calls),
    ("if-then-else expressions", if_exprs),
    ("quantifiers", quantifiers),
    ("not operators", nots),
    ("minus operators", minuses),
    ("list types", list_types),
    ("effect ifs", effect_ifs),
    ("parenthesised ladder", ladder),
];

/// The chain shapes: `n` operators in one flat expression.
pub const CHAINS: &[Shape] = &[("+ chain", plus_chain), ("?? chain", coalesce_chain)];

fn proc_with(body: &str) -> String {
    format!("{PRELUDE}proc main() {{ {body} }}\n")
}

fn fn_with(ty: &str, body: &str) -> String {
    format!("{PRELUDE}fn f(): {ty} = {body}\n")
}

/// `n - 1` nested `while` in the procedure's block.
pub fn nested_while(n: usize) -> String {
    let k = n - 1;
    proc_with(&format!(
        "{}a;{}",
        "while x < 10 { ".repeat(k),
        " }".repeat(k)
    ))
}

/// `n - 1` nested `choose`.
pub fn nested_choose(n: usize) -> String {
    let k = n - 1;
    proc_with(&format!(
        "{}a;{}",
        "choose { ".repeat(k),
        " } or { a; }".repeat(k)
    ))
}

/// `n - 1` nested `if ... else`.
pub fn nested_if(n: usize) -> String {
    let k = n - 1;
    proc_with(&format!(
        "{}a;{}",
        "if x < 10 { ".repeat(k),
        " } else { a; }".repeat(k)
    ))
}

/// An `if` followed by `n - 2` times `else if` (each one level) and an `else` block.
pub fn else_if_chain(n: usize) -> String {
    let k = n - 2;
    proc_with(&format!(
        "if x == 0 {{ a; }}{} else {{ a; }}",
        " else if x == 1 { a; }".repeat(k)
    ))
}

/// `n` parentheses around a number.
pub fn parentheses(n: usize) -> String {
    fn_with("int", &format!("{}1{}", "(".repeat(n), ")".repeat(n)))
}

/// `n` nested calls `abs(abs(...))`.
pub fn nested_calls(n: usize) -> String {
    fn_with("int", &format!("{}1{}", "abs(".repeat(n), ")".repeat(n)))
}

/// `n` nested `if ... then ... else` expressions.
pub fn if_exprs(n: usize) -> String {
    fn_with("int", &format!("{}0", "if x > 0 then 1 else ".repeat(n)))
}

/// `n` nested quantifiers.
pub fn quantifiers(n: usize) -> String {
    fn_with("bool", &format!("{}true", "exists d in D: ".repeat(n)))
}

/// `n` prefix `not`.
pub fn nots(n: usize) -> String {
    fn_with("bool", &format!("{}true", "not ".repeat(n)))
}

/// `n` prefix `-`.
pub fn minuses(n: usize) -> String {
    fn_with("int", &format!("{}1", "- ".repeat(n)))
}

/// A fluent of type `list<list<...int...>>` with `n` type arguments.
pub fn list_types(n: usize) -> String {
    let k = n;
    let ty = format!("{}int{}", "list<".repeat(k), ">".repeat(k));
    format!("{PRELUDE}extern sensed fluent deep: {ty}\n")
}

/// An action whose effect block holds `n - 2` nested effect `if`s.
pub fn effect_ifs(n: usize) -> String {
    let k = n - 2;
    let body = format!("{}x := 1;{}", "if x > 0 { ".repeat(k), " }".repeat(k));
    format!("{PRELUDE}action set {{ effect {{ {body} }} }}\n")
}

/// `n` parentheses, each holding the next level beside operators of other precedences,
/// so the checker climbs a ladder of precedence at every level.
pub fn ladder(n: usize) -> String {
    let mut e = String::from("x > 0");
    for i in 0..n {
        e = match i % 3 {
            0 => format!("(x > 0 or {e})"),
            1 => format!("(x > 0 and {e})"),
            _ => format!("(x + 1 * 2 > 0 == {e})"),
        };
    }
    fn_with("bool", &e)
}

/// A flat chain `1 + 1 + ...` of `n` operators.
pub fn plus_chain(n: usize) -> String {
    fn_with("int", &vec!["1"; n + 1].join(" + "))
}

/// A flat chain `o ?? o ?? ... ?? 0` of `n` operators.
pub fn coalesce_chain(n: usize) -> String {
    fn_with("int", &format!("{}0", "o ?? ".repeat(n)))
}
