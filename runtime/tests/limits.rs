//! The limits that protect the machine: a range domain is not made until it is enumerated,
//! an enumeration larger than the limit is an error naming the limit, and so is Trans or
//! Final nested deeper than the depth limit.

mod common;
use common::{compile_str, run_err, run_with, trace_of};

#[test]
fn a_huge_range_domain_costs_nothing_until_it_is_enumerated() {
    let p = "domain Huge = 1..9223372036854775807\ndomain All = -9223372036854775807..9223372036854775807\n\
             fluent at: Huge = 5\nfluent seen(h: Huge): bool = false\n\
             action go(h: Huge) { effect { at := h; seen(h) := true; } }\n\
             proc main() { go(at * 1000000000000); report at, \" \", seen(5000000000000); }";
    let c = compile_str(p);
    let (events, r) = run_with(&c, "main", 1, Vec::new());
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(
        trace_of(&events),
        ["go(5000000000000)", "report: 5000000000000 true"]
    );
}

#[test]
fn enumerating_more_than_the_limit_is_an_error_naming_it() {
    let decl = "domain Big = 1..100000000\nfluent n: int = 0\naction a(b: Big) { }\n";
    for body in [
        "pick b in Big { a(b); }",
        "report count b in Big: b > n;",
        "test exists b in Big: b == 7;",
    ] {
        let msg = run_err(&format!("{decl}proc main() {{ {body} }}"));
        assert_eq!(
            msg,
            "enumerating domain `Big` (1..100000000) would visit 100000000 values, more than \
             the enumeration limit of 1000000",
            "{body}"
        );
    }
    // A `for` effect, in an action.
    let p = format!(
        "{decl}fluent m: int = 0\naction all {{ effect {{ for b in Big where b == 1 {{ m := b; }} }} }}\n\
         proc main() {{ all; }}"
    );
    assert!(run_err(&p).contains("the enumeration limit of 1000000"));
    // Raised, the same quantifier runs.
    let p = "domain Two = 1..2000000\nproc main() { report count b in Two: b % 500000 == 0; }";
    assert!(run_err(p).contains("would visit 2000000 values"));
    let mut c = compile_str(p);
    c.prog.limits.enumerate = 2_000_000;
    let (events, r) = run_with(&c, "main", 1, Vec::new());
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(trace_of(&events), ["report: 4"]);
}
