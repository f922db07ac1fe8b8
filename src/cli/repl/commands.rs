//! The `:commands`.

use super::session::Session;
use readylog_lang::check::env::NameKind;
use readylog_runtime::act;
use readylog_runtime::event::Event;
use readylog_runtime::ir::Named;
use std::path::PathBuf;

/// Every command with its arguments and what it does (`:help` prints this).
pub const COMMANDS: [(&str, &str, &str); 17] = [
    (":help", "", "this list"),
    (":load", "FILE", "start again from a program file"),
    (
        ":reload",
        "",
        "read the file again; keep the typed declarations and the state that fits",
    ),
    (
        ":state",
        "[FLUENT]",
        "the time and every fluent's value (or one fluent's)",
    ),
    (":history", "", "the actions and events so far"),
    (
        ":trace",
        "on|off",
        "print the trace of statements (on at the start)",
    ),
    (
        ":step",
        "[N]",
        "go on with the paused statement for N transitions (1), or start `main`",
    ),
    (
        ":run",
        "[T]",
        "go on with the paused statement (up to time T), or run `main`",
    ),
    (
        ":solve",
        "H STMT",
        "plan STMT over H actions and print the value and policy; nothing runs",
    ),
    (":exog", "ACTION(ARGS)", "an exogenous event happens now"),
    (
        ":break",
        "[PROC|ACTION|clear]",
        "pause before the action or on entering the procedure; list",
    ),
    (
        ":watch",
        "[EXPR|clear]",
        "print EXPR whenever its value changes; list",
    ),
    (
        ":world",
        "",
        "the world's summary (when a scenario is loaded)",
    ),
    (":seed", "N", "the seed of the next run"),
    (
        ":reset",
        "",
        "back to the initial state (declarations stay)",
    ),
    (":quit", "", "leave (Ctrl-D too)"),
    (":names", "", "every declared name by kind"),
];

impl Session {
    /// Runs a `:command`; false for `:quit`.
    pub fn command(&mut self, text: &str) -> bool {
        let text = text.trim();
        let (name, rest) = text.split_once(char::is_whitespace).unwrap_or((text, ""));
        let rest = rest.trim();
        match name {
            ":quit" | ":q" => return false,
            ":help" | ":h" => help(),
            ":load" if !rest.is_empty() => self.load_file(PathBuf::from(rest)),
            ":reload" => self.reload(),
            ":state" => self.show_state(rest),
            ":history" => self.show_history(),
            ":trace" => match rest {
                "on" => self.trace = true,
                "off" => self.trace = false,
                _ => self.complain("`:trace` takes `on` or `off`"),
            },
            ":step" => match count(rest) {
                Some(n) if self.live.is_some() => self.resume(Some(n), None),
                Some(n) => self.start_main(Some(n)),
                None => self.complain(format!("`{rest}` is not a number of steps")),
            },
            ":run" => self.run_command(rest),
            ":solve" => self.solve(rest),
            ":exog" if !rest.is_empty() => self.exog(rest),
            ":break" => self.breakpoint(rest),
            ":watch" => self.watch_command(rest),
            ":world" => self.show_world(),
            ":seed" => match rest.parse::<u64>() {
                Ok(n) => {
                    self.seed = (n, 0);
                    println!("seed {n}");
                }
                Err(_) => self.complain(format!("`{rest}` is not a seed (a whole number)")),
            },
            ":reset" => self.reset(),
            ":names" => self.names(),
            _ => self.unknown(name),
        }
        true
    }

    fn unknown(&mut self, name: &str) {
        if let Some((n, args, _)) = COMMANDS.iter().find(|(n, _, _)| *n == name) {
            return self.complain(format!("`{n}` needs {args}"));
        }
        let close = COMMANDS
            .iter()
            .map(|(n, _, _)| *n)
            .min_by_key(|n| strsim::levenshtein(n, name))
            .filter(|n| strsim::levenshtein(n, name) <= 2);
        match close {
            Some(n) => self.complain(format!(
                "unknown command `{name}`; did you mean `{n}`? (`:help` lists them)"
            )),
            None => self.complain(format!("unknown command `{name}` (`:help` lists them)")),
        }
    }

    fn show_state(&mut self, rest: &str) {
        let only = if rest.is_empty() {
            None
        } else {
            match self.compiled.prog.names.get(rest) {
                Some(Named::Fluent(f)) => Some(*f),
                _ => return self.complain(format!("`{rest}` is not a fluent")),
            }
        };
        for l in super::show::state(&self.compiled.prog, &self.state, only) {
            println!("{l}");
        }
    }

    fn show_history(&self) {
        if self.history.is_empty() {
            println!("(nothing has happened yet)");
        }
        for e in &self.history {
            println!("{}", e.text());
        }
    }

