//! The queue of bad triangles: too large ones first, then thin ones in
//! Triangle's order.

use std::collections::VecDeque;

use petal_mesh::{TriangleId, VertexId};

/// A triangle's corners as slot indices, the queue's compact record of
/// them.
pub(crate) fn slots(corners: [VertexId; 3]) -> [u32; 3] {
    corners.map(|v| v.index() as u32)
}

/// Which of the two queues a bad triangle waits in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Tier {
    /// Well shaped but above a size bound: these come first, largest
    /// shortest edge first, so the size bound is met breadth-first, level
    /// by level, and the mesh stays evenly graded while it is. Triangle
    /// pops them with the thin ones, shortest first, which refines one
    /// corner of a domain to the bound while the triangles beside it are
    /// still large, and the grading between them makes thin triangles.
    /// Measured (`refine_compare`, off-centres): the unit square to area
    /// 1e-6 takes 525,309 Steiner points with every angle 45 degrees,
    /// against 778,052 and 23.4 degrees in Triangle's order (Triangle
    /// itself: 778,247); at q33 with an area bound the smooth curve of
    /// 1e4 vertices takes 6% fewer.
    Large,
    /// Below the angle bound (whatever their size): Triangle's order,
    /// shortest edge first.
    Thin,
}

/// Where a bad triangle goes in the queue: its tier, and its bucket there
/// (lowest first).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Rank {
    pub(crate) tier: Tier,
    pub(crate) bucket: u16,
}

impl Rank {
    /// The rank of a bad triangle whose shortest edge has this squared
    /// length.
    pub(crate) fn new(shortest2: f64, thin: bool) -> Rank {
        let bucket = length_bucket(shortest2);
        if thin {
            Rank {
                tier: Tier::Thin,
                bucket,
            }
        } else {
            Rank {
                tier: Tier::Large,
                bucket: MAX_BUCKET - bucket,
            }
        }
    }
}

/// A bad triangle in the queue.
///
/// Thin triangles are in Triangle's order: shortest edge first, in buckets
/// a factor sqrt(2) wide, first in first out within a bucket. Small
/// triangles are fixed before the large ones around them, so the large
/// ones' Steiner points land in a mesh already graded to the small
/// features rather than where the small features later add their own
/// (measured on a smooth curve of 1e5 vertices at q33: 2.7 times fewer
/// Steiner points than smallest angle first).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bad {
    pub(crate) rank: Rank,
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

/// The queue of bad triangles: for each [`Tier`], one first-in-first-out
/// queue per bucket. Push and pop are O(1) amortized and touch memory in
/// order (a binary heap of the same order spent a quarter of a refinement
/// waiting on its sift's loads).
///
/// A bad triangle that later insertions destroy stays in its bucket until
/// it comes up (89% of the entries popped on a smooth curve at q30), so
/// the queue is swept of stale entries whenever it has doubled since the
/// last sweep: memory in proportion to the live entries, in amortized O(1)
/// per push.
pub(crate) struct BadQueue {
    /// [`Tier::Large`], then [`Tier::Thin`].
    tiers: [Buckets; 2],
    len: usize,
    /// The length at which the next sweep is due.
    sweep_at: usize,
}

impl Default for BadQueue {
    fn default() -> Self {
        BadQueue {
            tiers: [Buckets::default(), Buckets::default()],
            len: 0,
            sweep_at: MIN_SWEEP,
        }
    }
}

/// No sweep below this many entries. Low, since in a small run the stale
/// entries are much of the peak memory (the 0.1 degree fan at q33: 60 KiB
/// of new anonymous pages with 1,024, 56 KiB with 64), and a sweep of a
/// small queue costs little.
const MIN_SWEEP: usize = 1 << 6;

/// The largest bucket [`length_bucket`] gives.
const MAX_BUCKET: u16 = 4095;

/// One tier's buckets, the lowest that may be non-empty first.
#[derive(Default)]
struct Buckets {
    /// The FIFO of bucket `base + i` at index `i`: the buckets span only
    /// the sizes a mesh has (some dozens), not all 4096 keys.
    fifos: Vec<VecDeque<Entry>>,
    base: usize,
    /// The lowest index (from `base`) that may be non-empty.
    lowest: usize,
}

impl Buckets {
    fn push(&mut self, key: usize, entry: Entry) {
        if self.fifos.is_empty() {
            self.base = key;
        } else if key < self.base {
            // Below every bucket so far: room below, at the front.
            let room = self.base - key;
            self.fifos.splice(0..0, (0..room).map(|_| VecDeque::new()));
            self.base = key;
            self.lowest += room;
        }
        let b = key - self.base;
        if self.fifos.len() <= b {
            self.fifos.resize_with(b + 1, VecDeque::new);
        }
        let fifo = &mut self.fifos[b];
        if fifo.capacity() == 0 {
            // Room for a star's worth at once: a bucket that is used at
            // all takes several entries, and growing from nothing cost a
            // small refinement a tenth of its allocations. Only buckets
            // in use get it (the buckets between them stay empty).
            fifo.reserve_exact(8);
        }
        fifo.push_back(entry);
        self.lowest = self.lowest.min(b);
    }

