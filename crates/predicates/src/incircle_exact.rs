//! A cheaper exact middle stage for the incircle determinant.
//!
//! `robust::incircle` is Shewchuk's four-stage adaptive predicate. When the
//! float filter fails, its adaptive routine first clears about 14 KB of
//! scratch arrays (sized for its last stage) before doing stage B's work, and
//! on nearly cocircular input (points on a curve, grids, meshes being
//! refined) that clearing is most of the cost. Stage B alone needs at most
//! 96 terms.
//!
//! Stage B is exact when the six coordinate differences `a - d`, `b - d`,
//! `c - d` are themselves exact in f64, which is the common case for nearby
//! points (Sterbenz: `x - y` is exact when `y/2 <= x <= 2y`). In that case the
//! determinant of those differences, evaluated as a floating-point expansion,
//! *is* the exact determinant, and its sign is the sign of its most
//! significant non-zero term. This module does exactly that and nothing
//! else; every other case goes on to `robust::incircle`, so the answer is
//! always the exact sign.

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
fn two_product(a: f64, b: f64) -> (f64, f64) {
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
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

/// `a - b` as `hi + lo` exactly.
#[inline]
fn two_diff(a: f64, b: f64) -> (f64, f64) {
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
fn scale_expansion(e: &[f64], b: f64, h: &mut [f64]) -> usize {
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
fn expansion_sum(e: &[f64], f: &[f64], h: &mut [f64]) -> usize {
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

    #[test]
    fn inexact_differences_are_left_to_robust() {
        assert_eq!(
            incircle_sign_exact_differences((1e30, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.1, 0.0)),
            None
        );
    }
}
