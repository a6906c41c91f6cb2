//! A point of a polygon's kernel, by Seidel's randomized incremental linear
//! programming over the half-planes of its edges, then verified exactly.

use petal_predicates::{orient2d, DVec2, Orientation};

use crate::scan::check_star;
use crate::{ccw_order, Cycle, PolygonError};

/// `normal . x <= offset` with a unit `normal`: the closed side of an edge
/// line the kernel lies on. Unit normals make the violation tolerance and
/// the line's parametrisation free of square roots in the inner loops.
#[derive(Clone, Copy, Debug, PartialEq)]
struct HalfPlane {
    normal: DVec2,
    offset: f64,
}

/// The half-plane left of counter-clockwise edge `k`.
fn edge_plane(points: &[DVec2], order: Cycle, k: usize) -> HalfPlane {
    let (a, b) = (points[order.at(k)], points[order.at(k + 1)]);
    let normal = -(b - a).perp();
    let normal = normal / normal.length();
    HalfPlane {
        normal,
        offset: normal.dot(a),
    }
}

/// The half-planes of all edges in a random order (repeatable: seeded by
/// the input), built in one pass by the inside-out Fisher–Yates shuffle so
/// that each plane is written once and no permutation is kept.
fn shuffled_planes(points: &[DVec2], order: Cycle) -> Vec<HalfPlane> {
    let n = points.len();
    let mut rng = (0..16).fold(0x9E37_79B9_7F4A_7C15u64 ^ n as u64, |h, s| {
        let p = points[s * (n - 1) / 15];
        (h ^ p.x.to_bits() ^ p.y.to_bits().rotate_left(29)).wrapping_mul(0x100_0000_01B3)
    }) | 1;
    let mut planes: Vec<HalfPlane> = Vec::with_capacity(n);
    for k in 0..n {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        // A uniform index in 0..=k by multiply-shift (no division).
        let j = ((u128::from(rng) * (k as u128 + 1)) >> 64) as usize;
        let plane = edge_plane(points, order, k);
        if j == k {
            planes.push(plane);
        } else {
            planes.push(planes[j]);
            planes[j] = plane;
        }
    }
    planes
}

/// The interval `[lo, hi]` of `t` for which `base + t * dir` satisfies every
/// plane, or `None` when one of them is parallel to the line and misses it.
/// Branch-free with two independent accumulators: the signs of the planes
/// along the line are unpredictable, and a single min/max chain would wait
/// on every division.
fn line_interval(planes: &[HalfPlane], base: DVec2, dir: DVec2) -> Option<(f64, f64)> {
    let mut lo = [f64::NEG_INFINITY; 2];
    let mut hi = [f64::INFINITY; 2];
    let mut parallel_miss = false;
    let mut step = |lane: usize, p: &HalfPlane| {
        let a = p.normal.dot(dir);
        let b = p.offset - p.normal.dot(base);
        let t = b / a;
        // Masks instead of branches: `t` bounds from above where a > 0 and
        // from below where a < 0; elsewhere it becomes the neutral bound.
        let up = u64::from(a > 0.0).wrapping_neg();
        let down = u64::from(a < 0.0).wrapping_neg();
        let t_up = f64::from_bits((t.to_bits() & up) | (f64::INFINITY.to_bits() & !up));
        let t_down = f64::from_bits((t.to_bits() & down) | (f64::NEG_INFINITY.to_bits() & !down));
        hi[lane] = hi[lane].min(t_up);
        lo[lane] = lo[lane].max(t_down);
        parallel_miss |= a == 0.0 && b < 0.0;
    };
    let mut pairs = planes.chunks_exact(2);
    for pair in &mut pairs {
        step(0, &pair[0]);
        step(1, &pair[1]);
    }
    if let [last] = pairs.remainder() {
        step(0, last);
    }
    if parallel_miss {
        return None;
    }
    let (lo, hi) = (lo[0].max(lo[1]), hi[0].min(hi[1]));
    (lo <= hi).then_some((lo, hi))
}

