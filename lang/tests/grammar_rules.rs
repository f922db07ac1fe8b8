//! A positive and a negative case for every grammar rule: the positive parses and checks
//! clean; the negative is rejected with the expected code.

use readylog_lang::Code;
use readylog_lang::check::{check, load};

/// Declarations every case may use.
const PRELUDE: &str = "domain Dir = { north, south }\ndomain Floor = 1..5\nfluent n: int = 0\nfluent p: vec2 = vec2(1.0, 2.0)\nfluent at(d: Dir): bool = false\nfluent maybe: Floor? = none\naction go(d: Dir) { requires not at(d); effect { at(d) := true; } }\naction inc { effect { n := n + 1; } }\n";

/// (rule, a valid snippet, an invalid snippet, the code the invalid one gets).
const CASES: &[(&str, &str, &str, Code)] = &[
    (
        "domain symbols",
        "domain C = { red, green }",
        "domain C = { red green }",
        Code::Syntax,
    ),
    (
        "domain range",
        "domain R = 0..3",
        "domain R = 0..",
        Code::Syntax,
    ),
    (
        "extern domain",
        "extern domain Room",
        "domain Room",
        Code::MissingDefinition,
    ),
    (
        "fluent",
        "fluent m: real = 1.5",
        "fluent m real = 1.5",
        Code::Syntax,
    ),
    (
        "parameterised fluent",
        "fluent c(f: Floor): int = 0",
        "fluent c(f Floor): int = 0",
        Code::Syntax,
    ),
    (
        "sensed fluent",
        "sensed fluent temp: real",
        "sensed fluent temp: real = true",
        Code::TypeMismatch,
    ),
    (
        "shared fluent",
        "shared fluent claimed(d: Dir): Robot? = none",
        "shared fluent claimed(d: Dir): Robot = none",
        Code::TypeMismatch,
    ),
    (
        "continuous fluent",
        "continuous fluent x: real = 0.0\naction mv { effect { x := linear(0.0, 1.0); } }",
        "continuous fluent x: real = 0.0\nfn f(): real = linear(0.0, 1.0)",
        Code::Misplaced,
    ),
    (
        "init",
        "fluent c(f: Floor): int = 0\ninit c(2) = 5;",
        "fluent c(f: Floor): int = 0\ninit c(9) = 5;",
        Code::OutOfRange,
    ),
    (
        "fn",
        "fn twice(k: int): int = 2 * k",
        "fn twice(k: int): int = 2 * j",
        Code::UnknownName,
    ),
    (
        "extern fn",
        "extern fn cost(a: Dir): real",
        "fn cost(a: Dir): real",
        Code::MissingDefinition,
    ),
    (
        "import",
        "",
        "import \"missing_file.rlg\";",
        Code::ImportMissing,
    ),
    (
        "action requires/effect",
        "action stop { requires n > 0; effect { n := 0; } }",
        "action stop { requires n; effect { n := 0; } }",
        Code::NonBoolCondition,
    ),
    (
        "action outcomes",
        "action flip { outcome h prob 0.5 { n := 1; } outcome t prob 0.5 { } }",
        "action flip { outcome h prob 0.5 { n := 1; } outcome t prob 0.4 { } }",
        Code::ProbSum,
    ),
    (
        "outcome requires/observe",
        "action try { outcome ok prob 1.0 requires n < 3 observe n > 0 { } }",
        "action try { outcome ok prob 1.0 requires n observe n > 0 { } }",
        Code::NonBoolCondition,
    ),
    (
        "sensing action",
        "sensed fluent door: bool\naction look senses door;",
        "action look senses nothing;",
        Code::UnknownName,
    ),
    (
        "durative action",
        "action wait5 { duration 5.0; }",
        "action wait5 { duration true; }",
        Code::TypeMismatch,
    ),
    (
        "exogenous action",
        "exogenous action bump { effect { n := n + 1; } }",
        "exogenous action bump { effect { nn := 1; } }",
        Code::UnknownName,
    ),
    (
        "effect if/for",
        "action reset { effect { for d in Dir where at(d) { at(d) := false; } if n > 0 { n := 0; } } }",
        "action reset { effect { for d in Dir { at(d) := 1; } } }",
        Code::TypeMismatch,
    ),
    (
        "reward",
        "reward = n * 2;",
        "reward = at(north);",
        Code::TypeMismatch,
    ),
    (
        "reward leaves",
        "reward leaves = if n > 3 then 10 else 0;",
        "reward leaves = ;",
        Code::Syntax,
    ),
    (
        "proc",
        "proc twice(k: int) { inc; inc; }",
        "proc twice(k: int) { inc; inc }",
        Code::Syntax,
    ),
    (
        "call",
        "proc main() { go(north); inc; }",
        "proc main() { go(up); }",
        Code::UnknownName,
    ),
    (
        "test",
        "proc main() { test n == 0; }",
        "proc main() { test n; }",
        Code::NonBoolCondition,
    ),
    (
        "if else if",
        "proc main() { if n > 1 { inc; } else if n > 0 { nil; } else { inc; } }",
        "proc main() { if n { inc; } }",
        Code::NonBoolCondition,
    ),
    (
        "while",
        "proc main() { while n < 3 { inc; } }",
        "proc main() { while n < 3 inc; }",
        Code::Syntax,
    ),
    (
        "loop",
        "proc main() { loop { inc; } }",
        "proc main() { loop inc; }",
        Code::Syntax,
    ),
    (
        "choose",
        "proc main() { choose { inc; } or { go(south); } }",
        "proc main() { choose { inc; } or inc; }",
        Code::Syntax,
    ),
    (
        "pick",
        "proc main() { pick d in Dir where not at(d) { go(d); } }",
        "proc main() { pick d in n { go(d); } }",
        Code::WrongKind,
    ),
    (
        "star",
        "proc main() { star { inc; } }",
        "proc main() { star inc; }",
        Code::Syntax,
    ),
    (
        "conc",
        "proc main() { conc { inc; } and { go(north); } }",
        "proc main() { conc { inc; } and go(north); }",
        Code::Syntax,
    ),
    (
        "pconc/whenever",
        "proc main() { pconc { whenever n > 2 { go(north); } } then { inc; } }",
        "proc main() { pconc { whenever n { go(north); } } then { inc; } }",
        Code::NonBoolCondition,
    ),
    (
        "with_ctrl",
        "proc main() { with_ctrl n < 5 { inc; } }",
        "proc main() { with_ctrl 5 { inc; } }",
        Code::NonBoolCondition,
    ),
    (
        "wait_for",
        "proc main() { wait_for n > 2; }",
        "proc main() { wait_for n; }",
        Code::NonBoolCondition,
    ),
    (
        "prob",
        "proc main() { prob 0.3 { inc; } else { nil; } }",
        "proc main() { prob 1.3 { inc; } }",
        Code::ProbRange,
    ),
    (
        "solve",
        "proc main() { solve (horizon: 3, discount: 0.9, budget: 100) { inc; } }",
        "proc main() { solve (horizon: -1) { inc; } }",
        Code::BadHorizon,
    ),
    (
        "search",
        "proc main() { search (budget: 50) { inc; } search { nil; } }",
        "proc main() { search (horizon: 2) { inc; } }",
        Code::PlanOption,
    ),
    (
        "let/report",
        "proc main() { let k = n + 1; report \"k is\", k; }",
        "proc main() { let k = n + 1; report \"k is\", kk; }",
        Code::UnknownName,
    ),
    (
        "fail/nil",
        "proc main() { choose { fail; } or { nil; } }",
        "proc main() { fail }",
        Code::Syntax,
    ),
    (
        "literals",
        "fn f(): text = \"a\\tb\"\nfn g(): real = 1.0e3 + 2",
        "fn f(): int = 1.",
        Code::Syntax,
    ),
    (
        "vectors and fields",
        "fn f(): real = p.x + dist(p, vec2(0.0, 0.0))",
        "fn f(): real = p.w",
        Code::UnknownField,
    ),
    (
        "lists and index",
        "fn f(): int = [1, 2, 3][1] + len([4])",
        "fn f(): int = [1, 2][true]",
        Code::TypeMismatch,
    ),
    (
        "optionals",
        "fn f(): int = (maybe ?? 1) + maybe!",
        "fn f(): int = maybe + 1",
        Code::OptionalUse,
    ),
    (
        "arithmetic",
        "fn f(): int = 7 div 2 + 7 % 2 - -1 * 3",
        "fn f(): int = 7 div 2.5",
        Code::TypeMismatch,
    ),
    (
        "comparison and logic",
        "fn f(): bool = not (n >= 1 and n != 3 or n < 0)",
        "fn f(): bool = n and true",
        Code::NonBoolCondition,
    ),
    (
        "if then else",
        "fn f(): int = if n > 0 then 1 else 2",
        "fn f(): int = if n > 0 then 1 else true",
        Code::TypeMismatch,
    ),
    (
        "quantifiers",
        "fn f(): bool = exists d in Dir: at(d) or forall d in Dir: not at(d)",
        "fn f(): bool = exists d in Dir: n",
        Code::NonBoolCondition,
    ),
    (
        "aggregates",
        "fn f(): int = (count d in Dir: at(d)) + (sum k in Floor: k)",
        "fn f(): int = sum d in Dir: at(d)",
        Code::TypeMismatch,
    ),
    (
        "argmin and in",
        "fn f(): Dir = argmin d in Dir: 1\nfn g(): bool = 2 in [1, 2]",
        "fn g(): bool = 2 in 3",
        Code::TypeMismatch,
    ),
];

fn codes(text: &str) -> Vec<Code> {
    let (program, diags) = load("case.rlg", text.to_string(), &mut |_| {
        Err("no such file".into())
    });
    if !diags.is_empty() {
        return diags.iter().map(|d| d.code).collect();
    }
    check(&program).1.iter().map(|d| d.code).collect()
}

#[test]
fn every_rule_accepts_its_valid_case() {
    for (rule, good, _, _) in CASES {
        let found = codes(&format!("{PRELUDE}{good}\n"));
        assert!(
            found.is_empty(),
            "{rule}: valid case rejected with {found:?}"
        );
    }
}

#[test]
fn every_rule_rejects_its_invalid_case_with_the_right_code() {
    for (rule, _, bad, code) in CASES {
        let found = codes(&format!("{PRELUDE}{bad}\n"));
        assert!(
            found.contains(code),
            "{rule}: expected {code:?}, found {found:?}"
        );
    }
}
