//! Insertion order for incremental construction: a biased randomized
//! insertion order (BRIO, Amenta, Choi and Rote) whose rounds are each sorted
//! along a Hilbert curve.
//!
//! Why: inserting in Hilbert order keeps each walk from the previous point
//! short (O(1) expected steps), and the random rounds keep the expected cavity
//! sizes of randomized incremental construction even on adversarial inputs
//! (points sorted along a line or a curve).

use petal_predicates::DVec2;

/// Side of the quantisation grid, as a power of two.
const ORDER: u32 = 16;
/// Rounds smaller than this are merged into the first one.
const MIN_ROUND: usize = 1 << 10;

/// A deterministic SplitMix64 stream: reproducible builds, no dependency.
pub(crate) struct SplitMix(pub u64);

impl SplitMix {
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// The classic per-level definition of the curve (rotate the lower bits
/// after each level), kept as the test oracle of the table below.
#[cfg(test)]
fn hilbert_index_by_levels(mut x: u32, mut y: u32) -> u32 {
    let n: u32 = 1 << ORDER;
    let mut d: u32 = 0;
    let mut s = n / 2;
    while s > 0 {
        let rx = u32::from(x & s != 0);
        let ry = u32::from(y & s != 0);
        d = d.wrapping_add(s * s * ((3 * rx) ^ ry));
        if ry == 0 {
            if rx == 1 {
                x = n - 1 - x;
                y = n - 1 - y;
            }
            std::mem::swap(&mut x, &mut y);
        }
        s /= 2;
    }
    d
}

/// One level of the curve as a machine: the digit of raw bits `(xb, yb)` in
/// `state`, and the state of the level below. A state is how the rest of the
/// curve is turned (bit 0: x and y swapped; bit 1: both complemented; the
/// two commute).
const fn hilbert_step(state: u32, xb: u32, yb: u32) -> (u32, u32) {
    let (mut rx, mut ry) = if state & 1 != 0 { (yb, xb) } else { (xb, yb) };
    if state & 2 != 0 {
        rx ^= 1;
        ry ^= 1;
    }
    let digit = (3 * rx) ^ ry;
    let next = if ry == 0 {
        state ^ 1 ^ if rx == 1 { 2 } else { 0 }
    } else {
        state
    };
    (digit, next)
}

/// Four levels at once: indexed by state, four bits of x and four of y; each
/// entry is the eight digit bits and the next state (above bit 8).
const HILBERT_NIBBLES: [u16; 1024] = {
    let mut table = [0u16; 1024];
    let mut i = 0;
    while i < 1024 {
        let (state0, xs, ys) = ((i >> 8) as u32, ((i >> 4) & 15) as u32, (i & 15) as u32);
        let mut state = state0;
        let mut digits = 0;
        let mut level = 4;
        while level > 0 {
            level -= 1;
            let (digit, next) = hilbert_step(state, (xs >> level) & 1, (ys >> level) & 1);
            digits = (digits << 2) | digit;
            state = next;
        }
        table[i] = (digits | (state << 8)) as u16;
        i += 1;
    }
    table
};

/// The index of cell `(x, y)` along the Hilbert curve of a `2^ORDER` grid.
fn hilbert_index(x: u32, y: u32) -> u32 {
    let mut d = 0;
    let mut state = 0;
    let mut shift = ORDER;
    while shift > 0 {
        shift -= 4;
        let i = (state << 8) | (((x >> shift) & 15) << 4) | ((y >> shift) & 15);
        let entry = u32::from(HILBERT_NIBBLES[i as usize]);
        d = (d << 8) | (entry & 0xFF);
        state = entry >> 8;
    }
    d
}

/// The Hilbert keys of `points`, quantised over their bounding box.
pub(crate) fn hilbert_keys(points: &[DVec2]) -> Vec<u32> {
    let (lo, hi) = bounds(points);
    let extent = (hi - lo).max_element();
    let cells = ((1u32 << ORDER) - 1) as f64;
    let scale = if extent > 0.0 { cells / extent } else { 0.0 };
    points
        .iter()
        .map(|p| {
            // The clamp guards against the rounding of (p - lo) * scale.
            let q = ((*p - lo) * scale).clamp(DVec2::ZERO, DVec2::splat(cells));
            hilbert_index(q.x as u32, q.y as u32)
        })
        .collect()
}

/// The indices of `points` in the order a Hilbert curve over their bounding
/// box visits them (ties by index): an order in which consecutive points
/// are near each other, so work done point by point in it stays in cache.
///
/// Bulk updates use it: inserting constraints or points in this order
/// rather than in a scattered input order touches far fewer cold
/// triangles.
///
/// ```
/// use petal_mesh::{hilbert_order, DVec2};
/// let p = [DVec2::new(0.9, 0.9), DVec2::new(0.1, 0.1), DVec2::new(0.12, 0.1)];
/// assert_eq!(hilbert_order(&p), vec![1, 2, 0]);
/// ```
pub fn hilbert_order(points: &[DVec2]) -> Vec<u32> {
    let keys = hilbert_keys(points);
    let mut order: Vec<u64> = keys
        .iter()
        .enumerate()
        .map(|(i, &k)| (u64::from(k) << 32) | i as u64)
        .collect();
    order.sort_unstable();
    order.into_iter().map(|o| o as u32).collect()
}

pub(crate) fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    if points.is_empty() {
        (DVec2::ZERO, DVec2::ZERO)
    } else {
        (lo, hi)
    }
}

