//! Determinism: the same program and seed give identical event lists.

mod common;
use common::{compile_str, exog, run_with};
use proptest::prelude::*;

const HEAD: &str = "
domain K = 1..3
fluent n: int = 0
action inc { effect { n := n + 1; } }
action dec { requires n > 0; effect { n := n - 1; } }
action say(k: int) { }
action flip { outcome up prob 0.6 { n := n + 1; } outcome down prob 0.4 { } }
";

/// A statement over the counter; `mono` statements never decrease it (loop bodies).
fn stmt(depth: u32, mono: bool) -> BoxedStrategy<String> {
    let mut leaves = vec![
        Just("inc;".to_string()).boxed(),
        Just("flip;".to_string()).boxed(),
    ];
    leaves.push((1..4i32).prop_map(|k| format!("say({k});")).boxed());
    if !mono {
        leaves.push(Just("dec;".to_string()).boxed());
    }
    let leaf = proptest::strategy::Union::new(leaves).boxed();
    if depth == 0 {
        return leaf;
    }
    let sub = || stmt(depth - 1, mono);
    prop_oneof![
        2 => leaf,
        1 => (sub(), sub()).prop_map(|(a, b)| format!("choose {{ {a} }} or {{ {b} }}")),
        1 => sub().prop_map(|a| format!("pick k in K where k <= n + 1 {{ say(k); {a} }}")),
        1 => (1..4i32, stmt(depth - 1, true))
            .prop_map(|(c, a)| format!("while n < {c} {{ inc; {a} }}")),
        1 => (0.0..1.0f64, sub(), sub())
            .prop_map(|(p, a, b)| format!("prob {p:.3} {{ {a} }} else {{ {b} }}")),
        1 => (sub(), sub()).prop_map(|(a, b)| format!("conc {{ {a} }} and {{ {b} }}")),
    ]
    .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    #[test]
    fn same_program_and_seed_give_the_same_events(
        body in proptest::collection::vec(stmt(2, false), 1..4),
        searched in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let body = body.join(" ");
        let body = if searched { format!("search (budget: 2000) {{ {body} }}") } else { body };
        let text = format!("{HEAD}\nproc main() {{ {body} }}");
        let c = compile_str(&text);
        let (a, ra) = run_with(&c, "main", seed, vec![]);
        let (b, rb) = run_with(&c, "main", seed, vec![]);
        prop_assert_eq!(a, b, "{}", text);
        prop_assert_eq!(ra.map_err(|e| e.message), rb.map_err(|e| e.message));
    }
}

#[test]
fn same_seed_and_events_give_the_same_trace_with_interrupts() {
    let c = compile_str(
        "fluent alarm: bool = false
         fluent served: int = 0
         exogenous action smoke { effect { alarm := true; } }
         action ring { requires alarm; effect { alarm := false; } }
         action serve { duration 2;
           outcome ok prob 0.7 { served := served + 1; } outcome miss prob 0.3 { } }
         proc main() { pconc { whenever alarm { ring; } } then { while served < 5 { serve; } } }",
    );
    for seed in 0..20 {
        let sched = || {
            vec![
                exog(&c, 3.0, "smoke", vec![]),
                exog(&c, 9.5, "smoke", vec![]),
            ]
        };
        let (a, ra) = run_with(&c, "main", seed, sched());
        let (b, rb) = run_with(&c, "main", seed, sched());
        assert_eq!(a, b);
        assert_eq!(ra.map_err(|e| e.message), rb.map_err(|e| e.message));
    }
}
