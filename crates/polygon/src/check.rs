//! The one checker every output goes through.
//!
//! Triangles tile a simple polygon exactly when every triangle is strictly
//! counter-clockwise and their oriented edges cancel in pairs, leaving
//! exactly the polygon's boundary: the sum of the triangles' indicator
//! functions is then the polygon's winding number, 1 inside and 0 outside,
//! so there is neither overlap nor gap. Linear time: no hashing.

use petal_predicates::{orient2d, DVec2, Orientation};

/// What is wrong with a claimed triangulation.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Defect {
    /// The wrong number of triangles.
    #[error("{found} triangles, expected {expected}")]
    WrongCount {
        /// How many a triangulation of the polygon has.
        expected: usize,
        /// How many there are.
        found: usize,
    },
    /// A triangle names a vertex that does not exist.
    #[error("triangle {triangle} names vertex {vertex}, which does not exist")]
    BadIndex {
        /// The triangle's index.
        triangle: usize,
        /// The vertex index.
        vertex: usize,
    },
    /// A triangle is not strictly counter-clockwise.
    #[error("triangle {triangle} is not strictly counter-clockwise")]
    NotCounterClockwise {
        /// The triangle's index.
        triangle: usize,
    },
    /// An edge is left over: the triangles do not tile the polygon.
    #[error("the edge {from} -> {to} is left over: the triangles do not tile the polygon")]
    UnmatchedEdge {
        /// The edge's first vertex.
        from: usize,
        /// Its second vertex.
        to: usize,
    },
    /// An edge is used twice the same way round: triangles overlap.
    #[error("the edge {from} -> {to} is used by two triangles the same way round, or by more than two: the triangles overlap")]
    OverlappingEdge {
        /// The edge's first vertex.
        from: usize,
        /// Its second vertex.
        to: usize,
    },
    /// The hull turns right, doubles back or repeats a vertex.
    #[error("the hull turns right, doubles back or repeats a vertex at vertex {vertex}")]
    HullNotConvex {
        /// The vertex index.
        vertex: usize,
    },
    /// Too many vertices for the checker's 32-bit indices (as for every
    /// entry point of this crate).
    #[error("{count} vertices are too many to check (vertices are indexed with 32 bits)")]
    TooLarge {
        /// How many there are.
        count: usize,
    },
    /// The hull winds other than once.
    #[error("the hull winds {times} times around, not once")]
    HullWinding {
        /// How many times.
        times: usize,
    },
}

/// Why a closed chain of left (or straight) turns is not a convex polygon
/// that winds once.
pub(crate) enum HullFault {
    /// A right turn, a reversal or a repeated point at this vertex.
    Turn(usize),
    /// The edge directions sweep the circle this many times (0 for a
    /// degenerate chain).
    Winding(usize),
}

/// Checks that the closed chain `hull` (indices into `points`) is convex and
/// winds exactly once, exactly: every turn strictly left or straight on
/// (never back), and its edge directions pass the direction +x once.
///
/// With every turn in `[0, 180)` degrees, the directions rotate one way,
/// by `360 k` degrees in all; each full turn moves them from the lower
/// half-plane of directions (`y < 0`, or `y = 0` and `x < 0`) into the upper
/// one exactly once, so counting those moves gives `k`. A chain whose only
/// test was its turns, as a three-coins stack's, can wind twice: a spiral.
pub(crate) fn hull_winds_once(points: &[DVec2], hull: &[usize]) -> Result<(), HullFault> {
    chain_winds_once(points, hull.len(), |k| hull[k])
}

/// [`hull_winds_once`] for the chain `at(0), ..., at(h - 1)`.
pub(crate) fn chain_winds_once(
    points: &[DVec2],
    h: usize,
    at: impl Fn(usize) -> usize,
) -> Result<(), HullFault> {
    let hull = |k: usize| at(k % h);
    if h < 3 {
        return Err(HullFault::Winding(0));
    }
    let upper = |a: DVec2, b: DVec2| b.y > a.y || (b.y == a.y && b.x > a.x);
    let mut wraps = 0;
    for i in 0..h {
        let (a, b, c) = (points[hull(i)], points[hull(i + 1)], points[hull(i + 2)]);
        let ok = match orient2d(a, b, c) {
            Orientation::CounterClockwise => a != b,
            Orientation::Collinear => {
                petal_predicates::point_on_segment(b, a, c) == petal_predicates::OnSegment::Interior
            }
            Orientation::Clockwise => false,
        };
        if !ok {
            return Err(HullFault::Turn(hull(i + 1)));
        }
        if !upper(a, b) && upper(b, c) {
            wraps += 1;
        }
    }
    if wraps == 1 {
        Ok(())
    } else {
        Err(HullFault::Winding(wraps))
    }
}

/// Oriented edges with integer weights, cancelled in linear time: each edge
/// goes into the bucket of its smaller endpoint (counting sort into CSR
/// arrays), and each bucket, a handful of entries, is summed by sorting.
struct NetEdges {
    /// (smaller end, larger end, weight): 12 bytes, vertex indices below
    /// `u32::MAX` (the entry points refuse larger polygons).
    items: Vec<(u32, u32, i32)>,
}

impl NetEdges {
    fn with_capacity(n: usize) -> Self {
        NetEdges {
            items: Vec::with_capacity(n),
        }
    }

    fn add(&mut self, a: usize, b: usize, w: i32) {
        let (a, b) = (a as u32, b as u32);
        if a < b {
            self.items.push((a, b, w));
        } else {
            self.items.push((b, a, -w));
        }
    }

