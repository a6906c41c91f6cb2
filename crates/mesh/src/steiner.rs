//! The two insertions Delaunay refinement is made of, in a constrained
//! Delaunay mesh: a Steiner point reached from a triangle without crossing
//! a constraint (Ruppert's and Chew's circumcentres, Üngör's off-centres),
//! refused with the constraints it encroaches; and a point that splits a
//! constrained edge, though rounding puts it a little off the edge's line.
//!
//! Both carve the Bowyer–Watson cavity, check the new star before writing
//! anything (every new finite triangle strictly counter-clockwise, the hull
//! convex at the new vertex, by exact predicates), and either fill it or
//! clear their marks: a refusal leaves the mesh exactly as it was.

use petal_predicates::{check_points, orient2d, DVec2, Orientation};

use crate::handles::{pred, succ, EdgeRef, TriangleId, VertexId, GHOST};
use crate::mesh::Mesh;
use crate::records::STATE_MARK;
use crate::topology::Scratch;
use crate::{MeshError, Refusal};

/// Where a refinement walk ended.
enum Walked {
    InTriangle(u32),
    OnEdge(EdgeRef),
    OnVertex(u32),
    /// The walk would cross this constrained (or hull) side.
    Blocked(EdgeRef),
    /// The step budget ran out: a corrupted mesh.
    Lost,
}

