use super::*;
use std::path::PathBuf;
use std::sync::mpsc;
use std::time::Duration;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("readylog_input_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// `read_text(path, limit)` on another thread: a read that blocks fails the test instead of
/// hanging it (a guard, not a timing).
fn read_guarded(path: PathBuf, limit: u64) -> Result<String, ReadError> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(read_text(&path, limit));
    });
    rx.recv_timeout(Duration::from_secs(20))
        .expect("the read blocked")
}

#[test]
fn a_small_file_is_read() {
    let p = scratch("small.txt");
    std::fs::write(&p, "hello\n").unwrap();
    assert_eq!(read_text(&p, TEXT_LIMIT).unwrap(), "hello\n");
    assert_eq!(check_file(&p, TEXT_LIMIT).unwrap(), 6);
}

#[test]
fn a_missing_file_gives_the_systems_words() {
    let p = scratch("missing.txt");
    let e = read_text(&p, TEXT_LIMIT).unwrap_err();
    let io = std::fs::read(&p).unwrap_err();
    assert_eq!(e.to_string(), io.to_string());
}

#[test]
fn a_directory_is_not_read() {
    let p = scratch("a_dir");
    std::fs::create_dir_all(&p).unwrap();
    let e = read_text(&p, TEXT_LIMIT).unwrap_err();
    assert_eq!(e.to_string(), "not a regular file (a directory)");
}

#[cfg(unix)]
#[test]
fn a_fifo_is_refused_without_blocking() {
    let p = scratch("a_fifo");
    let _ = std::fs::remove_file(&p);
    let made = std::process::Command::new("mkfifo")
        .arg(&p)
        .status()
        .unwrap();
    assert!(made.success());
    let e = read_guarded(p, TEXT_LIMIT).unwrap_err();
    assert_eq!(e.to_string(), "not a regular file (a FIFO)");
}

#[cfg(unix)]
#[test]
fn a_device_that_never_ends_is_refused() {
    let e = read_guarded(PathBuf::from("/dev/urandom"), TEXT_LIMIT).unwrap_err();
    assert_eq!(e.to_string(), "not a regular file (a character device)");
}

#[test]
fn a_file_above_the_limit_is_refused_from_its_size() {
    let p = scratch("big.bin");
    let f = std::fs::File::create(&p).unwrap();
    // Sparse: the size is checked, the bytes are never read.
    f.set_len(TEXT_LIMIT + 1).unwrap();
    let e = read_text(&p, TEXT_LIMIT).unwrap_err();
    assert!(matches!(e, ReadError::TooLarge { .. }), "{e}");
    assert_eq!(
        e.to_string(),
        "the file is 16.0 MiB, above the limit of 16 MiB"
    );
    f.set_len(10).unwrap();
    assert_eq!(read_bytes(&p, 10).unwrap().len(), 10);
    assert!(read_bytes(&p, 9).is_err());
}

#[test]
fn text_that_is_not_utf8_names_the_offset() {
    let p = scratch("latin1.txt");
    std::fs::write(&p, b"ab\xe9c").unwrap();
    let e = read_text(&p, TEXT_LIMIT).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the file is not UTF-8 text (invalid byte at offset 2)"
    );
}
