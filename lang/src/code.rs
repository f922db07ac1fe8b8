//! Stable diagnostic codes. Each is explained in `docs/errors.md`; never renumber one.

/// A stable diagnostic code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Code {
    /// E0001: the text does not follow the grammar.
    Syntax,
    /// E0002: a literal that cannot be represented (an integer or a real too large).
    BadLiteral,
    /// E0003: a file that cannot be read or is not UTF-8.
    Unreadable,
    /// E0100: a name that is not declared.
    UnknownName,
    /// E0101: a name declared twice.
    Duplicate,
    /// E0102: the wrong number of arguments.
    Arity,
    /// E0103: a value of the wrong type.
    TypeMismatch,
    /// E0104: a symbol that is not a member of the expected domain.
    NotInDomain,
    /// E0105: an integer constant outside an integer domain's range.
    OutOfRange,
    /// E0106: an assignment to something that is not a fluent.
    AssignNonFluent,
    /// E0107: a condition that is not `bool`.
    NonBoolCondition,
    /// E0108: an outcome probability outside [0, 1].
    ProbRange,
    /// E0109: constant outcome probabilities that do not sum to 1.
    ProbSum,
    /// E0110: a `solve` horizon that is not a positive integer.
    BadHorizon,
    /// E0111: one fluent instance assigned twice by one effect.
    DoubleAssign,
    /// E0112: an `import` whose file is missing or unreadable.
    ImportMissing,
    /// E0113: `import`s that form a cycle.
    ImportCycle,
    /// E0114: an optional used where a value is required.
    OptionalUse,
    /// E0115: an unknown, repeated or missing `solve`/`search` option.
    PlanOption,
    /// E0116: a name used as something it is not (a fluent called as a statement...).
    WrongKind,
    /// E0117: a definition that is required but missing.
    MissingDefinition,
    /// E0118: a construct in a place where it has no meaning.
    Misplaced,
    /// E0119: a field that the type does not have.
    UnknownField,
    /// E0120: a domain that is empty or repeats a member.
    BadDomain,
    /// E0121: an action body that mixes `effect` and `outcome`, or repeats an item.
    ActionShape,
    /// E0122: functions that call each other in a cycle.
    RecursiveFn,
    /// E0123: an `extern` declaration that the scenario's world does not offer, or offers differently.
    WorldMismatch,
    /// E0124: a procedure that can call itself again before taking any step.
    StepFreeRecursion,
    /// E0125: a program nested deeper than the limits (blocks, brackets, expressions).
    TooDeep,
}

impl Code {
    /// Every code, in numeric order.
    pub const ALL: [Code; 29] = [
        Code::Syntax,
        Code::BadLiteral,
        Code::Unreadable,
        Code::UnknownName,
        Code::Duplicate,
        Code::Arity,
        Code::TypeMismatch,
        Code::NotInDomain,
        Code::OutOfRange,
        Code::AssignNonFluent,
        Code::NonBoolCondition,
        Code::ProbRange,
        Code::ProbSum,
        Code::BadHorizon,
        Code::DoubleAssign,
        Code::ImportMissing,
        Code::ImportCycle,
        Code::OptionalUse,
        Code::PlanOption,
        Code::WrongKind,
        Code::MissingDefinition,
        Code::Misplaced,
        Code::UnknownField,
        Code::BadDomain,
        Code::ActionShape,
        Code::RecursiveFn,
        Code::WorldMismatch,
        Code::StepFreeRecursion,
        Code::TooDeep,
    ];

    /// The code as printed, such as `E0103`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Code::Syntax => "E0001",
            Code::BadLiteral => "E0002",
            Code::Unreadable => "E0003",
            Code::UnknownName => "E0100",
            Code::Duplicate => "E0101",
            Code::Arity => "E0102",
            Code::TypeMismatch => "E0103",
            Code::NotInDomain => "E0104",
            Code::OutOfRange => "E0105",
            Code::AssignNonFluent => "E0106",
            Code::NonBoolCondition => "E0107",
            Code::ProbRange => "E0108",
            Code::ProbSum => "E0109",
            Code::BadHorizon => "E0110",
            Code::DoubleAssign => "E0111",
            Code::ImportMissing => "E0112",
            Code::ImportCycle => "E0113",
            Code::OptionalUse => "E0114",
            Code::PlanOption => "E0115",
            Code::WrongKind => "E0116",
            Code::MissingDefinition => "E0117",
            Code::Misplaced => "E0118",
            Code::UnknownField => "E0119",
            Code::BadDomain => "E0120",
            Code::ActionShape => "E0121",
            Code::RecursiveFn => "E0122",
            Code::WorldMismatch => "E0123",
            Code::StepFreeRecursion => "E0124",
            Code::TooDeep => "E0125",
        }
    }
}

impl std::fmt::Display for Code {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}
