//! The external environment: a process, or any [`Link`], speaking JSON lines
//! (docs/protocol.md); how a real robot or another simulator is attached.
//!
//! The engine validates every line against the protocol and the program: a violation ends
//! the run with an error that quotes the line and names the rule. No clock is read here:
//! silences are timed by the link (the binary's process link, `src/cli/env_process.rs`).

mod answer;
mod codec;
mod hello;
pub mod link;
mod message;
mod offers;
#[cfg(test)]
mod tests;
mod wire;

pub use hello::{Hello, PROTOCOL_VERSION, VERSIONS};
pub use link::{Awaiting, Link, LinkError, MAX_LINE_BYTES};
pub use wire::Wire;

use crate::act;
use crate::env::{ActionCall, Environment, Report, Signature};
use crate::error::RunError;
use crate::ir::{ActionId, Program};
use crate::state::State;
use offers::Offers;
use readylog_lang::check::env::FluentInfo;
use readylog_lang::check::{Env, Ty};
use serde_json::{Value as Json, json};

/// At most this many `sensed` lines come before an answer to one `advance` (rule M8).
pub const MAX_SENSED: usize = 100_000;

/// At most this many `time` answers in a row may leave time where it was while the engine
/// asks for later (rule M9): more is a livelock.
pub const STALL_LIMIT: u32 = 1000;

/// An environment on the other end of a [`Wire`], after the handshake.
pub struct External {
    wire: Wire,
    version: u64,
    offers: Offers,
    /// The program's fluents as the checker typed them.
    fluents: Vec<FluentInfo>,
    /// The parameters of the program's actions.
    actions: Vec<Vec<(String, Ty)>>,
    signature: Signature,
    time: f64,
    flight: Option<Flight>,
    /// The last id given to a message (version 2).
    ids: u64,
    /// `time` answers in a row that left time where it was.
    stalls: u32,
}

/// The action in flight.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Flight {
    /// Executed by the environment, started by the `start` with this id.
    Remote { action: ActionId, id: u64 },
    /// The engine's own (not declared by the handshake): done at time `until`.
    Local { action: ActionId, until: f64 },
}

/// An `advance` awaiting its answer.
struct Pending {
    id: u64,
    until: Option<f64>,
    /// The time when it was sent.
    from: f64,
}

impl External {
    /// The environment on `wire` that answered the handshake with `hello`, for program
    /// `prog` (compiled with [`Hello::binding`]) whose checker table is `env`. Fails when
    /// the environment does not offer what the program needs (rules H4 and H5).
    pub fn new(wire: Wire, hello: Hello, prog: &Program, env: &Env) -> Result<Self, RunError> {
        let offers = hello.offers(prog, env)?;
        Ok(External {
            wire,
            version: hello.version,
            offers,
            fluents: env.fluents.clone(),
            actions: env.actions.iter().map(|a| a.params.clone()).collect(),
            signature: hello.signature,
            time: 0.0,
            flight: None,
            ids: 0,
            stalls: 0,
        })
    }

    /// The protocol version agreed in the handshake.
    #[must_use]
    pub fn version(&self) -> u64 {
        self.version
    }

    fn next_id(&mut self) -> u64 {
        self.ids += 1;
        self.ids
    }

    /// Adds `key: id` to an engine message in version 2.
    fn tag(&self, msg: &mut Json, key: &str, id: u64) {
        if self.version >= 2 {
            msg[key] = json!(id);
        }
    }
}

impl Environment for External {
    fn signature(&self) -> Signature {
        self.signature.clone()
    }

    fn now(&self) -> f64 {
        self.time
    }

    fn start(&mut self, prog: &Program, state: &State, call: &ActionCall) -> Result<(), RunError> {
        let a = call.action;
        if !self.offers.remote[a as usize] {
            let d = act::duration(prog, state, a, &call.args)?;
            self.flight = Some(Flight::Local {
                action: a,
                until: self.time + d.max(0.0),
            });
            return Ok(());
        }
        let id = self.next_id();
        let args: Vec<Json> = call
            .args
            .iter()
            .zip(&self.actions[a as usize])
            .map(|(v, (_, ty))| codec::encode(prog, ty, v))
            .collect();
        let name = &prog.actions[a as usize].name;
        let mut msg = json!({"type": "start", "action": name, "args": args});
        self.tag(&mut msg, "id", id);
        self.wire.send(&msg)?;
        self.flight = Some(Flight::Remote { action: a, id });
        Ok(())
    }

    fn advance(
        &mut self,
        prog: &Program,
        _state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        let mut asked = until;
        if let Some(Flight::Local { until: end, .. }) = self.flight {
            if end <= self.time {
                self.flight = None;
                return Ok(vec![answer::done_locally()]);
            }
            asked = Some(until.map_or(end, |u| u.min(end)));
        }
        let id = self.next_id();
        let mut msg = json!({"type": "advance", "until": asked});
        self.tag(&mut msg, "id", id);
        self.wire.send(&msg)?;
        let pending = Pending {
            id,
            until: asked,
            from: self.time,
        };
        self.answers(prog, &pending)
    }

    fn halt(&mut self) -> Result<(), RunError> {
        match self.flight.take() {
            Some(Flight::Remote { id, .. }) => {
                let mut msg = json!({"type": "halt"});
                self.tag(&mut msg, "start", id);
                self.wire.send(&msg)
            }
            Some(Flight::Local { .. }) | None => Ok(()),
        }
    }

    fn next_event(&self) -> Option<f64> {
        Some(f64::INFINITY)
    }
}

impl Drop for External {
    fn drop(&mut self) {
        let _ = self.wire.send(&json!({"type": "bye"}));
    }
}