    fn pop(&mut self) -> Option<(u16, Entry)> {
        while self.lowest < self.fifos.len() {
            if let Some(entry) = self.fifos[self.lowest].pop_front() {
                return Some(((self.base + self.lowest) as u16, entry));
            }
            self.lowest += 1;
        }
        None
    }

    /// Keeps the entries `live` accepts; returns how many are left.
    fn retain(&mut self, live: &mut impl FnMut(TriangleId, [u32; 3]) -> bool) -> usize {
        let mut left = 0;
        for fifo in &mut self.fifos {
            fifo.retain(|e| live(e.triangle, e.corners));
            if fifo.capacity() > 2 * fifo.len() + 16 {
                fifo.shrink_to_fit();
            }
            left += fifo.len();
        }
        left
    }
}

impl BadQueue {
    pub(crate) fn push(&mut self, bad: Bad) {
        let tier = bad.rank.tier as usize;
        self.tiers[tier].push(
            usize::from(bad.rank.bucket),
            Entry {
                triangle: bad.triangle,
                corners: bad.corners,
            },
        );
        self.len += 1;
    }

    pub(crate) fn pop(&mut self) -> Option<Bad> {
        for (tier, buckets) in [Tier::Large, Tier::Thin].into_iter().zip(&mut self.tiers) {
            if let Some((bucket, entry)) = buckets.pop() {
                self.len -= 1;
                return Some(Bad {
                    rank: Rank { tier, bucket },
                    triangle: entry.triangle,
                    corners: entry.corners,
                });
            }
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
        self.len = self.tiers.iter_mut().map(|b| b.retain(&mut live)).sum();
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

    /// Against a plain model (a list kept sorted by tier and bucket, first
    /// in first out within one): pops in the model's order through pushes
    /// below every bucket so far in either tier, pops, and sweeps that drop
    /// entries.
    #[test]
    fn keeps_tiers_and_buckets_in_order_through_sweeps_and_new_lowest_buckets() {
        let points: Vec<DVec2> = (0..400)
            .map(|i| DVec2::new((i % 20) as f64, (i / 20) as f64 + 0.001 * (i % 7) as f64))
            .collect();
        let mesh = Mesh::delaunay(&points).unwrap().mesh;
        let ids: Vec<TriangleId> = mesh.triangles().collect();
        let mut queue = BadQueue::default();
        let mut model: Vec<(Rank, usize, TriangleId, [u32; 3])> = Vec::new();
        let order = |r: &Rank| (r.tier as u8, r.bucket);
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
                let tier = if next(4) == 0 {
                    Tier::Large
                } else {
                    Tier::Thin
                };
                let bucket = 2000 - (round / 200) as u16 + next(40) as u16;
                let rank = Rank { tier, bucket };
                let triangle = ids[next(ids.len() as u64) as usize];
                let corners = [round as u32, 0, 1];
                queue.push(Bad {
                    rank,
                    triangle,
                    corners,
                });
                model.push((rank, seq, triangle, corners));
                seq += 1;
            } else {
                model.sort_by_key(|e| (order(&e.0), e.1));
                let want = (!model.is_empty()).then(|| model.remove(0));
                let got = queue.pop();
                assert_eq!(
                    got.map(|b| (b.rank, b.triangle, b.corners)),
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
        model.sort_by_key(|e| (order(&e.0), e.1));
        for e in model {
            let b = queue.pop().expect("as many entries as the model");
            assert_eq!((b.rank, b.triangle, b.corners), (e.0, e.2, e.3));
        }
        assert!(queue.is_empty() && queue.pop().is_none());
    }

    /// Too large triangles come before thin ones, the longest shortest
    /// edge first; thin ones the shortest first; the extremes of `f64`
    /// stay in range.
    #[test]
    fn ranks_put_large_triangles_first_longest_first_then_thin_shortest_first() {
        let lengths2 = [
            f64::MIN_POSITIVE,
            1e-300,
            1e-12,
            0.5,
            1.0,
            3.0,
            1e12,
            f64::MAX,
        ];
        let mut ranks = Vec::new();
        for thin in [false, true] {
            for &l in &lengths2 {
                ranks.push(Rank::new(l, thin));
            }
        }
        let mut queue = BadQueue::default();
        let square = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        let mesh = Mesh::delaunay(&square).unwrap().mesh;
        let triangle = mesh.triangles().next().unwrap();
        for (i, &rank) in ranks.iter().enumerate() {
            queue.push(Bad {
                rank,
                triangle,
                corners: [i as u32, 0, 0],
            });
        }
        let popped: Vec<u32> = std::iter::from_fn(|| queue.pop().map(|b| b.corners[0])).collect();
        let n = lengths2.len() as u32;
        let large_longest_first = (0..n).rev();
        let thin_shortest_first = n..2 * n;
        let want: Vec<u32> = large_longest_first.chain(thin_shortest_first).collect();
        assert_eq!(popped, want);
    }
}