/// The optima of each of `objectives` over the half-planes, within
/// `[lo, hi]` (the polygon's bounding box, which contains the kernel), or
/// the position in `planes` at which the region was found empty.
///
/// Seidel's algorithm, for several objectives in one pass: add the
/// half-planes in random order; while an objective's optimum satisfies the
/// new plane it stays optimal, otherwise the new optimum lies on the new
/// line and is a one-dimensional problem over the planes added before.
/// Each plane causes that O(i) work with probability at most 2/i per
/// objective, so the expected time is linear. The feasible interval on the
/// line does not depend on the objective, so objectives that the same
/// plane cuts off share one interval. Floating point: the answers are
/// candidates that the caller verifies exactly.
fn seidel<const K: usize>(
    planes: &[HalfPlane],
    objectives: [DVec2; K],
    lo: DVec2,
    hi: DVec2,
) -> Result<[DVec2; K], usize> {
    let corner = |d: f64, l: f64, h: f64| if d >= 0.0 { h } else { l };
    let mut x = objectives.map(|o| DVec2::new(corner(o.x, lo.x, hi.x), corner(o.y, lo.y, hi.y)));
    // The violation tolerance, relative to the optimum's magnitude and the
    // polygon's size (never an absolute amount: a polygon 1e-15 across is
    // as good as one 1 across).
    let extent = (hi - lo).max_element();
    let tolerance = |x: DVec2| 1e-12 * (x.length() + extent);
    let mut slack = x.map(tolerance);
    let box_planes = [
        HalfPlane {
            normal: DVec2::X,
            offset: hi.x,
        },
        HalfPlane {
            normal: -DVec2::X,
            offset: -lo.x,
        },
        HalfPlane {
            normal: DVec2::Y,
            offset: hi.y,
        },
        HalfPlane {
            normal: -DVec2::Y,
            offset: -lo.y,
        },
    ];
    for (i, h) in planes.iter().enumerate() {
        let cut: [bool; K] = std::array::from_fn(|j| h.normal.dot(x[j]) > h.offset + slack[j]);
        if !cut.contains(&true) {
            continue;
        }
        // On the line normal . x = offset: x(t) = base + t * dir.
        let base = h.normal * h.offset;
        let dir = h.normal.perp();
        let (t_lo, t_hi) = match (
            line_interval(&box_planes, base, dir),
            line_interval(&planes[..i], base, dir),
        ) {
            (Some((a, b)), Some((c, d))) if a.max(c) <= b.min(d) => (a.max(c), b.min(d)),
            _ => return Err(i),
        };
        for j in 0..K {
            if cut[j] {
                let t = if objectives[j].dot(dir) >= 0.0 {
                    t_hi
                } else {
                    t_lo
                };
                x[j] = base + dir * t;
                slack[j] = tolerance(x[j]);
            }
        }
    }
    Ok(x)
}

