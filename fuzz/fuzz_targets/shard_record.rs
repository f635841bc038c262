//! Arbitrary bytes as a shard record (`.kindred-shard.json`), through
//! `kindred::shard::parse_record`, the pure check `kindred merge` applies to
//! every record before it looks at a file.
//!
//! A record that passes must keep what the merge relies on: `shard < of`
//! within the bound, every listed file a GLB directly inside `individuals/`
//! or `pack/` (never absolute, never `..`, never a shared file), each once,
//! every shared file once; and it must survive a write and a re-read.
#![no_main]

use std::collections::HashSet;

use kindred::shard::{MAX_SHARDS, parse_record};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(record) = parse_record(text) else {
        return;
    };
    assert!(record.of >= 1 && record.of <= MAX_SHARDS as u64);
    assert!(record.shard < record.of);
    let mut seen = HashSet::new();
    for e in &record.files {
        let (folder, name) = e.path.split_once('/').expect("a folder and a name");
        assert!(folder == "individuals" || folder == "pack", "{}", e.path);
        assert!(!name.contains('/') && !name.starts_with('.'), "{}", e.path);
        assert!(name.ends_with(".glb"), "{}", e.path);
        assert!(seen.insert(&e.path), "listed twice: {}", e.path);
        assert_eq!(e.blake3.len(), 64);
    }
    assert_eq!(record.shared.len(), 3);
    let again = serde_json::to_string(&record).expect("a record serialises");
    assert_eq!(parse_record(&again).as_ref(), Ok(&record));
});
