//! Cheaper exact middle stages for the incircle determinant.
//!
//! `robust::incircle` is Shewchuk's four-stage adaptive predicate. When the
//! float filter fails, its adaptive routine first clears about 14 KB of
//! scratch arrays (sized for its last stage) before doing stage B's work, and
//! on nearly cocircular input (points on a curve, grids, meshes being
//! refined) that clearing is most of the cost. Two stages run before it:
//!
//! 0. **Small integers** ([`incircle_sign_small_integers`]). Integer
//!    coordinates below 2^29 in magnitude (grids, pixels, survey units) make
//!    every difference exact and the whole determinant fit in `i128`
//!    without a 256-bit sum: a few dozen instructions, where cocircular
//!    grid points would otherwise take the fixed-point stage for every
//!    square of four.
//! 1. **Fixed point** ([`incircle_sign_fixed_point`]). The eight coordinates
//!    are read as integers times one common power of two (the lowest set bit
//!    among them). When the six coordinate differences then fit in 62 bits,
//!    the determinant is a polynomial of degree four in 62-bit integers: it
//!    fits in 253 bits and is evaluated exactly with `i128` products and one
//!    256-bit sum, with no data-dependent branches. Nearby points (the ones
//!    that fail the filter in practice) almost always qualify.
//! 2. **Exact differences** ([`incircle_sign_exact_differences`]). Stage B is
//!    exact when the six differences `a - d`, `b - d`, `c - d` are exact in
//!    f64 (Sterbenz: `x - y` is exact when `y/2 <= x <= 2y`). The
//!    determinant of those differences, evaluated as a floating-point
//!    expansion of at most 96 terms, *is* the exact determinant, and its
//!    sign is the sign of its most significant non-zero term.
//!
//! Each stage either answers exactly or declines, and every declined case
//! goes on to `robust::incircle`, so the answer is always the exact sign.

/// `x` as `m * 2^e` with `m` odd (or zero), or `None` for a non-finite `x`.
#[inline]
fn odd_mantissa(x: f64) -> Option<(i64, i32)> {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0x7ff {
        return None;
    }
    let fraction = bits & ((1 << 52) - 1);
    let (m, e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1 << 52), biased - 1075)
    };
    if m == 0 {
        return Some((0, i32::MAX));
    }
    let tz = m.trailing_zeros();
    let m = (m >> tz) as i64;
    Some((if x < 0.0 { -m } else { m }, e + tz as i32))
}

/// `a * b` for magnitudes below 2^125, as the 256-bit `(high, low)` pair.
#[inline]
fn wide_product(a: u128, b: u128) -> (u128, u128) {
    const LOW: u128 = u64::MAX as u128;
    let (a1, a0) = (a >> 64, a & LOW);
    let (b1, b0) = (b >> 64, b & LOW);
    let p00 = a0 * b0;
    let p01 = a0 * b1;
    let p10 = a1 * b0;
    let p11 = a1 * b1;
    let mid = (p00 >> 64) + (p01 & LOW) + (p10 & LOW);
    let low = (p00 & LOW) | (mid << 64);
    let high = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
    (high, low)
}

/// `lift * minor` as a two's complement 256-bit `(high, low)` pair.
#[inline]
fn signed_wide_product(lift: u128, minor: i128) -> (u128, u128) {
    let (high, low) = wide_product(lift, minor.unsigned_abs());
    if minor < 0 {
        let low_neg = (!low).wrapping_add(1);
        // Two's complement of (high, low); wrapping, since -0 is 0 (a
        // zero lift times a negative minor, where a point repeats `d`).
        ((!high).wrapping_add(u128::from(low == 0)), low_neg)
    } else {
        (high, low)
    }
}

