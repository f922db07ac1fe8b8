//! Declarations: one builder per grammar rule.

use super::{Builder, Rule, children, opening, span};
use crate::ast::*;
use pest::iterators::Pair;

impl Builder {
    /// Builds a `decl` pair.
    pub(super) fn decl(&mut self, p: Pair<'_, Rule>) -> Decl {
        let inner = children(p).next();
        let Some(d) = inner else {
            return Decl::new(DeclKind::Import(Spanned::default()), Span::default());
        };
        let s = span(&d);
        let kind = match d.as_rule() {
            Rule::import_decl => self.import_decl(d),
            Rule::domain_decl => DeclKind::Domain(self.domain_decl(d)),
            Rule::fluent_decl => DeclKind::Fluent(self.fluent_decl(d)),
            Rule::init_decl => DeclKind::Init(self.init_decl(d)),
            Rule::fn_decl => DeclKind::Fn(self.fn_decl(d)),
            Rule::action_decl => DeclKind::Action(self.action_decl(d)),
            Rule::reward_decl => DeclKind::Reward(self.reward_decl(d)),
            _ => DeclKind::Proc(self.proc_decl(d)),
        };
        Decl::new(kind, s)
    }

    fn import_decl(&mut self, p: Pair<'_, Rule>) -> DeclKind {
        let lit = children(p).next();
        let path = lit.map(|l| {
            let s = span(&l);
            match self.primary_text(l) {
                ExprKind::Text(t) => Spanned::new(t, s),
                _ => Spanned::new(String::new(), s),
            }
        });
        DeclKind::Import(path.unwrap_or_default())
    }

    fn primary_text(&mut self, p: Pair<'_, Rule>) -> ExprKind {
        let s = span(&p);
        let raw = children(p).next().map_or("", |i| i.as_str()).to_string();
        if raw.contains('\\') {
            self.errors.push(crate::diag::Diagnostic::error(
                crate::code::Code::BadLiteral,
                self.file,
                s,
                "an import path cannot contain escapes",
            ));
        }
        ExprKind::Text(raw)
    }

    fn domain_decl(&mut self, p: Pair<'_, Rule>) -> DomainDecl {
        let mut is_extern = false;
        let mut name = Ident::default();
        let mut def = None;
        for c in children(p) {
            match c.as_rule() {
                Rule::extern_kw => is_extern = true,
                Rule::ident => name = self.ident(c),
                Rule::domain_def => def = children(c).next().map(|d| self.domain_def(d)),
                _ => {}
            }
        }
        DomainDecl {
            is_extern,
            name,
            def,
        }
    }

    fn domain_def(&mut self, p: Pair<'_, Rule>) -> DomainDef {
        if p.as_rule() == Rule::domain_syms {
            return DomainDef::Symbols(
                children(p)
                    .filter(|c| c.as_rule() == Rule::ident)
                    .map(|c| self.ident(c))
                    .collect(),
            );
        }
        let mut ends = children(p).map(|c| self.signed_int(c));
        let lo = ends.next().unwrap_or_default();
        let hi = ends.next().unwrap_or_default();
        DomainDef::Range(lo, hi)
    }

    fn signed_int(&mut self, p: Pair<'_, Rule>) -> Spanned<i64> {
        let s = span(&p);
        match p.as_str().parse::<i64>() {
            Ok(v) => Spanned::new(v, s),
            Err(_) => {
                self.literal_too_large(s);
                Spanned::new(0, s)
            }
        }
    }

    fn fluent_decl(&mut self, p: Pair<'_, Rule>) -> FluentDecl {
        let mut d = FluentDecl {
            is_extern: false,
            kind: FluentKind::Plain,
            name: Ident::default(),
            params: Vec::new(),
            has_parens: false,
            ty: TypeExpr::default(),
            init: None,
        };
        for c in children(p) {
            match c.as_rule() {
                Rule::extern_kw => d.is_extern = true,
                Rule::fluent_kind => {
                    d.kind = match c.as_str() {
                        "sensed" => FluentKind::Sensed,
                        "shared" => FluentKind::Shared,
                        _ => FluentKind::Continuous,
                    }
                }
                Rule::ident => d.name = self.ident(c),
                Rule::params => {
                    d.has_parens = true;
                    d.params = self.params(c);
                }
                Rule::type_expr => d.ty = self.type_expr(c),
                _ => d.init = Some(self.expr(c)),
            }
        }
        d
    }

