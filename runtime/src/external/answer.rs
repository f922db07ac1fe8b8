//! Reading the answer to an `advance`: each message checked against the protocol and the
//! program (rules M1 to M9 and I2 to I4 of docs/protocol.md) and turned into reports.

use super::codec::{decode, expected};
use super::link::Awaiting;
use super::message::{Kind, Msg, Violation, broken, short};
use super::{External, Flight, MAX_SENSED, Pending, STALL_LIMIT};
use crate::env::{ActionCall, Report};
use crate::error::RunError;
use crate::ir::{Action, Named, Program};
use crate::value::{Value, real};
use readylog_lang::ast::FluentKind;
use readylog_lang::check::Ty;
use serde_json::Value as Json;

/// The completion of an action the engine executes itself.
pub(super) fn done_locally() -> Report {
    Report::Done {
        outcome: None,
        sensed: None,
    }
}

impl External {
    /// The reports up to and including the answer to `p`.
    pub(super) fn answers(&mut self, prog: &Program, p: &Pending) -> Result<Vec<Report>, RunError> {
        let what = self.awaited(prog, p);
        let mut out = Vec::new();
        loop {
            let msg = self.wire.recv(Awaiting::Advance, &what)?;
            match self.take(prog, &msg, p, &mut out) {
                Ok(true) => return Ok(out),
                Ok(false) => {}
                Err(v) => return Err(self.wire.broken(&v)),
            }
        }
    }

    /// "the answer to `advance` 3 (until 12.5) while `goto` is in flight".
    fn awaited(&self, prog: &Program, p: &Pending) -> String {
        let id = if self.version >= 2 {
            format!(" {}", p.id)
        } else {
            String::new()
        };
        let until = p
            .until
            .map_or("no limit".to_string(), |u| format!("until {}", real(u)));
        let flight = match self.flight {
            Some(Flight::Remote { action, .. } | Flight::Local { action, .. }) => {
                format!(
                    " while `{}` is in flight",
                    prog.actions[action as usize].name
                )
            }
            None => String::new(),
        };
        format!("the answer to `advance`{id} ({until}){flight}")
    }

    /// Takes one message into `out`; true when it is the answer.
    fn take(
        &mut self,
        prog: &Program,
        msg: &Msg,
        p: &Pending,
        out: &mut Vec<Report>,
    ) -> Result<bool, Violation> {
        if msg.kind == Kind::Hello {
            return Err(broken("H1", "a second `hello`, after the handshake"));
        }
        self.check_re(msg, p)?;
        self.clock(msg)?;
        let report = match msg.kind {
            Kind::Sensed if out.len() >= MAX_SENSED => {
                return Err(broken(
                    "M8",
                    format!("more than {MAX_SENSED} `sensed` lines before an answer"),
                ));
            }
            Kind::Sensed => {
                out.push(self.sensed(prog, msg)?);
                return Ok(false);
            }
            Kind::Done => self.done(prog, msg)?,
            Kind::Exog => self.exog(prog, msg)?,
            // (A `hello` was refused above.)
            Kind::Time | Kind::Hello => {
                out.extend(self.time_passed(p)?);
                return Ok(true);
            }
        };
        self.stalls = 0;
        out.push(report);
        Ok(true)
    }

    /// Version 2: the message answers the pending `advance` (rules I2 and M1).
    fn check_re(&self, msg: &Msg, p: &Pending) -> Result<(), Violation> {
        if self.version < 2 {
            return Ok(());
        }
        let re = msg
            .opt_u64("re", "I2")?
            .ok_or_else(|| msg.missing("re", "the id of the `advance` it answers", "I2"))?;
        if re == p.id {
            return Ok(());
        }
        Err(broken(
            "M1",
            format!(
                "the message answers `advance` {re}, but the engine awaits the answer to \
                 `advance` {} (a second answer, or a line sent while no `advance` was pending)",
                p.id
            ),
        ))
    }

    /// The message's time `t` (rules M2 and I4).
    fn clock(&mut self, msg: &Msg) -> Result<(), Violation> {
        let t = match msg.opt_f64("t", "M2")? {
            Some(t) => t,
            None if self.version >= 2 => return Err(msg.missing("t", "a number", "I4")),
            None => return Ok(()),
        };
        if t < self.time {
            return Err(broken(
                "M2",
                format!(
                    "the environment's time went backwards ({} after {})",
                    real(t),
                    real(self.time)
                ),
            ));
        }
        self.time = t;
        Ok(())
    }

    /// A `time` answer: a local action may be done; time that stands still while the engine
    /// asked for later counts towards the livelock limit (rule M9).
    fn time_passed(&mut self, p: &Pending) -> Result<Option<Report>, Violation> {
        if let Some(Flight::Local { until, .. }) = self.flight {
            if self.time >= until {
                self.flight = None;
                self.stalls = 0;
                return Ok(Some(done_locally()));
            }
        }
        let asked_later = p.until.is_none_or(|u| u > p.from);
        if self.time > p.from || !asked_later {
            self.stalls = 0;
            return Ok(None);
        }
        self.stalls += 1;
        if self.stalls >= STALL_LIMIT {
            return Err(broken(
                "M9",
                format!(
                    "{STALL_LIMIT} `time` answers in a row left the time at {} while the engine \
                     asked for later",
                    real(self.time)
                ),
            ));
        }
        Ok(None)
    }

