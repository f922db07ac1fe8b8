//! Expressions (evaluated in the current state, printed with their type) and statements
//! (run online from the current state).

use super::session::{Session, Watch};
use readylog_lang::ast::{Block, Expr, ExprKind};
use readylog_lang::check::Ty;
use readylog_lang::check::env::NameKind;
use readylog_lang::check::repl::{check_block, check_expr};
use readylog_lang::{Diagnostic, SourceFile, SourceMap, Span, Spanned, parse_expr, parse_stmts};
use readylog_runtime::compile::repl::{compile_expr, compile_proc};
use readylog_runtime::eval::Ctx;
use readylog_runtime::ir::{Ex, ProcId};
use readylog_runtime::value::Value;
use std::sync::Arc;

impl Session {
    /// Statements or an expression: an expression if it parses as one (a bare call of an
    /// action or procedure is a statement), else statements.
    pub fn code(&mut self, text: &str) {
        let id = self.loaded.sources.files().len();
        match parse_expr(id, text) {
            Ok(e) if !self.is_call_stmt(&e) => self.query(text, &e),
            Ok(_) => self.statements(&format!("{text};")),
            Err(expr_errors) => {
                if looks_like_expr(text) {
                    let name = self.input_name();
                    self.report(&expr_errors, &scratch(&self.loaded.sources, &name, text));
                } else {
                    self.statements(text);
                }
            }
        }
    }

    fn is_call_stmt(&self, e: &Expr) -> bool {
        let name = match &e.node {
            ExprKind::Call { name, .. } => &name.node,
            ExprKind::Name(n) => n,
            _ => return false,
        };
        matches!(
            self.env.lookup(name),
            Some(NameKind::Action(_) | NameKind::Proc(_))
        )
    }

    /// Checks and compiles an expression typed as the next input; prints the errors and returns
    /// `None` when it does not check.
    pub fn expression(&mut self, text: &str, e: &Expr) -> Option<(Ex, u16, Ty)> {
        let id = self.loaded.sources.files().len();
        let (ty, diags) = check_expr(&mut self.env, id, e);
        if !diags.is_empty() {
            let name = self.input_name();
            let sources = scratch(&self.loaded.sources, &name, text);
            if self.report(&diags, &sources) {
                return None;
            }
        }
        let cp = Arc::make_mut(&mut self.compiled);
        let (ex, locals) = compile_expr(&mut cp.prog, &self.env, id, e);
        Some((ex, locals, ty))
    }

    /// Evaluates an expression in the current state and prints it with its type.
    fn query(&mut self, text: &str, e: &Expr) {
        let Some((ex, locals, ty)) = self.expression(text, e) else {
            return;
        };
        let prog = &self.compiled.prog;
        match Ctx::new(prog, &self.state).eval(&ex, &mut vec![Value::None; locals as usize]) {
            Ok(v) => println!("{} : {ty}", super::show::value(&v, prog)),
            Err(err) => {
                let name = self.input_name();
                let sources = scratch(&self.loaded.sources, &name, text);
                super::show::failure(&err, &sources);
                self.failed = true;
            }
        }
    }

    /// Parses, checks and compiles statements as a new procedure; `None` (errors printed)
    /// when they do not check.
    pub fn procedure(&mut self, text: &str, proc_name: &str) -> Option<ProcId> {
        let name = self.input_name();
        let id = self.loaded.sources.files().len();
        let stmts = match parse_stmts(id, text) {
            Ok(s) => s,
            Err(diags) => {
                self.report(&diags, &scratch(&self.loaded.sources, &name, text));
                return None;
            }
        };
        let block: Block = Spanned::new(stmts, Span::new(0, text.len()));
        let diags: Vec<Diagnostic> = check_block(&mut self.env, id, &block);
        if self.report(&diags, &scratch(&self.loaded.sources, &name, text)) {
            return None;
        }
        self.loaded.sources.add(SourceFile::new(name, text));
        let cp = Arc::make_mut(&mut self.compiled);
        cp.sources = self.loaded.sources.clone();
        Some(compile_proc(&mut cp.prog, &self.env, id, proc_name, &block))
    }

    /// Runs statements online from the current state.
    fn statements(&mut self, text: &str) {
        if let Some(p) = self.procedure(text, "__repl") {
            self.start(p, text.trim().to_string(), None);
        }
    }

    /// `:watch EXPR`.
    pub fn watch(&mut self, text: &str) {
        let id = self.loaded.sources.files().len();
        let e = match parse_expr(id, text) {
            Ok(e) => e,
            Err(d) => {
                let name = self.input_name();
                self.report(&d, &scratch(&self.loaded.sources, &name, text));
                return;
            }
        };
        let Some((ex, locals, _)) = self.expression(text, &e) else {
            return;
        };
        self.watches.push(Watch {
            text: text.to_string(),
            ex,
            locals,
            last: None,
        });
        let s = self.state.clone();
        super::live::check_watches(&mut self.watches, &self.compiled.prog, &s);
    }

    /// Compiles the watched expressions again for a new program; drops those that no
    /// longer check, saying so.
    pub fn recompile_watches(&mut self) {
        for w in std::mem::take(&mut self.watches) {
            let id = self.loaded.sources.files().len();
            let Ok(e) = parse_expr(id, &w.text) else {
                continue;
            };
            let (_, diags) = check_expr(&mut self.env, id, &e);
            if !diags.is_empty() {
                println!("(watch `{}` removed: it no longer checks)", w.text);
                continue;
            }
            let cp = Arc::make_mut(&mut self.compiled);
            let (ex, locals) = compile_expr(&mut cp.prog, &self.env, id, &e);
            self.watches.push(Watch { ex, locals, ..w });
        }
    }
}

/// The session's sources with `text` added as the file `name`, for one message.
pub fn scratch(sources: &SourceMap, name: &str, text: &str) -> SourceMap {
    let mut s = sources.clone();
    s.add(SourceFile::new(name.to_string(), text.to_string()));
    s
}

/// Whether a text that parses neither way was meant as an expression: it ends without `;`
/// or `}`.
fn looks_like_expr(text: &str) -> bool {
    let t = text.trim_end();
    !(t.ends_with(';') || t.ends_with('}'))
}