/// The values as integers when every one is an integer below 2^29 in
/// magnitude.
///
/// Adding 1.5 * 2^52 rounds a value this small to an integer and leaves
/// that integer in the sum's low mantissa bits, so the test and the
/// conversion are a few float operations each with one branch in all,
/// where `x as i64` (saturating) and `trunc` (a libm call on baseline
/// x86-64) cost several times as much.
#[inline(always)]
pub(crate) fn small_integers<const N: usize>(values: [f64; N]) -> Option<[i64; N]> {
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    const LIMIT: f64 = (1u64 << 29) as f64;
    let mut all = true;
    let mut ints = [0i64; N];
    for (int, &x) in ints.iter_mut().zip(&values) {
        let rounded = x + MAGIC;
        *int = (rounded.to_bits() as i64).wrapping_sub(MAGIC.to_bits() as i64);
        // NaN fails both comparisons.
        all &= (rounded - MAGIC == x) & (x.abs() < LIMIT);
    }
    all.then_some(ints)
}

/// The exact sign (as -1.0, 0.0 or 1.0) of the incircle determinant when
/// every coordinate is an integer below 2^29 in magnitude; `None` otherwise.
///
/// The differences are then below 2^30, their products and the minors and
/// lifts below 2^61 (in `i64`), each lifted term below 2^122 and the sum
/// below 2^124 (in `i128`): exact throughout.
pub(crate) fn incircle_sign_small_integers(
    a: (f64, f64),
    b: (f64, f64),
    c: (f64, f64),
    d: (f64, f64),
) -> Option<f64> {
    let [ax, ay, bx, by, cx, cy, dx, dy] =
        small_integers([a.0, a.1, b.0, b.1, c.0, c.1, d.0, d.1])?;
    let (adx, ady) = (ax - dx, ay - dy);
    let (bdx, bdy) = (bx - dx, by - dy);
    let (cdx, cdy) = (cx - dx, cy - dy);
    let lift = |x: i64, y: i64| i128::from(x * x + y * y);
    let det = lift(adx, ady) * i128::from(bdx * cdy - cdx * bdy)
        + lift(bdx, bdy) * i128::from(cdx * ady - adx * cdy)
        + lift(cdx, cdy) * i128::from(adx * bdy - bdx * ady);
    Some(det.signum() as f64)
}

/// The exact sign (as -1.0, 0.0 or 1.0) of the incircle determinant when
/// the coordinates, as integers on their common binary grid, differ by less
/// than 2^62; `None` otherwise (the caller then tries the next stage).
pub(crate) fn incircle_sign_fixed_point(
    a: (f64, f64),
    b: (f64, f64),
    c: (f64, f64),
    d: (f64, f64),
) -> Option<f64> {
    let coords = [a.0, a.1, b.0, b.1, c.0, c.1, d.0, d.1];
    let mut parts = [(0i64, 0i32); 8];
    let mut grid = i32::MAX;
    for (part, &x) in parts.iter_mut().zip(&coords) {
        *part = odd_mantissa(x)?;
        grid = grid.min(part.1);
    }
    // Odd mantissas have at most 53 bits, so a shift of up to 73 keeps every
    // coordinate below 2^126 and every difference below 2^127.
    let mut ints = [0i128; 8];
    for (int, &(m, e)) in ints.iter_mut().zip(&parts) {
        if m != 0 {
            let shift = e - grid;
            if shift > 73 {
                return None;
            }
            *int = i128::from(m) << shift;
        }
    }
    const LIMIT: i128 = 1 << 62;
    let diff = |p: i128, q: i128| -> Option<i128> {
        let r = p - q;
        (r > -LIMIT && r < LIMIT).then_some(r)
    };
    let adx = diff(ints[0], ints[6])?;
    let ady = diff(ints[1], ints[7])?;
    let bdx = diff(ints[2], ints[6])?;
    let bdy = diff(ints[3], ints[7])?;
    let cdx = diff(ints[4], ints[6])?;
    let cdy = diff(ints[5], ints[7])?;
    // Products of two numbers below 2^62 stay below 2^124; the minors and
    // lifts below 2^125, each lifted term below 2^250, the sum below 2^252.
    let lift = |x: i128, y: i128| (x * x + y * y) as u128;
    let bc = bdx * cdy - cdx * bdy;
    let ca = cdx * ady - adx * cdy;
    let ab = adx * bdy - bdx * ady;
    let terms = [
        signed_wide_product(lift(adx, ady), bc),
        signed_wide_product(lift(bdx, bdy), ca),
        signed_wide_product(lift(cdx, cdy), ab),
    ];
    let (mut high, mut low) = (0u128, 0u128);
    for (h, l) in terms {
        let (sum, carry) = low.overflowing_add(l);
        low = sum;
        high = high.wrapping_add(h).wrapping_add(u128::from(carry));
    }
    Some(if (high as i128) < 0 {
        -1.0
    } else if high == 0 && low == 0 {
        0.0
    } else {
        1.0
    })
}

