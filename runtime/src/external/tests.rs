//! The protocol over a scripted [`Link`], without a process: how an embedder attaches its
//! own transport, and the rules whose checks live in the engine's state (local actions,
//! the livelock limit, version 2 ids).

use super::{External, Hello, Link, LinkError, Wire};
use crate::env::Environment;
use crate::online::{RunOptions, Runner};
use crate::{act, compile};
use readylog_lang::check::{check, load};
use std::collections::VecDeque;
use std::sync::{Arc, Mutex};

/// Answers from a list; what the engine sends goes to a shared log.
struct Script {
    answers: VecDeque<String>,
    sent: Arc<Mutex<Vec<String>>>,
}

impl Link for Script {
    fn send(&mut self, line: &str) -> Result<(), LinkError> {
        self.sent.lock().unwrap().push(line.to_string());
        Ok(())
    }

    fn recv(&mut self, _: super::Awaiting) -> Result<String, LinkError> {
        self.answers
            .pop_front()
            .ok_or(LinkError::Closed("the script ended".into()))
    }
}

const PROG: &str = "domain Room = { hall, lab }\n\
    extern action goto(to: Room) { }\n\
    action tick { duration 2.0; }\n\
    proc main() { goto(lab); }\n\
    proc local() { tick; }";

const HELLO1: &str =
    r#"{"type":"hello","version":1,"actions":[{"name":"goto","params":["Room"]}]}"#;
const HELLO2: &str =
    r#"{"type":"hello","version":2,"actions":[{"name":"goto","params":["Room"]}]}"#;

/// Runs `proc` of [`PROG`] against `answers`: the result (the error's message and hint) and
/// the lines sent.
fn run(proc: &str, answers: &[&str]) -> (Result<(), String>, Vec<String>) {
    let (loaded, d) = load("t.rlg", PROG.to_string(), &mut |_| Err("none".into()));
    assert!(d.is_empty(), "{d:?}");
    let (env, d) = check(&loaded);
    assert!(d.is_empty(), "{d:?}");
    let prog = compile(&loaded, &env);
    let sent = Arc::new(Mutex::new(Vec::new()));
    let link = Script {
        answers: answers.iter().map(|s| s.to_string()).collect(),
        sent: Arc::clone(&sent),
    };
    let result = (|| {
        let mut wire = Wire::new(Box::new(link));
        let hello = Hello::exchange(&mut wire)?;
        let mut world = External::new(wire, hello, &prog, &env)?;
        let state = act::initial_state(&prog)?;
        let p = prog.proc_named(proc).unwrap();
        let mut runner = Runner::new(&prog, &loaded.sources, p, state, RunOptions::default());
        runner.run(&mut world as &mut dyn Environment, &mut |_| {})?;
        Ok(())
    })()
    .map_err(|e: crate::RunError| format!("{} ({})", e.message, e.hint.unwrap_or_default()));
    let sent = sent.lock().unwrap().clone();
    (result, sent)
}

#[test]
fn a_run_over_a_link_of_ones_own() {
    let (result, sent) = run("main", &[HELLO1, r#"{"type":"done","t":2.0}"#]);
    assert_eq!(result, Ok(()));
    assert_eq!(
        sent,
        [
            r#"{"type":"hello","version":2,"versions":[1,2]}"#,
            r#"{"action":"goto","args":["lab"],"type":"start"}"#,
            r#"{"type":"advance","until":null}"#,
            r#"{"type":"bye"}"#,
        ]
    );
}

#[test]
fn an_action_the_handshake_did_not_offer_is_the_engines_own() {
    let (result, sent) = run("local", &[HELLO1, r#"{"type":"time","t":2.0}"#]);
    assert_eq!(result, Ok(()));
    assert_eq!(sent[1], r#"{"type":"advance","until":2.0}"#);
    assert!(!sent.iter().any(|l| l.contains("start")), "{sent:?}");
}

#[test]
fn time_standing_still_a_thousand_times_is_a_livelock() {
    let mut answers = vec![HELLO1];
    answers.extend(std::iter::repeat_n(r#"{"type":"time","t":0.0}"#, 1000));
    let (result, sent) = run("main", &answers);
    let e = result.unwrap_err();
    assert!(
        e.contains("1000 `time` answers in a row") && e.contains("rule M9"),
        "{e}"
    );
    assert_eq!(
        sent.len(),
        1 + 1 + 1000 + 1,
        "hello, start, 1000 advances, bye"
    );
    // One fewer is not.
    let mut answers = vec![HELLO1];
    answers.extend(std::iter::repeat_n(r#"{"type":"time","t":0.0}"#, 999));
    answers.push(r#"{"type":"done","t":0.0}"#);
    assert_eq!(run("main", &answers).0, Ok(()));
}

#[test]
fn version_2_refuses_a_second_answer() {
    let time = r#"{"type":"time","re":2,"t":1.0}"#;
    let (result, sent) = run("main", &[HELLO2, time, time]);
    let e = result.unwrap_err();
    assert!(
        e.contains("awaits the answer to `advance` 3") && e.contains("rule M1"),
        "{e}"
    );
    assert_eq!(
        sent[1],
        r#"{"action":"goto","args":["lab"],"id":1,"type":"start"}"#
    );
    assert_eq!(sent[2], r#"{"id":2,"type":"advance","until":null}"#);
}
