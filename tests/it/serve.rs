//! `kindred view --serve` against hostile clients, on 127.0.0.1 only, every
//! loop bounded in count and every wait bounded by a client timeout (no
//! assertion on how long anything took): symlinks out of the folder are not
//! followed, a foreign `Host` is refused (DNS rebinding), a request line or
//! head over its limit gets 414 or 431, idle connections are closed by the
//! server's timeout, connections beyond the pool and its queue get 503, a
//! server out of file descriptors waits and recovers, and none of it stops
//! the server answering a plain request afterwards.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Stdio};
use std::sync::OnceLock;
use std::time::Duration;

use crate::support::{kindred, kindred_command};

/// The longest a test client waits for any one read or write.
const CLIENT_TIMEOUT: Duration = Duration::from_secs(60);

fn path(p: &Path) -> &str {
    p.to_str().expect("utf-8 temp path")
}

/// The small corpus lineage run once, with its viewer written.
fn output() -> &'static Path {
    static OUT: OnceLock<(tempfile::TempDir, PathBuf)> = OnceLock::new();
    &OUT.get_or_init(|| {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("good");
        let r = kindred(&["run", "tests/corpus/good.toml", "-q", "--out", path(&out)]);
        assert_eq!(r.code, 0, "kindred run: {}", r.stderr);
        (dir, out)
    })
    .1
}

/// A running `kindred view --serve` on a copy of the output, killed when dropped.
struct Server {
    child: Child,
    address: String,
    dir: tempfile::TempDir,
}

impl Server {
    /// Serves a copy of the output, with the server's timeout in ms.
    fn start(timeout_ms: u64) -> Server {
        Server::start_limited(timeout_ms, None)
    }

    /// [`Server::start`] under `ulimit -n FDS`, if given.
    fn start_limited(timeout_ms: u64, fds: Option<u32>) -> Server {
        let dir = tempfile::tempdir().expect("tempdir");
        let status = std::process::Command::new("cp")
            .arg("-a")
            .arg(output())
            .arg(dir.path())
            .status()
            .expect("cp");
        assert!(status.success());
        let out = dir.path().join("good");
        let timeout = timeout_ms.to_string();
        let mut command = match fds {
            None => kindred_command(),
            Some(n) => {
                let mut sh = std::process::Command::new("sh");
                sh.arg("-c")
                    .arg(format!("ulimit -n {n} && exec \"$0\" \"$@\""))
                    .arg(env!("CARGO_BIN_EXE_kindred"))
                    .current_dir(crate::support::root());
                sh
            }
        };
        let mut child = command
            .args(["view", path(&out), "--serve", "--port", "0"])
            .args(["--serve-timeout-ms", &timeout])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn");
        let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
        let address = loop {
            let line = lines
                .next()
                .expect("the server says where it serves")
                .expect("utf-8");
            if let Some(rest) = line.strip_prefix("serving http://") {
                break rest.split('/').next().expect("address").to_string();
            }
        };
        assert!(address.starts_with("127.0.0.1:"), "{address}");
        Server {
            child,
            address,
            dir,
        }
    }

    /// The served folder.
    fn out(&self) -> PathBuf {
        self.dir.path().join("good")
    }

    /// A connection with the client's timeouts.
    fn connect(&self) -> TcpStream {
        let stream = TcpStream::connect(&self.address).expect("connect");
        stream
            .set_read_timeout(Some(CLIENT_TIMEOUT))
            .expect("timeout");
        stream
            .set_write_timeout(Some(CLIENT_TIMEOUT))
            .expect("timeout");
        stream
    }

    /// Sends `request` whole and reads the answer to its end: (status line, body).
    fn send(&self, request: &[u8]) -> (String, Vec<u8>) {
        let mut stream = self.connect();
        stream.write_all(request).expect("send");
        answer(&mut stream)
    }

