//! The crossing point of two lines, rounded once: each coordinate is the
//! double nearest the exact real intersection (ties to even), not the
//! result of a chain of rounded operations, whose error grows without bound
//! as the lines approach parallel.
//!
//! The exact intersection of the lines `a b` and `c d` is
//! `x = (a.x D + (b.x - a.x) N) / D` (and the same for `y`), with
//! `D = (b - a) x (d - c)` and `N = (c - a) x (d - c)`: polynomials of
//! degree 3 and 2 in the coordinates, computed exactly as Shewchuk's
//! floating-point expansions. The quotient is then rounded by bracketing:
//! a first estimate, a galloping search over neighbouring doubles for the
//! two that enclose the exact value (each step an exact sign test of
//! `num - q D`), and an exact comparison with their midpoint. In the
//! checked coordinate range no expansion term under- or overflows.

use crate::incircle_exact::{expansion_sum, scale_expansion, two_diff};
use glam::DVec2;

/// A non-overlapping expansion, least significant term first, never empty.
#[derive(Clone, Debug)]
struct Expansion(Vec<f64>);

impl Expansion {
    fn from_diff(a: f64, b: f64) -> Expansion {
        let (hi, lo) = two_diff(a, b);
        if lo == 0.0 {
            Expansion(vec![hi])
        } else {
            Expansion(vec![lo, hi])
        }
    }

    fn add(&self, other: &Expansion) -> Expansion {
        let mut h = vec![0.0; self.0.len() + other.0.len()];
        let len = expansion_sum(&self.0, &other.0, &mut h);
        h.truncate(len);
        Expansion(h)
    }

    fn neg(&self) -> Expansion {
        Expansion(self.0.iter().map(|x| -x).collect())
    }

    fn scale(&self, b: f64) -> Expansion {
        let mut h = vec![0.0; 2 * self.0.len()];
        let len = scale_expansion(&self.0, b, &mut h);
        h.truncate(len);
        Expansion(h)
    }

    fn mul(&self, other: &Expansion) -> Expansion {
        other
            .0
            .iter()
            .map(|&f| self.scale(f))
            .reduce(|acc, e| acc.add(&e))
            .unwrap_or_else(|| Expansion(vec![0.0]))
    }

    /// -1, 0 or 1: the sign of the most significant non-zero term, which is
    /// the sign of the expansion's exact value.
    fn sign(&self) -> i32 {
        match self.0.iter().rev().find(|&&x| x != 0.0) {
            Some(&x) if x > 0.0 => 1,
            Some(_) => -1,
            None => 0,
        }
    }

    fn estimate(&self) -> f64 {
        self.0.iter().sum()
    }
}

/// A monotone map of the finite doubles onto the integers: neighbouring
/// doubles map to neighbouring integers (both zeros to 0).
fn order_of(x: f64) -> i64 {
    let bits = x.to_bits() as i64;
    if bits < 0 {
        -(bits & i64::MAX)
    } else {
        bits
    }
}

fn from_order(k: i64) -> f64 {
    if k < 0 {
        f64::from_bits(((-k) as u64) | (1 << 63))
    } else {
        f64::from_bits(k as u64)
    }
}

const LARGEST: i64 = 0x7FEF_FFFF_FFFF_FFFF;

/// The double nearest `num / den` (`den` not zero), ties to even.
fn round_quotient(num: &Expansion, den: &Expansion) -> f64 {
    let den_sign = den.sign();
    // The sign of (num / den - q).
    let above = |q: f64| num.add(&den.scale(q).neg()).sign() * den_sign;
    let guess = num.estimate() / den.estimate();
    let start = if guess.is_finite() {
        order_of(guess)
    } else {
        0
    };
    let s = above(from_order(start));
    if s == 0 {
        return from_order(start);
    }
    // Gallop away from the estimate until the exact value is enclosed.
    let mut near = start;
    let mut step: i64 = 1;
    let mut far = loop {
        let next = (near + s as i64 * step).clamp(-LARGEST, LARGEST);
        let sn = above(from_order(next));
        if sn == 0 {
            return from_order(next);
        }
        if sn != s || next.abs() == LARGEST {
            break next;
        }
        near = next;
        step = step.saturating_mul(2);
    };
    // Binary search: `near` is on the estimate's side, `far` beyond.
    while (far - near).abs() > 1 {
        let mid = near + (far - near) / 2;
        let sm = above(from_order(mid));
        if sm == 0 {
            return from_order(mid);
        }
        if sm == s {
            near = mid;
        } else {
            far = mid;
        }
    }
    let (lo, hi) = if near < far { (near, far) } else { (far, near) };
    let (ql, qh) = (from_order(lo), from_order(hi));
    // sign(2 num / den - ql - qh): which neighbour is nearer.
    let twice = num.add(num);
    let mid = den.scale(ql).add(&den.scale(qh));
    match twice.add(&mid.neg()).sign() * den_sign {
        1 => qh,
        -1 => ql,
        _ => {
            if ql.to_bits() & 1 == 0 {
                ql
            } else {
                qh
            }
        }
    }
}

/// The intersection of the line through `a` and `b` with the line through
/// `c` and `d`, each coordinate the double nearest the exact value (ties to
/// even); `None` when the lines are parallel (or a pair of points repeats).
///
/// For two segments that cross, the result lies in both bounding boxes,
/// since the exact point does and rounding to nearest is monotone. It is
/// within half a unit in the last place of the exact point in each
/// coordinate, however close to parallel the lines are.
///
/// ```
/// use petal_predicates::{line_intersection, DVec2};
/// // y = x against the line through (0, 1) and (1, -1): (1/3, 1/3).
/// let p = line_intersection(DVec2::ZERO, DVec2::ONE, DVec2::new(0.0, 1.0), DVec2::new(1.0, -1.0));
/// assert_eq!(p, Some(DVec2::new(1.0 / 3.0, 1.0 / 3.0)));
/// ```
pub fn line_intersection(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Option<DVec2> {
    let (rx, ry) = (
        Expansion::from_diff(b.x, a.x),
        Expansion::from_diff(b.y, a.y),
    );
    let (sx, sy) = (
        Expansion::from_diff(d.x, c.x),
        Expansion::from_diff(d.y, c.y),
    );
    let (ux, uy) = (
        Expansion::from_diff(c.x, a.x),
        Expansion::from_diff(c.y, a.y),
    );
    let den = rx.mul(&sy).add(&ry.mul(&sx).neg());
    if den.sign() == 0 {
        return None;
    }
    let n = ux.mul(&sy).add(&uy.mul(&sx).neg());
    let num_x = den.scale(a.x).add(&rx.mul(&n));
    let num_y = den.scale(a.y).add(&ry.mul(&n));
    Some(DVec2::new(
        round_quotient(&num_x, &den),
        round_quotient(&num_y, &den),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_is_monotone_across_zero() {
        let xs = [-1.5, -f64::MIN_POSITIVE, -0.0, 0.0, 5e-324, 1.0, f64::MAX];
        for w in xs.windows(2) {
            assert!(order_of(w[0]) <= order_of(w[1]));
            assert_eq!(from_order(order_of(w[1])), w[1]);
        }
        assert_eq!(order_of(-0.0), order_of(0.0));
    }

    #[test]
    fn parallel_lines_have_no_intersection() {
        let p = |x, y| DVec2::new(x, y);
        assert_eq!(
            line_intersection(p(0.0, 0.0), p(1.0, 1.0), p(0.0, 1.0), p(3.0, 4.0)),
            None
        );
    }
}
