//! The external environment: a process speaking JSON lines over stdin/stdout
//! (`docs/protocol.md`), how a real robot or another simulator is attached.

use crate::env::{ActionCall, Environment, Report, Signature};
use crate::error::RunError;
use crate::ir::{Named, Program};
use crate::state::State;
use crate::value::Value;
use serde_json::{Value as Json, json};
use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::Arc;

/// The protocol version this engine speaks.
pub const PROTOCOL_VERSION: u64 = 1;

/// A running environment process.
pub struct External {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    signature: Signature,
    time: f64,
    symbols: Vec<String>,
}

fn fail(msg: impl Into<String>) -> RunError {
    RunError::new(msg).with_hint("see docs/protocol.md for the messages an environment sends")
}

impl External {
    /// Starts `command` (split on whitespace: program and arguments) and does the handshake.
    pub fn start(command: &str, prog: &Program) -> Result<Self, RunError> {
        let mut parts = command.split_whitespace();
        let exe = parts.next().ok_or_else(|| fail("--env needs a command"))?;
        let mut child = Command::new(exe)
            .args(parts)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| fail(format!("cannot start the environment `{command}`: {e}")))?;
        let stdin = child
            .stdin
            .take()
            .ok_or_else(|| fail("no stdin for the environment"))?;
        let stdout = BufReader::new(
            child
                .stdout
                .take()
                .ok_or_else(|| fail("no stdout for the environment"))?,
        );
        let mut env = External {
            child,
            stdin,
            stdout,
            signature: Signature::default(),
            time: 0.0,
            symbols: prog.symbols.clone(),
        };
        env.send(&json!({"type": "hello", "version": PROTOCOL_VERSION}))?;
        let hello = env.recv()?;
        if hello["type"] != "hello" {
            return Err(fail(format!(
                "the environment answered the handshake with {hello}"
            )));
        }
        if hello["version"].as_u64() != Some(PROTOCOL_VERSION) {
            return Err(fail(format!(
                "the environment speaks protocol version {}, this engine {PROTOCOL_VERSION}",
                hello["version"]
            )));
        }
        env.signature = signature(&hello);
        env.check_offers(prog)?;
        Ok(env)
    }

    /// Every `extern action` of the program must be one the environment offers.
    fn check_offers(&self, prog: &Program) -> Result<(), RunError> {
        for a in prog.actions.iter().filter(|a| a.is_extern) {
            match self.signature.actions.iter().find(|(n, _)| *n == a.name) {
                None => {
                    return Err(fail(format!(
                        "the environment does not offer `extern action {}`",
                        a.name
                    )));
                }
                Some((_, params)) if params.len() != a.arity => {
                    return Err(fail(format!(
                        "`{}` takes {} arguments in the program but {} in the environment",
                        a.name,
                        a.arity,
                        params.len()
                    )));
                }
                Some(_) => {}
            }
        }
        Ok(())
    }

    fn send(&mut self, msg: &Json) -> Result<(), RunError> {
        writeln!(self.stdin, "{msg}")
            .and_then(|()| self.stdin.flush())
            .map_err(|e| fail(format!("the environment process stopped reading ({e})")))
    }

    fn recv(&mut self) -> Result<Json, RunError> {
        let mut line = String::new();
        let n = self
            .stdout
            .read_line(&mut line)
            .map_err(|e| fail(format!("cannot read from the environment: {e}")))?;
        if n == 0 {
            let status = self
                .child
                .try_wait()
                .ok()
                .flatten()
                .map_or("still running".to_string(), |s| s.to_string());
            return Err(fail(format!(
                "the environment process closed its output ({status})"
            )));
        }
        serde_json::from_str(line.trim()).map_err(|e| {
            fail(format!(
                "the environment sent a malformed line ({e}): {}",
                line.trim()
            ))
        })
    }

    fn value(&self, j: &Json) -> Value {
        match j {
            Json::Bool(b) => Value::Bool(*b),
            Json::Number(n) => n
                .as_i64()
                .map_or_else(|| Value::Real(n.as_f64().unwrap_or(0.0)), Value::Int),
            Json::String(s) => match self.symbols.iter().position(|x| x == s) {
                Some(i) => Value::Sym(i as u32),
                None => Value::Text(Arc::from(s.as_str())),
            },
            Json::Array(items) => {
                let n: Vec<f64> = items.iter().filter_map(Json::as_f64).collect();
                match n.as_slice() {
                    [x, y] => Value::Vec2(*x, *y),
                    [x, y, z] => Value::Vec3(*x, *y, *z),
                    _ => Value::None,
                }
            }
            _ => Value::None,
        }
    }

    fn json(&self, v: &Value) -> Json {
        match v {
            Value::Bool(b) => json!(b),
            Value::Int(i) => json!(i),
            Value::Real(r) => json!(r),
            Value::Sym(s) => json!(self.symbols.get(*s as usize)),
            Value::Text(t) => json!(t.as_ref()),
            Value::Vec2(x, y) => json!([x, y]),
            Value::Vec3(x, y, z) => json!([x, y, z]),
            Value::Pose(x, y, t) => json!([x, y, t]),
            _ => Json::Null,
        }
    }

    fn call(&self, prog: &Program, name: &str, args: &[Json]) -> Result<ActionCall, RunError> {
        let Some(Named::Action(a)) = prog.names.get(name).copied() else {
            return Err(fail(format!(
                "the environment reported an unknown action `{name}`"
            )));
        };
        Ok(ActionCall {
            action: a,
            args: args
                .iter()
                .map(|j| self.value(j))
                .collect::<Vec<_>>()
                .into(),
        })
    }
}

