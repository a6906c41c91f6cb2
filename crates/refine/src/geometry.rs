//! The measures refinement decides by, and where its Steiner points go.
//!
//! Decisions (is a triangle bad, where does its point go) are made in
//! floating point, as in Triangle: they choose among valid meshes and never
//! decide validity, which the mesh's exact checks keep. The final report
//! measures the output again.

use petal_predicates::DVec2;

/// The shape of a triangle, as refinement needs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Shape {
    /// `sin^2` of the smallest angle.
    pub sin2_min: f64,
    /// The shortest edge's squared length.
    pub shortest2: f64,
    /// Twice the signed area.
    pub area2: f64,
    /// The corner opposite the shortest edge (the smallest angle's corner).
    pub smallest_corner: usize,
}

/// The shape of the counter-clockwise triangle `p`.
pub(crate) fn shape(p: [DVec2; 3]) -> Shape {
    // Edge k is opposite corner k. Written out, not as index arithmetic
    // and a `min_by`: refinement asks this of every triangle it makes, and
    // the plain form is half the instructions.
    let (e0, e1, e2) = (p[2] - p[1], p[0] - p[2], p[1] - p[0]);
    let len2 = [
        e0.length_squared(),
        e1.length_squared(),
        e2.length_squared(),
    ];
    let area2 = e2.perp_dot(-e1);
    // The first of equal lengths, as `min_by` gave; NaN lengths (a
    // degenerate input's) leave corner 0.
    let smallest_corner = if len2[1] < len2[0] {
        if len2[2] < len2[1] {
            2
        } else {
            1
        }
    } else if len2[2] < len2[0] {
        2
    } else {
        0
    };
    // The smallest angle is between the two longer edges:
    // sin^2 = cross^2 / (|u|^2 |w|^2).
    let (u, w) = match smallest_corner {
        0 => (len2[1], len2[2]),
        1 => (len2[2], len2[0]),
        _ => (len2[0], len2[1]),
    };
    let sin2_min = if u > 0.0 && w > 0.0 {
        (area2 * area2) / (u * w)
    } else {
        0.0
    };
    Shape {
        sin2_min,
        shortest2: len2[smallest_corner],
        area2,
        smallest_corner,
    }
}

/// The angle bounds a triangle must meet, the one test of them: `sin^2`
/// of its smallest angle and the cosine of its largest (when bounded), both
/// from below, each a little inside the bound asked for.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AngleBounds {
    pub sin2_min: f64,
    pub cos_max: Option<f64>,
}

impl AngleBounds {
    /// Whether the triangle `points`, of shape `s`, meets both bounds.
    pub(crate) fn admit(&self, points: [DVec2; 3], s: &Shape) -> bool {
        s.sin2_min >= self.sin2_min && self.cos_max.is_none_or(|c| largest_angle_cos(points) >= c)
    }
}

/// The cosine of the largest angle of the triangle `p` (at the corner
/// opposite its longest edge).
pub(crate) fn largest_angle_cos(p: [DVec2; 3]) -> f64 {
    let len2 = [0, 1, 2].map(|k| (p[(k + 2) % 3] - p[(k + 1) % 3]).length_squared());
    let k = (0..3)
        .max_by(|&i, &j| len2[i].total_cmp(&len2[j]))
        .unwrap_or(0);
    let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
    u.dot(w) / (u.length_squared() * w.length_squared()).sqrt()
}

/// The circumcentre of `a b c`, computed relative to `a` (the usual
/// formula; for a degenerate triangle it is not finite).
pub(crate) fn circumcenter(a: DVec2, b: DVec2, c: DVec2) -> DVec2 {
    let (u, w) = (b - a, c - a);
    let d = 2.0 * u.perp_dot(w);
    let (lu, lw) = (u.length_squared(), w.length_squared());
    a + DVec2::new(w.y * lu - u.y * lw, u.x * lw - w.x * lu) / d
}

/// Üngör's off-centre for the triangle with shortest edge `p -> q` (the
/// triangle on its left) and circumcentre `cc`: the point on the bisector
/// of `p q`, on the triangle's side, from which `p q` subtends the bound
/// angle, so that the new triangle on `p q` just meets it; the circumcentre
/// when that is nearer. `offset` is the distance from the edge's midpoint
/// in units of `|p q|` (see [`off_center_offset`]).
pub(crate) fn off_center(p: DVec2, q: DVec2, cc: DVec2, offset: f64) -> DVec2 {
    let m = (p + q) * 0.5;
    let d = q - p;
    // Left of p -> q, as long as the edge.
    let normal = DVec2::new(-d.y, d.x);
    let candidate = m + normal * offset;
    if (candidate - m).length_squared() < (cc - m).length_squared() {
        candidate
    } else {
        cc
    }
}

/// The off-centre's distance from the shortest edge, per unit of its
/// length, for a bound `min_angle` (radians): `cot(angle / 2) / 2` makes the
/// apex angle exactly the bound; like Triangle 1.6 we take 0.475 instead of
/// 0.5, which keeps the new triangle a little better than the bound.
pub(crate) fn off_center_offset(min_angle: f64) -> f64 {
    let c = min_angle.cos();
    0.475 * ((1.0 + c) / (1.0 - c)).sqrt()
}

/// `tan(angle / 2)` of the petal whose far point is the off-centre of
/// [`off_center_offset`]: that point is `cot(angle / 2) / 2` edge lengths
/// from the edge, so `tan(angle / 2) = tan(min_angle / 2) / 0.95`.
pub(crate) fn petal_tan_half(min_angle: f64) -> f64 {
    (0.5 * min_angle).tan() / 0.95
}

