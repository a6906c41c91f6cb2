//! Inserting a constraint into a constrained Delaunay mesh in place: the
//! triangles the segment crosses are removed and each side, a
//! pseudo-polygon on the segment, is re-triangulated by Anglada's recursive
//! algorithm (the vertex whose circle through the base holds no other
//! chain vertex, then the two sides of it), which gives the constrained
//! Delaunay triangulation directly, without flips.

use petal_predicates::{orient2d, point_on_segment, BaseEdge, OnSegment, Orientation};

use crate::caches::{Link, Piece, Planned, SegmentScratch};
use crate::handles::{pred, succ, EdgeRef, TriangleId, VertexId, GHOST, NONE};
use crate::mesh::Mesh;
use crate::records::{edge_key, Tri, EDGE_CONSTRAINED, STATE_LIVE, STATE_MARK};
use crate::{MeshError, Refusal};

/// Longest side chain the in-place method triangulates.
const MAX_CHAIN: usize = 128;

/// The buffers `replace_crossed` works in: the boundary by first vertex,
/// an index of it, its rest, and the open edges.
type ReplaceBuffers<'a> = (
    &'a mut Vec<u32>,
    &'a mut Vec<u32>,
    &'a mut Vec<(u32, EdgeRef, u8)>,
    &'a mut Vec<(u32, u32, EdgeRef)>,
);

/// Finding a boundary edge of the crossed region by its vertices: a scan of
/// `from` for short boundaries, a small hash table (linear probing on the
/// first vertex) for long ones, where scans would cost k^2 for k crossed
/// triangles.
struct BoundaryIndex<'a> {
    from: &'a [u32],
    rest: &'a [(u32, EdgeRef, u8)],
    index: &'a [u32],
    bits: u32,
}

impl<'a> BoundaryIndex<'a> {
    fn new(
        from: &'a [u32],
        index: &'a mut Vec<u32>,
        rest: &'a [(u32, EdgeRef, u8)],
    ) -> BoundaryIndex<'a> {
        let bits = if from.len() > 24 {
            (2 * from.len()).next_power_of_two().trailing_zeros()
        } else {
            0
        };
        if bits > 0 {
            index.clear();
            index.resize(1 << bits, NONE);
            let mask = (1 << bits) - 1;
            for (m, &x) in from.iter().enumerate() {
                let mut h = Self::bucket(x, bits);
                while index[h] != NONE {
                    h = (h + 1) & mask;
                }
                index[h] = m as u32;
            }
        }
        BoundaryIndex {
            from,
            rest,
            index,
            bits,
        }
    }

    #[inline]
    fn bucket(x: u32, bits: u32) -> usize {
        x.wrapping_mul(0x9E37_79B9)
            .checked_shr(32 - bits)
            .unwrap_or(0) as usize
    }

    /// The boundary edge `x -> y`, as its index in `from` and `rest`.
    #[inline]
    fn find(&self, x: u32, y: u32) -> Option<usize> {
        if self.bits == 0 {
            return (0..self.from.len()).find(|&m| self.from[m] == x && self.rest[m].0 == y);
        }
        let mask = (1 << self.bits) - 1;
        let mut h = Self::bucket(x, self.bits);
        loop {
            let m = self.index[h];
            if m == NONE {
                return None;
            }
            if self.from[m as usize] == x && self.rest[m as usize].0 == y {
                return Some(m as usize);
            }
            h = (h + 1) & mask;
        }
    }
}

/// Whether `chain` names a vertex twice (`buffer` is scratch space).
fn has_repeat(chain: &[u32], buffer: &mut Vec<u32>) -> bool {
    if chain.len() <= 8 {
        return chain
            .iter()
            .enumerate()
            .any(|(i, v)| chain[i + 1..].contains(v));
    }
    buffer.clear();
    buffer.extend_from_slice(chain);
    buffer.sort_unstable();
    buffer.windows(2).any(|w| w[0] == w[1])
}

/// The next piece of `pool` after the `used` ones, emptied, starting (and
/// for now ending) at `start`.
fn take_piece<'a>(pool: &'a mut Vec<Piece>, used: &mut usize, start: u32) -> &'a mut Piece {
    if *used == pool.len() {
        pool.push(Piece::default());
    }
    let p = &mut pool[*used];
    *used += 1;
    p.start = start;
    p.end = start;
    p.crossed.clear();
    p.left.clear();
    p.right.clear();
    p
}

