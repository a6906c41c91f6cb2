//! Exact geometric predicates for petal.
//!
//! Every decision petal makes about geometry goes through this crate:
//! [`orient2d`] (which side of a line a point lies on) and [`incircle`]
//! (whether a point lies inside a circle through three others), both on
//! Shewchuk's adaptive-precision arithmetic as ported by the `robust` crate,
//! and the tests derived from them ([`segment_relation`], [`point_on_segment`],
//! [`compare_along_line`], [`point_in_triangle`], and [`BaseEdge`], incircle
//! tests against one base edge as angle comparisons). The answer never depends on
//! rounding: a sign is the sign of the exact real-number expression.
//!
//! Exactness holds for coordinates in the range documented at [`check_point`]
//! (`|x| = 0` or `2^-142 <= |x| <= 2^201`). Points from user input should pass
//! through [`check_point`] (or [`check_points`]) first; the predicates
//! themselves do not re-check, because they sit in the innermost loops.
//!
//! ```
//! use petal_predicates::{orient2d, Orientation, DVec2};
//! let a = DVec2::new(0.0, 0.0);
//! let b = DVec2::new(1.0, 0.0);
//! // 0.1 + 0.2 != 0.3 in floating point, but the predicate is exact about the
//! // points it is given: (0.3, 0.3 * 1e-17) is a hair above the x axis.
//! assert_eq!(orient2d(a, b, DVec2::new(0.3, 3e-18)), Orientation::CounterClockwise);
//! assert_eq!(orient2d(a, b, DVec2::new(0.3, 0.0)), Orientation::Collinear);
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod angle;
mod checked;
mod derived;
mod incircle_exact;
mod intersection;

pub use angle::{BaseEdge, Subtended};
pub use checked::{
    check_point, check_points, IndexedPointError, PointError, MAX_MAGNITUDE, MIN_MAGNITUDE,
};
pub use derived::{
    compare_along_line, coordinate_cmp, lexicographic, point_in_triangle, point_on_segment,
    segment_relation, OnSegment, SegmentRelation, TrianglePosition,
};
pub use glam::DVec2;
pub use intersection::line_intersection;

/// The turn a path makes through three points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// `c` lies strictly to the right of the directed line `a -> b`.
    Clockwise,
    /// The three points lie on one line (this includes repeated points).
    Collinear,
    /// `c` lies strictly to the left of the directed line `a -> b`.
    CounterClockwise,
}

impl Orientation {
    /// `-1`, `0` or `1`, the sign of twice the signed area of the triangle.
    #[inline]
    pub fn sign(self) -> i32 {
        match self {
            Orientation::Clockwise => -1,
            Orientation::Collinear => 0,
            Orientation::CounterClockwise => 1,
        }
    }

    /// The orientation of the same points in the opposite order.
    #[inline]
    pub fn reversed(self) -> Orientation {
        match self {
            Orientation::Clockwise => Orientation::CounterClockwise,
            Orientation::Collinear => Orientation::Collinear,
            Orientation::CounterClockwise => Orientation::Clockwise,
        }
    }

    #[inline]
    /// Whether the turn is counter-clockwise.
    pub fn is_ccw(self) -> bool {
        self == Orientation::CounterClockwise
    }

    #[inline]
    /// Whether the turn is clockwise.
    pub fn is_cw(self) -> bool {
        self == Orientation::Clockwise
    }

    #[inline]
    /// Whether the points are collinear.
    pub fn is_collinear(self) -> bool {
        self == Orientation::Collinear
    }

    #[inline]
    fn from_sign(s: f64) -> Orientation {
        if s > 0.0 {
            Orientation::CounterClockwise
        } else if s < 0.0 {
            Orientation::Clockwise
        } else {
            Orientation::Collinear
        }
    }
}

/// Where a point lies relative to a circle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CircleSide {
    /// Strictly inside the circle.
    Inside,
    /// On the circle.
    On,
    /// Strictly outside the circle.
    Outside,
}

