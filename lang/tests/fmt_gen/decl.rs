//! Random declarations of every kind, with action items and nested effects.

use super::expr::normal as expr;
use super::stmt::block;
use super::{ident, params, sp, type_expr};
use proptest::option::of;
use proptest::prelude::*;
use readylog_lang::ast::*;

fn effect() -> impl Strategy<Value = Effect> {
    let assign =
        (ident(), prop::collection::vec(expr(), 0..3), expr()).prop_map(|(target, args, value)| {
            EffectKind::Assign {
                target,
                args,
                value,
            }
        });
    assign.prop_map(sp).prop_recursive(3, 16, 3, |inner| {
        let effects = move || prop::collection::vec(inner.clone(), 0..3);
        prop_oneof![
            (expr(), effects(), effects(), any::<bool>()).prop_map(
                |(cond, then, otherwise, chain)| {
                    let else_if = chain
                        && otherwise.len() == 1
                        && matches!(otherwise[0].node, EffectKind::If { .. });
                    EffectKind::If {
                        cond,
                        then,
                        otherwise,
                        else_if,
                    }
                }
            ),
            (ident(), expr(), of(expr()), effects()).prop_map(|(var, domain, cond, body)| {
                EffectKind::For {
                    var,
                    domain,
                    cond,
                    body,
                }
            }),
        ]
        .prop_map(sp)
    })
}

fn effects() -> impl Strategy<Value = Vec<Effect>> {
    prop::collection::vec(effect(), 0..3)
}

fn action_item() -> impl Strategy<Value = ActionItem> {
    let outcome = (ident(), expr(), of(expr()), of(expr()), effects()).prop_map(
        |(name, prob, requires, observe, effects)| Outcome {
            name,
            prob,
            requires,
            observe,
            effects,
        },
    );
    prop_oneof![
        expr().prop_map(ActionItemKind::Requires),
        expr().prop_map(ActionItemKind::Duration),
        effects().prop_map(ActionItemKind::Effect),
        outcome.prop_map(|o| ActionItemKind::Outcome(o.into())),
    ]
    .prop_map(sp)
}

fn action() -> impl Strategy<Value = ActionDecl> {
    let senses = (ident(), prop::collection::vec(expr(), 0..2))
        .prop_map(|(fluent, args)| Senses { fluent, args });
    let head = (
        any::<bool>(),
        any::<bool>(),
        ident(),
        params(),
        any::<bool>(),
    );
    let body = (
        of(senses),
        any::<bool>(),
        prop::collection::vec(action_item(), 0..3),
    );
    (head, body).prop_map(
        |((ext, exo, name, params, p), (senses, b, items))| ActionDecl {
            is_extern: ext,
            is_exogenous: exo,
            name,
            has_parens: p || !params.is_empty(),
            params,
            senses,
            has_body: b || !items.is_empty(),
            items,
        },
    )
}

fn fluent() -> impl Strategy<Value = FluentDecl> {
    let kind = prop::sample::select(vec![
        FluentKind::Plain,
        FluentKind::Sensed,
        FluentKind::Shared,
        FluentKind::Continuous,
    ]);
    let head = (any::<bool>(), kind, ident(), params(), any::<bool>());
    (head, type_expr(), of(expr())).prop_map(|((ext, kind, name, params, p), ty, init)| {
        FluentDecl {
            is_extern: ext,
            kind,
            name,
            has_parens: p || !params.is_empty(),
            params,
            ty,
            init,
        }
    })
}

fn domain() -> impl Strategy<Value = DomainDecl> {
    let def = prop_oneof![
        prop::collection::vec(ident(), 0..4).prop_map(DomainDef::Symbols),
        (any::<i64>(), any::<i64>()).prop_map(|(lo, hi)| DomainDef::Range(sp(lo), sp(hi))),
    ];
    (any::<bool>(), ident(), of(def)).prop_map(|(is_extern, name, def)| DomainDecl {
        is_extern,
        name,
        def,
    })
}

/// Any declaration.
pub fn decl() -> impl Strategy<Value = Decl> {
    let path = "[a-z_/]{1,8}\\.rlg".prop_map(|p| DeclKind::Import(sp(p)));
    let init =
        (ident(), prop::collection::vec(expr(), 0..3), expr()).prop_map(|(fluent, args, value)| {
            DeclKind::Init(InitDecl {
                fluent,
                args,
                value,
            })
        });
    let function = (any::<bool>(), ident(), params(), type_expr(), of(expr())).prop_map(
        |(is_extern, name, params, ret, body)| {
            DeclKind::Fn(FnDecl {
                is_extern,
                name,
                params,
                ret,
                body,
            })
        },
    );
    let reward = (any::<bool>(), expr())
        .prop_map(|(leaves, expr)| DeclKind::Reward(RewardDecl { leaves, expr }));
    let proc = (ident(), params(), block())
        .prop_map(|(name, params, body)| DeclKind::Proc(ProcDecl { name, params, body }));
    prop_oneof![
        path,
        domain().prop_map(DeclKind::Domain),
        fluent().prop_map(DeclKind::Fluent),
        init,
        function,
        action().prop_map(DeclKind::Action),
        reward,
        proc,
    ]
    .prop_map(sp)
}
