//! Placeholder: replaced by the planner work in progress.

use clap::Args;
use std::process::ExitCode;

/// Arguments of this benchmark.
#[derive(Args, Debug)]
pub struct BenchContinuousArgs {}

/// Runs this benchmark.
pub fn run(_args: &BenchContinuousArgs) -> ExitCode {
    super::bad_input("this benchmark is not available yet")
}
