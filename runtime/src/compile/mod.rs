//! Compiling a checked program to the IR: every name becomes an index.

mod expr;
pub mod repl;
mod stmt;

use crate::ir::*;
use crate::value::Value;
use readylog_lang::ast::{self, ActionItemKind, DeclKind};
use readylog_lang::check::env::{Members, NameKind};
use readylog_lang::check::{Env, Program as Loaded, Ty};
use readylog_lang::{FileId, Span};
use std::collections::HashMap;

/// Compiles a program that checked clean. `env` is the checker's name table.
#[must_use]
pub fn compile(loaded: &Loaded, env: &Env) -> Program {
    compile_bound(loaded, env, &Binding::default())
}

/// What a world fixes in a program: the members of its `extern domain`s (and of `Robot`),
/// and the robot that runs it (`self`).
#[derive(Clone, Debug, Default)]
pub struct Binding {
    /// Members of extern domains by domain name; they replace the symbolic definitions.
    pub domains: HashMap<String, Vec<String>>,
    /// The value of `self` (a member of `Robot`); `agent` when `None`.
    pub self_name: Option<String>,
}

/// Compiles a program that checked clean, bound to a world: `binding`'s domains replace the
/// program's `extern domain` definitions, and `self` is the given robot.
#[must_use]
pub fn compile_bound(loaded: &Loaded, env: &Env, binding: &Binding) -> Program {
    let mut c = Compiler::new(env);
    c.binding = binding.clone();
    let decls: Vec<(FileId, &ast::Decl)> = loaded
        .files
        .iter()
        .flat_map(|(id, f)| f.decls.iter().map(move |d| (*id, d)))
        .collect();
    c.domains();
    c.declare(&decls);
    for (file, d) in &decls {
        c.file = *file;
        c.decl(d);
    }
    c.prog
}

pub(crate) struct Compiler<'a> {
    pub(crate) env: &'a Env,
    pub(crate) prog: Program,
    pub(crate) file: FileId,
    /// Local names in scope with their slots.
    pub(crate) scope: Vec<(String, u16)>,
    /// The largest frame used by the current body.
    pub(crate) max_slot: u16,
    symbol_ids: HashMap<String, u32>,
    /// The procedure being compiled.
    pub(crate) proc: Option<ProcId>,
    /// The world's fixed domains and `self`.
    binding: Binding,
}

impl<'a> Compiler<'a> {
    fn new(env: &'a Env) -> Self {
        Compiler {
            env,
            prog: Program::default(),
            file: 0,
            scope: Vec::new(),
            max_slot: 0,
            symbol_ids: HashMap::new(),
            proc: None,
            binding: Binding::default(),
        }
    }

    pub(crate) fn loc(&self, span: Span) -> Loc {
        Loc {
            file: self.file,
            span,
        }
    }

    pub(crate) fn symbol(&mut self, name: &str) -> u32 {
        if let Some(id) = self.symbol_ids.get(name) {
            return *id;
        }
        let id = self.prog.symbols.len() as u32;
        self.prog.symbols.push(name.to_string());
        self.symbol_ids.insert(name.to_string(), id);
        self.prog
            .names
            .entry(name.to_string())
            .or_insert(Named::Symbol(id));
        id
    }

    fn domains(&mut self) {
        for d in &self.env.domains {
            let bound = d
                .is_extern
                .then(|| self.binding.domains.get(&d.name))
                .flatten()
                .map(|m| Members::Symbols(m.clone()));
            let domain = match bound.as_ref().unwrap_or(&d.members) {
                Members::Symbols(syms) => {
                    let ids: Vec<u32> = syms.iter().map(|s| self.symbol(s)).collect();
                    Domain::symbols(&d.name, &ids)
                }
                Members::Range(lo, hi) => Domain::range(&d.name, *lo, *hi),
                Members::Unknown => Domain::symbols(&d.name, &[]),
            };
            let id = self.prog.domains.len() as DomainId;
            self.prog.names.insert(d.name.clone(), Named::Domain(id));
            self.prog.domains.push(domain);
        }
        let me = self.binding.self_name.clone();
        let agent = self.symbol(me.as_deref().unwrap_or("agent"));
        self.prog.self_value = Value::Sym(agent);
    }

