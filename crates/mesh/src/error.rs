//! Why a mesh operation was refused. Every error names vertices by their
//! handles ([`VertexId`], shown as the slot index), so a caller maps them to
//! its own numbering with the table it already keeps.

use std::fmt;

use crate::{IndexedPointError, TriangleId, VertexId};

/// What can go wrong in a mesh operation. The mesh is unchanged after any of them.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshError {
    /// A point is not finite, or beyond the range the exact predicates
    /// accept.
    BadPoint(IndexedPointError),
    /// The handle names a vertex that was deleted (or a slot that
    /// compaction dropped): every function answers a stale handle so.
    StaleVertex {
        /// The vertex.
        vertex: VertexId,
    },
    /// The handle names a triangle that an update removed or recycled.
    StaleTriangle {
        /// The triangle.
        triangle: TriangleId,
    },
    /// The two vertices are not joined by an edge.
    NoSuchEdge {
        /// One end.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
    /// The point is already a vertex.
    DuplicateVertex {
        /// The point's x coordinate.
        x: f64,
        /// The point's y coordinate.
        y: f64,
        /// The vertex already there.
        existing: VertexId,
    },
    /// The mesh would outgrow its 32-bit indices.
    TooLarge {
        /// The largest count the 32-bit indices allow.
        max: usize,
    },
    /// A new edge or segment would cross the constraint between `a` and
    /// `b`: the one error for every operation that meets a constraint in
    /// its way.
    CrossesConstraint {
        /// One end.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
    /// An editing primitive refused its input; see [`Refusal`].
    BadReplacement(Refusal),
    /// A Delaunay-form update on a mesh that no longer claims the property.
    NotDelaunay,
    /// The constraint between `a` and `b` is a boundary between two regions
    /// (triangles on its sides carry different regions, as a PSLG's holes,
    /// exterior and regional attributes do): removing it would merge them,
    /// which petal refuses rather than pick one region for both.
    SeparatesRegions {
        /// One end.
        a: VertexId,
        /// The other end.
        b: VertexId,
        /// The region left of `a -> b`.
        left: u32,
        /// The region right of `a -> b`.
        right: u32,
    },
    /// Deleting the vertex would leave only collinear vertices, so no
    /// triangles and no edges: the constraint between `a` and `b` would
    /// vanish with them.
    ConstraintWouldVanish {
        /// The vertex.
        vertex: VertexId,
        /// One end.
        a: VertexId,
        /// The other end.
        b: VertexId,
    },
}

impl MeshError {
    /// The message with vertices named by `name` (a caller's own numbering,
    /// such as a file's, from the handles); `Display` names them by slot.
    ///
    /// ```
    /// use petal_mesh::{DVec2, Mesh, MeshError};
    /// let mesh = Mesh::delaunay(&[DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap().mesh;
    /// let (a, b) = (mesh.vertex(1).unwrap(), mesh.vertex(2).unwrap());
    /// let e = MeshError::CrossesConstraint { a, b };
    /// assert_eq!(e.to_string(), "the segment would cross the constraint between vertices 1 and 2");
    /// let counted_from_one = |v: petal_mesh::VertexId| v.index() + 1;
    /// assert!(e.named(&counted_from_one).to_string().ends_with("vertices 2 and 3"));
    /// ```
    pub fn named<'a>(&'a self, name: &'a dyn Fn(VertexId) -> usize) -> impl fmt::Display + 'a {
        Named(move |f: &mut fmt::Formatter<'_>| self.write(f, name))
    }

    /// Every message, in one place.
    pub(crate) fn write(
        &self,
        f: &mut fmt::Formatter<'_>,
        name: &dyn Fn(VertexId) -> usize,
    ) -> fmt::Result {
        use MeshError as E;
        match self {
            E::BadPoint(e) => write!(f, "{e}"),
            E::StaleVertex { vertex } => {
                write!(f, "vertex {} no longer exists (the handle is stale)", name(*vertex))
            }
            E::StaleTriangle { triangle } => write!(
                f,
                "triangle {triangle:?} no longer exists (triangle handles are valid until the next change)"
            ),
            E::NoSuchEdge { a, b } => {
                write!(f, "there is no edge between vertices {} and {}", name(*a), name(*b))
            }
            E::DuplicateVertex { x, y, existing } => {
                write!(f, "the point ({x}, {y}) is already vertex {}", name(*existing))
            }
            E::TooLarge { max } => {
                write!(f, "the mesh is full: more than {max} triangles or vertices")
            }
            E::CrossesConstraint { a, b } => write!(
                f,
                "the segment would cross the constraint between vertices {} and {}",
                name(*a),
                name(*b)
            ),
            E::BadReplacement(r) => write!(f, "the replacement was refused: {r}"),
            E::NotDelaunay => write!(
                f,
                "the mesh is not Delaunay (an update in any-triangulation form changed it), so a Delaunay update cannot be made"
            ),
            E::SeparatesRegions { a, b, left, right } => write!(
                f,
                "the constraint between vertices {} and {} separates region {left} from region {right}; removing it would merge them",
                name(*a),
                name(*b)
            ),
            E::ConstraintWouldVanish { vertex, a, b } => write!(
                f,
                "deleting vertex {} leaves only collinear vertices and no edges, so the constraint between vertices {} and {} would vanish",
                name(*vertex),
                name(*a),
                name(*b)
            ),
        }
    }
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f, &|v| v.index())
    }
}