/// One stretch of a segment between two vertices of a mesh, from
/// [`Edit::segment_walk`](crate::edit::Edit::segment_walk): from `start` to `end` with no vertex on it in
/// between; the triangles it crosses in order, and the vertices left and
/// right of it in the order it passes them (empty when the stretch is an
/// edge already).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SegmentPiece {
    /// Where the stretch starts.
    pub start: VertexId,
    /// Where it ends.
    pub end: VertexId,
    /// The triangles it crosses, in order.
    pub crossed: Vec<TriangleId>,
    /// The vertices left of it, in the order it passes them.
    pub left: Vec<VertexId>,
    /// The vertices right of it, likewise.
    pub right: Vec<VertexId>,
}

impl Mesh {
    /// See [`Edit::insert_segment_delaunay`](crate::edit::Edit::insert_segment_delaunay).
    pub(crate) fn insert_segment_delaunay(
        &mut self,
        a: VertexId,
        b: VertexId,
    ) -> Result<bool, MeshError> {
        self.insert_segment_reporting(a, b, None)
    }

    /// See [`Edit::insert_segment_delaunay_pieces`](crate::edit::Edit::insert_segment_delaunay_pieces).
    pub(crate) fn insert_segment_delaunay_pieces(
        &mut self,
        a: VertexId,
        b: VertexId,
        pieces: &mut Vec<(VertexId, VertexId)>,
    ) -> Result<bool, MeshError> {
        self.insert_segment_reporting(a, b, Some(pieces))
    }

    /// Both of the above: the pieces go to `report` when one is given.
    fn insert_segment_reporting(
        &mut self,
        a: VertexId,
        b: VertexId,
        report: Option<&mut Vec<(VertexId, VertexId)>>,
    ) -> Result<bool, MeshError> {
        let (ra, rb) = (self.validate_vertex(a)?, self.validate_vertex(b)?);
        if ra == rb || !self.delaunay || self.ghost_tri == NONE {
            return Ok(false);
        }
        let mut scratch = std::mem::take(&mut self.segment_scratch);
        let done = self.insert_segment_with(ra, rb, &mut scratch);
        if let (Ok(true), Some(pieces)) = (&done, report) {
            let used = scratch.pieces_used;
            pieces.extend(
                scratch.pieces[..used]
                    .iter()
                    .map(|p| (self.vid(p.start), self.vid(p.end))),
            );
        }
        self.segment_scratch = scratch;
        done
    }

    /// [`Mesh::insert_segment_delaunay`] on valid distinct raw vertices,
    /// with reusable buffers.
    fn insert_segment_with(
        &mut self,
        ra: u32,
        rb: u32,
        s: &mut SegmentScratch,
    ) -> Result<bool, MeshError> {
        let Some(used) = self.segment_pieces(ra, rb, &mut s.pieces)? else {
            return Ok(false);
        };
        s.pieces_used = used;
        let pieces = &s.pieces[..used];
        // Anglada's recursion is quadratic in a side's length at worst: long
        // crossings go to the general method (linear scans, then flips).
        if pieces
            .iter()
            .any(|p| p.left.len().max(p.right.len()) > MAX_CHAIN)
        {
            return Ok(false);
        }
        // A side that passes a vertex twice has a slit: an edge inside the
        // crossed region that the segment does not cross (the edge to a
        // vertex whose other triangles are all crossed, common beside a
        // vertex of degree 3). The recursion below knows only the chain:
        // it re-creates such an edge as it likes, which is right for an
        // ordinary edge but loses a constraint. So a slit that is a
        // constraint goes to the general method, which keeps it.
        if pieces.iter().any(|p| {
            (has_repeat(&p.left, &mut s.from) || has_repeat(&p.right, &mut s.from))
                && self.has_constrained_slit(&p.crossed)
        }) {
            return Ok(false);
        }
        // Plan every side before the first change: each crossing piece's
        // triangles, with how each edge links (to a planned triangle, to
        // the region's boundary, or across the segment).
        s.plan.clear();
        s.plan_ends.clear();
        for p in pieces {
            if p.crossed.is_empty() {
                continue;
            }
            let start = s.plan.len();
            s.chain.clear();
            s.chain.extend_from_slice(&p.left);
            if !self.pseudo_polygon(
                p.start,
                p.end,
                start,
                &mut s.chain,
                Link::Segment,
                &mut s.plan,
            ) {
                return Ok(false);
            }
            let right_top = s.plan.len() - start;
            s.chain.clear();
            s.chain.extend(p.right.iter().rev());
            if !self.pseudo_polygon(
                p.end,
                p.start,
                start,
                &mut s.chain,
                Link::Segment,
                &mut s.plan,
            ) {
                return Ok(false);
            }
            // k crossed triangles span k + 2 vertices: k new ones.
            if s.plan.len() - start != p.crossed.len() || right_top == 0 {
                return Ok(false);
            }
            s.plan_ends.push((s.plan.len(), right_top));
        }
        let mut start = 0;
        let mut ends = 0;
        for p in &s.pieces[..used] {
            if p.crossed.is_empty() {
                self.mark_constrained(p.start, p.end);
                continue;
            }
            let (end, right_top) = s.plan_ends[ends];
            ends += 1;
            let plan = &s.plan[start..end];
            start = end;
            let buffers = (&mut s.from, &mut s.from_index, &mut s.rest, &mut s.open);
            self.replace_crossed(&p.crossed, plan, right_top, buffers);
        }
        self.walk_hint.set(self.verts[ra as usize].tri);
        Ok(true)
    }

