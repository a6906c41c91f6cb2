//! A point of a polygon's kernel, by Seidel's randomized incremental linear
//! programming over the half-planes of its edges, then verified exactly.

use petal_predicates::{orient2d, DVec2, Orientation};

use crate::scan::check_star;
use crate::{ccw_order, Cycle, PolygonError};

/// `normal . x <= offset`, the closed side of an edge line the kernel lies on.
#[derive(Clone, Copy, Debug)]
struct HalfPlane {
    normal: DVec2,
    offset: f64,
}

/// The optimum of `objective . x` over the half-planes, within `[lo, hi]`
/// (the polygon's bounding box, which contains the kernel), or the index of
/// a half-plane at which the region was found empty.
///
/// Seidel's algorithm: add the half-planes in random order; while the
/// current optimum satisfies the new one it stays optimal, otherwise the new
/// optimum lies on the new line and is a one-dimensional problem over the
/// half-planes added before. Each half-plane causes that O(i) work with
/// probability at most 2/i, so the expected time is linear. Floating point:
/// the answer is a candidate that the caller verifies exactly.
/// `planes` come already in the random order (so both passes read memory
/// in sequence); `ids` gives each one's edge, for the error.
fn seidel(
    planes: &[HalfPlane],
    ids: &[usize],
    objective: DVec2,
    lo: DVec2,
    hi: DVec2,
) -> Result<DVec2, usize> {
    let corner = |d: f64, l: f64, h: f64| if d >= 0.0 { h } else { l };
    let mut x = DVec2::new(
        corner(objective.x, lo.x, hi.x),
        corner(objective.y, lo.y, hi.y),
    );
    for (i, &h) in planes.iter().enumerate() {
        let scale = h.normal.length() * (x.length() + 1.0);
        if h.normal.dot(x) <= h.offset + 1e-12 * scale {
            continue;
        }
        // On the line normal . x = offset: x(t) = base + t * dir.
        let len2 = h.normal.length_squared();
        let base = h.normal * (h.offset / len2);
        let dir = h.normal.perp();
        let (mut t_lo, mut t_hi) = (f64::NEG_INFINITY, f64::INFINITY);
        let mut restrict = |normal: DVec2, offset: f64| -> bool {
            let a = normal.dot(dir);
            let b = offset - normal.dot(base);
            if a > 0.0 {
                t_hi = t_hi.min(b / a);
            } else if a < 0.0 {
                t_lo = t_lo.max(b / a);
            } else if b < 0.0 {
                return false;
            }
            true
        };
        let box_planes = [
            (DVec2::X, hi.x),
            (-DVec2::X, -lo.x),
            (DVec2::Y, hi.y),
            (-DVec2::Y, -lo.y),
        ];
        let feasible = box_planes.iter().all(|&(nrm, off)| restrict(nrm, off))
            && planes[..i].iter().all(|p| restrict(p.normal, p.offset));
        if !feasible || t_lo > t_hi {
            return Err(ids[i]);
        }
        let t = if objective.dot(dir) >= 0.0 {
            t_hi
        } else {
            t_lo
        };
        x = base + dir * t;
    }
    Ok(x)
}

/// A point strictly inside the kernel of a simple polygon (the points that
/// see all of it), in expected linear time; the point to give
/// [`crate::triangulate_star_shaped`].
///
/// The kernel is the intersection of the inner half-planes of the edges.
/// Linear programming (Seidel's randomized incremental algorithm, seeded by
/// the input so the answer is repeatable) finds its extreme points in four
/// directions in floating point; their mean is the candidate, and it is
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
    let n = points.len();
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
    let planes: Vec<HalfPlane> = (0..n)
        .map(|k| {
            let (a, b) = (points[order.at(k)], points[order.at(k + 1)]);
            // Left of a -> b: (b - a).perp() . (x - a) >= 0.
            let normal = -(b - a).perp();
            HalfPlane {
                normal,
                offset: normal.dot(a),
            }
        })
        .collect();
    let (lo, hi) = points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    );
    let mut shuffled: Vec<usize> = (0..n).collect();
    let mut rng = points.iter().fold(0x9E37_79B9_7F4A_7C15u64, |h, p| {
        (h ^ p.x.to_bits() ^ p.y.to_bits().rotate_left(29)).wrapping_mul(0x100_0000_01B3)
    }) | 1;
    for i in (1..n).rev() {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        shuffled.swap(i, (rng % (i as u64 + 1)) as usize);
    }
    let in_order: Vec<HalfPlane> = shuffled.iter().map(|&k| planes[k]).collect();
    drop(planes);
    let solve = |d: DVec2| {
        seidel(&in_order, &shuffled, d, lo, hi).map_err(|k| PolygonError::NoKernel {
            edge: input_edge(k),
        })
    };
    // Extreme points in a direction off the axes and its opposite, then
    // across the segment they span (where the kernel is widest), then in
    // two more directions.
    let d = DVec2::new(1.0, 0.3125);
    let (p, q) = (solve(d)?, solve(-d)?);
    let across = if p == q { d.perp() } else { (q - p).perp() };
    let mut found = vec![p, q, solve(across)?, solve(-across)?];
    for d in [DVec2::new(-0.427, 1.0), DVec2::new(0.371, -1.0)] {
        found.push(solve(d)?);
    }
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
    let candidate = best.1;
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
