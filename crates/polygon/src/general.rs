//! Any simple polygon: a sweep cuts it into x-monotone pieces, and a stack
//! scan (the same three-coins step) triangulates each piece.
//!
//! Why this algorithm: it is O(n log n) in the worst case (ear clipping is
//! quadratic, and earcut's hashing only helps on average), every decision it
//! makes is one exact predicate (lexicographic comparisons, orientations),
//! so it has no tolerance to tune, and it is the simplicity check's own
//! sweep (which must run anyway) with a helper per edge. Seidel's
//! trapezoidation is asymptotically faster (O(n log* n)) but needs
//! randomisation and a trapezoid structure for a gain that the O(n log n)
//! simplicity check would swallow.

use std::cmp::Ordering;

use petal_predicates::{orient2d, DVec2, Orientation};

use crate::simple::lexicographic_order;
use crate::{ccw_order, Cycle, PolygonError, Triangulation};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Start,
    Split,
    End,
    Merge,
    /// On the lower boundary: the polygon runs left to right here, its
    /// interior above.
    Lower,
    /// On the upper boundary, the interior below.
    Upper,
}

/// Triangulates any simple polygon (either orientation, collinear vertices
/// allowed) into `n - 2` counter-clockwise triangles on its own vertices,
/// in O(n log n).
///
/// The sweep in lexicographic order (x, then y) classifies each vertex as a
/// start, split, end, merge or regular vertex and adds the diagonals that
/// remove split and merge vertices (the classic monotone decomposition, with
/// the sweep direction and the order of edges decided by exact predicates);
/// the pieces are then read off the planar graph of edges and diagonals and
/// triangulated by the monotone stack scan, which cuts only at strict turns,
/// so collinear vertices never make a zero-area triangle. The decomposition
/// rides on the sweep of [`check_simple`](crate::check_simple), which it
/// needs anyway (one sweep, not two), and the answer goes through
/// [`crate::check_triangulation`] before it is returned (linear time), so a
/// defect is an error, never a wrong triangulation.
///
/// # Errors
/// Bad points, too few vertices, no orientation, and the errors of
/// [`check_simple`](crate::check_simple).
///
/// ```
/// use petal_polygon::{triangulate_simple, check_triangulation, DVec2};
/// // A U: neither star-shaped nor visible from one edge.
/// let u = [(0., 0.), (3., 0.), (3., 3.), (2., 3.), (2., 1.), (1., 1.), (1., 3.), (0., 3.)]
///     .map(|(x, y)| DVec2::new(x, y));
/// let t = triangulate_simple(&u).unwrap();
/// assert_eq!(t.triangles.len(), 6);
/// assert!(check_triangulation(&u, &t.triangles).is_ok());
/// ```
pub fn triangulate_simple(points: &[DVec2]) -> Result<Triangulation, PolygonError> {
    let (order, orientation) = ccw_order(points)?;
    let n = points.len();
    let events = lexicographic_order(points);
    // Every vertex's place in the sweep: lexicographic comparisons of
    // points become comparisons of integers.
    let mut rank = vec![0u32; n];
    for (r, &v) in events.iter().enumerate() {
        rank[v] = r as u32;
    }
    // The simplicity check and the monotone decomposition are one sweep.
    let diagonals = monotone_diagonals(points, order, &events, &rank)?;
    // Work in counter-clockwise positions c = 0..n; vertex c is order.at(c).
    let pt = |c: usize| points[order.at(c)];
    let rank_at = |c: usize| rank[order.at(c)];
    let pieces = Pieces::of(n, &pt, &diagonals);
    let mut triangles = Vec::with_capacity(n - 2);
    let mut scratch = MonotoneScratch::default();
    for piece in pieces.iter() {
        triangulate_monotone(piece, &pt, &rank_at, &mut scratch, &mut triangles);
    }
    let triangles: Vec<[usize; 3]> = triangles
        .into_iter()
        .map(|t| t.map(|c| order.at(c)))
        .collect();
    if let Err(defect) = crate::check_triangulation(points, &triangles) {
        // Not reached for a simple polygon; refused rather than returned.
        return Err(PolygonError::FailedCheck(defect));
    }
    Ok(Triangulation {
        triangles,
        orientation,
    })
}

/// What a vertex is to the sweep, from its counter-clockwise neighbours
/// `p` (before) and `w` (after), each with its rank in the sweep.
fn kind((p, p_rank): (DVec2, u32), (v, v_rank): (DVec2, u32), (w, w_rank): (DVec2, u32)) -> Kind {
    let p_after = p_rank > v_rank;
    let w_after = w_rank > v_rank;
    let convex = || orient2d(p, v, w) == Orientation::CounterClockwise;
    match (p_after, w_after) {
        (true, true) if convex() => Kind::Start,
        (true, true) => Kind::Split,
        (false, false) if convex() => Kind::End,
        (false, false) => Kind::Merge,
        (false, true) => Kind::Lower,
        (true, false) => Kind::Upper,
    }
}

