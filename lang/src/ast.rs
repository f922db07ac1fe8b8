//! The spanned, typed abstract syntax tree of a readylog file.
//!
//! Every node is a [`Spanned`] kind, so equality ignores where things were written.

pub use crate::span::{Ident, Span, Spanned};

/// One parsed source file: its declarations in order and its comments.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct File {
    /// The declarations, in source order.
    pub decls: Vec<Decl>,
    /// The comments, in source order, with their delimiters (`// ...` or `/* ... */`).
    pub comments: Vec<Spanned<String>>,
}

/// A declaration.
pub type Decl = Spanned<DeclKind>;

/// The kinds of declaration.
#[derive(Clone, Debug, PartialEq)]
pub enum DeclKind {
    /// `import "file.rlg";`
    Import(Spanned<String>),
    /// `domain D = ...` or `extern domain D [= ...]`.
    Domain(DomainDecl),
    /// `fluent f(...): T = e` in all its kinds.
    Fluent(FluentDecl),
    /// `init f(args) = e;`
    Init(InitDecl),
    /// `fn f(params): T = e` or `extern fn f(params): T [= e]`.
    Fn(FnDecl),
    /// `action a(params) { ... }` (also extern, exogenous and sensing actions).
    Action(ActionDecl),
    /// `reward [leaves] = e;`
    Reward(RewardDecl),
    /// `proc p(params) { ... }`
    Proc(ProcDecl),
}

/// `domain D = { a, b }`, `domain D = 1..10`, `extern domain D [= ...]`.
#[derive(Clone, Debug, PartialEq)]
pub struct DomainDecl {
    /// Declared with `extern`: the environment provides it.
    pub is_extern: bool,
    /// The domain's name.
    pub name: Ident,
    /// Its members; `None` only for an `extern` domain without a symbolic definition.
    pub def: Option<DomainDef>,
}

/// The members of a domain.
#[derive(Clone, Debug, PartialEq)]
pub enum DomainDef {
    /// `{ a, b, c }`
    Symbols(Vec<Ident>),
    /// `lo..hi`, both ends included.
    Range(Spanned<i64>, Spanned<i64>),
}

/// What kind of fluent a declaration makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FluentKind {
    /// `fluent`: changed only by action effects.
    Plain,
    /// `sensed fluent`: written by the environment each cycle.
    Sensed,
    /// `shared fluent`: one value for a whole team.
    Shared,
    /// `continuous fluent`: a function of time.
    Continuous,
}

/// `fluent f(params): T = e`.
#[derive(Clone, Debug, PartialEq)]
pub struct FluentDecl {
    /// Declared with `extern`.
    pub is_extern: bool,
    /// Plain, sensed, shared or continuous.
    pub kind: FluentKind,
    /// The fluent's name.
    pub name: Ident,
    /// Its parameters (empty for a fluent without arguments).
    pub params: Vec<Param>,
    /// Whether the parameter list was written with parentheses.
    pub has_parens: bool,
    /// The type of its value.
    pub ty: TypeExpr,
    /// The initial value (the default for every argument).
    pub init: Option<Expr>,
}

/// `init f(args) = e;`: the initial value of one instance of a parameterised fluent.
#[derive(Clone, Debug, PartialEq)]
pub struct InitDecl {
    /// The fluent.
    pub fluent: Ident,
    /// The instance's arguments.
    pub args: Vec<Expr>,
    /// Its initial value.
    pub value: Expr,
}

/// `fn f(params): T = e`.
#[derive(Clone, Debug, PartialEq)]
pub struct FnDecl {
    /// Declared with `extern`.
    pub is_extern: bool,
    /// The function's name.
    pub name: Ident,
    /// Its parameters.
    pub params: Vec<Param>,
    /// The result type.
    pub ret: TypeExpr,
    /// The definition (required unless `extern`).
    pub body: Option<Expr>,
}

/// A primitive action.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionDecl {
    /// Declared with `extern`: the environment executes it.
    pub is_extern: bool,
    /// Declared with `exogenous`: caused by the environment, never by the program.
    pub is_exogenous: bool,
    /// The action's name.
    pub name: Ident,
    /// Its parameters.
    pub params: Vec<Param>,
    /// Whether the parameter list was written with parentheses.
    pub has_parens: bool,
    /// `senses f(args)`: the fluent whose value the environment returns.
    pub senses: Option<Senses>,
    /// Whether a `{ ... }` body was written.
    pub has_body: bool,
    /// The body's items in order.
    pub items: Vec<ActionItem>,
}

/// `senses f(args)` on a sensing action.
#[derive(Clone, Debug, PartialEq)]
pub struct Senses {
    /// The sensed fluent.
    pub fluent: Ident,
    /// The instance's arguments.
    pub args: Vec<Expr>,
}

/// An item of an action body.
pub type ActionItem = Spanned<ActionItemKind>;