fn signature(hello: &Json) -> Signature {
    let names = |j: &Json| -> Vec<String> {
        j.as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|s| s.as_str().map(String::from))
                    .collect()
            })
            .unwrap_or_default()
    };
    let list = |key: &str| hello[key].as_array().cloned().unwrap_or_default();
    Signature {
        actions: list("actions")
            .iter()
            .map(|a| {
                (
                    a["name"].as_str().unwrap_or("").to_string(),
                    names(&a["params"]),
                )
            })
            .collect(),
        sensed: list("sensed")
            .iter()
            .map(|f| {
                (
                    f["name"].as_str().unwrap_or("").to_string(),
                    names(&f["params"]),
                    f["type"].as_str().unwrap_or("").to_string(),
                )
            })
            .collect(),
        functions: list("functions")
            .iter()
            .map(|f| {
                (
                    f["name"].as_str().unwrap_or("").to_string(),
                    names(&f["params"]),
                    f["type"].as_str().unwrap_or("").to_string(),
                )
            })
            .collect(),
    }
}

impl Environment for External {
    fn signature(&self) -> Signature {
        self.signature.clone()
    }

    fn now(&self) -> f64 {
        self.time
    }

    fn start(&mut self, prog: &Program, _state: &State, call: &ActionCall) -> Result<(), RunError> {
        let args: Vec<Json> = call.args.iter().map(|v| self.json(v)).collect();
        let name = &prog.actions[call.action as usize].name;
        self.send(&json!({"type": "start", "action": name, "args": args}))
    }

    fn advance(
        &mut self,
        prog: &Program,
        _state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        self.send(&json!({"type": "advance", "until": until}))?;
        let mut out = Vec::new();
        loop {
            let msg = self.recv()?;
            if let Some(t) = msg["t"].as_f64() {
                if t < self.time {
                    return Err(fail(format!(
                        "the environment's time went backwards ({t} after {})",
                        self.time
                    )));
                }
                self.time = t;
            }
            match msg["type"].as_str() {
                Some("exog") => {
                    let args = msg["args"].as_array().cloned().unwrap_or_default();
                    out.push(Report::Exog(self.call(
                        prog,
                        msg["action"].as_str().unwrap_or(""),
                        &args,
                    )?));
                    return Ok(out);
                }
                Some("sensed") => {
                    let name = msg["fluent"].as_str().unwrap_or("");
                    let Some(Named::Fluent(f)) = prog.names.get(name).copied() else {
                        return Err(fail(format!(
                            "the environment sensed an unknown fluent `{name}`"
                        )));
                    };
                    let args = msg["args"]
                        .as_array()
                        .map(|a| a.iter().map(|j| self.value(j)).collect())
                        .unwrap_or_default();
                    out.push(Report::Sensed(f, args, self.value(&msg["value"])));
                }
                Some("done") => {
                    let outcome = msg["outcome"].as_str().map(String::from);
                    let sensed = msg
                        .get("sensed")
                        .filter(|v| !v.is_null())
                        .map(|v| self.value(v));
                    out.push(Report::Done { outcome, sensed });
                    return Ok(out);
                }
                Some("time") => return Ok(out),
                _ => {
                    return Err(fail(format!(
                        "the environment sent an unknown message: {msg}"
                    )));
                }
            }
        }
    }

    fn halt(&mut self) -> Result<(), RunError> {
        self.send(&json!({"type": "halt"}))
    }

    fn next_event(&self) -> Option<f64> {
        Some(f64::INFINITY)
    }
}

impl Drop for External {
    fn drop(&mut self) {
        let _ = writeln!(self.stdin, "{}", json!({"type": "bye"}));
        let _ = self.stdin.flush();
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