    fn init_decl(&mut self, p: Pair<'_, Rule>) -> InitDecl {
        let mut d = InitDecl {
            fluent: Ident::default(),
            args: Vec::new(),
            value: Expr::default(),
        };
        for c in children(p) {
            match c.as_rule() {
                Rule::ident => d.fluent = self.ident(c),
                Rule::call_args => d.args = self.exprs(c),
                _ => d.value = self.expr(c),
            }
        }
        d
    }

    fn fn_decl(&mut self, p: Pair<'_, Rule>) -> FnDecl {
        let mut d = FnDecl {
            is_extern: false,
            name: Ident::default(),
            params: Vec::new(),
            ret: TypeExpr::default(),
            body: None,
        };
        for c in children(p) {
            match c.as_rule() {
                Rule::extern_kw => d.is_extern = true,
                Rule::ident => d.name = self.ident(c),
                Rule::params => d.params = self.params(c),
                Rule::type_expr => d.ret = self.type_expr(c),
                _ => d.body = Some(self.expr(c)),
            }
        }
        d
    }

    fn action_decl(&mut self, p: Pair<'_, Rule>) -> ActionDecl {
        let mut d = ActionDecl {
            is_extern: false,
            is_exogenous: false,
            name: Ident::default(),
            params: Vec::new(),
            has_parens: false,
            senses: None,
            has_body: false,
            items: Vec::new(),
        };
        for c in children(p) {
            match c.as_rule() {
                Rule::extern_kw => d.is_extern = true,
                Rule::exogenous_kw => d.is_exogenous = true,
                Rule::ident => d.name = self.ident(c),
                Rule::params => {
                    d.has_parens = true;
                    d.params = self.params(c);
                }
                Rule::senses => d.senses = Some(self.senses(c)),
                _ => {
                    d.has_body = true;
                    let at = opening(&c);
                    let items = self.nested(at, "block", |b| {
                        children(c).map(|i| b.action_item(i)).collect()
                    });
                    d.items = items.unwrap_or_default();
                }
            }
        }
        d
    }

    fn senses(&mut self, p: Pair<'_, Rule>) -> Senses {
        let mut it = children(p);
        let fluent = it.next().map(|f| self.ident(f)).unwrap_or_default();
        let args = it.next().map(|a| self.exprs(a)).unwrap_or_default();
        Senses { fluent, args }
    }

    fn action_item(&mut self, p: Pair<'_, Rule>) -> ActionItem {
        let Some(item) = children(p).next() else {
            return ActionItem::default_requires();
        };
        let s = span(&item);
        let kind = match item.as_rule() {
            Rule::requires_item => ActionItemKind::Requires(self.first_child_expr(item)),
            Rule::duration_item => ActionItemKind::Duration(self.first_child_expr(item)),
            Rule::effect_item => ActionItemKind::Effect(
                children(item)
                    .next()
                    .map(|b| self.effect_block(b))
                    .unwrap_or_default(),
            ),
            _ => ActionItemKind::Outcome(Box::new(self.outcome(item))),
        };
        ActionItem::new(kind, s)
    }

    fn first_child_expr(&mut self, p: Pair<'_, Rule>) -> Expr {
        children(p)
            .find(|c| c.as_rule() == Rule::expr)
            .map(|e| self.expr(e))
            .unwrap_or_default()
    }

    fn outcome(&mut self, p: Pair<'_, Rule>) -> Outcome {
        let mut o = Outcome {
            name: Ident::default(),
            prob: Expr::default(),
            requires: None,
            observe: None,
            effects: Vec::new(),
        };
        for c in children(p) {
            match c.as_rule() {
                Rule::ident => o.name = self.ident(c),
                Rule::expr => o.prob = self.expr(c),
                Rule::outcome_req => o.requires = Some(self.first_child_expr(c)),
                Rule::outcome_obs => o.observe = Some(self.first_child_expr(c)),
                _ => o.effects = self.effect_block(c),
            }
        }
        o
    }

    /// Builds an `effect_block` pair.
    pub(super) fn effect_block(&mut self, p: Pair<'_, Rule>) -> Vec<Effect> {
        let at = opening(&p);
        let effects = self.nested(at, "block", |b| {
            children(p)
                .filter_map(|e| children(e).next())
                .map(|e| b.effect(e))
                .collect()
        });
        effects.unwrap_or_default()
    }

