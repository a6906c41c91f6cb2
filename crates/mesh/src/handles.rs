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
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl fmt::Debug for TriangleId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t{}", self.0)
    }
}

/// A directed edge: triangle `t` and corner `k`, naming the edge opposite
/// corner `k`, directed from corner `k + 1` to corner `k + 2` (mod 3), with
/// `t` on its left. Packed as `3 * t + k`, Triangle's `otri` in one `u32`.
///
/// The algebra (for triangle `abc`, corners 0, 1, 2):
/// * `EdgeRef(abc, 2)` is `a -> b`; [`Mesh::twin`](crate::Mesh::twin) gives
///   `b -> a` in the neighbour;
/// * [`EdgeRef::next`] turns to `b -> c` (the next edge of the same triangle,
///   counter-clockwise), [`EdgeRef::prev`] to `c -> a`.
///
/// # Handle invalidation
/// As for [`TriangleId`]: valid until the next change of the mesh.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct EdgeRef(pub(crate) u32);

impl EdgeRef {
    #[inline]
    pub(crate) fn new(tri: u32, k: u32) -> EdgeRef {
        EdgeRef(tri * 3 + k)
    }
    #[inline]
    pub fn triangle(self) -> TriangleId {
        TriangleId(self.0 / 3)
    }
    /// The corner opposite the edge (0, 1 or 2).
    #[inline]
    pub fn corner(self) -> usize {
        (self.0 % 3) as usize
    }
    #[inline]
    pub(crate) fn tri(self) -> u32 {
        self.0 / 3
    }
    #[inline]
    pub(crate) fn k(self) -> u32 {
        self.0 % 3
    }
    /// The next edge counter-clockwise in the same triangle.
    #[inline]
    pub fn next(self) -> EdgeRef {
        EdgeRef::new(self.tri(), (self.k() + 1) % 3)
    }
    /// The previous edge counter-clockwise in the same triangle.
    #[inline]
    pub fn prev(self) -> EdgeRef {
        EdgeRef::new(self.tri(), (self.k() + 2) % 3)
    }
}

impl fmt::Debug for EdgeRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t{}.{}", self.tri(), self.k())
    }
}
