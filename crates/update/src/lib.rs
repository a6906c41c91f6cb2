//! Updates of a triangulation in place, with a cost proportional to the part
//! that changes: every case of Savchenko's "Updating Triangulations" (McGill 308-507 term project), each in two forms.
//!
//! * [`Mode::Any`]: Savchenko's algorithms. The result is *a* triangulation of
//!   the new vertex set: a new vertex is joined to the triangle (or the two
//!   triangles, or the visible hull edges) it falls in; a deleted vertex
//!   leaves a star-shaped hole (or, on the hull, an externally visible
//!   chain) that the three-coins scans of `petal-polygon` re-triangulate.
//! * [`Mode::Delaunay`]: the same updates keeping the mesh Delaunay: an
//!   insertion by Bowyer–Watson (the mesh's own), a deletion by the same
//!   hole triangulation followed by exact Lawson flips inside the hole
//!   (the constrained Delaunay triangulation of the hole is the Delaunay
//!   triangulation restricted to it).
//!
//! Every update is atomic: it succeeds with a valid mesh, or it returns an
//! [`UpdateError`] and the mesh is exactly (`==`) as it was, whatever the
//! error, internal ones included. Single-step updates (inserting or
//! deleting a vertex, an edge by the in-place method) verify everything
//! before their one commit ([`Edit::replace`](petal_mesh::edit::Edit::replace) checks exact
//! orientation, the region's boundary and hull convexity); the compound
//! ones (closed edges, splitting insertions, the general edge insertion and
//! deletion, which change the mesh in several steps) run in one
//! [`petal_mesh::Mesh::atomically`] transaction, whose undo log restores
//! the mesh on any failure. The log costs nothing outside transactions
//! (one predictable branch per write).
//!
//! ```
//! use petal_mesh::{Mesh, DVec2};
//! use petal_update::{Mode, Update};
//! let pts = [DVec2::new(0.0, 0.0), DVec2::new(4.0, 0.0), DVec2::new(4.0, 4.0), DVec2::new(0.0, 4.0)];
//! let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
//! let v = mesh.insert_vertex(DVec2::new(1.0, 1.0), Mode::Any).unwrap();
//! let outside = mesh.insert_vertex(DVec2::new(6.0, 2.0), Mode::Any).unwrap();
//! mesh.delete_vertex(v, Mode::Any).unwrap();
//! assert_eq!(mesh.vertex_count(), 5);
//! assert!(mesh.check().is_ok());
//! assert!(mesh.position(v).is_err()); // the handle is stale now
//! # let _ = outside;
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod crossing;
mod edge;
pub mod pslg;
mod stab;
mod steiner;
mod vertex;

use std::fmt;

use petal_mesh::{Mesh, MeshError, Named, VertexId};
use petal_polygon::PolygonError;
use petal_predicates::DVec2;

/// Which form of an update to run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Mode {
    /// Any valid triangulation (Savchenko's algorithms); the mesh stops
    /// claiming to be Delaunay.
    #[default]
    Any,
    /// Keep the mesh (constrained) Delaunay; refused with
    /// [`MeshError::NotDelaunay`] on a mesh that is not.
    Delaunay,
}

