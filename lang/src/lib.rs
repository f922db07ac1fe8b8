//! readylog-lang: the readylog language front end.
//!
//! What an embedder uses:
//! - [`parse`] (and [`parse_expr`], [`parse_stmts`] for the REPL): text to a spanned
//!   [`ast::File`], or every syntax error as a [`Diagnostic`].
//! - [`check::load`] (a root file and its imports, read through a [`check::Reader`];
//!   [`check::read_from_disk`] reads regular files below the size limit) and
//!   [`check::check`]: every diagnostic of all passes, sorted by position, and the
//!   program's name table ([`check::Env`], which the runtime compiles against);
//!   [`check::check_source`] does both for a file on disk.
//! - [`Diagnostic`] (with its stable [`Code`]): `render` for a terminal, `to_json`; the
//!   [`SourceMap`] of the files it points into, [`Span`]s in byte offsets.
//! - [`fmt::format_file`]: a file in canonical form, keeping its comments.
//! - [`parser::MAX_NESTING`] and [`parser::MAX_EXPR_DEPTH`], the limits every pass keeps.
//!
//! The grammar, the builders, the checker's passes and the formatter's printer are private.
//!
//! ```
//! use readylog_lang::check::{check, load};
//! use readylog_lang::fmt::format_file;
//!
//! let text = "fluent at: int = 0\n\naction step {\n  effect { at := at + 1; }\n}\n\nproc main() {\n  step;\n  step;\n}\n";
//! let mut no_imports = |_: &std::path::Path| Err("no imports here".to_string());
//! let (program, diags) = load("walk.rlg", text.to_string(), &mut no_imports);
//! assert!(diags.is_empty());
//! let (env, diags) = check(&program);
//! assert!(diags.is_empty());
//! assert_eq!(env.actions.len(), 1);
//! assert_eq!(format_file(&program.files[0].1, text), text);
//!
//! let (bad, _) = load("bad.rlg", "proc main() { jump; }".to_string(), &mut no_imports);
//! let (_, diags) = check(&bad);
//! let message = diags[0].render(&bad.sources, false);
//! assert!(message.contains("bad.rlg:1:15"), "{message}");
//! ```

#![warn(unnameable_types)]

pub mod ast;
pub mod check;
pub(crate) mod code;
pub mod diag;
pub mod fmt;
pub mod parser;
pub(crate) mod source;
pub(crate) mod span;

pub use code::Code;
pub use diag::{Diagnostic, Severity};
pub use parser::{parse, parse_expr, parse_stmts};
pub use source::{FileId, SourceFile, SourceMap};
pub use span::{Span, Spanned};