    fn run_command(&mut self, rest: &str) {
        let until = if rest.is_empty() {
            None
        } else {
            match rest.parse::<f64>() {
                Ok(t) if t >= 0.0 => Some(t),
                _ => return self.complain(format!("`{rest}` is not a time in seconds")),
            }
        };
        if self.live.is_some() {
            return self.resume(None, until);
        }
        self.start_main(None);
        if until.is_some() && self.live.is_some() {
            self.resume(None, until);
        }
    }

    fn start_main(&mut self, steps: Option<u64>) {
        match self.compiled.prog.proc_named("main") {
            Some(p) if self.compiled.prog.procs[p as usize].arity == 0 => {
                self.start(p, "main".into(), steps);
            }
            _ => self.complain("nothing is paused and there is no `proc main()` to start"),
        }
    }

    fn exog(&mut self, call: &str) {
        let spec = format!("{} {call}", self.state.time);
        let ev = match super::super::run::parse_event(&spec, &self.compiled.prog, &self.env) {
            Ok(ev) => ev.call,
            Err(msg) => return self.complain(format!("`:exog {call}`: {msg}")),
        };
        let prog = &self.compiled.prog;
        match act::apply(prog, &self.state, ev.action, &ev.args, None) {
            Ok(mut s) => {
                s.time = self.state.time;
                let e = Event::Exog {
                    time: s.time,
                    action: readylog_runtime::event::call_text(
                        &prog.actions[ev.action as usize].name,
                        &ev.args,
                        prog,
                    ),
                };
                println!("{}", e.text());
                self.history.push(e);
                self.set_state(s);
            }
            Err(e) => {
                super::show::failure(&e, &self.compiled.sources);
                self.failed = true;
            }
        }
    }

    fn breakpoint(&mut self, rest: &str) {
        match rest {
            "" if self.breaks.is_empty() => println!("(no breakpoints)"),
            "" => println!("breakpoints: {}", self.breaks.join(", ")),
            "clear" => {
                self.breaks.clear();
                println!("breakpoints cleared");
            }
            name => match self.env.lookup(name) {
                Some(NameKind::Action(_)) | Some(NameKind::Proc(_)) => {
                    if !self.breaks.iter().any(|b| b == name) {
                        self.breaks.push(name.to_string());
                    }
                    println!("breakpoint on `{name}`");
                }
                Some(k) => self.complain(format!(
                    "`{name}` is {}; a breakpoint needs an action or a procedure",
                    k.describe()
                )),
                None => self.complain(format!("`{name}` is not declared")),
            },
        }
    }

    fn watch_command(&mut self, rest: &str) {
        match rest {
            "" if self.watches.is_empty() => println!("(no watches)"),
            "" => {
                for w in &self.watches {
                    println!("watch: {}", w.text);
                }
            }
            "clear" => {
                self.watches.clear();
                println!("watches cleared");
            }
            expr => self.watch(expr),
        }
    }

    fn names(&self) {
        let mut names: Vec<(&str, &str)> = self
            .env
            .names
            .iter()
            .filter(|(n, _)| !n.starts_with("__"))
            .map(|(n, (k, _, _))| {
                let kind = k.describe();
                (kind.split_once(' ').map_or(kind, |(_, w)| w), n.as_str())
            })
            .collect();
        names.sort();
        for (k, n) in names {
            println!("{k:<10} {n}");
        }
    }

    /// `:solve H STMT`: plan without executing.
    fn solve(&mut self, rest: &str) {
        let (h, stmt) = rest.split_once(char::is_whitespace).unwrap_or((rest, ""));
        let Ok(horizon) = h.parse::<u32>() else {
            return self.complain("`:solve` takes a horizon (a positive whole number) and statements: `:solve 3 deliver();`");
        };
        if horizon == 0 || stmt.trim().is_empty() {
            return self.complain(
                "`:solve` takes a positive horizon and statements: `:solve 3 deliver();`",
            );
        }
        let stmt = stmt.trim();
        let text = if stmt.ends_with(';') || stmt.ends_with('}') {
            stmt.to_string()
        } else {
            format!("{stmt};")
        };
        let Some(p) = self.procedure(&text, "__solve") else {
            return;
        };
        super::plan::print(self, p, horizon);
    }
}

/// A count for `:step`: 1 when empty.
fn count(rest: &str) -> Option<u64> {
    if rest.is_empty() {
        return Some(1);
    }
    rest.parse().ok().filter(|n| *n > 0)
}

fn help() {
    for (n, a, what) in COMMANDS {
        println!("  {:<28} {what}", format!("{n} {a}"));
    }
    println!("  anything else is a declaration, statements (run now) or an expression (evaluated)");
}
