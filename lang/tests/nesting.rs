//! The checker and the formatter are bounded (issue 16): every shape that used to exhaust
//! the stack is accepted up to the limits and reported past them (E0125), and the passes fit
//! in a quarter of the stack the command line gives them (its main thread has 8 MiB).

mod deep;

use deep::{CHAIN_OVER, CHAIN_UNDER, CHAINS, NESTING, OVER, Shape, UNDER};
use readylog_lang::check::check_source;
use readylog_lang::fmt::format_file;
use readylog_lang::parser::{MAX_EXPR_DEPTH, MAX_NESTING};
use readylog_lang::{Code, Diagnostic, parse};

/// The stack the passes must fit in: a quarter of the 8 MiB main thread `readylog check`
/// and `readylog fmt` run on.
const STACK: usize = 2 * 1024 * 1024;

// The flat chain of 10,000 operators must fit.
const _: () = assert!(CHAIN_UNDER >= 10_000);

/// Runs `f` on a thread with `STACK` bytes of stack (a stack overflow aborts the test).
fn on_small_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(STACK)
        .spawn(f)
        .expect("a thread")
        .join()
        .expect("the thread ends without a panic")
}

/// The diagnostics `check` gives for `text`.
fn check(text: String) -> Vec<Diagnostic> {
    check_source("deep.rlg", text).1
}

/// Formats `text` twice (the second time from the first's output); both must parse.
fn format_twice(text: &str) -> (String, String) {
    let file = parse(0, text).expect("parses");
    let once = format_file(&file, text);
    let again = parse(0, &once).expect("the formatted text parses");
    let twice = format_file(&again, &once);
    (once, twice)
}

/// Checks and formats each shape at `size` on the small stack; all must be clean.
fn accepted(shapes: &[Shape], size: usize) {
    for &(name, make) in shapes {
        let text = make(size);
        let (diags, (once, twice)) =
            on_small_stack(move || (check(text.clone()), format_twice(&text)));
        let shown: Vec<&str> = diags.iter().map(|d| d.message.as_str()).collect();
        assert!(diags.is_empty(), "{name} at {size}: {shown:?}");
        assert_eq!(
            once, twice,
            "{name} at {size}: formatting is not idempotent"
        );
    }
}

/// Each shape at `size` is one E0125 from `check` and from the parser (so `fmt` refuses it).
fn rejected(shapes: &[Shape], size: usize) {
    for &(name, make) in shapes {
        let text = make(size);
        let (diags, parsed) = on_small_stack(move || (check(text.clone()), parse(0, &text).err()));
        let codes: Vec<Code> = diags.iter().map(|d| d.code).collect();
        assert_eq!(codes, vec![Code::TooDeep], "{name} at {size}: {diags:?}");
        let parsed: Vec<Code> = parsed.unwrap_or_default().iter().map(|d| d.code).collect();
        assert_eq!(parsed, vec![Code::TooDeep], "{name} at {size}");
    }
}

#[test]
fn nesting_at_the_limit_checks_and_formats() {
    accepted(NESTING, UNDER);
}

#[test]
fn nesting_one_past_the_limit_is_an_error() {
    rejected(NESTING, UNDER + 1);
}

#[test]
fn nesting_far_past_the_limit_is_an_error() {
    rejected(NESTING, OVER);
}

#[test]
fn flat_chains_at_the_limit_check_and_format() {
    accepted(CHAINS, CHAIN_UNDER);
}

#[test]
fn flat_chains_past_the_limit_are_an_error() {
    rejected(CHAINS, CHAIN_UNDER + 1);
    rejected(CHAINS, CHAIN_OVER);
}

#[test]
fn errors_point_at_the_first_bracket_past_the_limit() {
    let text = deep::parentheses(OVER);
    let diags = check(text.clone());
    let (at, before) = (diags[0].span.start, &text[..diags[0].span.start]);
    let open = before.matches('(').count() - before.matches(')').count();
    assert_eq!((&text[at..=at], open), ("(", MAX_NESTING), "{:?}", diags[0]);
    let limit = format!("at most {MAX_NESTING} levels");
    assert!(diags[0].message.contains(&limit), "{}", diags[0].message);
    let chain = deep::plus_chain(CHAIN_OVER);
    let diags = check(chain.clone());
    assert_eq!(&chain[diags[0].span.start..diags[0].span.end], "+");
    let limit = format!("more than {MAX_EXPR_DEPTH} operators");
    assert!(diags[0].message.contains(&limit), "{}", diags[0].message);
}

/// `n` functions each calling the next (`calls` times), the last one calling `last`.
fn fn_chain(n: usize, calls: usize, last: &str) -> String {
    let mut text = String::new();
    for i in 0..n {
        let call = vec![format!("f{}()", i + 1); calls].join(" + ");
        text.push_str(&format!("fn f{i}(): int = {call}\n"));
    }
    text.push_str(&format!("fn f{n}(): int = {last}\n"));
    text
}

#[test]
fn a_doubling_chain_of_functions_is_checked_at_once() {
    // 25 functions each calling the next twice: the old search for cycles took 2^25 steps.
    assert_eq!(check(fn_chain(25, 2, "0")), Vec::new());
    let closed = check(fn_chain(25, 2, "f0()"));
    assert_eq!(closed.len(), 1, "{closed:?}");
    assert_eq!(closed[0].code, Code::RecursiveFn);
}

#[test]
fn a_chain_of_fifty_thousand_functions_is_checked() {
    let text = fn_chain(50_000, 1, "0");
    assert_eq!(on_small_stack(move || check(text)), Vec::new());
    let text = fn_chain(50_000, 1, "f0()");
    let closed = on_small_stack(move || check(text));
    assert_eq!(closed.len(), 1, "{closed:?}");
    assert!(
        closed[0].message.contains("f0 -> f1 -> f2"),
        "{}",
        closed[0].message
    );
}
