//! petal: planar triangulations that change.
//!
//! This facade re-exports the layers of the stack, each also usable alone:
//!
//! | crate | what |
//! |---|---|
//! | [`predicates`] (`petal-predicates`) | exact orient2d / incircle and derived tests |
//! | [`polygon`] (`petal-polygon`) | linear-time triangulation of externally visible, edge-visible and star-shaped polygons |
//! | [`mesh`] (`petal-mesh`) | the triangle mesh, point location, validation, Delaunay construction |
//! | [`update`] (`petal-update`) | vertex and edge insertion and deletion, any-triangulation and Delaunay forms |
//! | [`refine`] (`petal-refine`) | quality refinement: angle and area bounds by Steiner points (circumcentres, off-centres) |
//! | [`io`] (`petal-io`) | Triangle's file formats, SVG, quality statistics |
//!
//! and holds the `petal` command line ([`cli`]), which speaks Triangle's
//! switches.
//!
//! ```
//! use petal::{Mesh, DVec2};
//! let pts: Vec<DVec2> = (0..64).map(|i| DVec2::new((i % 8) as f64, (i / 8) as f64)).collect();
//! let built = Mesh::delaunay(&pts)?;
//! assert_eq!(built.mesh.triangle_count(), 2 * 7 * 7);
//! built.mesh.check()?;
//! let svg = petal::io::svg::mesh_svg(&built.mesh, &Default::default());
//! assert!(svg.contains("<svg"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod cli;

pub use petal_io as io;
pub use petal_mesh as mesh;
pub use petal_polygon as polygon;
pub use petal_predicates as predicates;
pub use petal_refine as refine;
pub use petal_update as update;

pub use petal_mesh::{
    Built, CheckReport, EdgeRef, Location, Mesh, MeshError, PointLocator, TriangleId, VertexId,
};
pub use petal_predicates::DVec2;
pub use petal_update::{Mode, Update, UpdateError};

/// The README's examples, compiled and run as doctests so they stay true.
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
