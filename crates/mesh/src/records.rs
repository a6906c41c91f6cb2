//! The triangle store's records. The navigation algebra over them is in
//! `nav.rs`; every other module reads and links triangles through its
//! primitives ([`EdgeRef`](crate::EdgeRef)'s table), never by index
//! arithmetic.
//!
//! ```text
//! +--------------------------------------------------------------------+
//! | Representation                                                     |
//! |                                                                    |
//! | A mesh triangulates the convex hull of its vertices, and closes    |
//! | the plane into a sphere with one infinite vertex (GHOST): every    |
//! | hull edge a->b has a ghost triangle (b, a, GHOST) outside it. So   |
//! | every edge has exactly two triangles, and an update at the hull is |
//! | the same code as one inside.                                       |
//! |                                                                    |
//! | A triangle is 32 bytes: three vertex indices (counter-clockwise),  |
//! | three neighbour references packed as triangle << 2 | corner (the   |
//! | neighbour across the edge opposite corner k, and which of *its*    |
//! | corners faces back), three edge-flag bytes, one state byte, and a  |
//! | region (0 by default; OUTSIDE_REGION for triangles eaten from a    |
//! | PSLG's holes and exterior, kept so the mesh still covers its hull).|
//! | A vertex is its point, one incident triangle, a generation and a   |
//! | boundary marker.                                                   |
//! |                                                                    |
//! | Deleted triangles and vertices go on free lists; live indices      |
//! | never move. Edge boundary markers live in a side map keyed by the  |
//! | edge's sorted vertex pair, because most edges have none.           |
//! |                                                                    |
//! | Do not rely on: the arena order of triangles (use the canonical    |
//! | text), or the incident triangle a vertex happens to keep.          |
//! +--------------------------------------------------------------------+
//! ```

use petal_predicates::DVec2;

use crate::handles::{pred, succ, EdgeRef, GHOST};

/// Edge flag: the edge is a constraint (a segment of the input, or one an
/// update inserted) that Delaunay flips must not remove.
pub(crate) const EDGE_CONSTRAINED: u8 = 1;

pub(crate) const STATE_LIVE: u8 = 1;

/// The generation of a vertex slot that can never be reused (see
/// [`Mesh::free_vertex_slot`]).
pub(crate) const RETIRED_GENERATION: u32 = u32::MAX;
pub(crate) const STATE_MARK: u8 = 2;

/// Aligned to its size: a large `Vec` starts 16 bytes past a cache line
/// (the allocator's header), so unaligned 32-byte records would straddle
/// two lines every other slot and cost two misses instead of one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(align(32))]
pub(crate) struct Tri {
    pub v: [u32; 3],
    /// `n[k]`: the side across the edge opposite corner `k` (its `sym`).
    pub n: [EdgeRef; 3],
    pub flags: [u8; 3],
    pub state: u8,
    /// Regions are bounded by constraints: an unconstrained edge never
    /// separates two regions.
    pub region: u32,
}

impl Tri {
    /// The origin of the edge opposite corner `k`.
    #[inline(always)]
    pub fn org(&self, k: usize) -> u32 {
        self.v[succ(k)]
    }
    /// The destination of the edge opposite corner `k`.
    #[inline(always)]
    pub fn dest(&self, k: usize) -> u32 {
        self.v[pred(k)]
    }
    /// The corner of the infinite vertex, if this is a ghost triangle.
    #[inline(always)]
    pub fn ghost_corner(&self) -> Option<usize> {
        ghost_corner(&self.v)
    }
    #[inline(always)]
    pub fn is_ghost(&self) -> bool {
        self.v[0] == GHOST || self.v[1] == GHOST || self.v[2] == GHOST
    }
    #[inline(always)]
    pub fn is_live(&self) -> bool {
        self.state & STATE_LIVE != 0
    }
}

/// Aligned to its size, as [`Tri`] is.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(32))]
pub(crate) struct Vertex {
    pub pos: DVec2,
    /// One live triangle (finite or ghost) with this vertex as a corner, or
    /// `NONE` when the vertex has no triangle.
    pub tri: u32,
    /// Even while the slot is live, odd while it is free. It only grows
    /// within a mesh's life (see [`Mesh::free_vertex_slot`] and
    /// `compact_vertices`), so a handle's generation is never reissued.
    pub generation: u32,
    pub marker: i32,
}

/// The corner of the infinite vertex among three corners (a record's or a
/// planned triangle's): the one place that finds it.
#[inline]
pub(crate) fn ghost_corner(v: &[u32; 3]) -> Option<usize> {
    if v[0] == GHOST {
        Some(0)
    } else if v[1] == GHOST {
        Some(1)
    } else if v[2] == GHOST {
        Some(2)
    } else {
        None
    }
}

#[inline]
pub(crate) fn edge_key(a: u32, b: u32) -> (u32, u32) {
    if a < b {
        (a, b)
    } else {
        (b, a)
    }
}
