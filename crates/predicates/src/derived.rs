//! Exact tests built from [`orient2d`] and exact coordinate comparisons.
//!
//! Nothing here computes a new coordinate: each answer is a combination of
//! exact orientation signs and comparisons of input coordinates, so it is as
//! exact as the predicates themselves.

use std::cmp::Ordering;

use glam::DVec2;

use crate::{orient2d, Orientation};

/// How two closed segments meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SegmentRelation {
    /// No common point.
    Disjoint,
    /// The interiors cross at exactly one point, which is an endpoint of neither.
    Crossing,
    /// The only common point is an endpoint of both segments.
    TouchAtEndpoints,
    /// The only common point is an endpoint of one segment lying in the
    /// interior of the other.
    EndpointOnInterior,
    /// The segments are collinear and share more than one point.
    CollinearOverlap,
}

/// Where a point lies relative to a closed segment `a b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OnSegment {
    /// The point is `a`.
    AtStart,
    /// The point is `b` (and not `a`).
    AtEnd,
    /// Strictly between `a` and `b` on their line.
    Interior,
    /// Not on the closed segment.
    Off,
}

/// Where a point lies relative to a triangle `(v0, v1, v2)`.
///
/// Edge `k` is the edge opposite vertex `k`: edge 0 is `v1 v2`, edge 1 is
/// `v2 v0`, edge 2 is `v0 v1`. The mesh uses the same numbering.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TrianglePosition {
    /// Strictly inside.
    Inside,
    /// In the interior of edge `k`.
    OnEdge(usize),
    /// At vertex `k`.
    OnVertex(usize),
    /// Not in the closed triangle.
    Outside,
}

/// The order of `p` and `q` along the directed line `a -> b`.
///
/// `p` and `q` must lie on the line through `a` and `b` (`a != b`); then the
/// answer is exact, because on a line that is not vertical the order along the
/// line is the order of the x coordinates, and on a vertical line that of the
/// y coordinates. No product or difference is computed.
///
/// ```
/// use std::cmp::Ordering;
/// use petal_predicates::{compare_along_line, DVec2};
/// let (a, b) = (DVec2::new(0.0, 0.0), DVec2::new(-2.0, -2.0));
/// assert_eq!(compare_along_line(a, b, DVec2::new(-1.0, -1.0), DVec2::new(-3.0, -3.0)), Ordering::Less);
/// ```
#[inline]
pub fn compare_along_line(a: DVec2, b: DVec2, p: DVec2, q: DVec2) -> Ordering {
    let ord = if a.x != b.x {
        lexicographic(p, q)
    } else {
        coordinate_cmp(p.y, q.y)
    };
    let forward = if a.x != b.x { a.x < b.x } else { a.y < b.y };
    if forward {
        ord
    } else {
        ord.reverse()
    }
}

/// Two finite coordinates in numeric order, -0.0 equal to +0.0 (as `==`
/// has it; `total_cmp` would not). NaN, which checked input never holds,
/// compares equal rather than panic.
#[inline]
pub fn coordinate_cmp(a: f64, b: f64) -> Ordering {
    a.partial_cmp(&b).unwrap_or(Ordering::Equal)
}

/// Points in lexicographic order (x, then y), agreeing with `==` on points:
/// -0.0 and +0.0 are the same coordinate.
///
/// ```
/// use std::cmp::Ordering;
/// use petal_predicates::{lexicographic, DVec2};
/// assert_eq!(lexicographic(DVec2::new(-0.0, 1.0), DVec2::new(0.0, 1.0)), Ordering::Equal);
/// assert_eq!(lexicographic(DVec2::new(0.0, 1.0), DVec2::new(0.0, 2.0)), Ordering::Less);
/// ```
#[inline]
pub fn lexicographic(p: DVec2, q: DVec2) -> Ordering {
    coordinate_cmp(p.x, q.x).then(coordinate_cmp(p.y, q.y))
}

/// Whether `p` lies on the closed segment `a b`, and where.
///
/// A segment with `a == b` contains only that point (reported as `AtStart`).
pub fn point_on_segment(p: DVec2, a: DVec2, b: DVec2) -> OnSegment {
    if p == a {
        return OnSegment::AtStart;
    }
    if p == b {
        return OnSegment::AtEnd;
    }
    if a == b || !orient2d(a, b, p).is_collinear() {
        return OnSegment::Off;
    }
    let after_a = compare_along_line(a, b, a, p) == Ordering::Less;
    let before_b = compare_along_line(a, b, p, b) == Ordering::Less;
    if after_a && before_b {
        OnSegment::Interior
    } else {
        OnSegment::Off
    }
}