/// Checks that the polygon is simple and finds the diagonals that cut it
/// into x-monotone pieces, as pairs of counter-clockwise positions, in one
/// sweep: the classic monotone decomposition rides on the simplicity
/// sweep's tree, which holds every edge the sweep line cuts. The edges with
/// the interior above them each have a helper, the last vertex seen between
/// them and the edge above; the edge directly below a split, merge or upper
/// vertex is one of them, and the sweep hands it over.
fn monotone_diagonals(
    points: &[DVec2],
    order: Cycle,
    events: &[usize],
    rank: &[u32],
) -> Result<Vec<[usize; 2]>, PolygonError> {
    let n = points.len();
    let step = |v: usize, k: usize| order.at(order.position(v) + k);
    // Input edge numbers (edge e joins e and e + 1) of the edges before and
    // after vertex v, counter-clockwise: the edge after a start, split or
    // lower vertex, and the edge before an end, merge or lower vertex, has
    // the interior above it.
    let edge_after = |v: usize| if order.ccw { v } else { (v + n - 1) % n };
    let edge_before = |v: usize| if order.ccw { (v + n - 1) % n } else { v };
    let mut is_merge = vec![false; n];
    // The helper of each edge with the interior above, by input edge number.
    let mut helper = vec![0usize; n];
    let mut diagonals = Vec::new();
    let at = |v: usize| (points[v], rank[v]);
    crate::simple::sweep(points, events, |v, below| {
        let kind = kind(at(step(v, n - 1)), at(v), at(step(v, 1)));
        is_merge[v] = kind == Kind::Merge;
        // Closes the edge before v, joining v to its helper if that is a
        // merge vertex.
        let close = |helper: &[usize], diagonals: &mut Vec<[usize; 2]>| {
            let h = helper[edge_before(v)];
            if is_merge[h] {
                diagonals.push([v, h]);
            }
        };
        // The edge directly below v: joins v to its helper if that is a
        // merge vertex (or always, for a split vertex) and makes v the
        // helper. A simple polygon always has that edge here.
        let under = |helper: &mut [usize], diagonals: &mut Vec<[usize; 2]>, always: bool| {
            if let Some(e) = below {
                if always || is_merge[helper[e]] {
                    diagonals.push([v, helper[e]]);
                }
                helper[e] = v;
            }
        };
        match kind {
            Kind::Start => helper[edge_after(v)] = v,
            Kind::End => close(&helper, &mut diagonals),
            Kind::Split => {
                under(&mut helper, &mut diagonals, true);
                helper[edge_after(v)] = v;
            }
            Kind::Merge => {
                close(&helper, &mut diagonals);
                under(&mut helper, &mut diagonals, false);
            }
            Kind::Lower => {
                close(&helper, &mut diagonals);
                helper[edge_after(v)] = v;
            }
            Kind::Upper => under(&mut helper, &mut diagonals, false),
        }
    })?;
    for d in &mut diagonals {
        *d = d.map(|v| order.position(v));
        d.sort_unstable();
    }
    diagonals.sort_unstable();
    diagonals.dedup();
    Ok(diagonals)
}

/// The faces of the polygon cut by `diagonals`, each as counter-clockwise
/// positions, stored one after another.
struct Pieces {
    vertices: Vec<usize>,
    /// Piece `k` is `vertices[ends[k - 1]..ends[k]]` (from 0 for the first).
    ends: Vec<usize>,
}

impl Pieces {
    fn of(n: usize, pt: &impl Fn(usize) -> DVec2, diagonals: &[[usize; 2]]) -> Pieces {
        // Neighbours of every vertex (CSR): the next and previous vertex,
        // then any diagonals; sorted counter-clockwise by angle where there
        // are diagonals (a vertex with two neighbours needs no order).
        let mut degree = vec![2usize; n];
        for &[a, b] in diagonals {
            degree[a] += 1;
            degree[b] += 1;
        }
        let mut start = vec![0usize; n + 1];
        for c in 0..n {
            start[c + 1] = start[c] + degree[c];
        }
        let mut adj = vec![0usize; start[n]];
        let mut fill = start.clone();
        for c in 0..n {
            adj[fill[c]] = (c + 1) % n;
            adj[fill[c] + 1] = (c + n - 1) % n;
            fill[c] += 2;
        }
        for &[a, b] in diagonals {
            adj[fill[a]] = b;
            fill[a] += 1;
            adj[fill[b]] = a;
            fill[b] += 1;
        }
        let angle = |o: DVec2, p: DVec2, q: DVec2| {
            let half = |r: DVec2| !(r.y > o.y || (r.y == o.y && r.x > o.x));
            half(p).cmp(&half(q)).then_with(|| match orient2d(o, p, q) {
                Orientation::CounterClockwise => Ordering::Less,
                Orientation::Clockwise => Ordering::Greater,
                Orientation::Collinear => Ordering::Equal,
            })
        };
        for c in 0..n {
            if degree[c] > 2 {
                let o = pt(c);
                adj[start[c]..start[c + 1]].sort_unstable_by(|&p, &q| angle(o, pt(p), pt(q)));
            }
        }
        // Follow every half-edge with the interior on its left; the exterior
        // ones (c -> c - 1) are marked as used from the start.
        let mut used = vec![false; adj.len()];
        for c in 0..n {
            for slot in start[c]..start[c + 1] {
                if adj[slot] == (c + n - 1) % n {
                    used[slot] = true;
                }
            }
        }
        let mut pieces = Pieces {
            vertices: Vec::with_capacity(n + 2 * diagonals.len()),
            ends: Vec::with_capacity(diagonals.len() + 1),
        };
        for first_from in 0..n {
            for first in start[first_from]..start[first_from + 1] {
                if used[first] {
                    continue;
                }
                let mut slot = first;
                let mut from = first_from;
                while !used[slot] {
                    used[slot] = true;
                    let to = adj[slot];
                    pieces.vertices.push(from);
                    // At `to`, the neighbour just clockwise of `from`: a
                    // handful of entries, searched by index.
                    let list = &adj[start[to]..start[to + 1]];
                    let k = list.iter().position(|&x| x == from).unwrap_or(0);
                    slot = start[to] + if k == 0 { list.len() - 1 } else { k - 1 };
                    from = to;
                }
                pieces.ends.push(pieces.vertices.len());
            }
        }
        pieces
    }

