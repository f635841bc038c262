//! Reading the files a lineage names: regular files only, within a size
//! limit enforced while reading.
//!
//! A FIFO would block `open` or `read` forever and a character device
//! (`/dev/zero`) reads without end while its size reads as 0, so the file is
//! opened without blocking, checked to be a regular file on the open handle
//! (no window between the check and the read), and read through
//! [`Read::take`] one byte past the limit: a file that grows while it is read
//! is refused too.

use std::io::Read;
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::Path;

/// Why a file could not be read. [`ReadError::message`] phrases it to follow
/// the file's path (`PATH does not exist; ...`).
#[derive(Debug)]
pub enum ReadError {
    /// No such file.
    NotFound,
    /// A symlink that leads back to itself.
    Loop,
    /// A FIFO, device, socket or folder, not a regular file.
    NotRegular(&'static str),
    /// Larger than the limit: `(bytes, limit)`, `bytes` as far as read.
    TooBig(u64, u64),
    /// Any other I/O error.
    Io(std::io::Error),
}

impl ReadError {
    /// The sentence after the path.
    pub fn message(&self) -> String {
        match self {
            ReadError::NotFound => {
                "does not exist; check the path (relative to the lineage file)".into()
            }
            ReadError::Loop => {
                "is a symlink loop (a link that leads back to itself); point it at a real file"
                    .into()
            }
            ReadError::NotRegular(kind) => {
                format!("is {kind}, not a regular file; name a regular file")
            }
            ReadError::TooBig(len, limit) => {
                format!("is {len} bytes, over the {} MiB limit", limit >> 20)
            }
            ReadError::Io(e) => format!("cannot be read: {e}"),
        }
    }
}

impl From<std::io::Error> for ReadError {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::NotFound {
            ReadError::NotFound
        } else if e.raw_os_error() == Some(rustix::io::Errno::LOOP.raw_os_error()) {
            ReadError::Loop
        } else {
            ReadError::Io(e)
        }
    }
}

/// Reads a regular file of at most `limit` bytes.
pub fn read_limited(path: &Path, limit: u64) -> Result<Vec<u8>, ReadError> {
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32)
        .open(path)?;
    let meta = file.metadata()?;
    let kind = meta.file_type();
    if !kind.is_file() {
        let what = if kind.is_fifo() {
            "a FIFO (named pipe)"
        } else if kind.is_char_device() {
            "a character device"
        } else if kind.is_block_device() {
            "a block device"
        } else if kind.is_socket() {
            "a socket"
        } else if kind.is_dir() {
            "a folder"
        } else {
            "a special file"
        };
        return Err(ReadError::NotRegular(what));
    }
    if meta.len() > limit {
        return Err(ReadError::TooBig(meta.len(), limit));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooBig(bytes.len() as u64, limit));
    }
    Ok(bytes)
}

/// [`read_limited`] as UTF-8 text (`None` inside `Ok`: not UTF-8).
pub fn read_text_limited(path: &Path, limit: u64) -> Result<Option<String>, ReadError> {
    Ok(String::from_utf8(read_limited(path, limit)?).ok())
}

/// The largest text file (TOML, JSON weight map) kindred reads.
pub const MAX_TEXT_BYTES: u64 = 16 * 1024 * 1024;

/// Reads a UTF-8 text file within [`MAX_TEXT_BYTES`]; on failure, the
/// sentence to show, starting with `what` ("the weight map is not UTF-8…").
pub fn read_text(path: &Path, what: &str) -> Result<String, String> {
    read_text_within(path, what, MAX_TEXT_BYTES)
}

/// [`read_text`] within `limit` bytes (lineage files have a limit of their
/// own, `config::MAX_LINEAGE_BYTES`).
pub fn read_text_within(path: &Path, what: &str, limit: u64) -> Result<String, String> {
    match read_text_limited(path, limit) {
        Ok(Some(text)) => Ok(text),
        Ok(None) => Err(format!("{what} is not UTF-8 text; save it as UTF-8")),
        Err(e) => Err(format!("{what} {}", e.message())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_fifos_and_loops_are_refused_without_blocking() {
        let dir = tempfile::tempdir().expect("tempdir");
        let fifo = dir.path().join("fifo");
        rustix::fs::mkfifoat(rustix::fs::CWD, &fifo, rustix::fs::Mode::RWXU).expect("mkfifo");
        let e = read_limited(&fifo, 100).expect_err("a FIFO");
        assert!(e.message().contains("FIFO"), "{}", e.message());
        let e = read_limited(Path::new("/dev/zero"), 100).expect_err("a device");
        assert!(e.message().contains("character device"), "{}", e.message());
        let link = dir.path().join("loop");
        std::os::unix::fs::symlink(&link, &link).expect("ln");
        let e = read_limited(&link, 100).expect_err("a loop");
        assert!(e.message().contains("symlink loop"), "{}", e.message());
        let big = dir.path().join("big");
        std::fs::write(&big, [0u8; 101]).expect("write");
        assert!(matches!(
            read_limited(&big, 100),
            Err(ReadError::TooBig(101, 100))
        ));
        assert_eq!(read_limited(&big, 101).expect("fits").len(), 101);
    }
}
