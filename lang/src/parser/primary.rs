//! The operands of expressions: literals, names and calls, and the forms that hold
//! expressions of their own (parentheses, lists, `if`, quantifiers), each one nesting level.

use super::expr::Built;
use super::{Builder, Rule, children, span};
use crate::ast::{ExprKind, QuantKind};
use crate::code::Code;
use crate::diag::Diagnostic;
use crate::span::{Span, Spanned};
use pest::iterators::Pair;

/// `2^63`: too large for an `int`, except right after `-` (`-9223372036854775808`).
const MIN_MAGNITUDE: &str = "9223372036854775808";

impl Builder {
    /// Builds a primary pair; gives its depth too (0 for a leaf, see [`Built`]).
    pub(super) fn primary(&mut self, p: Pair<'_, Rule>) -> Built {
        let mut s = span(&p);
        if p.as_rule() == Rule::name_or_call {
            // The whitespace (or comment) pest skipped before a missing `( ... )` is not
            // part of a bare name.
            let mut inner = p.clone().into_inner();
            if let (Some(id), None) = (inner.next(), inner.next()) {
                s.end = id.as_span().end();
            }
        }
        let (kind, depth) = match p.as_rule() {
            Rule::int_lit => (self.int_lit(&p), 0),
            Rule::real_lit => (ExprKind::Real(p.as_str().parse().unwrap_or(0.0)), 0),
            Rule::text_lit => (self.text_lit(p), 0),
            Rule::true_lit => (ExprKind::Bool(true), 0),
            Rule::false_lit => (ExprKind::Bool(false), 0),
            Rule::none_lit => (ExprKind::None, 0),
            Rule::self_lit => (ExprKind::SelfRef, 0),
            Rule::name_or_call if p.clone().into_inner().nth(1).is_none() => {
                let name = children(p)
                    .next()
                    .map(|n| self.ident(n))
                    .unwrap_or_default();
                (ExprKind::Name(name.node), 0)
            }
            _ => self.compound(p, s),
        };
        (Spanned::new(kind, s), depth)
    }

    /// Whether `p` is the literal `9223372036854775808`, which only `-` makes an `int`.
    pub(super) fn is_min_magnitude(&self, p: &Pair<'_, Rule>) -> bool {
        p.as_rule() == Rule::int_lit && p.as_str() == MIN_MAGNITUDE
    }

    /// A primary that holds expressions (a call, parentheses, a list, `if`, a quantifier or
    /// an aggregate), built one nesting level deeper.
    fn compound(&mut self, p: Pair<'_, Rule>, s: Span) -> (ExprKind, usize) {
        let at = Span::new(s.start, s.start + 1);
        let built = self.nested(at, "expression", |b| {
            let (kind, inner) = match p.as_rule() {
                Rule::name_or_call => b.name_or_call(p),
                Rule::paren_expr => {
                    let (e, d) = b.first_expr(p);
                    (ExprKind::Paren(Box::new(e)), d)
                }
                Rule::list_expr => {
                    let (items, d) = b.exprs_d(p);
                    (ExprKind::List(items), d)
                }
                Rule::if_expr => b.if_expr(p),
                _ => b.quant_expr(p),
            };
            (kind, inner + 1)
        });
        built.unwrap_or((ExprKind::None, 0))
    }

    fn int_lit(&mut self, p: &Pair<'_, Rule>) -> ExprKind {
        match p.as_str().parse::<i64>() {
            Ok(v) => ExprKind::Int(v),
            // Kept for a `-` before it; the expression parser reports it otherwise.
            Err(_) if self.is_min_magnitude(p) => ExprKind::Int(i64::MIN),
            Err(_) => {
                self.literal_too_large(span(p));
                ExprKind::Int(0)
            }
        }
    }

    /// Reports an integer literal beyond the 64-bit range.
    pub(super) fn literal_too_large(&mut self, s: Span) {
        self.errors.push(
            Diagnostic::error(
                Code::BadLiteral,
                self.file,
                s,
                "integer literal is too large",
            )
            .with_hint(format!("integers range from {} to {}", i64::MIN, i64::MAX)),
        );
    }