/// Splits `a` into two halves of 26 bits for Dekker's product.
#[inline]
fn split(a: f64) -> (f64, f64) {
    // 2^27 + 1
    const SPLITTER: f64 = 134_217_729.0;
    let c = SPLITTER * a;
    let big = c - a;
    let hi = c - big;
    (hi, a - hi)
}

/// `a * b` as `hi + lo` exactly (Dekker / Veltkamp).
#[inline]
pub(crate) fn two_product(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    let (ahi, alo) = split(a);
    let (bhi, blo) = split(b);
    let err1 = x - ahi * bhi;
    let err2 = err1 - alo * bhi;
    let err3 = err2 - ahi * blo;
    (x, alo * blo - err3)
}

/// `a + b` as `hi + lo` exactly (Knuth).
#[inline]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

/// `a - b` as `hi + lo` exactly.
#[inline]
pub(crate) fn two_diff(a: f64, b: f64) -> (f64, f64) {
    two_sum(a, -b)
}

/// `(a1 + a0) - (b1 + b0)` as a four-term expansion, least significant first.
#[inline]
fn two_two_diff(a1: f64, a0: f64, b1: f64, b0: f64) -> [f64; 4] {
    let (i, x0) = two_diff(a0, b0);
    let (j, r0) = two_sum(a1, i);
    let (i, x1) = two_diff(r0, b1);
    let (x3, x2) = two_sum(j, i);
    [x0, x1, x2, x3]
}

/// `e * b` with zero terms removed; returns the length written to `h`
/// (at most `2 * e.len()`).
pub(crate) fn scale_expansion(e: &[f64], b: f64, h: &mut [f64]) -> usize {
    let mut len = 0;
    let (mut q, lo) = two_product(e[0], b);
    if lo != 0.0 {
        h[len] = lo;
        len += 1;
    }
    for &ei in &e[1..] {
        let (p1, p0) = two_product(ei, b);
        let (sum, lo) = two_sum(q, p0);
        if lo != 0.0 {
            h[len] = lo;
            len += 1;
        }
        let (hi, lo) = two_sum(p1, sum);
        q = hi;
        if lo != 0.0 {
            h[len] = lo;
            len += 1;
        }
    }
    if q != 0.0 || len == 0 {
        h[len] = q;
        len += 1;
    }
    len
}

/// The sum of two non-overlapping expansions (Shewchuk's fast expansion sum
/// with zero elimination); returns the length written to `h`.
pub(crate) fn expansion_sum(e: &[f64], f: &[f64], h: &mut [f64]) -> usize {
    let (mut ei, mut fi) = (0, 0);
    let next = |ei: &mut usize, fi: &mut usize| -> f64 {
        if *fi >= f.len() || (*ei < e.len() && e[*ei].abs() < f[*fi].abs()) {
            *ei += 1;
            e[*ei - 1]
        } else {
            *fi += 1;
            f[*fi - 1]
        }
    };
    let total = e.len() + f.len();
    let mut q = next(&mut ei, &mut fi);
    let mut len = 0;
    if total > 1 {
        let x = next(&mut ei, &mut fi);
        // Fast two-sum: |x| >= |q| by the merge order.
        let sum = x + q;
        let lo = q - (sum - x);
        q = sum;
        if lo != 0.0 {
            h[len] = lo;
            len += 1;
        }
        for _ in 2..total {
            let x = next(&mut ei, &mut fi);
            let (sum, lo) = two_sum(q, x);
            q = sum;
            if lo != 0.0 {
                h[len] = lo;
                len += 1;
            }
        }
    }
    if q != 0.0 || len == 0 {
        h[len] = q;
        len += 1;
    }
    len
}