/// Where to split the subsegment `a b`: at the midpoint, or, when exactly
/// one end (`shell_from`: 0 for `a`, 1 for `b`) is an input vertex, on the
/// concentric shell around it whose radius is the power of two nearest the
/// middle (between a third and two thirds of the length). Shells keep the
/// subsegments at an input vertex all the same length, so splitting around
/// a small input angle stops instead of cascading (Ruppert; Shewchuk,
/// "Delaunay refinement algorithms for triangular mesh generation", 2002).
pub(crate) fn split_point(a: DVec2, b: DVec2, shell_from: Option<usize>) -> DVec2 {
    let length = (b - a).length();
    let t = match shell_from {
        Some(end) if length.is_finite() && length > 0.0 => {
            let mut radius = 1.0f64;
            while length > 3.0 * radius {
                radius *= 2.0;
            }
            while length < 1.5 * radius {
                radius *= 0.5;
            }
            let t = radius / length;
            if end == 0 {
                t
            } else {
                1.0 - t
            }
        }
        _ => 0.5,
    };
    if t == 0.5 {
        (a + b) * 0.5
    } else {
        a + (b - a) * t
    }
}

/// The smallest and largest angles of a triangle, in degrees (for the
/// report; the bounds are checked exactly elsewhere).
pub(crate) fn angles_degrees(p: [DVec2; 3]) -> [f64; 3] {
    [0, 1, 2].map(|k| {
        let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
        u.perp_dot(w).abs().atan2(u.dot(w)).to_degrees()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_of_a_right_isosceles_triangle() {
        let s = shape([DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0)]);
        // 45 degrees: sin^2 = 1/2.
        assert!((s.sin2_min - 0.5).abs() < 1e-15);
        assert_eq!(s.area2, 1.0);
        assert_ne!(s.smallest_corner, 0);
    }

    /// Against the angles themselves: the smallest corner is one of the
    /// smallest angles, and `sin^2` is that angle's.
    fn agrees_with_the_angles(p: [DVec2; 3]) {
        let s = shape(p);
        let angles = angles_degrees(p);
        let least = angles.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            (angles[s.smallest_corner] - least).abs() < 1e-9,
            "{p:?}: corner {} of {angles:?}",
            s.smallest_corner
        );
        let sin2 = least.to_radians().sin().powi(2);
        assert!((s.sin2_min - sin2).abs() < 1e-9 * sin2.max(1e-300), "{p:?}");
        assert!((s.area2 - (p[1] - p[0]).perp_dot(p[2] - p[0])).abs() < 1e-15);
    }

    /// Ties: an equilateral triangle and an isosceles one in two rotations.
    #[test]
    fn shape_finds_the_smallest_angle_of_ties() {
        let h = 3f64.sqrt() / 2.0;
        agrees_with_the_angles([DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(0.5, h)]);
        agrees_with_the_angles([DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(0.5, 3.0)]);
        agrees_with_the_angles([DVec2::new(0.5, 3.0), DVec2::ZERO, DVec2::new(1.0, 0.0)]);
    }

    proptest::proptest! {
        #[test]
        fn shape_finds_the_smallest_angle(
            c in proptest::array::uniform6(0.0f64..1.0)
        ) {
            let p = [
                DVec2::new(c[0], c[1]),
                DVec2::new(c[2], c[3]),
                DVec2::new(c[4], c[5]),
            ];
            proptest::prop_assume!((p[1] - p[0]).perp_dot(p[2] - p[0]) > 1e-6);
            agrees_with_the_angles(p);
        }
    }

    #[test]
    fn circumcenter_is_equidistant() {
        let (a, b, c) = (
            DVec2::new(0.0, 0.0),
            DVec2::new(4.0, 0.0),
            DVec2::new(1.0, 3.0),
        );
        let o = circumcenter(a, b, c);
        let r = (o - a).length();
        assert!(((o - b).length() - r).abs() < 1e-12);
        assert!(((o - c).length() - r).abs() < 1e-12);
    }

    #[test]
    fn off_center_makes_the_bound_angle_on_the_short_edge() {
        let (p, q) = (DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0));
        // A long thin triangle: its circumcentre is far away.
        let cc = circumcenter(p, q, DVec2::new(10.0, 0.2));
        let bound = 30f64.to_radians();
        let o = off_center(p, q, cc, off_center_offset(bound));
        assert!((o.x - 0.5).abs() < 1e-12 && o.y > 0.0);
        let apex = angles_degrees([p, q, o])[2];
        // 0.475 instead of 0.5: a little above the bound.
        assert!(apex > 30.0 && apex < 32.0, "{apex}");
        // A fat triangle keeps its circumcentre.
        let cc = circumcenter(p, q, DVec2::new(0.5, 0.8));
        assert_eq!(off_center(p, q, cc, off_center_offset(bound)), cc);
    }

    #[test]
    fn shells_are_powers_of_two_from_the_input_end() {
        let (a, b) = (DVec2::new(0.0, 0.0), DVec2::new(10.0, 0.0));
        assert_eq!(split_point(a, b, None), DVec2::new(5.0, 0.0));
        assert_eq!(split_point(a, b, Some(0)), DVec2::new(4.0, 0.0));
        assert_eq!(split_point(a, b, Some(1)), DVec2::new(6.0, 0.0));
        let short = DVec2::new(0.3, 0.0);
        let s = split_point(a, short, Some(0)).x;
        assert!(s == 0.125 || s == 0.0625 || s == 0.25, "{s}");
    }
}
