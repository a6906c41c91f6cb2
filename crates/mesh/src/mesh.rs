//! The mesh and its public handle API: sizes, handles, per-triangle and
//! per-edge queries, constraint and marker flags. The records and the
//! navigation algebra live in `records.rs`.

use petal_predicates::DVec2;

use crate::arena::Arena;
use crate::handles::{EdgeRef, TriangleId, VertexId, NONE};
use crate::records::{edge_key, Tri, Vertex};
use crate::MeshError;

/// A planar triangulation with neighbour links; see the module docs of
/// `records.rs` for the representation.
///
/// Build one with [`Mesh::delaunay`]; inspect it with the iterators
/// ([`Mesh::vertices`], [`Mesh::triangles`], [`Mesh::edges`], [`Mesh::hull`],
/// [`Mesh::vertex_neighbors`]); find points with [`Mesh::locate`] or a
/// [`PointLocator`](crate::PointLocator); verify it with [`Mesh::check`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    pub(crate) tris: Arena<Tri>,
    pub(crate) verts: Arena<Vertex>,
    pub(crate) free_tris: Arena<u32>,
    pub(crate) free_verts: Arena<u32>,
    /// A ghost triangle, or `NONE` while the mesh has no triangles.
    pub(crate) ghost_tri: u32,
    pub(crate) live_tris: usize,
    pub(crate) live_verts: usize,
    pub(crate) hull_len: usize,
    /// While there are no triangles: the live vertices sorted along their
    /// common line (0, 1 or more collinear points).
    pub(crate) chain: Vec<u32>,
    pub(crate) edge_markers: crate::arena::Markers,
    /// The mesh claims to be (constrained) Delaunay; [`Mesh::check`] verifies it.
    pub(crate) delaunay: bool,
    /// Where the last walk ended: the default start of the next one.
    pub(crate) walk_hint: crate::caches::Hint,
    /// Recent vertices by grid cell, for insertions in any order.
    pub(crate) hint_grid: crate::caches::HintGrid,
    /// Buffers constraint insertion reuses between segments.
    pub(crate) segment_scratch: crate::caches::SegmentScratch,
    /// The flips made while recording, for [`Mesh::take_flips`].
    pub(crate) flip_log: crate::caches::FlipLog,
    /// The generation a slot appended to the vertex arena starts at: above
    /// every generation a handle of a slot that compaction dropped can hold.
    pub(crate) fresh_generation: u32,
    /// The undo log of open transactions ([`Mesh::atomically`]).
    pub(crate) journal: crate::arena::Journal,
}

impl Default for Mesh {
    fn default() -> Self {
        Mesh::new()
    }
}

impl Mesh {
    /// An empty mesh (no vertices); it is Delaunay.
    pub fn new() -> Mesh {
        Mesh {
            tris: Arena::default(),
            verts: Arena::default(),
            free_tris: Arena::default(),
            free_verts: Arena::default(),
            ghost_tri: NONE,
            live_tris: 0,
            live_verts: 0,
            hull_len: 0,
            chain: Vec::new(),
            edge_markers: Default::default(),
            delaunay: true,
            walk_hint: crate::caches::Hint::new(NONE),
            hint_grid: Default::default(),
            segment_scratch: Default::default(),
            flip_log: Default::default(),
            fresh_generation: 0,
            journal: Default::default(),
        }
    }

    // ---- sizes -----------------------------------------------------------

    /// Live vertices.
    pub fn vertex_count(&self) -> usize {
        self.live_verts
    }

    /// Finite triangles (ghosts excluded).
    pub fn triangle_count(&self) -> usize {
        self.live_tris - self.hull_len
    }

    /// Vertices on the convex hull (all of them when the mesh has no
    /// triangles).
    pub fn hull_len(&self) -> usize {
        if self.ghost_tri == NONE {
            self.chain.len()
        } else {
            self.hull_len
        }
    }

    /// Whether the mesh claims the (constrained) Delaunay property, which
    /// [`Mesh::check`] then verifies.
    pub fn is_delaunay(&self) -> bool {
        self.delaunay
    }

