//! `readylog fmt`: rewrite programs in the canonical style, or list those that are not.

use clap::Args;
use readylog_lang::check::read_from_disk;
use readylog_lang::fmt::format_file;
use readylog_lang::{SourceFile, SourceMap, parse};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `readylog fmt`.
#[derive(Args, Debug)]
pub struct FmtArgs {
    /// The `.rlg` files to format, or folders (every `.rlg` file below them, in name order);
    /// each file is rewritten in place only if its text changes. `-` reads a program from
    /// standard input and writes it formatted to standard output.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Write nothing: print the name of every file that is not in canonical form and exit
    /// with 1 if there is one (for CI and pre-commit hooks).
    #[arg(long)]
    pub check: bool,
    /// Write nothing: print what formatting would change as a unified diff, and exit with 1
    /// if it would change anything.
    #[arg(long, conflicts_with = "check")]
    pub diff: bool,
}

/// What `fmt` does with a file's formatted text.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Rewrite the file.
    Write,
    /// Only say whether it would change.
    Check,
    /// Print the change as a diff.
    Diff,
}

/// Why a file was left alone.
enum Failure {
    /// It did not parse; its diagnostics have been printed.
    Syntax(usize),
    /// It could not be read or written.
    Io(String),
}

/// Runs `readylog fmt`.
pub fn run(args: &FmtArgs) -> ExitCode {
    let color = super::check::use_color();
    let mode = match (args.check, args.diff) {
        (true, _) => Mode::Check,
        (_, true) => Mode::Diff,
        _ => Mode::Write,
    };
    if args.files.iter().any(|f| f.as_os_str() == "-") {
        if args.files.len() > 1 {
            return super::bad_input("`-` (standard input) is formatted alone");
        }
        return stdin(mode, color);
    }
    let files = match expand(&args.files) {
        Ok(f) => f,
        Err(msg) => return super::bad_input(msg),
    };
    let (mut changed, mut bad_files, mut syntax_errors) = (0, 0, 0);
    for path in &files {
        match format_path(path, mode, color) {
            Ok(false) => {}
            Ok(true) => {
                changed += 1;
                if mode == Mode::Check {
                    println!("{}", path.display());
                }
            }
            Err(Failure::Syntax(n)) => {
                bad_files += 1;
                syntax_errors += n;
            }
            Err(Failure::Io(msg)) => {
                bad_files += 1;
                let _ = super::bad_input(msg);
            }
        }
    }
    if bad_files > 0 {
        let s = if bad_files == 1 { "" } else { "s" };
        let errors = if syntax_errors == 1 {
            "error"
        } else {
            "errors"
        };
        let detail = if syntax_errors > 0 {
            format!(" ({syntax_errors} syntax {errors})")
        } else {
            String::new()
        };
        eprintln!("readylog: {bad_files} file{s} left unformatted{detail}");
        return ExitCode::from(super::EXIT_BAD_INPUT);
    }
    if mode != Mode::Write && changed > 0 {
        let s = if changed == 1 { "" } else { "s" };
        return super::failed(format!("{changed} file{s} not in canonical form"));
    }
    ExitCode::from(super::EXIT_OK)
}

/// The files named, with each folder replaced by the `.rlg` files below it (name order).
fn expand(paths: &[PathBuf]) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let before = out.len();
            below(p, &mut out).map_err(|e| format!("cannot list `{}`: {e}", p.display()))?;
            out[before..].sort();
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

/// Every `.rlg` file below `dir` (symbolic links to folders are not followed).
fn below(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in fs::read_dir(&d)? {
            let entry = entry?;
            let (path, kind) = (entry.path(), entry.file_type()?);
            if kind.is_dir() {
                stack.push(path);
            } else if path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("rlg"))
            {
                out.push(path);
            }
        }
    }
    Ok(())
}

/// `fmt -`: standard input formatted to standard output (`--check`: nothing written, exit 1
/// if it is not canonical; `--diff`: the diff).
fn stdin(mode: Mode, color: bool) -> ExitCode {
    let mut text = String::new();
    if let Err(e) = std::io::Read::read_to_string(&mut std::io::stdin().lock(), &mut text) {
        return super::bad_input(format!("cannot read standard input: {e}"));
    }
    let formatted = match formatted("<stdin>", &text, color) {
        Ok(f) => f,
        Err(_) => return ExitCode::from(super::EXIT_BAD_INPUT),
    };
    match mode {
        Mode::Write => {
            let _ = std::io::stdout().lock().write_all(formatted.as_bytes());
        }
        Mode::Diff => print!("{}", diff("<stdin>", &text, &formatted)),
        Mode::Check => {}
    }
    if mode != Mode::Write && formatted != text {
        return super::failed("standard input is not in canonical form");
    }
    ExitCode::from(super::EXIT_OK)
}

/// A unified diff from `old` to `new`, headed by `name`; empty when they are equal.
fn diff(name: &str, old: &str, new: &str) -> String {
    if old == new {
        return String::new();
    }
    similar::TextDiff::from_lines(old, new)
        .unified_diff()
        .context_radius(3)
        .header(name, &format!("{name} (formatted)"))
        .to_string()
}

/// The canonical form of `text`, or the number of syntax errors (printed).
fn formatted(shown: &str, text: &str, color: bool) -> Result<String, Failure> {
    let mut sources = SourceMap::new();
    let id = sources.add(SourceFile::new(shown.to_string(), text.to_string()));
    match parse(id, text) {
        Ok(file) => Ok(format_file(&file, text)),
        Err(diags) => {
            let mut stderr = std::io::stderr().lock();
            for d in &diags {
                let _ = write!(stderr, "{}", d.render(&sources, color));
            }
            Err(Failure::Syntax(diags.len()))
        }
    }
}

/// Formats one file; returns whether its text changed (and, in `Write` mode, was written).
fn format_path(path: &Path, mode: Mode, color: bool) -> Result<bool, Failure> {
    let shown = path.display().to_string();
    let text =
        read_from_disk(path).map_err(|e| Failure::Io(format!("cannot read `{shown}`: {e}")))?;
    let formatted = formatted(&shown, &text, color)?;
    if formatted == text {
        return Ok(false);
    }
    match mode {
        Mode::Write => write_atomically(path, &formatted)
            .map_err(|e| Failure::Io(format!("cannot write `{shown}`: {e}")))?,
        Mode::Diff => print!("{}", diff(&shown, &text, &formatted)),
        Mode::Check => {}
    }
    Ok(true)
}

/// Replaces the file's contents by writing a temporary file beside it and renaming it over
/// the original, so that the file is never half-written.
fn write_atomically(path: &Path, text: &str) -> std::io::Result<()> {
    let target = fs::canonicalize(path)?;
    let name = target.file_name().unwrap_or_default().to_string_lossy();
    let tmp = target.with_file_name(format!(".{name}.fmt-{}.tmp", std::process::id()));
    let result = (|| {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(text.as_bytes())?;
        f.sync_all()?;
        fs::set_permissions(&tmp, fs::metadata(&target)?.permissions())?;
        fs::rename(&tmp, &target)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}
