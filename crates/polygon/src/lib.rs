//! Linear-time, exact triangulation of the special polygons that updates of
//! a triangulation leave behind, by the three-coins scan (Sklansky's scan,
//! the last step of Graham's hull algorithm):
//!
//! * [`three_coins`]: a weakly externally visible polygon (the boundary a
//!   deleted hull vertex leaves): its convex hull, and the triangles that
//!   fill every pocket between the polygon and the hull, each closed by its lid;
//! * [`triangulate_edge_visible`]: a polygon visible from one of its edges
//!   (each side of an inserted edge);
//! * [`triangulate_star_shaped`]: a polygon star-shaped from a given kernel
//!   point (the hole a deleted interior vertex leaves).
//!
//! Around them: [`check_simple`] (an exact O(n log n) sweep, which the
//! first two run first; [`trusted`] has them without it, linear, for
//! polygons known to be simple), [`kernel_point`] (a point of the kernel by
//! randomized linear programming, verified exactly), [`triangulate_simple`]
//! (any simple polygon, O(n log n)), and [`make_delaunay`] (edge flips that
//! turn any of these outputs into the constrained Delaunay triangulation).
//!
//! Every answer comes from exact predicates (`petal-predicates`); collinear
//! vertices are kept and never produce a zero-area triangle. Inputs in either
//! orientation are accepted; the output triangles are counter-clockwise
//! index triples into the input, and [`Triangulation::orientation`] says
//! which orientation the input had.
//!
//! ```
//! use petal_polygon::{triangulate_star_shaped, check_triangulation, DVec2};
//! // A 5-pointed star around the origin.
//! let pts: Vec<DVec2> = (0..10)
//!     .map(|i| {
//!         let r = if i % 2 == 0 { 2.0 } else { 0.8 };
//!         let a = std::f64::consts::TAU * i as f64 / 10.0;
//!         DVec2::new(r * a.cos(), r * a.sin())
//!     })
//!     .collect();
//! let t = triangulate_star_shaped(&pts, DVec2::ZERO).unwrap();
//! assert_eq!(t.triangles.len(), 8);
//! assert!(check_triangulation(&pts, &t.triangles).is_ok());
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod check;
mod flip;
mod general;
mod kernel;
mod scan;
mod simple;
mod sweep;

pub use check::{check_external, check_triangulation, Defect};
pub use flip::make_delaunay;
pub use general::triangulate_simple;
pub use kernel::kernel_point;
pub use petal_predicates::{DVec2, Orientation};
pub use scan::{three_coins, triangulate_edge_visible, triangulate_star_shaped};
pub use simple::check_simple;

/// The scans without the O(n log n) simplicity sweep, for callers that know
/// their polygon is simple: the boundary of a hole cut in a valid mesh, one
/// side of an edge being inserted. Linear time. Every other check still
/// runs; on a polygon that is not simple the result is unspecified (it may be
/// an error or triangles that overlap) but never a panic.
pub mod trusted {
    use crate::{DVec2, ExternalTriangulation, PolygonError, Triangulation};

    /// [`crate::three_coins`] without the simplicity sweep.
    pub fn three_coins(points: &[DVec2]) -> Result<ExternalTriangulation, PolygonError> {
        let mut out = ExternalTriangulation::empty();
        crate::scan::three_coins_trusted_into(points, &mut out)?;
        Ok(out)
    }

    /// [`three_coins`] into the vectors of `out`, which are cleared first
    /// and keep their capacity: scanning many polygons with one `out`
    /// allocates nothing once it has grown. (A fresh 1e6-vertex result is
    /// some 50 MB of new memory, and the kernel's zeroing of its pages
    /// costs as much as the scan.) On an error `out` is left empty.
    ///
    /// ```
    /// use petal_polygon::{trusted::three_coins_into, ExternalTriangulation, DVec2};
    /// let notched = [(0., 0.), (4., 0.), (4., 4.), (2., 2.), (0., 4.)].map(|(x, y)| DVec2::new(x, y));
    /// let square = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)].map(|(x, y)| DVec2::new(x, y));
    /// let mut out = ExternalTriangulation::default();
    /// three_coins_into(&notched, &mut out).unwrap();
    /// assert_eq!(out.triangles, vec![[2, 4, 3]]);
    /// three_coins_into(&square, &mut out).unwrap();
    /// assert!(out.triangles.is_empty() && out.pockets.is_empty());
    /// assert_eq!(out.hull, vec![0, 1, 2, 3]);
    /// ```
    pub fn three_coins_into(
        points: &[DVec2],
        out: &mut ExternalTriangulation,
    ) -> Result<(), PolygonError> {
        crate::scan::three_coins_trusted_into(points, out)
    }

