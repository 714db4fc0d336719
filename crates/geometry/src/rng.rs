//! Seed derivation. Every random stream in the project is a ChaCha8 stream whose seed is
//! derived from integers and labels only, so results never depend on thread scheduling,
//! directory order or global state. Seed 0 is a seed like any other.
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// SplitMix64 finaliser: a well-mixed 64-bit hash of one word.
pub fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Derives a child seed from a parent seed and a label (e.g. "scene", "target", a scenario
/// name), stable across platforms and releases.
pub fn derive(parent: u64, label: &str) -> u64 {
    // FNV-1a over the label, then mixed with the parent.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in label.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    mix64(parent ^ mix64(h))
}

/// Derives a child seed from a parent seed and an index.
pub fn derive_index(parent: u64, index: u64) -> u64 {
    mix64(parent ^ mix64(index.wrapping_add(0x5851_F42D_4C95_7F2D)))
}

/// A seeded random stream.
pub fn stream(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivation_is_deterministic_and_label_sensitive() {
        assert_eq!(derive(7, "scene"), derive(7, "scene"));
        assert_ne!(derive(7, "scene"), derive(7, "target"));
        assert_ne!(derive(7, "scene"), derive(8, "scene"));
        assert_ne!(derive_index(7, 0), derive_index(7, 1));
        assert_ne!(derive_index(0, 0), 0);
    }
}
