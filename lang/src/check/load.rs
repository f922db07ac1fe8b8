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
///
/// Imports are followed depth first with an explicit stack, so a chain of thousands of
/// files importing each other loads as safely as one file.
pub fn load(path: &str, text: String, read: &mut Reader<'_>) -> (Program, Vec<Diagnostic>) {
    let mut loader = Loader {
        program: Program::default(),
        diags: Vec::new(),
        stack: Vec::new(),
        seen: Vec::new(),
        read,
    };
    loader.open(PathBuf::from(path), path.to_string(), text);
    loader.follow_imports();
    (loader.program, loader.diags)
}

/// A file being loaded: its canonical path, id and folder, and its imports still to follow.
struct Open {
    key: PathBuf,
    id: FileId,
    dir: PathBuf,
    imports: Vec<crate::span::Spanned<String>>,
    next: usize,
}

struct Loader<'a, 'b> {
    read: &'a mut Reader<'b>,
    program: Program,
    diags: Vec<Diagnostic>,
    /// Files being loaded, outermost first.
    stack: Vec<Open>,
    /// Every file loaded so far (canonical path).
    seen: Vec<PathBuf>,
}

fn canonical(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

impl Loader<'_, '_> {
    /// Parses a file and, if it parsed, opens it for its imports.
    fn open(&mut self, path: PathBuf, shown: String, text: String) {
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
        self.stack.push(Open {
            key,
            id,
            dir,
            imports,
            next: 0,
        });
    }

    /// Follows the imports of the open files, depth first, until none is left.
    fn follow_imports(&mut self) {
        while let Some(top) = self.stack.last_mut() {
            let Some(imp) = top.imports.get(top.next).cloned() else {
                self.stack.pop();
                continue;
            };
            top.next += 1;
            let (from, dir) = (top.id, top.dir.clone());
            self.import(from, &dir, &imp);
        }
    }

    fn import(&mut self, from: FileId, dir: &Path, imp: &crate::span::Spanned<String>) {
        let target = dir.join(&imp.node);
        let key = canonical(&target);
        if let Some(pos) = self.stack.iter().position(|f| f.key == key) {
            let chain: Vec<String> = self.stack[pos..]
                .iter()
                .map(|f| self.program.sources.get(f.id).path.clone())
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
            Ok(text) => self.open(target.clone(), target.display().to_string(), text),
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