    /// GET `target` with this server's own `Host`.
    fn get(&self, target: &str) -> (String, Vec<u8>) {
        let request = format!("GET {target} HTTP/1.1\r\nHost: {}\r\n\r\n", self.address);
        self.send(request.as_bytes())
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Reads an answer to its end: (status line, body).
fn answer(stream: &mut TcpStream) -> (String, Vec<u8>) {
    let mut bytes = Vec::new();
    stream.read_to_end(&mut bytes).expect("read the answer");
    let split = bytes
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .unwrap_or_else(|| panic!("no head in {:?}", String::from_utf8_lossy(&bytes)));
    let head = String::from_utf8_lossy(&bytes[..split]).into_owned();
    let status = head.lines().next().unwrap_or_default().to_string();
    (status, bytes[split + 4..].to_vec())
}

#[test]
fn serve_answers_its_own_files_by_every_loopback_name() {
    let server = Server::start(10_000);
    let (status, body) = server.get("/");
    assert_eq!(status, "HTTP/1.1 200 OK");
    assert!(String::from_utf8_lossy(&body).contains("<svg"));
    let glb = std::fs::read(server.out().join("individuals/cain.glb")).expect("glb");
    let (status, body) = server.get("/individuals/cain.glb");
    assert_eq!(status, "HTTP/1.1 200 OK");
    assert!(body == glb, "the GLB whole, streamed");
    let port = server.address.split(':').nth(1).expect("port");
    for host in [format!("localhost:{port}"), format!("[::1]:{port}")] {
        let request = format!("GET / HTTP/1.1\r\nHost: {host}\r\n\r\n");
        assert_eq!(
            server.send(request.as_bytes()).0,
            "HTTP/1.1 200 OK",
            "{host}"
        );
    }
    let request = format!(
        "HEAD /individuals/cain.glb HTTP/1.1\r\nHost: {}\r\n\r\n",
        server.address
    );
    let (status, body) = server.send(request.as_bytes());
    assert_eq!(status, "HTTP/1.1 200 OK");
    assert!(body.is_empty());
}

#[test]
fn serve_does_not_follow_symlinks_out_of_its_folder() {
    let server = Server::start(10_000);
    let outside = server.dir.path().join("outside");
    std::fs::create_dir(&outside).expect("mkdir");
    std::fs::write(outside.join("secret.txt"), "secret").expect("write");
    let out = server.out();
    std::os::unix::fs::symlink(outside.join("secret.txt"), out.join("file-link.txt"))
        .expect("symlink");
    std::os::unix::fs::symlink(&outside, out.join("folder-link")).expect("symlink");
    std::os::unix::fs::symlink("/etc/passwd", out.join("passwd")).expect("symlink");
    // A link that stays inside is served.
    std::os::unix::fs::symlink("individuals/cain.glb", out.join("alias.glb")).expect("symlink");
    for target in [
        "/file-link.txt",
        "/folder-link/secret.txt",
        "/folder-link/",
        "/folder-link",
        "/passwd",
    ] {
        let (status, body) = server.get(target);
        assert!(
            status == "HTTP/1.1 403 Forbidden" || status == "HTTP/1.1 404 Not Found",
            "{target}: {status}"
        );
        let body = String::from_utf8_lossy(&body);
        assert!(
            !body.contains("secret") && !body.contains("root:"),
            "{target}: {body}"
        );
    }
    let (status, body) = server.get("/alias.glb");
    assert_eq!(status, "HTTP/1.1 200 OK");
    assert!(body == std::fs::read(out.join("individuals/cain.glb")).expect("glb"));
}

#[test]
fn serve_refuses_a_foreign_host() {
    let server = Server::start(10_000);
    let port = server.address.split(':').nth(1).expect("port");
    for host in [
        format!("Host: evil.example:{port}\r\n"),
        "Host: evil.example\r\n".to_string(),
        format!(
            "Host: localhost:{}\r\n",
            port.parse::<u16>().expect("port") ^ 1
        ),
        format!("Host: 127.0.0.2:{port}\r\n"),
        String::new(),
    ] {
        let request = format!("GET /index.html HTTP/1.1\r\n{host}\r\n");
        let (status, body) = server.send(request.as_bytes());
        assert_eq!(status, "HTTP/1.1 403 Forbidden", "{host:?}");
        assert!(!String::from_utf8_lossy(&body).contains("<svg"));
    }
}

#[test]
fn serve_refuses_a_long_request_line_and_large_headers() {
    let server = Server::start(10_000);
    let mut long = b"GET /".to_vec();
    long.resize(100 * 1024, b'a');
    long.extend_from_slice(b" HTTP/1.1\r\n\r\n");
    assert_eq!(server.send(&long).0, "HTTP/1.1 414 URI Too Long");
    // A request line without an end, as long.
    assert_eq!(
        server.send(&vec![b'G'; 100 * 1024]).0,
        "HTTP/1.1 414 URI Too Long"
    );
    let big = format!(
        "GET / HTTP/1.1\r\nHost: {}\r\nX-Big: {}\r\n\r\n",
        server.address,
        "b".repeat(64 * 1024)
    );
    assert_eq!(
        server.send(big.as_bytes()).0,
        "HTTP/1.1 431 Request Header Fields Too Large"
    );
    let many = format!(
        "GET / HTTP/1.1\r\nHost: {}\r\n{}\r\n",
        server.address,
        "X-A: b\r\n".repeat(500)
    );
    assert_eq!(
        server.send(many.as_bytes()).0,
        "HTTP/1.1 431 Request Header Fields Too Large"
    );
    assert_eq!(server.get("/").0, "HTTP/1.1 200 OK");
}

#[test]
fn serve_closes_idle_connections() {
    let server = Server::start(300);
    // Nothing sent: closed without an answer.
    let mut idle = server.connect();
    let mut bytes = Vec::new();
    idle.read_to_end(&mut bytes).expect("closed, not timed out");
    assert!(bytes.is_empty(), "{:?}", String::from_utf8_lossy(&bytes));
    // A head begun and never finished: 408, then closed.
    let mut slow = server.connect();
    slow.write_all(b"GET / HTTP/1.1\r\nHost: ").expect("send");
    assert_eq!(answer(&mut slow).0, "HTTP/1.1 408 Request Timeout");
    assert_eq!(server.get("/").0, "HTTP/1.1 200 OK");
}

#[test]
fn many_idle_connections_do_not_stop_the_server() {
    let server = Server::start(300);
    let idle: Vec<TcpStream> = (0..40).map(|_| server.connect()).collect();
    // Still held open by the client; the server times them out and serves on.
    assert_eq!(server.get("/").0, "HTTP/1.1 200 OK");
    drop(idle);
}

#[test]
fn connections_beyond_the_pool_and_its_queue_get_503() {
    // The idle connections hold every worker and fill the queue until the
    // server's timeout closes them.
    let server = Server::start(5_000);
    let idle: Vec<TcpStream> = (0..100).map(|_| server.connect()).collect();
    // Each read in a thread of its own: the 503s arrive at once, the others
    // end when the server times them out (whichever connections the pool
    // took first).
    let readers: Vec<_> = idle
        .into_iter()
        .map(|mut stream| {
            std::thread::spawn(move || {
                let mut bytes = Vec::new();
                let _ = stream.read_to_end(&mut bytes);
                bytes
            })
        })
        .collect();
    let answers: Vec<Vec<u8>> = readers
        .into_iter()
        .map(|r| r.join().expect("reader"))
        .collect();
    // The 16 workers and the queue of 64 hold at most 80 at a time.
    let refused = answers
        .iter()
        .filter(|a| a.starts_with(b"HTTP/1.1 503 Service Unavailable"))
        .count();
    assert!(refused > 0, "no connection beyond the queue got 503");
    assert!(
        answers
            .iter()
            .all(|a| a.is_empty() || a.starts_with(b"HTTP/1.1 503")),
        "an idle connection got something else than 503 or a close"
    );
    assert_eq!(server.get("/").0, "HTTP/1.1 200 OK");
}

#[test]
fn serve_survives_running_out_of_file_descriptors() {
    // 40 descriptors: the 100 connections make every accept fail (EMFILE)
    // until the clients go; the server waits between accepts and serves on.
    let server = Server::start_limited(10_000, Some(40));
    let idle: Vec<TcpStream> = (0..100).map(|_| server.connect()).collect();
    // Descriptors it inherited above the limit count too, hence "at least".
    let fds = || {
        std::fs::read_dir(format!("/proc/{}/fd", server.child.id()))
            .map(|d| d.count())
            .unwrap_or(0)
    };
    let full = (0..200).any(|_| {
        std::thread::sleep(Duration::from_millis(50));
        fds() >= 40
    });
    assert!(full, "the server never ran out of descriptors ({})", fds());
    drop(idle);
    assert_eq!(server.get("/").0, "HTTP/1.1 200 OK");
}
