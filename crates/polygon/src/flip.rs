//! The Delaunay post-pass: Lawson's edge flips with the exact incircle test.

use petal_predicates::{incircle_ccw, CircleSide, DVec2};

use crate::Defect;

const NONE: usize = usize::MAX;

/// Turns a triangulation into the constrained Delaunay triangulation of the
/// same region, in place, by Lawson's flips: an edge shared by two
/// triangles is flipped while the far vertex of one lies strictly inside the
/// other's circumcircle. Edges used by one triangle only (the polygon's
/// sides, a pocket's lid) are constraints and never flip. Returns the number
/// of flips.
///
/// Every test is the exact incircle predicate, so the result is exactly
/// constrained Delaunay; where four vertices are cocircular no flip is made.
/// Each flip raises the triangles' sorted angle list, so the pass ends on
/// every input; it is linear on the scans' typical output and quadratic at
/// worst (a fan that must turn into a strip).
///
/// # Errors
/// [`Defect::BadIndex`], [`Defect::NotCounterClockwise`], and
/// [`Defect::OverlappingEdge`] for an edge used twice in the same direction
/// or more than twice (the triangles overlap), checked before anything
/// changes.
///
/// ```
/// use petal_polygon::{make_delaunay, triangulate_star_shaped, DVec2};
/// // A fan from the kernel corner of a wide convex polygon is far from Delaunay.
/// let pts: Vec<DVec2> = (0..12)
///     .map(|i| {
///         let a = std::f64::consts::TAU * i as f64 / 12.0;
///         DVec2::new(3.0 * a.cos(), a.sin())
///     })
///     .collect();
/// let mut t = triangulate_star_shaped(&pts, DVec2::ZERO).unwrap().triangles;
/// make_delaunay(&pts, &mut t).unwrap();
/// assert_eq!(make_delaunay(&pts, &mut t), Ok(0)); // already Delaunay
/// ```
pub fn make_delaunay(points: &[DVec2], triangles: &mut [[usize; 3]]) -> Result<usize, Defect> {
    for (i, t) in triangles.iter().enumerate() {
        crate::check::check_one(points, i, t)?;
    }
    let mut neighbor = link(triangles)?;
    let mut stack: Vec<usize> = (0..3 * triangles.len()).collect();
    let mut flips = 0;
    while let Some(side) = stack.pop() {
        let twin = neighbor[side];
        if twin == NONE {
            continue;
        }
        let (t, k) = (side / 3, side % 3);
        let (u, j) = (twin / 3, twin % 3);
        let [c, a, b] = rotated(triangles[t], k);
        let d = triangles[u][j];
        if incircle_ccw(points[c], points[a], points[b], points[d]) != CircleSide::Inside {
            continue;
        }
        // t = (c, a, b) and u = (d, b, a) become t = (c, a, d), u = (d, b, c).
        // Outer neighbours, named by the edge they share.
        let ca = neighbor[3 * t + (k + 2) % 3];
        let bc = neighbor[3 * t + (k + 1) % 3];
        let ad = neighbor[3 * u + (j + 1) % 3];
        let db = neighbor[3 * u + (j + 2) % 3];
        triangles[t] = [c, a, d];
        triangles[u] = [d, b, c];
        // t: edge 0 (a, d), edge 1 (d, c) shared with u, edge 2 (c, a).
        // u: edge 0 (b, c), edge 1 (c, d) shared with t, edge 2 (d, b).
        let mut set = |side: usize, other: usize| {
            neighbor[side] = other;
            if other != NONE {
                neighbor[other] = side;
            }
        };
        set(3 * t, ad);
        set(3 * t + 2, ca);
        set(3 * u, bc);
        set(3 * u + 2, db);
        neighbor[3 * t + 1] = 3 * u + 1;
        neighbor[3 * u + 1] = 3 * t + 1;
        stack.extend([3 * t, 3 * t + 2, 3 * u, 3 * u + 2]);
        flips += 1;
    }
    Ok(flips)
}

/// The triangle's corners starting at corner `k`.
fn rotated(t: [usize; 3], k: usize) -> [usize; 3] {
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

/// For every side `3 * t + k` (the edge opposite corner `k`), the side of the
/// other triangle on that edge, or `NONE`.
fn link(triangles: &[[usize; 3]]) -> Result<Vec<usize>, Defect> {
    let mut sides: Vec<(usize, usize, usize)> = Vec::with_capacity(3 * triangles.len());
    for (t, v) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (v[(k + 1) % 3], v[(k + 2) % 3]);
            sides.push((a.min(b), a.max(b), 3 * t + k));
        }
    }
    sides.sort_unstable();
    let mut neighbor = vec![NONE; 3 * triangles.len()];
    let from = |side: usize| triangles[side / 3][(side % 3 + 1) % 3];
    let mut i = 0;
    while i < sides.len() {
        let mut j = i + 1;
        while j < sides.len() && sides[j].0 == sides[i].0 && sides[j].1 == sides[i].1 {
            j += 1;
        }
        let (lo, hi) = (sides[i].0, sides[i].1);
        match j - i {
            1 => {}
            2 if from(sides[i].2) != from(sides[i + 1].2) => {
                neighbor[sides[i].2] = sides[i + 1].2;
                neighbor[sides[i + 1].2] = sides[i].2;
            }
            _ => {
                let (f, t) = if from(sides[i].2) == lo {
                    (lo, hi)
                } else {
                    (hi, lo)
                };
                return Err(Defect::OverlappingEdge { from: f, to: t });
            }
        }
        i = j;
    }
    Ok(neighbor)
}
