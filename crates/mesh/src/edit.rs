//! The editing layer: the primitives `petal-update` (and refinement after
//! it) builds updates from, kept apart from [`Mesh`]'s everyday API as
//! spade keeps `TriangulationExt` apart from `Triangulation`. Bring them in
//! with `use petal_mesh::edit::Edit`.
//!
//! Each primitive checks what it needs and refuses with an error, leaving
//! the mesh unchanged, rather than break an invariant; but unlike the
//! updates of `petal-update` they do not choose a method for the caller:
//! the in-place fast paths answer [`InPlace::Declined`] where they do not
//! apply, and the caller runs its general method.

use petal_predicates::DVec2;

use crate::{Location, Mesh, MeshError, VertexId};

pub use crate::replace::{Corner, Replacement};
pub use crate::segment::SegmentPiece;
pub use crate::steiner::{SteinerOutcome, SteinerScratch};
use crate::TriangleId;

/// What an in-place fast path did: the work, or nothing (it does not apply
/// here, and the caller's general method is to run instead).
#[must_use = "a declined fast path changed nothing: the caller's general method must run"]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InPlace {
    /// The update is made.
    Done,
    /// Nothing changed: the fast path does not apply.
    Declined,
}

impl InPlace {
    fn from_done(done: bool) -> InPlace {
        if done {
            InPlace::Done
        } else {
            InPlace::Declined
        }
    }
}

/// The editing primitives of a [`Mesh`]; see the module docs.
pub trait Edit {
    /// Replaces a region of triangles, atomically: either every check below
    /// passes and the mesh is changed, or a [`MeshError::BadReplacement`]
    /// says which failed and the mesh is exactly as it was. Returns the
    /// inserted vertex, if any. The checks are local (proportional to the
    /// region), so an update keeps a cost proportional to what it changes:
    ///
    /// * every old triangle exists, once;
    /// * every new finite triangle is strictly counter-clockwise (exact);
    /// * the new triangles' edges pair up inside the region and leave exactly
    ///   the old region's boundary, each boundary edge once, in the same
    ///   direction; with every triangle positively oriented this makes the new
    ///   triangles tile exactly the old region (their indicator functions sum to
    ///   the boundary's winding number, as the old ones did);
    /// * the hull stays convex where new ghost triangles meet;
    /// * constrained edges inside the region are kept (or split into collinear
    ///   pieces at new vertices on them), except those at the deleted vertex.
    ///
    /// This is the low-level editing layer that `petal-update` and
    /// `petal-refine` are built on. Boundary edges keep their flags and
    /// markers; markers of edges that disappear are dropped.
    ///
    /// ```
    /// use petal_mesh::edit::{Corner, Edit, Replacement};
    /// use petal_mesh::{DVec2, Mesh};
    /// let pts = [DVec2::new(0.0, 0.0), DVec2::new(4.0, 0.0), DVec2::new(0.0, 4.0)];
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let [a, b, c] = [0, 1, 2].map(|i| Corner::Vertex(mesh.vertex(i).unwrap()));
    /// // Split the triangle at (1, 1): three triangles around the new vertex.
    /// let v = mesh.replace(&Replacement {
    ///     old: &[[a, b, c]],
    ///     new: &[[a, b, Corner::New], [b, c, Corner::New], [c, a, Corner::New]],
    ///     insert: Some(DVec2::new(1.0, 1.0)),
    ///     delete: &[],
    ///     keeps_delaunay: false,
    /// }).unwrap();
    /// assert!(v.is_some());
    /// assert_eq!(mesh.triangle_count(), 3);
    /// assert!(mesh.check().is_ok());
    /// ```
    fn replace(&mut self, r: &Replacement) -> Result<Option<VertexId>, MeshError>;

    /// Lawson's flips from the given edges outwards: every unconstrained
    /// edge between two finite triangles whose far vertex lies strictly
    /// inside the other's circumcircle is flipped, and the edges around a
    /// flip are tested again. Restores the (constrained) Delaunay property
    /// after a local change that can only have broken it at those edges
    /// (an unmarked constraint, a re-triangulated hole's boundary). Does not
    /// change whether the mesh claims to be Delaunay. Returns the number of
    /// flips. Terminates on every input (each flip raises the sorted angle
    /// vector of the two triangles).
    fn legalize_edges(&mut self, edges: &[(VertexId, VertexId)]) -> usize;

