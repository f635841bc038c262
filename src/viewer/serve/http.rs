//! The server's request parsing, pure (no sockets), so the fuzz target
//! `http` runs exactly what the server runs: finding the end of a request
//! head within the limits, the request line and headers, the `Host` check
//! and the request path.

use std::path::{Component, Path};

/// The longest request line read (method, target, version): 8 KiB.
pub const MAX_REQUEST_LINE: usize = 8 * 1024;
/// The largest request head read (request line and headers): 16 KiB.
pub const MAX_HEAD: usize = 16 * 1024;
/// The most header lines in a request head.
pub const MAX_HEADERS: usize = 100;

/// A request the server refuses, as its HTTP status.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refusal {
    /// 400: not an HTTP/1.x request head kindred understands.
    BadRequest,
    /// 403: a `Host` that is not this server's, or a path leading out of the folder.
    Forbidden,
    /// 404: no such regular file in the folder.
    NotFound,
    /// 405: a method other than GET and HEAD.
    MethodNotAllowed,
    /// 408: the head did not arrive in time.
    Timeout,
    /// 414: the request line is longer than [`MAX_REQUEST_LINE`].
    UriTooLong,
    /// 431: the head is larger than [`MAX_HEAD`] or has more than [`MAX_HEADERS`] headers.
    HeadersTooLarge,
    /// 503: every worker is busy and the queue is full.
    Unavailable,
    /// 505: not HTTP/1.0 or HTTP/1.1.
    VersionNotSupported,
}

impl Refusal {
    /// The status line's code and reason.
    pub fn status(self) -> (u16, &'static str) {
        match self {
            Refusal::BadRequest => (400, "Bad Request"),
            Refusal::Forbidden => (403, "Forbidden"),
            Refusal::NotFound => (404, "Not Found"),
            Refusal::MethodNotAllowed => (405, "Method Not Allowed"),
            Refusal::Timeout => (408, "Request Timeout"),
            Refusal::UriTooLong => (414, "URI Too Long"),
            Refusal::HeadersTooLarge => (431, "Request Header Fields Too Large"),
            Refusal::Unavailable => (503, "Service Unavailable"),
            Refusal::VersionNotSupported => (505, "HTTP Version Not Supported"),
        }
    }
}

/// How far the bytes read so far make a request head.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Head {
    /// Not yet a whole head, and within the limits: read on.
    Incomplete,
    /// A whole head: its first `n` bytes, up to and including the blank line.
    Complete(usize),
    /// A refusal: the request line or the head is over its limit.
    Refused(Refusal),
}

/// Where the bytes read so far stand: a whole head, more to read, or over a
/// limit (checked on the bytes read, so a client never makes the server
/// read more than [`MAX_HEAD`] bytes).
pub fn scan_head(bytes: &[u8]) -> Head {
    let line_end = bytes.iter().position(|&b| b == b'\n');
    match line_end {
        Some(i) if i > MAX_REQUEST_LINE => return Head::Refused(Refusal::UriTooLong),
        None if bytes.len() > MAX_REQUEST_LINE => return Head::Refused(Refusal::UriTooLong),
        None => return Head::Incomplete,
        Some(_) => {}
    }
    let mut lines = 0;
    let mut start = 0;
    for (i, &b) in bytes.iter().enumerate() {
        if b != b'\n' {
            continue;
        }
        let line = &bytes[start..i];
        if line.is_empty() || line == b"\r" {
            if start == 0 {
                // A blank line before the request line: not a request.
                return Head::Refused(Refusal::BadRequest);
            }
            return if i + 1 > MAX_HEAD {
                Head::Refused(Refusal::HeadersTooLarge)
            } else {
                Head::Complete(i + 1)
            };
        }
        lines += 1;
        if lines > MAX_HEADERS + 1 {
            return Head::Refused(Refusal::HeadersTooLarge);
        }
        start = i + 1;
    }
    if bytes.len() > MAX_HEAD {
        Head::Refused(Refusal::HeadersTooLarge)
    } else {
        Head::Incomplete
    }
}

