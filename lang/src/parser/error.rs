//! Turns pest's errors into diagnostics in the user's words, placed where the fix goes.

use super::Rule;
use crate::code::Code;
use crate::diag::Diagnostic;
use crate::source::FileId;
use crate::span::{Span, Spanned};
use pest::error::{Error, ErrorVariant, InputLocation};

/// The diagnostic for a pest error.
pub(crate) fn syntax_error(
    file: FileId,
    text: &str,
    comments: &[Spanned<String>],
    e: &Error<Rule>,
) -> Diagnostic {
    let pos = match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    let found = found_token(text, pos);
    let (positives, negatives) = match &e.variant {
        ErrorVariant::ParsingError {
            positives,
            negatives,
        } => (positives.clone(), negatives.clone()),
        // pest's guard against exhausting the stack (its only custom error here).
        ErrorVariant::CustomError { message } if message.contains("limit reached") => {
            return super::nesting::parser_stack(file, pos);
        }
        ErrorVariant::CustomError { message } => {
            return Diagnostic::error(Code::Syntax, file, Span::new(pos, pos), message.clone());
        }
    };
    if positives.contains(&Rule::decl) || positives.contains(&Rule::EOI) {
        let end = (pos + found_len(text, pos)).min(text.len());
        return Diagnostic::error(
            Code::Syntax,
            file,
            Span::new(pos, end),
            format!("expected a declaration, found {found}"),
        )
        .with_hint(
            "a file holds declarations: `domain`, `fluent`, `fn`, `action`, `proc`, `reward`, \
                 `init` and `import`; statements go inside a `proc`",
        );
    }
    if positives.contains(&Rule::semi) {
        let at = previous_token_end(text, comments, pos);
        let after = last_token(text, at);
        let d = Diagnostic::error(
            Code::Syntax,
            file,
            Span::new(at, at),
            format!("expected `;` after `{after}`"),
        )
        .with_label("`;` expected here");
        return match assignment_hint(&text[pos..], after) {
            Some(h) => d.with_hint(h),
            None => d.with_hint(format!(
                "statements and items end with `;`; the next thing here is {found}"
            )),
        };
    }
    let mut wanted: Vec<&str> = Vec::new();
    for r in &positives {
        let w = label(*r);
        if !wanted.contains(&w) {
            wanted.push(w);
        }
    }
    if wanted.contains(&"an expression") {
        wanted.retain(|w| *w != "a name" && *w != "an operator");
    }
    let end = (pos + found_len(text, pos)).min(text.len());
    let message = if wanted.is_empty() {
        let bad: Vec<&str> = negatives.iter().map(|r| label(*r)).collect();
        format!("unexpected {}, found {found}", or_list(&bad))
    } else {
        format!("expected {}, found {found}", or_list(&wanted))
    };
    let d = Diagnostic::error(Code::Syntax, file, Span::new(pos, end), message);
    match hint(&positives, text, pos) {
        Some(h) => d.with_hint(h),
        None => d,
    }
}

/// For `name := e;` (or `name = e;`) where a statement goes: assignments are effects of
/// actions, with the action to declare.
fn assignment_hint(rest: &str, name: &str) -> Option<String> {
    let assigns = rest.starts_with(":=") || (rest.starts_with('=') && !rest.starts_with("=="));
    let ident = name.chars().all(|c| c.is_alphanumeric() || c == '_');
    (assigns && ident && !name.is_empty()).then(|| {
        format!(
            "a procedure cannot assign `{name}`: assignments happen in the effects of actions; \
             declare one, `action set_{name}(v: T) {{ effect {{ {name} := v; }} }}`, and call \
             `set_{name}(e);` here"
        )
    })
}

