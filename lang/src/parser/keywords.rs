//! Generated with the grammar: the keyword tokens, which builders skip.

use super::Rule;

/// True for a keyword token such as `K_test`.
pub fn is_keyword_token(r: Rule) -> bool {
    matches!(
        r,
        Rule::K_action
            | Rule::K_and
            | Rule::K_choose
            | Rule::K_conc
            | Rule::K_domain
            | Rule::K_duration
            | Rule::K_effect
            | Rule::K_else
            | Rule::K_fail
            | Rule::K_fluent
            | Rule::K_fn
            | Rule::K_for
            | Rule::K_if
            | Rule::K_import
            | Rule::K_in
            | Rule::K_init
            | Rule::K_let
            | Rule::K_loop
            | Rule::K_nil
            | Rule::K_observe
            | Rule::K_or
            | Rule::K_outcome
            | Rule::K_pconc
            | Rule::K_pick
            | Rule::K_prob
            | Rule::K_proc
            | Rule::K_report
            | Rule::K_requires
            | Rule::K_reward
            | Rule::K_search
            | Rule::K_senses
            | Rule::K_solve
            | Rule::K_star
            | Rule::K_test
            | Rule::K_then
            | Rule::K_wait_for
            | Rule::K_whenever
            | Rule::K_where
            | Rule::K_while
            | Rule::K_with_ctrl
    )
}

/// The reserved words, which cannot name anything.
pub const KEYWORDS: [&str; 56] = [
    "action",
    "and",
    "argmax",
    "argmin",
    "choose",
    "conc",
    "continuous",
    "div",
    "domain",
    "duration",
    "effect",
    "else",
    "exists",
    "exogenous",
    "extern",
    "fail",
    "false",
    "fluent",
    "fn",
    "for",
    "forall",
    "if",
    "import",
    "in",
    "init",
    "leaves",
    "let",
    "loop",
    "nil",
    "none",
    "not",
    "observe",
    "or",
    "outcome",
    "pconc",
    "pick",
    "prob",
    "proc",
    "report",
    "requires",
    "reward",
    "search",
    "self",
    "sensed",
    "senses",
    "shared",
    "solve",
    "star",
    "test",
    "then",
    "true",
    "wait_for",
    "whenever",
    "where",
    "while",
    "with_ctrl",
];
