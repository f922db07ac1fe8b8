//! The compiled program: names resolved to indices, expressions and statements as IR.

use crate::value::Value;
use readylog_lang::ast::{BinOp, FluentKind, QuantKind};
use readylog_lang::{FileId, Span};
use std::collections::HashMap;

/// Index of a fluent.
pub type FluentId = u32;
/// Index of an action.
pub type ActionId = u32;
/// Index of a function.
pub type FnId = u32;
/// Index of a procedure.
pub type ProcId = u32;
/// Index of a domain.
pub type DomainId = u32;
/// Index of a statement in [`Program::stmts`].
pub type StmtId = u32;
/// Index of a statement list in [`Program::lists`].
pub type ListId = u32;

/// A place in the source, for run-time errors and traces.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Loc {
    /// The file.
    pub file: FileId,
    /// The span in it.
    pub span: Span,
}

/// A compiled expression.
#[derive(Clone, Debug)]
pub enum Ex {
    /// A constant.
    Const(Value),
    /// A local slot of the current frame.
    Local(u16),
    /// A fluent instance.
    Fluent(FluentId, Vec<Ex>),
    /// A defined (or extern) function call.
    Fn(FnId, Vec<Ex>),
    /// A built-in function.
    Builtin(Builtin, Vec<Ex>),
    /// `not e`
    Not(Box<Ex>),
    /// `-e`
    Neg(Box<Ex>),
    /// `a and b` (short-circuit)
    And(Box<Ex>, Box<Ex>),
    /// `a or b` (short-circuit)
    Or(Box<Ex>, Box<Ex>),
    /// Other binary operators.
    Bin(BinOp, Box<Ex>, Box<Ex>),
    /// `if c then a else b`
    If(Box<Ex>, Box<Ex>, Box<Ex>),
    /// Quantifiers and aggregates: kind, the bound slot, the range, the body.
    Quant(QuantKind, u16, Range, Box<Ex>),
    /// `[a, b]`
    List(Vec<Ex>),
    /// `e.x`, `e.pos`...
    Field(Box<Ex>, Field),
    /// `l[i]`
    Index(Box<Ex>, Box<Ex>),
    /// `e!`, with the place for the error when it is `none`.
    Unwrap(Box<Ex>, Loc),
    /// `a ?? b`
    Coalesce(Box<Ex>, Box<Ex>),
    /// `now`
    Now,
    /// `self`
    SelfRef,
    /// `linear(v0, rate)` or `toward(from, to, speed)` assigned to a continuous fluent.
    Traj(bool, Vec<Ex>),
}

/// What a `pick`, quantifier or `for` ranges over.
#[derive(Clone, Debug)]
pub enum Range {
    /// The members of a domain, in order.
    Domain(DomainId),
    /// The items of a list.
    List(Box<Ex>),
}

/// Fields of vectors and poses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// `.x`
    X,
    /// `.y`
    Y,
    /// `.z`
    Z,
    /// `.theta`
    Theta,
    /// `.pos`
    Pos,
}

/// The built-in functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Builtin {
    Abs,
    Sqrt,
    Min,
    Max,
    Floor,
    Ceil,
    Round,
    Clamp,
    Sin,
    Cos,
    Exp,
    Log,
    Atan2,
    Dist,
    Norm,
    Angle,
    Dot,
    Len,
    Vec2,
    Vec3,
    Pose,
}

/// An effect.
#[derive(Clone, Debug)]
pub enum Eff {
    /// `f(args) := value`
    Assign(FluentId, Vec<Ex>, Ex),
    /// `if c { } else { }`
    If(Ex, Vec<Eff>, Vec<Eff>),
    /// `for x in D where c { }`: slot, range, filter, body.
    For(u16, Range, Option<Ex>, Vec<Eff>),
}

pub use crate::bounds::RangedParam;
pub use crate::domain::Domain;

