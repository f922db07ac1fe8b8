//! The pest parser and the builders that turn its pairs into the AST.
//!
//! pest's types stay inside this module: callers get a [`File`] or diagnostics.

mod comments;
mod decl;
mod error;
mod expr;
mod keywords;
mod stmt;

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
    pub struct Grammar;
}

use grammar::{Grammar, Rule};

/// Parses one file's text. Returns the AST, or every syntax error found (pest stops at the
/// first; literal errors are collected while building).
pub fn parse(file: FileId, text: &str) -> Result<File, Vec<Diagnostic>> {
    let comments = comments::scan(text);
    let mut pairs = match Grammar::parse(Rule::file, text) {
        Ok(pairs) => pairs,
        Err(e) => return Err(vec![error::syntax_error(file, text, &comments, &e)]),
    };
    let mut b = Builder {
        file,
        errors: Vec::new(),
    };
    let root = pairs.next().map(|p| p.into_inner());
    let decls = root
        .into_iter()
        .flatten()
        .filter(|p| p.as_rule() == Rule::decl)
        .map(|p| b.decl(p))
        .collect();
    if b.errors.is_empty() {
        Ok(File { decls, comments })
    } else {
        Err(b.errors)
    }
}

/// Parses a single expression (for the REPL and tests).
pub fn parse_expr(file: FileId, text: &str) -> Result<crate::ast::Expr, Vec<Diagnostic>> {
    let comments = comments::scan(text);
    let mut pairs = match Grammar::parse(Rule::expr_only, text) {
        Ok(pairs) => pairs,
        Err(e) => return Err(vec![error::syntax_error(file, text, &comments, &e)]),
    };
    let mut b = Builder {
        file,
        errors: Vec::new(),
    };
    let expr = pairs
        .next()
        .and_then(|p| p.into_inner().next())
        .map(|p| b.expr(p))
        .ok_or_else(Vec::new)?;
    if b.errors.is_empty() {
        Ok(expr)
    } else {
        Err(b.errors)
    }
}

/// Parses a sequence of statements (for the REPL and tests).
pub fn parse_stmts(file: FileId, text: &str) -> Result<Vec<crate::ast::Stmt>, Vec<Diagnostic>> {
    let comments = comments::scan(text);
    let pairs = match Grammar::parse(Rule::stmts_only, text) {
        Ok(pairs) => pairs,
        Err(e) => return Err(vec![error::syntax_error(file, text, &comments, &e)]),
    };
    let mut b = Builder {
        file,
        errors: Vec::new(),
    };
    let stmts = pairs
        .flat_map(|p| p.into_inner())
        .filter(|p| p.as_rule() == Rule::stmt)
        .map(|p| b.stmt(p))
        .collect();
    if b.errors.is_empty() {
        Ok(stmts)
    } else {
        Err(b.errors)
    }
}

/// Builds AST nodes from pairs, collecting literal errors as it goes.
struct Builder {
    file: FileId,
    errors: Vec<Diagnostic>,
}

impl Builder {
    fn ident(&mut self, p: Pair<'_, Rule>) -> Spanned<String> {
        let name = Spanned::new(p.as_str().to_string(), span(&p));
        if keywords::KEYWORDS.contains(&name.node.as_str()) {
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
