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
    /// How many times its point was refused for subsegments to split.
    pub(crate) waits: u16,
}

/// Triangle's queue of bad triangles: one first-in-first-out queue per
/// bucket, and the smallest bucket that may be non-empty. Push and pop
/// are O(1) amortized and touch memory in order (a binary heap of the same
/// order spent a quarter of a refinement waiting on its sift's loads).
#[derive(Default)]
pub(crate) struct BadQueue {
    buckets: Vec<VecDeque<Bad>>,
    lowest: usize,
    len: usize,
}

impl BadQueue {
    pub(crate) fn push(&mut self, bad: Bad) {
        let b = usize::from(bad.bucket);
        if self.buckets.len() <= b {
            self.buckets.resize_with(b + 1, VecDeque::new);
        }
        self.buckets[b].push_back(bad);
        self.lowest = self.lowest.min(b);
        self.len += 1;
    }

    pub(crate) fn pop(&mut self) -> Option<Bad> {
        while self.lowest < self.buckets.len() {
            if let Some(bad) = self.buckets[self.lowest].pop_front() {
                self.len -= 1;
                return Some(bad);
            }
            self.lowest += 1;
        }
        None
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