    fn text_lit(&mut self, p: Pair<'_, Rule>) -> ExprKind {
        let s = span(&p);
        let raw = children(p).next().map_or("", |i| i.as_str());
        let mut out = String::new();
        let mut chars = raw.chars();
        while let Some(c) = chars.next() {
            if c != '\\' {
                out.push(c);
                continue;
            }
            match chars.next() {
                Some('n') => out.push('\n'),
                Some('t') => out.push('\t'),
                Some('"') => out.push('"'),
                Some('\\') => out.push('\\'),
                other => {
                    let shown = other.map_or(String::new(), String::from);
                    self.errors.push(
                        Diagnostic::error(
                            Code::BadLiteral,
                            self.file,
                            s,
                            format!("unknown escape `\\{shown}` in text"),
                        )
                        .with_hint("the escapes are \\n, \\t, \\\" and \\\\"),
                    );
                }
            }
        }
        ExprKind::Text(out)
    }

    fn first_expr(&mut self, p: Pair<'_, Rule>) -> Built {
        children(p)
            .next()
            .map(|e| self.expr_d(e))
            .unwrap_or_default()
    }

    fn name_or_call(&mut self, p: Pair<'_, Rule>) -> (ExprKind, usize) {
        let mut it = children(p);
        let name = it.next().map(|n| self.ident(n)).unwrap_or_default();
        match it.next() {
            Some(a) => {
                let (args, d) = self.exprs_d(a);
                (ExprKind::Call { name, args }, d)
            }
            None => (ExprKind::Name(name.node), 0),
        }
    }

    fn if_expr(&mut self, p: Pair<'_, Rule>) -> (ExprKind, usize) {
        let (es, d) = self.exprs_d(p);
        let mut es = es.into_iter();
        let mut next = || Box::new(es.next().unwrap_or_default());
        let (cond, then, otherwise) = (next(), next(), next());
        let kind = ExprKind::If {
            cond,
            then,
            otherwise,
        };
        (kind, d)
    }

    fn quant_expr(&mut self, p: Pair<'_, Rule>) -> (ExprKind, usize) {
        let mut it = children(p);
        let kind = match it.next().map(|k| k.as_str().trim().to_string()).as_deref() {
            Some("exists") => QuantKind::Exists,
            Some("forall") => QuantKind::Forall,
            Some("argmin") => QuantKind::Argmin,
            Some("argmax") => QuantKind::Argmax,
            Some("count") => QuantKind::Count,
            Some("sum") => QuantKind::Sum,
            Some("min") => QuantKind::Min,
            _ => QuantKind::Max,
        };
        let var = it.next().map(|v| self.ident(v)).unwrap_or_default();
        let (domain, d1) = it.next().map(|e| self.expr_d(e)).unwrap_or_default();
        let (body, d2) = it.next().map(|e| self.expr_d(e)).unwrap_or_default();
        let kind = ExprKind::Quant {
            kind,
            var,
            domain: Box::new(domain),
            body: Box::new(body),
        };
        (kind, d1.max(d2))
    }
}

#[cfg(test)]
mod tests {
    use crate::ast::ExprKind;
    use crate::parser::parse_expr;

    fn node(src: &str) -> Result<ExprKind, Vec<String>> {
        parse_expr(0, src)
            .map(|e| e.node)
            .map_err(|ds| ds.into_iter().map(|d| d.message).collect())
    }

    #[test]
    fn the_smallest_int_is_written_with_a_minus() {
        assert_eq!(node("-9223372036854775808"), Ok(ExprKind::Int(i64::MIN)));
        assert!(matches!(
            node("1 - -9223372036854775808"),
            Ok(ExprKind::Binary { .. })
        ));
        for bad in [
            "9223372036854775808",
            "9223372036854775808 + 1",
            "-9223372036854775808.x",
            "not 9223372036854775808",
            "[9223372036854775808]",
            "-9223372036854775809",
        ] {
            let errs = node(bad).expect_err(bad);
            assert_eq!(
                errs,
                vec!["integer literal is too large".to_string()],
                "{bad}"
            );
        }
    }
}
