//! Compiling what is typed at a REPL into an already compiled program: an expression to
//! evaluate, or statements as a new parameterless procedure.
//!
//! Both take a program compiled by [`compile`](super::compile) from the same checker name
//! table `env`, and input that checked clean against that table.

use super::Compiler;
use crate::ir::*;
use readylog_lang::FileId;
use readylog_lang::ast::{Block, Expr};
use readylog_lang::check::Env;

/// Compiles `e` (from file `file`) against `prog`; returns the expression and the size of the
/// frame it needs (its bound variables).
pub fn compile_expr(prog: &mut Program, env: &Env, file: FileId, e: &Expr) -> (Ex, u16) {
    with_compiler(prog, env, file, |c| {
        c.begin(&[]);
        let ex = c.expr(e);
        (ex, c.max_slot)
    })
}

/// Compiles `body` (from file `file`) as a new parameterless procedure `name` of `prog` and
/// returns its id. The name then refers to the new procedure.
pub fn compile_proc(
    prog: &mut Program,
    env: &Env,
    file: FileId,
    name: &str,
    body: &Block,
) -> ProcId {
    with_compiler(prog, env, file, |c| {
        let id = c.prog.procs.len() as ProcId;
        c.prog.names.insert(name.to_string(), Named::Proc(id));
        c.prog.procs.push(Proc {
            name: name.to_string(),
            arity: 0,
            locals: 0,
            body: 0,
            loc: c.loc(body.span),
            ranged: Vec::new(),
        });
        c.begin(&[]);
        c.proc = Some(id);
        let list = c.block(body);
        c.proc = None;
        let p = &mut c.prog.procs[id as usize];
        p.body = list;
        p.locals = c.max_slot;
        id
    })
}

/// Runs `f` with a compiler that continues `prog` (moved in and back out, not copied).
fn with_compiler<R>(
    prog: &mut Program,
    env: &Env,
    file: FileId,
    f: impl FnOnce(&mut Compiler<'_>) -> R,
) -> R {
    let mut c = Compiler::new(env);
    c.prog = std::mem::take(prog);
    c.symbol_ids = c
        .prog
        .symbols
        .iter()
        .enumerate()
        .map(|(i, s)| (s.clone(), i as u32))
        .collect();
    c.file = file;
    let r = f(&mut c);
    *prog = c.prog;
    // The compiled expressions cover the program as it was: compile again on next use.
    prog.compiled = std::sync::OnceLock::new();
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::Ctx;
    use crate::value::Value;
    use readylog_lang::check::{check, load};

    fn program(text: &str) -> (Program, Env) {
        let (loaded, diags) = load("t.rlg", text.to_string(), &mut |_| Err("no".into()));
        assert!(diags.is_empty(), "{diags:?}");
        let (env, diags) = check(&loaded);
        assert!(diags.is_empty(), "{diags:?}");
        (super::super::compile(&loaded, &env), env)
    }

    #[test]
    fn an_expression_reads_the_programs_fluents_and_symbols() {
        let (mut prog, env) = program("domain D = { a, b }\nfluent x: int = 4\nfluent d: D = b\n");
        let e = readylog_lang::parse_expr(1, "x * 2 + count y in D: y != d").unwrap();
        let (ex, locals) = compile_expr(&mut prog, &env, 1, &e);
        assert_eq!(locals, 1);
        let s = crate::act::initial_state(&prog).unwrap();
        let v = Ctx::new(&prog, &s).eval(&ex, &mut vec![Value::None; 1]);
        assert_eq!(v.unwrap(), Value::Int(9));
    }

    #[test]
    fn statements_become_a_new_procedure() {
        let (mut prog, env) = program("fluent x: int = 0\naction inc { effect { x := x + 1; } }\n");
        let before = prog.procs.len();
        let stmts = readylog_lang::parse_stmts(1, "inc; inc;").unwrap();
        let body = readylog_lang::Spanned::new(stmts, readylog_lang::Span::new(0, 10));
        let p = compile_proc(&mut prog, &env, 1, "__repl", &body);
        assert_eq!(p as usize, before);
        assert_eq!(prog.proc_named("__repl"), Some(p));
        assert_eq!(prog.lists[prog.procs[p as usize].body as usize].len(), 2);
    }
}
