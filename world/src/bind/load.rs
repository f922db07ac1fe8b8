//! Loading a robot's program for a world: parse, check, check against the world's
//! signature, compile with the world's domains and the robot as `self`.

use super::check::check_against;
use crate::model::WorldSignature;
use readylog_lang::check::env::NameKind;
use readylog_lang::check::{check, load, read_from_disk};
use readylog_lang::{Diagnostic, SourceMap};
use readylog_runtime::ir::{ProcId, Program};
use readylog_runtime::{Binding, compile_bound};
use std::collections::HashSet;
use std::path::Path;

/// A robot's compiled program, ready to run in a world.
#[derive(Debug)]
pub struct RobotProgram {
    /// The robot's name.
    pub name: String,
    /// Its team (shared fluents are per team).
    pub(crate) team: String,
    /// The program's text, for messages.
    pub sources: SourceMap,
    /// The compiled program.
    pub prog: Program,
    /// The procedure it runs.
    pub proc: ProcId,
    /// The `extern fn`s the world computes.
    pub(crate) extern_fns: HashSet<String>,
}

/// Why a program cannot run in a world.
#[derive(Debug)]
pub enum LoadError {
    /// Diagnostics (syntax, types, mismatches with the world), with the text they point into.
    Diagnostics(SourceMap, Vec<Diagnostic>),
    /// Another problem: a missing procedure, an unreadable file.
    Message(String),
}

/// Loads the program at `path` for robot `robot` of `team` in a world with signature `sig`
/// (`world` names its kind in messages), to run procedure `proc`.
pub fn load_program(
    path: &Path,
    proc: &str,
    robot: &str,
    team: &str,
    sig: &WorldSignature,
    world: &str,
) -> Result<RobotProgram, LoadError> {
    let shown = path.display().to_string();
    let text = read_from_disk(path)
        .map_err(|e| LoadError::Message(format!("cannot read program `{shown}`: {e}")))?;
    let (loaded, mut diags) = load(&shown, text, &mut read_from_disk);
    if diags.is_empty() {
        let (env, more) = check(&loaded);
        diags.extend(more);
        diags.extend(check_against(&loaded, &env, sig, world));
        if diags.is_empty() {
            let binding = Binding {
                domains: sig.domains.iter().cloned().collect(),
                self_name: Some(robot.to_string()),
            };
            let prog = compile_bound(&loaded, &env, &binding);
            let extern_fns = env
                .names
                .iter()
                .filter(|(_, (k, _, _))| matches!(k, NameKind::Fn(i) if env.fns[*i].is_extern))
                .map(|(n, _)| n.clone())
                .collect();
            let Some(p) = prog.proc_named(proc) else {
                return Err(LoadError::Message(format!(
                    "`{shown}` has no procedure `{proc}` (robot `{robot}`)"
                )));
            };
            if prog.procs[p as usize].arity > 0 {
                return Err(LoadError::Message(format!(
                    "procedure `{proc}` of `{shown}` takes parameters; a robot runs a procedure without any"
                )));
            }
            return Ok(RobotProgram {
                name: robot.to_string(),
                team: team.to_string(),
                sources: loaded.sources,
                prog,
                proc: p,
                extern_fns,
            });
        }
    }
    readylog_lang::diag::sort(&mut diags);
    Err(LoadError::Diagnostics(loaded.sources, diags))
}
