//! Reading the files a user names: scenarios, layouts, maps, world files, programs and event
//! files. Only regular files are read, and only up to a size limit; both are checked from the
//! file's metadata before it is opened, so a FIFO, a directory or a device such as
//! `/dev/urandom` is an error at once, never a read that blocks or never ends. The limits are
//! documented in `docs/scenarios.md` ("Files").

use std::fmt;
use std::fs::{FileType, Metadata};
use std::io::Read;
use std::path::Path;

/// The largest text file read, 16 MiB: scenarios, layouts, world files, programs, event files.
pub const TEXT_LIMIT: u64 = 16 << 20;

/// The largest map file read, 64 MiB: Moving AI `.map` and `.scen` files (an 8192 x 8192
/// map is 64 MiB).
pub const MAP_LIMIT: u64 = 64 << 20;

/// Why a file was not read.
#[derive(Debug)]
pub enum ReadError {
    /// It cannot be opened or read (missing, no permission): the system's words.
    Io(std::io::Error),
    /// It is not a regular file; what it is (`a FIFO`, `a directory`, ...).
    NotAFile(&'static str),
    /// It is larger than the limit (`size` is at least the bytes seen).
    TooLarge {
        /// Its size in bytes.
        size: u64,
        /// The limit in bytes.
        limit: u64,
    },
    /// It is not UTF-8 text: the offset of the first bad byte.
    NotUtf8(usize),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::Io(e) => write!(f, "{e}"),
            ReadError::NotAFile(what) => write!(f, "not a regular file ({what})"),
            ReadError::TooLarge { size, limit } => write!(
                f,
                "the file is {} MiB, above the limit of {} MiB",
                mib(*size),
                mib(*limit)
            ),
            ReadError::NotUtf8(at) => {
                write!(
                    f,
                    "the file is not UTF-8 text (invalid byte at offset {at})"
                )
            }
        }
    }
}

impl std::error::Error for ReadError {}

fn mib(bytes: u64) -> String {
    let m = bytes as f64 / f64::from(1u32 << 20);
    if m.fract() == 0.0 {
        format!("{m}")
    } else {
        format!("{m:.1}")
    }
}

/// What a file type is, in the user's words, when it is not a regular file.
fn kind(t: FileType) -> &'static str {
    if t.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a file"
}

fn regular(m: &Metadata, limit: u64) -> Result<u64, ReadError> {
    if !m.is_file() {
        return Err(ReadError::NotAFile(kind(m.file_type())));
    }
    if m.len() > limit {
        return Err(ReadError::TooLarge {
            size: m.len(),
            limit,
        });
    }
    Ok(m.len())
}

/// Checks, without opening it, that `path` (links followed) is a regular file of at most
/// `limit` bytes; returns its size.
///
/// # Errors
/// A missing or unreadable path, a path that is not a regular file, or a file too large.
pub fn check_file(path: &Path, limit: u64) -> Result<u64, ReadError> {
    regular(&std::fs::metadata(path).map_err(ReadError::Io)?, limit)
}

/// Reads the bytes of `path`, a regular file of at most `limit` bytes. The metadata is
/// checked before opening and again on the open file, and at most `limit` bytes are read
/// (a file that grows, or reports size 0 as `/proc` files do, is still bounded).
///
/// # Errors
/// See [`check_file`]; also a read error.
pub fn read_bytes(path: &Path, limit: u64) -> Result<Vec<u8>, ReadError> {
    check_file(path, limit)?;
    let file = std::fs::File::open(path).map_err(ReadError::Io)?;
    regular(&file.metadata().map_err(ReadError::Io)?, limit)?;
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge {
            size: bytes.len() as u64,
            limit,
        });
    }
    Ok(bytes)
}

/// Reads `path` as UTF-8 text, a regular file of at most `limit` bytes.
///
/// # Errors
/// See [`read_bytes`]; also text that is not UTF-8.
pub fn read_text(path: &Path, limit: u64) -> Result<String, ReadError> {
    String::from_utf8(read_bytes(path, limit)?)
        .map_err(|e| ReadError::NotUtf8(e.utf8_error().valid_up_to()))
}

#[cfg(test)]
mod tests;
