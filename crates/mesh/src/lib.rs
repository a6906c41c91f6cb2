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

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod arena;
mod caches;
mod canonical;
mod check;
mod compact;
mod delaunay;
mod delete;
mod divide;
pub mod edit;
mod error;
mod fasthash;
mod flips;
mod handles;
mod hints;
mod iter;
mod journal;
mod locate;
mod mesh;
mod moving;
mod nav;
mod records;
mod replace;
mod segment;
mod sort;
mod steiner;
mod topology;

pub use check::{CheckReport, Violation};
pub use delaunay::{Built, Duplicate};
pub use error::{MeshError, Named, Refusal};
pub use fasthash::IndexHasher;
pub use handles::{EdgeRef, TriangleId, VertexId};
pub use journal::Changes;
pub use locate::{Location, PointLocator};
pub use mesh::{Mesh, TriangleView};
pub use petal_predicates::{DVec2, IndexedPointError, PointError};
pub use sort::hilbert_order;
