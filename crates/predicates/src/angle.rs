//! Incircle tests against a fixed base edge, as comparisons of the angles
//! the points subtend over it.
//!
//! For `c` and `d` left of `a -> b`, `d` lies inside the circle through
//! `a`, `b`, `c` exactly when the angle `a d b` is larger than the angle
//! `a c b` (inscribed angle theorem), that is when its cotangent
//! `(a - d) . (b - d) / (a - d) x (b - d)` is smaller. Cleared of
//! denominators the comparison is `E = dot_d cross_c - dot_c cross_d < 0`,
//! and `E` is, identically, minus the incircle determinant of `a, b, c, d`:
//! so the test holds for points on any side. A scan for the vertex whose
//! circle with a base holds no other (the step of Anglada's constrained
//! Delaunay re-triangulation) compares every candidate with the best so
//! far: each point's dot and cross products are computed once, and a
//! comparison is two products and a float error bound instead of a full
//! incircle determinant. Where the bound cannot decide, the comparison is
//! [`incircle_ccw`]'s, so the answer is always the exact one.
//!
//! # The error bound
//! With `eps = 2^-53`, the computed differences carry a relative error of
//! at most `eps`, so the computed dot product is within `gamma_4 P_dot` of
//! the exact one, where `P_dot = |ux wx| + |uy wy|` (`gamma_n = n eps / (1 -
//! n eps)`); likewise the cross product with `P_cross = |ux wy| + |uy wx|`.
//! The computed `E` is then within `(10 eps + O(eps^2)) S` of the exact
//! value, with `S = P_dot,d P_cross,c + P_dot,c P_cross,d`, and `S` is
//! within a factor `1 + O(eps)` of its computed value. `16 eps S` (a power
//! of two times `S`, so computed exactly) therefore bounds the error. In
//! the range of [`check_point`](crate::check_point) no product of
//! differences underflows or overflows, which the relative error model
//! needs.

use crate::{incircle_ccw, CircleSide, DVec2};

/// `2^-49 = 16 eps`: the bound on the comparison's error, relative to `S`.
const COMPARE_BOUND: f64 = 1.0 / (1u64 << 49) as f64;

/// A base edge `a -> b` whose circles through third points are compared.
///
/// ```
/// use petal_predicates::{incircle_ccw, BaseEdge, CircleSide, DVec2};
/// let base = BaseEdge::new(DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0));
/// let (c, d) = (DVec2::new(0.0, 1.0), DVec2::new(0.3, 0.5));
/// let (sc, sd) = (base.subtended(c), base.subtended(d));
/// assert!(base.in_circle(c, &sc, d, &sd));
/// assert!(!base.in_circle(d, &sd, c, &sc));
/// assert_eq!(incircle_ccw(base.a(), base.b(), c, d), CircleSide::Inside);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct BaseEdge {
    a: DVec2,
    b: DVec2,
}

/// What [`BaseEdge::in_circle`] needs of a point: the dot and cross
/// products of its vectors to the base's ends, and their error scales.
#[derive(Clone, Copy, Debug)]
pub struct Subtended {
    dot: f64,
    cross: f64,
    dot_scale: f64,
    cross_scale: f64,
}

impl BaseEdge {
    #[inline]
    /// The edge from `a` to `b`.
    pub fn new(a: DVec2, b: DVec2) -> BaseEdge {
        BaseEdge { a, b }
    }

    #[inline]
    /// Its first end.
    pub fn a(&self) -> DVec2 {
        self.a
    }

    #[inline]
    /// Its second end.
    pub fn b(&self) -> DVec2 {
        self.b
    }

    /// The angle `p` subtends over the base, in the form
    /// [`BaseEdge::in_circle`] compares.
    #[inline]
    pub fn subtended(&self, p: DVec2) -> Subtended {
        let (ux, uy) = (self.a.x - p.x, self.a.y - p.y);
        let (wx, wy) = (self.b.x - p.x, self.b.y - p.y);
        let (xx, yy) = (ux * wx, uy * wy);
        let (xy, yx) = (ux * wy, uy * wx);
        Subtended {
            dot: xx + yy,
            cross: xy - yx,
            dot_scale: xx.abs() + yy.abs(),
            cross_scale: xy.abs() + yx.abs(),
        }
    }

    /// Exactly `incircle_ccw(a, b, c, d) == CircleSide::Inside`, given
    /// `sc = self.subtended(c)` and `sd = self.subtended(d)`: for a
    /// counter-clockwise `a, b, c`, whether `d` lies strictly inside their
    /// circle.
    #[inline]
    pub fn in_circle(&self, c: DVec2, sc: &Subtended, d: DVec2, sd: &Subtended) -> bool {
        let e = sd.dot * sc.cross - sc.dot * sd.cross;
        let bound = COMPARE_BOUND * (sd.dot_scale * sc.cross_scale + sc.dot_scale * sd.cross_scale);
        if e.abs() > bound {
            return e < 0.0;
        }
        incircle_ccw(self.a, self.b, c, d) == CircleSide::Inside
    }
}
