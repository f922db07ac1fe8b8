//! The conformance cases, at least one per rule of docs/protocol.md, by section.

use crate::harness::*;
use serde_json::{Value as Json, json};

pub fn transport_cases() -> Vec<Case> {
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

pub fn handshake_cases() -> Vec<Case> {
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
            &["report: here kitchen", "rooms 3"],
        ),
    ]
}

pub fn engine_cases() -> Vec<Case> {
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

pub fn answer_cases() -> Vec<Case> {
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
            &["1.0  exogenous alarm(2)", "report: alarms 2 rooms 2"],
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

pub fn value_cases() -> Vec<Case> {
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

pub fn version2_cases() -> Vec<Case> {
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

pub fn exit_cases() -> Vec<Case> {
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