/// `lift * m` where `m` is a four-term expansion and `lift = x^2 + y^2`,
/// computed as `m*x*x + m*y*y` exactly; returns the length written (<= 32).
fn lifted(m: &[f64; 4], x: f64, y: f64, out: &mut [f64; 32]) -> usize {
    let mut mx = [0.0; 8];
    let mut mxx = [0.0; 16];
    let mut my = [0.0; 8];
    let mut myy = [0.0; 16];
    let n = scale_expansion(m, x, &mut mx);
    let nxx = scale_expansion(&mx[..n], x, &mut mxx);
    let n = scale_expansion(m, y, &mut my);
    let nyy = scale_expansion(&my[..n], y, &mut myy);
    expansion_sum(&mxx[..nxx], &myy[..nyy], out)
}

/// The exact sign (as -1.0, 0.0 or 1.0) of the incircle determinant of
/// `a, b, c, d` when all six differences against `d` are exact in f64, or
/// `None` when one is not (the caller then asks `robust`).
pub(crate) fn incircle_sign_exact_differences(
    a: (f64, f64),
    b: (f64, f64),
    c: (f64, f64),
    d: (f64, f64),
) -> Option<f64> {
    let mut diffs = [0.0; 6];
    for (slot, (p, q)) in diffs.iter_mut().zip([
        (a.0, d.0),
        (a.1, d.1),
        (b.0, d.0),
        (b.1, d.1),
        (c.0, d.0),
        (c.1, d.1),
    ]) {
        let (hi, lo) = two_diff(p, q);
        if lo != 0.0 {
            return None;
        }
        *slot = hi;
    }
    let [adx, ady, bdx, bdy, cdx, cdy] = diffs;
    let minor = |px: f64, py: f64, qx: f64, qy: f64| {
        let (p1, p0) = two_product(px, qy);
        let (q1, q0) = two_product(qx, py);
        two_two_diff(p1, p0, q1, q0)
    };
    let bc = minor(bdx, bdy, cdx, cdy);
    let ca = minor(cdx, cdy, adx, ady);
    let ab = minor(adx, ady, bdx, bdy);
    let mut adet = [0.0; 32];
    let mut bdet = [0.0; 32];
    let mut cdet = [0.0; 32];
    let na = lifted(&bc, adx, ady, &mut adet);
    let nb = lifted(&ca, bdx, bdy, &mut bdet);
    let nc = lifted(&ab, cdx, cdy, &mut cdet);
    let mut abdet = [0.0; 64];
    let nab = expansion_sum(&adet[..na], &bdet[..nb], &mut abdet);
    let mut det = [0.0; 96];
    let n = expansion_sum(&abdet[..nab], &cdet[..nc], &mut det);
    // Zero elimination leaves non-zero terms of increasing magnitude that do
    // not overlap, so the last one carries the sign of the sum.
    let top = det[n - 1];
    Some(if top > 0.0 {
        1.0
    } else if top < 0.0 {
        -1.0
    } else {
        0.0
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_integers_give_exact_signs_and_decline_the_rest() {
        let (a, b, c) = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0));
        let sign = |d| incircle_sign_small_integers(a, b, c, d);
        assert_eq!(sign((0.0, -1.0)), Some(0.0));
        assert_eq!(sign((0.0, 0.0)), Some(1.0));
        assert_eq!(sign((0.0, -2.0)), Some(-1.0));
        assert_eq!(sign((0.0, 0.5)), None);
        assert_eq!(sign((0.0, f64::NAN)), None);
        // At the limit: 2^29 - 1 is taken, 2^29 is not.
        let big = (1u64 << 29) as f64;
        assert_eq!(sign((big, 0.0)), None);
        assert_eq!(sign((big - 1.0, 0.0)), Some(-1.0));
        // The largest magnitudes agree with the fixed-point stage.
        let m = big - 1.0;
        let corners = [(m, m), (-m, m), (-m, -m), (m, -m + 1.0)];
        let [a, b, c, d] = corners;
        assert_eq!(
            incircle_sign_small_integers(a, b, c, d),
            incircle_sign_fixed_point(a, b, c, d)
        );
        assert_eq!(incircle_sign_small_integers(a, b, c, (m, -m)), Some(0.0));
    }

    #[test]
    fn exact_differences_give_exact_signs() {
        // The unit circle through (1,0), (0,1), (-1,0): (0,-1) is on it.
        let on = incircle_sign_exact_differences((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0));
        assert_eq!(on, Some(0.0));
        let inside =
            incircle_sign_exact_differences((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, 0.5));
        assert_eq!(inside, Some(1.0));
        let outside =
            incircle_sign_exact_differences((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -2.0));
        assert_eq!(outside, Some(-1.0));
    }

    fn fixed_point_sign(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> f64 {
        incircle_sign_fixed_point(a, b, c, d).expect("fits the fixed-point window")
    }

    #[test]
    fn fixed_point_takes_a_repeated_point_with_a_negative_minor() {
        // d == a: a zero lift times a negative minor, whose negation
        // overflowed in debug builds (found by the small-integer proptest).
        let (a, b, c) = ((0.0, 0.0), (0.0, 1.0), (1.0, 0.0));
        assert_eq!(incircle_sign_fixed_point(a, b, c, a), Some(0.0));
    }

    #[test]
    fn fixed_point_gives_exact_signs() {
        let (a, b, c) = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0));
        assert_eq!(fixed_point_sign(a, b, c, (0.0, -1.0)), 0.0);
        assert_eq!(fixed_point_sign(a, b, c, (0.0, 0.5)), 1.0);
        assert_eq!(fixed_point_sign(a, b, c, (0.0, -2.0)), -1.0);
        // Clockwise order flips the determinant's sign.
        assert_eq!(fixed_point_sign(c, b, a, (0.0, 0.5)), -1.0);
        // One ulp inside and outside of a cocircular point.
        let below = (0.0, (-1.0f64).next_up());
        let beyond = (0.0, (-1.0f64).next_down());
        assert_eq!(fixed_point_sign(a, b, c, below), 1.0);
        assert_eq!(fixed_point_sign(a, b, c, beyond), -1.0);
    }

    #[test]
    fn fixed_point_handles_the_widest_window_and_negative_terms() {
        // A circle of radius r = 2^61 - 512 around the origin, and fourth
        // points with a unit bit: differences reach 2r = 2^62 - 1024 grid
        // units, lifted terms near 2^250, where a carry or a borrow between
        // the 128-bit halves matters.
        let r = 2f64.powi(61) - 512.0;
        let (a, b, c) = ((r, 0.0), (0.0, r), (-r, 0.0));
        assert_eq!(fixed_point_sign(a, b, c, (1.0, 0.0)), 1.0);
        assert_eq!(fixed_point_sign(a, b, c, (1.0, -r)), -1.0);
        assert_eq!(fixed_point_sign(a, b, c, (-1.0, 512.0 - r)), 1.0);
        assert_eq!(fixed_point_sign(c, b, a, (1.0, 512.0 - r)), -1.0);
        assert_eq!(fixed_point_sign(a, b, c, (0.0, -r)), 0.0);
        // A difference of 2^62 grid units is one past the window.
        let past = 2f64.powi(61);
        assert_eq!(
            incircle_sign_fixed_point((past, 0.0), (0.0, 1.0), (-1.0, 0.0), (-past, 0.0)),
            None
        );
    }

    #[test]
    fn fixed_point_agrees_with_the_expansion_stage_on_rounded_circles() {
        // Rounded points of the unit circle, nearby and far apart, with the
        // fourth point nudged by ulps: both stages must give the same sign
        // whenever both answer.
        let mut answered = 0;
        for k in 0..4000u32 {
            let t = |j: u32| std::f64::consts::TAU * f64::from(k * 7 + j * (1 + k % 13)) / 5e4;
            let p = |j: u32| (t(j).cos(), t(j).sin());
            let mut d = p(3);
            for _ in 0..(k % 5) {
                d.1 = if k % 2 == 0 {
                    d.1.next_up()
                } else {
                    d.1.next_down()
                };
            }
            let fixed = incircle_sign_fixed_point(p(0), p(1), p(2), d);
            let expansion = incircle_sign_exact_differences(p(0), p(1), p(2), d);
            if let (Some(f), Some(e)) = (fixed, expansion) {
                assert_eq!(f, e, "k = {k}");
                answered += 1;
            }
        }
        assert!(answered > 3000, "only {answered} answered by both");
    }

    /// The determinant by big integers: every coordinate here is a multiple
    /// of 2^-24, so scaling by 2^24 makes them integers.
    fn big_sign(p: [(f64, f64); 4]) -> f64 {
        use num_bigint::BigInt;
        use num_traits::Signed;
        let int = |x: f64| BigInt::from((x * 16_777_216.0) as i128);
        let (dx, dy) = (int(p[3].0), int(p[3].1));
        let row = |q: (f64, f64)| {
            let (x, y) = (int(q.0) - &dx, int(q.1) - &dy);
            let lift = &x * &x + &y * &y;
            (x, y, lift)
        };
        let (ax, ay, al) = row(p[0]);
        let (bx, by, bl) = row(p[1]);
        let (cx, cy, cl) = row(p[2]);
        let det = al * (&bx * &cy - &cx * &by)
            + bl * (&cx * &ay - &ax * &cy)
            + cl * (&ax * &by - &bx * &ay);
        if det.is_positive() {
            1.0
        } else if det.is_negative() {
            -1.0
        } else {
            0.0
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(3000))]

        /// Coordinates of up to 53 bits at binary scales 2^-24 to 2^-14:
        /// the differences span about the whole 62-bit window (some just
        /// past it), so the 256-bit sum carries and borrows between halves.
        #[test]
        fn fixed_point_matches_big_integers(
            raw in proptest::collection::vec((-(1i64 << 52)..(1i64 << 52), 0i32..=10), 8)
        ) {
            let v: Vec<f64> = raw.iter().map(|&(m, s)| m as f64 * 2f64.powi(s - 24)).collect();
            let p = [(v[0], v[1]), (v[2], v[3]), (v[4], v[5]), (v[6], v[7])];
            if let Some(sign) = incircle_sign_fixed_point(p[0], p[1], p[2], p[3]) {
                proptest::prop_assert_eq!(sign, big_sign(p));
            }
        }
    }

    #[test]
    fn wide_products_negate_across_the_halves() {
        // -(2^128) has a zero low half: the borrow must reach the high half.
        assert_eq!(signed_wide_product(1 << 64, -(1i128 << 64)), (u128::MAX, 0));
        assert_eq!(signed_wide_product(3, -1), (u128::MAX, u128::MAX - 2));
        let big = (1u128 << 125) - 1;
        let (high, low) = wide_product(big, big);
        // (2^125 - 1)^2 = 2^250 - 2^126 + 1.
        assert_eq!((high, low), ((1 << 122) - 1, u128::MAX - (1 << 126) + 2));
    }

    #[test]
    fn fixed_point_declines_far_apart_scales() {
        assert_eq!(
            incircle_sign_fixed_point((1e30, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.1, 0.0)),
            None
        );
        assert_eq!(
            incircle_sign_fixed_point((f64::NAN, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.1, 0.0)),
            None
        );
    }

    #[test]
    fn inexact_differences_are_left_to_robust() {
        assert_eq!(
            incircle_sign_exact_differences((1e30, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.1, 0.0)),
            None
        );
    }
}
