//! Arbitrary bytes as what a client sends `kindred view --serve`, through
//! the server's own pure request parsing (`kindred::viewer::serve`):
//! `scan_head` (where the head ends, or which limit it breaks),
//! `parse_request`, `allowed_host` and `request_path`.
//!
//! What the server relies on must hold: a head is never longer than
//! `MAX_HEAD`, a shorter prefix of a whole head is not whole, and a path
//! that is accepted has only plain components (no `..`, no `/`, no NUL).
#![no_main]

use kindred::viewer::serve::{
    Head, MAX_HEAD, allowed_host, parse_request, request_path, scan_head,
};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let head = match scan_head(data) {
        Head::Complete(n) => {
            assert!(n <= MAX_HEAD && n <= data.len());
            assert_eq!(scan_head(&data[..n]), Head::Complete(n));
            if n > 1 {
                assert!(!matches!(scan_head(&data[..n - 1]), Head::Complete(_)));
            }
            &data[..n]
        }
        Head::Incomplete => {
            assert!(data.len() <= MAX_HEAD);
            data
        }
        Head::Refused(_) => return,
    };
    let Ok(request) = parse_request(head) else {
        return;
    };
    assert!(request.target.starts_with('/'));
    if let Some(host) = &request.host {
        let _ = allowed_host(host, 8765);
        let _ = allowed_host(host, 80);
    }
    if let Some(parts) = request_path(&request.target) {
        for p in parts {
            assert!(!p.is_empty() && p != "." && p != "..", "{p:?}");
            assert!(!p.contains('/') && !p.contains('\0'), "{p:?}");
        }
    }
});
