//! Recursion without a step (E0124): a procedure that can reach a call of itself, directly
//! or through other procedures, before taking any step and under no condition that could
//! stop it. *Final* and *Trans* of such a call would expand it forever.
//!
//! A call is reached before any step at the head of a body, in each branch of `choose`,
//! `conc` and `pconc`, in the body of `with_ctrl`, `star`, `loop`, `search` and `solve`, and
//! after statements that may finish without a step ([`finish`](super::finish)). A call
//! under `if`, `while`, `pick` or `whenever` is guarded by a condition and left to the
//! run-time guard. The calls reached so form a graph whose cycles are found by Tarjan's
//! strongly connected components: each procedure calling itself is reported once, at its
//! first such call, and each group of procedures calling each other once, at the call that
//! closes a shortest cycle through the group's first-declared procedure.

use super::env::{Env, NameKind};
use super::finish;
use super::{Checker, scc};
use crate::ast::{Block, Decl, DeclKind, ProcDecl, Stmt, StmtKind};
use crate::code::Code;
use crate::source::FileId;
use std::collections::HashMap;

/// The procedures of a program, by declaration order, and which may finish without a step.
struct Procs<'a> {
    decls: Vec<(FileId, &'a ProcDecl)>,
    index: HashMap<&'a str, usize>,
    finishes: Vec<bool>,
}

/// A call reached before any step: the procedure it calls and the call statement.
struct HeadCall<'a> {
    callee: usize,
    stmt: &'a Stmt,
}

impl Checker {
    /// Reports every cycle of procedure calls that are reached before any step.
    pub(crate) fn step_free_recursion(&mut self, decls: &[(FileId, &Decl)]) {
        let procs = Procs::new(&self.env, decls);
        let heads: Vec<Vec<HeadCall<'_>>> = procs
            .decls
            .iter()
            .map(|(_, p)| procs.heads(&p.body))
            .collect();
        let succ: Vec<Vec<usize>> = heads
            .iter()
            .map(|h| h.iter().map(|c| c.callee).collect())
            .collect();
        let mut in_comp = vec![false; succ.len()];
        for comp in scc::components(&succ) {
            for &v in &comp {
                if let Some(call) = heads[v].iter().find(|c| c.callee == v) {
                    self.report_cycle(&procs, &heads, &[v], call.stmt);
                }
            }
            if comp.len() > 1 {
                comp.iter().for_each(|&v| in_comp[v] = true);
                self.report_group(&procs, &heads, &succ, &in_comp, &comp);
                comp.iter().for_each(|&v| in_comp[v] = false);
            }
        }
    }