/// How the closed segments `a0 a1` and `b0 b1` meet.
///
/// A segment whose endpoints coincide is treated as a point.
///
/// ```
/// use petal_predicates::{segment_relation, SegmentRelation, DVec2};
/// let p = |x, y| DVec2::new(x, y);
/// assert_eq!(segment_relation(p(0., 0.), p(2., 2.), p(0., 2.), p(2., 0.)), SegmentRelation::Crossing);
/// assert_eq!(segment_relation(p(0., 0.), p(2., 0.), p(1., 0.), p(1., 5.)), SegmentRelation::EndpointOnInterior);
/// assert_eq!(segment_relation(p(0., 0.), p(2., 0.), p(1., 0.), p(3., 0.)), SegmentRelation::CollinearOverlap);
/// ```
pub fn segment_relation(a0: DVec2, a1: DVec2, b0: DVec2, b1: DVec2) -> SegmentRelation {
    if a0 == a1 || b0 == b1 {
        return point_segment_relation(a0, a1, b0, b1);
    }
    let o_b0 = orient2d(a0, a1, b0);
    let o_b1 = orient2d(a0, a1, b1);
    if o_b0.is_collinear() && o_b1.is_collinear() {
        return collinear_relation(a0, a1, b0, b1);
    }
    if o_b0 == o_b1 {
        return SegmentRelation::Disjoint;
    }
    let o_a0 = orient2d(b0, b1, a0);
    let o_a1 = orient2d(b0, b1, a1);
    if o_a0 == o_a1 {
        // Both non-zero and equal: a lies on one side of b's line. (Both zero
        // would make the segments collinear, handled above.)
        return SegmentRelation::Disjoint;
    }
    let any_zero =
        o_b0.is_collinear() || o_b1.is_collinear() || o_a0.is_collinear() || o_a1.is_collinear();
    if !any_zero {
        return SegmentRelation::Crossing;
    }
    let shared = a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1;
    if shared {
        SegmentRelation::TouchAtEndpoints
    } else {
        SegmentRelation::EndpointOnInterior
    }
}

fn point_segment_relation(a0: DVec2, a1: DVec2, b0: DVec2, b1: DVec2) -> SegmentRelation {
    let (p, s0, s1) = if a0 == a1 { (a0, b0, b1) } else { (b0, a0, a1) };
    match point_on_segment(p, s0, s1) {
        OnSegment::Off => SegmentRelation::Disjoint,
        OnSegment::AtStart | OnSegment::AtEnd => SegmentRelation::TouchAtEndpoints,
        OnSegment::Interior => SegmentRelation::EndpointOnInterior,
    }
}

fn collinear_relation(a0: DVec2, a1: DVec2, b0: DVec2, b1: DVec2) -> SegmentRelation {
    let cmp = |p: DVec2, q: DVec2| compare_along_line(a0, a1, p, q);
    let (b_lo, b_hi) = if cmp(b0, b1) == Ordering::Less {
        (b0, b1)
    } else {
        (b1, b0)
    };
    // a0 precedes a1 along a0 -> a1 by definition.
    let lo = if cmp(a0, b_lo) == Ordering::Less {
        b_lo
    } else {
        a0
    };
    let hi = if cmp(a1, b_hi) == Ordering::Less {
        a1
    } else {
        b_hi
    };
    match cmp(lo, hi) {
        Ordering::Less => SegmentRelation::CollinearOverlap,
        Ordering::Equal => SegmentRelation::TouchAtEndpoints,
        Ordering::Greater => SegmentRelation::Disjoint,
    }
}

/// Where `p` lies relative to the triangle `(v0, v1, v2)`, in either
/// orientation.
///
/// For a degenerate (collinear) triangle the answer is `OnVertex` or
/// `OnEdge(k)` for the first `k` in 0, 1, 2 whose segment has `p` inside,
/// else `Outside`;
/// `Inside` is never returned for it.
pub fn point_in_triangle(p: DVec2, v0: DVec2, v1: DVec2, v2: DVec2) -> TrianglePosition {
    let v = [v0, v1, v2];
    for (k, &vk) in v.iter().enumerate() {
        if p == vk {
            return TrianglePosition::OnVertex(k);
        }
    }
    let turn = orient2d(v0, v1, v2);
    if turn.is_collinear() {
        for k in 0..3 {
            if point_on_segment(p, v[(k + 1) % 3], v[(k + 2) % 3]) == OnSegment::Interior {
                return TrianglePosition::OnEdge(k);
            }
        }
        return TrianglePosition::Outside;
    }
    let mut zero_edge = None;
    for k in 0..3 {
        let mut o = orient2d(v[(k + 1) % 3], v[(k + 2) % 3], p);
        if turn == Orientation::Clockwise {
            o = o.reversed();
        }
        match o {
            Orientation::Clockwise => return TrianglePosition::Outside,
            Orientation::Collinear => zero_edge = Some(k),
            Orientation::CounterClockwise => {}
        }
    }
    // p differs from every vertex, so at most one edge line passes through it
    // while p is in the closed triangle.
    match zero_edge {
        None => TrianglePosition::Inside,
        Some(k) => TrianglePosition::OnEdge(k),
    }
}
