//! `readylog run --env`: an external environment process over the JSON-lines protocol.
//! The fake environment `tests/fixtures/fake_env.py` plays a whole version 1 run; the
//! conformance cases, one per rule of docs/protocol.md (at least), run
//! `tests/fixtures/protocol.rlg` against the scripted `tests/fixtures/script_env.py`.

use serde_json::{Value as Json, json};
use std::collections::BTreeSet;
use std::process::{Command, Output};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn run_with(mode: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(ROOT)
        .args(["run", "tests/fixtures/courier_ext.rlg", "--env"])
        .arg(format!("python3 tests/fixtures/fake_env.py {mode}"))
        .output()
        .expect("runs")
}

fn has_python() -> bool {
    let found = Command::new("python3")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        eprintln!("python3 not found: skipping the external environment test");
    }
    found
}

#[test]
fn outcomes_sensing_and_events_come_from_the_process() {
    if !has_python() {
        return;
    }
    let out = run_with("normal");
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    assert!(
        lines.contains(&"2.0  goto(lab) -> blocked (from 0.0)"),
        "{text}"
    );
    assert!(lines.contains(&"3.0  exogenous alarm"), "{text}");
    assert!(
        lines.contains(&"4.0  goto(lab) -> arrived (from 2.0)"),
        "{text}"
    );
    assert!(lines.contains(&"6.0  report: alarm was true"), "{text}");
}

#[test]
fn a_dying_lying_or_outdated_process_is_a_clear_error() {
    if !has_python() {
        return;
    }
    // A dying process is seen either when reading (it closed its output) or, if the
    // runner writes first, when writing (it stopped reading): which one depends on timing.
    for (mode, needles) in [
        ("die", &["closed its output", "stopped reading"][..]),
        ("garbage", &["the line is not JSON", "this is not json"][..]),
        ("old", &["protocol version 0"][..]),
        ("backwards", &["time went backwards"][..]),
    ] {
        let out = run_with(mode);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{mode}: {err}");
        assert!(
            needles.iter().any(|n| err.contains(n)) && !err.contains("internal error"),
            "{mode}: {err}"
        );
    }
}

/// One conformance case: `proc` of protocol.rlg against a script of answers.
struct Case {
    rule: &'static str,
    proc: &'static str,
    version: u64,
    answers: Vec<Json>,
    after: &'static str,
    flags: Vec<&'static str>,
    code: i32,
    has: Vec<&'static str>,
    lacks: Vec<&'static str>,
}