    /// Whether two of the `crossed` triangles share a constrained edge.
    fn has_constrained_slit(&self, crossed: &[u32]) -> bool {
        crossed.iter().any(|&t| {
            (0..3)
                .map(|k| EdgeRef::new(t, k))
                .any(|e| self.is_constraint_side(e) && crossed.contains(&self.sym(e).tri()))
        })
    }

    /// See [`Edit::segment_walk`](crate::edit::Edit::segment_walk).
    pub(crate) fn segment_walk(
        &self,
        a: VertexId,
        b: VertexId,
    ) -> Result<Vec<SegmentPiece>, MeshError> {
        let (ra, rb) = (self.validate_vertex(a)?, self.validate_vertex(b)?);
        if self.ghost_tri == NONE {
            return Err(MeshError::BadReplacement(Refusal::NoTriangles));
        }
        let mut pieces = Vec::new();
        let used = self
            .segment_pieces(ra, rb, &mut pieces)?
            .ok_or(MeshError::BadReplacement(Refusal::WalkStuck))?;
        pieces.truncate(used);
        Ok(pieces
            .into_iter()
            .map(|p| SegmentPiece {
                start: self.vid(p.start),
                end: self.vid(p.end),
                crossed: p.crossed.into_iter().map(Mesh::tid).collect(),
                left: p.left.into_iter().map(|v| self.vid(v)).collect(),
                right: p.right.into_iter().map(|v| self.vid(v)).collect(),
            })
            .collect())
    }

    /// The walk along `a -> b` (read-only): pieces between the vertices on
    /// the segment, each with the triangles it crosses and its left and
    /// right chains. `None` if the walk meets something it does not expect
    /// (then the caller's general method decides).
    /// The pieces go into a prefix of `pool` (whose pieces and their
    /// buffers are reused); returns its length.
    fn segment_pieces(
        &self,
        a: u32,
        b: u32,
        pool: &mut Vec<Piece>,
    ) -> Result<Option<usize>, MeshError> {
        let pb = self.pos(b);
        let mut used = 0;
        let mut s = a;
        let mut guard = 2 * (self.tris.len() + self.verts.len()) + 8;
        while s != b {
            let ps = self.pos(s);
            let mut along = None;
            let mut wedge = None;
            // Each neighbour is the far corner of one triangle round s and
            // the near corner of the next: one orientation test each.
            let side = |c: u32| (c != GHOST).then(|| orient2d(ps, self.pos(c), pb));
            let mut ring = self.raw_ring(s).peekable();
            let mut x_side = ring.peek().map(|&e| side(self.org(e)));
            for e in ring {
                let (x, y) = (self.org(e), self.dest(e));
                let y_side = side(y);
                if y_side == Some(Orientation::Collinear)
                    && matches!(
                        point_on_segment(self.pos(y), ps, pb),
                        OnSegment::AtEnd | OnSegment::Interior
                    )
                {
                    along = Some(y);
                }
                if x_side.flatten() == Some(Orientation::CounterClockwise)
                    && y_side == Some(Orientation::Clockwise)
                {
                    wedge = Some((e.tri(), x, y));
                }
                x_side = Some(y_side);
            }
            if let Some(c) = along {
                take_piece(pool, &mut used, s).end = c;
                s = c;
                continue;
            }
            let Some((t0, mut x, mut y)) = wedge else {
                return Ok(None);
            };
            let piece = take_piece(pool, &mut used, s);
            piece.crossed.push(t0);
            piece.left.push(y);
            piece.right.push(x);
            let mut cur = t0;
            loop {
                guard = match guard.checked_sub(1) {
                    Some(g) => g,
                    None => return Ok(None),
                };
                let tri = &self.tris[cur as usize];
                let Some(k) = (0..3).find(|&k| tri.v[k] != x && tri.v[k] != y) else {
                    return Ok(None);
                };
                if tri.flags[k] & EDGE_CONSTRAINED != 0 {
                    return Err(MeshError::CrossesConstraint {
                        a: self.vid(x),
                        b: self.vid(y),
                    });
                }
                let twin = tri.n[k];
                if self.is_ghost_side(twin) {
                    return Ok(None);
                }
                let z = self.apex(twin);
                cur = twin.tri();
                piece.crossed.push(cur);
                match orient2d(ps, pb, self.pos(z)) {
                    Orientation::CounterClockwise => {
                        piece.left.push(z);
                        y = z;
                    }
                    Orientation::Clockwise => {
                        piece.right.push(z);
                        x = z;
                    }
                    Orientation::Collinear => {
                        piece.end = z;
                        break;
                    }
                }
            }
            s = piece.end;
        }
        Ok(Some(used))
    }

