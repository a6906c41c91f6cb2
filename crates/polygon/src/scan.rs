//! The three scans. Each works on the vertex indices in counter-clockwise
//! order (`ccw_order`), so one code path serves both input orientations.

use std::collections::VecDeque;

use petal_predicates::{
    compare_along_line, orient2d, point_on_segment, DVec2, OnSegment, Orientation,
};

use crate::{
    ccw_order, check_simple, Cycle, ExternalTriangulation, Pocket, PolygonError, Triangulation,
};

#[inline]
fn turn(p: &[DVec2], a: usize, b: usize, c: usize) -> Orientation {
    orient2d(p[a], p[b], p[c])
}

/// Triangulates a polygon that is visible from its edge `edge` (from vertex
/// `edge` to vertex `edge + 1`, in the input's order), in linear time.
///
/// The scan walks the chain from one end of the visibility edge to the other
/// with a stack, cutting off the triangle of the top two stack vertices and
/// the next vertex whenever they turn strictly left (Savchenko's three-coins
/// step, seen from inside the pocket). A straight (0°) turn is pushed, not
/// cut, so collinear vertices are kept and no triangle has zero area; when
/// the next vertex lies on the diagonal a cut would make (Savchenko's 180°
/// turn), the scan cuts the triangle on that vertex instead.
///
/// Why the answer is right: every cut is a strict left turn, and each cut
/// replaces two boundary edges of the remaining polygon by one diagonal, so
/// the triangles' edges cancel to the boundary by construction; for a simple
/// polygon that proves a tiling (the triangles' indicator functions sum to
/// its winding number). Simplicity is checked first by [`check_simple`], in
/// O(n log n); [`crate::trusted::triangulate_edge_visible`] skips that check
/// for callers that know their polygon is simple, and is linear.
///
/// # Errors
/// Bad points, fewer than 3 vertices, no orientation, the errors of
/// [`check_simple`], [`PolygonError::NoSuchEdge`], and
/// [`PolygonError::NotEdgeVisible`] when the scan cannot finish. (When it
/// does finish on a simple polygon not visible from that edge, its triangles
/// are still a correct triangulation.)
///
/// ```
/// use petal_polygon::{triangulate_edge_visible, DVec2};
/// // A pocket under the edge 4 -> 0 (from (4, 0) back to (0, 0)), with a collinear run.
/// let pts = [(0., 0.), (1., -2.), (2., -2.), (3., -2.), (4., 0.)].map(|(x, y)| DVec2::new(x, y));
/// let t = triangulate_edge_visible(&pts, 4).unwrap();
/// assert_eq!(t.triangles.len(), 3);
/// ```
pub fn triangulate_edge_visible(
    points: &[DVec2],
    edge: usize,
) -> Result<Triangulation, PolygonError> {
    let (order, orientation) = ccw_order(points)?;
    check_simple(points)?;
    edge_visible_scan(points, edge, order, orientation)
}

/// [`triangulate_edge_visible`] after the cheap checks, without the sweep.
pub(crate) fn edge_visible_trusted(
    points: &[DVec2],
    edge: usize,
) -> Result<Triangulation, PolygonError> {
    let (order, orientation) = ccw_order(points)?;
    edge_visible_scan(points, edge, order, orientation)
}

fn edge_visible_scan(
    points: &[DVec2],
    edge: usize,
    order: Cycle,
    orientation: Orientation,
) -> Result<Triangulation, PolygonError> {
    let n = points.len();
    if edge >= n {
        return Err(PolygonError::NoSuchEdge { edge, count: n });
    }
    // In counter-clockwise order the visibility edge runs b -> a; the chain
    // runs a -> ... -> b.
    let (u, w) = (edge, (edge + 1) % n);
    let (b, a) = if orientation == Orientation::CounterClockwise {
        (u, w)
    } else {
        (w, u)
    };
    let start = order.position(a);
    debug_assert_eq!(order.at(start + n - 1), b);
    let chain = |k: usize| order.at(start + k);
    let triangles = scan_chain(points, n, chain)
        .map_err(|index| PolygonError::NotEdgeVisible { edge, index })?;
    Ok(Triangulation {
        triangles,
        orientation,
    })
}