    /// Locates `p` for an update: the walk starts at the walk hint when one
    /// was set ([`Mesh::set_walk_hint`]), else at a recent vertex of `p`'s
    /// cell in the mesh's grid of insertion hints (built and refreshed as
    /// the mesh grows, hence `&mut`), so that points in any order are found
    /// in a few steps.
    fn locate_for_update(&mut self, p: DVec2) -> Location;

    /// Deletes vertex `v` from a mesh that claims to be (constrained)
    /// Delaunay, keeping it so, when `v` is an interior vertex with no
    /// constraint at it; returns `Ok(InPlace::Declined)` without changing anything
    /// otherwise (a hull vertex, a constraint, a mesh that does not claim
    /// Delaunay), for the caller's general method.
    ///
    /// While the hole's polygon (the ring of `v`) has more than three
    /// sides, an ear `(r-, r, r+)` that is strictly convex with `v`
    /// strictly on the far side of `r- r+` (so that the ear is the triangle
    /// a flip of `v r` would make: the sequence is a valid flip sequence),
    /// and whose circle holds no other ring vertex, is cut: it is a
    /// triangle of the result (the hole's triangles are the Delaunay
    /// triangles of its ring). The last three ring vertices make the last
    /// triangle. When no such ear exists (cocircular rings) any flippable
    /// ear is taken and Lawson's flips from the new triangles settle the
    /// hole; when no ear is flippable at all (`v` on every diagonal)
    /// nothing changes and the answer is `Ok(InPlace::Declined)`. The whole plan is
    /// made on the ring before the first write.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`].
    fn delete_interior_vertex_delaunay(&mut self, v: VertexId) -> Result<InPlace, MeshError>;

