//! The `--replay` page of a run of any length, without keeping the run in memory: frames and
//! log lines go, as the page's JSON, to two unlinked temporary files beside the replay as
//! they come; the page is put together from them when the run ends.

use readylog_world::model::{Frame, Scene};
use readylog_world::render::LogLine;
use readylog_world::render::escape::json_for_script;
use readylog_world::render::html::{page_head, page_tail};
use readylog_world::render::style::Style;
use serde::Serialize;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// A replay being recorded.
pub struct Replay {
    file: File,
    path: PathBuf,
    frames: Spool,
    log: Spool,
    /// The teams met in the frames, in order of first appearance (for the colours).
    teams: Vec<String>,
}

/// Items of one JSON array, comma-separated, in a temporary file.
struct Spool {
    out: BufWriter<File>,
    items: u64,
    error: Option<std::io::Error>,
}

impl Replay {
    /// Creates (or empties) the `--replay` file at `path` and its temporary files.
    pub fn create(path: &Path) -> Result<Replay, ExitCode> {
        let file = super::create("--replay", path)?;
        let spool = || Spool::new(super::folder_of(path));
        match (spool(), spool()) {
            (Ok(frames), Ok(log)) => Ok(Replay {
                file,
                path: path.to_path_buf(),
                frames,
                log,
                teams: Vec::new(),
            }),
            (Err(e), _) | (_, Err(e)) => Err(super::super::bad_input(format!(
                "--replay `{}`: cannot make a temporary file beside it: {e}",
                path.display()
            ))),
        }
    }

    /// Records a frame.
    pub fn frame(&mut self, f: &Frame) {
        for team in f.bodies.iter().filter_map(|b| b.team.as_deref()) {
            if !self.teams.iter().any(|t| t == team) {
                self.teams.push(team.to_string());
            }
        }
        self.frames.push(f);
    }

    /// Records a line of the event log.
    pub fn log(&mut self, line: &LogLine) {
        self.log.push(line);
    }

    /// Writes the page: what `html::write_replay` writes for the same scene, frames and log.
    pub fn finish(self, scene: &Scene) -> Result<(), ExitCode> {
        let path = self.path.clone();
        self.assemble(scene).map_err(|e| {
            super::super::bad_input(format!(
                "cannot write the replay to `{}`: {e}",
                path.display()
            ))
        })
    }

    fn assemble(self, scene: &Scene) -> std::io::Result<()> {
        let style = Style::of_teams(&scene.kind, self.teams.iter().map(String::as_str));
        let mut out = BufWriter::new(self.file);
        out.write_all(page_head(&scene.kind).as_bytes())?;
        out.write_all(b"{\"scene\":")?;
        out.write_all(json_for_script(&to_json(scene)).as_bytes())?;
        out.write_all(b",\"frames\":[")?;
        self.frames.copy_into(&mut out)?;
        out.write_all(b"],\"log\":[")?;
        self.log.copy_into(&mut out)?;
        out.write_all(b"]}")?;
        out.write_all(page_tail(&style).as_bytes())?;
        out.flush()
    }
}

impl Spool {
    fn new(dir: &Path) -> std::io::Result<Spool> {
        Ok(Spool {
            out: BufWriter::with_capacity(1 << 16, tempfile::tempfile_in(dir)?),
            items: 0,
            error: None,
        })
    }

    fn push(&mut self, item: &impl Serialize) {
        if self.error.is_some() {
            return;
        }
        let sep: &[u8] = if self.items == 0 { b"" } else { b"," };
        self.items += 1;
        let text = json_for_script(&to_json(item));
        let r = self
            .out
            .write_all(sep)
            .and_then(|()| self.out.write_all(text.as_bytes()));
        if let Err(e) = r {
            self.error = Some(e);
        }
    }

    /// Appends the items to `out` (a write that failed while recording fails here).
    fn copy_into(self, out: &mut impl Write) -> std::io::Result<()> {
        if let Some(e) = self.error {
            return Err(e);
        }
        let mut file = self.out.into_inner().map_err(|e| e.into_error())?;
        file.rewind()?;
        std::io::copy(&mut std::io::BufReader::new(file), out)?;
        Ok(())
    }
}

fn to_json(item: &impl Serialize) -> String {
    serde_json::to_string(item).expect("frames, scenes and log lines serialize to JSON")
}

#[cfg(test)]
mod tests {
    use super::*;
    use readylog_world::model::{BodyFrame, BodyKind, Label};
    use readylog_world::render::Recording;
    use readylog_world::render::html::write_replay;

    fn body(name: &str, team: Option<&str>) -> BodyFrame {
        BodyFrame {
            name: name.into(),
            kind: BodyKind::Robot,
            x: 1.0,
            y: 2.0,
            theta: 0.5,
            radius: 0.3,
            team: team.map(String::from),
            action: Some("goto(<kitchen>)".into()),
            path: vec![[1.0, 2.0], [3.0, 4.0]],
            program: None,
        }
    }

    fn recording() -> Recording {
        let frame = |time, teams: &[Option<&str>]| Frame {
            time,
            bodies: teams.iter().map(|t| body("r", *t)).collect(),
            doors: Vec::new(),
            score: Some([1, 0]),
        };
        Recording {
            scene: Scene {
                kind: "soccer".into(),
                width: 12.0,
                height: 8.0,
                walls: vec![vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]],
                lines: vec![[[0.0, 4.0], [12.0, 4.0]]],
                labels: vec![Label {
                    text: "</script> & co".into(),
                    at: [6.0, 4.0],
                }],
            },
            frames: vec![
                frame(0.0, &[Some("ours"), None]),
                frame(0.5, &[Some("red"), Some("ours")]),
                frame(1.0, &[Some("theirs")]),
            ],
            log: vec![
                LogLine {
                    time: 0.0,
                    robot: "r".into(),
                    text: "report: <!-- \u{2028}".into(),
                },
                LogLine {
                    time: 1.0,
                    robot: String::new(),
                    text: "world: x".into(),
                },
            ],
        }
    }

    fn streamed(rec: &Recording) -> String {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out/replay.html");
        let mut replay = Replay::create(&path).unwrap();
        for f in &rec.frames {
            replay.frame(f);
        }
        for l in &rec.log {
            replay.log(l);
        }
        replay.finish(&rec.scene).unwrap();
        std::fs::read_to_string(&path).unwrap()
    }

    #[test]
    fn the_streamed_page_is_the_page_of_the_whole_recording() {
        let rec = recording();
        assert_eq!(streamed(&rec), write_replay(&rec));
    }

    #[test]
    fn a_recording_without_frames_or_log_streams_alike() {
        let rec = Recording::default();
        assert_eq!(streamed(&rec), write_replay(&rec));
    }

    #[test]
    fn the_temporary_files_leave_nothing_beside_the_replay() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("replay.html");
        let mut replay = Replay::create(&path).unwrap();
        replay.frame(&recording().frames[0]);
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "{names:?}");
        replay.finish(&Scene::default()).unwrap();
    }
}