    /// The region of triangles outside the domain of a PSLG (its holes and
    /// the part of the convex hull outside its boundary). They stay in the
    /// mesh, so that it still triangulates the convex hull of its vertices
    /// and every update works unchanged; outputs and quality measures skip
    /// them.
    pub const OUTSIDE_REGION: u32 = u32::MAX;

    /// Bytes of arena storage per triangle slot and per vertex slot.
    pub const BYTES_PER_TRIANGLE: usize = std::mem::size_of::<Tri>();
    /// Bytes of arena storage per vertex slot.
    pub const BYTES_PER_VERTEX: usize = std::mem::size_of::<Vertex>();

    // ---- handles ---------------------------------------------------------

    /// Starts (or stops) recording the edges that Lawson flips make: the
    /// new diagonal of each flip, for a caller that shows what an update
    /// did (the interactive page draws them). Off by default; recording
    /// costs a push per flip.
    pub fn record_flips(&mut self, on: bool) {
        self.flip_log.on = on;
        self.flip_log.diagonals.clear();
    }

    /// The diagonals flipped in since recording started or since the last
    /// call, that are edges of the mesh now (a flip inside a transaction
    /// that failed, or flipped away again, is left out), each once.
    ///
    /// ```
    /// use petal_mesh::{DVec2, Mesh};
    /// // A long thin rhombus: its Delaunay diagonal is the short one, 1-3.
    /// let pts = [(0.0, 0.0), (4.0, -1.0), (8.0, 0.0), (4.0, 1.0)].map(|(x, y)| DVec2::new(x, y));
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let v: Vec<_> = (0..4).map(|i| mesh.vertex(i).unwrap()).collect();
    /// assert!(mesh.find_edge(v[1], v[3]).unwrap().is_some());
    /// mesh.record_flips(true);
    /// // Removing a constraint that is already Delaunay flips nothing.
    /// mesh.set_constrained(v[1], v[3], true).unwrap();
    /// mesh.remove_constraint(v[1], v[3]).unwrap();
    /// assert!(mesh.take_flips().is_empty());
    /// # Ok::<(), petal_mesh::MeshError>(())
    /// ```
    pub fn take_flips(&mut self) -> Vec<[VertexId; 2]> {
        let mut seen = std::collections::HashSet::new();
        let diagonals = std::mem::take(&mut self.flip_log.diagonals);
        diagonals
            .into_iter()
            .filter(|&(c, d)| seen.insert((c.min(d), c.max(d))))
            .filter_map(|(c, d)| {
                let (c, d) = (self.vertex(c as usize)?, self.vertex(d as usize)?);
                self.find_edge(c, d).ok().flatten().map(|_| [c, d])
            })
            .collect()
    }

    /// The handle of the live vertex in slot `index`, if any.
    pub fn vertex(&self, index: usize) -> Option<VertexId> {
        let v = self.verts.get(index)?;
        (v.generation % 2 == 0).then_some(VertexId {
            index: index as u32,
            generation: v.generation,
        })
    }

