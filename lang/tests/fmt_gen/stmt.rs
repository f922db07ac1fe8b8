//! Random statements of every kind, nested through their blocks.

use super::expr::normal as expr;
use super::{ident, sp};
use proptest::prelude::*;
use readylog_lang::ast::{Block, Else, PlanOpt, Stmt, StmtKind};

fn exprs() -> impl Strategy<Value = Vec<readylog_lang::ast::Expr>> {
    prop::collection::vec(expr(), 0..3)
}

fn plan_opts() -> impl Strategy<Value = Vec<PlanOpt>> {
    let key = prop::sample::select(vec!["horizon", "reward", "discount", "budget", "if"])
        .prop_map(|k| sp(k.to_string()));
    prop::collection::vec(
        (key, expr()).prop_map(|(key, value)| PlanOpt { key, value }),
        0..3,
    )
}

fn simple() -> impl Strategy<Value = StmtKind> {
    prop_oneof![
        (ident(), exprs(), any::<bool>()).prop_map(|(name, args, p)| StmtKind::Call {
            has_parens: p || !args.is_empty(),
            name,
            args,
        }),
        expr().prop_map(StmtKind::Test),
        expr().prop_map(StmtKind::WaitFor),
        (ident(), expr()).prop_map(|(name, value)| StmtKind::Let { name, value }),
        prop::collection::vec(expr(), 1..3).prop_map(StmtKind::Report),
        Just(StmtKind::Fail),
        Just(StmtKind::Nil),
    ]
}

/// Any statement.
pub fn stmt() -> impl Strategy<Value = Stmt> {
    simple().prop_map(sp).prop_recursive(3, 24, 3, |inner| {
        let block = move || prop::collection::vec(inner.clone(), 0..3).prop_map(sp);
        let one = block.clone();
        let blocks = move || prop::collection::vec(one(), 1..4);
        let else_part = prop_oneof![
            Just(None),
            block().prop_map(|b| Some(Else::Block(b))),
            (expr(), block(), proptest::option::of(block())).prop_map(|(cond, then, last)| {
                let otherwise = last.map(Else::Block);
                let inner = StmtKind::If {
                    cond,
                    then,
                    otherwise,
                };
                Some(Else::If(Box::new(sp(inner))))
            }),
        ];
        prop_oneof![
            (expr(), block(), else_part).prop_map(|(cond, then, otherwise)| StmtKind::If {
                cond,
                then,
                otherwise
            }),
            (expr(), block()).prop_map(|(cond, body)| StmtKind::While { cond, body }),
            (expr(), block()).prop_map(|(cond, body)| StmtKind::Whenever { cond, body }),
            (expr(), block()).prop_map(|(cond, body)| StmtKind::WithCtrl { cond, body }),
            block().prop_map(StmtKind::Loop),
            block().prop_map(StmtKind::Star),
            blocks().prop_map(StmtKind::Choose),
            blocks().prop_map(StmtKind::Conc),
            blocks().prop_map(StmtKind::PConc),
            (ident(), expr(), proptest::option::of(expr()), block()).prop_map(
                |(var, domain, cond, body)| StmtKind::Pick {
                    var,
                    domain,
                    cond,
                    body
                }
            ),
            (expr(), block(), proptest::option::of(block()))
                .prop_map(|(p, then, otherwise)| StmtKind::Prob { p, then, otherwise }),
            (plan_opts(), block()).prop_map(|(opts, body)| StmtKind::Solve { opts, body }),
            (plan_opts(), any::<bool>(), block()).prop_map(|(opts, p, body)| {
                StmtKind::Search {
                    has_parens: p || !opts.is_empty(),
                    opts,
                    body,
                }
            }),
            simple(),
        ]
        .prop_map(sp)
    })
}

/// A block of statements.
pub fn block() -> impl Strategy<Value = Block> {
    prop::collection::vec(stmt(), 0..4).prop_map(sp)
}
