//! The queue of bad triangles, in Triangle's order.

use std::collections::VecDeque;

use petal_mesh::{TriangleId, VertexId};

/// A triangle's corners as slot indices, the queue's compact record of
/// them.
pub(crate) fn slots(corners: [VertexId; 3]) -> [u32; 3] {
    corners.map(|v| v.index() as u32)
}

/// A bad triangle in the queue.
///
/// The order is Triangle's: shortest edge first, in buckets a factor
/// sqrt(2) wide, first in first out within a bucket. Small triangles are
/// fixed before the large ones around them, so the large ones' Steiner
/// points land in a mesh already graded to the small features rather than
/// where the small features later add their own (measured on a smooth
/// curve of 1e5 vertices at q33: 2.7 times fewer Steiner points than
/// smallest angle first).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bad {
    pub(crate) bucket: u16,
    pub(crate) triangle: TriangleId,
    /// The corners' slot indices (no vertex is deleted during refinement,
    /// so a slot names one vertex throughout).
    pub(crate) corners: [u32; 3],
}

/// What the queue keeps of a [`Bad`]: its bucket is the queue it is in.
/// 16 bytes; the queue often holds more entries than the mesh has
/// triangles (most of them stale), so their size is much of a
/// refinement's peak memory.
#[derive(Clone, Copy, Debug)]
struct Entry {
    triangle: TriangleId,
    corners: [u32; 3],
}

/// Triangle's queue of bad triangles: one first-in-first-out queue per
/// bucket, and the smallest bucket that may be non-empty. Push and pop
/// are O(1) amortized and touch memory in order (a binary heap of the same
/// order spent a quarter of a refinement waiting on its sift's loads).
///
/// A bad triangle that later insertions destroy stays in its bucket until
/// it comes up (89% of the entries popped on a smooth curve at q30), so
/// the queue is swept of stale entries whenever it has doubled since the
/// last sweep: memory in proportion to the live entries, in amortized O(1)
/// per push.
pub(crate) struct BadQueue {
    /// The FIFO of bucket `base + i` at index `i`: the buckets span only
    /// the sizes a mesh has (some dozens), not all 4096 keys.
    buckets: Vec<VecDeque<Entry>>,
    base: usize,
    /// The lowest index (from `base`) that may be non-empty.
    lowest: usize,
    len: usize,
    /// The length at which the next sweep is due.
    sweep_at: usize,
}

impl Default for BadQueue {
    fn default() -> Self {
        BadQueue {
            buckets: Vec::new(),
            base: 0,
            lowest: 0,
            len: 0,
            sweep_at: MIN_SWEEP,
        }
    }
}

/// No sweep below this many entries: a small queue costs little.
const MIN_SWEEP: usize = 1 << 10;

impl BadQueue {
    pub(crate) fn push(&mut self, bad: Bad) {
        let key = usize::from(bad.bucket);
        if self.buckets.is_empty() {
            self.base = key;
        } else if key < self.base {
            // Smaller than every size so far: room below, at the front.
            let room = self.base - key;
            self.buckets
                .splice(0..0, (0..room).map(|_| VecDeque::new()));
            self.base = key;
            self.lowest += room;
        }
        let b = key - self.base;
        if self.buckets.len() <= b {
            self.buckets.resize_with(b + 1, VecDeque::new);
        }
        self.buckets[b].push_back(Entry {
            triangle: bad.triangle,
            corners: bad.corners,
        });
        self.lowest = self.lowest.min(b);
        self.len += 1;
    }

    pub(crate) fn pop(&mut self) -> Option<Bad> {
        while self.lowest < self.buckets.len() {
            if let Some(entry) = self.buckets[self.lowest].pop_front() {
                self.len -= 1;
                return Some(Bad {
                    bucket: (self.base + self.lowest) as u16,
                    triangle: entry.triangle,
                    corners: entry.corners,
                });
            }
            self.lowest += 1;
        }
        None
    }

    /// Whether the queue has doubled since its last sweep.
    pub(crate) fn sweep_due(&self) -> bool {
        self.len >= self.sweep_at
    }

    /// Keeps the entries for which `live(triangle, corners)` holds (in
    /// their order), returns the memory of emptied buckets, and sets the
    /// next sweep at twice what is left.
    pub(crate) fn sweep(&mut self, mut live: impl FnMut(TriangleId, [u32; 3]) -> bool) {
        self.len = 0;
        for bucket in &mut self.buckets {
            bucket.retain(|e| live(e.triangle, e.corners));
            if bucket.capacity() > 2 * bucket.len() + 16 {
                bucket.shrink_to_fit();
            }
            self.len += bucket.len();
        }
        self.sweep_at = (2 * self.len).max(MIN_SWEEP);
    }

    pub(crate) fn len(&self) -> usize {
        self.len
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// The bucket of a squared edge length: twice its binary exponent, plus
/// one above sqrt(2) times the power of two (0 to 4095).
pub(crate) fn length_bucket(len2: f64) -> u16 {
    let bits = len2.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as u16;
    let mantissa = f64::from_bits((bits & ((1 << 52) - 1)) | (1023 << 52));
    2 * exponent + u16::from(mantissa > std::f64::consts::SQRT_2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use petal_mesh::{DVec2, Mesh};

    /// Against a plain model (a list kept sorted by bucket, first in first
    /// out within one): pops in the model's order through pushes below
    /// every bucket so far, pops, and sweeps that drop entries.
    #[test]
    fn keeps_triangles_order_through_sweeps_and_new_lowest_buckets() {
        let points: Vec<DVec2> = (0..400)
            .map(|i| DVec2::new((i % 20) as f64, (i / 20) as f64 + 0.001 * (i % 7) as f64))
            .collect();
        let mesh = Mesh::delaunay(&points).unwrap().mesh;
        let ids: Vec<TriangleId> = mesh.triangles().collect();
        let mut queue = BadQueue::default();
        let mut model: Vec<(u16, usize, TriangleId, [u32; 3])> = Vec::new();
        let mut seq = 0;
        let mut rng = 7u64;
        let mut next = |m: u64| {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (rng >> 33) % m
        };
        let mut sweeps = 0;
        for round in 0..20_000 {
            if next(3) > 0 {
                let bucket = 2000 - (round / 200) as u16 + next(40) as u16;
                let triangle = ids[next(ids.len() as u64) as usize];
                let corners = [round as u32, 0, 1];
                queue.push(Bad {
                    bucket,
                    triangle,
                    corners,
                });
                model.push((bucket, seq, triangle, corners));
                seq += 1;
            } else {
                model.sort_by_key(|e| (e.0, e.1));
                let want = (!model.is_empty()).then(|| model.remove(0));
                let got = queue.pop();
                assert_eq!(
                    got.map(|b| (b.bucket, b.triangle, b.corners)),
                    want.map(|e| (e.0, e.2, e.3)),
                    "round {round}"
                );
            }
            if queue.sweep_due() {
                // Drop the entries pushed in an odd round.
                queue.sweep(|_, c| c[0] % 2 == 0);
                model.retain(|e| e.3[0] % 2 == 0);
                sweeps += 1;
            }
            assert_eq!(queue.len(), model.len());
        }
        assert!(sweeps > 2, "{sweeps} sweeps");
        model.sort_by_key(|e| (e.0, e.1));
        for e in model {
            let b = queue.pop().expect("as many entries as the model");
            assert_eq!((b.bucket, b.triangle, b.corners), (e.0, e.2, e.3));
        }
        assert!(queue.is_empty() && queue.pop().is_none());
    }
}
