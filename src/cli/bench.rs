//! `readylog bench`: benchmarks that check their answers while they time them.

use clap::{Args, Subcommand};
use std::process::ExitCode;

/// Arguments of `readylog bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    #[command(subcommand)]
    kind: BenchKind,
}

#[derive(Subcommand, Debug)]
enum BenchKind {
    /// Run a Moving AI scenario's queries with a grid planner; check and time every query.
    Grid(super::bench_grid::BenchGridArgs),
    /// Run a continuous planner many times on a world; time to first solution, lengths.
    Continuous(super::bench_continuous::BenchContinuousArgs),
    /// Plan Reiter's elevator (20 floors, IndiGolog's smart controller) with `search` for
    /// several numbers of lit floors; check every plan; nodes per second, bytes per node.
    Search(super::bench_search::BenchSearchArgs),
}

/// Runs `readylog bench`.
pub fn run(args: &BenchArgs) -> ExitCode {
    match &args.kind {
        BenchKind::Grid(a) => super::bench_grid::run(a),
        BenchKind::Continuous(a) => super::bench_continuous::run(a),
        BenchKind::Search(a) => super::bench_search::run(a),
    }
}
