//! A small localhost file server for `kindred view --serve`: GET and HEAD of
//! the regular files inside the output folder, nothing else, on 127.0.0.1
//! only, built on `std::net` alone.
//!
//! What a local page server must refuse, and how:
//!
//! - **Files outside the folder.** A request's path is decoded and may not
//!   climb (`..`, absolute parts); the file it names is then resolved
//!   (symlinks followed) and served only if its canonical path lies inside
//!   the canonical output folder and it is a regular file, read from the
//!   handle opened on that canonical path (403 for a path that leads out, 404
//!   for one that does not exist or is not a regular file).
//! - **Other sites' pages** (DNS rebinding: a page of `evil.example` whose
//!   name is made to resolve to 127.0.0.1). Its requests carry its own name
//!   in `Host`, so only `localhost`, `127.0.0.1` and `[::1]` with the bound
//!   port are answered (without a port only when the port is 80); any
//!   other `Host` gets 403.
//! - **Clients that hold on.** [`Limits::workers`] threads answer
//!   connections taken from a queue of at most [`Limits::queue`]; a
//!   connection beyond that is answered 503 at once and closed. A request
//!   head must arrive within [`Limits::timeout`] of the connection's accept
//!   (else it is closed, with 408 if it had begun), and every write to the
//!   client must progress within it.
//! - **Heads too large.** A request line over [`MAX_REQUEST_LINE`] bytes
//!   gets 414 and a head over [`MAX_HEAD`] bytes (or [`MAX_HEADERS`] header
//!   lines) 431, read no further than the limit.
//! - **Large files.** A response is streamed from the file in
//!   [`CHUNK`]-byte chunks, never held whole in memory.
//! - **Running out of descriptors.** An accept that fails (`EMFILE` …) is
//!   retried after [`ACCEPT_BACKOFF`], not in a busy loop.
//!
//! The parsing of a request head ([`scan_head`], [`parse_request`],
//! [`allowed_host`], [`request_path`]) is pure, shared by the server and the
//! `http` fuzz target.

use std::fs::File;
use std::io::{Read, Write};
use std::net::{Shutdown, TcpListener, TcpStream};
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

mod http;

pub use http::*;

use crate::error::{Error, Result};

/// The size of the chunks a file is streamed in.
pub const CHUNK: usize = 64 * 1024;
/// The pause after a failed accept (out of file descriptors, say).
pub const ACCEPT_BACKOFF: Duration = Duration::from_millis(50);
/// The most bytes of a refused request read (and dropped) after the refusal
/// is sent, so that closing the connection does not reset it before the
/// client has read the answer.
const DRAIN_BYTES: usize = 1 << 20;
/// The longest time spent reading what a refused client still sends.
const DRAIN_TIME: Duration = Duration::from_secs(1);

/// How many clients the server serves at once and how long it waits for them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Worker threads, each answering one connection at a time.
    pub workers: usize,
    /// Connections accepted but waiting for a worker; beyond it, 503.
    pub queue: usize,
    /// How long a request head may take to arrive from the accept, and a
    /// write to the client to progress.
    pub timeout: Duration,
}

impl Default for Limits {
    /// 16 workers, 64 queued connections, 10 s.
    fn default() -> Self {
        Limits {
            workers: 16,
            queue: 64,
            timeout: Duration::from_secs(10),
        }
    }
}

/// The regular file inside the canonical folder `root` that a request path
/// names (a folder's `index.html`), opened; 403 for one whose canonical path
/// leaves `root` (through a symlink), 404 for one that does not exist or is
/// not a regular file.
fn open_inside(root: &Path, parts: &[String]) -> std::result::Result<(File, PathBuf), Refusal> {
    let mut path = root.to_path_buf();
    path.extend(parts);
    let mut real = std::fs::canonicalize(&path).map_err(|_| Refusal::NotFound)?;
    if !real.starts_with(root) {
        return Err(Refusal::Forbidden);
    }
    if real.is_dir() {
        real = std::fs::canonicalize(real.join("index.html")).map_err(|_| Refusal::NotFound)?;
        if !real.starts_with(root) {
            return Err(Refusal::Forbidden);
        }
    }
    // The canonical path has no symlink left: refuse one swapped in since.
    let flags = rustix::fs::OFlags::NOFOLLOW | rustix::fs::OFlags::NONBLOCK;
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(flags.bits() as i32)
        .open(&real)
        .map_err(|_| Refusal::NotFound)?;
    match file.metadata() {
        Ok(m) if m.is_file() => Ok((file, real)),
        _ => Err(Refusal::NotFound),
    }
}

