//! Any simple polygon: a sweep cuts it into x-monotone pieces, and a stack
//! scan (the same three-coins step) triangulates each piece.
//!
//! Why this algorithm: it is O(n log n) in the worst case (ear clipping is
//! quadratic, and earcut's hashing only helps on average), every decision it
//! makes is one exact predicate (lexicographic comparisons, orientations),
//! so it has no tolerance to tune, and it shares its sweep order and edge
//! ordering with the simplicity check that must run anyway. Seidel's
//! trapezoidation is asymptotically faster (O(n log* n)) but needs
//! randomisation and a trapezoid structure for a gain that the O(n log n)
//! simplicity check would swallow.

use std::cmp::Ordering;

use petal_predicates::{orient2d, DVec2, Orientation};

use crate::simple::{lex, lexicographic_order, Active};
use crate::sweep::SweepSet;
use crate::{ccw_order, check_simple, PolygonError, Triangulation};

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
/// so collinear vertices never make a zero-area triangle. The simplicity
/// check of [`check_simple`] runs first, and the answer goes through
/// [`crate::check_triangulation`] before it is returned (linear time), so a
/// defect is an error, never a wrong triangulation.
///
/// # Errors
/// Bad points, too few vertices, no orientation, and the errors of
/// [`check_simple`].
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
    check_simple(points)?;
    let n = points.len();
    // Work in counter-clockwise positions c = 0..n; vertex c is order.at(c).
    let pt = |c: usize| points[order.at(c)];
    let diagonals = monotone_diagonals(n, &pt);
    let pieces = pieces(n, &pt, &diagonals);
    let mut triangles = Vec::with_capacity(n - 2);
    for piece in &pieces {
        triangulate_monotone(piece, &pt, &mut triangles);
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

fn kind(n: usize, pt: &impl Fn(usize) -> DVec2, c: usize) -> Kind {
    let (p, v, w) = (pt((c + n - 1) % n), pt(c), pt((c + 1) % n));
    let p_after = lex(p, v) == Ordering::Greater;
    let w_after = lex(w, v) == Ordering::Greater;
    let convex = orient2d(p, v, w) == Orientation::CounterClockwise;
    match (p_after, w_after) {
        (true, true) if convex => Kind::Start,
        (true, true) => Kind::Split,
        (false, false) if convex => Kind::End,
        (false, false) => Kind::Merge,
        (false, true) => Kind::Lower,
        (true, false) => Kind::Upper,
    }
}

/// The diagonals that cut the polygon into x-monotone pieces, as pairs of
/// counter-clockwise positions. The tree holds the edges that have the
/// interior above them (directed left to right) and cross the sweep line,
/// each with its helper: the last vertex seen between it and the edge above.
fn monotone_diagonals(n: usize, pt: &impl Fn(usize) -> DVec2) -> Vec<[usize; 2]> {
    let positions: Vec<DVec2> = (0..n).map(pt).collect();
    let events = lexicographic_order(&positions);
    let kinds: Vec<Kind> = (0..n).map(|c| kind(n, pt, c)).collect();
    let edge = |c: usize| Active::new(positions[c], positions[(c + 1) % n], c);
    let mut tree = SweepSet::new(n);
    // The helper of each edge in the tree, by edge number.
    let mut helper = vec![0usize; n];
    let mut diagonals = Vec::new();
    for &v in &events {
        // Closes the edge that ends at v (the edge from v's predecessor),
        // joining v to its helper if that is a merge vertex.
        let close = |tree: &mut SweepSet, diagonals: &mut Vec<[usize; 2]>| {
            let e = (v + n - 1) % n;
            if tree.contains(e) {
                tree.remove(e);
                if kinds[helper[e]] == Kind::Merge {
                    diagonals.push([v, helper[e]]);
                }
            }
        };
        // The edge directly below v: joins v to its helper if that is a
        // merge vertex (or always, for a split vertex) and makes v the
        // helper.
        let below = |tree: &SweepSet,
                     helper: &mut Vec<usize>,
                     diagonals: &mut Vec<[usize; 2]>,
                     always: bool| {
            if let Some(e) = tree.below(positions[v]) {
                if always || kinds[helper[e]] == Kind::Merge {
                    diagonals.push([v, helper[e]]);
                }
                helper[e] = v;
            }
        };
        match kinds[v] {
            Kind::Start => {
                tree.insert(edge(v));
                helper[v] = v;
            }
            Kind::End => close(&mut tree, &mut diagonals),
            Kind::Split => {
                below(&tree, &mut helper, &mut diagonals, true);
                tree.insert(edge(v));
                helper[v] = v;
            }
            Kind::Merge => {
                close(&mut tree, &mut diagonals);
                below(&tree, &mut helper, &mut diagonals, false);
            }
            Kind::Lower => {
                close(&mut tree, &mut diagonals);
                tree.insert(edge(v));
                helper[v] = v;
            }
            Kind::Upper => below(&tree, &mut helper, &mut diagonals, false),
        }
    }
    for d in &mut diagonals {
        d.sort_unstable();
    }
    diagonals.sort_unstable();
    diagonals.dedup();
    diagonals
}

/// The faces of the polygon cut by `diagonals`, each as counter-clockwise
/// positions.
fn pieces(n: usize, pt: &impl Fn(usize) -> DVec2, diagonals: &[[usize; 2]]) -> Vec<Vec<usize>> {
    // Neighbours of every vertex (CSR), sorted counter-clockwise by angle.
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
    let mut add = |a: usize, b: usize| {
        adj[fill[a]] = b;
        fill[a] += 1;
    };
    for c in 0..n {
        add(c, (c + 1) % n);
        add(c, (c + n - 1) % n);
    }
    for &[a, b] in diagonals {
        add(a, b);
        add(b, a);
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
        let o = pt(c);
        adj[start[c]..start[c + 1]].sort_unstable_by(|&p, &q| angle(o, pt(p), pt(q)));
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
    let slot_of = |from: usize, to: usize| -> usize {
        let list = &adj[start[from]..start[from + 1]];
        let o = pt(from);
        let k = list
            .binary_search_by(|&x| angle(o, pt(x), pt(to)))
            .unwrap_or(0);
        start[from] + k
    };
    let mut faces = Vec::new();
    for (first_from, first) in (0..n).flat_map(|c| (start[c]..start[c + 1]).map(move |s| (c, s))) {
        if used[first] {
            continue;
        }
        let mut face = Vec::new();
        let mut slot = first;
        let mut from = first_from;
        while !used[slot] {
            used[slot] = true;
            let to = adj[slot];
            face.push(from);
            // At `to`, the neighbour just clockwise of `from`.
            let back = slot_of(to, from);
            let deg = start[to + 1] - start[to];
            let k = back - start[to];
            slot = start[to] + (k + deg - 1) % deg;
            from = to;
        }
        faces.push(face);
    }
    faces
}

/// Triangulates one x-monotone piece (counter-clockwise positions) by the
/// stack scan over its vertices in lexicographic order.
fn triangulate_monotone(piece: &[usize], pt: &impl Fn(usize) -> DVec2, out: &mut Vec<[usize; 3]>) {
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
    let by_lex = |&i: &usize, &j: &usize| lex(pt(piece[i]), pt(piece[j]));
    let lo = (0..m).min_by(by_lex).unwrap_or(0);
    let hi = (0..m).max_by(by_lex).unwrap_or(0);
    // Counter-clockwise from lo to hi is the lower chain; the rest is upper.
    let mut lower = Vec::new();
    let mut i = lo;
    while i != hi {
        lower.push(piece[i]);
        i = (i + 1) % m;
    }
    let mut upper = Vec::new();
    let mut i = (lo + m - 1) % m;
    while i != hi {
        upper.push(piece[i]);
        i = (i + m - 1) % m;
    }
    // Merge the chains (each sorted) into one sequence, tagged by chain.
    let mut seq: Vec<(usize, bool)> = Vec::with_capacity(m);
    let (mut a, mut b) = (0, 0);
    while a < lower.len() || b < upper.len() {
        let take_lower = b >= upper.len()
            || (a < lower.len() && lex(pt(lower[a]), pt(upper[b])) == Ordering::Less);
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
    let mut stack: Vec<(usize, bool)> = vec![seq[0], seq[1]];
    for &(u, on_lower) in &seq[2..m - 1] {
        let top = stack[stack.len() - 1];
        if top.1 != on_lower {
            // Opposite chain: u sees the whole stack.
            for w in stack.windows(2) {
                out.push(ccw(u, w[0].0, w[1].0));
            }
            stack = vec![top, (u, on_lower)];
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