/// Why an update was refused. The mesh is unchanged after any of them.
/// Vertices are named by their handles ([`VertexId`], shown as the slot
/// index); a constraint in the way is [`MeshError::CrossesConstraint`].
#[derive(Clone, Debug, PartialEq)]
pub enum UpdateError {
    /// The mesh refused (a stale handle, a duplicate point, a constraint
    /// in the way, ...).
    Mesh(MeshError),
    /// A hole polygon was refused by `petal-polygon`. Not reached on a valid
    /// mesh; reported instead of a wrong answer.
    Hole(PolygonError),
    /// The vertex is an end of a constraint, which its deletion would remove.
    VertexInConstraint {
        /// The vertex.
        vertex: VertexId,
        /// The vertex at the other end.
        other: VertexId,
    },
    /// No segment between two other vertices crosses the edge: it is in
    /// every triangulation of the vertex set (Savchenko's Figure 3.4 A).
    EdgeUnremovable {
        /// One end of the edge.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
    /// Every segment between two other vertices that crosses the edge
    /// `a b` also crosses a constraint (`c d` is one of them), so no
    /// stabbing segment can replace the edge.
    StabsCrossConstraints {
        /// One end of the edge.
        a: VertexId,
        /// The other end.
        b: VertexId,
        /// One end of the constraint in the way.
        c: VertexId,
        /// Its other end.
        d: VertexId,
    },
    /// The Delaunay form deletes a constraint's edge only after the
    /// constraint is removed.
    ConstrainedEdge {
        /// One end of the edge.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
    /// The Delaunay form keeps every Delaunay edge: only a constraint's
    /// edge can go.
    DelaunayEdge {
        /// One end of the edge.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
    /// A closed edge needs two different points.
    SamePoint {
        /// The crossing's x coordinate.
        x: f64,
        /// The crossing's y coordinate.
        y: f64,
    },
    /// An open edge needs two different vertices.
    SameVertex {
        /// The vertex.
        vertex: VertexId,
    },
    /// Edge updates need triangles.
    NoTriangles,
    /// The segment crosses a constraint at a point where no vertex can go
    /// (outside the range the exact predicates accept).
    CrossingOutOfRange {
        /// One end of the edge.
        a: VertexId,
        /// The other end.
        b: VertexId,
        /// One end of the constraint in the way.
        c: VertexId,
        /// Its other end.
        d: VertexId,
        /// The crossing's x coordinate.
        x: f64,
        /// The crossing's y coordinate.
        y: f64,
        /// Why no vertex can go there.
        source: petal_predicates::PointError,
    },
    /// Splitting at crossings reached its cap (see
    /// [`Update::insert_edge_splitting_crossings`]); nothing was changed.
    CrossingsDidNotSettle {
        /// How many vertices.
        vertices: usize,
        /// The cap on steps.
        steps: usize,
    },
    /// A crossing on a constraint between two regions lies so close to
    /// other constraints that the boundary cannot be routed through it
    /// without merging the regions; nothing was changed.
    RegionBoundaryCrowded {
        /// One end of the edge.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
    /// A step found the mesh in a state it cannot be in; nothing was
    /// changed. Not reached on any input we know of: reported instead of a
    /// wrong answer.
    Internal(Internal),
}

impl UpdateError {
    /// The message with vertices named by `name` (a caller's numbering,
    /// from the handles); `Display` names them by slot index.
    pub fn named<'a>(&'a self, name: &'a dyn Fn(VertexId) -> usize) -> impl fmt::Display + 'a {
        Named(move |f: &mut fmt::Formatter<'_>| self.write(f, name))
    }

    /// Every message, in one place.
    fn write(&self, f: &mut fmt::Formatter<'_>, name: &dyn Fn(VertexId) -> usize) -> fmt::Result {
        use UpdateError as E;
        let n = |v: &VertexId| name(*v);
        match self {
            E::Mesh(e) => write!(f, "{}", e.named(name)),
            E::Hole(e) => write!(
                f,
                "internal error, reported instead of a wrong answer: the hole was refused ({e})"
            ),
            E::VertexInConstraint { vertex, other } => write!(
                f,
                "vertex {} is an end of the constraint to vertex {}; remove the constraint first",
                n(vertex),
                n(other)
            ),
            E::EdgeUnremovable { a, b } => write!(
                f,
                "the edge between vertices {} and {} is in every triangulation of these vertices: no segment between two others crosses it",
                n(a),
                n(b)
            ),
            E::StabsCrossConstraints { a, b, c, d } => write!(
                f,
                "the edge between vertices {} and {} cannot be deleted keeping its ends: every segment between two other vertices that crosses it crosses a constraint (the one between {} and {}, for one)",
                n(a),
                n(b),
                n(c),
                n(d)
            ),
            E::ConstrainedEdge { a, b } => write!(
                f,
                "the edge between vertices {} and {} is a constraint; remove the constraint first (Delaunay form)",
                n(a),
                n(b)
            ),
            E::DelaunayEdge { a, b } => write!(
                f,
                "the edge between vertices {} and {} is a Delaunay edge, not a constraint: the Delaunay form keeps it",
                n(a),
                n(b)
            ),
            E::SamePoint { x, y } => {
                write!(f, "an edge needs two different points, both ends are ({x}, {y})")
            }
            E::SameVertex { vertex } => write!(
                f,
                "an edge needs two different vertices, both ends are vertex {}",
                n(vertex)
            ),
            E::NoTriangles => write!(
                f,
                "the mesh has no triangles (its vertices are collinear), so it has no edges to change"
            ),
            E::CrossingOutOfRange {
                a,
                b,
                c,
                d,
                x,
                y,
                source,
            } => write!(
                f,
                "the segment from vertex {} to vertex {} crosses the constraint {}-{} at ({x:e}, {y:e}), where no vertex can go: {source}",
                n(a),
                n(b),
                n(c),
                n(d)
            ),
            E::CrossingsDidNotSettle { vertices, steps } => write!(
                f,
                "splitting at crossings did not settle within {vertices} new vertices and {steps} steps"
            ),
            E::RegionBoundaryCrowded { a, b } => write!(
                f,
                "the crossing on the region boundary {}-{} is too close to other constraints to route the boundary through it",
                n(a),
                n(b)
            ),
            E::Internal(what) => {
                write!(f, "internal error, reported instead of a wrong answer: {what}")
            }
        }
    }
}

impl fmt::Display for UpdateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f, &|v| v.index())
    }
}

impl std::error::Error for UpdateError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            UpdateError::Mesh(e) => Some(e),
            UpdateError::Hole(e) => Some(e),
            UpdateError::CrossingOutOfRange { source, .. } => Some(source),
            UpdateError::Internal(e) => Some(e),
            _ => None,
        }
    }
}

