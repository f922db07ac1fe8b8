//! readylog-lang: the readylog language front end.
//!
//! Source text goes through [`parse`] to a spanned [`ast::File`], then through
//! [`check`](check::check) to a list of [`Diagnostic`]s (all passes, sorted by position).
//! [`fmt::format_file`] prints a file in canonical form, keeping its comments.

pub mod ast;
pub mod check;
pub mod code;
pub mod diag;
pub mod fmt;
pub mod parser;
pub mod source;
pub mod span;

pub use code::Code;
pub use diag::{Diagnostic, Severity};
pub use parser::{parse, parse_expr, parse_stmts};
pub use source::{FileId, SourceFile, SourceMap};
pub use span::{Span, Spanned};