/// The stack scan over a counter-clockwise chain whose ends are joined by
/// the visibility edge. Returns the triangles, or the vertex it stuck at.
fn scan_chain(
    p: &[DVec2],
    len: usize,
    chain: impl Fn(usize) -> usize,
) -> Result<Vec<[usize; 3]>, usize> {
    let mut tris = Vec::with_capacity(len.saturating_sub(2));
    let mut stack: Vec<usize> = Vec::with_capacity(len);
    let mut i = 0;
    while i < len {
        let mut x = chain(i);
        while stack.len() >= 2 {
            let (s1, s0) = (stack[stack.len() - 2], stack[stack.len() - 1]);
            if turn(p, s1, s0, x) != Orientation::CounterClockwise {
                break;
            }
            // Savchenko's 180-degree case: when the next vertex lies on the
            // diagonal s1 -> x, that diagonal would pass through it. Cut
            // (s0, x, next) instead and move forward.
            if i + 1 < len {
                let y = chain(i + 1);
                if point_on_segment(p[y], p[s1], p[x]) == OnSegment::Interior {
                    tris.push([s0, x, y]);
                    i += 1;
                    x = y;
                    continue;
                }
            }
            tris.push([s1, s0, x]);
            stack.pop();
        }
        stack.push(x);
        i += 1;
    }
    if stack.len() == 2 {
        Ok(tris)
    } else {
        Err(stack[1])
    }
}

/// Triangulates a polygon star-shaped from `kernel`, in linear time and
/// without Steiner points: `n - 2` triangles on the polygon's own vertices.
///
/// The scan cuts an ear at vertex `b` (between `a` and `c`) when `a b c`
/// turns strictly left and the kernel point is not on `b`'s side of the
/// diagonal `a c`. Such an ear is empty (every other vertex lies outside the
/// angle the ear spans as seen from the kernel point) and what is left is
/// still star-shaped from it. A stack carries the scan once around the
/// polygon; only the ears at the junction of its two ends can appear
/// afterwards, and a deque cuts those.
///
/// This replaces Savchenko's method (a visibility edge through the kernel, a
/// Steiner point on the far side, two edge-visible halves, the Steiner point
/// removed): that point has no exact floating-point position, and every
/// predicate that involves it would be rounded.
///
/// # Errors
/// Bad points, too few vertices, no orientation; [`PolygonError::NotInKernel`]
/// (the point is strictly outside an edge), [`PolygonError::PointOnBoundary`],
/// [`PolygonError::NotSimpleAroundKernel`] (the polygon does not wind once
/// around the point), [`PolygonError::SpikeAtVertex`]. All decided exactly.
pub fn triangulate_star_shaped(
    points: &[DVec2],
    kernel: DVec2,
) -> Result<Triangulation, PolygonError> {
    let n = points.len();
    let (order, orientation) = ccw_order(points)?;
    check_star(points, order, orientation, kernel)?;
    let p = points;
    // The ear at b between a and c, whose neighbours in what is left of the
    // polygon are `before` (of a) and `after` (of c). A diagonal through the
    // kernel point is allowed (a square's centre is on both diagonals), but
    // not one along a radial edge: a vertex on the ray from the kernel point
    // through a (or c), nearer than a, is on the diagonal, and it can only
    // be a's other neighbour (or c's), the far end of that radial edge.
    let ear = |before: usize, a: usize, b: usize, c: usize, after: usize| {
        turn(p, a, b, c) == Orientation::CounterClockwise
            && match orient2d(p[a], p[c], kernel) {
                Orientation::CounterClockwise => true,
                Orientation::Clockwise => false,
                Orientation::Collinear => [before, after]
                    .iter()
                    .all(|&v| point_on_segment(p[v], p[a], p[c]) != OnSegment::Interior),
            }
    };
    let mut tris = Vec::with_capacity(n - 2);
    let mut stack: VecDeque<usize> = VecDeque::with_capacity(n);
    for i in 0..n {
        let x = order.at(i);
        // What is left of the polygon: the stack, then x and the vertices
        // not scanned yet, round to the stack's bottom.
        let after = if i + 1 < n {
            order.at(i + 1)
        } else {
            stack.front().copied().unwrap_or(x)
        };
        while stack.len() >= 2 {
            let len = stack.len();
            let before = if len >= 3 {
                stack[len - 3]
            } else {
                order.at(n - 1)
            };
            if !ear(before, stack[len - 2], stack[len - 1], x, after) {
                break;
            }
            tris.push([stack[len - 2], stack[len - 1], x]);
            stack.pop_back();
        }
        stack.push_back(x);
    }
    // The junction: the last vertices against the first ones.
    while stack.len() > 3 {
        let len = stack.len();
        let (w, y, z, a, b, c) = (
            stack[len - 3],
            stack[len - 2],
            stack[len - 1],
            stack[0],
            stack[1],
            stack[2],
        );
        if ear(w, y, z, a, b) {
            tris.push([y, z, a]);
            stack.pop_back();
        } else if ear(y, z, a, b, c) {
            tris.push([z, a, b]);
            stack.pop_front();
        } else {
            break;
        }
    }
    if stack.len() != 3 || turn(p, stack[0], stack[1], stack[2]) != Orientation::CounterClockwise {
        // Not reached for input that passed the checks above: refused, not guessed.
        return Err(PolygonError::NotSimpleAroundKernel { winding: 1 });
    }
    tris.push([stack[0], stack[1], stack[2]]);
    Ok(Triangulation {
        triangles: tris,
        orientation,
    })
}

