//! A cheap hasher for the small maps of vertex-index keys that updates
//! build (region boundaries, edge pairing): SipHash's protection against
//! adversarial keys buys nothing here and costs most of an update's time.

use std::hash::{BuildHasherDefault, Hasher};

/// Multiply-rotate mixing of the written integers (FxHash's scheme).
#[derive(Default, Clone, Copy)]
pub(crate) struct IndexHasher(u64);

const K: u64 = 0x517c_c1b7_2722_0a95;

impl Hasher for IndexHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(5) ^ u64::from(b)).wrapping_mul(K);
        }
    }
    #[inline]
    fn write_u32(&mut self, i: u32) {
        self.0 = (self.0.rotate_left(5) ^ u64::from(i)).wrapping_mul(K);
    }
    #[inline]
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(K);
    }
    #[inline]
    fn write_usize(&mut self, i: usize) {
        self.write_u64(i as u64);
    }
    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
}

pub(crate) type FastMap<K, V> = std::collections::HashMap<K, V, BuildHasherDefault<IndexHasher>>;
pub(crate) type FastSet<K> = std::collections::HashSet<K, BuildHasherDefault<IndexHasher>>;
