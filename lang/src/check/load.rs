//! Loading a program: the root file and, transitively, the files it imports (each once).

use crate::ast::{DeclKind, File};
use crate::code::Code;
use crate::diag::Diagnostic;
use crate::parser;
use crate::source::{FileId, SourceFile, SourceMap};
use std::path::{Path, PathBuf};

/// A parsed program: every file's text and AST.
#[derive(Debug, Default)]
pub struct Program {
    /// The text of every file, for diagnostics.
    pub sources: SourceMap,
    /// Each file that parsed, with its id, root first.
    pub files: Vec<(FileId, File)>,
}

/// Reads a file's text; the error is a reason in the user's words.
pub type Reader<'a> = dyn FnMut(&Path) -> Result<String, String> + 'a;

/// Reads a file from disk: a regular file of at most [`readylog_input::TEXT_LIMIT`] bytes
/// of UTF-8 text (a FIFO or a device is refused before it is opened).
pub fn read_from_disk(path: &Path) -> Result<String, String> {
    readylog_input::read_text(path, readylog_input::TEXT_LIMIT).map_err(|e| e.to_string())
}

/// Parses `text` as the file at `path`, then its imports through `read`.
/// Returns the program and every syntax and import error.
pub fn load(path: &str, text: String, read: &mut Reader<'_>) -> (Program, Vec<Diagnostic>) {
    let mut loader = Loader {
        program: Program::default(),
        diags: Vec::new(),
        stack: Vec::new(),
        seen: Vec::new(),
        read,
    };
    loader.file(PathBuf::from(path), path.to_string(), text);
    (loader.program, loader.diags)
}

struct Loader<'a, 'b> {
    read: &'a mut Reader<'b>,
    program: Program,
    diags: Vec<Diagnostic>,
    /// Files being loaded, outermost first (canonical path, id).
    stack: Vec<(PathBuf, FileId)>,
    /// Every file loaded so far (canonical path).
    seen: Vec<PathBuf>,
}

fn canonical(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

impl Loader<'_, '_> {
    fn file(&mut self, path: PathBuf, shown: String, text: String) {
        let key = canonical(&path);
        let id = self
            .program
            .sources
            .add(SourceFile::new(shown, text.clone()));
        self.seen.push(key.clone());
        let ast = match parser::parse(id, &text) {
            Ok(ast) => ast,
            Err(ds) => {
                self.diags.extend(ds);
                return;
            }
        };
        self.stack.push((key, id));
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let imports: Vec<_> = ast
            .decls
            .iter()
            .filter_map(|d| match &d.node {
                DeclKind::Import(p) => Some(p.clone()),
                _ => None,
            })
            .collect();
        self.program.files.push((id, ast));
        for imp in imports {
            self.import(id, &dir, &imp);
        }
        self.stack.pop();
    }

    fn import(&mut self, from: FileId, dir: &Path, imp: &crate::span::Spanned<String>) {
        let target = dir.join(&imp.node);
        let key = canonical(&target);
        if let Some(pos) = self.stack.iter().position(|(k, _)| *k == key) {
            let chain: Vec<String> = self.stack[pos..]
                .iter()
                .map(|(_, id)| self.program.sources.get(*id).path.clone())
                .chain(std::iter::once(target.display().to_string()))
                .collect();
            self.diags.push(
                Diagnostic::error(Code::ImportCycle, from, imp.span, format!("import cycle: {}", chain.join(" -> ")))
                    .with_hint("each file may be imported once; move the shared declarations into a file both import"),
            );
            return;
        }
        if self.seen.contains(&key) {
            return;
        }
        match (self.read)(&target) {
            Ok(text) => self.file(target.clone(), target.display().to_string(), text),
            Err(reason) => self.diags.push(
                Diagnostic::error(
                    Code::ImportMissing,
                    from,
                    imp.span,
                    format!("cannot import `{}`: {reason}", target.display()),
                )
                .with_hint("import paths are relative to the importing file's folder"),
            ),
        }
    }
}
