//! Unit tests of the formatter's layout: declarations, blocks, comments, blank lines and
//! `else if`; `expr` tests expressions.

mod expr;

use super::format_file;
use crate::parser::parse;

/// Formats `src`, asserting that the result parses to the same tree and is a fixed point.
pub(super) fn fmt(src: &str) -> String {
    let file = parse(0, src).unwrap_or_else(|e| panic!("input does not parse: {e:?}"));
    let out = format_file(&file, src);
    let again = parse(0, &out).unwrap_or_else(|e| panic!("output does not parse: {e:?}\n{out}"));
    assert_eq!(again, file, "round trip changed the tree:\n{out}");
    assert_eq!(format_file(&again, &out), out, "not idempotent");
    out
}

#[test]
fn canonical_layout() {
    let src = "domain Dir = {north,south}\nfluent rx: int = 1;\nfluent f(d: Dir): list<int?> \
               = [1]\ninit f(north) = [2];\nreward leaves = 1;\naction move(d: Dir) { requires \
               rx > 0; outcome moved prob 0.8 { rx := rx + 1; } outcome stuck prob 0.2 { } }\n\
               proc main() { choose { move(north); } or { nil; } solve (horizon: 8) { search \
               { star { } } } }\n";
    let want = "\
domain Dir = { north, south }
fluent rx: int = 1
fluent f(d: Dir): list<int?> = [1]
init f(north) = [2];
reward leaves = 1;
action move(d: Dir) {
  requires rx > 0;
  outcome moved prob 0.8 { rx := rx + 1; }
  outcome stuck prob 0.2 { }
}
proc main() {
  choose {
    move(north);
  } or {
    nil;
  }
  solve (horizon: 8) {
    search {
      star { }
    }
  }
}
";
    assert_eq!(fmt(src), want);
}

#[test]
fn else_if_chains_stay_chains() {
    let src = "proc p() { if a { x; } else if b { y; } else { z; } if c { } else { } }\n\
               action a { effect { if c { f := 1; } else if d { f := 2; } else { f := 3; } } }";
    let want = "\
proc p() {
  if a {
    x;
  } else if b {
    y;
  } else {
    z;
  }
  if c { } else { }
}
action a {
  effect {
    if c { f := 1; } else if d { f := 2; } else { f := 3; }
  }
}
";
    assert_eq!(fmt(src), want);
}

#[test]
fn effect_blocks_of_assignments_share_a_line_when_they_fit() {
    let long = "a_rather_long_fluent_name := another_long_name + yet_another_long_name;";
    let src = format!(
        "action a {{ effect {{ x := 1; y := 2; }} outcome o prob 1.0 {{ {long} {long} }} }}"
    );
    let want = format!(
        "action a {{\n  effect {{ x := 1; y := 2; }}\n  outcome o prob 1.0 {{\n    {long}\n    \
         {long}\n  }}\n}}\n"
    );
    assert_eq!(fmt(&src), want);
    // A comment or a nested `if`/`for` keeps one effect per line.
    let src = "action a { effect { x := 1; /* c */ } effect { for r in R { f(r) := 0; } } }";
    let want = "\
action a {
  effect {
    x := 1; /* c */
  }
  effect {
    for r in R { f(r) := 0; }
  }
}
";
    assert_eq!(fmt(src), want);
}

#[test]
fn comments_lead_trail_and_close_blocks() {
    let src = "// header\n\n/* two */ fluent a: int = 1 // trailing\nproc p() { // opens\n  \
               x; /* after x */\n  y := 1;\n  // before the brace\n}\n// at the end\n";
    let src = src.replace("y := 1;", "let y = 1;");
    let want = "\
// header

/* two */
fluent a: int = 1 // trailing
proc p() {
  // opens
  x; /* after x */
  let y = 1;
  // before the brace
}
// at the end
";
    assert_eq!(fmt(&src), want);
}

#[test]
fn comments_inside_expressions_move_to_the_end_of_the_line() {
    let src = "fn f(): int = 1 + // one\n  2\nfn g(): int = 3 /* in */ + 4 /* out */\n";
    let want = "fn f(): int = 1 + 2 // one\nfn g(): int = 3 + 4 /* in */ /* out */\n";
    assert_eq!(fmt(src), want);
    // After a line comment nothing more fits on the line.
    let src = "fn f(): int = 1 + // one\n  2 /* two */\nfluent x: int\n";
    assert_eq!(
        fmt(src),
        "fn f(): int = 1 + 2 // one\n/* two */\nfluent x: int\n"
    );
}

#[test]
fn comments_in_effect_blocks_stay_in_their_block() {
    let src = "action a { effect { if c { f := 1; // one\n // end of then\n } else { // else\n \
               g := 2; } } }";
    let want = "\
action a {
  effect {
    if c {
      f := 1; // one
      // end of then
    } else {
      // else
      g := 2;
    }
  }
}
";
    assert_eq!(fmt(src), want);
    // An empty `else` is not in the tree; its comment stays after the `if`.
    let src = "action a { effect { if c { } else { /* e */ } } }";
    assert_eq!(
        fmt(src),
        "action a {\n  effect {\n    if c { } /* e */\n  }\n}\n"
    );
}

#[test]
fn at_most_one_blank_line_where_the_source_had_some() {
    let src = "fluent a: int\n\n\n\nfluent b: int\nfluent c: int\nproc p() {\n\n  x;\n\n\n  \
               y;\n\n}\n\n";
    let want = "fluent a: int\n\nfluent b: int\nfluent c: int\nproc p() {\n  x;\n\n  y;\n}\n";
    assert_eq!(fmt(src), want);
}

#[test]
fn optional_parentheses_follow_the_tree() {
    let src = "fluent f(): int\naction a() senses f\naction b;\nproc p { a(); b; search () { } \
               search { } }";
    let want = "\
fluent f(): int
action a() senses f
action b
proc p() {
  a();
  b;
  search () { }
  search { }
}
";
    assert_eq!(fmt(src), want);
}

#[test]
fn empty_file_stays_empty() {
    assert_eq!(fmt(""), "");
    assert_eq!(fmt("  \n\n"), "");
    assert_eq!(fmt("// only\n"), "// only\n");
}
