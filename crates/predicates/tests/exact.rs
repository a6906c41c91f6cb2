//! The predicates against exact big-integer arithmetic.
//!
//! Every finite f64 is an integer multiple of 2^-1074, so scaling by 2^1074
//! turns coordinates into big integers and the determinants into exact integer
//! expressions: an oracle with no rounding at all.

use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use petal_predicates::{
    incircle, incircle_ccw, line_intersection, orient2d, point_in_triangle, segment_relation,
    BaseEdge, CircleSide, DVec2, Orientation, SegmentRelation, TrianglePosition,
};
use proptest::prelude::*;

fn exact(v: f64) -> BigInt {
    if v == 0.0 {
        return BigInt::zero();
    }
    let bits = v.to_bits();
    let sign = if bits >> 63 == 1 { -1 } else { 1 };
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    let (mant, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp - 1075)
    };
    // v = mant * 2^e; scaled by 2^1074 the shift is e + 1074 >= 0.
    let m = BigInt::from(mant) << ((e + 1074) as usize);
    m * sign
}

fn ex(p: DVec2) -> (BigInt, BigInt) {
    (exact(p.x), exact(p.y))
}

fn orient_oracle(a: DVec2, b: DVec2, c: DVec2) -> Orientation {
    let (ax, ay) = ex(a);
    let (bx, by) = ex(b);
    let (cx, cy) = ex(c);
    let det = (&bx - &ax) * (&cy - &ay) - (&by - &ay) * (&cx - &ax);
    sign_to_orientation(&det)
}

fn sign_to_orientation(det: &BigInt) -> Orientation {
    if det.is_positive() {
        Orientation::CounterClockwise
    } else if det.is_negative() {
        Orientation::Clockwise
    } else {
        Orientation::Collinear
    }
}

