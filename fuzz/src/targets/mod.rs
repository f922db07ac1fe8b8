//! The entry points under test, each with its oracle: a case passes, or the oracle says
//! what it broke (a panic is caught by the [`watchdog`](crate::watchdog), not here).

pub mod lang;
pub mod protocol;
pub mod run;
pub mod scenario;
pub mod solve;

use crate::corpus::Corpus;
use crate::mutate::{self, Strength};
use rand_chacha::ChaCha8Rng;

/// An entry point and its oracle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// Parse, check and format a program in process.
    Lang,
    /// Run a clean mutant with tight limits on the symbolic environment.
    Run,
    /// `solve` a clean mutant's procedures with a small horizon and budget.
    Solve,
    /// Load and check a scenario, and build its world.
    Scenario,
    /// Run the protocol's conformance program against a mutated script of answers.
    Protocol,
}

/// What a case did, when it passed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Depth {
    /// Refused as bad input before the deep part (a program that does not check).
    Refused,
    /// Went all the way: formatted, ran, solved, built, exchanged.
    Deep,
}

impl Target {
    /// Every target, in campaign order.
    pub const ALL: [Target; 5] = [
        Target::Lang,
        Target::Run,
        Target::Solve,
        Target::Scenario,
        Target::Protocol,
    ];

    /// The target's name on the command line and in file names.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Target::Lang => "lang",
            Target::Run => "run",
            Target::Solve => "solve",
            Target::Scenario => "scenario",
            Target::Protocol => "protocol",
        }
    }

    /// The target named `name`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Target> {
        Target::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The extension of the target's saved inputs.
    #[must_use]
    pub fn extension(self) -> &'static str {
        match self {
            Target::Lang | Target::Run | Target::Solve => "rlg",
            Target::Scenario => "toml",
            Target::Protocol => "jsonl",
        }
    }

    /// A new input for this target.
    #[must_use]
    pub fn generate(self, corpus: &Corpus, rng: &mut ChaCha8Rng) -> Vec<u8> {
        match self {
            Target::Lang => mutate::mutant(&corpus.programs, rng, Strength::Wild),
            Target::Run | Target::Solve => mutate::mutant(&corpus.programs, rng, Strength::Mild),
            Target::Scenario => scenario::generate(corpus, rng),
            Target::Protocol => protocol::generate(rng),
        }
    }

    /// Runs the oracle on `input`.
    ///
    /// # Errors
    /// What the entry point did that the contract forbids.
    pub fn check(self, input: &[u8], root: &std::path::Path) -> Result<Depth, String> {
        match self {
            Target::Lang => lang::check(&String::from_utf8_lossy(input), root),
            Target::Run => run::check(&String::from_utf8_lossy(input), root),
            Target::Solve => solve::check(&String::from_utf8_lossy(input), root),
            Target::Scenario => scenario::check(&String::from_utf8_lossy(input), root),
            Target::Protocol => protocol::check(&String::from_utf8_lossy(input)),
        }
    }
}