/// The methods the server answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The headers and the file.
    Get,
    /// The headers only.
    Head,
}

/// A request head the server understands.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Request {
    /// GET or HEAD.
    pub method: Method,
    /// The request target as sent (`/individuals/a%20b.glb?x=1`).
    pub target: String,
    /// The `Host` header, if there was one.
    pub host: Option<String>,
}

/// Parses a whole request head (as [`scan_head`] delimits it): an
/// origin-form target, HTTP/1.0 or 1.1, well-formed headers with at most one
/// `Host`.
pub fn parse_request(head: &[u8]) -> std::result::Result<Request, Refusal> {
    let text = std::str::from_utf8(head).map_err(|_| Refusal::BadRequest)?;
    let mut lines = text.split('\n').map(|l| l.strip_suffix('\r').unwrap_or(l));
    let line = lines.next().ok_or(Refusal::BadRequest)?;
    let mut parts = line.split(' ');
    let (Some(method), Some(target), Some(version), None) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return Err(Refusal::BadRequest);
    };
    if !version.starts_with("HTTP/") {
        return Err(Refusal::BadRequest);
    }
    if version != "HTTP/1.1" && version != "HTTP/1.0" {
        return Err(Refusal::VersionNotSupported);
    }
    if !target.starts_with('/') || target.bytes().any(|b| b.is_ascii_control()) {
        return Err(Refusal::BadRequest);
    }
    let mut host = None;
    for line in lines {
        if line.is_empty() {
            break;
        }
        if line.starts_with([' ', '\t']) {
            // Obsolete line folding (RFC 9112 §5.2).
            return Err(Refusal::BadRequest);
        }
        let (name, value) = line.split_once(':').ok_or(Refusal::BadRequest)?;
        let token = |c: char| c.is_ascii_alphanumeric() || "!#$%&'*+-.^_`|~".contains(c);
        if name.is_empty() || !name.chars().all(token) {
            return Err(Refusal::BadRequest);
        }
        if name.eq_ignore_ascii_case("host") && host.replace(value.trim().to_string()).is_some() {
            return Err(Refusal::BadRequest);
        }
    }
    let method = match method {
        "GET" => Method::Get,
        "HEAD" => Method::Head,
        m if !m.is_empty() && m.chars().all(|c| c.is_ascii_uppercase()) => {
            return Err(Refusal::MethodNotAllowed);
        }
        _ => return Err(Refusal::BadRequest),
    };
    Ok(Request {
        method,
        target: target.to_string(),
        host,
    })
}

/// Whether a `Host` header names this server: `localhost`, `127.0.0.1` or
/// `[::1]` (any case) with the bound `port`, or without one when the port is
/// 80 (as browsers send it).
pub fn allowed_host(host: &str, port: u16) -> bool {
    let (name, given) = match host.rsplit_once(':') {
        Some((name, p)) if !name.is_empty() && !p.contains(']') => (name, Some(p)),
        _ => (host, None),
    };
    let loopback = ["localhost", "127.0.0.1", "[::1]"]
        .iter()
        .any(|n| name.eq_ignore_ascii_case(n));
    let port_ok = match given {
        Some(p) => p.parse::<u16>().ok() == Some(port) && !p.starts_with(['+', '0']),
        None => port == 80,
    };
    loopback && port_ok
}

/// The path a request target names inside the served folder, as its
/// decoded components (empty for the folder itself); `None` for a target
/// that would leave it (`..`, an absolute part, a NUL) or is not UTF-8 once
/// decoded.
pub fn request_path(target: &str) -> Option<Vec<String>> {
    let path = target.split(['?', '#']).next().unwrap_or("/");
    let decoded = percent_decode(path)?;
    if decoded.contains('\0') {
        return None;
    }
    let mut parts = Vec::new();
    for c in Path::new(decoded.trim_start_matches('/')).components() {
        match c {
            Component::Normal(part) => parts.push(part.to_str()?.to_string()),
            Component::CurDir => {}
            _ => return None,
        }
    }
    Some(parts)
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}