    /// The first edge whose weights do not cancel, oriented by its sign.
    fn leftover(self, vertex_count: usize) -> Result<(), Defect> {
        let mut start = vec![0usize; vertex_count + 1];
        for &(a, _, _) in &self.items {
            start[a as usize + 1] += 1;
        }
        for i in 0..vertex_count {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut bucket = vec![(0u32, 0i32); self.items.len()];
        for &(a, b, w) in &self.items {
            bucket[fill[a as usize]] = (b, w);
            fill[a as usize] += 1;
        }
        for a in 0..vertex_count {
            let run = &mut bucket[start[a]..start[a + 1]];
            run.sort_unstable_by_key(|e| e.0);
            let mut i = 0;
            while i < run.len() {
                let b = run[i].0;
                let mut sum = 0i64;
                while i < run.len() && run[i].0 == b {
                    sum += i64::from(run[i].1);
                    i += 1;
                }
                if sum != 0 {
                    let b = b as usize;
                    let (from, to) = if sum > 0 { (a, b) } else { (b, a) };
                    return Err(Defect::UnmatchedEdge { from, to });
                }
            }
        }
        Ok(())
    }
}

/// Triangle `i` names existing points and is strictly counter-clockwise.
pub(crate) fn check_one(points: &[DVec2], i: usize, t: &[usize; 3]) -> Result<(), Defect> {
    if let Some(&v) = t.iter().find(|&&v| v >= points.len()) {
        return Err(Defect::BadIndex {
            triangle: i,
            vertex: v,
        });
    }
    if orient2d(points[t[0]], points[t[1]], points[t[2]]) != Orientation::CounterClockwise {
        return Err(Defect::NotCounterClockwise { triangle: i });
    }
    Ok(())
}

fn net_edges(points: &[DVec2], triangles: &[[usize; 3]], extra: usize) -> Result<NetEdges, Defect> {
    if points.len() >= u32::MAX as usize {
        return Err(Defect::TooLarge {
            count: points.len(),
        });
    }
    let mut net = NetEdges::with_capacity(triangles.len() * 3 + extra);
    for (i, t) in triangles.iter().enumerate() {
        check_one(points, i, t)?;
        for k in 0..3 {
            net.add(t[k], t[(k + 1) % 3], 1);
        }
    }
    Ok(net)
}

/// Verifies that `triangles` triangulate the simple polygon `points` (in
/// either orientation): `n - 2` strictly counter-clockwise triangles whose
/// edges cancel leaving the boundary. Linear time.
pub fn check_triangulation(points: &[DVec2], triangles: &[[usize; 3]]) -> Result<(), Defect> {
    let n = points.len();
    if triangles.len() + 2 != n {
        return Err(Defect::WrongCount {
            expected: n.saturating_sub(2),
            found: triangles.len(),
        });
    }
    let mut net = net_edges(points, triangles, n)?;
    let ccw: i32 = match signed_turn(points) {
        Some(Orientation::Clockwise) => -1,
        _ => 1,
    };
    for i in 0..n {
        net.add((i + 1) % n, i, ccw);
    }
    net.leftover(n)
}

/// Verifies a [`three_coins`](crate::three_coins) answer: `hull` is a convex
/// polygon, counter-clockwise, that winds once, and the triangles fill the
/// region between the polygon and it: their edges cancel leaving the hull
/// boundary minus the polygon boundary. Linear time.
pub fn check_external(
    points: &[DVec2],
    hull: &[usize],
    triangles: &[[usize; 3]],
) -> Result<(), Defect> {
    let n = points.len();
    if let Some(&vertex) = hull.iter().find(|&&v| v >= n) {
        return Err(Defect::BadIndex {
            triangle: usize::MAX,
            vertex,
        });
    }
    match hull_winds_once(points, hull) {
        Ok(()) => {}
        Err(HullFault::Turn(vertex)) => return Err(Defect::HullNotConvex { vertex }),
        Err(HullFault::Winding(times)) => return Err(Defect::HullWinding { times }),
    }
    let mut net = net_edges(points, triangles, n + hull.len())?;
    let ccw: i32 = match signed_turn(points) {
        Some(Orientation::Clockwise) => -1,
        _ => 1,
    };
    for i in 0..n {
        net.add(i, (i + 1) % n, ccw);
    }
    for i in 0..hull.len() {
        if hull[i] >= n {
            return Err(Defect::BadIndex {
                triangle: usize::MAX,
                vertex: hull[i],
            });
        }
        net.add(hull[(i + 1) % hull.len()], hull[i], 1);
    }
    net.leftover(n)
}

fn signed_turn(points: &[DVec2]) -> Option<Orientation> {
    crate::ccw_order(points).ok().map(|(_, o)| o)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_checker_refuses_overlaps_gaps_and_flips() {
        let sq = [
            DVec2::new(0., 0.),
            DVec2::new(1., 0.),
            DVec2::new(1., 1.),
            DVec2::new(0., 1.),
        ];
        assert_eq!(check_triangulation(&sq, &[[0, 1, 2], [0, 2, 3]]), Ok(()));
        assert_eq!(check_triangulation(&sq, &[[1, 2, 3], [3, 0, 1]]), Ok(()));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 1, 2], [0, 1, 3]]),
            Err(Defect::UnmatchedEdge { .. })
        ));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 2, 1], [0, 2, 3]]),
            Err(Defect::NotCounterClockwise { .. })
        ));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 1, 2]]),
            Err(Defect::WrongCount { .. })
        ));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 1, 2], [0, 2, 9]]),
            Err(Defect::BadIndex { .. })
        ));
    }
}