    /// The three-coins scan of an open chain `points[0] -> ... -> points[m]`
    /// that is weakly externally visible from its left side (as the chain a
    /// deleted hull vertex leaves, seen from where the vertex was): the
    /// convex hull of the chain on that side, from `0` to `m` (straight
    /// turns kept), and the triangles that fill the pockets between the
    /// chain and it, counter-clockwise. A left turn at the stack's top cuts
    /// the middle vertex off with a lid, as in [`crate::three_coins`].
    /// Linear time; both ends must be hull vertices.
    ///
    /// ```
    /// use petal_polygon::{trusted::three_coins_chain, DVec2};
    /// // Seen from above: (2, -1) is in a pocket under the lid (1, 0) -> (3, 0).
    /// let chain = [(0., 0.), (1., 0.), (2., -1.), (3., 0.), (4., -1.)].map(|(x, y)| DVec2::new(x, y));
    /// let (hull, triangles) = three_coins_chain(&chain);
    /// assert_eq!(hull, vec![0, 1, 3, 4]);
    /// assert_eq!(triangles, vec![[1, 2, 3]]);
    /// ```
    pub fn three_coins_chain(points: &[DVec2]) -> (Vec<usize>, Vec<[usize; 3]>) {
        let mut hull: Vec<usize> = Vec::with_capacity(points.len());
        let mut triangles = Vec::new();
        for (i, &x) in points.iter().enumerate() {
            while hull.len() >= 2 {
                let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
                if petal_predicates::orient2d(points[a], points[b], x)
                    != crate::Orientation::CounterClockwise
                {
                    break;
                }
                triangles.push([a, b, i]);
                hull.pop();
            }
            hull.push(i);
        }
        (hull, triangles)
    }

    /// [`crate::triangulate_edge_visible`] without the simplicity sweep.
    pub fn triangulate_edge_visible(
        points: &[DVec2],
        edge: usize,
    ) -> Result<Triangulation, PolygonError> {
        crate::scan::edge_visible_trusted(points, edge)
    }
}

use petal_predicates::{check_point, orient2d};

/// Why a polygon was refused. Each names the offending vertex where there is one.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PolygonError {
    /// Fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, this one has {count}")]
    TooFewVertices {
        /// How many there are.
        count: usize,
    },
    /// A vertex is not a valid point.
    #[error("vertex {index}: {error}")]
    BadPoint {
        /// The vertex index.
        index: usize,
        /// Why the point was refused.
        error: petal_predicates::PointError,
    },
    /// Two consecutive vertices are the same point.
    #[error("vertex {index} repeats vertex {previous} (consecutive vertices must differ)")]
    RepeatedVertex {
        /// The vertex index.
        index: usize,
        /// The vertex it repeats.
        previous: usize,
    },
    /// The extreme vertex is not a strict turn.
    #[error("the polygon has no orientation: its extreme vertex {index} is not a strict turn (it is degenerate or not simple)")]
    NoOrientation {
        /// The vertex index.
        index: usize,
    },
    /// The edge named is not an edge of the polygon.
    #[error("edge {edge} does not exist: the polygon has {count} edges")]
    NoSuchEdge {
        /// The edge (edge k runs from vertex k to the next).
        edge: usize,
        /// How many there are.
        count: usize,
    },
    /// The polygon is not visible from the edge.
    #[error("the polygon is not visible from edge {edge}: the scan stops at vertex {index}")]
    NotEdgeVisible {
        /// The edge (edge k runs from vertex k to the next).
        edge: usize,
        /// The vertex index.
        index: usize,
    },
    /// The point is not in the kernel.
    #[error("the point is not in the kernel: it lies outside edge {edge} (from vertex {edge} to the next)")]
    NotInKernel {
        /// The edge (edge k runs from vertex k to the next).
        edge: usize,
    },
    /// The kernel point lies on the boundary.
    #[error("the point lies on the boundary, on edge {edge}")]
    PointOnBoundary {
        /// The edge (edge k runs from vertex k to the next).
        edge: usize,
    },
    /// The polygon winds around the kernel point other than once.
    #[error("the polygon winds {winding} times around the kernel point, so it is not simple")]
    NotSimpleAroundKernel {
        /// The winding number.
        winding: i64,
    },
    /// The polygon doubles back along a ray from the kernel point.
    #[error("the polygon doubles back along a ray from the kernel point at vertex {index}, so it is not simple")]
    SpikeAtVertex {
        /// The vertex index.
        index: usize,
    },
    /// The chain is not weakly externally visible.
    #[error("the polygon is not weakly externally visible: the scan stops at vertex {index}")]
    NotExternallyVisible {
        /// The vertex index.
        index: usize,
    },
    /// The polygon has no kernel.
    #[error("the polygon is not star-shaped: the inner sides of its edges have no common interior point (found at edge {edge})")]
    NoKernel {
        /// The edge (edge k runs from vertex k to the next).
        edge: usize,
    },
    /// Too many vertices for 32-bit indices.
    #[error("a polygon of {count} vertices is too large (the scans index vertices with 32 bits)")]
    TooLarge {
        /// How many there are.
        count: usize,
    },
    /// The triangulation failed its own exact check (not reached for a
    /// simple polygon; refused rather than returned).
    #[error("internal error, reported instead of a wrong answer: the monotone triangulation failed its check ({0})")]
    FailedCheck(Defect),
    /// Two edges meet.
    #[error("the polygon is not simple: edge {edge} and edge {other} meet (edge k runs from vertex k to the next)")]
    SelfIntersecting {
        /// The edge (edge k runs from vertex k to the next).
        edge: usize,
        /// The edge it meets.
        other: usize,
    },
}