/// The kinds of action-body item.
#[derive(Clone, Debug, PartialEq)]
pub enum ActionItemKind {
    /// `requires c;`
    Requires(Expr),
    /// `effect { ... }`
    Effect(Vec<Effect>),
    /// `outcome o prob p [requires c] [observe c] { ... }`
    Outcome(Box<Outcome>),
    /// `duration e;`
    Duration(Expr),
}

/// One outcome of a stochastic action.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The outcome's name.
    pub name: Ident,
    /// Its probability (may depend on the state).
    pub prob: Expr,
    /// A condition under which this outcome is possible.
    pub requires: Option<Expr>,
    /// How the outcome is recognised online from the sensed state.
    pub observe: Option<Expr>,
    /// Its effects.
    pub effects: Vec<Effect>,
}

/// An effect.
pub type Effect = Spanned<EffectKind>;

/// The kinds of effect.
#[derive(Clone, Debug, PartialEq)]
pub enum EffectKind {
    /// `f(args) := e;`
    Assign {
        /// The assigned name.
        target: Ident,
        /// The instance's arguments.
        args: Vec<Expr>,
        /// The new value, evaluated in the state before the action.
        value: Expr,
    },
    /// `if c { ... } else { ... }`
    If {
        /// The condition.
        cond: Expr,
        /// Effects when it holds.
        then: Vec<Effect>,
        /// Effects when it does not (`else if` is an `If` alone in here).
        otherwise: Vec<Effect>,
        /// Whether `otherwise` was written as `else if`.
        else_if: bool,
    },
    /// `for x in D where c { ... }`
    For {
        /// The bound variable.
        var: Ident,
        /// The domain or list.
        domain: Expr,
        /// The filter.
        cond: Option<Expr>,
        /// The effects for each value.
        body: Vec<Effect>,
    },
}

/// `reward = e;` or `reward leaves = e;`
#[derive(Clone, Debug, PartialEq)]
pub struct RewardDecl {
    /// Collected only at the leaves of a plan.
    pub leaves: bool,
    /// The reward of a state.
    pub expr: Expr,
}

/// `proc p(params) { ... }`
#[derive(Clone, Debug, PartialEq)]
pub struct ProcDecl {
    /// The procedure's name.
    pub name: Ident,
    /// Its parameters.
    pub params: Vec<Param>,
    /// Its body.
    pub body: Block,
}

/// A parameter `x: T`.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// The parameter's name.
    pub name: Ident,
    /// Its type.
    pub ty: TypeExpr,
}

/// A type as written.
pub type TypeExpr = Spanned<TypeKind>;

/// The kinds of type expression.
#[derive(Clone, Debug, PartialEq)]
pub enum TypeKind {
    /// `bool`, `int`, `real`, `text`, `vec2`, `vec3`, `pose` or a domain's name.
    Named(String),
    /// `list<T>`
    List(Box<TypeExpr>),
    /// `T?`
    Optional(Box<TypeExpr>),
}

impl Default for TypeKind {
    fn default() -> Self {
        TypeKind::Named(String::new())
    }
}

/// A block of statements `{ ... }`.
pub type Block = Spanned<Vec<Stmt>>;

/// A statement.
pub type Stmt = Spanned<StmtKind>;

/// The kinds of statement.
#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    /// `a(args);` or `a;`: a primitive action or a procedure call.
    Call {
        /// The action or procedure.
        name: Ident,
        /// The arguments.
        args: Vec<Expr>,
        /// Whether parentheses were written.
        has_parens: bool,
    },
    /// `test c;`
    Test(Expr),
    /// `if c { } [else { }]`
    If {
        /// The condition.
        cond: Expr,
        /// The branch taken when it holds.
        then: Block,
        /// The `else` branch.
        otherwise: Option<Else>,
    },
    /// `while c { }`
    While {
        /// The condition.
        cond: Expr,
        /// The body.
        body: Block,
    },
    /// `loop { }`
    Loop(Block),
    /// `choose { } or { } ...`
    Choose(Vec<Block>),
    /// `pick x in D [where c] { }`
    Pick {
        /// The bound variable.
        var: Ident,
        /// The domain or list to pick from.
        domain: Expr,
        /// The filter.
        cond: Option<Expr>,
        /// The body.
        body: Block,
    },
    /// `star { }`
    Star(Block),
    /// `conc { } and { } ...`
    Conc(Vec<Block>),
    /// `pconc { } then { } ...`, highest priority first.
    PConc(Vec<Block>),
    /// `whenever c { }`
    Whenever {
        /// The interrupt's condition.
        cond: Expr,
        /// The body run each time it holds.
        body: Block,
    },
    /// `with_ctrl c { }`
    WithCtrl {
        /// The guard.
        cond: Expr,
        /// The guarded body.
        body: Block,
    },
    /// `wait_for c;`
    WaitFor(Expr),
    /// `prob p { } [else { }]`
    Prob {
        /// The probability of the first branch.
        p: Expr,
        /// The first branch.
        then: Block,
        /// The second branch.
        otherwise: Option<Block>,
    },
    /// `solve (horizon: H, ...) { }`
    Solve {
        /// The options.
        opts: Vec<PlanOpt>,
        /// The body to plan over.
        body: Block,
    },
    /// `search [(budget: N)] { }`
    Search {
        /// The options (empty when no parentheses were written).
        opts: Vec<PlanOpt>,
        /// Whether parentheses were written.
        has_parens: bool,
        /// The body to search.
        body: Block,
    },
    /// `let x = e;`
    Let {
        /// The bound name.
        name: Ident,
        /// Its value.
        value: Expr,
    },
    /// `report e, ...;`
    Report(Vec<Expr>),
    /// `fail;`
    Fail,
    /// `nil;`
    Nil,
}