/// What every worker shares.
struct Site {
    /// The canonical output folder.
    root: PathBuf,
    /// The bound port (for the `Host` check).
    port: u16,
    limits: Limits,
}

/// Serves `root` on `127.0.0.1:port` (0: any free port) with the default
/// [`Limits`] until the process ends; `ready` is told the address first.
pub fn serve(root: &Path, port: u16, ready: &mut dyn FnMut(&str)) -> Result<()> {
    serve_with(root, port, Limits::default(), ready)
}

/// [`serve`] with the given limits.
pub fn serve_with(
    root: &Path,
    port: u16,
    limits: Limits,
    ready: &mut dyn FnMut(&str),
) -> Result<()> {
    let root = std::fs::canonicalize(root).map_err(|e| Error::io("read", root, e))?;
    let listener = TcpListener::bind(("127.0.0.1", port))
        .map_err(|e| Error::System(format!("cannot listen on 127.0.0.1:{port}: {e}")))?;
    let address = listener
        .local_addr()
        .map_err(|e| Error::System(format!("cannot read the server's address: {e}")))?;
    let site = Arc::new(Site {
        root,
        port: address.port(),
        limits,
    });
    let (queue, waiting) = sync_channel::<(TcpStream, Instant)>(limits.queue);
    let waiting = Arc::new(Mutex::new(waiting));
    let mut workers = 0;
    for k in 0..limits.workers.max(1) {
        let (site, waiting) = (Arc::clone(&site), Arc::clone(&waiting));
        let spawned = std::thread::Builder::new()
            .name(format!("kindred-serve-{k}"))
            .spawn(move || work(&site, &waiting));
        if spawned.is_ok() {
            workers += 1;
        }
    }
    if workers == 0 {
        return Err(Error::System(
            "cannot start the server's worker threads; free some (ulimit -u) and try again".into(),
        ));
    }
    ready(&format!("http://{address}/"));
    accept(&listener, &queue, limits.timeout)
}

/// The accept loop: every connection to the queue, or answered 503 when it
/// is full; a failed accept waits [`ACCEPT_BACKOFF`].
fn accept(
    listener: &TcpListener,
    queue: &SyncSender<(TcpStream, Instant)>,
    timeout: Duration,
) -> Result<()> {
    loop {
        let stream = match listener.accept() {
            Ok((stream, _)) => stream,
            Err(_) => {
                std::thread::sleep(ACCEPT_BACKOFF);
                continue;
            }
        };
        let _ = stream.set_write_timeout(Some(timeout));
        let _ = stream.set_read_timeout(Some(timeout));
        match queue.try_send((stream, Instant::now())) {
            Ok(()) => {}
            Err(TrySendError::Full((mut stream, _))) => {
                // A short write into an empty socket buffer: never blocks long.
                let _ = stream.set_write_timeout(Some(Duration::from_millis(100)));
                let _ = say(&mut stream, Refusal::Unavailable);
            }
            Err(TrySendError::Disconnected(_)) => {
                return Err(Error::System(
                    "the server's worker threads stopped; start it again".into(),
                ));
            }
        }
    }
}

/// A worker: answers the queued connections one at a time.
fn work(site: &Site, waiting: &Mutex<Receiver<(TcpStream, Instant)>>) {
    loop {
        let next = match waiting.lock() {
            Ok(queue) => queue.recv(),
            Err(_) => return,
        };
        let Ok((stream, accepted)) = next else {
            return;
        };
        let _ = answer(site, stream, accepted + site.limits.timeout);
    }
}

/// Reads a request head within `deadline` and the limits.
fn read_head(
    stream: &mut TcpStream,
    deadline: Instant,
) -> std::io::Result<std::result::Result<Vec<u8>, (Refusal, bool)>> {
    let mut bytes = Vec::with_capacity(1024);
    let mut chunk = [0u8; 4096];
    loop {
        match scan_head(&bytes) {
            Head::Complete(n) => {
                bytes.truncate(n);
                return Ok(Ok(bytes));
            }
            Head::Refused(r) => return Ok(Err((r, true))),
            Head::Incomplete => {}
        }
        // A connection that waited in the queue past its deadline still
        // gets a moment for what it has already sent.
        let left = deadline
            .saturating_duration_since(Instant::now())
            .max(Duration::from_millis(10));
        stream.set_read_timeout(Some(left))?;
        let room = (MAX_HEAD + 1 - bytes.len().min(MAX_HEAD)).min(chunk.len());
        match stream.read(&mut chunk[..room]) {
            Ok(0) => return Ok(Err((Refusal::BadRequest, false))),
            Ok(n) => bytes.extend_from_slice(&chunk[..n]),
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) =>
            {
                // Idle (nothing sent): just closed; a head begun: 408.
                return Ok(Err((Refusal::Timeout, !bytes.is_empty())));
            }
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
        if Instant::now() >= deadline && !matches!(scan_head(&bytes), Head::Complete(_)) {
            return Ok(Err((Refusal::Timeout, true)));
        }
    }
}