/// The three-coins scan on a weakly externally visible polygon: its convex
/// hull and the triangles that fill each pocket under its lid, in linear
/// time.
///
/// Starting at the lexicographically smallest vertex (a hull vertex), the
/// scan pushes vertices while the path turns left or goes straight, and at a
/// strict right turn cuts the middle vertex off with a lid, emitting the
/// pocket triangle (Savchenko's "delete k + 1, add diagonal (k, k + 2), move
/// one point backward"). Straight turns are kept, so collinear vertices stay
/// on the hull and no triangle has zero area.
///
/// For a simple polygon the strict turns and the stack's pairing of edges
/// prove the answer; simplicity is checked first by [`check_simple`], in
/// O(n log n), and [`crate::trusted::three_coins`] skips that check for
/// callers that know their polygon is simple, and is linear.
///
/// # Errors
/// Bad points, too few vertices, no orientation, the errors of
/// [`check_simple`], and [`PolygonError::NotExternallyVisible`] when the
/// scan's closing turn at the start vertex is not convex.
///
/// ```
/// use petal_polygon::{three_coins, DVec2};
/// // A square with a notch in its top side: one pocket.
/// let pts = [(0., 0.), (4., 0.), (4., 4.), (2., 2.), (0., 4.)].map(|(x, y)| DVec2::new(x, y));
/// let ext = three_coins(&pts).unwrap();
/// assert_eq!(ext.hull, vec![0, 1, 2, 4]);
/// assert_eq!(ext.triangles, vec![[2, 4, 3]]);
/// assert_eq!(ext.pockets[0].lid, [2, 4]);
/// ```
pub fn three_coins(points: &[DVec2]) -> Result<ExternalTriangulation, PolygonError> {
    let (order, orientation) = ccw_order(points)?;
    check_simple(points)?;
    let mut out = ExternalTriangulation::empty();
    three_coins_scan(points, order, orientation, &mut out)?;
    Ok(out)
}

/// [`three_coins`] after the cheap checks, without the sweep, into `out`.
pub(crate) fn three_coins_trusted_into(
    points: &[DVec2],
    out: &mut ExternalTriangulation,
) -> Result<(), PolygonError> {
    // Emptied first, so that an early error leaves no earlier answer.
    out.hull.clear();
    out.triangles.clear();
    out.pockets.clear();
    let (order, orientation) = ccw_order(points)?;
    three_coins_scan(points, order, orientation, out)
}