fn incircle_oracle(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> CircleSide {
    let (dx, dy) = ex(d);
    let row = |p: DVec2| {
        let (x, y) = ex(p);
        let (x, y) = (x - &dx, y - &dy);
        let l = &x * &x + &y * &y;
        (x, y, l)
    };
    let (ax, ay, al) = row(a);
    let (bx, by, bl) = row(b);
    let (cx, cy, cl) = row(c);
    let det = &al * (&bx * &cy - &by * &cx) - &bl * (&ax * &cy - &ay * &cx)
        + &cl * (&ax * &by - &ay * &bx);
    let det = match orient_oracle(a, b, c) {
        Orientation::Clockwise => -det,
        _ => det,
    };
    if det.is_positive() {
        CircleSide::Inside
    } else if det.is_negative() {
        CircleSide::Outside
    } else {
        CircleSide::On
    }
}

/// The neighbouring double above (`up`) or below a finite `x` (what
/// `f64::next_up` does from Rust 1.86; petal supports 1.85).
fn step(x: f64, up: bool) -> f64 {
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = x.to_bits();
    let away = (x > 0.0) == up;
    f64::from_bits(if away { bits + 1 } else { bits - 1 })
}

fn nudge(v: f64, ulps: i64) -> f64 {
    let mut x = v;
    for _ in 0..ulps.unsigned_abs() {
        x = step(x, ulps > 0);
    }
    x
}

/// Four of the integer points on the circle of radius 5 (exactly
/// cocircular) in a random order, scaled by a power of two and translated,
/// the fourth nudged by ulps.
fn cocircular_quadruple() -> impl Strategy<Value = [DVec2; 4]> {
    let order = Just(()).prop_perturb(|_, mut rng| {
        let mut idx: Vec<usize> = (0..12).collect();
        for i in (1..idx.len()).rev() {
            idx.swap(i, (rng.next_u32() as usize) % (i + 1));
        }
        idx
    });
    (
        order,
        -2i64..=2,
        -2i64..=2,
        scale_strategy(),
        -1000.0f64..1000.0,
        -1000.0f64..1000.0,
    )
        .prop_map(|(order, nx, ny, s, tx, ty)| {
            let ring = [
                (5., 0.),
                (4., 3.),
                (3., 4.),
                (0., 5.),
                (-3., 4.),
                (-4., 3.),
                (-5., 0.),
                (-4., -3.),
                (-3., -4.),
                (0., -5.),
                (3., -4.),
                (4., -3.),
            ];
            let p =
                |i: usize| DVec2::new(ring[order[i]].0 * s + tx * s, ring[order[i]].1 * s + ty * s);
            let d = p(3);
            [p(0), p(1), p(2), DVec2::new(nudge(d.x, nx), nudge(d.y, ny))]
        })
}

fn scale_strategy() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(1.0),
        Just(2f64.powi(-140)),
        Just(2f64.powi(190)),
        (-60i32..60).prop_map(|e| 2f64.powi(e))
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Near-collinear triples: c is a rounded point of the line a b, moved by a
    /// few ulps, at magnitudes across the accepted range.
    #[test]
    fn orient2d_is_exact_near_lines(
        ax in -1.0f64..1.0, ay in -1.0f64..1.0, bx in -1.0f64..1.0, by in -1.0f64..1.0,
        t in -2.0f64..2.0, nx in -3i64..=3, ny in -3i64..=3, s in scale_strategy()
    ) {
        let a = DVec2::new(ax, ay) * s;
        let b = DVec2::new(bx, by) * s;
        let c = a + (b - a) * t;
        let c = DVec2::new(nudge(c.x, nx), nudge(c.y, ny));
        prop_assume!(petal_predicates::check_points(&[a, b, c]).is_ok());
        prop_assert_eq!(orient2d(a, b, c), orient_oracle(a, b, c));
    }

    /// Integer points on the circle of radius 5 (exactly cocircular), scaled by
    /// a power of two and translated, with the fourth point nudged by ulps.
    #[test]
    fn incircle_is_exact_near_circles(
        q in cocircular_quadruple()
    ) {
        let [a, b, c, d] = q;
        prop_assume!(petal_predicates::check_points(&[a, b, c, d]).is_ok());
        let want = incircle_oracle(a, b, c, d);
        prop_assert_eq!(incircle(a, b, c, d), want);
        if orient2d(a, b, c).is_ccw() {
            prop_assert_eq!(incircle_ccw(a, b, c, d), want);
        }
    }

    /// Rounded points of one circle, close together (their differences are
    /// exact, the path of the cheap exact stage) and far apart (they are
    /// not), at magnitudes across the accepted range.
    #[test]
    fn incircle_is_exact_on_rounded_circles(
        start in 0u32..1_000_000, gaps in proptest::collection::vec(1u32..50, 3),
        n in prop_oneof![Just(1_000_000u32), Just(4u32 << 20), Just(1000u32)],
        s in scale_strategy(), shift in prop_oneof![Just(0.0), -3.0f64..3.0]
    ) {
        let mut k = start;
        let mut p = Vec::new();
        for g in std::iter::once(0).chain(gaps) {
            k += g;
            let t = std::f64::consts::TAU * f64::from(k) / f64::from(n);
            p.push(DVec2::new((t.cos() + shift) * s, t.sin() * s));
        }
        prop_assume!(petal_predicates::check_points(&p).is_ok());
        let want = incircle_oracle(p[0], p[1], p[2], p[3]);
        prop_assert_eq!(incircle(p[0], p[1], p[2], p[3]), want);
        if orient2d(p[0], p[1], p[2]).is_ccw() {
            prop_assert_eq!(incircle_ccw(p[0], p[1], p[2], p[3]), want);
        }
    }

    /// Integer points near the small-integer stage's limit of 2^29 and on
    /// small grids (where cocircular and collinear cases are common), on
    /// both sides of the limit.
    #[test]
    fn small_integer_points_are_exact(
        v in proptest::collection::vec((-4i64..4, -4i64..4), 4),
        base in prop_oneof![Just(0i64), Just((1 << 29) - 4), Just(-(1 << 29) + 4), Just(1 << 29)],
        spread in prop_oneof![Just(1i64), Just(1 << 20), Just(1 << 26)]
    ) {
        let p: Vec<DVec2> = v
            .iter()
            .map(|&(x, y)| DVec2::new((base + x * spread) as f64, (y * spread - base) as f64))
            .collect();
        prop_assert_eq!(orient2d(p[0], p[1], p[2]), orient_oracle(p[0], p[1], p[2]));
        prop_assert_eq!(incircle(p[0], p[1], p[2], p[3]), incircle_oracle(p[0], p[1], p[2], p[3]));
    }

    /// Points near the circle with diameter a b (Thales' circle), nudged by
    /// ulps, and random ones, against exact rational arithmetic.
    #[test]
    fn diametral_circle_is_exact(
        ax in -1.0f64..1.0, ay in -1.0f64..1.0, bx in -1.0f64..1.0, by in -1.0f64..1.0,
        t in 0.0f64..std::f64::consts::TAU, nx in -3i64..=3, ny in -3i64..=3,
        s in scale_strategy(), random in proptest::bool::ANY
    ) {
        let (a, b) = (DVec2::new(ax, ay) * s, DVec2::new(bx, by) * s);
        let m = (a + b) * 0.5;
        let r = (b - a).length() * 0.5;
        let c = if random { DVec2::new(bx * t, ay - t) * s } else { m + DVec2::new(t.cos(), t.sin()) * r };
        let c = DVec2::new(nudge(c.x, nx), nudge(c.y, ny));
        prop_assume!(petal_predicates::check_points(&[a, b, c]).is_ok());
        let ((ax, ay), (bx, by), (cx, cy)) = (ex(a), ex(b), ex(c));
        let dot = (&ax - &cx) * (&bx - &cx) + (&ay - &cy) * (&by - &cy);
        let want = match dot.sign() {
            num_bigint::Sign::Minus => CircleSide::Inside,
            num_bigint::Sign::NoSign => CircleSide::On,
            num_bigint::Sign::Plus => CircleSide::Outside,
        };
        prop_assert_eq!(petal_predicates::in_diametral_circle(a, b, c), want);
    }

    #[test]
    fn incircle_random(
        v in proptest::collection::vec((-1e3f64..1e3, -1e3f64..1e3), 4), s in scale_strategy()
    ) {
        let p: Vec<DVec2> = v.iter().map(|&(x, y)| DVec2::new(x, y) * s).collect();
        prop_assume!(petal_predicates::check_points(&p).is_ok());
        prop_assert_eq!(incircle(p[0], p[1], p[2], p[3]), incircle_oracle(p[0], p[1], p[2], p[3]));
    }
}