    /// Moves the interior vertex `v` to `to` in a mesh that claims to be
    /// (constrained) Delaunay, keeping it so: when no constraint is at `v`,
    /// `v` is not on the hull, its degree is at most 20 and `to` lies
    /// strictly inside the kernel of its link (every triangle of its star
    /// stays counter-clockwise, exactly), the vertex takes the new point
    /// and Lawson's flips from its star restore the property. The result
    /// is the constrained Delaunay triangulation of the moved point set, as
    /// a deletion and an insertion would give, at the cost of the flips.
    /// Returns `Ok(InPlace::Declined)`, changing nothing, otherwise (the
    /// caller deletes and inserts). The handle `v` stays valid; triangle
    /// handles become stale.
    ///
    /// ```
    /// use petal_mesh::edit::{Edit, InPlace};
    /// use petal_mesh::{DVec2, Mesh};
    /// let pts = [(0., 0.), (4., 0.), (4., 4.), (0., 4.), (2., 2.)].map(|(x, y)| DVec2::new(x, y));
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let v = mesh.vertex(4).unwrap();
    /// let done = mesh.move_interior_vertex_delaunay(v, DVec2::new(1.0, 1.5)).unwrap();
    /// assert_eq!(done, InPlace::Done);
    /// assert_eq!(mesh.position(v).unwrap(), DVec2::new(1.0, 1.5));
    /// assert!(mesh.check().is_ok());
    /// // Outside its link's kernel: declined, nothing changed.
    /// let before = mesh.clone();
    /// let done = mesh.move_interior_vertex_delaunay(v, DVec2::new(5.0, 1.0)).unwrap();
    /// assert_eq!(done, InPlace::Declined);
    /// assert_eq!(mesh, before);
    /// ```
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`]; [`MeshError::BadPoint`] for a point the
    /// predicates cannot take.
    fn move_interior_vertex_delaunay(
        &mut self,
        v: VertexId,
        to: DVec2,
    ) -> Result<InPlace, MeshError>;

    /// Deletes vertex `v` when no triangle would be left: the mesh has none,
    /// or every triangle has `v` as a corner and the other vertices are
    /// collinear. The mesh becomes the chain of the other vertices along
    /// their line (trivially Delaunay). Cost: the size of the mesh, which in
    /// that case is the size of `v`'s star.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`]; [`MeshError::BadReplacement`] when some
    /// triangle would be left (the caller should re-triangulate the hole).
    fn delete_vertex_leaving_chain(&mut self, v: VertexId) -> Result<(), MeshError>;

    /// Inserts the segment `a b` as a constraint into a mesh that claims to
    /// be constrained Delaunay, keeping it so: vertices on the segment split
    /// it into constrained pieces; an existing edge is just marked.
    ///
    /// Returns `Ok(InPlace::Declined)`, changing nothing, where this method does not
    /// apply (the mesh does not claim Delaunay, has no triangles, or a side
    /// would need a degenerate triangle) so that the caller can use its
    /// general method.
    ///
    /// # Errors
    /// [`MeshError::CrossesConstraint`] (nothing changed), stale handles.
    fn insert_segment_delaunay(&mut self, a: VertexId, b: VertexId) -> Result<InPlace, MeshError>;

    /// [`Edit::insert_segment_delaunay`], and on success appends the
    /// constrained pieces `a -> v1 -> ... -> b` to `pieces` (one piece when
    /// no vertex lies inside the segment): a caller that records the
    /// pieces, as a PSLG build does, need not find them again.
    ///
    /// ```
    /// use petal_mesh::edit::{Edit, InPlace};
    /// use petal_mesh::{DVec2, Mesh};
    /// let pts = [(0., 0.), (2., 0.), (1., 1.), (1., -1.), (1., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let v: Vec<_> = (0..5).map(|i| mesh.vertex(i).unwrap()).collect();
    /// let mut pieces = Vec::new();
    /// // (1, 0) lies on the segment from (0, 0) to (2, 0): two pieces.
    /// let done = mesh.insert_segment_delaunay_pieces(v[0], v[1], &mut pieces).unwrap();
    /// assert_eq!(done, InPlace::Done);
    /// assert_eq!(pieces, vec![(v[0], v[4]), (v[4], v[1])]);
    /// assert!(mesh.check().is_ok());
    /// ```
    ///
    /// # Errors
    /// As [`Edit::insert_segment_delaunay`].
    fn insert_segment_delaunay_pieces(
        &mut self,
        a: VertexId,
        b: VertexId,
        pieces: &mut Vec<(VertexId, VertexId)>,
    ) -> Result<InPlace, MeshError>;

    /// Walks the segment from vertex `a` to vertex `b` (read-only): its
    /// pieces between the vertices that lie on it, each with the triangles
    /// it crosses and the chains on its two sides, which is what inserting
    /// the segment as an edge needs.
    ///
    /// # Errors
    /// [`MeshError::CrossesConstraint`] at the first constraint the segment
    /// crosses; [`MeshError::StaleVertex`]; [`MeshError::BadReplacement`]
    /// when the walk cannot proceed (a mesh without triangles, or a
    /// corrupted one).
    fn segment_walk(&self, a: VertexId, b: VertexId) -> Result<Vec<SegmentPiece>, MeshError>;

    /// Inserts a Steiner point into a constrained Delaunay mesh, keeping it
    /// constrained Delaunay: walks from `start` to `p` without crossing a
    /// constrained or hull edge, carves the Bowyer–Watson cavity (bounded
    /// by constraints), and refuses, changing nothing, when `encroaches`
    /// holds for a constrained edge on the cavity's boundary (given its
    /// ends and their positions; Ruppert's rule: such a point is not
    /// inserted, the edges are split instead). The star's finite triangles are left in
    /// `out.new_triangles`.
    ///
    /// # Errors
    /// [`MeshError::BadPoint`], [`MeshError::StaleTriangle`] (for a ghost or
    /// deleted start), [`MeshError::NotDelaunay`], and
    /// [`MeshError::BadReplacement`] when the star would not be valid
    /// (exact checks; not reached on a constrained Delaunay mesh). The mesh is
    /// unchanged after an error.
    ///
    /// ```
    /// use petal_mesh::edit::{Edit, SteinerOutcome, SteinerScratch};
    /// use petal_mesh::{DVec2, Mesh, VertexId};
    /// let pts = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)].map(|(x, y)| DVec2::new(x, y));
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let start = mesh.triangles().next().unwrap();
    /// let mut scratch = SteinerScratch::default();
    /// let mut never = |_: [VertexId; 2], _: [DVec2; 2]| false;
    /// let done = mesh.insert_steiner(DVec2::new(2.0, 1.5), start, &mut never, &mut scratch).unwrap();
    /// assert!(matches!(done, SteinerOutcome::Inserted(_)));
    /// assert_eq!(scratch.new_triangles.len(), 4);
    /// assert!(mesh.check().is_ok());
    /// ```
    fn insert_steiner(
        &mut self,
        p: DVec2,
        start: TriangleId,
        encroaches: &mut dyn FnMut([VertexId; 2], [DVec2; 2]) -> bool,
        out: &mut SteinerScratch,
    ) -> Result<SteinerOutcome, MeshError>;

    /// Splits the edge `a b` of a constrained Delaunay mesh at a new vertex
    /// `p` near it (a segment's split point, which rounding puts a little
    /// off the line): both triangles of the edge go, with the cavity of `p`
    /// around them, the new vertex is joined to the star's boundary, a
    /// constrained edge leaves two constrained halves (with its boundary
    /// marker), and flips restore the constrained Delaunay property. The
    /// star's finite triangles are left in `out.new_triangles`.
    ///
    /// # Errors
    /// [`MeshError::BadPoint`], [`MeshError::StaleVertex`],
    /// [`MeshError::NoSuchEdge`], [`MeshError::NotDelaunay`],
    /// [`MeshError::DuplicateVertex`] for a point at an end, and
    /// [`MeshError::BadReplacement`] when `p` is too far off the edge for a
    /// valid star ([`Refusal::NotCounterClockwise`](crate::Refusal) or
    /// [`Refusal::HullNotConvex`](crate::Refusal) at a hull edge). The mesh
    /// is unchanged after an error.
    fn split_edge(
        &mut self,
        a: VertexId,
        b: VertexId,
        p: DVec2,
        out: &mut SteinerScratch,
    ) -> Result<VertexId, MeshError>;
}

