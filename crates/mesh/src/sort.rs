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

/// The index of cell `(x, y)` along the Hilbert curve of a `2^ORDER` grid.
fn hilbert_index(mut x: u32, mut y: u32) -> u32 {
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
    fn brio_is_a_permutation() {
        let pts: Vec<DVec2> = (0..5000)
            .map(|i| DVec2::new((i * 7919 % 5000) as f64, (i % 71) as f64))
            .collect();
        let mut o = brio_order(&pts);
        o.sort();
        assert!(o.iter().enumerate().all(|(i, &v)| i as u32 == v));
    }
}
