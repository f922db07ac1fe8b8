//! `readylog fmt` end to end: `--check`, rewriting in place, and the files it must not touch.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, SystemTime};

const UNFORMATTED: &str = "fluent n: int = 0;\nproc main() { n_up; // count\n}\n\
                           action n_up { effect { n := n+1; } }\n";
const FORMATTED: &str = "fluent n: int = 0\nproc main() {\n  n_up; // count\n}\n\
                         action n_up {\n  effect { n := n + 1; }\n}\n";

/// A fresh directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli_fmt_{name}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn readylog(args: &[&Path], extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .args(extra)
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .unwrap()
}

fn fmt(files: &[&Path], extra: &[&str]) -> Output {
    let mut all = vec!["fmt"];
    all.extend_from_slice(extra);
    readylog(files, &all)
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn check_lists_only_the_files_that_would_change() {
    let dir = scratch("check");
    let (good, bad) = (dir.join("good.rlg"), dir.join("bad.rlg"));
    fs::write(&good, FORMATTED).unwrap();
    fs::write(&bad, UNFORMATTED).unwrap();
    let out = fmt(&[&good, &bad], &["--check"]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert_eq!(stdout(&out), format!("{}\n", bad.display()));
    assert_eq!(
        fs::read_to_string(&bad).unwrap(),
        UNFORMATTED,
        "--check wrote"
    );
    let out = fmt(&[&good], &["--check"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(stdout(&out), "");
}

#[test]
fn rewrites_changed_files_in_place_and_leaves_formatted_ones_alone() {
    let dir = scratch("rewrite");
    let (good, bad) = (dir.join("good.rlg"), dir.join("bad.rlg"));
    fs::write(&good, FORMATTED).unwrap();
    fs::write(&bad, UNFORMATTED).unwrap();
    let old = SystemTime::UNIX_EPOCH + Duration::from_secs(1_000_000);
    fs::File::options()
        .write(true)
        .open(&good)
        .unwrap()
        .set_modified(old)
        .unwrap();
    let out = fmt(&[&good, &bad], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(fs::read_to_string(&bad).unwrap(), FORMATTED);
    assert_eq!(
        fs::metadata(&good).unwrap().modified().unwrap(),
        old,
        "rewritten"
    );
    let names: Vec<_> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "temporary files left behind: {names:?}");
    assert_eq!(fmt(&[&bad], &["--check"]).status.code(), Some(0));
}

#[test]
fn a_syntax_error_is_reported_like_check_and_the_file_is_untouched() {
    let dir = scratch("syntax");
    let path = dir.join("broken.rlg");
    let text = "fluent n: int = 0\nproc main() {\n  n := 1\n}\n";
    fs::write(&path, text).unwrap();
    let out = fmt(&[&path], &[]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(fs::read_to_string(&path).unwrap(), text);
    let err = stderr(&out);
    assert!(err.contains("broken.rlg:3:"), "{err}");
    assert!(!err.contains('\u{1b}'), "colour with NO_COLOR set: {err}");
    let check = readylog(&[&path], &["check"]);
    let diagnostics = |s: &str| {
        s.lines()
            .filter(|l| !l.starts_with("readylog:"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(diagnostics(&err), diagnostics(&stderr(&check)));
    assert_eq!(fmt(&[&path], &["--check"]).status.code(), Some(2));
}

#[test]
fn a_missing_file_is_an_error_naming_it() {
    let dir = scratch("missing");
    let path = dir.join("nowhere.rlg");
    let out = fmt(&[&path], &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("nowhere.rlg"), "{}", stderr(&out));
    assert!(!path.exists());
}

#[test]
fn a_file_that_is_not_utf8_is_an_error_naming_it() {
    let dir = scratch("utf8");
    let path = dir.join("latin1.rlg");
    let bytes = b"// caf\xe9\nfluent n: int = 0\n";
    fs::write(&path, bytes).unwrap();
    let out = fmt(&[&path], &[]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(err.contains("latin1.rlg") && err.contains("UTF-8"), "{err}");
    assert_eq!(fs::read(&path).unwrap(), bytes);
}

#[cfg(unix)]
#[test]
fn a_rewrite_keeps_the_permissions_and_writes_through_a_symlink() {
    use std::os::unix::fs::{PermissionsExt, symlink};
    let dir = scratch("unix");
    let real = dir.join("real.rlg");
    let link = dir.join("link.rlg");
    fs::write(&real, UNFORMATTED).unwrap();
    fs::set_permissions(&real, fs::Permissions::from_mode(0o640)).unwrap();
    symlink(&real, &link).unwrap();
    let out = fmt(&[&link], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(fs::read_to_string(&real).unwrap(), FORMATTED);
    let mode = fs::metadata(&real).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o640);
}

#[test]
fn programs_nested_too_deeply_are_left_alone_with_exit_two() {
    // Issue 16: `fmt` aborted on these (exit 134).
    let dir = scratch("deep");
    let pre = "fluent x: int = 0\nfluent o: int? = none\naction a { effect { x := x + 1; } }\n";
    let deep = [
        (
            "while",
            format!(
                "{pre}proc main() {{ {}a;{} }}\n",
                "while x < 9 { ".repeat(3_000),
                " }".repeat(3_000)
            ),
        ),
        (
            "parentheses",
            format!(
                "{pre}fn f(): int = {}1{}\n",
                "(".repeat(7_000),
                ")".repeat(7_000)
            ),
        ),
        (
            "plus",
            format!("{pre}fn f(): int = {}\n", vec!["1"; 100_001].join(" + ")),
        ),
        (
            "coalesce",
            format!("{pre}fn f(): int = {}0\n", "o ?? ".repeat(100_000)),
        ),
    ];
    for (name, program) in deep {
        let path = dir.join(format!("{name}.rlg"));
        fs::write(&path, &program).unwrap();
        let out = fmt(&[&path], &[]);
        assert_eq!(out.status.code(), Some(2), "{name}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("error[E0125]"),
            "{name}: {}",
            stderr(&out)
        );
        assert_eq!(
            fs::read_to_string(&path).unwrap(),
            program,
            "{name} was rewritten"
        );
    }
}

#[test]
fn a_flat_chain_of_ten_thousand_operators_is_formatted() {
    let dir = scratch("chain");
    let chain = vec!["1"; 10_001].join(" + ");
    let path = dir.join("chain.rlg");
    fs::write(&path, format!("fn f(): int = {chain};\n")).unwrap();
    let out = fmt(&[&path], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(
        fs::read_to_string(&path).unwrap(),
        format!("fn f(): int = {chain}\n")
    );
}

fn fmt_stdin(extra: &[&str], input: &str) -> Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .arg("fmt")
        .args(extra)
        .arg("-")
        .env("NO_COLOR", "1")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

#[test]
fn a_dash_formats_standard_input_to_standard_output() {
    let out = fmt_stdin(&[], UNFORMATTED);
    assert_eq!(
        (out.status.code(), stdout(&out)),
        (Some(0), FORMATTED.into())
    );
    let out = fmt_stdin(&["--check"], UNFORMATTED);
    assert_eq!((out.status.code(), stdout(&out)), (Some(1), String::new()));
    let out = fmt_stdin(&["--check"], FORMATTED);
    assert_eq!(out.status.code(), Some(0));
    let out = fmt_stdin(&[], "proc main() {");
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("<stdin>:1:"), "{}", stderr(&out));
}

#[test]
fn diff_prints_the_change_and_writes_nothing() {
    let dir = scratch("diff");
    let file = dir.join("a.rlg");
    fs::write(&file, UNFORMATTED).unwrap();
    let out = fmt(&[&file], &["--diff"]);
    assert_eq!(out.status.code(), Some(1));
    let d = stdout(&out);
    assert!(
        d.contains("-proc main() { n_up; // count") && d.contains("+  n_up; // count"),
        "{d}"
    );
    assert_eq!(fs::read_to_string(&file).unwrap(), UNFORMATTED);
    fs::write(&file, FORMATTED).unwrap();
    let out = fmt(&[&file], &["--diff"]);
    assert_eq!((out.status.code(), stdout(&out)), (Some(0), String::new()));
}

#[test]
fn a_folder_formats_every_program_below_it() {
    let dir = scratch("folder");
    fs::create_dir_all(dir.join("sub/deeper")).unwrap();
    for f in ["b.rlg", "sub/a.rlg", "sub/deeper/c.RLG"] {
        fs::write(dir.join(f), UNFORMATTED).unwrap();
    }
    fs::write(dir.join("notes.txt"), "not a program {").unwrap();
    let out = fmt(&[&dir], &["--check"]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert_eq!(stdout(&out).lines().count(), 3, "{}", stdout(&out));
    let out = fmt(&[&dir], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    for f in ["b.rlg", "sub/a.rlg", "sub/deeper/c.RLG"] {
        assert_eq!(fs::read_to_string(dir.join(f)).unwrap(), FORMATTED, "{f}");
    }
    assert_eq!(
        fs::read_to_string(dir.join("notes.txt")).unwrap(),
        "not a program {"
    );
}

#[test]
fn color_is_chosen_by_the_flag() {
    let dir = scratch("color");
    let file = dir.join("bad.rlg");
    fs::write(&file, "proc main() {").unwrap();
    let always = readylog(&[&file], &["check", "--color", "always"]);
    assert!(stderr(&always).contains("\u{1b}["), "{}", stderr(&always));
    let never = readylog(&[&file], &["check", "--color", "never"]);
    assert!(!stderr(&never).contains("\u{1b}["), "{}", stderr(&never));
    let bad = readylog(&[&file], &["check", "--color", "sometimes"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn completions_are_printed_for_each_shell() {
    for shell in ["bash", "zsh", "fish"] {
        let out = readylog(&[], &["completions", shell]);
        assert_eq!(out.status.code(), Some(0), "{shell}");
        assert!(stdout(&out).contains("readylog"), "{shell}");
        assert!(
            stdout(&out).contains("max-steps"),
            "{shell}: options are completed"
        );
    }
}
