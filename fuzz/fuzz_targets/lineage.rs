//! Arbitrary bytes as a lineage file and as a genome file.
//!
//! The lineage is loaded with `load_str` from a path in a private temp folder,
//! so relative paths it names resolve (and are confined) there. A lineage that
//! loads and is small is also bred and laid out.
#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;

fn anchor() -> &'static PathBuf {
    static ANCHOR: OnceLock<PathBuf> = OnceLock::new();
    ANCHOR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("kindred-fuzz-{}", std::process::id()));
        let _ = std::fs::create_dir_all(&dir);
        dir.join("lineage.toml")
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = kindred::config::parse_genome(std::path::Path::new("genome.toml"), text);
    if let Ok(lineage) = kindred::config::load_str(anchor(), text) {
        let persons = lineage.pedigree.persons.len();
        if persons <= 64 && lineage.meioses_per_parent <= 64 {
            let family = lineage.breed();
            assert_eq!(family.genotypes.len(), persons);
            let layout = kindred::layout::layout(&lineage.pedigree);
            assert_eq!(layout.len(), persons);
        }
    }
});
