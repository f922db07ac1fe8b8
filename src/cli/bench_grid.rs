//! Placeholder: replaced by the planner work in progress.

use clap::Args;
use std::process::ExitCode;

/// Arguments of this benchmark.
#[derive(Args, Debug)]
pub struct BenchGridArgs {}

/// Runs this benchmark.
pub fn run(_args: &BenchGridArgs) -> ExitCode {
    super::bad_input("this benchmark is not available yet")
}
