//! The conformance harness: a case runs `tests/fixtures/protocol.rlg` against
//! `tests/fixtures/script_env.py` with a script of answers and checks the exit code and
//! output; the builders write the environment's messages.

use serde_json::{Value as Json, json};
use std::process::Command;

/// The package root, where the tests run `readylog`.
pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Whether python3 runs here (the tests that need it say so and pass when it does not).
pub fn has_python() -> bool {
    let found = Command::new("python3")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        eprintln!("python3 not found: skipping the external environment test");
    }
    found
}

/// One conformance case: `proc` of protocol.rlg against a script of answers.
pub struct Case {
    pub rule: &'static str,
    pub proc: &'static str,
    pub version: u64,
    pub answers: Vec<Json>,
    pub after: &'static str,
    pub flags: Vec<&'static str>,
    pub code: i32,
    pub has: Vec<&'static str>,
    pub lacks: Vec<&'static str>,
}

/// A case the run must fail (exit 1) with every needle in its output, naming `rule`.
pub fn fails(
    rule: &'static str,
    proc: &'static str,
    answers: Vec<Json>,
    has: &[&'static str],
) -> Case {
    Case {
        rule,
        proc,
        version: 1,
        answers,
        after: "silent",
        flags: Vec::new(),
        code: 1,
        has: has.to_vec(),
        lacks: Vec::new(),
    }
}

/// A case the run must pass (exit 0) with every needle in its output.
pub fn passes(
    rule: &'static str,
    proc: &'static str,
    answers: Vec<Json>,
    has: &[&'static str],
) -> Case {
    Case {
        code: 0,
        ..fails(rule, proc, answers, has)
    }
}

impl Case {
    pub fn v2(mut self) -> Self {
        self.version = 2;
        self
    }

    pub fn after(mut self, after: &'static str) -> Self {
        self.after = after;
        self
    }

    pub fn flags(mut self, flags: &[&'static str]) -> Self {
        self.flags = flags.to_vec();
        self
    }

    pub fn lacks(mut self, lacks: &[&'static str]) -> Self {
        self.lacks = lacks.to_vec();
        self
    }

    /// Runs the case; the output is standard output then standard error.
    pub fn run(&self, name: &str) -> (Option<i32>, String, String) {
        let script = json!({"answers": self.answers, "after": self.after});
        let path =
            std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("protocol-{name}.json"));
        std::fs::write(&path, script.to_string()).expect("writes the script");
        let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
            .current_dir(ROOT)
            .args(["run", "tests/fixtures/protocol.rlg", "--proc", self.proc])
            .args(&self.flags)
            .arg("--env")
            .arg(format!(
                "python3 tests/fixtures/script_env.py {}",
                path.display()
            ))
            .output()
            .expect("runs");
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
        (out.status.code(), stdout, stderr)
    }

    /// Runs the case and says what is wrong with its result, if anything.
    pub fn check(&self, name: &str) -> Option<String> {
        let (code, stdout, stderr) = self.run(name);
        let all = format!("{stdout}{stderr}");
        let mut wrong = Vec::new();
        if code != Some(self.code) {
            wrong.push(format!("exit {code:?}, not {}", self.code));
        }
        let rule = format!("rule {}", self.rule);
        if self.code == 1 && !["T4", "T6"].contains(&self.rule) && !all.contains(&rule) {
            wrong.push(format!("no `{rule}`"));
        }
        wrong.extend(
            self.has
                .iter()
                .filter(|n| !all.contains(*n))
                .map(|n| format!("no `{n}`")),
        );
        wrong.extend(
            self.lacks
                .iter()
                .filter(|n| all.contains(*n))
                .map(|n| format!("has `{n}`")),
        );
        if all.contains("internal error") {
            wrong.push("an internal error".into());
        }
        (!wrong.is_empty()).then(|| format!("{name}: {}\n{all}", wrong.join("; ")))
    }
}

/// Runs cases, each under its rule's name, and fails with every case that went wrong.
pub fn check_all(cases: &[Case]) {
    if !has_python() {
        return;
    }
    let failures: Vec<String> = cases
        .iter()
        .enumerate()
        .filter_map(|(i, c)| c.check(&format!("{}-{i}", c.rule)))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// The environment's `hello` for protocol.rlg: everything but `flag` declared.
pub fn hello(version: u64) -> Json {
    let s = |name: &str, ty: &str| json!({"name": name, "params": [], "type": ty});
    json!({
        "type": "hello",
        "version": version,
        "actions": [
            {"name": "goto", "params": ["Room"]},
            {"name": "look", "params": ["Dir"]},
            {"name": "wait", "params": ["real"]},
        ],
        "sensed": [
            s("here", "Room"), s("n", "int"), s("level", "real"), s("note", "text"),
            s("spot", "vec2"), s("point", "vec3"), s("place", "pose"), s("storey", "Floor"),
            s("ints", "list<int>"), s("maybe", "Room?"),
            {"name": "light", "params": ["Dir"], "type": "bool"},
        ],
        "functions": [],
    })
}

/// `hello` with `key` set to `value`.
pub fn hello_with(version: u64, key: &str, value: Json) -> Json {
    let mut h = hello(version);
    h[key] = value;
    h
}

/// A block of answers: the handshake, one line.
pub fn hi() -> Json {
    json!([hello(1)])
}

pub fn sensed(fluent: &str, args: Json, value: Json) -> Json {
    json!({"type": "sensed", "t": 1.0, "fluent": fluent, "args": args, "value": value})
}

pub fn done() -> Json {
    json!({"type": "done", "t": 2.0, "outcome": "arrived"})
}

pub fn exog(args: Json) -> Json {
    json!({"type": "exog", "t": 1.0, "action": "alarm", "args": args})
}

/// A version 2 message: with `re` (and `start` for `done`) filled in by the script.
pub fn v2(mut msg: Json) -> Json {
    msg["re"] = json!("$re");
    if msg["type"] == "done" {
        msg["start"] = json!("$start");
    }
    msg
}