/// Triangles of a polygon.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Triangulation {
    /// Counter-clockwise index triples into the input, `n - 2` of them.
    pub triangles: Vec<[usize; 3]>,
    /// The orientation the input polygon had.
    pub orientation: Orientation,
}

impl Triangulation {
    /// The diagonals: triangle edges that are not polygon edges, each once,
    /// as `[smaller, larger]` index pairs, sorted.
    pub fn diagonals(&self, vertex_count: usize) -> Vec<[usize; 2]> {
        diagonals_of(&self.triangles, vertex_count)
    }
}

/// A pocket of [`three_coins`]: the region between a hull edge (its lid) and
/// the polygon chain below it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pocket {
    /// The hull edge that closes the pocket, counter-clockwise along the hull.
    pub lid: [usize; 2],
    /// The pocket's triangles: a range of [`ExternalTriangulation::triangles`].
    pub triangles: std::ops::Range<usize>,
}

/// The result of [`three_coins`]. The default is empty (counter-clockwise),
/// a buffer for [`trusted::three_coins_into`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExternalTriangulation {
    /// The convex hull, counter-clockwise, starting at the lexicographically
    /// smallest vertex. Vertices on hull edges are kept.
    pub hull: Vec<usize>,
    /// The triangles filling all pockets, counter-clockwise.
    pub triangles: Vec<[usize; 3]>,
    /// One per hull edge that is not a polygon edge.
    pub pockets: Vec<Pocket>,
    /// The orientation of the input polygon.
    pub orientation: Orientation,
}

impl ExternalTriangulation {
    fn empty() -> Self {
        ExternalTriangulation {
            hull: Vec::new(),
            triangles: Vec::new(),
            pockets: Vec::new(),
            orientation: Orientation::CounterClockwise,
        }
    }
}

impl Default for ExternalTriangulation {
    fn default() -> Self {
        Self::empty()
    }
}

fn diagonals_of(triangles: &[[usize; 3]], n: usize) -> Vec<[usize; 2]> {
    let is_side = |a: usize, b: usize| (a + 1) % n == b || (b + 1) % n == a;
    let mut d: Vec<[usize; 2]> = triangles
        .iter()
        .flat_map(|t| [[t[0], t[1]], [t[1], t[2]], [t[2], t[0]]])
        .filter(|&[a, b]| !is_side(a, b))
        .map(|[a, b]| [a.min(b), a.max(b)])
        .collect();
    d.sort_unstable();
    d.dedup();
    d
}

/// The polygon's vertices in counter-clockwise order, without materialising
/// them: input order, or input order reversed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cycle {
    n: usize,
    ccw: bool,
    /// The lexicographically smallest vertex (input index).
    pub(crate) lowest: usize,
}

impl Cycle {
    /// The `k`-th vertex counter-clockwise, for `k < 2n` (one wrap).
    #[inline]
    pub(crate) fn at(self, k: usize) -> usize {
        let k = if k >= self.n { k - self.n } else { k };
        if self.ccw {
            k
        } else {
            self.n - 1 - k
        }
    }

    /// Where input vertex `v` comes in the counter-clockwise order.
    #[inline]
    pub(crate) fn position(self, v: usize) -> usize {
        if self.ccw {
            v
        } else {
            self.n - 1 - v
        }
    }
}

/// Checks the points and finds the orientation, which gives the vertex
/// order counter-clockwise.
pub(crate) fn ccw_order(points: &[DVec2]) -> Result<(Cycle, Orientation), PolygonError> {
    let n = points.len();
    if n < 3 {
        return Err(PolygonError::TooFewVertices { count: n });
    }
    if n >= u32::MAX as usize {
        return Err(PolygonError::TooLarge { count: n });
    }
    // One pass: coordinates, repeats, and the lexicographically smallest
    // vertex (reading a big polygon once instead of twice is most of the
    // checks' cost).
    let mut m = 0;
    let mut prev_point = points[n - 1];
    for (index, &p) in points.iter().enumerate() {
        check_point(p).map_err(|error| PolygonError::BadPoint { index, error })?;
        if prev_point == p {
            return Err(PolygonError::RepeatedVertex {
                index,
                previous: (index + n - 1) % n,
            });
        }
        prev_point = p;
        let q = points[m];
        if p.x < q.x || (p.x == q.x && p.y < q.y) {
            m = index;
        }
    }
    // The lexicographically smallest vertex is a strictly convex vertex of a
    // simple polygon; the turn there is its orientation, decided exactly.
    let turn = orient2d(points[(m + n - 1) % n], points[m], points[(m + 1) % n]);
    match turn {
        Orientation::CounterClockwise => Ok((
            Cycle {
                n,
                ccw: true,
                lowest: m,
            },
            turn,
        )),
        Orientation::Clockwise => Ok((
            Cycle {
                n,
                ccw: false,
                lowest: m,
            },
            turn,
        )),
        Orientation::Collinear => Err(PolygonError::NoOrientation { index: m }),
    }
}
