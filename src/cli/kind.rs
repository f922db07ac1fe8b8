//! What kind of file a command was given: a program (`.rlg`) or a scenario (`.toml`), by its
//! extension in any case, else by its content (a TOML table with a `world` key or
//! `[[robots]]` is a scenario).

use std::path::Path;

/// The two kinds of input file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A `.rlg` program.
    Program,
    /// A `.toml` scenario.
    Scenario,
}

/// The kind of `path`: by extension (`rlg`, `toml`, any case), else by content. A file that
/// cannot be read is called a program, so that the program loader reports why.
pub fn of(path: &Path) -> Kind {
    match extension(path).as_deref() {
        Some("toml") => Kind::Scenario,
        Some("rlg") => Kind::Program,
        _ => by_content(path),
    }
}

/// Whether `path` ends in `.toml` in any case (for worlds and scenarios).
pub fn is_toml(path: &Path) -> bool {
    extension(path).as_deref() == Some("toml")
}

fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

fn by_content(path: &Path) -> Kind {
    let Ok(text) = readylog_input::read_text(path, readylog_input::TEXT_LIMIT) else {
        return Kind::Program;
    };
    match text.parse::<toml::Table>() {
        Ok(t) if t.contains_key("world") || t.contains_key("robots") => Kind::Scenario,
        _ => Kind::Program,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("readylog-kind-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn the_extension_decides_in_any_case() {
        assert_eq!(of(Path::new("a/F.TOML")), Kind::Scenario);
        assert_eq!(of(Path::new("a/e.Rlg")), Kind::Program);
        assert!(is_toml(Path::new("W.Toml")) && !is_toml(Path::new("w.map")));
    }

    #[test]
    fn without_one_the_content_decides() {
        let s = file("scenario", "world = \"office\"\n[[robots]]\nname = \"r\"\n");
        assert_eq!(of(&s), Kind::Scenario);
        let p = file("program", "fluent n: int = 0\nproc main() { nil; }\n");
        assert_eq!(of(&p), Kind::Program);
        // `reward = n;` is not TOML; a TOML table without a world is not a scenario.
        assert_eq!(of(&file("reward", "reward = n;\n")), Kind::Program);
        assert_eq!(of(&file("table", "x = 1\n")), Kind::Program);
        assert_eq!(of(Path::new("/nonexistent/file")), Kind::Program);
    }
}