    /// Registers every fluent, function, action and procedure in the checker's order.
    fn declare(&mut self, decls: &[(FileId, &ast::Decl)]) {
        for (_, d) in decls {
            match &d.node {
                DeclKind::Fluent(f) => self.declare_fluent(f),
                DeclKind::Fn(f) => {
                    let id = self.prog.fns.len() as FnId;
                    self.prog.names.insert(f.name.node.clone(), Named::Fn(id));
                    let arity = f.params.len();
                    self.prog.fns.push(Func {
                        name: f.name.node.clone(),
                        arity,
                        locals: arity as u16,
                        body: None,
                        native: None,
                        ranged: self.ranged(&f.params),
                        ret_range: self.range_of(&f.ret),
                    });
                }
                DeclKind::Action(a) => {
                    let id = self.prog.actions.len() as ActionId;
                    self.prog
                        .names
                        .insert(a.name.node.clone(), Named::Action(id));
                    self.prog.actions.push(Action {
                        name: a.name.node.clone(),
                        arity: a.params.len(),
                        locals: a.params.len() as u16,
                        requires: None,
                        effects: Vec::new(),
                        outcomes: Vec::new(),
                        duration: None,
                        senses: None,
                        is_extern: a.is_extern,
                        is_exogenous: a.is_exogenous,
                        ranged: self.ranged(&a.params),
                    });
                }
                DeclKind::Proc(p) => {
                    let id = self.prog.procs.len() as ProcId;
                    self.prog.names.insert(p.name.node.clone(), Named::Proc(id));
                    let arity = p.params.len();
                    self.prog.procs.push(Proc {
                        name: p.name.node.clone(),
                        arity,
                        locals: arity as u16,
                        body: 0,
                        loc: Loc::default(),
                        ranged: self.ranged(&p.params),
                    });
                }
                _ => {}
            }
        }
    }

    fn declare_fluent(&mut self, f: &ast::FluentDecl) {
        let id = self.prog.fluents.len() as FluentId;
        self.prog
            .names
            .insert(f.name.node.clone(), Named::Fluent(id));
        let doms: Option<Vec<DomainId>> = f
            .params
            .iter()
            .map(|p| match self.env.resolve_type(&p.ty) {
                Some(Ty::Domain(d, _)) => Some(d as DomainId),
                _ => None,
            })
            .collect();
        let size = doms.as_ref().map(|ds| {
            ds.iter()
                .map(|d| self.prog.domains[*d as usize].len())
                .fold(1u64, u64::saturating_mul)
        });
        let (dense, base) = match (doms, size) {
            (Some(ds), Some(n)) if n <= 1 << 20 => {
                let base = self.prog.slots;
                self.prog.slots += n as usize;
                (Some(ds), base)
            }
            _ => (None, 0),
        };
        self.prog.fluents.push(Fluent {
            name: f.name.node.clone(),
            kind: f.kind,
            dense,
            base,
            arity: f.params.len(),
            init: None,
            locals: f.params.len() as u16,
            range: self.range_of(&f.ty),
            optional: matches!(self.env.resolve_type(&f.ty), Some(Ty::Opt(_))),
        });
    }

    /// The integer-range domain a type names, or names the optional of.
    fn range_of(&self, t: &ast::TypeExpr) -> Option<DomainId> {
        let d = match self.env.resolve_type(t)? {
            Ty::Domain(d, _) => d,
            Ty::Opt(inner) => match *inner {
                Ty::Domain(d, _) => d,
                _ => return None,
            },
            _ => return None,
        };
        self.env.is_range(d).then_some(d as DomainId)
    }

    /// The parameters of integer-range domains.
    fn ranged(&self, params: &[ast::Param]) -> Vec<RangedParam> {
        params
            .iter()
            .enumerate()
            .filter_map(|(index, p)| {
                let domain = self.range_of(&p.ty)?;
                let name = p.name.node.clone();
                Some(RangedParam {
                    index,
                    name,
                    domain,
                })
            })
            .collect()
    }