    /// Reports one cycle through the first-declared procedure of the group `comp`.
    fn report_group(
        &mut self,
        procs: &Procs<'_>,
        heads: &[Vec<HeadCall<'_>>],
        succ: &[Vec<usize>],
        in_comp: &[bool],
        comp: &[usize],
    ) {
        let Some(&first) = comp.iter().min() else {
            return;
        };
        let Some(cycle) = scc::cycle_through(succ, in_comp, first, false) else {
            return;
        };
        let last = cycle[cycle.len() - 1];
        if let Some(call) = heads[last].iter().find(|c| c.callee == first) {
            self.report_cycle(procs, heads, &cycle, call.stmt);
        }
    }

    /// Reports the cycle `cycle` (procedures from the first, which the last calls back) at
    /// the call `closing`, with the other calls of the cycle as related places.
    fn report_cycle(
        &mut self,
        procs: &Procs<'_>,
        heads: &[Vec<HeadCall<'_>>],
        cycle: &[usize],
        closing: &Stmt,
    ) {
        let name = |v: usize| procs.decls[v].1.name.node.as_str();
        let chain: Vec<&str> = cycle.iter().chain(&cycle[..1]).map(|&v| name(v)).collect();
        let related: Vec<_> = cycle
            .windows(2)
            .filter_map(|w| {
                let call = heads[w[0]].iter().find(|c| c.callee == w[1])?;
                let note = format!(
                    "`{}` calls `{}` here, before any step",
                    name(w[0]),
                    name(w[1])
                );
                Some((procs.decls[w[0]].0, call.stmt.span, note))
            })
            .collect();
        self.file = procs.decls[cycle[cycle.len() - 1]].0;
        let message = format!(
            "procedure `{}` can call itself again before taking any step: {}",
            name(cycle[0]),
            chain.join(" -> ")
        );
        let d = self.error(Code::StepFreeRecursion, closing.span, message);
        d.label("reached before any step");
        for (file, span, note) in related {
            d.related(file, span, note);
        }
        d.hint(guarded_hint(closing));
    }
}

/// The hint: the guarded form of the call `s`.
fn guarded_hint(s: &Stmt) -> String {
    let call = match &s.node {
        StmtKind::Call { name, args, .. } if !args.is_empty() => {
            let args: Vec<String> = args.iter().map(crate::fmt::format_expr).collect();
            format!("{}({});", name.node, args.join(", "))
        }
        StmtKind::Call { name, .. } => format!("{};", name.node),
        _ => String::new(),
    };
    format!(
        "make sure every recursive call comes after an action or a `test` that can fail, as in \
         `test <condition>; {call}` (IndiGolog's elevator writes \
         `pi(m, [?(m is Max+1), minimize_motion(m)])`); a call under `if`, `while`, `pick` or \
         `whenever` is left to the run-time guard"
    )
}

impl<'a> Procs<'a> {
    /// The procedures declared in `decls` that the name table holds (a procedure declared
    /// twice counts once, as the table does).
    fn new(env: &Env, decls: &[(FileId, &'a Decl)]) -> Self {
        let declared = |file: FileId, p: &ProcDecl| {
            matches!(env.names.get(&p.name.node),
                Some((NameKind::Proc(_), f, s)) if *f == file && *s == p.name.span)
        };
        let decls: Vec<(FileId, &ProcDecl)> = decls
            .iter()
            .filter_map(|(file, d)| match &d.node {
                DeclKind::Proc(p) if declared(*file, p) => Some((*file, p)),
                _ => None,
            })
            .collect();
        let index: HashMap<&str, usize> = decls
            .iter()
            .enumerate()
            .map(|(i, (_, p))| (p.name.node.as_str(), i))
            .collect();
        let bodies: Vec<&Block> = decls.iter().map(|(_, p)| &p.body).collect();
        let finishes = finish::procs_finishing(&bodies, &|n| index.get(n).copied());
        Procs {
            decls,
            index,
            finishes,
        }
    }

    /// Whether the procedure named `n` may finish without a step (`None`: not a procedure).
    fn finished(&self, n: &str) -> Option<bool> {
        self.index.get(n).map(|&p| self.finishes[p])
    }

    /// The calls of procedures that `body` reaches before any step.
    fn heads<'b>(&self, body: &'b Block) -> Vec<HeadCall<'b>> {
        let mut out = Vec::new();
        self.block_heads(body, &mut out);
        out
    }

    /// Collects the calls `b` reaches before any step; gives whether `b` may finish without
    /// a step (so that what follows it is reached too).
    fn block_heads<'b>(&self, b: &'b Block, out: &mut Vec<HeadCall<'b>>) -> bool {
        b.node.iter().all(|s| self.stmt_heads(s, out))
    }

    fn stmt_heads<'b>(&self, s: &'b Stmt, out: &mut Vec<HeadCall<'b>>) -> bool {
        match &s.node {
            StmtKind::Call { name, .. } => match self.index.get(name.node.as_str()) {
                Some(&callee) => {
                    out.push(HeadCall { callee, stmt: s });
                    self.finishes[callee]
                }
                None => false,
            },
            StmtKind::Choose(bs) => bs
                .iter()
                .fold(false, |any, b| self.block_heads(b, out) | any),
            StmtKind::Conc(bs) => bs
                .iter()
                .fold(true, |all, b| self.block_heads(b, out) & all),
            StmtKind::PConc(bs) => bs
                .iter()
                .fold(true, |all, b| self.branch_heads(b, out) & all),
            StmtKind::Star(b) => {
                self.block_heads(b, out);
                true
            }
            StmtKind::Loop(b)
            | StmtKind::WithCtrl { body: b, .. }
            | StmtKind::Search { body: b, .. }
            | StmtKind::Solve { body: b, .. } => self.block_heads(b, out),
            // Guarded by a condition, or a step: nothing in it is reached first.
            _ => finish::stmt_finishes(s, &|n| self.finished(n)),
        }
    }

    /// A `pconc` branch: a `whenever` alone counts as finished (and is guarded).
    fn branch_heads<'b>(&self, b: &'b Block, out: &mut Vec<HeadCall<'b>>) -> bool {
        match finish::pconc_branch(b) {
            finish::Part::Finished => true,
            _ => self.block_heads(b, out),
        }
    }
}
