//! The transport under the protocol: lines to and from the environment, each read with a
//! bound on its length. The `--env` process transport, which times silences, lives in the
//! binary (`src/cli/env_process.rs`), so that no wall clock is read in the runtime.

use std::io::BufRead;

/// The longest line the environment may send, in bytes, its newline not counted (1 MiB).
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// How long the environment may take to answer `hello` by default, in seconds.
pub const HELLO_SILENCE_S: f64 = 10.0;

/// How long the environment may stay silent by default while an `advance` is pending, in
/// seconds (a `time` message is a keep-alive).
pub const ADVANCE_SILENCE_S: f64 = 30.0;

/// What the engine waits for when it reads, so that a link applies the matching silence
/// limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Awaiting {
    /// The answer to `hello`.
    Hello,
    /// An answer to `advance`, or a `sensed` line before it.
    Advance,
}

/// Why a link gave no line.
#[derive(Clone, Debug, PartialEq)]
pub enum LinkError {
    /// The environment closed its output; the text says how it ended, when known.
    Closed(String),
    /// Nothing came for this many seconds.
    Silent(f64),
    /// A line longer than [`MAX_LINE_BYTES`].
    TooLong,
    /// A line that is not UTF-8.
    NotUtf8,
    /// The environment stopped reading, or another input/output failure.
    Io(String),
}

/// A two-way channel of lines to an environment: a process, a socket, a test script.
pub trait Link {
    /// Sends one line (without its newline).
    fn send(&mut self, line: &str) -> Result<(), LinkError>;
    /// The next line from the environment, without its newline.
    fn recv(&mut self, awaiting: Awaiting) -> Result<String, LinkError>;
}

/// Reads one line of at most `max` bytes (the newline not counted; a `\r` before it is
/// dropped); `Ok(None)` at the end of the input. A longer line is an error as soon as
/// `max + 1` bytes of it are read, so that memory stays bounded whatever the other side
/// sends, and a line that never ends is found as soon as it passes the limit.
pub fn read_line(r: &mut impl BufRead, max: usize) -> Result<Option<String>, LinkError> {
    let mut buf = Vec::new();
    let limit = u64::try_from(max).unwrap_or(u64::MAX).saturating_add(1);
    let n = std::io::Read::take(&mut *r, limit)
        .read_until(b'\n', &mut buf)
        .map_err(|e| LinkError::Io(e.to_string()))?;
    if n == 0 {
        return Ok(None);
    }
    if buf.last() == Some(&b'\n') {
        buf.pop();
    } else if buf.len() > max {
        return Err(LinkError::TooLong);
    }
    if buf.last() == Some(&b'\r') {
        buf.pop();
    }
    String::from_utf8(buf)
        .map(Some)
        .map_err(|_| LinkError::NotUtf8)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(input: &[u8], max: usize) -> Vec<Result<Option<String>, LinkError>> {
        let mut r = std::io::BufReader::new(input);
        let mut out = Vec::new();
        loop {
            let l = read_line(&mut r, max);
            let end = !matches!(l, Ok(Some(_)));
            out.push(l);
            if end {
                return out;
            }
        }
    }

    #[test]
    fn lines_up_to_the_limit_are_read_and_the_newline_dropped() {
        assert_eq!(
            lines(b"abc\r\nabcd\nxyz", 4),
            [
                Ok(Some("abc".into())),
                Ok(Some("abcd".into())),
                Ok(Some("xyz".into())),
                Ok(None)
            ]
        );
    }

    #[test]
    fn a_line_past_the_limit_is_an_error_without_reading_it_all() {
        let long = vec![b'x'; 10_000];
        let mut r = std::io::BufReader::new(&long[..]);
        assert_eq!(read_line(&mut r, 8), Err(LinkError::TooLong));
        // Only the limit and a little more was consumed.
        let mut rest = Vec::new();
        std::io::Read::read_to_end(&mut r, &mut rest).unwrap();
        assert_eq!(rest.len(), 10_000 - 9);
    }

    #[test]
    fn a_line_that_never_ends_is_refused_once_past_the_limit() {
        // A reader that would block after the first 9 bytes: `take` stops before it.
        let mut r = std::io::BufReader::new(std::io::Read::chain(&b"xxxxxxxxx"[..], Blocks));
        assert_eq!(read_line(&mut r, 8), Err(LinkError::TooLong));
    }

    /// A reader that fails the test if it is read.
    struct Blocks;

    impl std::io::Read for Blocks {
        fn read(&mut self, _: &mut [u8]) -> std::io::Result<usize> {
            panic!("read past the limit")
        }
    }

    #[test]
    fn a_line_that_is_not_utf8_is_an_error() {
        assert_eq!(lines(b"\xff\xfe\n", 8)[0], Err(LinkError::NotUtf8));
    }
}