    fn iter(&self) -> impl Iterator<Item = &[usize]> {
        let starts = std::iter::once(0).chain(self.ends.iter().copied());
        starts
            .zip(self.ends.iter().copied())
            .map(|(a, b)| &self.vertices[a..b])
    }
}

/// Buffers [`triangulate_monotone`] reuses from piece to piece.
#[derive(Default)]
struct MonotoneScratch {
    lower: Vec<usize>,
    upper: Vec<usize>,
    seq: Vec<(usize, bool)>,
    stack: Vec<(usize, bool)>,
}

/// Triangulates one x-monotone piece (counter-clockwise positions) by the
/// stack scan over its vertices in lexicographic order.
fn triangulate_monotone(
    piece: &[usize],
    pt: &impl Fn(usize) -> DVec2,
    rank: &impl Fn(usize) -> u32,
    scratch: &mut MonotoneScratch,
    out: &mut Vec<[usize; 3]>,
) {
    let m = piece.len();
    let ccw = |a: usize, b: usize, c: usize| -> [usize; 3] {
        if orient2d(pt(a), pt(b), pt(c)) == Orientation::Clockwise {
            [a, c, b]
        } else {
            [a, b, c]
        }
    };
    if m == 3 {
        out.push(ccw(piece[0], piece[1], piece[2]));
        return;
    }
    let lo = (0..m).min_by_key(|&i| rank(piece[i])).unwrap_or(0);
    let hi = (0..m).max_by_key(|&i| rank(piece[i])).unwrap_or(0);
    let MonotoneScratch {
        lower,
        upper,
        seq,
        stack,
    } = scratch;
    // Counter-clockwise from lo to hi is the lower chain; the rest is upper.
    lower.clear();
    let mut i = lo;
    while i != hi {
        lower.push(piece[i]);
        i = if i + 1 == m { 0 } else { i + 1 };
    }
    upper.clear();
    let back = |i: usize| if i == 0 { m - 1 } else { i - 1 };
    let mut i = back(lo);
    while i != hi {
        upper.push(piece[i]);
        i = back(i);
    }
    // Merge the chains (each sorted) into one sequence, tagged by chain.
    seq.clear();
    let (mut a, mut b) = (0, 0);
    while a < lower.len() || b < upper.len() {
        let take_lower = b >= upper.len() || (a < lower.len() && rank(lower[a]) < rank(upper[b]));
        if take_lower {
            seq.push((lower[a], true));
            a += 1;
        } else {
            seq.push((upper[b], false));
            b += 1;
        }
    }
    // The first vertex belongs to both chains; the last closes both.
    seq.push((piece[hi], true));
    stack.clear();
    stack.extend_from_slice(&seq[..2]);
    for &(u, on_lower) in &seq[2..m - 1] {
        let top = stack[stack.len() - 1];
        if top.1 != on_lower {
            // Opposite chain: u sees the whole stack.
            for w in stack.windows(2) {
                out.push(ccw(u, w[0].0, w[1].0));
            }
            stack.clear();
            stack.push(top);
            stack.push((u, on_lower));
        } else {
            let mut last = stack.pop().unwrap_or(top);
            while let Some(&t) = stack.last() {
                let turn = orient2d(pt(t.0), pt(last.0), pt(u));
                let visible = if on_lower {
                    turn == Orientation::CounterClockwise
                } else {
                    turn == Orientation::Clockwise
                };
                if !visible {
                    break;
                }
                out.push(ccw(u, last.0, t.0));
                last = t;
                stack.pop();
            }
            stack.push(last);
            stack.push((u, on_lower));
        }
    }
    let (u, _) = seq[m - 1];
    for w in stack.windows(2) {
        out.push(ccw(u, w[0].0, w[1].0));
    }
}
