//! The HTML replay is one self-contained file that embeds the whole recording.

mod render_support;

use readylog_world::render::Recording;
use readylog_world::render::html::write_replay;
use render_support::sample_recording;

/// The text of the `<script type="application/json" id="{id}">` element.
fn embedded<'a>(html: &'a str, id: &str) -> &'a str {
    let open = format!("<script type=\"application/json\" id=\"{id}\">");
    let start = html
        .find(&open)
        .unwrap_or_else(|| panic!("no {id} element"))
        + open.len();
    let len = html[start..]
        .find("</script>")
        .expect("the element is closed");
    &html[start..start + len]
}

#[test]
fn the_replay_loads_nothing_from_outside() {
    let html = write_replay(&sample_recording());
    for outside in [
        "http:", "https:", "src=", "href=", "url(", "@import", "<link", "<iframe",
    ] {
        assert!(!html.contains(outside), "the replay contains {outside:?}");
    }
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.trim_end().ends_with("</html>"));
}

#[test]
fn the_embedded_recording_parses_back_to_every_frame_and_log_line() {
    let rec = sample_recording();
    let html = write_replay(&rec);
    let back: serde_json::Value = serde_json::from_str(embedded(&html, "recording")).unwrap();
    let direct: serde_json::Value =
        serde_json::from_str(&serde_json::to_string(&rec).unwrap()).unwrap();
    assert_eq!(back, direct);
    assert_eq!(back["frames"].as_array().unwrap().len(), 101);
    assert_eq!(back["frames"][100]["score"], serde_json::json!([1, 0]));
    assert_eq!(back["frames"][70]["doors"][0]["open"], false);
}

#[test]
fn a_log_line_cannot_close_the_script_element() {
    let rec = sample_recording();
    assert!(rec.log.iter().any(|l| l.text.contains("</script>")));
    let html = write_replay(&rec);
    assert_eq!(html.matches("<script").count(), 3);
    assert_eq!(html.matches("</script>").count(), 3);
    assert!(!html.contains("dataset.ready='broken'</script>"));
}

#[test]
fn the_style_names_every_team_colour() {
    let html = write_replay(&sample_recording());
    let style: serde_json::Value = serde_json::from_str(embedded(&html, "style")).unwrap();
    let teams: Vec<&str> = style["teams"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t[0].as_str().unwrap())
        .collect();
    assert_eq!(teams, ["blue", "red"]);
}

#[test]
fn the_elements_a_test_reads_are_there() {
    let html = write_replay(&sample_recording());
    for id in [
        "time",
        "score",
        "frame-index",
        "frame-count",
        "view",
        "robots",
        "log",
        "play",
        "speed",
        "slider",
    ] {
        assert!(html.contains(&format!("id=\"{id}\"")), "no element {id}");
    }
    for speed in ["0.5", "1", "2", "4", "8"] {
        assert!(
            html.contains(&format!("<option value=\"{speed}\"")),
            "no speed {speed}"
        );
    }
    assert!(html.contains("<body data-ready=\"0\">"));
}

#[test]
fn an_empty_recording_still_makes_a_replay() {
    let html = write_replay(&Recording::default());
    let back: serde_json::Value = serde_json::from_str(embedded(&html, "recording")).unwrap();
    assert_eq!(back["frames"], serde_json::json!([]));
    assert_eq!(back["log"], serde_json::json!([]));
}