    fn effect(&mut self, p: Pair<'_, Rule>) -> Effect {
        let s = span(&p);
        let kind = match p.as_rule() {
            Rule::effect_assign => {
                let mut target = Ident::default();
                let mut args = Vec::new();
                let mut value = Expr::default();
                for c in children(p) {
                    match c.as_rule() {
                        Rule::ident => target = self.ident(c),
                        Rule::call_args => args = self.exprs(c),
                        _ => value = self.expr(c),
                    }
                }
                EffectKind::Assign {
                    target,
                    args,
                    value,
                }
            }
            Rule::effect_if => self.effect_if(p),
            _ => self.effect_for(p),
        };
        Effect::new(kind, s)
    }

    fn effect_if(&mut self, p: Pair<'_, Rule>) -> EffectKind {
        let mut cond = Expr::default();
        let mut then = Vec::new();
        let mut otherwise = Vec::new();
        let mut else_if = false;
        let mut seen_then = false;
        for c in children(p) {
            match c.as_rule() {
                Rule::expr => cond = self.expr(c),
                Rule::effect_block if !seen_then => {
                    then = self.effect_block(c);
                    seen_then = true;
                }
                Rule::effect_block => otherwise = self.effect_block(c),
                _ => {
                    else_if = true;
                    let at = opening(&c);
                    otherwise = self
                        .nested(at, "`else if`", |b| vec![b.effect(c)])
                        .unwrap_or_default();
                }
            }
        }
        EffectKind::If {
            cond,
            then,
            otherwise,
            else_if,
        }
    }

    fn effect_for(&mut self, p: Pair<'_, Rule>) -> EffectKind {
        let mut var = Ident::default();
        let mut exprs = Vec::new();
        let mut body = Vec::new();
        for c in children(p) {
            match c.as_rule() {
                Rule::ident => var = self.ident(c),
                Rule::expr => exprs.push(self.expr(c)),
                _ => body = self.effect_block(c),
            }
        }
        let mut exprs = exprs.into_iter();
        let domain = exprs.next().unwrap_or_default();
        EffectKind::For {
            var,
            domain,
            cond: exprs.next(),
            body,
        }
    }

    fn reward_decl(&mut self, p: Pair<'_, Rule>) -> RewardDecl {
        let mut leaves = false;
        let mut expr = Expr::default();
        for c in children(p) {
            match c.as_rule() {
                Rule::leaves_kw => leaves = true,
                _ => expr = self.expr(c),
            }
        }
        RewardDecl { leaves, expr }
    }

    fn proc_decl(&mut self, p: Pair<'_, Rule>) -> ProcDecl {
        let mut d = ProcDecl {
            name: Ident::default(),
            params: Vec::new(),
            body: Block::default(),
        };
        for c in children(p) {
            match c.as_rule() {
                Rule::ident => d.name = self.ident(c),
                Rule::params => d.params = self.params(c),
                _ => d.body = self.block(c),
            }
        }
        d
    }

    fn params(&mut self, p: Pair<'_, Rule>) -> Vec<Param> {
        children(p)
            .map(|param| {
                let mut it = children(param);
                let name = it.next().map(|n| self.ident(n)).unwrap_or_default();
                let ty = it.next().map(|t| self.type_expr(t)).unwrap_or_default();
                Param { name, ty }
            })
            .collect()
    }

    fn type_expr(&mut self, p: Pair<'_, Rule>) -> TypeExpr {
        let s = span(&p);
        let mut it = children(p).peekable();
        let name = it
            .next()
            .map(|n| n.as_str().to_string())
            .unwrap_or_default();
        let mut ty = TypeKind::Named(name.clone());
        let mut inner_end = s.start + name.len();
        if let Some(arg) = it.next_if(|c| c.as_rule() == Rule::type_expr) {
            if name != "list" {
                self.errors.push(
                    crate::diag::Diagnostic::error(
                        crate::code::Code::Syntax,
                        self.file,
                        s,
                        format!("`{name}` does not take a type argument"),
                    )
                    .with_hint("only `list<T>` has a type argument"),
                );
            }
            let at = opening(&arg);
            let arg = self
                .nested(at, "type", |b| b.type_expr(arg))
                .unwrap_or_default();
            inner_end = arg.span.end + 1;
            ty = TypeKind::List(Box::new(arg));
        }
        if it.next().is_some() {
            let inner = TypeExpr::new(ty, Span::new(s.start, inner_end));
            ty = TypeKind::Optional(Box::new(inner));
        }
        TypeExpr::new(ty, s)
    }
}

impl ActionItem {
    fn default_requires() -> Self {
        ActionItem::new(ActionItemKind::Requires(Expr::default()), Span::default())
    }
}
