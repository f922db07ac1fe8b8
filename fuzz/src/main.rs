//! `readylog-fuzz`: a fuzzing campaign. The supervisor runs each target's cases in a child
//! process (`--worker`) and restarts it after the case it died on (an abort, a stack
//! overflow), which it saves; every failure's input is written to `--out`.
//!
//! ```text
//! cargo build --release && cargo run --release -p readylog-fuzz -- \
//!     --execs 250000 --seed 1 --out fuzz-out --bin target/release/readylog
//! ```

use clap::Parser;
use readylog_fuzz::campaign::{self, Failure, Stats};
use readylog_fuzz::watchdog::{Outcome, Watchdog};
use readylog_fuzz::{Corpus, Target, case, cli};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, ExitCode, Stdio};
use std::time::Duration;

/// A fuzzing campaign over readylog's entry points (docs/fuzzing.md).
#[derive(Parser, Debug, Clone)]
struct Args {
    /// The targets, comma-separated: lang, run, solve, scenario, protocol.
    #[arg(
        long,
        default_value = "lang,run,solve,scenario,protocol",
        value_delimiter = ','
    )]
    targets: Vec<String>,
    /// Cases per target.
    #[arg(long, default_value_t = 10_000)]
    execs: u64,
    /// The campaign's seed: case i of a target is the same input for the same seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The first case's index.
    #[arg(long, default_value_t = 0)]
    start: u64,
    /// The folder failing inputs are written to.
    #[arg(long, default_value = "fuzz-out")]
    out: PathBuf,
    /// How long one case may take, in milliseconds.
    #[arg(long, default_value_t = 10_000)]
    deadline_ms: u64,
    /// The `readylog` binary to run on a sample of cases (its exit code must be 0, 1 or 2).
    #[arg(long)]
    bin: Option<PathBuf>,
    /// Run the binary on one case in this many.
    #[arg(long, default_value_t = 500)]
    cli_every: u64,
    /// Run the cases of the one target in this process (the supervisor's child).
    #[arg(long, hide = true)]
    worker: bool,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let mut targets = Vec::new();
    for name in &args.targets {
        match Target::from_name(name) {
            Some(t) => targets.push(t),
            None => {
                eprintln!(
                    "readylog-fuzz: no target `{name}` (lang, run, solve, scenario, protocol)"
                );
                return ExitCode::from(2);
            }
        }
    }
    if args.worker {
        return worker(&args, targets[0]);
    }
    let mut failures = 0;
    for t in targets {
        let (stats, n) = supervise(&args, t);
        println!("{}", stats.line());
        failures += n;
    }
    println!("failures saved in {}: {failures}", args.out.display());
    ExitCode::from(u8::from(failures > 0))
}

/// Runs `target`'s cases in child processes, restarting after a case a child died on.
fn supervise(args: &Args, target: Target) -> (Stats, usize) {
    let corpus = Corpus::of_repository();
    let began = std::time::Instant::now();
    let mut total = Stats {
        target,
        execs: 0,
        deep: 0,
        elapsed: Duration::ZERO,
        failed: 0,
        failures: Vec::new(),
    };
    let (mut next, end) = (args.start, args.start + args.execs);
    let mut saved = 0;
    while next < end {
        let ended = child(args, target, next, end - next);
        if let Some((execs, deep, failed)) = ended.stats {
            total.execs += execs;
            total.deep += deep;
            saved += failed;
        }
        let Some(how) = ended.died else { break };
        let index = ended.last.unwrap_or(next);
        // The cases before the one it died on passed or were saved by the child's report.
        total.execs += index - next;
        let input = case::input(&corpus, args.seed, target, index);
        let f = Failure {
            target,
            index,
            outcome: Outcome::Panic(format!("the process died: {how}")),
            input,
        };
        report(args, &f);
        saved += 1;
        total.execs += 1;
        next = index + 1;
    }
    total.elapsed = began.elapsed();
    total.failed = saved as u64;
    (total, saved)
}

/// How a child ended.
struct Ended {
    /// The last case it started.
    last: Option<u64>,
    /// Its statistics: executions, deep ones, failures saved.
    stats: Option<(u64, u64, usize)>,
    /// How it died, if it did.
    died: Option<String>,
}