    /// A `sensed` line (rule M7).
    fn sensed(&self, prog: &Program, msg: &Msg) -> Result<Report, Violation> {
        let name = msg.str("fluent", "M7")?;
        let Some(Named::Fluent(f)) = prog.names.get(name).copied() else {
            return Err(broken("M7", format!("the program has no fluent `{name}`")));
        };
        let decl = &self.fluents[f as usize];
        if decl.kind != FluentKind::Sensed {
            return Err(broken(
                "M7",
                format!("`{name}` is not a `sensed fluent` of the program"),
            ));
        }
        if !self.offers.sensed[f as usize] {
            return Err(broken(
                "M7",
                format!("`{name}` is not among the fluents the handshake declared in `sensed`"),
            ));
        }
        let what = format!("sensed fluent `{name}`");
        let args = args(prog, msg, &decl.params, &what, "M7")?;
        let Some(j) = msg.raw("value") else {
            return Err(msg.missing("value", "the fluent's new value", "M7"));
        };
        let v = value(prog, &decl.ty, j, &format!("the value of {what}"))?;
        Ok(Report::Sensed(f, args, v))
    }

    /// A `done` answer (rules M3 to M5 and I3).
    fn done(&mut self, prog: &Program, msg: &Msg) -> Result<Report, Violation> {
        let Some(Flight::Remote { action, id }) = self.flight else {
            return Err(broken(
                "M3",
                "`done`, but no action the environment executes is in flight",
            ));
        };
        self.check_start(msg, id)?;
        let a = &prog.actions[action as usize];
        let outcome = outcome(a, msg)?;
        let sensed = self.sensed_by(prog, a, msg)?;
        self.flight = None;
        Ok(Report::Done { outcome, sensed })
    }

    /// The value a `done` carries for a sensing action (rule M5).
    fn sensed_by(&self, prog: &Program, a: &Action, msg: &Msg) -> Result<Option<Value>, Violation> {
        match (&a.senses, msg.raw("sensed")) {
            (None, None | Some(Json::Null)) => Ok(None),
            (None, Some(_)) => Err(broken(
                "M5",
                format!(
                    "`done` carries `sensed`, but `{}` is no sensing action",
                    a.name
                ),
            )),
            (Some(_), None) => Err(broken(
                "M5",
                format!(
                    "`done` for the sensing action `{}` carries no `sensed` value",
                    a.name
                ),
            )),
            (Some((f, _)), Some(j)) => {
                let ty = &self.fluents[*f as usize].ty;
                value(prog, ty, j, &format!("the value sensed by `{}`", a.name)).map(Some)
            }
        }
    }

    /// Version 2: `done` completes the `start` in flight (rule I3).
    fn check_start(&self, msg: &Msg, id: u64) -> Result<(), Violation> {
        if self.version < 2 {
            return Ok(());
        }
        let start = msg
            .opt_u64("start", "I3")?
            .ok_or_else(|| msg.missing("start", "the id of the `start` it completes", "I3"))?;
        if start == id {
            return Ok(());
        }
        Err(broken(
            "I3",
            format!(
                "`done` completes `start` {start}, but the action in flight was started by `start` {id}"
            ),
        ))
    }

    /// An `exog` answer (rule M6).
    fn exog(&self, prog: &Program, msg: &Msg) -> Result<Report, Violation> {
        let name = msg.str("action", "M6")?;
        let a = match prog.names.get(name).copied() {
            Some(Named::Action(a)) if prog.actions[a as usize].is_exogenous => a,
            Some(Named::Action(_)) => {
                return Err(broken(
                    "M6",
                    format!("`{name}` is not an `exogenous action` of the program"),
                ));
            }
            _ => return Err(broken("M6", format!("the program has no action `{name}`"))),
        };
        let what = format!("exogenous action `{name}`");
        let args = args(prog, msg, &self.actions[a as usize], &what, "M6")?;
        Ok(Report::Exog(ActionCall {
            action: a,
            args: args.into(),
        }))
    }
}

/// The outcome a `done` names, one the action declares (rule M4).
fn outcome(a: &Action, msg: &Msg) -> Result<Option<String>, Violation> {
    let Some(o) = msg.opt_str("outcome", "M4")? else {
        return Ok(None);
    };
    if a.outcomes.iter().any(|x| x.name == o) {
        return Ok(Some(o.to_string()));
    }
    let names: Vec<String> = a.outcomes.iter().map(|x| format!("`{}`", x.name)).collect();
    let has = if names.is_empty() {
        "none".to_string()
    } else {
        names.join(", ")
    };
    Err(broken(
        "M4",
        format!("`{}` has no outcome `{o}` (its outcomes: {has})", a.name),
    ))
}

/// The `args` of a message, decoded by the parameters' types.
fn args(
    prog: &Program,
    msg: &Msg,
    params: &[(String, Ty)],
    what: &str,
    rule: &'static str,
) -> Result<Vec<Value>, Violation> {
    let given = msg.list("args", rule)?;
    if given.len() != params.len() {
        return Err(broken(
            rule,
            format!(
                "{what} takes {} argument{}, not {}",
                params.len(),
                if params.len() == 1 { "" } else { "s" },
                given.len()
            ),
        ));
    }
    given
        .iter()
        .zip(params)
        .map(|(j, (pname, ty))| value(prog, ty, j, &format!("argument `{pname}` of {what}")))
        .collect()
}

/// `j` decoded as a `ty`, or the violation of rule V1 naming `what` and the expected type.
fn value(prog: &Program, ty: &Ty, j: &Json, what: &str) -> Result<Value, Violation> {
    decode(prog, ty, j).ok_or_else(|| {
        broken(
            "V1",
            format!("{what} must be {}, not {}", expected(prog, ty), short(j)),
        )
    })
}
