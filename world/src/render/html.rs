//! The HTML replay: one self-contained file (inline CSS and script, no external asset) that
//! plays a [`Recording`] on a canvas. The recording is embedded as JSON in
//! `<script type="application/json" id="recording">`, its colours in `id="style"`.

use super::Recording;
use super::escape::{json_for_script, xml};
use super::style::Style;

/// The viewer's stylesheet.
const CSS: &str = include_str!("replay.css");
/// The viewer's script: reads the two JSON elements and draws.
const SCRIPT: &str = include_str!("replay.js");

/// The HTML document replaying `rec`.
#[must_use]
pub fn write_replay(rec: &Recording) -> String {
    let style = Style::new(&rec.scene.kind, &rec.frames);
    let recording = serde_json::to_string(rec).expect("a recording serializes to JSON");
    format!(
        "{}{}{}",
        page_head(&rec.scene.kind),
        json_for_script(&recording),
        page_tail(&style)
    )
}

/// The document up to the recording's JSON, for writers that stream a long recording: the
/// page is [`page_head`], the recording as [`json_for_script`] gives it, then [`page_tail`].
#[must_use]
pub fn page_head(kind: &str) -> String {
    let title = xml(&format!("readylog replay: {kind}"));
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
{CSS}</style>
</head>
<body data-ready="0">
<header>
<span id="time">t = 0.0 s</span>
<span id="score"></span>
<span>frame <span id="frame-index">0</span> / <span id="frame-count">0</span></span>
</header>
<main>
<canvas id="view"></canvas>
<aside>
<table id="robots"><thead><tr><th>robot</th><th>action</th><th>program</th></tr></thead><tbody></tbody></table>
<div id="log" aria-label="event log"></div>
</aside>
</main>
<footer id="controls">
<button id="play" type="button">play</button>
<label>speed <select id="speed">
<option value="0.5">0.5x</option><option value="1" selected>1x</option><option value="2">2x</option><option value="4">4x</option><option value="8">8x</option>
</select></label>
<input id="slider" type="range" min="0" max="0" step="any" value="0" aria-label="time">
</footer>
<script type="application/json" id="recording">"#
    )
}

/// The document after the recording's JSON: the colours `style` and the viewer.
#[must_use]
pub fn page_tail(style: &Style) -> String {
    let style = serde_json::to_string(style).expect("a style serializes to JSON");
    format!(
        r#"</script>
<script type="application/json" id="style">{}</script>
<script>
{SCRIPT}</script>
</body>
</html>
"#,
        json_for_script(&style),
    )
}
