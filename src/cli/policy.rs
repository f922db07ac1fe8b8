//! A `solve` policy written as a DAG, for `readylog solve` and the REPL's `:solve`: each
//! distinct sub-policy once, as indented text whose shared nodes are labelled `[k]` and
//! referred to by `-> [k]` after their first appearance, or as JSON nodes referenced by id.

use readylog_runtime::dt::{DagNode, PolicyDag};
use readylog_runtime::event::call_text;
use readylog_runtime::ir::Program;
use serde_json::{Value as Json, json};

/// The policy as indented lines (at most `max`, and one more saying the rest is cut),
/// starting at indentation `depth`.
pub(crate) fn lines(prog: &Program, dag: &PolicyDag, depth: usize, max: usize) -> Vec<String> {
    let refs = dag.references();
    let mut printed = vec![false; dag.len()];
    let mut out = Vec::new();
    // Each entry: a node to print at an indentation, or a line of text.
    let mut stack = vec![Item::Node(0, depth)];
    while let Some(item) = stack.pop() {
        if out.len() >= max {
            out.push(format!(
                "  ... (more of the policy; `readylog solve --json` prints all {} nodes)",
                dag.len()
            ));
            break;
        }
        match item {
            Item::Line(l) => out.push(l),
            Item::Node(n, d) if dag.is_empty() || n as usize >= dag.len() => {
                out.push(format!("{}?", pad(d)));
            }
            Item::Node(n, d) => {
                let shared = refs[n as usize] > 1;
                if shared && printed[n as usize] {
                    out.push(format!("{}-> [{n}]", pad(d)));
                    continue;
                }
                printed[n as usize] = true;
                let label = if shared {
                    format!("[{n}] ")
                } else {
                    String::new()
                };
                node_lines(prog, dag, n, d, &label, &mut out, &mut stack);
            }
        }
    }
    out
}

/// What is still to print: a node at an indentation, or a ready line.
enum Item {
    Node(u32, usize),
    Line(String),
}

fn pad(depth: usize) -> String {
    "  ".repeat(depth)
}

/// Prints node `n`'s own line and pushes what follows it (in reverse, as a stack).
fn node_lines(
    prog: &Program,
    dag: &PolicyDag,
    n: u32,
    d: usize,
    label: &str,
    out: &mut Vec<String>,
    stack: &mut Vec<Item>,
) {
    let p = pad(d);
    match &dag.nodes[n as usize] {
        DagNode::Stop => out.push(format!("{p}{label}stop")),
        DagNode::Fail => out.push(format!("{p}{label}fail")),
        DagNode::Horizon => out.push(format!("{p}{label}horizon")),
        DagNode::Test(c) => {
            out.push(format!("{p}{label}test"));
            stack.push(Item::Node(*c, d));
        }
        DagNode::Wait(c) => {
            out.push(format!("{p}{label}wait"));
            stack.push(Item::Node(*c, d));
        }
        DagNode::Chance {
            p: prob,
            heads,
            tails,
        } => {
            out.push(format!("{p}{label}prob {prob}:"));
            stack.push(Item::Node(*tails, d + 1));
            stack.push(Item::Line(format!("{p}else:")));
            stack.push(Item::Node(*heads, d + 1));
        }
        DagNode::Act {
            action,
            args,
            branches,
        } => {
            let a = &prog.actions[*action as usize];
            out.push(format!("{p}{label}{}", call_text(&a.name, args, prog)));
            if let [b] = &branches[..] {
                if b.outcome.is_none() {
                    stack.push(Item::Node(b.next, d));
                    return;
                }
            }
            for b in branches.iter().rev() {
                let name = b.outcome.map_or("done", |o| a.outcomes[o].name.as_str());
                stack.push(Item::Node(b.next, d + 2));
                stack.push(Item::Line(format!("{p}  {name} ({}):", b.prob)));
            }
        }
    }
}

/// The policy as JSON: `{"root": 0, "nodes": [...]}`, each node an object with a `kind`
/// (`action`, `test`, `wait`, `prob`, `stop`, `fail`, `horizon`) whose children are node
/// indices.
pub(crate) fn json(prog: &Program, dag: &PolicyDag) -> Json {
    let nodes: Vec<Json> = dag.nodes.iter().map(|n| node_json(prog, n)).collect();
    json!({"root": 0, "nodes": nodes})
}

fn node_json(prog: &Program, n: &DagNode) -> Json {
    match n {
        DagNode::Stop => json!({"kind": "stop"}),
        DagNode::Fail => json!({"kind": "fail"}),
        DagNode::Horizon => json!({"kind": "horizon"}),
        DagNode::Test(c) => json!({"kind": "test", "next": c}),
        DagNode::Wait(c) => json!({"kind": "wait", "next": c}),
        DagNode::Chance { p, heads, tails } => {
            json!({"kind": "prob", "p": p, "then": heads, "else": tails})
        }
        DagNode::Act {
            action,
            args,
            branches,
        } => {
            let a = &prog.actions[*action as usize];
            let bs: Vec<Json> = branches
                .iter()
                .map(|b| {
                    json!({
                        "outcome": b.outcome.map(|o| a.outcomes[o].name.clone()),
                        "prob": b.prob,
                        "next": b.next,
                    })
                })
                .collect();
            json!({"kind": "action", "action": call_text(&a.name, args, prog), "branches": bs})
        }
    }
}
