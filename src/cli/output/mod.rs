//! A run's output files (`--trace`, `--replay`, `--svg`, `--csv`): each is created, or emptied,
//! before the run starts (with its missing parent folders), so a path that cannot be written
//! is bad input found at once, and an old file never stands in for this run's output.

pub mod interrupt;
pub mod replay;
pub mod snapshot;
pub mod trace;

use std::fs::File;
use std::path::Path;
use std::process::ExitCode;

/// Creates the file of option `flag` at `path` (its missing parent folders too), or empties
/// it; a path that cannot be written is bad input (exit code 2) naming the option.
pub fn create(flag: &str, path: &Path) -> Result<File, ExitCode> {
    open(path).map_err(|e| {
        eprintln!(
            "readylog: error: {flag} `{}`: cannot write there: {e}",
            path.display()
        );
        eprintln!("  hint: give {flag} a file in a folder you can write to");
        ExitCode::from(super::EXIT_BAD_INPUT)
    })
}

fn open(path: &Path) -> std::io::Result<File> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    File::create(path)
}

/// The folder `path` is in, for temporary files kept beside it.
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_parent_folders_are_created_and_an_old_file_is_emptied() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a/b/out.jsonl");
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, "an old trace\n").unwrap();
        assert!(create("--trace", &path).is_ok());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "");
        assert!(create("--trace", &dir.path().join("new/deeper/x.html")).is_ok());
        assert!(dir.path().join("new/deeper/x.html").is_file());
    }

    #[test]
    fn a_folder_or_a_path_under_a_file_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        assert!(create("--svg", dir.path()).is_err());
        let file = dir.path().join("plain");
        std::fs::write(&file, "").unwrap();
        assert!(create("--csv", &file.join("x.csv")).is_err());
    }

    #[test]
    fn a_bare_file_name_is_in_the_current_folder() {
        assert_eq!(folder_of(Path::new("x.html")), Path::new("."));
        assert_eq!(folder_of(Path::new("out/x.html")), Path::new("out"));
    }
}
