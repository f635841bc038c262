//! Stable seeds: every random stream is named, not positioned.
//!
//! A stream's seed is a hash of the lineage seed and a list of names (say
//! `["child", "ada"]`). The hash is FNV-1a over the names, each followed by a
//! separator byte, mixed with SplitMix64: fixed here, so the same inputs give
//! the same numbers on every machine and with every Rust version.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// FNV-1a 64 as a [`std::hash::Hasher`]: unlike std's `DefaultHasher`, its
/// output is fixed by its definition, so fingerprints stored in an output
/// folder mean the same with every Rust version (on 64-bit little-endian
/// machines, as `Hash` feeds integers in native byte order).
#[derive(Clone, Copy, Debug)]
pub struct StableHasher(u64);

impl Default for StableHasher {
    fn default() -> Self {
        StableHasher(FNV_OFFSET)
    }
}

impl std::hash::Hasher for StableHasher {
    fn finish(&self) -> u64 {
        splitmix64(self.0)
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(FNV_PRIME);
        }
    }
}

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// The RNG used for every draw: portable and reproducible across platforms.
pub type KindredRng = ChaCha8Rng;

/// The seed of the stream named `parts` under the lineage `seed`.
pub fn derive(seed: u64, parts: &[&str]) -> u64 {
    let mut hash = FNV_OFFSET ^ splitmix64(seed);
    for part in parts {
        for &byte in part.as_bytes().iter().chain(&[0xff]) {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(FNV_PRIME);
        }
    }
    splitmix64(hash)
}

/// The RNG of the stream named `parts` under the lineage `seed`.
pub fn rng_for(seed: u64, parts: &[&str]) -> KindredRng {
    KindredRng::seed_from_u64(derive(seed, parts))
}

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_not_concatenation_define_the_stream() {
        assert_ne!(derive(1, &["ab", "c"]), derive(1, &["a", "bc"]));
        assert_ne!(derive(1, &["a"]), derive(2, &["a"]));
        assert_eq!(derive(7, &["child", "ada"]), derive(7, &["child", "ada"]));
    }

    #[test]
    fn derivation_is_frozen() {
        // Every lineage's output depends on this value: changing the
        // derivation changes everyone, so this test must fail first.
        assert_eq!(derive(42, &["child", "ada"]), 0x3a5a_915e_5b5a_df82);
    }
}
