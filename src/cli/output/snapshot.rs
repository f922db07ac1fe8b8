//! The `--svg` snapshot: of all the frames of a run it keeps only the one to draw, the last
//! at or before `--at` (the first frame when `--at` comes before it; the last without
//! `--at`), as `render::frame_at` picks it from the whole list.

use readylog_world::model::{Frame, Scene};
use readylog_world::render::svg::write_snapshot;
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// A snapshot being chosen.
pub struct Snapshot {
    file: File,
    path: PathBuf,
    at: f64,
    frame: Option<Frame>,
}

impl Snapshot {
    /// Creates (or empties) the `--svg` file at `path`, to draw the world at time `at`.
    pub fn create(path: &Path, at: f64) -> Result<Snapshot, ExitCode> {
        Ok(Snapshot {
            file: super::create("--svg", path)?,
            path: path.to_path_buf(),
            at,
            frame: None,
        })
    }

    /// Sees a frame (frames come in increasing time).
    pub fn frame(&mut self, f: &Frame) {
        if self.frame.is_none() || f.time <= self.at {
            self.frame = Some(f.clone());
        }
    }

    /// Draws the chosen frame; exit code 1 when the run recorded none.
    pub fn finish(mut self, scene: &Scene) -> Result<(), ExitCode> {
        let Some(f) = &self.frame else {
            return Err(super::super::failed("the run recorded no frame to draw"));
        };
        self.file
            .write_all(write_snapshot(scene, f).as_bytes())
            .map_err(|e| {
                super::super::bad_input(format!(
                    "cannot write the snapshot to `{}`: {e}",
                    self.path.display()
                ))
            })
    }

    #[cfg(test)]
    fn chosen(&self) -> Option<f64> {
        self.frame.as_ref().map(|f| f.time)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use readylog_world::render::frame_at;

    fn frames(times: &[f64]) -> Vec<Frame> {
        times
            .iter()
            .map(|&time| Frame {
                time,
                bodies: Vec::new(),
                doors: Vec::new(),
                score: None,
            })
            .collect()
    }

    #[test]
    fn the_kept_frame_is_the_one_frame_at_picks_from_the_whole_run() {
        let dir = tempfile::tempdir().unwrap();
        let fs = frames(&[0.5, 1.0, 1.5, 2.0]);
        for at in [0.0, 0.5, 1.2, 2.0, 9.0, f64::INFINITY, f64::NAN] {
            let mut snap = Snapshot::create(&dir.path().join("s.svg"), at).unwrap();
            for f in &fs {
                snap.frame(f);
            }
            let whole = frame_at(&fs, at).or(fs.first()).map(|f| f.time);
            assert_eq!(snap.chosen(), whole, "at {at}");
        }
    }
}
