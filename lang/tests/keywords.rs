//! Keywords end at a word boundary everywhere (issue 16): `sensedfluent` is not
//! `sensed fluent`, nor `exogenousaction` `exogenous action`.

use readylog_lang::Code;
use readylog_lang::check::check_source;

fn codes(text: &str) -> Vec<Code> {
    let (_, diags) = check_source("k.rlg", format!("{text}\n"));
    diags.into_iter().map(|d| d.code).collect()
}

#[test]
fn a_keyword_glued_to_the_next_word_is_not_that_keyword() {
    for glued in [
        "sensedfluent x: int = 0",
        "sharedfluent x: int = 0",
        "continuousfluent x: real = 0.0",
        "exogenousaction bell;",
        "externfn f(): int",
        "reward leavesx = 1;",
    ] {
        assert_eq!(codes(glued), vec![Code::Syntax], "{glued}");
    }
}

#[test]
fn the_keywords_apart_still_work() {
    for apart in [
        "sensed fluent x: int = 0",
        "shared fluent x: int = 0",
        "continuous fluent x: real = 0.0",
        "exogenous action bell;",
        "extern fn f(): int",
        "reward leaves = 1;",
    ] {
        assert_eq!(codes(apart), Vec::<Code>::new(), "{apart}");
    }
}