// --- segment and triangle tests against an independent rational oracle -----

/// Common points of two integer segments, as parameters along each, by exact
/// i128 rational arithmetic (no orientation predicate involved).
fn segment_oracle(
    a0: (i64, i64),
    a1: (i64, i64),
    b0: (i64, i64),
    b1: (i64, i64),
) -> SegmentRelation {
    let (dx, dy) = ((a1.0 - a0.0) as i128, (a1.1 - a0.1) as i128);
    let (ex_, ey) = ((b1.0 - b0.0) as i128, (b1.1 - b0.1) as i128);
    let (wx, wy) = ((b0.0 - a0.0) as i128, (b0.1 - a0.1) as i128);
    let denom = dx * ey - dy * ex_;
    let is_end = |num: i128, den: i128| num == 0 || num == den;
    if denom != 0 {
        // a0 + t d = b0 + u e ; t = (w x e)/denom, u = (w x d)/denom
        let (mut tn, mut un, mut den) = (wx * ey - wy * ex_, wx * dy - wy * dx, denom);
        if den < 0 {
            tn = -tn;
            un = -un;
            den = -den;
        }
        if tn < 0 || tn > den || un < 0 || un > den {
            return SegmentRelation::Disjoint;
        }
        return match (is_end(tn, den), is_end(un, den)) {
            (true, true) => SegmentRelation::TouchAtEndpoints,
            (false, false) => SegmentRelation::Crossing,
            _ => SegmentRelation::EndpointOnInterior,
        };
    }
    // Parallel: collinear only if w is parallel to d.
    if wx * dy - wy * dx != 0 {
        return SegmentRelation::Disjoint;
    }
    // Project on d: parameters of b0 and b1 along a, scaled by |d|^2.
    let len = dx * dx + dy * dy;
    let tb0 = wx * dx + wy * dy;
    let tb1 = ((b1.0 - a0.0) as i128) * dx + ((b1.1 - a0.1) as i128) * dy;
    let (lo, hi) = (tb0.min(tb1).max(0), tb0.max(tb1).min(len));
    match lo.cmp(&hi) {
        std::cmp::Ordering::Less => SegmentRelation::CollinearOverlap,
        std::cmp::Ordering::Equal => SegmentRelation::TouchAtEndpoints,
        std::cmp::Ordering::Greater => SegmentRelation::Disjoint,
    }
}