/// Answers one connection: one request, then the connection is closed.
fn answer(site: &Site, mut stream: TcpStream, deadline: Instant) -> std::io::Result<()> {
    let head = match read_head(&mut stream, deadline)? {
        Ok(head) => head,
        Err((refusal, say)) => {
            if say {
                refuse(&mut stream, refusal)?;
            }
            return Ok(());
        }
    };
    let request = match parse_request(&head) {
        Ok(r) => r,
        Err(refusal) => return refuse(&mut stream, refusal),
    };
    if !request
        .host
        .as_deref()
        .is_some_and(|h| allowed_host(h, site.port))
    {
        return refuse(&mut stream, Refusal::Forbidden);
    }
    let Some(parts) = request_path(&request.target) else {
        return refuse(&mut stream, Refusal::NotFound);
    };
    let (file, path) = match open_inside(&site.root, &parts) {
        Ok(found) => found,
        Err(refusal) => return refuse(&mut stream, refusal),
    };
    let len = file.metadata()?.len();
    write!(
        stream,
        "HTTP/1.1 200 OK\r\nContent-Type: {}\r\nContent-Length: {len}\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
        content_type(&path),
    )?;
    if request.method == Method::Get {
        // At most the length announced, in chunks (a file that grows is cut).
        let mut from = file.take(len);
        let mut buffer = vec![0u8; CHUNK];
        loop {
            let n = from.read(&mut buffer)?;
            if n == 0 {
                break;
            }
            stream.write_all(&buffer[..n])?;
        }
    }
    stream.flush()
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("json") => "application/json",
        Some("glb") => "model/gltf-binary",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        _ => "application/octet-stream",
    }
}

/// Sends a refusal and closes the connection.
fn refuse(stream: &mut TcpStream, refusal: Refusal) -> std::io::Result<()> {
    say(stream, refusal)?;
    // What the client still sends is read (and dropped), within limits, so
    // that the close does not reset the connection before the client has
    // read the answer.
    let until = Instant::now() + DRAIN_TIME;
    let mut drained = 0;
    let mut chunk = [0u8; 4096];
    while drained < DRAIN_BYTES {
        let left = until.saturating_duration_since(Instant::now());
        if left.is_zero() || stream.set_read_timeout(Some(left)).is_err() {
            break;
        }
        match stream.read(&mut chunk) {
            Ok(0) | Err(_) => break,
            Ok(n) => drained += n,
        }
    }
    Ok(())
}

