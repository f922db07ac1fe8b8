//! `readylog fmt`: rewrite programs in the canonical style, or list those that are not.

use clap::Args;
use readylog_lang::check::read_from_disk;
use readylog_lang::fmt::format_file;
use readylog_lang::{SourceFile, SourceMap, parse};
use std::fs;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `readylog fmt`.
#[derive(Args, Debug)]
pub struct FmtArgs {
    /// The `.rlg` files to format; each is rewritten in place only if its text changes.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Write nothing: print the name of every file that is not in canonical form and exit
    /// with 1 if there is one (for CI and pre-commit hooks).
    #[arg(long)]
    pub check: bool,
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
    let color = std::env::var_os("NO_COLOR").is_none() && std::io::stderr().is_terminal();
    let (mut changed, mut bad_files, mut syntax_errors) = (0, 0, 0);
    for path in &args.files {
        match format_path(path, args.check, color) {
            Ok(false) => {}
            Ok(true) => {
                changed += 1;
                if args.check {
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
    if args.check && changed > 0 {
        let s = if changed == 1 { "" } else { "s" };
        return super::failed(format!("{changed} file{s} not in canonical form"));
    }
    ExitCode::from(super::EXIT_OK)
}

/// Formats one file; returns whether its text changed (and, without `check`, was written).
fn format_path(path: &Path, check: bool, color: bool) -> Result<bool, Failure> {
    let shown = path.display().to_string();
    let text =
        read_from_disk(path).map_err(|e| Failure::Io(format!("cannot read `{shown}`: {e}")))?;
    let mut sources = SourceMap::new();
    let id = sources.add(SourceFile::new(shown.clone(), text.clone()));
    let file = match parse(id, &text) {
        Ok(file) => file,
        Err(diags) => {
            let mut stderr = std::io::stderr().lock();
            for d in &diags {
                let _ = write!(stderr, "{}", d.render(&sources, color));
            }
            return Err(Failure::Syntax(diags.len()));
        }
    };
    let formatted = format_file(&file, &text);
    if formatted == text {
        return Ok(false);
    }
    if !check {
        write_atomically(path, &formatted)
            .map_err(|e| Failure::Io(format!("cannot write `{shown}`: {e}")))?;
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