/// A point strictly inside the kernel of a simple polygon (the points that
/// see all of it), in expected linear time; the point to give
/// [`crate::triangulate_star_shaped`].
///
/// The kernel is the intersection of the inner half-planes of the edges.
/// Linear programming (Seidel's randomized incremental algorithm, seeded by
/// the input so the answer is repeatable) finds its extreme points in six
/// directions in floating point (four in one pass, then two more across
/// the first two); their mean is the candidate, and it is
/// returned only after the exact checks of `triangulate_star_shaped` accept
/// it (strictly inside every edge's half-plane, and the polygon winds once
/// around it).
///
/// # Errors
/// The checks of the points and orientation;
/// [`PolygonError::NoKernel`] when the half-planes have no common point, or
/// when the kernel is so thin (narrower than rounding) that the candidate
/// misses its interior, naming the edge at which it was found empty or the
/// first edge the candidate failed; the star-shaped checks' errors when the
/// polygon is not simple around the candidate.
///
/// ```
/// use petal_polygon::{kernel_point, triangulate_star_shaped, PolygonError, DVec2};
/// // An L: the kernel is the corner square.
/// let l = [(0., 0.), (4., 0.), (4., 1.), (1., 1.), (1., 4.), (0., 4.)].map(|(x, y)| DVec2::new(x, y));
/// let k = kernel_point(&l).unwrap();
/// assert!(k.x > 0.0 && k.x < 1.0 && k.y > 0.0 && k.y < 1.0);
/// assert_eq!(triangulate_star_shaped(&l, k).unwrap().triangles.len(), 4);
/// // A U is not star-shaped.
/// let u = [(0., 0.), (3., 0.), (3., 3.), (2., 3.), (2., 1.), (1., 1.), (1., 3.), (0., 3.)]
///     .map(|(x, y)| DVec2::new(x, y));
/// assert!(matches!(kernel_point(&u), Err(PolygonError::NoKernel { .. })));
/// ```
pub fn kernel_point(points: &[DVec2]) -> Result<DVec2, PolygonError> {
    let (order, orientation) = ccw_order(points)?;
    let input_edge = |k: usize| {
        // Counter-clockwise edge k runs order.at(k) -> order.at(k + 1).
        let (a, b) = (order.at(k), order.at(k + 1));
        if orientation == Orientation::CounterClockwise {
            a
        } else {
            b
        }
    };
    let (lo, hi) = points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    );
    let planes = shuffled_planes(points, order);
    // The shuffle keeps no permutation: the edge of a plane at which the
    // region was found empty is found again by recomputing the planes
    // (only on this error path; an edge with the same plane is as good).
    let empty_at = |i: usize| {
        let k = (0..points.len())
            .find(|&k| edge_plane(points, order, k) == planes[i])
            .unwrap_or(0);
        PolygonError::NoKernel {
            edge: input_edge(k),
        }
    };
    // Extreme points in a direction off the axes, its opposite and two
    // more directions, then across the segment the first two span (where
    // the kernel is widest).
    let d = DVec2::new(1.0, 0.3125);
    let [p, q, e, f] = seidel(
        &planes,
        [d, -d, DVec2::new(-0.427, 1.0), DVec2::new(0.371, -1.0)],
        lo,
        hi,
    )
    .map_err(empty_at)?;
    let across = if p == q { d.perp() } else { (q - p).perp() };
    let [r, s] = seidel(&planes, [across, -across], lo, hi).map_err(empty_at)?;
    let found = [p, q, r, s, e, f];
    drop(planes);
    // The centroid of the largest triangle on them: a triangle of kernel
    // points has its interior inside the kernel's.
    let mut best = (0.0, DVec2::ZERO);
    for i in 0..found.len() {
        for j in i + 1..found.len() {
            for k in j + 1..found.len() {
                let area = (found[j] - found[i]).perp_dot(found[k] - found[i]).abs();
                if area > best.0 {
                    best = (area, (found[i] + found[j] + found[k]) / 3.0);
                }
            }
        }
    }
    // A coordinate that should be 0 comes out of the arithmetic as a
    // residue like 1e-52, below the range the exact predicates accept:
    // flushed to 0 (a move far smaller than any kernel the check below
    // could accept around it).
    let flush = |v: f64| {
        if v.abs() < petal_predicates::MIN_MAGNITUDE {
            0.0
        } else {
            v
        }
    };
    let candidate = DVec2::new(flush(best.1.x), flush(best.1.y));
    if best.0 == 0.0 {
        // All on one line: the kernel has no interior.
        return Err(PolygonError::NoKernel {
            edge: input_edge(0),
        });
    }
    verify(points, order, orientation, candidate, input_edge)
}

fn verify(
    points: &[DVec2],
    order: Cycle,
    orientation: Orientation,
    candidate: DVec2,
    input_edge: impl Fn(usize) -> usize,
) -> Result<DVec2, PolygonError> {
    let n = points.len();
    if let Some(k) = (0..n).find(|&k| {
        orient2d(points[order.at(k)], points[order.at(k + 1)], candidate)
            != Orientation::CounterClockwise
    }) {
        return Err(PolygonError::NoKernel {
            edge: input_edge(k),
        });
    }
    check_star(points, order, orientation, candidate)?;
    Ok(candidate)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A star around the origin with `n` vertices.
    fn star(n: usize) -> Vec<DVec2> {
        (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                let r = 1.0 + 0.5 * ((i * 7919 % 13) as f64 / 13.0);
                DVec2::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    #[test]
    fn the_shuffle_is_a_repeatable_permutation_of_the_planes() {
        for n in [5, 1000, 40_000] {
            let pts = star(n);
            let (order, _) = ccw_order(&pts).unwrap();
            let planes = shuffled_planes(&pts, order);
            assert_eq!(
                planes,
                shuffled_planes(&pts, order),
                "not repeatable at {n}"
            );
            let key = |p: &HalfPlane| {
                (
                    p.normal.x.to_bits(),
                    p.normal.y.to_bits(),
                    p.offset.to_bits(),
                )
            };
            let mut got: Vec<_> = planes.iter().map(key).collect();
            let mut want: Vec<_> = (0..n).map(|k| key(&edge_plane(&pts, order, k))).collect();
            // Shuffled: the first planes are not the first edges.
            if n >= 1000 {
                assert_ne!(got[..20], want[..20], "unshuffled at {n}");
            }
            got.sort_unstable();
            want.sort_unstable();
            assert_eq!(got, want, "not a permutation at {n}");
        }
    }

    #[test]
    fn kernel_point_of_a_large_star_is_in_its_kernel() {
        let pts = star(100_000);
        let k = kernel_point(&pts).unwrap();
        let n = pts.len();
        for i in 0..n {
            assert_ne!(
                orient2d(pts[i], pts[(i + 1) % n], k),
                Orientation::Clockwise
            );
        }
    }
}
