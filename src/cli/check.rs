//! `readylog check`: parse and check programs, print every diagnostic.

use clap::Args;
use readylog_lang::check::{check, check_source, load, read_from_disk};
use readylog_lang::{Code, Diagnostic, SourceFile, SourceMap, Span};
use readylog_world::bind::check::check_against;
use readylog_world::model::WorldSignature;
use readylog_world::scenario::Scenario;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `readylog check`.
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The `.rlg` files to check (their imports are checked with them).
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Print one JSON object per diagnostic (file, line, column, span, code, severity,
    /// message, hint) on standard output, for editors.
    #[arg(long)]
    pub json: bool,
    /// Also check the files' `extern` declarations against this scenario's world.
    #[arg(long, value_name = "SCENARIO")]
    pub scenario: Option<PathBuf>,
}

/// Whether diagnostics on standard error may use colour.
pub fn use_color() -> bool {
    std::env::var_os("NO_COLOR").is_none() && std::io::stderr().is_terminal()
}

/// Checks one file from disk: the source map for rendering and the sorted diagnostics.
pub fn check_path(path: &std::path::Path) -> (SourceMap, Vec<Diagnostic>) {
    let shown = path.display().to_string();
    match read_from_disk(path) {
        Ok(text) => {
            let (program, diags) = check_source(&shown, text);
            (program.sources, diags)
        }
        Err(reason) => {
            let mut sources = SourceMap::new();
            let id = sources.add(SourceFile::new(shown.clone(), String::new()));
            let d = Diagnostic::error(
                Code::Unreadable,
                id,
                Span::default(),
                format!("cannot read `{shown}`: {reason}"),
            )
            .with_hint("check the path; readylog reads UTF-8 text files");
            (sources, vec![d])
        }
    }
}

/// Runs `readylog check`.
pub fn run(args: &CheckArgs) -> ExitCode {
    let color = use_color();
    let mut failed_files = 0;
    let mut errors = 0;
    let mut stdout = std::io::stdout().lock();
    let world = match &args.scenario {
        None => None,
        Some(p) => match world_signature(p) {
            Ok(w) => Some(w),
            Err(code) => return code,
        },
    };
    let mut stderr = std::io::stderr().lock();
    for path in &args.files {
        let (sources, mut diags) = check_path(path);
        if let (Some((sig, kind)), true) = (&world, diags.is_empty()) {
            diags = check_in_world(path, sig, kind);
        }
        if diags.is_empty() && !args.json {
            let _ = writeln!(stdout, "{}: ok", path.display());
        }
        if !diags.is_empty() {
            failed_files += 1;
            errors += diags.len();
        }
        for d in &diags {
            if args.json {
                let _ = writeln!(stdout, "{}", d.to_json(&sources));
            } else {
                let _ = write!(stderr, "{}", d.render(&sources, color));
            }
        }
    }
    if failed_files == 0 {
        return ExitCode::from(super::EXIT_OK);
    }
    if !args.json {
        let s = if errors == 1 { "" } else { "s" };
        let f = if failed_files == 1 { "" } else { "s" };
        let _ = writeln!(
            stderr,
            "readylog: {errors} error{s} in {failed_files} file{f}"
        );
    }
    ExitCode::from(super::EXIT_BAD_INPUT)
}

/// The signature of a scenario's world, and its kind.
fn world_signature(path: &std::path::Path) -> Result<(WorldSignature, &'static str), ExitCode> {
    let sc = Scenario::load(path).map_err(|e| super::run_world::scenario_failed(&e))?;
    let world = sc
        .build_world(sc.seed)
        .map_err(|e| super::run_world::scenario_failed(&e))?;
    Ok((world.signature(), sc.kind()))
}

/// The mismatches between a (clean) program's `extern` declarations and a world.
fn check_in_world(path: &std::path::Path, sig: &WorldSignature, kind: &str) -> Vec<Diagnostic> {
    let Ok(text) = read_from_disk(path) else {
        return Vec::new();
    };
    let (loaded, _) = load(&path.display().to_string(), text, &mut read_from_disk);
    let (env, _) = check(&loaded);
    let mut diags = check_against(&loaded, &env, sig, kind);
    readylog_lang::diag::sort(&mut diags);
    diags
}
