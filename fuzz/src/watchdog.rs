//! Each case on a worker thread with a deadline: its panic is caught and its hang reported,
//! so that a campaign goes on after either.

use crate::targets::{Depth, Target};
use std::cell::RefCell;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::sync::Once;
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, channel};
use std::time::Duration;

/// The stack of a worker: that of the thread `readylog` runs its commands on (256 MiB,
/// reserved, not committed: `src/main.rs`).
pub const STACK: usize = 256 << 20;

/// The name of worker threads, whose panics the hook records instead of printing.
const WORKER: &str = "fuzz-worker";

/// What one case did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The oracle held.
    Pass(Depth),
    /// The oracle failed: what it says.
    Violation(String),
    /// The entry point panicked: the message and place.
    Panic(String),
    /// No answer within the deadline.
    Hang,
}

impl Outcome {
    /// Whether the case broke the contract.
    #[must_use]
    pub fn is_failure(&self) -> bool {
        !matches!(self, Outcome::Pass(_))
    }

    /// The kind of failure, for file names and reports.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Outcome::Pass(_) => "pass",
            Outcome::Violation(_) => "violation",
            Outcome::Panic(_) => "panic",
            Outcome::Hang => "hang",
        }
    }
}

/// One case's oracle, to run on the worker.
pub type Job = Box<dyn FnOnce() -> Result<Depth, String> + Send>;

/// A worker thread and the deadline of each of its cases.
pub struct Watchdog {
    jobs: Sender<Job>,
    outcomes: Receiver<Outcome>,
    deadline: Duration,
    root: PathBuf,
}

thread_local! {
    static LAST_PANIC: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Installs, once, a panic hook that records a worker's panic (message and place) instead
/// of printing it, and leaves other threads' panics to the default hook.
pub fn install_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if std::thread::current().name() == Some(WORKER) {
                LAST_PANIC.with(|l| *l.borrow_mut() = info.to_string());
            } else {
                default(info);
            }
        }));
    });
}

impl Watchdog {
    /// A watchdog giving each case `deadline`, reading the corpus' files under `root`.
    #[must_use]
    pub fn new(deadline: Duration, root: PathBuf) -> Watchdog {
        install_hook();
        let (jobs, outcomes) = spawn();
        Watchdog {
            jobs,
            outcomes,
            deadline,
            root,
        }
    }

    /// Runs `input` through `target`'s oracle. After a hang the stuck worker is abandoned
    /// and a new one started.
    pub fn run(&mut self, target: Target, input: Vec<u8>) -> Outcome {
        let root = self.root.clone();
        self.run_job(Box::new(move || target.check(&input, &root)))
    }

    /// Runs one job under the deadline.
    pub fn run_job(&mut self, job: Job) -> Outcome {
        if self.jobs.send(job).is_err() {
            self.restart();
            return Outcome::Panic("the worker thread died".into());
        }
        match self.outcomes.recv_timeout(self.deadline) {
            Ok(o) => o,
            Err(RecvTimeoutError::Timeout) => {
                self.restart();
                Outcome::Hang
            }
            Err(RecvTimeoutError::Disconnected) => {
                self.restart();
                Outcome::Panic("the worker thread died".into())
            }
        }
    }

    fn restart(&mut self) {
        let (jobs, outcomes) = spawn();
        self.jobs = jobs;
        self.outcomes = outcomes;
    }
}

/// A worker thread: runs each job under `catch_unwind` and sends its outcome.
fn spawn() -> (Sender<Job>, Receiver<Outcome>) {
    let (jobs, job_rx) = channel::<Job>();
    let (out_tx, outcomes) = channel();
    let worker = move || {
        for job in job_rx {
            if out_tx.send(one(job)).is_err() {
                return;
            }
        }
    };
    std::thread::Builder::new()
        .name(WORKER.into())
        .stack_size(STACK)
        .spawn(worker)
        .expect("cannot start a fuzz worker thread");
    (jobs, outcomes)
}

/// One case under `catch_unwind`.
fn one(job: Job) -> Outcome {
    match catch_unwind(AssertUnwindSafe(job)) {
        Ok(Ok(depth)) => Outcome::Pass(depth),
        Ok(Err(v)) => Outcome::Violation(v),
        Err(_) => Outcome::Panic(LAST_PANIC.with(|l| l.borrow().clone())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dog() -> Watchdog {
        Watchdog::new(Duration::from_millis(300), PathBuf::from("."))
    }

    #[test]
    fn a_panic_is_caught_with_its_message_and_place() {
        let mut d = dog();
        let o = d.run_job(Box::new(|| panic!("boom {}", 7)));
        let Outcome::Panic(m) = o else {
            panic!("{o:?}")
        };
        assert!(m.contains("boom 7") && m.contains("watchdog.rs"), "{m}");
        // The worker goes on.
        assert_eq!(
            d.run_job(Box::new(|| Ok(Depth::Deep))),
            Outcome::Pass(Depth::Deep)
        );
    }

    #[test]
    fn a_case_past_its_deadline_is_a_hang_and_the_next_case_runs() {
        let mut d = dog();
        let o = d.run_job(Box::new(|| {
            std::thread::sleep(Duration::from_secs(2));
            Ok(Depth::Deep)
        }));
        assert_eq!(o, Outcome::Hang);
        assert_eq!(
            d.run_job(Box::new(|| Err("v".into()))),
            Outcome::Violation("v".into())
        );
    }
}
