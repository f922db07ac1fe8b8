//! The options that raise the limits protecting the machine (`--max-depth`,
//! `--max-enumerate`, `--max-instant-steps`; docs/errors.md), shared by `run` and `solve`.

use clap::Args;
use readylog_runtime::ir::Program;

/// The limits of evaluating a program, each left at its default when not given.
#[derive(Args, Debug, Clone, Copy, Default)]
pub struct LimitArgs {
    /// How many procedure calls and nested `conc`, `pconc` and `with_ctrl` branches one
    /// step may be inside at once (default 2,000).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub max_depth: Option<u32>,
    /// How many values one `pick`, quantifier, aggregate or `for` effect may enumerate from a
    /// domain (default 1,000,000).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub max_enumerate: Option<u64>,
    /// How many transitions a run may take at one simulated instant while a `wait_for`
    /// waits (default 100,000).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub max_instant_steps: Option<u64>,
}

impl LimitArgs {
    /// Sets the limits given in `prog`.
    pub fn apply(&self, prog: &mut Program) {
        let l = &mut prog.limits;
        l.depth = self.max_depth.unwrap_or(l.depth);
        l.enumerate = self.max_enumerate.unwrap_or(l.enumerate);
        l.instant = self.max_instant_steps.unwrap_or(l.instant);
    }
}