/// Writes a refusal's response and shuts the connection's sending side.
fn say(stream: &mut TcpStream, refusal: Refusal) -> std::io::Result<()> {
    let (code, reason) = refusal.status();
    let body = format!("{code} {reason}\n");
    write!(
        stream,
        "HTTP/1.1 {code} {reason}\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: {}\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )?;
    stream.flush()?;
    stream.shutdown(Shutdown::Write)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn request_paths_stay_inside_the_folder() {
        assert_eq!(request_path("/"), Some(vec![]));
        assert_eq!(
            request_path("/viewer/a%20b.js?x=1"),
            Some(vec!["viewer".to_string(), "a b.js".to_string()])
        );
        assert_eq!(request_path("/../etc/passwd"), None);
        assert_eq!(request_path("/viewer/%2e%2e/%2e%2e/etc/passwd"), None);
        assert_eq!(request_path("/a%00b"), None);
        assert_eq!(request_path("/%zz"), None);
        assert_eq!(request_path("/%ff"), None);
    }

    #[test]
    fn symlinks_out_of_the_folder_are_refused() {
        let dir = tempfile::tempdir().expect("tempdir");
        let root = dir.path().join("out");
        std::fs::create_dir_all(root.join("viewer")).expect("mkdir");
        std::fs::write(root.join("index.html"), "x").expect("write");
        std::fs::write(dir.path().join("secret"), "s").expect("write");
        std::os::unix::fs::symlink(dir.path().join("secret"), root.join("link")).expect("link");
        std::os::unix::fs::symlink(dir.path(), root.join("up")).expect("link");
        std::os::unix::fs::symlink("index.html", root.join("alias.html")).expect("link");
        let root = std::fs::canonicalize(&root).expect("canonical");
        let open = |p: &[&str]| {
            let parts: Vec<String> = p.iter().map(|s| s.to_string()).collect();
            open_inside(&root, &parts).map(|(_, path)| path)
        };
        assert_eq!(open(&[]), Ok(root.join("index.html")));
        assert_eq!(open(&["alias.html"]), Ok(root.join("index.html")));
        assert_eq!(open(&["link"]), Err(Refusal::Forbidden));
        assert_eq!(open(&["up", "secret"]), Err(Refusal::Forbidden));
        assert_eq!(open(&["up"]), Err(Refusal::Forbidden));
        assert_eq!(open(&["viewer"]), Err(Refusal::NotFound));
        assert_eq!(open(&["missing"]), Err(Refusal::NotFound));
    }

    #[test]
    fn heads_are_bounded() {
        assert_eq!(scan_head(b""), Head::Incomplete);
        assert_eq!(scan_head(b"GET / HTTP/1.1\r\n"), Head::Incomplete);
        let head = b"GET / HTTP/1.1\r\nHost: localhost:8765\r\n\r\nrest";
        assert_eq!(scan_head(head), Head::Complete(head.len() - 4));
        let long = vec![b'a'; MAX_REQUEST_LINE + 1];
        assert_eq!(scan_head(&long), Head::Refused(Refusal::UriTooLong));
        let mut big = b"GET / HTTP/1.1\r\nX: ".to_vec();
        big.resize(MAX_HEAD + 1, b'a');
        assert_eq!(scan_head(&big), Head::Refused(Refusal::HeadersTooLarge));
        let many = format!("GET / HTTP/1.1\r\n{}", "X: y\r\n".repeat(MAX_HEADERS + 1));
        assert_eq!(
            scan_head(many.as_bytes()),
            Head::Refused(Refusal::HeadersTooLarge)
        );
        assert_eq!(scan_head(b"\r\n"), Head::Refused(Refusal::BadRequest));
    }

    #[test]
    fn requests_parse_strictly() {
        let r = parse_request(b"GET /a?b HTTP/1.1\r\nHost: localhost:1\r\nX: y\r\n\r\n");
        assert_eq!(
            r,
            Ok(Request {
                method: Method::Get,
                target: "/a?b".into(),
                host: Some("localhost:1".into())
            })
        );
        let bad = |head: &str| parse_request(head.as_bytes()).err();
        assert_eq!(
            bad("POST / HTTP/1.1\r\n\r\n"),
            Some(Refusal::MethodNotAllowed)
        );
        assert_eq!(
            bad("GET / HTTP/2.0\r\n\r\n"),
            Some(Refusal::VersionNotSupported)
        );
        assert_eq!(bad("GET  / HTTP/1.1\r\n\r\n"), Some(Refusal::BadRequest));
        assert_eq!(
            bad("GET http://x/ HTTP/1.1\r\n\r\n"),
            Some(Refusal::BadRequest)
        );
        assert_eq!(
            bad("GET / HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n"),
            Some(Refusal::BadRequest)
        );
        assert_eq!(
            bad("GET / HTTP/1.1\r\n folded\r\n\r\n"),
            Some(Refusal::BadRequest)
        );
    }

    #[test]
    fn only_loopback_hosts_with_the_port_are_allowed() {
        for ok in [
            "localhost:8765",
            "LOCALHOST:8765",
            "127.0.0.1:8765",
            "[::1]:8765",
        ] {
            assert!(allowed_host(ok, 8765), "{ok}");
        }
        for bad in [
            "evil.example:8765",
            "localhost",
            "localhost:80",
            "localhost:08765",
            "localhost:+8765",
            "127.0.0.2:8765",
            "localhost.:8765",
            "[::1]",
            "::1:8765",
            "",
            ":8765",
        ] {
            assert!(!allowed_host(bad, 8765), "{bad}");
        }
        assert!(allowed_host("localhost", 80));
        assert!(allowed_host("[::1]", 80));
    }
}