#[inline]
fn coord(p: DVec2) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// The exact orientation of `c` relative to the directed line `a -> b`.
///
/// Exact for every input in the range of [`check_point`].
#[inline]
pub fn orient2d(a: DVec2, b: DVec2, c: DVec2) -> Orientation {
    // Shewchuk's first filter with one predictable branch: |det| above
    // (3 + 16 eps) eps (|detleft| + |detright|) fixes the sign. Where the
    // two products have opposite signs there is no cancellation and the
    // test always passes (Shewchuk returns early there); where they share
    // a sign this is his bound. His version branches on those signs,
    // which are unpredictable in a walk. The rest goes to `robust`.
    const EPS: f64 = f64::EPSILON / 2.0;
    const ERRBOUND_A: f64 = (3.0 + 16.0 * EPS) * EPS;
    let detleft = (a.x - c.x) * (b.y - c.y);
    let detright = (a.y - c.y) * (b.x - c.x);
    let det = detleft - detright;
    if det.abs() > ERRBOUND_A * (detleft.abs() + detright.abs()) {
        return Orientation::from_sign(det);
    }
    orient2d_slow(a, b, c)
}

#[cold]
#[inline(never)]
fn orient2d_slow(a: DVec2, b: DVec2, c: DVec2) -> Orientation {
    // Two of the points the same (an edge tested against its own end, as
    // sweeps and walks do all the time): the determinant is exactly zero,
    // and the filter can never see that.
    if a == b || b == c || c == a {
        return Orientation::Collinear;
    }
    // Collinear grid points fail the filter every time; for integers below
    // 2^29 the differences are exact and the products fit in an i64.
    if let Some([ax, ay, bx, by, cx, cy]) =
        incircle_exact::small_integers([a.x, a.y, b.x, b.y, c.x, c.y])
    {
        let det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
        return Orientation::from_sign(det as f64);
    }
    Orientation::from_sign(robust::orient2d(coord(a), coord(b), coord(c)))
}

