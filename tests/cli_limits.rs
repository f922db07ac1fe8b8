//! End-to-end tests of the run-time errors that keep types, numbers, time and the machine's
//! limits: `readylog run FILE.rlg` exits 1 with a message naming what went wrong (and, for
//! a limit, the option that raises it). docs/errors.md, "Run-time errors", lists them.

use std::path::PathBuf;
use std::process::{Command, Output};

fn readylog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(args)
        .env("NO_COLOR", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog-cli-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

/// Runs `program` (saved as `name`) with `extra` options: exit code, stdout, stderr.
fn run(name: &str, program: &str, extra: &[&str]) -> (Option<i32>, String, String) {
    let p = temp(name, program);
    let mut args = vec!["run", "--quiet"];
    args.extend_from_slice(extra);
    args.push(p.to_str().unwrap());
    let out = readylog(&args);
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (out.status.code(), text(&out.stdout), text(&out.stderr))
}

/// Asserts that `program` fails at run time (exit 1) with `message` on its first line.
fn fails_with(name: &str, program: &str, message: &str) -> String {
    let (code, _, err) = run(name, program, &[]);
    assert_eq!(code, Some(1), "{name}: {err}");
    let first = err.lines().next().unwrap_or_default();
    assert_eq!(
        first,
        format!("readylog: run failed: {message}"),
        "{name}: {err}"
    );
    err
}

#[test]
fn a_fluent_walking_past_its_range_names_the_action_the_fluent_and_the_value() {
    fails_with(
        "range.rlg",
        "domain Floor = 1..3\nfluent at: Floor = 1\naction up { effect { at := at + 1; } }\n\
         proc main() { loop { up; } }\n",
        "`up` sets `at` to 4, outside its domain `Floor` (1..3)",
    );
}

#[test]
fn integer_overflow_is_an_error_naming_the_operation() {
    let prog = |e: &str| {
        format!(
            "fluent m: int = -9223372036854775807\naction dec {{ effect {{ m := m - 1; }} }}\n\
             proc main() {{ dec; report {e}; }}\n"
        )
    };
    for (e, shown) in [
        ("m div -1", "-9223372036854775808 div -1"),
        ("m % -1", "-9223372036854775808 % -1"),
        ("abs(m)", "abs(-9223372036854775808)"),
    ] {
        let err = fails_with(
            "overflow.rlg",
            &prog(e),
            &format!("integer overflow in `{shown}`"),
        );
        assert!(err.contains("overflow.rlg:3:20"), "{err}");
    }
}

#[test]
fn a_nan_or_a_real_beyond_the_int_range_has_no_int_value() {
    fails_with(
        "nan.rlg",
        "fluent z: real = 0.0\nproc main() { report floor(z / z); }\n",
        "`floor(NaN)` has no int value: NaN is not a number",
    );
    let (code, _, err) = run(
        "big.rlg",
        "fluent z: real = 1.0e300\nproc main() { report round(z); }\n",
        &[],
    );
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("`round(1e300)` has no int value"), "{err}");
}

#[test]
fn an_infinite_duration_and_time_standing_still_name_the_action() {
    let err = fails_with(
        "duration.rlg",
        "fluent z: real = 0.0\naction slow { duration 1.0 / z; }\nproc main() { slow; }\n",
        "the duration of `slow` is infinite (inf)",
    );
    assert!(err.contains("in procedure main"), "{err}");
    let still = "fluent n: int = 0\naction tick { duration 0.0; effect { n := n + 1; } }\n\
                 proc main() { conc { wait_for now >= 5.0; } and { loop { tick; } } }\n";
    let err = fails_with(
        "still.rlg",
        still,
        "time stands still: more than 100000 steps at t = 0.0 while a `wait_for` waits; \
         the last action done, `tick`, takes no time",
    );
    assert!(err.contains("--max-instant-steps N"), "{err}");
    let (code, _, err) = run("still.rlg", still, &["--max-instant-steps", "1000"]);
    assert_eq!(code, Some(1));
    assert!(err.contains("more than 1000 steps at t = 0.0"), "{err}");
}

#[test]
fn a_wait_for_nothing_can_end_is_an_error_also_without_a_time_limit() {
    for until in ["3600", "inf"] {
        let (code, _, err) = run(
            "never.rlg",
            "fluent n: int = 0\nproc main() { wait_for n > 0; }\n",
            &["--until", until],
        );
        assert_eq!(code, Some(1), "{err}");
        assert!(
            err.starts_with(
                "readylog: run failed: no legal execution: the `wait_for` can never become true"
            ),
            "--until {until}: {err}"
        );
    }
}

#[test]
fn a_huge_range_costs_nothing_until_an_enumeration_past_the_limit() {
    let prog = "domain Huge = 1..9223372036854775807\ndomain Big = 1..100000000\n\
                fluent at: Huge = 9223372036854775807\naction a(b: Big) { }\n\
                proc main() { report \"hi\", at; pick b in Big { a(b); } }\n";
    let (code, out, err) = run("huge.rlg", prog, &[]);
    assert_eq!(code, Some(1), "{err}");
    assert!(out.is_empty(), "{out}");
    assert!(
        err.starts_with(
            "readylog: run failed: enumerating domain `Big` (1..100000000) would visit \
             100000000 values, more than the enumeration limit of 1000000"
        ),
        "{err}"
    );
    assert!(err.contains("--max-enumerate N"), "{err}");
    // Without the `pick` it reports at once.
    let (code, _, err) = run(
        "huge.rlg",
        &prog.replace(" pick b in Big { a(b); }", ""),
        &[],
    );
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn the_depth_limit_is_an_error_naming_it_and_the_option_raises_it() {
    let prog = "action a { }\nproc r(n: int) { if n > 0 { r(n - 1); } a; }\n\
                proc main() { r(300); }\n";
    let (code, _, err) = run("deep.rlg", prog, &["--max-depth", "200"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.starts_with(
            "readylog: run failed: the program is nested deeper than the depth limit of 200 \
             procedure calls and concurrent branches"
        ),
        "{err}"
    );
    assert!(
        err.contains("raise the limit with `--max-depth N`"),
        "{err}"
    );
    let (code, out, err) = run("deep.rlg", prog, &["--max-depth", "400"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("final after 301 actions"), "{out}");
}

#[test]
fn recursion_that_acts_before_each_call_runs_a_hundred_thousand_deep() {
    let prog = "action a { }\naction b { }\n\
                proc r(n: int) { if n > 0 { a; r(n - 1); b; } }\nproc main() { r(100000); }\n";
    let (code, out, err) = run("steps.rlg", prog, &["--max-steps", "1000000"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("final after 200000 actions"), "{out}");
}