impl From<MeshError> for UpdateError {
    fn from(e: MeshError) -> UpdateError {
        UpdateError::Mesh(e)
    }
}

impl From<PolygonError> for UpdateError {
    fn from(e: PolygonError) -> UpdateError {
        UpdateError::Hole(e)
    }
}

/// The internal errors of [`UpdateError::Internal`]: what was found where
/// it cannot be.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Internal {
    /// An insertion's replacement reported no new vertex.
    #[error("no vertex was inserted")]
    NoVertexInserted,
    /// Lawson's flips on a hole's triangles met a defect in them.
    #[error("the hole's triangles failed their check ({0})")]
    HoleDefect(petal_polygon::Defect),
    /// Two segments reported as crossing are parallel.
    #[error("a crossing of parallel segments")]
    ParallelCrossing,
    /// A crossing snapped to a vertex that does not exist.
    #[error("a crossing snapped to a vertex that is not there")]
    SnappedToNothing,
    /// The constraint a crossing splits has no edge.
    #[error("the split constraint's edge is missing")]
    SplitEdgeMissing,
    /// The pieces of an inserted segment are not edges of the mesh.
    #[error("the inserted segment's pieces are not in the mesh")]
    SegmentNotInMesh,
    /// The sliver beside a region boundary has no edge to route through.
    #[error("the sliver beside a region boundary has no edge")]
    SliverEdgeMissing,
}

/// Vertex updates on a [`Mesh`].
pub trait Update {
    /// Inserts a point: inside a triangle (joined to its three corners), on
    /// an edge (the edge and the triangles on both sides split), or outside
    /// the hull (joined to every hull edge that sees it, between the upper
    /// and lower lines of support). In a mesh without triangles the point
    /// joins the collinear chain, or makes the first fan.
    ///
    /// # Errors
    /// [`MeshError::DuplicateVertex`] when the point is already a vertex;
    /// [`MeshError::BadPoint`]; in [`Mode::Delaunay`],
    /// [`MeshError::NotDelaunay`].
    fn insert_vertex(&mut self, p: DVec2, mode: Mode) -> Result<VertexId, UpdateError>;

    /// Deletes a vertex: an interior one leaves a star-shaped hole,
    /// triangulated from the deleted point as kernel; a hull vertex leaves an
    /// externally visible chain, whose three-coins scan gives the new piece
    /// of hull and the triangles of its pockets. When no triangle would be
    /// left (the other vertices are collinear) the mesh becomes their chain.
    /// The handle, and every copy of it, is stale afterwards.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`]; [`UpdateError::VertexInConstraint`]; in
    /// [`Mode::Delaunay`], [`MeshError::NotDelaunay`].
    fn delete_vertex(&mut self, v: VertexId, mode: Mode) -> Result<(), UpdateError>;

    /// [`Update::delete_vertex`] for a vertex that constraints use: they go
    /// with it (where [`Update::delete_vertex`] refuses). In
    /// [`Mode::Delaunay`] flips from the hole's boundary then restore the
    /// property where the constraints hid vertices from each other.
    ///
    /// # Errors
    /// As [`Update::delete_vertex`], without
    /// [`UpdateError::VertexInConstraint`].
    fn delete_vertex_and_constraints(&mut self, v: VertexId, mode: Mode)
        -> Result<(), UpdateError>;

