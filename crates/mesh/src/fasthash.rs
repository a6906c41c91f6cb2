//! A cheap hasher for the small maps of vertex-index keys that updates
//! build (region boundaries, edge pairing): SipHash's protection against
//! adversarial keys buys nothing here and costs most of an update's time.

use std::hash::{BuildHasherDefault, Hasher};

/// A hasher for maps keyed by vertex indices or handles: multiply-rotate
/// mixing of the written integers (FxHash's scheme). Not resistant to
/// chosen keys; meant for keys the program makes itself.
///
/// ```
/// use std::collections::HashMap;
/// use std::hash::BuildHasherDefault;
/// let mut m: HashMap<(u32, u32), i32, BuildHasherDefault<petal_mesh::IndexHasher>> = Default::default();
/// m.insert((3, 4), 1);
/// assert_eq!(m[&(3, 4)], 1);
/// ```
#[derive(Default, Clone, Copy)]
pub struct IndexHasher(u64);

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