/// The `else` part of an `if` statement.
#[derive(Clone, Debug, PartialEq)]
pub enum Else {
    /// `else { ... }`
    Block(Block),
    /// `else if ...`
    If(Box<Stmt>),
}

/// An option `key: value` of `solve` or `search`.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanOpt {
    /// The option's name as written.
    pub key: Ident,
    /// Its value.
    pub value: Expr,
}

/// An expression.
pub type Expr = Spanned<ExprKind>;

/// The kinds of expression.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum ExprKind {
    /// `true` or `false`
    Bool(bool),
    /// An integer literal.
    Int(i64),
    /// A real literal.
    Real(f64),
    /// A text literal (escapes resolved).
    Text(String),
    /// `none`
    #[default]
    None,
    /// `self`
    SelfRef,
    /// A bare name: a variable, fluent, domain symbol, domain, or zero-argument function.
    Name(String),
    /// `f(args)`
    Call {
        /// The function, fluent or built-in.
        name: Ident,
        /// The arguments.
        args: Vec<Expr>,
    },
    /// `e.field`
    Field {
        /// The value.
        base: Box<Expr>,
        /// The field's name.
        field: Ident,
    },
    /// `e[i]`
    Index {
        /// The list.
        base: Box<Expr>,
        /// The index.
        index: Box<Expr>,
    },
    /// `e!`
    Unwrap(Box<Expr>),
    /// `-e` or `not e`
    Unary {
        /// The operator.
        op: UnOp,
        /// The operand.
        expr: Box<Expr>,
    },
    /// `a op b`
    Binary {
        /// The operator.
        op: BinOp,
        /// The left operand.
        lhs: Box<Expr>,
        /// The right operand.
        rhs: Box<Expr>,
    },
    /// `if c then a else b`
    If {
        /// The condition.
        cond: Box<Expr>,
        /// The value when it holds.
        then: Box<Expr>,
        /// The value when it does not.
        otherwise: Box<Expr>,
    },
    /// `exists x in D: c` and the other quantifiers and aggregates.
    Quant {
        /// Which quantifier or aggregate.
        kind: QuantKind,
        /// The bound variable.
        var: Ident,
        /// The domain or list it ranges over.
        domain: Box<Expr>,
        /// The body.
        body: Box<Expr>,
    },
    /// `[a, b, ...]`
    List(Vec<Expr>),
    /// `( e )`, kept so the formatter can reproduce the user's grouping.
    Paren(Box<Expr>),
}

/// Unary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UnOp {
    /// `-`
    Neg,
    /// `not`
    Not,
}

/// Binary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinOp {
    /// `or`
    Or,
    /// `and`
    And,
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `in` (list membership)
    In,
    /// `??` (default for an optional)
    Coalesce,
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/` (real division)
    Div,
    /// `div` (integer division)
    IntDiv,
    /// `%`
    Rem,
}

impl BinOp {
    /// The operator as written in source.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Or => "or",
            BinOp::And => "and",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
            BinOp::In => "in",
            BinOp::Coalesce => "??",
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::IntDiv => "div",
            BinOp::Rem => "%",
        }
    }
}

/// Quantifiers and aggregates over a domain or list.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QuantKind {
    /// `exists`
    Exists,
    /// `forall`
    Forall,
    /// `count`
    Count,
    /// `sum`
    Sum,
    /// `min`
    Min,
    /// `max`
    Max,
    /// `argmin`
    Argmin,
    /// `argmax`
    Argmax,
}

impl QuantKind {
    /// The keyword as written in source.
    #[must_use]
    pub(crate) fn keyword(self) -> &'static str {
        match self {
            QuantKind::Exists => "exists",
            QuantKind::Forall => "forall",
            QuantKind::Count => "count",
            QuantKind::Sum => "sum",
            QuantKind::Min => "min",
            QuantKind::Max => "max",
            QuantKind::Argmin => "argmin",
            QuantKind::Argmax => "argmax",
        }
    }
}