    /// The number of vertex slots, live and free: [`Mesh::vertex`] answers
    /// for the indices below it (`None` for a free slot).
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2};
    /// let mesh = Mesh::delaunay(&[DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap().mesh;
    /// assert_eq!(mesh.vertex_slots(), 3);
    /// assert!(mesh.vertex(2).is_some() && mesh.vertex(3).is_none());
    /// ```
    pub fn vertex_slots(&self) -> usize {
        self.verts.len()
    }

    /// The raw slot of a handle that still names a live vertex; the one
    /// check behind every function that takes a [`VertexId`].
    #[inline]
    pub(crate) fn validate_vertex(&self, v: VertexId) -> Result<u32, MeshError> {
        match self.verts.get(v.index as usize) {
            Some(slot) if slot.generation == v.generation => Ok(v.index),
            _ => Err(MeshError::StaleVertex { vertex: v }),
        }
    }

    /// Whether a handle still names a live vertex (every function that
    /// takes one answers a stale handle with [`MeshError::StaleVertex`]).
    pub fn contains(&self, v: VertexId) -> bool {
        self.validate_vertex(v).is_ok()
    }

    #[inline]
    pub(crate) fn vid(&self, raw: u32) -> VertexId {
        VertexId {
            index: raw,
            generation: self.verts[raw as usize].generation,
        }
    }

    /// The point of a vertex.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`].
    pub fn position(&self, v: VertexId) -> Result<DVec2, MeshError> {
        self.validate_vertex(v).map(|i| self.verts[i as usize].pos)
    }

    /// The boundary marker of a vertex (Triangle's `.node` marker; 0 if none).
    pub fn vertex_marker(&self, v: VertexId) -> Result<i32, MeshError> {
        self.validate_vertex(v)
            .map(|i| self.verts[i as usize].marker)
    }

    /// Sets the boundary marker of a vertex.
    pub fn set_vertex_marker(&mut self, v: VertexId, marker: i32) -> Result<(), MeshError> {
        let i = self.validate_vertex(v)?;
        self.vert_mut(i as usize).marker = marker;
        Ok(())
    }

    /// The three corners of a finite triangle, counter-clockwise.
    pub fn triangle_vertices(&self, t: TriangleId) -> Result<[VertexId; 3], MeshError> {
        let tri = self.finite_tri(t)?;
        Ok(tri.v.map(|v| self.vid(v)))
    }

    /// What a walker over the mesh reads of one finite triangle, at once:
    /// its corners, their points, its region, and for each edge whether it
    /// is a constraint. One check of the handle
    /// instead of one per accessor (refinement reads this for every
    /// triangle it makes).
    ///
    /// ```
    /// use petal_mesh::{DVec2, Mesh};
    /// let pts = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0)];
    /// let mesh = Mesh::delaunay(&pts)?.mesh;
    /// let t = mesh.triangles().next().unwrap();
    /// let view = mesh.triangle_view(t)?;
    /// assert_eq!(view.points, mesh.triangle_points(t)?);
    /// assert_eq!(view.constrained, [false; 3]);
    /// # Ok::<(), petal_mesh::MeshError>(())
    /// ```
    ///
    /// # Errors
    /// [`MeshError::StaleTriangle`].
    pub fn triangle_view(&self, t: TriangleId) -> Result<TriangleView, MeshError> {
        let tri = self.finite_tri(t)?;
        Ok(TriangleView {
            corners: tri.v.map(|v| self.vid(v)),
            points: tri.v.map(|v| self.verts[v as usize].pos),
            region: tri.region,
            constrained: tri.flags.map(|f| f & crate::records::EDGE_CONSTRAINED != 0),
        })
    }

    /// The three corner points of a finite triangle, counter-clockwise.
    pub fn triangle_points(&self, t: TriangleId) -> Result<[DVec2; 3], MeshError> {
        let tri = self.finite_tri(t)?;
        Ok(tri.v.map(|v| self.verts[v as usize].pos))
    }

    /// The region of a finite triangle: 0 unless a PSLG build or
    /// [`Mesh::flood_region`] set another; [`Mesh::OUTSIDE_REGION`] outside
    /// the domain.
    pub fn triangle_region(&self, t: TriangleId) -> Result<u32, MeshError> {
        self.finite_tri(t).map(|tri| tri.region)
    }

    /// Sets `region` on the triangle `start` and on every triangle reachable
    /// from it across edges that are not constraints (so regions stay
    /// bounded by constraints); ghosts are not entered. Returns how many
    /// triangles it set.
    pub fn flood_region(&mut self, start: TriangleId, region: u32) -> Result<usize, MeshError> {
        self.finite_tri(start)?;
        let mut stack = vec![start.0];
        let mut seen = std::collections::HashSet::new();
        seen.insert(start.0);
        while let Some(t) = stack.pop() {
            self.tri_mut(t as usize).region = region;
            for k in 0..3 {
                let e = EdgeRef::new(t, k);
                if self.is_constraint_side(e) {
                    continue;
                }
                let across = self.sym(e);
                if !self.is_ghost_side(across) && seen.insert(across.tri()) {
                    stack.push(across.tri());
                }
            }
        }
        Ok(seen.len())
    }

    /// The finite triangles across each edge of `t` (edge `k` opposite corner
    /// `k`); `None` across a hull edge.
    pub fn triangle_neighbors(&self, t: TriangleId) -> Result<[Option<TriangleId>; 3], MeshError> {
        let tri = self.finite_tri(t)?;
        Ok(tri
            .n
            .map(|across| (!self.is_ghost_side(across)).then_some(across.triangle())))
    }

    fn finite_tri(&self, t: TriangleId) -> Result<&Tri, MeshError> {
        match self.tris.get(t.index()) {
            Some(tri) if tri.is_live() && !tri.is_ghost() => Ok(tri),
            _ => Err(MeshError::StaleTriangle { triangle: t }),
        }
    }

    /// The two ends of a directed edge.
    pub fn edge_vertices(&self, e: EdgeRef) -> Result<[VertexId; 2], MeshError> {
        self.finite_tri(e.triangle())?;
        Ok([self.vid(self.org(e)), self.vid(self.dest(e))])
    }

    /// The same edge seen from the other side: `b -> a` in the neighbouring
    /// triangle, or `None` when that side is outside the hull.
    ///
    /// # Errors
    /// [`MeshError::StaleTriangle`].
    pub fn twin(&self, e: EdgeRef) -> Result<Option<EdgeRef>, MeshError> {
        self.finite_tri(e.triangle())?;
        let o = self.sym(e);
        Ok((!self.is_ghost_side(o)).then_some(o))
    }

    /// Whether the edge is a constraint.
    ///
    /// # Errors
    /// [`MeshError::StaleTriangle`].
    pub fn is_constrained(&self, e: EdgeRef) -> Result<bool, MeshError> {
        self.finite_tri(e.triangle())?;
        Ok(self.is_constraint_side(e))
    }

    /// The directed edge opposite `corner` (0, 1 or 2) of a finite triangle.
    pub fn edge_of(&self, t: TriangleId, corner: usize) -> Result<EdgeRef, MeshError> {
        self.finite_tri(t)?;
        if corner > 2 {
            return Err(MeshError::StaleTriangle { triangle: t });
        }
        Ok(EdgeRef::new(t.0, corner as u32))
    }

    /// The regions on the two sides of the edge `a b` (left and right of
    /// `a -> b`) when they differ: the edge is then a boundary between
    /// regions, which only a constraint may be. Outside a hull edge the
    /// region is the exterior one (the ghosts', which new triangles outside
    /// the hull inherit). `None` for an edge inside one region.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`], [`MeshError::NoSuchEdge`].
    pub fn separated_regions(
        &self,
        a: VertexId,
        b: VertexId,
    ) -> Result<Option<(u32, u32)>, MeshError> {
        let e = self.existing_edge(a, b)?;
        let (here, there) = (self.rec(e).region, self.rec(self.sym(e)).region);
        if here == there {
            return Ok(None);
        }
        // `e` runs a -> b unless the search found it the other way round.
        let forward = self.org(e) == a.index;
        Ok(Some(if forward {
            (here, there)
        } else {
            (there, here)
        }))
    }

    /// Marks the existing edge `a b` as a constraint, or clears the mark.
    /// Clearing it from a mesh that claims to be constrained Delaunay keeps
    /// the claim only if the edge is Delaunay without it (exact test).
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`], [`MeshError::NoSuchEdge`];
    /// [`MeshError::SeparatesRegions`] when clearing the mark of an edge
    /// between two regions.
    pub fn set_constrained(
        &mut self,
        a: VertexId,
        b: VertexId,
        constrained: bool,
    ) -> Result<(), MeshError> {
        let e = self.existing_edge(a, b)?;
        if !constrained {
            if let Some((left, right)) = self.separated_regions(a, b)? {
                return Err(MeshError::SeparatesRegions { a, b, left, right });
            }
        }
        self.set_constraint_flag(e, constrained);
        let twin = self.sym(e);
        if !constrained && self.delaunay && !self.is_ghost_side(twin) {
            let d = self.apex(twin);
            let [x, y, z] = self.rec(e).v.map(|v| self.pos(v));
            if petal_predicates::incircle_ccw(x, y, z, self.pos(d))
                == petal_predicates::CircleSide::Inside
            {
                self.delaunay = false;
            }
        }
        Ok(())
    }

    /// The boundary marker of the edge between two vertices (0 if none set).
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`].
    pub fn edge_marker(&self, a: VertexId, b: VertexId) -> Result<i32, MeshError> {
        let (ia, ib) = (self.validate_vertex(a)?, self.validate_vertex(b)?);
        Ok(self
            .edge_markers
            .get(&edge_key(ia, ib))
            .copied()
            .unwrap_or(0))
    }

    /// Makes room for this many more triangle and vertex slots, so that the
    /// updates that follow never move the arenas (a clone has no room to
    /// spare: its first insertion would copy every record).
    pub fn reserve(&mut self, triangles: usize, vertices: usize) {
        self.tris.reserve(triangles);
        self.verts.reserve(vertices);
    }

    /// Makes room for `additional` more edge markers, so that setting
    /// many at once (a PSLG's segments) does not regrow the table.
    pub fn reserve_edge_markers(&mut self, additional: usize) {
        self.edge_markers.unjournaled().reserve(additional);
    }

    /// Sets the boundary marker of an existing edge `a b`.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`], [`MeshError::NoSuchEdge`].
    pub fn set_edge_marker(
        &mut self,
        a: VertexId,
        b: VertexId,
        marker: i32,
    ) -> Result<(), MeshError> {
        self.existing_edge(a, b)?;
        self.put_marker(edge_key(a.index, b.index), (marker != 0).then_some(marker));
        Ok(())
    }

    /// The directed edge `a -> b` with a finite triangle on its left, if the
    /// mesh has edge `a b` (either direction is searched; for a hull edge
    /// stored only as `b -> a` the result is that one).
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`].
    pub fn find_edge(&self, a: VertexId, b: VertexId) -> Result<Option<EdgeRef>, MeshError> {
        let (ia, ib) = (self.validate_vertex(a)?, self.validate_vertex(b)?);
        Ok(self.raw_find_edge(ia, ib))
    }

    /// [`Mesh::find_edge`], where no such edge is [`MeshError::NoSuchEdge`].
    pub(crate) fn existing_edge(&self, a: VertexId, b: VertexId) -> Result<EdgeRef, MeshError> {
        self.find_edge(a, b)?.ok_or(MeshError::NoSuchEdge { a, b })
    }

    /// [`Mesh::find_edge`] on raw vertices.
    pub(crate) fn raw_find_edge(&self, ia: u32, ib: u32) -> Option<EdgeRef> {
        let mut fallback = None;
        for e in self.raw_ring(ia) {
            // e = x y ia has apex ia: the edges *at* ia are lprev(e) = ia -> x
            // and lnext(e) = y -> ia.
            if self.org(e) == ib && !self.is_ghost_side(e) {
                return Some(e.lprev());
            }
            if self.dest(e) == ib && !self.is_ghost_side(e) {
                fallback = Some(e.lnext());
            }
        }
        fallback
    }
}

/// One finite triangle as [`Mesh::triangle_view`] reads it. Edge `k` is the
/// one opposite corner `k` (from corner `k + 1` to corner `k + 2`), as in
/// [`Mesh::edge_of`]. Valid until the next change of the mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleView {
    /// The corners, counter-clockwise.
    pub corners: [VertexId; 3],
    /// Their points.
    pub points: [DVec2; 3],
    /// The region (see [`Mesh::triangle_region`]).
    pub region: u32,
    /// Whether edge `k` is a constraint.
    pub constrained: [bool; 3],
}
