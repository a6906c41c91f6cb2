//! The triangle mesh of petal: every triangle chained to its neighbours.
//!
//! A [`Mesh`] triangulates the convex hull of its vertices. Each triangle
//! knows its three neighbours; ghost triangles on one infinite vertex close
//! the hull, so every edge has two sides and hull updates are ordinary
//! updates. Handles ([`VertexId`], [`TriangleId`], [`EdgeRef`]) are small
//! `Copy` ids; vertex handles carry a generation and are never silently
//! reused.
//!
//! This crate stores and links; every geometric decision is an exact
//! predicate from `petal-predicates`.
//!
//! Layout: a built mesh keeps its vertices in input order (the numbering of
//! Triangle's files). For a large mesh that many local updates will follow,
//! [`Mesh::compact`] puts vertices and triangles in spatial order, so that
//! an update touches few cache lines (it renumbers the vertices and returns
//! the table; old handles are detected stale).
//!
//! Feature `parallel` (on by default): [`Mesh::delaunay`] builds inputs of
//! 2^16 points and more in vertical strips on all cores (rayon) and zips
//! them together. The mesh is the same without it, only built on one core;
//! `default-features = false` drops the rayon dependency.
//!
//! ```
//! use petal_mesh::{Mesh, DVec2, Location};
//! let points = [DVec2::new(0.0, 0.0), DVec2::new(4.0, 0.0), DVec2::new(0.0, 3.0), DVec2::new(4.0, 3.0)];
//! let built = Mesh::delaunay(&points).unwrap();
//! let mesh = &built.mesh;
//! assert_eq!(mesh.triangle_count(), 2);
//! assert!(mesh.check().is_ok());
//! assert!(matches!(mesh.locate(DVec2::new(1.0, 1.0)), Location::InTriangle(_)));
//! println!("{}", mesh.canonical_text());
//! ```

mod arena;
mod caches;
mod canonical;
mod check;
mod compact;
mod delaunay;
mod delete;
mod divide;
mod edit;
mod fasthash;
mod handles;
mod hints;
mod iter;
mod journal;
mod locate;
mod mesh;
mod nav;
mod records;
mod segment;
mod sort;
mod topology;

pub use check::{CheckReport, Violation};
pub use delaunay::{Built, Duplicate};
pub use edit::{Corner, Replacement};
pub use fasthash::IndexHasher;
pub use handles::{EdgeRef, TriangleId, VertexId};
pub use locate::{Location, PointLocator};
pub use mesh::Mesh;
pub use petal_predicates::{DVec2, IndexedPointError, PointError};
pub use segment::SegmentPiece;
pub use sort::hilbert_order;

/// What can go wrong in a mesh operation. The mesh is unchanged after any of them.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MeshError {
    #[error(transparent)]
    BadPoint(#[from] IndexedPointError),
    #[error("vertex {index} no longer exists (the handle is stale)")]
    StaleVertex { index: usize },
    #[error(
        "triangle {index} no longer exists (triangle handles are valid until the next change)"
    )]
    StaleTriangle { index: usize },
    #[error("there is no edge between vertices {a} and {b}")]
    NoSuchEdge { a: usize, b: usize },
    #[error("the point ({x}, {y}) is already vertex {existing}")]
    DuplicateVertex { x: f64, y: f64, existing: usize },
    #[error("the mesh is full: more than {max} triangles or vertices")]
    TooLarge { max: usize },
    #[error("the segment would cross the constraint between vertices {a} and {b}")]
    CrossesConstraint { a: usize, b: usize },
    #[error("the replacement was refused: {why}")]
    BadReplacement { why: String },
    #[error("the mesh is not Delaunay (an update in any-triangulation form changed it), so a Delaunay update cannot be made")]
    NotDelaunay,
    /// The constraint between `a` and `b` is a boundary between two regions
    /// (triangles on its sides carry different regions, as a PSLG's holes,
    /// exterior and regional attributes do): removing it would merge them,
    /// which petal refuses rather than pick one region for both.
    #[error("the constraint between vertices {a} and {b} separates region {left} from region {right}; removing it would merge them")]
    SeparatesRegions {
        a: usize,
        b: usize,
        left: u32,
        right: u32,
    },
    /// Deleting the vertex would leave only collinear vertices, so no
    /// triangles and no edges: the constraint between `a` and `b` would
    /// vanish with them.
    #[error("deleting vertex {vertex} leaves only collinear vertices and no edges, so the constraint between vertices {a} and {b} would vanish")]
    ConstraintWouldVanish { vertex: usize, a: usize, b: usize },
}