    /// Inserts the edge between two existing vertices (Savchenko's "open"
    /// edge): the edges it crosses are removed and the two edge-visible
    /// polygons on its sides re-triangulated by the three-coins scan.
    /// Vertices lying exactly on the segment split it: the result has the
    /// collinear pieces `a -> v1 -> ... -> b` as edges. In
    /// [`Mode::Delaunay`] each side is made constrained Delaunay and the
    /// pieces become constraints. Inserting an edge that exists changes
    /// nothing (in Delaunay form it marks it).
    ///
    /// # Errors
    /// [`MeshError::CrossesConstraint`], [`UpdateError::SameVertex`],
    /// [`UpdateError::NoTriangles`], [`MeshError::StaleVertex`]; in
    /// [`Mode::Delaunay`], [`MeshError::NotDelaunay`].
    fn insert_edge(&mut self, a: VertexId, b: VertexId, mode: Mode) -> Result<(), UpdateError>;

    /// [`Update::insert_edge`] in the Delaunay form for a constraint that may
    /// cross others: instead of refusing, it splits itself and each
    /// constraint it crosses where they cross (the caller's other choice),
    /// by snap rounding:
    ///
    /// * the vertex goes at the double nearest the exact crossing (each
    ///   coordinate within half an ulp), or, when a vertex already lies
    ///   within the *snap radius* of that point (2^-46 of the largest
    ///   coordinate magnitude of the two segments, in the max norm), at that
    ///   vertex: segments through one exact point meet at one vertex;
    /// * a new vertex takes every constraint that passes within the snap
    ///   radius of it through itself, so no sliver is left between a
    ///   crossing and a segment beside it.
    ///
    /// The segments bend through the crossing vertices by at most the snap
    /// radius. Crossed constraints keep their boundary markers on their
    /// halves. The work is bounded: at most `2 (C + 1) + 64` new vertices
    /// and eight times as many steps for a mesh with `C` constrained edges,
    /// else [`UpdateError::CrossingsDidNotSettle`]. The whole is one
    /// transaction: any error leaves the mesh exactly as it was. Returns the
    /// vertices added at crossings.
    ///
    /// # Errors
    /// [`MeshError::NotDelaunay`], [`UpdateError::SameVertex`],
    /// [`UpdateError::NoTriangles`], [`UpdateError::CrossingOutOfRange`],
    /// [`UpdateError::CrossingsDidNotSettle`], stale handles.
    fn insert_edge_splitting_crossings(
        &mut self,
        a: VertexId,
        b: VertexId,
    ) -> Result<Vec<VertexId>, UpdateError>;

    /// Inserts an edge between two points that are not vertices yet
    /// (Savchenko's "closed" edge): both are inserted ([`Update::insert_vertex`];
    /// an existing vertex at either point is used), then the edge between
    /// them ([`Update::insert_edge`]). Returns the two vertices.
    ///
    /// # Errors
    /// As [`Update::insert_edge`], plus [`MeshError::BadPoint`] and
    /// [`UpdateError::SamePoint`]. A constraint in the way is found before
    /// any point is inserted, so a refusal changes nothing.
    fn insert_closed_edge(
        &mut self,
        p: DVec2,
        q: DVec2,
        mode: Mode,
    ) -> Result<(VertexId, VertexId), UpdateError>;

    /// Deletes the edge `a b` with both its endpoints (Savchenko's "closed"
    /// edge), by two vertex deletions. In a constrained mesh the edge's own
    /// constraint goes with it.
    ///
    /// # Errors
    /// [`MeshError::NoSuchEdge`], [`UpdateError::VertexInConstraint`] for
    /// another constraint at an endpoint, [`UpdateError::SameVertex`],
    /// [`MeshError::StaleVertex`]; in [`Mode::Delaunay`],
    /// [`MeshError::NotDelaunay`].
    fn delete_closed_edge(
        &mut self,
        a: VertexId,
        b: VertexId,
        mode: Mode,
    ) -> Result<(), UpdateError>;

