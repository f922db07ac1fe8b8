//! The HTML replay in a real browser: where `chromium` (or `chromium-browser`) is on `PATH`,
//! a replay is loaded headless and the DOM it leaves is read back (frame count, final score,
//! log, side panel). Where no browser is installed the test says it skipped and passes;
//! `.ci/run` installs Debian's `chromium` so it runs there.

#[path = "../world/tests/render_support/mod.rs"]
mod render_support;

use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use readylog_world::render::html::write_replay;
use render_support::sample_recording;

/// How long one browser run may take before the test gives up on it (not a timing assertion:
/// only a guard against a hung browser).
const GIVE_UP: Duration = Duration::from_secs(120);

/// The first of `chromium`, `chromium-browser` found on `PATH`.
fn browser() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|dir| ["chromium", "chromium-browser"].map(|name| dir.join(name)))
        .find(|p| p.is_file())
}

/// The DOM chromium dumps after loading `file` with URL fragment `fragment`.
fn dump_dom(browser: &Path, dir: &Path, file: &Path, fragment: &str) -> String {
    let out = dir.join(format!(
        "dom{}.html",
        fragment.replace(['#', '=', '.'], "_")
    ));
    let url = format!("file://{}{fragment}", file.display());
    let mut child = Command::new(browser)
        .args([
            "--headless",
            "--disable-gpu",
            "--no-sandbox",
            "--virtual-time-budget=5000",
        ])
        .arg(format!("--user-data-dir={}", dir.join("profile").display()))
        .args(["--dump-dom", &url])
        .stdout(Stdio::from(File::create(&out).unwrap()))
        .stderr(Stdio::null())
        .spawn()
        .expect("the browser starts");
    let began = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if began.elapsed() > GIVE_UP {
            child.kill().ok();
            panic!("{} did not finish loading {url}", browser.display());
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    assert!(
        status.success(),
        "{} failed on {url}: {status}",
        browser.display()
    );
    fs::read_to_string(&out).unwrap()
}

/// The value of attribute `name` of the `<body>` element.
fn body_attr<'a>(dom: &'a str, name: &str) -> &'a str {
    let start = dom.find("<body").expect("a body element");
    let tag = &dom[start..start + dom[start..].find('>').unwrap()];
    let key = format!(" {name}=\"");
    let at = tag
        .find(&key)
        .unwrap_or_else(|| panic!("body has no {name}: {tag}"))
        + key.len();
    &tag[at..at + tag[at..].find('"').unwrap()]
}

/// The text of the element with id `id` (which holds text only).
fn text_of<'a>(dom: &'a str, id: &str) -> &'a str {
    let key = format!("id=\"{id}\"");
    let at = dom.find(&key).unwrap_or_else(|| panic!("no element {id}"));
    let start = at + dom[at..].find('>').unwrap() + 1;
    &dom[start..start + dom[start..].find('<').unwrap()]
}

/// The action cell of robot `name`'s row in the side panel.
fn action_of<'a>(dom: &'a str, name: &str) -> &'a str {
    let row = dom
        .find(&format!("data-robot=\"{name}\""))
        .unwrap_or_else(|| panic!("no row for {name}"));
    let key = "class=\"action\">";
    let start = row + dom[row..].find(key).unwrap() + key.len();
    &dom[start..start + dom[start..].find('<').unwrap()]
}

#[test]
fn the_replay_plays_in_a_real_browser() {
    let Some(browser) = browser() else {
        eprintln!("skipped: neither chromium nor chromium-browser is on PATH");
        return;
    };
    let dir = std::env::temp_dir().join(format!("readylog-replay-{}", std::process::id()));
    fs::create_dir_all(&dir).unwrap();
    let file = dir.join("replay.html");
    fs::write(&file, write_replay(&sample_recording())).unwrap();

    let end = dump_dom(&browser, &dir, &file, "#end");
    assert_eq!(
        body_attr(&end, "data-ready"),
        "1",
        "the script ran to the end"
    );
    assert_eq!(body_attr(&end, "data-frames"), "101");
    assert_eq!(body_attr(&end, "data-frame"), "100");
    assert_eq!(body_attr(&end, "data-log-shown"), "5");
    assert_eq!(text_of(&end, "frame-count"), "101");
    assert_eq!(text_of(&end, "frame-index"), "101");
    assert_eq!(text_of(&end, "score"), "1 : 0");
    assert_eq!(text_of(&end, "time"), "t = 10.0 s");
    assert_eq!(action_of(&end, "r1"), "goto(east) &amp; re-routing");
    assert_eq!(action_of(&end, "r2"), "scripted");
    assert!(
        end.contains("replan: &lt;/script&gt;&lt;script&gt;"),
        "the log line is text"
    );

    let start = dump_dom(&browser, &dir, &file, "");
    assert_eq!(text_of(&start, "frame-index"), "1");
    assert_eq!(text_of(&start, "score"), "0 : 0");
    assert_eq!(body_attr(&start, "data-log-shown"), "1");
    assert_eq!(action_of(&start, "r1"), "goto(east) &lt;in flight&gt;");

    let middle = dump_dom(&browser, &dir, &file, "#t=6.55");
    assert_eq!(text_of(&middle, "frame-index"), "66");
    assert_eq!(body_attr(&middle, "data-log-shown"), "3");
    fs::remove_dir_all(&dir).ok();
}