/// What [`Edit::insert_steiner`](crate::edit::Edit::insert_steiner) did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SteinerOutcome {
    /// The point is the new vertex; its star is in
    /// [`SteinerScratch::new_triangles`].
    Inserted(VertexId),
    /// The point encroaches the constrained edges in
    /// [`SteinerScratch::encroached`] (by the caller's test); nothing changed.
    Encroaches,
    /// A walk from the start triangle to the point would cross the
    /// constrained or hull edge `a b`; nothing changed.
    Blocked {
        /// One end.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
    /// The point is this vertex already; nothing changed.
    OnVertex(VertexId),
    /// The point lies on the constrained edge `a b` (split it instead);
    /// nothing changed.
    OnConstraint {
        /// One end.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
}

/// Reusable buffers of the refinement insertions, and what they report.
#[derive(Default)]
pub struct SteinerScratch {
    cavity: Scratch,
    /// After an insertion: the finite triangles of the new vertex's star
    /// (after a split, also those its flips changed beyond the star).
    pub new_triangles: Vec<TriangleId>,
    /// After [`SteinerOutcome::Encroaches`]: the constrained edges the point
    /// encroaches, as their ends.
    pub encroached: Vec<[VertexId; 2]>,
    /// A split's sides to legalize and the triangles its flips changed.
    sides: Vec<EdgeRef>,
    flipped: Vec<u32>,
}

impl Mesh {
    /// A visibility walk that never crosses a constrained side or leaves the
    /// hull.
    fn walk_within(&self, p: DVec2, start: u32) -> Walked {
        let mut t = start;
        let mut rng = (p.x.to_bits() ^ p.y.to_bits().rotate_left(17)) | 1;
        let mut came_from = 3usize;
        for _ in 0..3 * self.live_tris + 16 {
            let tri = self.tris[t as usize];
            let corners = tri.v.map(|v| self.pos(v));
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            let r = (((rng & 0xFFFF_FFFF) * 3) >> 32) as usize;
            let (mut zeros, mut zero_edge) = (0, 0);
            let mut exit = None;
            let mut k = pred(r);
            for _ in 0..3 {
                k = succ(k);
                if k == came_from {
                    continue;
                }
                match orient2d(corners[succ(k)], corners[pred(k)], p) {
                    Orientation::Clockwise => {
                        exit = Some(k);
                        break;
                    }
                    Orientation::Collinear => {
                        zeros += 1;
                        zero_edge = k;
                    }
                    Orientation::CounterClockwise => {}
                }
            }
            let Some(k) = exit else {
                return match zeros {
                    0 => Walked::InTriangle(t),
                    1 => Walked::OnEdge(EdgeRef::new(t, zero_edge as u32)),
                    // Two edge lines through p meet at the corner between them.
                    _ => Walked::OnVertex(
                        (0..3)
                            .map(|c| tri.v[c])
                            .find(|&v| self.pos(v) == p)
                            .unwrap_or(tri.v[0]),
                    ),
                };
            };
            let side = EdgeRef::new(t, k as u32);
            let next = tri.n[k];
            if self.is_constraint_side(side) || self.rec(next).is_ghost() {
                return Walked::Blocked(side);
            }
            t = next.tri();
            came_from = next.k();
        }
        Walked::Lost
    }

    /// The finite triangle `t` names, or the error for a stale one.
    fn finite_triangle(&self, t: TriangleId) -> Result<u32, MeshError> {
        match self.tris.get(t.0 as usize) {
            Some(tri) if tri.is_live() && !tri.is_ghost() => Ok(t.0),
            _ => Err(MeshError::StaleTriangle { triangle: t }),
        }
    }

    /// Checks the star from `p` over the carved boundary: no constrained
    /// edge inside the cavity (reached on both sides, round one of its
    /// ends: it would vanish), no vertex inside it, every new finite
    /// triangle strictly counter-clockwise, and the hull convex at `p`.
    /// `splitting`: the edge being split, whose two sides are in the cavity
    /// by design.
    fn star_is_valid(
        &self,
        p: DVec2,
        s: &Scratch,
        splitting: Option<EdgeRef>,
    ) -> Result<(), Refusal> {
        for &t in &s.cavity {
            let tri = &self.tris[t as usize];
            for k in 0..3 {
                let side = EdgeRef::new(t, k as u32);
                let split_here = splitting.is_some_and(|e| side == e || side == self.sym(e));
                if !split_here
                    && tri.flags[k] & crate::records::EDGE_CONSTRAINED != 0
                    && self.rec(tri.n[k]).state & STATE_MARK != 0
                {
                    return Err(Refusal::ConstraintRemoved);
                }
            }
        }
        // Every corner of the cavity is on its boundary: a point rounding
        // put off its edge can carve all the way round a vertex, which the
        // star would then lose (a 1e-9 cluster did). The cavity is
        // connected, so by Euler's formula its triangles number its
        // boundary edges + 2 * (interior vertices + holes) - 2: one count
        // answers in O(1) what a scan of the corners did in 7% of a
        // refinement. (The ghost vertex counts as any other: swallowing the
        // whole hull is caught too.) A pinched boundary, the one way the
        // count could hide an interior vertex, splits into two loops, one
        // of which does not wind round `p` and so has an edge that is not
        // counter-clockwise from it: the check below refuses that.
        if s.cavity.len() + 2 != s.boundary.len() {
            return Err(Refusal::VertexOrphaned);
        }
        debug_assert!(all_on_boundary(
            s.cavity
                .iter()
                .flat_map(|&t| self.tris[t as usize].v)
                .filter(|&c| c != GHOST),
            s.boundary.iter().map(|&(_, a, _, _, _)| a)
        ));
        let (mut before, mut after) = (None, None);
        for &(_, a, b, _, _) in &s.boundary {
            if a == GHOST {
                after = Some(b);
            } else if b == GHOST {
                before = Some(a);
            } else if !orient2d(self.pos(a), self.pos(b), p).is_ccw() {
                return Err(Refusal::NotCounterClockwise);
            }
        }
        // New hull edges before -> p -> after: a left turn or straight on.
        if let (Some(x), Some(y)) = (before, after) {
            if orient2d(self.pos(x), p, self.pos(y)) == Orientation::Clockwise {
                return Err(Refusal::HullNotConvex);
            }
        }
        Ok(())
    }

    /// Fills the carved cavity with a star from a new vertex at `p` and
    /// lists the star's finite triangles.
    fn commit_star(&mut self, p: DVec2, out: &mut SteinerScratch) -> u32 {
        let v = self.alloc_vertex(p);
        self.fill_cavity(v, &mut out.cavity);
        // The hint grid grows with the mesh (rebuilt as the vertices
        // double, O(1) amortised), so the first update after a refinement
        // of millions of points does not rebuild it from nothing.
        self.refresh_hint_grid();
        self.note_hint(v);
        v
    }

    /// The finite triangles of the star just made: the cavity fill's new
    /// triangles (one per boundary edge, ghosts among them), in the order
    /// they were made. Reading them from the fill's list instead of walking
    /// the new vertex's ring saves 500 instructions a Steiner point.
    fn list_star(&self, created: &[u32], out: &mut Vec<TriangleId>) {
        out.clear();
        out.extend(
            created
                .iter()
                .filter(|&&t| !self.tris[t as usize].is_ghost())
                .map(|&t| TriangleId(t)),
        );
    }

    /// See [`Edit::insert_steiner`](crate::edit::Edit::insert_steiner).
    pub(crate) fn insert_steiner(
        &mut self,
        p: DVec2,
        start: TriangleId,
        encroaches: &mut dyn FnMut([VertexId; 2], [DVec2; 2]) -> bool,
        out: &mut SteinerScratch,
    ) -> Result<SteinerOutcome, MeshError> {
        check_points(&[p])?;
        if !self.delaunay {
            return Err(MeshError::NotDelaunay);
        }
        let start = self.finite_triangle(start)?;
        let t = match self.walk_within(p, start) {
            Walked::InTriangle(t) => t,
            Walked::OnEdge(e) if self.is_constraint_side(e) => {
                let (a, b) = (self.vid(self.org(e)), self.vid(self.dest(e)));
                return Ok(SteinerOutcome::OnConstraint { a, b });
            }
            Walked::OnEdge(e) => e.tri(),
            Walked::OnVertex(v) => return Ok(SteinerOutcome::OnVertex(self.vid(v))),
            Walked::Blocked(e) => {
                let (a, b) = (self.vid(self.org(e)), self.vid(self.dest(e)));
                return Ok(SteinerOutcome::Blocked { a, b });
            }
            Walked::Lost => return Err(MeshError::BadReplacement(Refusal::WalkStuck)),
        };
        let s = &mut out.cavity;
        s.stack.clear();
        s.cavity.clear();
        s.boundary.clear();
        self.tri_mut(t as usize).state |= STATE_MARK;
        s.stack.push(t);
        self.carve_cavity(p, s);
        out.encroached.clear();
        for &(_, a, b, flags, _) in &s.boundary {
            if flags & crate::records::EDGE_CONSTRAINED != 0
                && a != GHOST
                && b != GHOST
                && encroaches([self.vid(a), self.vid(b)], [self.pos(a), self.pos(b)])
            {
                out.encroached.push([self.vid(a), self.vid(b)]);
            }
        }
        if !out.encroached.is_empty() {
            self.unmark_cavity(s);
            return Ok(SteinerOutcome::Encroaches);
        }
        if let Err(refusal) = self.star_is_valid(p, s, None) {
            self.unmark_cavity(s);
            return Err(MeshError::BadReplacement(refusal));
        }
        let v = self.commit_star(p, out);
        self.list_star(&out.cavity.created, &mut out.new_triangles);
        Ok(SteinerOutcome::Inserted(self.vid(v)))
    }

    /// See [`Edit::split_edge`](crate::edit::Edit::split_edge).
    pub(crate) fn split_edge(
        &mut self,
        a: VertexId,
        b: VertexId,
        p: DVec2,
        out: &mut SteinerScratch,
    ) -> Result<VertexId, MeshError> {
        check_points(&[p])?;
        if !self.delaunay {
            return Err(MeshError::NotDelaunay);
        }
        let e = self.existing_edge(a, b)?;
        for end in [self.org(e), self.dest(e)] {
            if self.pos(end) == p {
                return Err(MeshError::DuplicateVertex {
                    x: p.x,
                    y: p.y,
                    existing: self.vid(end),
                });
            }
        }
        let twin = self.sym(e);
        let s = &mut out.cavity;
        s.stack.clear();
        s.cavity.clear();
        s.boundary.clear();
        // Both sides go, whatever their conflict test says: the edge is
        // split topologically, and flips below restore the Delaunay property
        // where a forced side was not in conflict.
        for t in [e.tri(), twin.tri()] {
            self.tri_mut(t as usize).state |= STATE_MARK;
            s.stack.push(t);
        }
        self.carve_cavity(p, s);
        // Beyond the hull, the ghosts in conflict join the cavity as in any
        // insertion outside it, so the hull stays convex; the triangles
        // made there take the ghosts' region.
        let valid = self.star_is_valid(p, s, Some(e));
        if let Err(refusal) = valid {
            self.unmark_cavity(s);
            return Err(MeshError::BadReplacement(refusal));
        }
        let split = self.unconstrain_for_split(e);
        let v = self.commit_star(p, out);
        if let Some((x, y, marker)) = split {
            self.constrain_halves(x, v, y, marker);
        }
        // Every new edge (the link and the spokes) is tested: with the
        // forced sides the star need not be Delaunay anywhere in it.
        let (mut sides, mut flipped) = (
            std::mem::take(&mut out.sides),
            std::mem::take(&mut out.flipped),
        );
        sides.clear();
        flipped.clear();
        sides.extend(
            out.cavity
                .created
                .iter()
                .flat_map(|&t| (0..3).map(move |k| EdgeRef::new(t, k))),
        );
        self.legalize_sides_noting(&mut sides, &mut |t| flipped.push(t));
        self.list_star(&out.cavity.created, &mut out.new_triangles);
        // Flips may reach past the star: those triangles are new too.
        for &t in &flipped {
            let id = TriangleId(t);
            if !self.tris[t as usize].is_ghost() && !out.new_triangles.contains(&id) {
                out.new_triangles.push(id);
            }
        }
        (out.sides, out.flipped) = (sides, flipped);
        Ok(self.vid(v))
    }
}

/// Whether every vertex of `corners` is one of `boundary`. A short boundary
/// is scanned; a long one (the first circumcentres in the mesh of a nearly
/// cocircular polygon carve thousands of triangles, and a scan per corner
/// made refinement quadratic there) is sorted and searched.
fn all_on_boundary(
    corners: impl Iterator<Item = u32>,
    boundary: impl Iterator<Item = u32> + Clone,
) -> bool {
    const SCAN: usize = 24;
    let mut ends: Vec<u32> = Vec::new();
    if boundary.clone().nth(SCAN).is_some() {
        ends.extend(boundary.clone());
        ends.sort_unstable();
    }
    let mut corners = corners;
    if ends.is_empty() {
        corners.all(|c| boundary.clone().any(|a| a == c))
    } else {
        corners.all(|c| ends.binary_search(&c).is_ok())
    }
}

#[cfg(test)]
mod tests {
    use super::all_on_boundary;

    /// Both ways of answering agree with a plain scan, for boundaries on
    /// either side of the switch and corners on and off them.
    #[test]
    fn all_on_boundary_agrees_with_a_scan() {
        for len in [0usize, 3, 24, 25, 200] {
            let boundary: Vec<u32> = (0..len as u32).map(|i| i * 7 % 1009).collect();
            for extra in [None, Some(5u32), Some(1008)] {
                let mut corners: Vec<u32> = boundary.iter().rev().copied().collect();
                corners.extend(extra);
                let want = corners.iter().all(|c| boundary.contains(c));
                assert_eq!(
                    all_on_boundary(corners.iter().copied(), boundary.iter().copied()),
                    want,
                    "{len} {extra:?}"
                );
            }
        }
    }
}