    /// [`Update::delete_closed_edge`] by Savchenko's Steiner-point method
    /// (any-triangulation form): the hole of both stars is cut along the
    /// edge's line at the two points where the line leaves it, the two
    /// edge-visible halves are triangulated, the Steiner points removed and
    /// their holes triangulated again: four scans instead of two vertex
    /// deletions. The Steiner points are rounded, so the result is checked
    /// exactly; where a check refuses (or an endpoint is on the hull or at a
    /// constraint) the two deletions are used instead. Returns whether the
    /// Steiner method did it.
    ///
    /// # Errors
    /// As [`Update::delete_closed_edge`].
    fn delete_closed_edge_steiner(&mut self, a: VertexId, b: VertexId)
        -> Result<bool, UpdateError>;

    /// Deletes the edge `a b` and keeps its endpoints (Savchenko's "open"
    /// edge). [`Mode::Any`]: a stabbing segment between two other vertices
    /// that crosses the edge is inserted (the flip when the quadrilateral is
    /// convex, else found by a search outward from the edge that is exact:
    /// only vertices whose triangle with the edge is empty can matter);
    /// when there is none the edge is in every triangulation and the answer
    /// is [`UpdateError::EdgeUnremovable`]. [`Mode::Delaunay`]: the edge's
    /// constraint is removed and flips restore the constrained Delaunay
    /// property (the edge stays if it is Delaunay).
    ///
    /// # Errors
    /// [`UpdateError::EdgeUnremovable`], [`UpdateError::ConstrainedEdge`]
    /// (Any form on a constraint), [`UpdateError::DelaunayEdge`] (Delaunay
    /// form on an unconstrained edge), [`MeshError::NoSuchEdge`],
    /// [`UpdateError::StabsCrossConstraints`] when every stabbing segment
    /// crosses a constraint.
    fn delete_edge(&mut self, a: VertexId, b: VertexId, mode: Mode) -> Result<(), UpdateError>;
}

impl Update for Mesh {
    fn insert_vertex(&mut self, p: DVec2, mode: Mode) -> Result<VertexId, UpdateError> {
        match mode {
            Mode::Any => vertex::insert_any(self, p),
            Mode::Delaunay => Ok(self.insert_delaunay(p)?),
        }
    }

    fn delete_vertex(&mut self, v: VertexId, mode: Mode) -> Result<(), UpdateError> {
        vertex::delete(self, v, mode)
    }

    fn delete_vertex_and_constraints(
        &mut self,
        v: VertexId,
        mode: Mode,
    ) -> Result<(), UpdateError> {
        // Checks first, then one commit, as delete_vertex.
        let constrained = self.constrained_neighbors(v)?;
        vertex::delete_allowing(self, v, mode, &constrained)
    }

    fn insert_edge(&mut self, a: VertexId, b: VertexId, mode: Mode) -> Result<(), UpdateError> {
        // One commit on the in-place path; the general one runs in a
        // transaction of its own (edge.rs).
        edge::insert_open(self, a, b, mode)
    }

    fn insert_closed_edge(
        &mut self,
        p: DVec2,
        q: DVec2,
        mode: Mode,
    ) -> Result<(VertexId, VertexId), UpdateError> {
        self.atomically(|m| edge::insert_closed(m, p, q, mode))
    }

    fn insert_edge_splitting_crossings(
        &mut self,
        a: VertexId,
        b: VertexId,
    ) -> Result<Vec<VertexId>, UpdateError> {
        self.atomically(|m| edge::insert_splitting(m, a, b))
    }

    fn delete_closed_edge(
        &mut self,
        a: VertexId,
        b: VertexId,
        mode: Mode,
    ) -> Result<(), UpdateError> {
        self.atomically(|m| edge::delete_closed(m, a, b, mode))
    }

    fn delete_edge(&mut self, a: VertexId, b: VertexId, mode: Mode) -> Result<(), UpdateError> {
        self.atomically(|m| stab::delete_open(m, a, b, mode))
    }

    fn delete_closed_edge_steiner(
        &mut self,
        a: VertexId,
        b: VertexId,
    ) -> Result<bool, UpdateError> {
        self.atomically(|m| {
            edge::distinct_vertices(m, a, b)?;
            if m.find_edge(a, b)?.is_none() {
                return Err(MeshError::NoSuchEdge { a, b }.into());
            }
            if steiner::delete_closed_steiner(m, a, b)?.is_some() {
                return Ok(true);
            }
            edge::delete_closed(m, a, b, Mode::Any)?;
            Ok(false)
        })
    }
}
