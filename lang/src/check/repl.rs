//! Checking what is typed at a REPL against the name table of a program that checked clean:
//! an expression (whose type is wanted) or a block of statements.

use super::{Checker, Env, Ty};
use crate::ast::{Block, Expr};
use crate::diag::{self, Diagnostic};
use crate::source::FileId;

/// Checks the expression `e` of file `file` against `env`; returns its type and the
/// diagnostics, sorted. `env` is lent to the checker and given back unchanged.
pub fn check_expr(env: &mut Env, file: FileId, e: &Expr) -> (Ty, Vec<Diagnostic>) {
    with_checker(env, file, |c| c.infer(e, None))
}

/// Checks the statements `b` of file `file` against `env`, as the body of a procedure
/// without parameters; returns the diagnostics, sorted.
pub fn check_block(env: &mut Env, file: FileId, b: &Block) -> Vec<Diagnostic> {
    with_checker(env, file, |c| c.block(b)).1
}

fn with_checker<R>(
    env: &mut Env,
    file: FileId,
    f: impl FnOnce(&mut Checker) -> R,
) -> (R, Vec<Diagnostic>) {
    let mut c = Checker {
        env: std::mem::take(env),
        diags: Vec::new(),
        file,
        scope: Vec::new(),
        inits: Vec::new(),
    };
    let r = f(&mut c);
    *env = c.env;
    diag::sort(&mut c.diags);
    (r, c.diags)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::{check, load};

    fn env(text: &str) -> Env {
        let (loaded, diags) = load("t.rlg", text.to_string(), &mut |_| Err("no".into()));
        assert!(diags.is_empty(), "{diags:?}");
        let (env, diags) = check(&loaded);
        assert!(diags.is_empty(), "{diags:?}");
        env
    }

    const PROGRAM: &str = "domain Room = { hall, lab }\nfluent at: Room = hall\n\
        fluent n(r: Room): int = 0\naction go(r: Room) { effect { at := r; } }\n";

    #[test]
    fn an_expression_has_its_type() {
        let mut env = env(PROGRAM);
        let e = crate::parse_expr(1, "n(at) + 1").unwrap();
        let (ty, diags) = check_expr(&mut env, 1, &e);
        assert!(diags.is_empty(), "{diags:?}");
        assert_eq!(ty.to_string(), "int");
        let e = crate::parse_expr(1, "at").unwrap();
        assert_eq!(check_expr(&mut env, 1, &e).0.to_string(), "Room");
        assert!(env.lookup("go").is_some(), "the name table is given back");
    }

    #[test]
    fn an_unknown_name_is_reported_in_the_input_file() {
        let mut env = env(PROGRAM);
        let e = crate::parse_expr(7, "n(att)").unwrap();
        let (_, diags) = check_expr(&mut env, 7, &e);
        assert_eq!(diags.len(), 1);
        assert_eq!(diags[0].file, 7);
        assert_eq!((diags[0].span.start, diags[0].span.end), (2, 5));
    }

    #[test]
    fn statements_are_checked_like_a_procedure_body() {
        let mut env = env(PROGRAM);
        let ok = crate::parse_stmts(1, "go(lab); let k = n(lab); test k >= 0;").unwrap();
        let ok = crate::Spanned::new(ok, crate::Span::new(0, 37));
        assert!(check_block(&mut env, 1, &ok).is_empty());
        let bad = crate::parse_stmts(1, "go(3);").unwrap();
        let bad = crate::Spanned::new(bad, crate::Span::new(0, 6));
        assert_eq!(check_block(&mut env, 1, &bad).len(), 1);
    }
}