fn pt(p: (i64, i64), s: f64) -> DVec2 {
    DVec2::new(p.0 as f64 * s, p.1 as f64 * s)
}

fn small() -> impl Strategy<Value = (i64, i64)> {
    (-3i64..=3, -3i64..=3)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    /// A 7x7 grid makes collinear, touching and overlapping cases common.
    #[test]
    fn segment_relation_matches_oracle(
        a0 in small(), a1 in small(), b0 in small(), b1 in small(), s in scale_strategy()
    ) {
        prop_assume!(a0 != a1 && b0 != b1);
        let got = segment_relation(pt(a0, s), pt(a1, s), pt(b0, s), pt(b1, s));
        prop_assert_eq!(got, segment_oracle(a0, a1, b0, b1));
        // Symmetric in the two segments and in each one's direction.
        prop_assert_eq!(got, segment_relation(pt(b1, s), pt(b0, s), pt(a1, s), pt(a0, s)));
    }

    #[test]
    fn point_in_triangle_matches_oracle(
        v0 in small(), v1 in small(), v2 in small(), p in small(), s in scale_strategy()
    ) {
        let area2 = |a: (i64, i64), b: (i64, i64), c: (i64, i64)| (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
        prop_assume!(area2(v0, v1, v2) != 0);
        let v = [v0, v1, v2];
        let sgn = area2(v0, v1, v2).signum();
        let e: Vec<i64> = (0..3).map(|k| area2(v[(k + 1) % 3], v[(k + 2) % 3], p) * sgn).collect();
        let want = if let Some(k) = v.iter().position(|&q| q == p) {
            TrianglePosition::OnVertex(k)
        } else if e.iter().any(|&x| x < 0) {
            TrianglePosition::Outside
        } else if let Some(k) = e.iter().position(|&x| x == 0) {
            TrianglePosition::OnEdge(k)
        } else {
            TrianglePosition::Inside
        };
        prop_assert_eq!(point_in_triangle(pt(p, s), pt(v0, s), pt(v1, s), pt(v2, s)), want);
    }
}

#[test]
fn degenerate_segments_are_points() {
    let p = |x: f64, y: f64| DVec2::new(x, y);
    assert_eq!(
        segment_relation(p(1., 1.), p(1., 1.), p(0., 0.), p(2., 2.)),
        SegmentRelation::EndpointOnInterior
    );
    assert_eq!(
        segment_relation(p(1., 1.), p(1., 1.), p(1., 1.), p(1., 1.)),
        SegmentRelation::TouchAtEndpoints
    );
    assert_eq!(
        segment_relation(p(1., 1.), p(1., 1.), p(1., 0.), p(1., 0.)),
        SegmentRelation::Disjoint
    );
    assert_eq!(
        segment_relation(p(0., 0.), p(2., 2.), p(2., 2.), p(2., 2.)),
        SegmentRelation::TouchAtEndpoints
    );
}

#[test]
fn degenerate_triangle_positions() {
    let p = |x: f64, y: f64| DVec2::new(x, y);
    let (a, b, c) = (p(0., 0.), p(1., 0.), p(2., 0.));
    // (0.5, 0) lies inside both edge 2 (a b) and edge 1 (c a): the first in order wins.
    assert_eq!(
        point_in_triangle(p(0.5, 0.), a, b, c),
        TrianglePosition::OnEdge(1)
    );
    assert_eq!(
        point_in_triangle(p(1.5, 0.), a, b, c),
        TrianglePosition::OnEdge(0)
    );
    assert_eq!(
        point_in_triangle(p(1., 0.), a, b, c),
        TrianglePosition::OnVertex(1)
    );
    assert_eq!(
        point_in_triangle(p(0.5, 1.), a, b, c),
        TrianglePosition::Outside
    );
}

/// `BaseEdge::in_circle` is `incircle_ccw(a, b, c, d) == Inside`, exactly.
fn base_edge_agrees(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Result<(), TestCaseError> {
    let base = BaseEdge::new(a, b);
    let (sc, sd) = (base.subtended(c), base.subtended(d));
    let want = if orient_oracle(a, b, c) == Orientation::CounterClockwise {
        incircle_oracle(a, b, c, d) == CircleSide::Inside
    } else {
        incircle_ccw(a, b, c, d) == CircleSide::Inside
    };
    prop_assert_eq!(base.in_circle(c, &sc, d, &sd), want);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// Cocircular integer points (scaled, translated) with the fourth one
    /// nudged by ulps, in every order: the float comparison is undecided
    /// and must hand over, or decide right.
    #[test]
    fn base_edge_is_exact_near_circles(
        q in cocircular_quadruple()
    ) {
        let [a, b, c, d] = q;
        prop_assume!(petal_predicates::check_points(&[a, b, c, d]).is_ok());
        base_edge_agrees(a, b, c, d)?;
        base_edge_agrees(a, b, d, c)?;
    }

    /// Random points on either side of the base, and nearly on it.
    #[test]
    fn base_edge_is_exact_anywhere(
        a in (-1.0f64..1.0, -1.0f64..1.0), b in (-1.0f64..1.0, -1.0f64..1.0),
        c in (-1.0f64..1.0, -1.0f64..1.0), t in -0.5f64..1.5, n in -3i64..=3,
        s in scale_strategy()
    ) {
        let (a, b, c) = (DVec2::new(a.0, a.1) * s, DVec2::new(b.0, b.1) * s, DVec2::new(c.0, c.1) * s);
        // d on the base's line, moved by a few ulps: its cross product is
        // at the edge of certainty.
        let on = a + (b - a) * t;
        let d = DVec2::new(nudge(on.x, n), nudge(on.y, -n));
        prop_assume!(petal_predicates::check_points(&[a, b, c, d]).is_ok());
        base_edge_agrees(a, b, c, d)?;
        base_edge_agrees(a, b, d, c)?;
        base_edge_agrees(b, a, c, d)?;
    }

    /// Rounded points of one large circle, close together along it: the
    /// case of a constraint's pseudo-polygon on a curve.
    #[test]
    fn base_edge_is_exact_on_rounded_circles(
        start in 0u32..1_000_000, gaps in proptest::collection::vec(1u32..50, 3),
        s in scale_strategy()
    ) {
        let n = 4u32 << 20;
        let mut k = start;
        let mut pts = Vec::new();
        for g in std::iter::once(0).chain(gaps) {
            k += g;
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            pts.push(DVec2::new(t.cos() * s, t.sin() * s));
        }
        prop_assume!(petal_predicates::check_points(&pts).is_ok());
        let (a, b, c, d) = (pts[0], pts[3], pts[1], pts[2]);
        base_edge_agrees(a, b, c, d)?;
        base_edge_agrees(a, b, d, c)?;
        base_edge_agrees(b, a, c, d)?;
    }
}

/// Many quadruples of rounded points a few steps apart on a circle of 2^24
/// steps: the float comparison alone gets about one in a thousand wrong
/// here (measured with its bound set to zero), so every one of those must
/// be handed over.
#[test]
fn base_edge_is_exact_on_tightly_spaced_circle_points() {
    let mut seed = 12345u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let n = 1u64 << 24;
    let at = |k: u64| {
        let t = std::f64::consts::TAU * k as f64 / n as f64;
        DVec2::new(t.cos(), t.sin())
    };
    for _ in 0..20_000 {
        let mut k = (next() * n as f64) as u64;
        let mut pts = vec![at(k)];
        for _ in 0..3 {
            k += 1 + (next() * 3.0) as u64;
            pts.push(at(k));
        }
        // b -> a runs clockwise round the circle: c and d are on its left.
        let (a, b, c, d) = (pts[3], pts[0], pts[1], pts[2]);
        base_edge_agrees(a, b, c, d).unwrap();
        base_edge_agrees(a, b, d, c).unwrap();
        // And with the points on the right of the base.
        base_edge_agrees(b, a, c, d).unwrap();
    }
}

/// Whether `q` is the double nearest `num / den` (both scaled alike): no
/// neighbour of `q` is strictly nearer.
fn nearest(q: f64, num: &BigInt, den: &BigInt) -> bool {
    let miss = |x: f64| (num - exact(x) * den).abs();
    let own = miss(q);
    [step(q, true), step(q, false)]
        .into_iter()
        .filter(|x| x.is_finite())
        .all(|x| own <= miss(x))
}

fn intersection_oracle(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Option<[(BigInt, BigInt); 2]> {
    let ((ax, ay), (bx, by), (cx, cy), (dx, dy)) = (ex(a), ex(b), ex(c), ex(d));
    let (rx, ry, sx, sy) = (&bx - &ax, &by - &ay, &dx - &cx, &dy - &cy);
    let den = &rx * &sy - &ry * &sx;
    if den.is_zero() {
        return None;
    }
    let n = (&cx - &ax) * &sy - (&cy - &ay) * &sx;
    // x = ax + rx n / den, scaled by 2^1074 twice over in den: compare
    // num - q den with both scaled by 2^(3 * 1074).
    let scale = |v: &BigInt| v.clone();
    let den_s = &den << 1074usize;
    let num_x = scale(&(&ax * &den + &rx * &n)) << 1074usize;
    let num_y = scale(&(&ay * &den + &ry * &n)) << 1074usize;
    Some([(num_x, den_s.clone()), (num_y, den_s)])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    /// Random and near-parallel line pairs at scales across the accepted
    /// range: each coordinate is the double nearest the exact intersection.
    #[test]
    fn line_intersection_rounds_to_nearest(
        a in (-1e6f64..1e6, -1e6f64..1e6),
        b in (-1e6f64..1e6, -1e6f64..1e6),
        c in (-1e6f64..1e6, -1e6f64..1e6),
        t in 0.0f64..1.0,
        parallel in 0u32..3,
        nx in -8i64..8,
        ny in -8i64..8,
        s in scale_strategy(),
    ) {
        let p = |(x, y): (f64, f64)| DVec2::new(x * s, y * s);
        let (a, b, c) = (p(a), p(b), p(c));
        // Nearly parallel: d = c + (b - a) moved by a few ulps.
        let d = match parallel {
            0 => p((t * 1e6, (1.0 - t) * 1e6)),
            _ => {
                let d = c + (b - a);
                DVec2::new(nudge(d.x, nx), nudge(d.y, ny))
            }
        };
        prop_assume!(d.is_finite() && d.abs().max_element() < 1e300);
        match (line_intersection(a, b, c, d), intersection_oracle(a, b, c, d)) {
            (None, None) => {}
            (Some(q), Some([(nx_, dx_), (ny_, dy_)])) => {
                if q.is_finite() {
                    prop_assert!(nearest(q.x, &nx_, &dx_), "x {q} for {a} {b} {c} {d}");
                    prop_assert!(nearest(q.y, &ny_, &dy_), "y {q} for {a} {b} {c} {d}");
                }
            }
            (got, _) => prop_assert!(false, "parallel disagreement: {got:?} for {a} {b} {c} {d}"),
        }
    }
}

#[test]
fn line_intersection_of_three_segments_through_a_third() {
    let p = DVec2::new;
    let third = 1.0 / 3.0;
    let ab = line_intersection(p(0.0, 0.0), p(1.0, 1.0), p(0.0, 1.0), p(1.0, -1.0)).unwrap();
    let ac = line_intersection(p(0.0, 0.0), p(1.0, 1.0), p(1.0, 0.0), p(0.0, 0.5)).unwrap();
    let bc = line_intersection(p(0.0, 1.0), p(1.0, -1.0), p(1.0, 0.0), p(0.0, 0.5)).unwrap();
    assert_eq!(ab, p(third, third));
    assert_eq!(ac, p(third, third));
    assert_eq!(bc, p(third, third));
}