    /// Anglada's recursion on the pseudo-polygon with base `a -> b` and
    /// `chain` (from `a`'s side to `b`'s) on the base's left: the chain
    /// vertex whose circle with the base holds no other chain vertex makes
    /// a triangle, and each side of it is a smaller pseudo-polygon. Pushes
    /// counter-clockwise triangles, each with its links, its base edge to
    /// `base`; false if one would be degenerate.
    fn pseudo_polygon(
        &self,
        a: u32,
        b: u32,
        start: usize,
        chain: &mut [u32],
        base: Link,
        out: &mut Vec<Planned>,
    ) -> bool {
        if chain.is_empty() {
            return false;
        }
        let (pa, pb) = (self.pos(a), self.pos(b));
        // The vertex of largest angle over the base: each vertex's dot and
        // cross products are computed once, and most comparisons are two
        // products (exact incircle tests where they cannot decide).
        let edge = BaseEdge::new(pa, pb);
        let mut c = 0;
        let mut pc = self.pos(chain[0]);
        let mut sc = edge.subtended(pc);
        for (i, &x) in chain.iter().enumerate().skip(1) {
            let pd = self.pos(x);
            let sd = edge.subtended(pd);
            if edge.in_circle(pc, &sc, pd, &sd) {
                (c, pc, sc) = (i, pd, sd);
            }
        }
        let v = chain[c];
        if orient2d(pa, pb, self.pos(v)) != Orientation::CounterClockwise {
            return false;
        }
        // (a, b, v): edge 0 is b -> v, edge 1 is v -> a, edge 2 the base.
        let me = (out.len() - start) as u32;
        out.push(Planned {
            v: [a, b, v],
            links: [Link::Boundary, Link::Boundary, base],
        });
        let (before, rest) = chain.split_at_mut(c);
        let rest = &mut rest[1..];
        // A side with chain vertices is a smaller pseudo-polygon whose first
        // triangle (pushed next) stands on this triangle's edge.
        if !before.is_empty() {
            out[start + me as usize].links[1] = Link::Planned((out.len() - start) as u32);
            if !self.pseudo_polygon(a, v, start, before, Link::Planned(me), out) {
                return false;
            }
        }
        if !rest.is_empty() {
            out[start + me as usize].links[0] = Link::Planned((out.len() - start) as u32);
            if !self.pseudo_polygon(v, b, start, rest, Link::Planned(me), out) {
                return false;
            }
        }
        true
    }

