//! The line editor on a terminal: history kept between sessions, completion of commands and
//! declared names, and input that goes on while braces are open.

use super::commands::COMMANDS;
use super::input;
use super::session::Session;
use rustyline::completion::{Completer, Pair};
use rustyline::error::ReadlineError;
use rustyline::highlight::Highlighter;
use rustyline::hint::Hinter;
use rustyline::history::DefaultHistory;
use rustyline::validate::{ValidationContext, ValidationResult, Validator};
use rustyline::{Context, Editor, Helper};
use std::path::PathBuf;

/// Completes `:commands` and the session's names; asks for more while braces are open.
pub struct ReplHelper {
    /// The declared names and symbols, sorted.
    pub names: Vec<String>,
}

impl Completer for ReplHelper {
    type Candidate = Pair;

    fn complete(
        &self,
        line: &str,
        pos: usize,
        _: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<Pair>)> {
        let (start, word) = input::word_before(line, pos);
        Ok((start, candidates(word, &self.names)))
    }
}

/// The completions of `word`: commands when it starts with `:`, else names.
pub fn candidates(word: &str, names: &[String]) -> Vec<Pair> {
    let pool: Vec<&str> = if word.starts_with(':') {
        COMMANDS.iter().map(|c| c.0).collect()
    } else if word.is_empty() {
        Vec::new()
    } else {
        names.iter().map(String::as_str).collect()
    };
    pool.into_iter()
        .filter(|n| n.starts_with(word))
        .map(|n| Pair {
            display: n.to_string(),
            replacement: n.to_string(),
        })
        .collect()
}

impl Validator for ReplHelper {
    fn validate(&self, ctx: &mut ValidationContext<'_>) -> rustyline::Result<ValidationResult> {
        Ok(if input::open_braces(ctx.input()) > 0 {
            ValidationResult::Incomplete
        } else {
            ValidationResult::Valid(None)
        })
    }
}

impl Hinter for ReplHelper {
    type Hint = String;
}

impl Highlighter for ReplHelper {}

impl Helper for ReplHelper {}

/// Where the history is kept: `$XDG_DATA_HOME/readylog/history`, else
/// `~/.local/share/readylog/history`.
pub fn history_path() -> Option<PathBuf> {
    let data = std::env::var_os("XDG_DATA_HOME")
        .filter(|d| !d.is_empty())
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".local/share")))?;
    Some(data.join("readylog").join("history"))
}

/// The session's names for completion.
fn names(s: &Session) -> Vec<String> {
    let mut v: Vec<String> = s
        .env
        .all_names()
        .filter(|n| !n.starts_with("__"))
        .map(str::to_string)
        .collect();
    v.sort();
    v.dedup();
    v
}

/// Reads and handles inputs until `:quit` or Ctrl-D.
pub fn interactive(s: &mut Session) {
    let mut rl: Editor<ReplHelper, DefaultHistory> = match Editor::new() {
        Ok(rl) => rl,
        Err(e) => {
            eprintln!("readylog: cannot start the line editor ({e}); reading standard input");
            return super::scripted(s, false);
        }
    };
    rl.set_helper(Some(ReplHelper { names: names(s) }));
    let history = history_path();
    if let Some(h) = &history {
        let _ = rl.load_history(h);
    }
    println!("readylog repl: `:help` lists the commands, Ctrl-D leaves");
    loop {
        let prompt = if s.live.is_some() {
            "rlg (paused)> "
        } else {
            "rlg> "
        };
        match rl.readline(prompt) {
            Ok(line) => {
                if input::is_blank(&line) {
                    continue;
                }
                let _ = rl.add_history_entry(line.as_str());
                save(&mut rl, history.as_ref());
                if !s.handle(line.trim_end()) {
                    break;
                }
                if let Some(h) = rl.helper_mut() {
                    h.names = names(s);
                }
            }
            Err(ReadlineError::Interrupted) => {
                println!("(Ctrl-C: input dropped; Ctrl-D or `:quit` leaves)")
            }
            Err(ReadlineError::Eof) => break,
            Err(e) => {
                eprintln!("readylog: {e}");
                break;
            }
        }
    }
}

fn save(rl: &mut Editor<ReplHelper, DefaultHistory>, path: Option<&PathBuf>) {
    if let Some(p) = path {
        if let Some(dir) = p.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        let _ = rl.save_history(p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_complete_after_a_colon_and_names_otherwise() {
        let names = vec!["deliver".to_string(), "delivered".into(), "move".into()];
        let got: Vec<String> = candidates(":st", &names)
            .into_iter()
            .map(|p| p.replacement)
            .collect();
        assert_eq!(got, [":state", ":step"]);
        let got: Vec<String> = candidates("deli", &names)
            .into_iter()
            .map(|p| p.replacement)
            .collect();
        assert_eq!(got, ["deliver", "delivered"]);
        assert!(candidates("", &names).is_empty());
    }
}