// Each method calls the crate-internal inherent one of the same name
// (inherent methods take precedence over the trait's).
impl Edit for Mesh {
    fn replace(&mut self, r: &Replacement) -> Result<Option<VertexId>, MeshError> {
        Mesh::replace(self, r)
    }

    fn legalize_edges(&mut self, edges: &[(VertexId, VertexId)]) -> usize {
        Mesh::legalize_edges(self, edges)
    }

    fn locate_for_update(&mut self, p: DVec2) -> Location {
        Mesh::locate_for_update(self, p)
    }

    fn delete_interior_vertex_delaunay(&mut self, v: VertexId) -> Result<InPlace, MeshError> {
        Mesh::delete_interior_vertex_delaunay(self, v).map(InPlace::from_done)
    }

    fn move_interior_vertex_delaunay(
        &mut self,
        v: VertexId,
        to: DVec2,
    ) -> Result<InPlace, MeshError> {
        Mesh::move_interior_vertex_delaunay(self, v, to).map(InPlace::from_done)
    }

    fn delete_vertex_leaving_chain(&mut self, v: VertexId) -> Result<(), MeshError> {
        Mesh::delete_vertex_leaving_chain(self, v)
    }

    fn insert_segment_delaunay(&mut self, a: VertexId, b: VertexId) -> Result<InPlace, MeshError> {
        Mesh::insert_segment_delaunay(self, a, b).map(InPlace::from_done)
    }

    fn insert_segment_delaunay_pieces(
        &mut self,
        a: VertexId,
        b: VertexId,
        pieces: &mut Vec<(VertexId, VertexId)>,
    ) -> Result<InPlace, MeshError> {
        Mesh::insert_segment_delaunay_pieces(self, a, b, pieces).map(InPlace::from_done)
    }

    fn segment_walk(&self, a: VertexId, b: VertexId) -> Result<Vec<SegmentPiece>, MeshError> {
        Mesh::segment_walk(self, a, b)
    }

    fn insert_steiner(
        &mut self,
        p: DVec2,
        start: TriangleId,
        encroaches: &mut dyn FnMut([VertexId; 2], [DVec2; 2]) -> bool,
        out: &mut SteinerScratch,
    ) -> Result<SteinerOutcome, MeshError> {
        Mesh::insert_steiner(self, p, start, encroaches, out)
    }

    fn split_edge(
        &mut self,
        a: VertexId,
        b: VertexId,
        p: DVec2,
        out: &mut SteinerScratch,
    ) -> Result<VertexId, MeshError> {
        Mesh::split_edge(self, a, b, p, out)
    }
}