    /// Replaces the `crossed` triangles of one piece by its `plan` (as many
    /// triangles, filling the same region, the left side first and the
    /// right side from index `right_top`), reusing
    /// their slots: planned links become references, boundary edges are
    /// matched to the outside, and the two first triangles meet across the
    /// new constrained edge.
    fn replace_crossed(
        &mut self,
        crossed: &[u32],
        plan: &[Planned],
        right_top: usize,
        buffers: ReplaceBuffers<'_>,
    ) {
        let (from, from_index, rest, open) = buffers;
        from.clear();
        rest.clear();
        open.clear();
        let region = self.tris[crossed[0] as usize].region;
        self.read_crossed_boundary(crossed, from, rest);
        let boundary = BoundaryIndex::new(from, from_index, rest);
        let boundary_edge = |x: u32, y: u32| boundary.find(x, y);
        let slot = |i: usize| crossed[i];
        // Every link as a reference first. A side chain may pass a vertex
        // twice (the segment sweeps past a fan of its edges): the edge
        // between the two visits is then a boundary edge of neither side's
        // plan but shared by two planned triangles, matched like any open
        // edge.
        // Each triangle is written as soon as its links are known; an open
        // edge matched later patches the earlier triangle's side.
        for (i, planned) in plan.iter().enumerate() {
            let t = slot(i);
            let mut n = [EdgeRef::NONE; 3];
            let mut flags = [0u8; 3];
            for k in 0..3 {
                match planned.links[k] {
                    Link::Planned(j) => {
                        let j = j as usize;
                        // A child meets us with its base (edge 2); a parent
                        // with the side it handed down.
                        let e = if j > i {
                            Some(2)
                        } else {
                            plan[j]
                                .links
                                .iter()
                                .position(|l| *l == Link::Planned(i as u32))
                        };
                        n[k] = EdgeRef::new(slot(j), e.expect("planned links are mutual") as u32);
                    }
                    Link::Segment => {
                        let other = if i == 0 { right_top } else { 0 };
                        n[k] = EdgeRef::new(slot(other), 2);
                        flags[k] = EDGE_CONSTRAINED;
                    }
                    Link::Boundary => {
                        let (x, y) = (planned.v[succ(k)], planned.v[pred(k)]);
                        match boundary_edge(x, y) {
                            Some(m) => {
                                let twin = rest[m].1;
                                n[k] = twin;
                                flags[k] = rest[m].2;
                                // The outer neighbour points back at us.
                                self.set_sym(twin, EdgeRef::new(t, k as u32));
                            }
                            None => match open.iter().position(|o| o.0 == y && o.1 == x) {
                                Some(o) => {
                                    // An earlier planned triangle's side: it
                                    // is written already, so patch it.
                                    let (_, _, earlier) = open.swap_remove(o);
                                    n[k] = earlier;
                                    self.set_sym(earlier, EdgeRef::new(t, k as u32));
                                }
                                None => open.push((x, y, EdgeRef::new(t, k as u32))),
                            },
                        }
                    }
                }
            }
            *self.tri_mut(t as usize) = Tri {
                v: planned.v,
                n,
                flags,
                state: STATE_LIVE,
                region,
            };
            for x in planned.v {
                self.vert_mut(x as usize).tri = t;
            }
        }
        debug_assert!(open.is_empty(), "unmatched edges {open:?}");
    }

    /// The boundary of the crossed region, by the edge's first vertex (each
    /// vertex of a simple polygon starts one boundary edge): its second
    /// vertex, outer side and flags. The crossed triangles carry the mark
    /// bit from here on; the sets involved are small, so plain vectors beat
    /// hashing. Markers of the edges inside the region go with them.
    fn read_crossed_boundary(
        &mut self,
        crossed: &[u32],
        from: &mut Vec<u32>,
        rest: &mut Vec<(u32, EdgeRef, u8)>,
    ) {
        for &t in crossed {
            self.tri_mut(t as usize).state |= STATE_MARK;
        }
        for &t in crossed {
            let tri = self.tris[t as usize];
            for k in 0..3 {
                let (x, y) = (tri.org(k), tri.dest(k));
                if self.rec(tri.n[k]).state & STATE_MARK != 0 {
                    if !self.edge_markers.is_empty() {
                        self.put_marker(edge_key(x, y), None);
                    }
                } else {
                    from.push(x);
                    rest.push((y, tri.n[k], tri.flags[k]));
                }
            }
        }
    }

    /// Marks the existing edge `a b` as a constraint on both sides.
    fn mark_constrained(&mut self, a: u32, b: u32) {
        // e has apex a: its edge a -> org(e) is lprev(e).
        let found = self.raw_ring(a).find(|&e| self.org(e) == b);
        if let Some(e) = found {
            self.set_constraint_flag(e.lprev(), true);
        }
    }
}
