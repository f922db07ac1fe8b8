//! The `readylog` binary on a sample of cases, as a subprocess: its exit code must be 0, 1
//! or 2; 3 (a panic), a signal (an abort, 134; a stack overflow, 139) or a hang break the
//! contract.

use crate::targets::Target;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How long one command may take.
pub const DEADLINE: Duration = Duration::from_secs(20);

/// The commands that `input` of `target`, written at `file`, is given to.
#[must_use]
pub fn commands(target: Target, file: &Path) -> Vec<Vec<String>> {
    let f = file.display().to_string();
    match target {
        Target::Lang | Target::Run | Target::Solve => vec![
            vec!["check".into(), f.clone()],
            vec!["fmt".into(), "--check".into(), f],
        ],
        Target::Scenario => vec![vec![
            "run".into(),
            f,
            "--until".into(),
            "0.2".into(),
            "--quiet".into(),
        ]],
        Target::Protocol => Vec::new(),
    }
}

/// Copies the scenario folders of the repository at `root` (`programs/delivery`,
/// `programs/soccer`) into `sandbox`, so that a scenario mutant written there finds its map,
/// layout and programs without writing into the repository.
///
/// # Errors
/// When a file cannot be copied.
pub fn sandbox(root: &Path, sandbox: &Path) -> std::io::Result<()> {
    for dir in [
        "programs/delivery",
        "programs/soccer",
        "programs/soccer/rules",
    ] {
        std::fs::create_dir_all(sandbox.join(dir))?;
        for e in std::fs::read_dir(root.join(dir))?.flatten() {
            if e.path().is_file() {
                std::fs::copy(e.path(), sandbox.join(dir).join(e.file_name()))?;
            }
        }
    }
    Ok(())
}

/// Where a case's input is written in `sandbox`: a scenario in the folder its first line
/// names (see [`sandbox`]), anything else at its top.
#[must_use]
pub fn file_for(target: Target, input: &[u8], sandbox: &Path) -> std::path::PathBuf {
    let name = format!("case.{}", target.extension());
    if target != Target::Scenario {
        return sandbox.join(name);
    }
    let text = String::from_utf8_lossy(input);
    let dir = crate::targets::scenario::folder(&text);
    let dir = if dir.contains("soccer") {
        "programs/soccer"
    } else {
        "programs/delivery"
    };
    sandbox.join(dir).join(name)
}

/// Writes `input` to `file` and runs `bin` with each of `target`'s commands on it.
///
/// # Errors
/// The command and how it broke the contract.
pub fn check(bin: &Path, target: Target, input: &[u8], file: &Path) -> Result<(), String> {
    std::fs::write(file, input).map_err(|e| format!("cannot write {}: {e}", file.display()))?;
    for args in commands(target, file) {
        match status(bin, &args)? {
            Some(0..=2) => {}
            Some(code) => return Err(format!("`readylog {}` exited {code}", args.join(" "))),
            None => {
                return Err(format!(
                    "`readylog {}` was killed by a signal",
                    args.join(" ")
                ));
            }
        }
    }
    Ok(())
}

/// The exit code of `bin args` (`None`: killed by a signal), waiting at most [`DEADLINE`].
fn status(bin: &Path, args: &[String]) -> Result<Option<i32>, String> {
    let mut child = Command::new(bin)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|e| format!("cannot start {}: {e}", bin.display()))?;
    let began = Instant::now();
    loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            return Ok(s.code());
        }
        if began.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!(
                "`readylog {}` took more than {DEADLINE:?}",
                args.join(" ")
            ));
        }
        std::thread::sleep(Duration::from_millis(2));
    }
}