/// Runs cases `start..start + execs` in a child process.
fn child(args: &Args, target: Target, start: u64, execs: u64) -> Ended {
    let me = std::env::current_exe().expect("the fuzzer's own path");
    let mut cmd = Command::new(me);
    cmd.args(["--worker", "--targets", target.name()])
        .args([
            "--seed",
            &args.seed.to_string(),
            "--start",
            &start.to_string(),
        ])
        .args([
            "--execs",
            &execs.to_string(),
            "--deadline-ms",
            &args.deadline_ms.to_string(),
        ])
        .args(["--cli-every", &args.cli_every.to_string()])
        .arg("--out")
        .arg(&args.out)
        .stdout(Stdio::piped());
    if let Some(b) = &args.bin {
        cmd.arg("--bin").arg(b);
    }
    let mut c = cmd.spawn().expect("cannot start the fuzz worker");
    let (mut last, mut stats) = (None, None);
    for line in BufReader::new(c.stdout.take().expect("piped"))
        .lines()
        .map_while(Result::ok)
    {
        if let Some(i) = line.strip_prefix("case ") {
            last = i.parse().ok();
        } else if let Some(s) = line.strip_prefix("stats ") {
            let n: Vec<u64> = s.split(' ').filter_map(|x| x.parse().ok()).collect();
            stats = (n.len() == 4).then(|| (n[0], n[1], n[3] as usize));
        } else {
            println!("{line}");
        }
    }
    let status = c.wait().expect("the fuzz worker");
    let died = (!status.success() && stats.is_none()).then(|| format!("{status}"));
    Ended { last, stats, died }
}

/// The child: runs the cases, printing `case I` before each and `stats ...` at the end.
fn worker(args: &Args, target: Target) -> ExitCode {
    let corpus = Corpus::of_repository();
    let mut dog = Watchdog::new(Duration::from_millis(args.deadline_ms), corpus.root.clone());
    let out = std::io::stdout();
    let mut cli_failures = 0;
    let mut before = |i: u64| {
        let mut o = out.lock();
        let _ = writeln!(o, "case {i}");
        let _ = o.flush();
        if let Some(bin) = &args.bin {
            if i % args.cli_every == 0 {
                cli_failures += sample(args, bin, &corpus, target, i);
            }
        }
    };
    let stats = campaign::run_target(
        &corpus,
        &mut dog,
        (target, args.seed),
        (args.start, args.execs),
        campaign::Hooks {
            before: &mut before,
            failed: &mut |f| report(args, f),
        },
    );
    let ms = stats.elapsed.as_millis();
    println!(
        "stats {} {} {ms} {}",
        stats.execs,
        stats.deep,
        stats.failures.len() + cli_failures
    );
    ExitCode::SUCCESS
}

/// Case `i` given to the binary; 1 if it broke the contract (saved), else 0.
fn sample(args: &Args, bin: &std::path::Path, corpus: &Corpus, target: Target, i: u64) -> usize {
    let input = case::input(corpus, args.seed, target, i);
    let sandbox = args.out.join(format!("sandbox-{}", target.name()));
    if !sandbox.exists() {
        let _ = cli::sandbox(&corpus.root, &sandbox);
    }
    let file = cli::file_for(target, &input, &sandbox);
    match cli::check(bin, target, &input, &file) {
        Ok(()) => 0,
        Err(m) => {
            report(
                args,
                &Failure {
                    target,
                    index: i,
                    outcome: Outcome::Violation(format!("cli: {m}")),
                    input,
                },
            );
            1
        }
    }
}

/// Saves a failure and says where.
fn report(args: &Args, f: &Failure) {
    match campaign::save(&args.out, args.seed, f) {
        Ok(p) => println!(
            "FAIL {} case {}: {} -> {}",
            f.target.name(),
            f.index,
            f.outcome.kind(),
            p.display()
        ),
        Err(e) => println!(
            "FAIL {} case {}: {} (not saved: {e})",
            f.target.name(),
            f.index,
            f.outcome.kind()
        ),
    }
}