/// Where `d` lies relative to the circle through `a`, `b`, `c`.
///
/// The answer does not depend on the order of `a`, `b`, `c`: the raw
/// determinant is corrected by the (exact) orientation of the triangle. If
/// `a`, `b`, `c` are collinear the "circle" is their line and the answer is
/// [`CircleSide::On`] when `d` lies on that line too; otherwise it is
/// `Outside` or `Inside` by the determinant's sign taken as for a
/// counter-clockwise triangle, which callers should not rely on: a degenerate
/// triangle has no circumcircle.
///
/// ```
/// use petal_predicates::{incircle, CircleSide, DVec2};
/// let (a, b, c) = (DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0), DVec2::new(-1.0, 0.0));
/// assert_eq!(incircle(a, b, c, DVec2::new(0.0, -1.0)), CircleSide::On);
/// assert_eq!(incircle(c, b, a, DVec2::ZERO), CircleSide::Inside);
/// ```
#[inline]
pub fn incircle(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> CircleSide {
    let det = incircle_det(a, b, c, d);
    let det = match orient2d(a, b, c) {
        Orientation::Clockwise => -det,
        _ => det,
    };
    side_from_det(det)
}

/// [`incircle`] for a triangle the caller knows to be counter-clockwise: one
/// exact determinant and no orientation test. This is what the mesh's inner
/// loops call.
#[inline]
pub fn incircle_ccw(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> CircleSide {
    side_from_det(incircle_det(a, b, c, d))
}

/// The incircle determinant, or a number of the same sign: Shewchuk's float
/// filter, then three exact stages that need no large scratch buffers (`i128`
/// for small integer coordinates, 256-bit fixed point for nearby points, then floating-point expansions when the
/// coordinate differences are exact), then `robust`'s full adaptive
/// predicate for the rest.
#[inline]
fn incircle_det(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
    // Shewchuk's bound for the filter: (10 + 96 eps) eps with eps = 2^-53.
    const EPS: f64 = f64::EPSILON / 2.0;
    const ERRBOUND_A: f64 = (10.0 + 96.0 * EPS) * EPS;
    let (adx, ady) = (a.x - d.x, a.y - d.y);
    let (bdx, bdy) = (b.x - d.x, b.y - d.y);
    let (cdx, cdy) = (c.x - d.x, c.y - d.y);
    let (bdxcdy, cdxbdy) = (bdx * cdy, cdx * bdy);
    let (cdxady, adxcdy) = (cdx * ady, adx * cdy);
    let (adxbdy, bdxady) = (adx * bdy, bdx * ady);
    let alift = adx * adx + ady * ady;
    let blift = bdx * bdx + bdy * bdy;
    let clift = cdx * cdx + cdy * cdy;
    let det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * alift
        + (cdxady.abs() + adxcdy.abs()) * blift
        + (adxbdy.abs() + bdxady.abs()) * clift;
    if det.abs() > ERRBOUND_A * permanent {
        return det;
    }
    incircle_slow(a, b, c, d)
}

#[cold]
#[inline(never)]
fn incircle_slow(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
    let (a, b, c, d) = ((a.x, a.y), (b.x, b.y), (c.x, c.y), (d.x, d.y));
    incircle_exact::incircle_sign_small_integers(a, b, c, d)
        .or_else(|| incircle_exact::incircle_sign_fixed_point(a, b, c, d))
        .or_else(|| incircle_exact::incircle_sign_exact_differences(a, b, c, d))
        .unwrap_or_else(|| {
            let coord = |p: (f64, f64)| robust::Coord { x: p.0, y: p.1 };
            robust::incircle(coord(a), coord(b), coord(c), coord(d))
        })
}

/// Where `c` lies relative to the circle with diameter `a b` (Ruppert's
/// diametral circle: `c` encroaches the segment `a b` when it is
/// [`CircleSide::Inside`], that is when the angle `a c b` is obtuse). Exact:
/// the sign of `(a - c) . (b - c)` by a float filter, then as a sum of
/// exact products.
///
/// ```
/// use petal_predicates::{in_diametral_circle, CircleSide, DVec2};
/// let (a, b) = (DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0));
/// assert_eq!(in_diametral_circle(a, b, DVec2::new(1.0, 0.5)), CircleSide::Inside);
/// assert_eq!(in_diametral_circle(a, b, DVec2::new(1.0, 1.0)), CircleSide::On);
/// assert_eq!(in_diametral_circle(a, b, DVec2::new(1.0, 1.5)), CircleSide::Outside);
/// ```
pub fn in_diametral_circle(a: DVec2, b: DVec2, c: DVec2) -> CircleSide {
    // Each difference and product carries a relative error of at most
    // eps = 2^-53 and the sum one more: 4 eps (plus O(eps^2)) of the sum of
    // the terms' magnitudes bounds the error; 2^-50 = 8 eps is safe.
    const BOUND: f64 = 1.0 / (1u64 << 50) as f64;
    let (u, w) = (a - c, b - c);
    let (xx, yy) = (u.x * w.x, u.y * w.y);
    let dot = xx + yy;
    if dot.abs() > BOUND * (xx.abs() + yy.abs()) {
        return side_from_det(-dot);
    }
    side_from_det(-diametral_dot_exact(a, b, c))
}

/// `(a - c) . (b - c)` as `sum (a_i b_i - a_i c_i - b_i c_i + c_i c_i)`, each
/// product exact as two terms, summed as an expansion; returns a number of
/// the same sign.
#[cold]
fn diametral_dot_exact(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    use incircle_exact::{expansion_sum, two_product};
    // Eight products of two terms: at most 16 components.
    let mut sum = [0.0f64; 16];
    let mut len = 0;
    let mut next = [0.0f64; 16];
    for (ai, bi, ci) in [(a.x, b.x, c.x), (a.y, b.y, c.y)] {
        for (x, y) in [(ai, bi), (-ai, ci), (-bi, ci), (ci, ci)] {
            let (hi, lo) = two_product(x, y);
            let n = expansion_sum(&sum[..len], &[lo, hi], &mut next);
            sum[..n].copy_from_slice(&next[..n]);
            len = n;
        }
    }
    // The most significant component of a non-overlapping expansion holds
    // its sign.
    sum[..len]
        .iter()
        .rev()
        .copied()
        .find(|&x| x != 0.0)
        .unwrap_or(0.0)
}

#[inline]
fn side_from_det(det: f64) -> CircleSide {
    if det > 0.0 {
        CircleSide::Inside
    } else if det < 0.0 {
        CircleSide::Outside
    } else {
        CircleSide::On
    }
}
