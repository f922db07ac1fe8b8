//! Actions: their items, outcomes and probabilities, and effects.

use super::Checker;
use super::env::NameKind;
use super::types::Ty;
use crate::ast::{ActionDecl, ActionItemKind, Effect, EffectKind, Expr, ExprKind, FluentKind};
use crate::code::Code;
use crate::span::Span;

impl Checker {
    pub(crate) fn action(&mut self, a: &ActionDecl) {
        self.bind_params(&a.params);
        if let Some(s) = &a.senses {
            self.senses(&s.fluent.node, s.fluent.span, &s.args);
        }
        let mut requires: Option<Span> = None;
        let mut effect: Option<Span> = None;
        let mut outcomes: Vec<(&crate::span::Ident, Option<f64>)> = Vec::new();
        for item in &a.items {
            match &item.node {
                ActionItemKind::Requires(c) => {
                    if requires.is_some() {
                        self.error(
                            Code::ActionShape,
                            item.span,
                            "an action has at most one `requires`",
                        )
                        .hint("join the conditions with `and`");
                    }
                    requires = Some(item.span);
                    self.expect_bool(c, "the condition of `requires`");
                }
                ActionItemKind::Duration(d) => {
                    self.expect_numeric(d, "the duration");
                }
                ActionItemKind::Effect(effs) => {
                    if effect.is_some() || !outcomes.is_empty() {
                        self.error(
                            Code::ActionShape,
                            item.span,
                            "an action has one `effect` block or outcomes, not both",
                        )
                        .hint("put the common effects into every outcome");
                    }
                    effect = Some(item.span);
                    self.effects(effs);
                }
                ActionItemKind::Outcome(o) => {
                    if effect.is_some() {
                        self.error(
                            Code::ActionShape,
                            item.span,
                            "an action has one `effect` block or outcomes, not both",
                        )
                        .hint("put the common effects into every outcome");
                    }
                    if let Some((prev, _)) = outcomes.iter().find(|(n, _)| n.node == o.name.node) {
                        let (f, s) = (self.file, prev.span);
                        self.error(
                            Code::Duplicate,
                            o.name.span,
                            format!("outcome `{}` is declared twice", o.name.node),
                        )
                        .related(f, s, "first declared here");
                    }
                    let p = self.probability(
                        &o.prob,
                        &format!("the probability of outcome `{}`", o.name.node),
                    );
                    if let Some(r) = &o.requires {
                        self.expect_bool(r, "the condition of `requires`");
                    }
                    if let Some(ob) = &o.observe {
                        self.expect_bool(ob, "the condition of `observe`");
                    }
                    self.effects(&o.effects);
                    outcomes.push((&o.name, p));
                }
            }
        }
        self.prob_sum(a, &outcomes);
    }

    fn prob_sum(&mut self, a: &ActionDecl, outcomes: &[(&crate::span::Ident, Option<f64>)]) {
        if outcomes.is_empty() || outcomes.iter().any(|(_, p)| p.is_none()) {
            return;
        }
        let sum: f64 = outcomes.iter().filter_map(|(_, p)| *p).sum();
        let shown_sum = (sum * 1e12).round() / 1e12;
        if (sum - 1.0).abs() > 1e-9 {
            let shown: Vec<String> = outcomes
                .iter()
                .map(|(n, p)| format!("{} {}", n.node, p.unwrap_or(0.0)))
                .collect();
            self.error(
                Code::ProbSum,
                a.name.span,
                format!(
                    "the outcome probabilities of `{}` sum to {shown_sum}, not 1",
                    a.name.node
                ),
            )
            .hint(format!(
                "nature picks exactly one outcome: {}",
                shown.join(", ")
            ));
        }
    }