/// A fluent.
#[derive(Clone, Debug)]
pub struct Fluent {
    /// Its name.
    pub name: String,
    /// Plain, sensed, shared or continuous.
    pub kind: FluentKind,
    /// Parameter domains when every parameter is a finite domain (dense storage).
    pub dense: Option<Vec<DomainId>>,
    /// First dense slot.
    pub base: usize,
    /// Number of parameters.
    pub arity: usize,
    /// The default initial value, evaluated with the parameters in slots `0..arity`.
    pub init: Option<Ex>,
    /// Frame size for evaluating `init`.
    pub locals: u16,
    /// The integer-range domain its values must lie in (its type is such a domain, or an
    /// optional of one): assignments are checked.
    pub range: Option<DomainId>,
    /// Its type is an optional (`T?`): `none` is one of its values.
    pub optional: bool,
}

/// One outcome of a stochastic action.
#[derive(Clone, Debug)]
pub struct OutcomeIr {
    /// Its name.
    pub name: String,
    /// Its probability.
    pub prob: Ex,
    /// When it is possible.
    pub requires: Option<Ex>,
    /// How it is recognised online.
    pub observe: Option<Ex>,
    /// Its effects.
    pub effects: Vec<Eff>,
}

/// A primitive action.
#[derive(Clone, Debug)]
pub struct Action {
    /// Its name.
    pub name: String,
    /// Number of parameters.
    pub arity: usize,
    /// Frame size.
    pub locals: u16,
    /// Precondition.
    pub requires: Option<Ex>,
    /// Deterministic effects.
    pub effects: Vec<Eff>,
    /// Outcomes (empty for a deterministic action).
    pub outcomes: Vec<OutcomeIr>,
    /// Duration in simulated seconds.
    pub duration: Option<Ex>,
    /// The sensed fluent instance.
    pub senses: Option<(FluentId, Vec<Ex>)>,
    /// Executed by the environment.
    pub is_extern: bool,
    /// Caused by the environment.
    pub is_exogenous: bool,
    /// Parameters of integer-range domains, whose arguments are checked.
    pub ranged: Vec<RangedParam>,
}

/// A function.
#[derive(Clone, Debug)]
pub struct Func {
    /// Its name.
    pub name: String,
    /// Number of parameters.
    pub arity: usize,
    /// Frame size.
    pub locals: u16,
    /// Its definition (an extern function without one is provided by the environment).
    pub body: Option<Ex>,
    /// The environment's implementation of an `extern fn`, installed by a world binding;
    /// when present it is used instead of `body`.
    pub native: Option<Native>,
    /// Parameters of integer-range domains, whose arguments are checked.
    pub ranged: Vec<RangedParam>,
    /// The integer-range domain of its result, which is checked.
    pub ret_range: Option<DomainId>,
}

/// The signature of a world's `extern fn` implementation.
pub type NativeFn = dyn Fn(&[Value]) -> Result<Value, String> + Send + Sync;

/// A world's implementation of an `extern fn`: arguments in, value or message out.
#[derive(Clone)]
pub struct Native(pub std::sync::Arc<NativeFn>);

impl std::fmt::Debug for Native {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Native(..)")
    }
}

/// A procedure.
#[derive(Clone, Debug)]
pub struct Proc {
    /// Its name.
    pub name: String,
    /// Number of parameters.
    pub arity: usize,
    /// Frame size.
    pub locals: u16,
    /// Its body.
    pub body: ListId,
    /// Where it is declared.
    pub loc: Loc,
    /// Parameters of integer-range domains, whose arguments are checked.
    pub ranged: Vec<RangedParam>,
}

/// A compiled statement.
#[derive(Clone, Debug)]
pub enum Stmt {
    /// A primitive action.
    Action(ActionId, Vec<Ex>),
    /// A procedure call.
    Call(ProcId, Vec<Ex>),
    /// `test c`
    Test(Ex),
    /// `if c { } else { }`
    If(Ex, ListId, Option<ListId>),
    /// `while c { }`
    While(Ex, ListId),
    /// `loop { }`
    Loop(ListId),
    /// `choose { } or { }`
    Choose(Vec<ListId>),
    /// `pick x in D where c { }`
    Pick(u16, Range, Option<Ex>, ListId),
    /// `star { }`
    Star(ListId),
    /// `conc { } and { }`
    Conc(Vec<ListId>),
    /// `pconc { } then { }`
    PConc(Vec<ListId>),
    /// `whenever c { }`
    Whenever(Ex, ListId),
    /// `with_ctrl c { }`
    WithCtrl(Ex, ListId),
    /// `wait_for c`
    WaitFor(Ex),
    /// `prob p { } else { }`
    Prob(Ex, ListId, Option<ListId>),
    /// `search (budget: N, shortest: b) { }`: options and body.
    Search(SearchOpts, ListId),
    /// `solve (...) { }`: options and body.
    Solve(SolveOpts, ListId),
    /// `let x = e`
    Let(u16, Ex),
    /// `report e, ...`
    Report(Vec<Ex>),
    /// `fail`
    Fail,
    /// `nil`
    Nil,
}

