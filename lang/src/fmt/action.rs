//! Action declarations: the header, then one item per line; effects one per line.

use super::decl::{call_args, params};
use super::expr::expr;
use super::printer::Printer;
use crate::ast::{ActionDecl, ActionItem, ActionItemKind, Effect, EffectKind, Expr};

/// The widest line an effect block is joined onto.
const MAX_WIDTH: usize = 100;

impl Printer<'_> {
    /// Prints an action's header and body; `close` is the body's closing brace.
    pub(super) fn action(&mut self, a: &ActionDecl, close: usize) {
        let ext = if a.is_extern { "extern " } else { "" };
        let exo = if a.is_exogenous { "exogenous " } else { "" };
        self.push(&format!("{ext}{exo}action {}", a.name.node));
        if a.has_parens || !a.params.is_empty() {
            self.push(&format!("({})", params(&a.params)));
        }
        if let Some(s) = &a.senses {
            self.push(&format!(" senses {}{}", s.fluent.node, call_args(&s.args)));
        }
        if a.has_body || !a.items.is_empty() {
            self.braced(&a.items, close, Self::action_item);
        }
    }

    fn action_item(&mut self, item: &ActionItem) {
        self.begin(item.span);
        let close = self.trim_end(item.span).saturating_sub(1);
        match &item.node {
            ActionItemKind::Requires(e) => self.push(&format!("requires {};", expr(e))),
            ActionItemKind::Duration(e) => self.push(&format!("duration {};", expr(e))),
            ActionItemKind::Effect(effects) => {
                self.push("effect");
                self.effects(effects, close);
            }
            ActionItemKind::Outcome(o) => {
                self.push(&format!("outcome {} prob {}", o.name.node, expr(&o.prob)));
                if let Some(c) = &o.requires {
                    self.push(&format!(" requires {}", expr(c)));
                }
                if let Some(c) = &o.observe {
                    self.push(&format!(" observe {}", expr(c)));
                }
                self.effects(&o.effects, close);
            }
        }
        self.end(item.span);
    }

    fn effect(&mut self, e: &Effect) {
        self.begin(e.span);
        self.effect_kind(e);
        self.end(e.span);
    }

    fn effect_kind(&mut self, e: &Effect) {
        let close = self.trim_end(e.span).saturating_sub(1);
        match &e.node {
            EffectKind::Assign { .. } => self.push(&assignment(&e.node).unwrap_or_default()),
            EffectKind::For {
                var,
                domain,
                cond,
                body,
            } => {
                self.push(&format!("for {} in {}", var.node, expr(domain)));
                if let Some(c) = cond {
                    self.push(&format!(" where {}", expr(c)));
                }
                self.effects(body, close);
            }
            EffectKind::If {
                cond,
                then,
                otherwise,
                else_if,
            } => {
                self.push(&format!("if {}", expr(cond)));
                let then_close = self.then_close(cond, then);
                self.effects(then, then_close);
                match otherwise.as_slice() {
                    [] => {}
                    [inner] if *else_if && matches!(inner.node, EffectKind::If { .. }) => {
                        self.push(" else ");
                        self.effect_kind(inner);
                    }
                    _ => {
                        self.push(" else");
                        self.effects(otherwise, close);
                    }
                }
            }
        }
    }

    /// Prints a block of effects: on the current line when it holds only assignments, no
    /// comments and fits in [`MAX_WIDTH`] columns, otherwise one effect per line.
    fn effects(&mut self, effects: &[Effect], close: usize) {
        match self.one_line(effects, close) {
            Some(line) => self.push(&line),
            None => self.braced(effects, close, Self::effect),
        }
    }

    fn one_line(&self, effects: &[Effect], close: usize) -> Option<String> {
        if effects.is_empty() || self.has_comment_before(close) {
            return None;
        }
        let parts: Option<Vec<String>> = effects.iter().map(|e| assignment(&e.node)).collect();
        let line = format!(" {{ {} }}", parts?.join(" "));
        (self.column() + line.chars().count() <= MAX_WIDTH).then_some(line)
    }

    /// Where the `}` of an effect `if`'s first block is: the first token after its last
    /// effect, or after the `{` that follows the condition.
    fn then_close(&self, cond: &Expr, then: &[Effect]) -> usize {
        match then.last() {
            Some(last) => self.next_token(self.trim_end(last.span)),
            None => self.next_token(self.next_token(cond.span.end) + 1),
        }
    }
}

/// `f(args) := e;`, or `None` for an effect that is not an assignment.
fn assignment(e: &EffectKind) -> Option<String> {
    let EffectKind::Assign {
        target,
        args,
        value,
    } = e
    else {
        return None;
    };
    Some(format!(
        "{}{} := {};",
        target.node,
        call_args(args),
        expr(value)
    ))
}