    fn senses(&mut self, name: &str, span: Span, args: &[Expr]) {
        match self.env.lookup(name) {
            Some(NameKind::Fluent(i)) => {
                let f = self.env.fluents[i].clone();
                self.args(name, "fluent", &f.params, args, span);
            }
            Some(kind) => {
                self.error(
                    Code::WrongKind,
                    span,
                    format!("`{name}` is {}; an action senses a fluent", kind.describe()),
                );
            }
            None => self.unknown_name(name, span),
        }
    }

    /// Checks a list of simultaneous effects.
    pub(crate) fn effects(&mut self, effs: &[Effect]) {
        let mut assigned: Vec<(&str, &[Expr], Span)> = Vec::new();
        for e in effs {
            match &e.node {
                EffectKind::Assign {
                    target,
                    args,
                    value,
                } => {
                    self.assign(&target.node, target.span, args, value);
                    if let Some((_, _, prev)) = assigned
                        .iter()
                        .find(|(t, a, _)| *t == target.node && *a == args.as_slice())
                    {
                        let (f, s) = (self.file, *prev);
                        self.error(Code::DoubleAssign, e.span, format!("`{}` is assigned twice by one effect", target.node))
                            .related(f, s, "first assigned here")
                            .hint("effects are simultaneous: each fluent instance gets one new value per action");
                    }
                    assigned.push((&target.node, args, e.span));
                }
                EffectKind::If {
                    cond,
                    then,
                    otherwise,
                    ..
                } => {
                    self.expect_bool(cond, "the condition of `if`");
                    self.effects(then);
                    self.effects(otherwise);
                }
                EffectKind::For {
                    var,
                    domain,
                    cond,
                    body,
                } => {
                    let elem = self.range_elem(domain);
                    self.scope.push((var.node.clone(), elem));
                    if let Some(c) = cond {
                        self.expect_bool(c, "the condition of `for ... where`");
                    }
                    self.effects(body);
                    self.scope.pop();
                }
            }
        }
    }

    fn assign(&mut self, target: &str, span: Span, args: &[Expr], value: &Expr) {
        let what = if self.local(target).is_some() {
            Some("a local value".to_string())
        } else {
            match self.env.lookup(target) {
                Some(NameKind::Fluent(_)) => None,
                Some(kind) => Some(kind.describe().to_string()),
                None if self.env.symbols.contains_key(target) => {
                    Some("a domain symbol".to_string())
                }
                None => {
                    self.unknown_name(target, span);
                    return;
                }
            }
        };
        if let Some(what) = what {
            self.error(
                Code::AssignNonFluent,
                span,
                format!("cannot assign to `{target}`: it is {what}"),
            )
            .hint("effects assign fluents only; declare `fluent` for a value that actions change");
            self.infer(value, None);
            return;
        }
        let Some(NameKind::Fluent(i)) = self.env.lookup(target) else {
            return;
        };
        let f = self.env.fluents[i].clone();
        self.args(target, "fluent", &f.params, args, span);
        if f.kind == FluentKind::Continuous {
            if let ExprKind::Call { name, args: targs } = &value.node {
                if name.node == "linear" || name.node == "toward" {
                    self.trajectory(&name.node, targs, &f.ty, value.span);
                    return;
                }
            }
        }
        self.expect(value, &f.ty, &format!("the value of `{target}`"));
    }

    fn trajectory(&mut self, name: &str, args: &[Expr], ty: &Ty, span: Span) {
        let k = if name == "linear" { 2 } else { 3 };
        if args.len() != k {
            self.error(
                Code::Arity,
                span,
                format!(
                    "`{name}` takes {k} arguments, but {} were given",
                    args.len()
                ),
            )
            .hint(if name == "linear" {
                "`linear(start, rate)`"
            } else {
                "`toward(from, to, speed)`"
            });
            return;
        }
        self.expect(&args[0], ty, &format!("the start of `{name}`"));
        if name == "toward" {
            self.expect(&args[1], ty, "the target of `toward`");
        }
        self.expect_numeric(
            &args[k - 1],
            if name == "linear" {
                "the rate"
            } else {
                "the speed"
            },
        );
    }
}