/// The BRIO order of `points`: indices, each round Hilbert-sorted.
pub(crate) fn brio_order(points: &[DVec2]) -> Vec<u32> {
    let n = points.len();
    let keys = hilbert_keys(points);
    let mut order: Vec<u64> = (0..n as u64).collect();
    let mut rng = SplitMix(0x5EED ^ n as u64);
    for i in (1..n).rev() {
        let j = (rng.next_u64() % (i as u64 + 1)) as usize;
        order.swap(i, j);
    }
    // Round boundaries: the last round is the last half, the one before it the
    // quarter before that, and so on down to MIN_ROUND.
    let mut ends = Vec::new();
    let mut m = n;
    while m > MIN_ROUND {
        ends.push(m);
        m /= 2;
    }
    ends.push(m);
    ends.reverse();
    let mut start = 0;
    for end in ends {
        let round = &mut order[start..end];
        for o in round.iter_mut() {
            *o |= u64::from(keys[*o as usize]) << 32;
        }
        round.sort_unstable();
        start = end;
    }
    order.into_iter().map(|o| o as u32).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hilbert_index_is_a_bijection_on_a_small_grid() {
        // On the 4x4 corner of the grid the curve visits 16 distinct indices
        // and consecutive indices are neighbouring cells.
        let mut seen: Vec<(u32, u32, u32)> = Vec::new();
        for x in 0..4 {
            for y in 0..4 {
                seen.push((hilbert_index(x, y), x, y));
            }
        }
        seen.sort();
        let indices: Vec<u32> = seen.iter().map(|s| s.0).collect();
        assert_eq!(indices, (0..16).collect::<Vec<u32>>());
        for w in seen.windows(2) {
            let (dx, dy) = (w[0].1.abs_diff(w[1].1), w[0].2.abs_diff(w[1].2));
            assert_eq!(dx + dy, 1, "{w:?}");
        }
    }

    #[test]
    fn the_table_follows_the_curve_level_by_level() {
        let mut rng = SplitMix(5);
        for _ in 0..100_000 {
            let r = rng.next_u64();
            let (x, y) = ((r & 0xFFFF) as u32, ((r >> 16) & 0xFFFF) as u32);
            assert_eq!(
                hilbert_index(x, y),
                hilbert_index_by_levels(x, y),
                "{x} {y}"
            );
        }
        let side = 1u32 << ORDER;
        let corners = [(0, 0), (side - 1, 0), (0, side - 1), (side - 1, side - 1)];
        for (x, y) in corners {
            assert_eq!(hilbert_index(x, y), hilbert_index_by_levels(x, y));
        }
    }

    #[test]
    fn brio_is_a_permutation() {
        let pts: Vec<DVec2> = (0..5000)
            .map(|i| DVec2::new((i * 7919 % 5000) as f64, (i % 71) as f64))
            .collect();
        let mut o = brio_order(&pts);
        o.sort();
        assert!(o.iter().enumerate().all(|(i, &v)| i as u32 == v));
    }
}