    /// Starts a body: parameters take slots `0..n`.
    pub(crate) fn begin(&mut self, params: &[ast::Param]) {
        self.scope = params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.node.clone(), i as u16))
            .collect();
        self.max_slot = params.len() as u16;
    }

    /// Binds a new local; returns its slot.
    pub(crate) fn bind(&mut self, name: &str) -> u16 {
        let slot = self.scope.len() as u16;
        self.scope.push((name.to_string(), slot));
        self.max_slot = self.max_slot.max(slot + 1);
        slot
    }

    fn decl(&mut self, d: &ast::Decl) {
        match &d.node {
            DeclKind::Fluent(f) => {
                let Some(Named::Fluent(id)) = self.prog.names.get(&f.name.node).copied() else {
                    return;
                };
                self.begin(&f.params);
                let init = f.init.as_ref().map(|e| self.expr(e));
                let fl = &mut self.prog.fluents[id as usize];
                fl.init = init;
                fl.locals = self.max_slot;
            }
            DeclKind::Init(i) => {
                let Some(Named::Fluent(id)) = self.prog.names.get(&i.fluent.node).copied() else {
                    return;
                };
                self.begin(&[]);
                let args = i.args.iter().map(|a| self.expr(a)).collect();
                let value = self.expr(&i.value);
                self.prog.inits.push((id, args, value));
            }
            DeclKind::Fn(f) => {
                let Some(Named::Fn(id)) = self.prog.names.get(&f.name.node).copied() else {
                    return;
                };
                self.begin(&f.params);
                let body = f.body.as_ref().map(|e| self.expr(e));
                let func = &mut self.prog.fns[id as usize];
                func.body = body;
                func.locals = self.max_slot;
            }
            DeclKind::Action(a) => self.action(a),
            DeclKind::Reward(r) => {
                self.begin(&[]);
                let e = self.expr(&r.expr);
                self.prog.reward = Some((r.leaves, e));
            }
            DeclKind::Proc(p) => {
                let Some(Named::Proc(id)) = self.prog.names.get(&p.name.node).copied() else {
                    return;
                };
                self.begin(&p.params);
                self.proc = Some(id);
                let body = self.block(&p.body);
                self.proc = None;
                let loc = self.loc(p.name.span);
                let pr = &mut self.prog.procs[id as usize];
                pr.body = body;
                pr.locals = self.max_slot;
                pr.loc = loc;
            }
            DeclKind::Import(_) | DeclKind::Domain(_) => {}
        }
    }

    fn action(&mut self, a: &ast::ActionDecl) {
        let Some(Named::Action(id)) = self.prog.names.get(&a.name.node).copied() else {
            return;
        };
        self.begin(&a.params);
        let mut act = self.prog.actions[id as usize].clone();
        if let Some(s) = &a.senses {
            if let Some(Named::Fluent(f)) = self.prog.names.get(&s.fluent.node).copied() {
                act.senses = Some((f, s.args.iter().map(|e| self.expr(e)).collect()));
            }
        }
        for item in &a.items {
            match &item.node {
                ActionItemKind::Requires(c) => act.requires = Some(self.expr(c)),
                ActionItemKind::Duration(d) => act.duration = Some(self.expr(d)),
                ActionItemKind::Effect(effs) => act.effects = self.effects(effs),
                ActionItemKind::Outcome(o) => {
                    let out = OutcomeIr {
                        name: o.name.node.clone(),
                        prob: self.expr(&o.prob),
                        requires: o.requires.as_ref().map(|e| self.expr(e)),
                        observe: o.observe.as_ref().map(|e| self.expr(e)),
                        effects: self.effects(&o.effects),
                    };
                    act.outcomes.push(out);
                }
            }
        }
        act.locals = self.max_slot;
        self.prog.actions[id as usize] = act;
    }

    fn effects(&mut self, effs: &[ast::Effect]) -> Vec<Eff> {
        effs.iter().filter_map(|e| self.effect(e)).collect()
    }

    fn effect(&mut self, e: &ast::Effect) -> Option<Eff> {
        Some(match &e.node {
            ast::EffectKind::Assign {
                target,
                args,
                value,
            } => {
                let Some(Named::Fluent(f)) = self.prog.names.get(&target.node).copied() else {
                    return None;
                };
                let args = args.iter().map(|a| self.expr(a)).collect();
                Eff::Assign(f, args, self.expr(value))
            }
            ast::EffectKind::If {
                cond,
                then,
                otherwise,
                ..
            } => Eff::If(self.expr(cond), self.effects(then), self.effects(otherwise)),
            ast::EffectKind::For {
                var,
                domain,
                cond,
                body,
            } => {
                let range = self.range(domain);
                let depth = self.scope.len();
                let slot = self.bind(&var.node);
                let cond = cond.as_ref().map(|c| self.expr(c));
                let body = self.effects(body);
                self.scope.truncate(depth);
                Eff::For(slot, range, cond, body)
            }
        })
    }

    /// Whether a name is a domain (for `pick`/quantifier ranges).
    pub(crate) fn domain_of(&self, name: &str) -> Option<DomainId> {
        if self.scope.iter().any(|(n, _)| n == name) {
            return None;
        }
        match self.env.lookup(name) {
            Some(NameKind::Domain(d)) => Some(d as DomainId),
            _ => None,
        }
    }
}
