//! End-to-end tests of `readylog check`: exit codes, rendering, JSON, bad files.

use std::path::PathBuf;
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("runs")
}

fn temp_file(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-cli-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, bytes).expect("write");
    path
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn clean_program_exits_zero_and_says_ok() {
    let p = temp_file(
        "clean.rlg",
        b"fluent x: int = 0\naction inc { effect { x := x + 1; } }\nproc main() { inc; }\n",
    );
    let out = readylog(&["check", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains(": ok"));
}

#[test]
fn errors_exit_two_with_location_caret_and_hint() {
    let p = temp_file(
        "bad.rlg",
        b"fluent holding: bool = false\nproc main() {\n  test holdng;\n}\n",
    );
    let out = readylog(&["check", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("error[E0100]: unknown name `holdng`"), "{err}");
    assert!(err.contains("bad.rlg:3:8"), "{err}");
    assert!(err.contains("^^^^^^"), "{err}");
    assert!(err.contains("did you mean `holding`?"), "{err}");
    assert!(
        !err.contains('\u{1b}'),
        "no colour when NO_COLOR is set or not a terminal: {err}"
    );
}

#[test]
fn json_prints_one_object_per_diagnostic() {
    let p = temp_file("two.rlg", b"fluent a: int = true\nfluent b: bool = 1\n");
    let out = readylog(&["check", "--json", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let lines: Vec<serde_json::Value> = text(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON line"))
        .collect();
    assert_eq!(lines.len(), 2);
    for key in [
        "file", "line", "column", "span", "code", "severity", "message", "hint",
    ] {
        assert!(lines[0].get(key).is_some(), "missing {key}: {}", lines[0]);
    }
    assert_eq!(lines[0]["line"], 1);
    assert_eq!(lines[1]["line"], 2);
    assert_eq!(lines[0]["code"], "E0103");
    assert_eq!(lines[0]["severity"], "error");
}

#[test]
fn missing_file_is_an_error_naming_the_path() {
    let out = readylog(&["check", "/no/such/dir/prog.rlg"]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("/no/such/dir/prog.rlg") && err.contains("E0003"),
        "{err}"
    );
}

#[test]
fn non_utf8_file_is_an_error_not_a_panic() {
    let p = temp_file("latin1.rlg", b"fluent x: int = 0 // caf\xe9\n");
    let out = readylog(&["check", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("not UTF-8") && !err.contains("internal error"),
        "{err}"
    );
}

#[test]
fn one_bad_file_among_good_ones_still_fails() {
    let good = temp_file("good.rlg", b"proc main() { nil; }\n");
    let bad = temp_file("syntax.rlg", b"proc main() { nil }\n");
    let out = readylog(&["check", good.to_str().unwrap(), bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stdout).contains("good.rlg: ok"));
    assert!(text(&out.stderr).contains("expected `;` after `nil`"));
}

#[test]
fn bad_arguments_exit_two_and_help_exits_zero() {
    assert_eq!(readylog(&["check"]).status.code(), Some(2));
    assert_eq!(
        readylog(&["check", "--frobnicate", "x.rlg"]).status.code(),
        Some(2)
    );
    assert_eq!(readylog(&["no-such-command"]).status.code(), Some(2));
    let help = readylog(&["check", "--help"]);
    assert_eq!(help.status.code(), Some(0));
    assert!(text(&help.stdout).contains("--json"));
    let top = readylog(&["--help"]);
    assert!(text(&top.stdout).contains("check"));
}

/// Programs of the shapes that used to abort `check` (issue 16), as name and text: nested
/// `while`, `choose` and `if` (`n` levels with the procedure's block), `n` parentheses, and
/// flat chains of `chain` operators.
fn deep_programs(n: usize, chain: usize) -> Vec<(&'static str, String)> {
    let pre = "fluent x: int = 0\nfluent o: int? = none\naction a { effect { x := x + 1; } }\n";
    let k = n - 1;
    let whiles = format!("{}a;{}", "while x < 9 { ".repeat(k), " }".repeat(k));
    let chooses = format!("{}a;{}", "choose { ".repeat(k), " } or { a; }".repeat(k));
    let ifs = format!("{}a;{}", "if x < 9 { ".repeat(k), " }".repeat(k));
    let parens = format!("{}1{}", "(".repeat(n), ")".repeat(n));
    vec![
        ("while", format!("{pre}proc main() {{ {whiles} }}\n")),
        ("choose", format!("{pre}proc main() {{ {chooses} }}\n")),
        ("if", format!("{pre}proc main() {{ {ifs} }}\n")),
        ("parentheses", format!("{pre}fn f(): int = {parens}\n")),
        (
            "plus",
            format!("{pre}fn f(): int = {}\n", vec!["1"; chain + 1].join(" + ")),
        ),
        (
            "coalesce",
            format!("{pre}fn f(): int = {}0\n", "o ?? ".repeat(chain)),
        ),
    ]
}

/// Checks `program` as `name.rlg`; gives the exit code and standard error.
fn check_program(name: &str, program: &str) -> (Option<i32>, String) {
    let p = temp_file(&format!("{name}.rlg"), program.as_bytes());
    let out = readylog(&["check", p.to_str().unwrap()]);
    (out.status.code(), text(&out.stderr))
}

#[test]
fn deep_programs_at_the_limits_check_ok() {
    let nesting = readylog_lang::parser::MAX_NESTING;
    let chain = readylog_lang::parser::MAX_EXPR_DEPTH;
    for (name, program) in deep_programs(nesting, chain) {
        let (code, err) = check_program(&format!("deep_ok_{name}"), &program);
        assert_eq!(code, Some(0), "{name}: {err}");
    }
}

#[test]
fn programs_far_past_the_limits_exit_two_without_an_abort() {
    // The sizes: 3,000 nested `while` and `choose`, 10,000 nested `if`, 7,000
    // parentheses, flat chains of 100,000 `+` and `??`.
    let mut cases = deep_programs(3_000, 100_000);
    cases.retain(|(name, _)| ["while", "choose", "plus", "coalesce"].contains(name));
    cases.extend(
        deep_programs(10_000, 0)
            .into_iter()
            .filter(|(n, _)| *n == "if"),
    );
    cases.extend(
        deep_programs(7_000, 0)
            .into_iter()
            .filter(|(n, _)| *n == "parentheses"),
    );
    assert_eq!(cases.len(), 6);
    for (name, program) in cases {
        let (code, err) = check_program(&format!("deep_bad_{name}"), &program);
        assert_eq!(code, Some(2), "{name}: {err}");
        assert!(err.contains("error[E0125]"), "{name}: {err}");
    }
}