/// A case the run must fail (exit 1) with every needle in its output, naming `rule`.
fn fails(rule: &'static str, proc: &'static str, answers: Vec<Json>, has: &[&'static str]) -> Case {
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
fn passes(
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
    fn v2(mut self) -> Self {
        self.version = 2;
        self
    }

    fn after(mut self, after: &'static str) -> Self {
        self.after = after;
        self
    }

    fn flags(mut self, flags: &[&'static str]) -> Self {
        self.flags = flags.to_vec();
        self
    }

    fn lacks(mut self, lacks: &[&'static str]) -> Self {
        self.lacks = lacks.to_vec();
        self
    }

    /// Runs the case; the output is standard output then standard error.
    fn run(&self, name: &str) -> (Option<i32>, String, String) {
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
    fn check(&self, name: &str) -> Option<String> {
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
fn check_all(cases: &[Case]) {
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
fn hello(version: u64) -> Json {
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
fn hello_with(version: u64, key: &str, value: Json) -> Json {
    let mut h = hello(version);
    h[key] = value;
    h
}

/// A block of answers: the handshake, one line.
fn hi() -> Json {
    json!([hello(1)])
}

fn sensed(fluent: &str, args: Json, value: Json) -> Json {
    json!({"type": "sensed", "t": 1.0, "fluent": fluent, "args": args, "value": value})
}

fn done() -> Json {
    json!({"type": "done", "t": 2.0, "outcome": "arrived"})
}

fn exog(args: Json) -> Json {
    json!({"type": "exog", "t": 1.0, "action": "alarm", "args": args})
}

/// A version 2 message: with `re` (and `start` for `done`) filled in by the script.
fn v2(mut msg: Json) -> Json {
    msg["re"] = json!("$re");
    if msg["type"] == "done" {
        msg["start"] = json!("$start");
    }
    msg
}

fn transport_cases() -> Vec<Case> {
    vec![
        fails("T1", "main", vec![hi(), json!([{"$long": 1_048_577}, {"$sleep": 60}])], &["longer than 1048576 bytes"]),
        fails("T1", "main", vec![hi(), json!([{"$hex": "fffe0a"}])], &["not UTF-8"]),
        fails("T2", "main", vec![hi(), json!(["this is not json"])], &["not JSON", "this is not json"]),
        fails("T2", "main", vec![hi(), json!(["[1, 2]"])], &["not an object"]),
        fails("T3", "main", vec![hi(), json!([{"type": "teleport"}])], &["unknown message type `teleport`"]),
        fails("T3", "main", vec![hi(), json!([{"t": 1}])], &["has no `type`"]),
        passes(
            "T3",
            "main",
            vec![json!([hello_with(1, "colour", json!("blue"))]), json!([{"type": "done", "t": 2.0, "outcome": "arrived", "extra": [1]}])],
            &["goto(lab) -> arrived"],
        ),
        fails("T4", "main", vec![hi()], &["closed its output", "while the engine awaited the answer to `advance`"]).after("exit"),
        fails("T5", "main", vec![], &["sent nothing for 0.5 s while the engine awaited the answer to `hello`"])
            .flags(&["--env-timeout", "0.5"]),
        fails(
            "T6",
            "main",
            vec![hi()],
            &["sent nothing for 2 s while the engine awaited the answer to `advance` (no limit) while `goto` is in flight", "rule T6"],
        )
        .flags(&["--env-timeout", "2"]),
        passes("T6", "main", keep_alive(), &["2.0  goto(lab) -> arrived (from 0.0)"]).flags(&["--env-timeout", "2.5"]),
    ]
}

/// Ten `time` answers 0.4 s apart (4 s in all, past the 2.5 s limit of the case), then the
/// action is done. (The machine may be loaded: the margins are wide.)
fn keep_alive() -> Vec<Json> {
    let mut blocks = vec![hi()];
    for i in 1..=10 {
        blocks.push(json!([{"$sleep": 0.4}, {"type": "time", "t": f64::from(i) * 0.1}]));
    }
    blocks.push(json!([done()]));
    blocks
}

fn handshake_cases() -> Vec<Case> {
    let goto_only = json!([{"name": "goto", "params": ["Dir"]}, {"name": "look", "params": ["Dir"]}, {"name": "wait", "params": ["real"]}]);
    let mut sensed_dir = hello(1);
    sensed_dir["sensed"][0]["type"] = json!("Dir");
    let mut sensed_plain = hello(1);
    sensed_plain["sensed"] = json!([{"name": "open", "params": ["Dir"], "type": "bool"}]);
    let rooms = |m: Json| json!([{"name": "Room", "members": m}]);
    vec![
        fails(
            "H1",
            "main",
            vec![json!([{"type": "time", "t": 0}])],
            &["the answer to `hello` is a `time` message"],
        ),
        fails(
            "H1",
            "main",
            vec![hi(), json!([hello(1)])],
            &["a second `hello`"],
        ),
        fails(
            "H2",
            "main",
            vec![json!([hello(0)])],
            &["protocol version 0"],
        ),
        fails(
            "H2",
            "main",
            vec![json!([hello_with(1, "version", json!("1"))])],
            &["`version` of `hello` must be a non-negative integer"],
        ),
        fails(
            "H3",
            "main",
            vec![json!([hello_with(
                1,
                "actions",
                json!([{"name": "goto", "params": "Room"}])
            )])],
            &["`params` that are not type names"],
        ),
        fails(
            "H4",
            "main",
            vec![json!([hello_with(1, "actions", json!([]))])],
            &["does not offer `extern action goto`"],
        ),
        fails(
            "H4",
            "main",
            vec![json!([hello_with(1, "actions", goto_only)])],
            &[
                "argument 1 of action `goto` is a `Room` in the program but a `Dir` in the environment",
            ],
        ),
        fails(
            "H5",
            "main",
            vec![json!([sensed_dir])],
            &["sensed fluent `here` is a `Room` in the program but a `Dir` in the environment"],
        ),
        fails(
            "H5",
            "main",
            vec![json!([sensed_plain])],
            &["senses `open`, which the program does not declare `sensed`"],
        ),
        fails(
            "H6",
            "main",
            vec![json!([hello_with(1, "domains", rooms(json!(["hall"])))])],
            &["`extern domain Room` has `lab`, which the environment does not declare"],
        ),
        fails(
            "H6",
            "main",
            vec![json!([hello_with(
                1,
                "domains",
                rooms(json!(["hall", "lab", "lab"]))
            )])],
            &["distinct names; `lab` is not"],
        ),
        passes(
            "H6",
            "main",
            vec![
                json!([hello_with(
                    1,
                    "domains",
                    rooms(json!(["hall", "lab", "kitchen"]))
                )]),
                json!([sensed("here", json!([]), json!("kitchen")), done()]),
            ],
            &["report: here kitchen"],
        ),
    ]
}

fn engine_cases() -> Vec<Case> {
    let local = vec![
        hi(),
        json!([{"type": "time", "t": 2.0}]),
        json!([{"type": "done", "t": 3.0}]),
    ];
    vec![
        passes(
            "E1",
            "local",
            local.clone(),
            &["2.0  tick (from 0.0)", r#""until":2.0"#, "report: done"],
        )
        .lacks(&[r#""action":"tick""#]),
        passes(
            "E2",
            "local",
            local,
            &[r#"{"action":"wait","args":[1.0],"type":"start"}"#],
        ),
        passes(
            "E3",
            "main",
            vec![hi(), json!([done()])],
            &[r#"env got: {"type":"bye"}"#],
        ),
    ]
}

fn answer_cases() -> Vec<Case> {
    let answer = |msg: Json| vec![hi(), json!([msg])];
    let done_with = |sensed: Json| json!({"type": "done", "t": 2.0, "sensed": sensed});
    vec![
        fails(
            "M1",
            "main",
            vec![
                json!([hello(2)]),
                json!([
                    v2(json!({"type": "time", "t": 1.0})),
                    v2(json!({"type": "time", "t": 1.0}))
                ]),
            ],
            &["a second answer"],
        )
        .v2(),
        fails(
            "M2",
            "main",
            answer(json!({"type": "time", "t": "soon"})),
            &["`t` of `time` must be a number, not \"soon\""],
        ),
        fails(
            "M2",
            "main",
            vec![
                hi(),
                json!([{"type": "time", "t": 5.0}]),
                json!([{"type": "time", "t": 1.0}]),
            ],
            &["time went backwards (1.0 after 5.0)"],
        ),
        fails(
            "M3",
            "local",
            answer(done()),
            &["`done`, but no action the environment executes is in flight"],
        ),
        fails(
            "M4",
            "main",
            answer(json!({"type": "done", "t": 2.0, "outcome": "teleported"})),
            &["`goto` has no outcome `teleported` (its outcomes: `arrived`, `blocked`)"],
        ),
        fails(
            "V1",
            "sense",
            answer(done_with(json!(42))),
            &["the value sensed by `look` must be `bool` (true or false), not 42"],
        ),
        fails(
            "M5",
            "sense",
            answer(json!({"type": "done", "t": 2.0})),
            &["`done` for the sensing action `look` carries no `sensed` value"],
        ),
        fails(
            "M5",
            "main",
            answer(done_with(json!(true))),
            &["`done` carries `sensed`, but `goto` is no sensing action"],
        ),
        passes(
            "M5",
            "sense",
            answer(done_with(json!(true))),
            &["report: open true"],
        ),
        fails(
            "M6",
            "main",
            answer(json!({"type": "exog", "action": "goto", "args": ["lab"]})),
            &["`goto` is not an `exogenous action` of the program"],
        ),
        fails(
            "M6",
            "main",
            answer(json!({"type": "exog", "action": "bogus"})),
            &["the program has no action `bogus`"],
        ),
        fails(
            "M6",
            "main",
            answer(exog(json!([]))),
            &["exogenous action `alarm` takes 1 argument, not 0"],
        ),
        fails(
            "V1",
            "main",
            answer(exog(json!([5]))),
            &[
                "argument `f` of exogenous action `alarm` must be `Floor` (an integer from 1 to 3), not 5",
            ],
        ),
        passes(
            "M6",
            "main",
            vec![hi(), json!([exog(json!([2]))]), json!([done()])],
            &["1.0  exogenous alarm(2)", "report: alarms 2"],
        ),
        fails(
            "V1",
            "main",
            answer(sensed("here", json!([]), json!(42))),
            &[
                "the value of sensed fluent `here` must be `Room` (one of \"hall\", \"lab\"), not 42",
            ],
        ),
        fails(
            "M7",
            "main",
            answer(sensed("bogus", json!([]), json!(1))),
            &["the program has no fluent `bogus`"],
        ),
        fails(
            "M7",
            "main",
            answer(sensed("open", json!(["north"]), json!(true))),
            &["`open` is not a `sensed fluent` of the program"],
        ),
        fails(
            "M7",
            "main",
            answer(sensed("flag", json!([]), json!(true))),
            &["`flag` is not among the fluents the handshake declared in `sensed`"],
        ),
        fails(
            "V1",
            "main",
            answer(sensed("light", json!(["east"]), json!(true))),
            &[
                "argument `d` of sensed fluent `light` must be `Dir` (one of \"north\", \"south\"), not \"east\"",
            ],
        ),
        fails(
            "M7",
            "main",
            answer(json!({"type": "sensed", "fluent": "n"})),
            &["`sensed` needs `value`"],
        ),
        fails(
            "M8",
            "main",
            vec![
                hi(),
                json!([{"$repeat": 100_001, "item": sensed("n", json!([]), json!(1))}, done()]),
            ],
            &["more than 100000 `sensed` lines before an answer"],
        ),
        fails(
            "M9",
            "main",
            vec![hi(), json!([{"type": "time", "t": 0.0}])],
            &["1000 `time` answers in a row left the time at 0.0 while the engine asked for later"],
        )
        .after("repeat"),
    ]
}

fn value_cases() -> Vec<Case> {
    let all = json!([
        sensed("here", json!([]), json!("lab")),
        sensed("n", json!([]), json!(-7)),
        sensed("level", json!([]), json!(2)),
        sensed("note", json!([]), json!("hall")),
        sensed("spot", json!([]), json!([1, 2.5])),
        sensed("point", json!([]), json!([1, 2, 3])),
        sensed("place", json!([]), json!([1, 2, 0.5])),
        sensed("storey", json!([]), json!(3)),
        sensed("ints", json!([]), json!([1, 2, 3])),
        sensed("maybe", json!([]), json!("hall")),
        sensed("light", json!(["south"]), json!(true)),
        done(),
    ]);
    let bad = |fluent: &str, value: Json| vec![hi(), json!([sensed(fluent, json!([]), value)])];
    vec![
        passes(
            "V1",
            "main",
            vec![hi(), all],
            &[
                "report: here lab flag false n -7 level 2.0 note hall",
                "report: spot vec2(1.0, 2.5) point vec3(1.0, 2.0, 3.0) place pose(1.0, 2.0, 0.5) storey 3",
                "report: ints [1, 2, 3] has 3 true maybe hall light true",
            ],
        ),
        fails(
            "V1",
            "main",
            bad("ints", json!([1, 2, 3.5])),
            &["must be `list<int>` (an array, each item an integer), not [1,2,3.5]"],
        ),
        fails(
            "V1",
            "main",
            bad("n", json!(2.5)),
            &["must be `int` (an integer), not 2.5"],
        ),
        fails(
            "V1",
            "main",
            bad("spot", json!([1])),
            &["must be `vec2` (an array [x, y] of numbers), not [1]"],
        ),
        fails(
            "V1",
            "main",
            bad("note", json!(3)),
            &["must be `text` (a string), not 3"],
        ),
        fails(
            "V1",
            "main",
            bad("maybe", json!("kitchen")),
            &["must be `Room?` (null or one of \"hall\", \"lab\"), not \"kitchen\""],
        ),
    ]
}

fn version2_cases() -> Vec<Case> {
    let hi2 = || json!([hello(2)]);
    let alarm = v2(json!({"type": "exog", "t": 1.0, "action": "alarm", "args": [1]}));
    let stale_done =
        json!({"type": "done", "re": "$re", "start": 1, "t": 2.0, "outcome": "arrived"});
    vec![
        passes(
            "I1",
            "guarded",
            vec![hi2(), json!([alarm]), json!([v2(done())])],
            &[
                r#"{"action":"goto","args":["lab"],"id":1,"type":"start"}"#,
                r#"{"id":2,"type":"advance","until":null}"#,
                r#"{"start":1,"type":"halt"}"#,
                r#"{"action":"goto","args":["lab"],"id":3,"type":"start"}"#,
                "report: guarded",
            ],
        )
        .v2(),
        fails(
            "I2",
            "main",
            vec![hi2(), json!([{"type": "time", "t": 1.0}])],
            &["`time` needs `re`, the id of the `advance` it answers"],
        )
        .v2(),
        fails(
            "I3",
            "guarded",
            vec![hi2(), json!([alarm]), json!([stale_done])],
            &["`done` completes `start` 1, but the action in flight was started by `start` 3"],
        )
        .v2(),
        fails(
            "I4",
            "main",
            vec![hi2(), json!([{"type": "time", "re": "$re"}])],
            &["`time` needs `t`, a number"],
        )
        .v2(),
    ]
}

fn exit_cases() -> Vec<Case> {
    let code2 = |flags: &[&'static str], has: &[&'static str]| Case {
        code: 2,
        ..fails("X1", "main", vec![hi()], has).flags(flags)
    };
    vec![
        code2(
            &["--env-timeout", "soon"],
            &["`soon` is not a number of seconds or `inf`"],
        ),
        code2(&["--env-timeout", "0"], &["the timeout must be positive"]),
        code2(&["--exog", "1.0 alarm(1)"], &["cannot be used with"]),
    ]
}

#[test]
fn transport_rules() {
    check_all(&transport_cases());
}

#[test]
fn handshake_rules() {
    check_all(&handshake_cases());
}

#[test]
fn engine_rules() {
    check_all(&engine_cases());
}

#[test]
fn answer_rules() {
    check_all(&answer_cases());
}

#[test]
fn value_rules() {
    check_all(&value_cases());
}

#[test]
fn version2_rules() {
    check_all(&version2_cases());
}

#[test]
fn exit_code_rules() {
    check_all(&exit_cases());
}

/// The rules docs/protocol.md lists: `- **T1**` and so on.
fn documented_rules() -> BTreeSet<String> {
    let doc = std::fs::read_to_string(format!("{ROOT}/docs/protocol.md")).expect("reads");
    doc.lines()
        .filter_map(|l| l.strip_prefix("- **"))
        .filter_map(|l| l.split_once("**").map(|(id, _)| id.to_string()))
        .collect()
}

#[test]
fn every_documented_rule_has_a_conformance_case() {
    let cases = [
        transport_cases(),
        handshake_cases(),
        engine_cases(),
        answer_cases(),
        value_cases(),
        version2_cases(),
        exit_cases(),
    ];
    let tested: BTreeSet<String> = cases.iter().flatten().map(|c| c.rule.to_string()).collect();
    let documented = documented_rules();
    assert!(documented.len() > 20, "{documented:?}");
    assert_eq!(documented, tested);
}

#[test]
fn the_error_shown_in_docs_protocol_md_is_what_the_engine_prints() {
    if !has_python() {
        return;
    }
    let doc = std::fs::read_to_string(format!("{ROOT}/docs/protocol.md")).expect("reads");
    let start = doc
        .find("```text\nreadylog: run failed")
        .expect("the example")
        + 8;
    let shown = &doc[start..start + doc[start..].find("```").expect("its end")];
    let line = r#"{"type":"sensed","t":1.0,"fluent":"here","value":42}"#;
    let case = fails("V1", "main", vec![hi(), json!([line])], &[]);
    let (code, _, stderr) = case.run("doc-example");
    assert_eq!(code, Some(1));
    let printed: String = stderr
        .lines()
        .filter(|l| !l.starts_with("env got: "))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(printed, shown);
}

#[test]
fn a_missing_command_is_bad_input() {
    for cmd in ["/no/such/simulator", "", "   "] {
        let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
            .current_dir(ROOT)
            .args(["run", "tests/fixtures/courier_ext.rlg", "--env", cmd])
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "`{cmd}`: {err}");
        assert!(
            err.contains("cannot start the environment") || err.contains("--env needs a command"),
            "`{cmd}`: {err}"
        );
    }
}

#[test]
fn an_env_timeout_needs_an_env() {
    let out = Command::new(env!("CARGO_BIN_EXE_readylog"))
        .current_dir(ROOT)
        .args([
            "run",
            "tests/fixtures/courier_ext.rlg",
            "--env-timeout",
            "5",
        ])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--env <CMD>"));
}