impl std::error::Error for MeshError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            MeshError::BadPoint(e) => Some(e),
            MeshError::BadReplacement(r) => Some(r),
            _ => None,
        }
    }
}

impl From<IndexedPointError> for MeshError {
    fn from(e: IndexedPointError) -> MeshError {
        MeshError::BadPoint(e)
    }
}

/// A message written by a closure: what [`MeshError::named`] (and the
/// errors of the crates above) return.
pub struct Named<F>(pub F);

impl<F: Fn(&mut fmt::Formatter<'_>) -> fmt::Result> fmt::Display for Named<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        (self.0)(f)
    }
}

/// Why an editing primitive ([`Edit`](crate::edit::Edit)) refused its
/// input. The first group are mistakes of the caller's plan; the last two
/// are the mesh's own state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Refusal {
    /// The mesh has no triangles (fewer than three vertices, or collinear).
    #[error("the mesh has no triangles to change or walk through")]
    NoTriangles,
    /// `Corner::New` is used without a point to insert, or the reverse, or
    /// in an old triangle.
    #[error("Corner::New must appear in the new triangles exactly when a point is inserted")]
    NewCornerMisused,
    /// An old triangle is not a triangle of the mesh.
    #[error("an old triangle is not in the mesh")]
    OldTriangleMissing,
    /// An old triangle is named twice.
    #[error("an old triangle is named twice")]
    OldTriangleTwice,
    /// A vertex is deleted twice.
    #[error("a vertex is deleted twice")]
    DeletedTwice,
    /// A triangle at a deleted vertex is not among the old triangles.
    #[error("a triangle of the deleted vertex is not in the region")]
    DeletedVertexOutsideRegion,
    /// A deleted vertex is a corner of a new triangle.
    #[error("the deleted vertex is a corner of a new triangle")]
    DeletedVertexReused,
    /// A new triangle names one corner twice.
    #[error("a new triangle repeats a corner")]
    RepeatedCorner,
    /// A new finite triangle is not strictly counter-clockwise (exact test).
    #[error("a new triangle is not strictly counter-clockwise")]
    NotCounterClockwise,
    /// Two new triangles have the same directed edge.
    #[error("two new triangles share an edge the same way round")]
    EdgeSharedSameWay,
    /// The new triangles' boundary is not the old region's.
    #[error("the new triangles do not fill exactly the region of the old ones")]
    RegionNotFilled,
    /// A constrained edge inside the region is neither kept nor split.
    #[error("a constrained edge inside the region would be removed")]
    ConstraintRemoved,
    /// A vertex of the region is in no new triangle and not deleted.
    #[error("a vertex of the region would be left without triangles")]
    VertexOrphaned,
    /// New ghost triangles would make the hull reflex.
    #[error("the hull would not be convex")]
    HullNotConvex,
    /// Deleting the vertex as the last of the triangles would leave some
    /// (use an ordinary deletion).
    #[error("triangles would be left without this vertex")]
    TrianglesRemain,
    /// The walk along a segment met a triangle it cannot leave: a corrupted
    /// mesh, reported instead of a wrong answer.
    #[error("internal error: the segment walk could not proceed")]
    WalkStuck,
}
