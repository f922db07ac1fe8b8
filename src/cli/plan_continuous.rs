//! Placeholder: replaced by the planner work in progress.

use std::process::ExitCode;

/// Runs this form of `readylog plan`.
pub fn run(_args: &super::plan::PlanArgs) -> ExitCode {
    super::bad_input("this kind of planning is not available yet")
}
