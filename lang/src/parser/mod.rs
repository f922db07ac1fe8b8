//! The pest parser and the builders that turn its pairs into the AST.
//!
//! pest's types stay inside this module: callers get a [`File`] or diagnostics.

mod comments;
mod decl;
mod error;
mod expr;
mod keywords;
mod nesting;
mod primary;
mod stmt;

pub use nesting::{MAX_EXPR_DEPTH, MAX_NESTING};

use crate::ast::File;
use crate::diag::Diagnostic;
use crate::source::FileId;
use crate::span::{Span, Spanned};
use pest::Parser as _;
use pest::iterators::Pair;

mod grammar {
    /// The pest parser generated from `grammar.pest`.
    #[derive(pest_derive::Parser)]
    #[grammar = "grammar.pest"]
    pub(crate) struct Grammar;
}

use grammar::{Grammar, Rule};

/// Parses one file's text. Returns the AST, or every syntax error found (pest stops at the
/// first; literal and nesting errors are collected while building).
pub fn parse(file: FileId, text: &str) -> Result<File, Vec<Diagnostic>> {
    let comments = comments::scan(text);
    let root = pest_parse(file, text, Rule::file, &comments)?;
    let mut b = Builder::new(file);
    let decls = root
        .filter(|p| p.as_rule() == Rule::decl)
        .map(|p| b.decl(p))
        .collect();
    b.finish(File { decls, comments })
}

/// Parses a single expression (for the REPL and tests).
pub fn parse_expr(file: FileId, text: &str) -> Result<crate::ast::Expr, Vec<Diagnostic>> {
    let comments = comments::scan(text);
    let mut root = pest_parse(file, text, Rule::expr_only, &comments)?;
    let mut b = Builder::new(file);
    let expr = root.next().map(|p| b.expr(p)).ok_or_else(Vec::new)?;
    b.finish(expr)
}

/// Parses a sequence of statements (for the REPL and tests).
pub fn parse_stmts(file: FileId, text: &str) -> Result<Vec<crate::ast::Stmt>, Vec<Diagnostic>> {
    let comments = comments::scan(text);
    let root = pest_parse(file, text, Rule::stmts_only, &comments)?;
    let mut b = Builder::new(file);
    let stmts = root
        .filter(|p| p.as_rule() == Rule::stmt)
        .map(|p| b.stmt(p))
        .collect();
    b.finish(stmts)
}

/// Runs pest on `text` from `rule` (brackets nested past the limit are reported before pest
/// runs); gives the children of the root pair.
fn pest_parse<'i>(
    file: FileId,
    text: &'i str,
    rule: Rule,
    comments: &[Spanned<String>],
) -> Result<pest::iterators::Pairs<'i, Rule>, Vec<Diagnostic>> {
    if let Some(d) = nesting::scan_brackets(file, text) {
        return Err(vec![d]);
    }
    match Grammar::parse(rule, text) {
        Ok(mut pairs) => Ok(pairs.next().map(Pair::into_inner).unwrap_or(pairs)),
        Err(e) => Err(vec![error::syntax_error(file, text, comments, &e)]),
    }
}

/// Builds AST nodes from pairs, collecting literal and nesting errors as it goes.
struct Builder {
    file: FileId,
    errors: Vec<Diagnostic>,
    /// The levels of nesting open where the builder is (see [`MAX_NESTING`]).
    depth: usize,
    /// Whether the nesting limit has been reported (once per parse).
    nesting_reported: bool,
    /// The expression parser's stack, kept from one expression to the next.
    frames: Vec<expr::Frame>,
}

impl Builder {
    fn new(file: FileId) -> Self {
        Builder {
            file,
            errors: Vec::new(),
            depth: 0,
            nesting_reported: false,
            frames: Vec::new(),
        }
    }

    /// The result, unless an error was found while building.
    fn finish<T>(self, built: T) -> Result<T, Vec<Diagnostic>> {
        if self.errors.is_empty() {
            Ok(built)
        } else {
            Err(self.errors)
        }
    }

    /// Runs `f` one level of nesting deeper; past [`MAX_NESTING`] it reports the `what` at
    /// `at` instead (once per parse) and gives `None`.
    fn nested<T>(&mut self, at: Span, what: &str, f: impl FnOnce(&mut Self) -> T) -> Option<T> {
        if self.depth >= MAX_NESTING {
            self.report_nesting(at, what);
            return None;
        }
        self.depth += 1;
        let built = f(self);
        self.depth -= 1;
        Some(built)
    }

    /// Reports the nesting limit at `at`, the first time only.
    fn report_nesting(&mut self, at: Span, what: &str) {
        if !self.nesting_reported {
            self.nesting_reported = true;
            self.errors.push(nesting::too_deep(self.file, at, what));
        }
    }

    fn ident(&mut self, p: Pair<'_, Rule>) -> Spanned<String> {
        let name = Spanned::new(p.as_str().to_string(), span(&p));
        if keywords::is_keyword(&name.node) {
            self.errors.push(
                Diagnostic::error(
                    crate::code::Code::Syntax,
                    self.file,
                    name.span,
                    format!("`{}` is a keyword and cannot be used as a name", name.node),
                )
                .with_hint(format!("choose another name, such as `{}_`", name.node)),
            );
        }
        name
    }
}

fn span(p: &Pair<'_, Rule>) -> Span {
    let s = p.as_span();
    Span::new(s.start(), s.end())
}

/// The first character of `p`, where a nesting error points.
fn opening(p: &Pair<'_, Rule>) -> Span {
    let start = p.as_span().start();
    Span::new(start, start + 1)
}

/// The inner pairs of `p` that are not punctuation tokens.
fn children<'i>(p: Pair<'i, Rule>) -> impl Iterator<Item = Pair<'i, Rule>> {
    p.into_inner().filter(|c| {
        !matches!(
            c.as_rule(),
            Rule::semi
                | Rule::lbrace
                | Rule::rbrace
                | Rule::colon
                | Rule::assign_op
                | Rule::eq_sign
                | Rule::rparen
        ) && !keywords::is_keyword_token(c.as_rule())
    })
}