/// The scan, writing into `out`'s vectors (cleared first, their capacity
/// kept: a caller that scans many polygons touches no fresh memory).
fn three_coins_scan(
    points: &[DVec2],
    order: Cycle,
    orientation: Orientation,
    out: &mut ExternalTriangulation,
) -> Result<(), PolygonError> {
    let n = points.len();
    let p = points;
    let m = order.position(order.lowest);
    let seq = (0..=n).map(|k| order.at(m + k));
    out.orientation = orientation;
    let tris = &mut out.triangles;
    tris.clear();
    // At most n - 3 pocket triangles; reserving once avoids the copies of
    // a growing vector (untouched capacity costs no memory traffic).
    tris.reserve(n.saturating_sub(3));
    // The stack of hull candidates lives in `out.hull`, as pairs: the
    // vertex, and the number of triangles emitted before it was pushed
    // (its pocket starts there). The pairs are folded to vertices at the end.
    let stack = &mut out.hull;
    stack.clear();
    for (i, x) in seq.enumerate() {
        while stack.len() >= 4 {
            let (s1, s0) = (stack[stack.len() - 4], stack[stack.len() - 2]);
            if turn(p, s1, s0, x) != Orientation::Clockwise {
                break;
            }
            tris.push([s1, x, s0]);
            stack.truncate(stack.len() - 2);
        }
        if i < n {
            stack.push(x);
            stack.push(tris.len());
        }
    }
    let h = stack.len() / 2;
    let vertex = |k: usize| stack[2 * k];
    // The closing turn at the start must be convex too, and the stack, whose
    // turns are all left or straight, must wind once: a polygon that is not
    // externally visible (a spiral strip) leaves one that winds twice.
    let fault = if h < 3 {
        Some(0)
    } else if turn(p, vertex(h - 1), vertex(0), vertex(1)) == Orientation::Clockwise {
        Some(vertex(1))
    } else {
        match crate::check::chain_winds_once(p, h, vertex) {
            Ok(()) => None,
            Err(crate::check::HullFault::Turn(v)) => Some(v),
            Err(crate::check::HullFault::Winding(_)) => Some(vertex(h - 1)),
        }
    };
    if let Some(index) = fault {
        stack.clear();
        tris.clear();
        out.pockets.clear();
        return Err(PolygonError::NotExternallyVisible { index });
    }
    let pockets = &mut out.pockets;
    pockets.clear();
    for k in 0..h {
        let end = if k + 1 < h {
            stack[2 * k + 3]
        } else {
            tris.len()
        };
        let range = stack[2 * k + 1]..end;
        if !range.is_empty() {
            pockets.push(Pocket {
                lid: [vertex(k), vertex((k + 1) % h)],
                triangles: range,
            });
        }
    }
    for k in 0..h {
        stack[k] = stack[2 * k];
    }
    stack.truncate(h);
    Ok(())
}

/// Checks that `kernel` sees the whole polygon: weakly left of every edge,
/// off the boundary, no spike along a ray from it, and the polygon winds
/// once around it. Together these make the polygon simple and star-shaped
/// from the point.
pub(crate) fn check_star(
    points: &[DVec2],
    order: Cycle,
    orientation: Orientation,
    kernel: DVec2,
) -> Result<(), PolygonError> {
    let n = points.len();
    petal_predicates::check_point(kernel)
        .map_err(|error| PolygonError::BadPoint { index: n, error })?;
    let p = points;
    // The kernel point must be weakly left of every edge and off the boundary.
    let mut winding: i64 = 0;
    for k in 0..n {
        let (a, b) = (order.at(k), order.at(k + 1));
        let input_edge = if orientation == Orientation::CounterClockwise {
            a
        } else {
            b
        };
        match orient2d(p[a], p[b], kernel) {
            Orientation::Clockwise => return Err(PolygonError::NotInKernel { edge: input_edge }),
            Orientation::Collinear => {
                if point_on_segment(kernel, p[a], p[b]) != OnSegment::Off {
                    return Err(PolygonError::PointOnBoundary { edge: input_edge });
                }
                // Radial edge: it may not double back on the previous one.
                let c = order.at((k + 2) % n);
                if orient2d(p[b], p[c], kernel).is_collinear()
                    && compare_along_line(p[a], p[b], p[c], p[b]) == std::cmp::Ordering::Less
                {
                    return Err(PolygonError::SpikeAtVertex { index: b });
                }
            }
            Orientation::CounterClockwise => {}
        }
        // Crossings of the ray from the kernel point towards +x.
        if p[a].y <= kernel.y {
            if p[b].y > kernel.y && orient2d(p[a], p[b], kernel).is_ccw() {
                winding += 1;
            }
        } else if p[b].y <= kernel.y && orient2d(p[a], p[b], kernel).is_cw() {
            winding -= 1;
        }
    }
    if winding != 1 {
        return Err(PolygonError::NotSimpleAroundKernel { winding });
    }
    Ok(())
}