fn hint(positives: &[Rule], text: &str, pos: usize) -> Option<String> {
    let rest = &text[pos..];
    if rest.trim().is_empty() && positives.contains(&Rule::rbrace) {
        return Some("a `{` opened earlier is not closed".into());
    }
    if rest.starts_with('=') && !rest.starts_with("==") {
        return Some("`=` declares; compare with `==`, and assign in effects with `:=`".into());
    }
    if positives.contains(&Rule::stmt) && rest.starts_with(':') {
        return Some(
            "assignments are effects of actions: `action a { effect { f := e; } }`".into(),
        );
    }
    if positives.contains(&Rule::expr) && rest.starts_with(')') {
        return Some("an expression is missing before `)`".into());
    }
    None
}

/// What the user would call a grammar rule.
fn label(r: Rule) -> &'static str {
    match r {
        Rule::semi => "`;`",
        Rule::lbrace | Rule::block | Rule::effect_block | Rule::action_body => "`{`",
        Rule::rbrace => "`}`",
        Rule::expr
        | Rule::operand
        | Rule::name_or_call
        | Rule::neg
        | Rule::not_op
        | Rule::int_lit
        | Rule::real_lit
        | Rule::text_lit
        | Rule::true_lit
        | Rule::false_lit
        | Rule::none_lit
        | Rule::self_lit
        | Rule::list_expr
        | Rule::paren_expr
        | Rule::if_expr
        | Rule::quant_expr
        | Rule::agg_expr
        | Rule::quant_kw
        | Rule::agg_kw => "an expression",
        Rule::ident => "a name",
        Rule::colon => "`:`",
        Rule::assign_op => "`:=`",
        Rule::eq_sign => "`=`",
        Rule::rparen => "`)`",
        Rule::stmt => "a statement",
        Rule::decl => "a declaration",
        Rule::type_expr => "a type",
        Rule::EOI => "the end of the file",
        Rule::call_args | Rule::params | Rule::plan_opts => "`(`",
        Rule::signed_int => "a number",
        Rule::effect => "an effect (`f := e;`, `if` or `for`)",
        Rule::action_item => "an action item (`requires`, `effect`, `outcome` or `duration`)",
        Rule::domain_def | Rule::domain_syms | Rule::domain_range => {
            "a domain (`{ a, b }` or `1..10`)"
        }
        Rule::plan_opt | Rule::opt_key => "an option such as `horizon: 3`",
        Rule::keyword => "a keyword",
        Rule::field | Rule::index | Rule::unwrap => "an operator",
        _ => "an operator",
    }
}

fn or_list(items: &[&str]) -> String {
    match items {
        [] => "something else".into(),
        [one] => (*one).into(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// The token at `pos`, quoted, or "the end of the file".
fn found_token(text: &str, pos: usize) -> String {
    if pos >= text.len() {
        return "the end of the file".into();
    }
    format!("`{}`", &text[pos..pos + found_len(text, pos)])
}

fn found_len(text: &str, pos: usize) -> usize {
    let rest = &text[pos.min(text.len())..];
    let word = rest
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .map(char::len_utf8)
        .sum();
    if word > 0 {
        word
    } else {
        rest.chars().next().map_or(0, char::len_utf8)
    }
}

/// The end of the last token before `pos`, skipping whitespace and comments.
fn previous_token_end(text: &str, comments: &[Spanned<String>], pos: usize) -> usize {
    let mut at = pos.min(text.len());
    loop {
        at = text[..at].trim_end().len();
        match comments
            .iter()
            .find(|c| c.span.start < at && c.span.end >= at)
        {
            Some(c) => at = c.span.start,
            None => return at,
        }
    }
}

/// The token that ends at `end`.
fn last_token(text: &str, end: usize) -> &str {
    let before = &text[..end];
    let word_start = before
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_alphanumeric() || *c == '_')
        .last()
        .map_or(end, |(i, _)| i);
    if word_start < end {
        &before[word_start..]
    } else {
        let c = before.chars().last().map_or(0, char::len_utf8);
        &before[end - c..]
    }
}