/// The options of a `solve` statement.
#[derive(Clone, Debug, Default)]
pub struct SolveOpts {
    /// The horizon.
    pub horizon: Option<Ex>,
    /// A reward overriding the program's.
    pub reward: Option<Ex>,
    /// The discount factor.
    pub discount: Option<Ex>,
    /// The node budget.
    pub budget: Option<Ex>,
    /// How often a broken policy may be planned again.
    pub replans: Option<Ex>,
}

/// The options of a `search` statement.
#[derive(Clone, Debug, Default)]
pub struct SearchOpts {
    /// The node budget.
    pub budget: Option<Ex>,
    /// Whether to find a plan with the fewest actions.
    pub shortest: Option<Ex>,
}

/// What a name means, for tools that take names (`--proc`, `--exog`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Named {
    /// A fluent.
    Fluent(FluentId),
    /// An action.
    Action(ActionId),
    /// A procedure.
    Proc(ProcId),
    /// A function.
    Fn(FnId),
    /// A domain.
    Domain(DomainId),
    /// A domain symbol.
    Symbol(u32),
}

/// A compiled program.
#[derive(Clone, Debug, Default)]
pub struct Program {
    /// Symbol names by id.
    pub symbols: Vec<String>,
    /// Domains.
    pub domains: Vec<Domain>,
    /// Fluents.
    pub fluents: Vec<Fluent>,
    /// `init` overrides: fluent, arguments, value.
    pub inits: Vec<(FluentId, Vec<Ex>, Ex)>,
    /// Functions.
    pub fns: Vec<Func>,
    /// Actions.
    pub actions: Vec<Action>,
    /// Procedures.
    pub procs: Vec<Proc>,
    /// The reward, and whether it is collected at leaves only.
    pub reward: Option<(bool, Ex)>,
    /// Statements with their places.
    pub stmts: Vec<(Stmt, Loc)>,
    /// Statement lists.
    pub lists: Vec<Vec<StmtId>>,
    /// Every declared name.
    pub names: HashMap<String, Named>,
    /// Number of dense fluent slots.
    pub slots: usize,
    /// The value of `self`.
    pub self_value: Value,
    /// The procedure each statement list belongs to.
    pub list_owner: Vec<Option<ProcId>>,
    /// The limits of evaluating it (depth, enumeration); set them before running it.
    pub limits: crate::limits::Limits,
    /// The hot expressions compiled to closures, built on first use by [`Program::code`]
    /// (so after a world has bound the program; the IR is not changed after that).
    pub(crate) compiled: std::sync::OnceLock<std::sync::Arc<crate::code::ProgramCode>>,
}

impl Program {
    /// The index of a procedure by name.
    #[must_use]
    pub fn proc_named(&self, name: &str) -> Option<ProcId> {
        match self.names.get(name) {
            Some(Named::Proc(p)) => Some(*p),
            _ => None,
        }
    }

    /// The compiled form of the program's hot expressions (compiled on the first call).
    #[must_use]
    pub(crate) fn code(&self) -> &crate::code::ProgramCode {
        self.compiled
            .get_or_init(|| std::sync::Arc::new(crate::code::ProgramCode::of(self)))
    }

    /// The symbol names, for printing values.
    #[must_use]
    pub fn symbol_names(&self) -> &[String] {
        &self.symbols
    }
}

#[cfg(test)]
mod send_tests {
    /// A program is shared read-only by the threads of a multi-robot scenario.
    #[test]
    fn program_is_send_and_sync() {
        fn both<T: Send + Sync>() {}
        both::<super::Program>();
    }
}
