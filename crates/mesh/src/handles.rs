//! Small `Copy` handles into a [`Mesh`](crate::Mesh).

use std::fmt;

/// The infinite vertex: every hull edge has a *ghost* triangle on its outer
/// side whose third corner is this vertex. Never handed out as a
/// [`VertexId`]; internal code compares raw indices against it.
pub(crate) const GHOST: u32 = u32::MAX;

/// "No triangle": the incident triangle of a vertex that has none (a vertex
/// of a mesh whose points are all collinear).
pub(crate) const NONE: u32 = u32::MAX;

/// A vertex of a mesh.
///
/// Holds the vertex's slot index and the slot's generation. Deleting a vertex
/// bumps its slot's generation, so a handle kept across the deletion is
/// detected as stale ([`MeshError::StaleVertex`](crate::MeshError::StaleVertex))
/// even after the slot is reused: a handle never silently names another vertex.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VertexId {
    pub(crate) index: u32,
    pub(crate) generation: u32,
}

impl VertexId {
    /// The slot index: dense from 0 for a freshly built mesh, in the order of
    /// the input points (duplicates merged). Stable while the vertex lives.
    #[inline]
    pub fn index(self) -> usize {
        self.index as usize
    }
}

impl fmt::Debug for VertexId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "v{}", self.index)
    }
}

impl fmt::Display for VertexId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.index)
    }
}

/// A finite triangle of a mesh.
///
/// # Handle invalidation
/// Triangles are recycled by every update; a `TriangleId` is valid until the
/// next change of the mesh. Use vertices to name things across updates.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TriangleId(pub(crate) u32);

impl TriangleId {
    #[inline]
    /// The triangle's slot index (valid until the next change).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl fmt::Debug for TriangleId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t{}", self.0)
    }
}

/// An oriented triangle, Triangle's `otri`: triangle `t` and corner `k`,
/// naming the edge opposite corner `k`, directed from corner `k + 1` (its
/// *origin*) to corner `k + 2` (its *destination*, mod 3), with `t` on its
/// left and corner `k` (the *apex*) facing it. Packed as `t << 2 | k` in one
/// `u32`, as Triangle keeps the orientation in a pointer's low two bits:
/// the triangle and the corner are a shift and a mask away (`3 * t + k`
/// needed a division by three for each).
///
/// # Mesh manipulation primitives
///
/// Written as in Triangle: `abc` is the oriented triangle whose origin is
/// `a`, destination `b` and apex `c`; `*` is a vertex the primitive does
/// not fix. `lnext` and `lprev` need only the handle; the others read the
/// mesh, and are crate-internal (`Mesh::sym` and so on) except through
/// [`Mesh::twin`](crate::Mesh::twin) and
/// [`Mesh::edge_vertices`](crate::Mesh::edge_vertices), which stay on
/// finite triangles.
///
/// | primitive | result | meaning |
/// |---|---|---|
/// | `sym(abc)` | `ba*` | the same edge, seen from the triangle across it |
/// | `lnext(abc)` | `bca` | the next edge counter-clockwise in the same triangle |
/// | `lprev(abc)` | `cab` | the previous edge in the same triangle |
/// | `onext(abc)` | `ac*` | the next edge counter-clockwise around the origin: `sym(lprev(abc))` |
/// | `oprev(abc)` | `a*b` | the next edge clockwise around the origin: `lnext(sym(abc))` |
/// | `org(abc)`, `dest(abc)`, `apex(abc)` | `a`, `b`, `c` | the corners |
///
/// ```
/// use petal_mesh::{Mesh, DVec2};
/// let mesh = Mesh::delaunay(&[DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap().mesh;
/// let e = mesh.edges().next().unwrap();
/// assert_eq!(e.lnext().lnext().lnext(), e);
/// assert_eq!(e.lprev(), e.lnext().lnext());
/// let [a, b] = mesh.edge_vertices(e).unwrap();
/// assert_eq!(mesh.edge_vertices(e.lnext()).unwrap()[0], b);
/// assert_eq!(mesh.edge_vertices(e.lprev()).unwrap()[1], a);
/// ```
///
/// # Handle invalidation
/// As for [`TriangleId`]: valid until the next change of the mesh.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(transparent)]
pub struct EdgeRef(pub(crate) u32);

impl EdgeRef {
    /// "No side": an unlinked neighbour reference.
    pub(crate) const NONE: EdgeRef = EdgeRef(NONE);
    /// A placeholder for stack arrays that are written before they are
    /// read: zero, so that they initialise as zeroed memory (a `NONE`
    /// pattern is copied from a template, measurably, in the deletion's
    /// hot path).
    pub(crate) const UNSET: EdgeRef = EdgeRef(0);

    #[inline(always)]
    pub(crate) const fn new(tri: u32, k: u32) -> EdgeRef {
        debug_assert!(tri < 1 << 30 && k < 3, "a side beyond the packing");
        EdgeRef(tri << 2 | k)
    }
    /// The triangle on the edge's left.
    #[inline(always)]
    pub fn triangle(self) -> TriangleId {
        TriangleId(self.0 >> 2)
    }
    /// The corner opposite the edge (0, 1 or 2): the apex.
    #[inline(always)]
    pub fn corner(self) -> usize {
        (self.0 & 3) as usize
    }
    /// The raw index of the triangle.
    #[inline(always)]
    pub(crate) fn tri(self) -> u32 {
        self.0 >> 2
    }
    /// The apex corner, as an index into the triangle's arrays.
    #[inline(always)]
    pub(crate) fn k(self) -> usize {
        (self.0 & 3) as usize
    }
    /// The same corner, `by` triangles further on (for moving a block of
    /// triangles in an arena).
    #[inline(always)]
    pub(crate) fn shifted(self, by: u32) -> EdgeRef {
        EdgeRef(self.0 + (by << 2))
    }
    /// The same corner of triangle `t` (for renumbering triangles).
    #[inline(always)]
    pub(crate) fn in_triangle(self, t: u32) -> EdgeRef {
        EdgeRef::new(t, self.k() as u32)
    }
    /// `lnext(abc) -> bca`: the next edge counter-clockwise in the same
    /// triangle.
    #[inline(always)]
    pub fn lnext(self) -> EdgeRef {
        EdgeRef(if self.0 & 3 == 2 {
            self.0 - 2
        } else {
            self.0 + 1
        })
    }
    /// `lprev(abc) -> cab`: the previous edge counter-clockwise in the same
    /// triangle.
    #[inline(always)]
    pub fn lprev(self) -> EdgeRef {
        EdgeRef(if self.0 & 3 == 0 {
            self.0 + 2
        } else {
            self.0 - 1
        })
    }
}

/// The corner after `k` (counter-clockwise), as Triangle's `plus1mod3`:
/// the one place that knows corners count mod 3.
#[inline(always)]
pub(crate) const fn succ(k: usize) -> usize {
    if k == 2 {
        0
    } else {
        k + 1
    }
}

/// The corner before `k`, as Triangle's `minus1mod3`.
#[inline(always)]
pub(crate) const fn pred(k: usize) -> usize {
    if k == 0 {
        2
    } else {
        k - 1
    }
}

impl fmt::Debug for EdgeRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t{}.{}", self.tri(), self.k())
    }
}
