//! Iteration over vertices, triangles, edges, the hull and vertex rings.

use crate::handles::{EdgeRef, TriangleId, VertexId, GHOST, NONE};
use crate::mesh::Mesh;
use crate::MeshError;

impl Mesh {
    /// Live vertices in slot order.
    pub fn vertices(&self) -> impl Iterator<Item = VertexId> + '_ {
        self.verts
            .iter()
            .enumerate()
            .filter(|(_, v)| v.generation % 2 == 0)
            .map(|(i, v)| VertexId {
                index: i as u32,
                generation: v.generation,
            })
    }

    /// Finite triangles in arena order (which is not meaningful; see
    /// [`Mesh::canonical_text`] for a stable order).
    pub fn triangles(&self) -> impl Iterator<Item = TriangleId> + '_ {
        self.tris
            .iter()
            .enumerate()
            .filter(|(_, t)| t.is_live() && !t.is_ghost())
            .map(|(i, _)| Mesh::tid(i as u32))
    }

    /// The finite triangles of the domain: those not in
    /// [`Mesh::OUTSIDE_REGION`] (all of them unless a PSLG build ate its
    /// holes and exterior).
    pub fn domain_triangles(&self) -> impl Iterator<Item = TriangleId> + '_ {
        self.tris
            .iter()
            .enumerate()
            .filter(|(_, t)| t.is_live() && !t.is_ghost() && t.region != Mesh::OUTSIDE_REGION)
            .map(|(i, _)| Mesh::tid(i as u32))
    }

    /// Sets the region of every ghost triangle: the region that new
    /// triangles outside the hull inherit (0 for a mesh that triangulates
    /// its convex hull; [`Mesh::OUTSIDE_REGION`] for a PSLG whose exterior
    /// was eaten).
    pub fn set_exterior_region(&mut self, region: u32) {
        for t in 0..self.tris.len() {
            if self.tris[t].is_live() && self.tris[t].is_ghost() && self.tris[t].region != region {
                self.tri_mut(t).region = region;
            }
        }
    }

    /// Every finite edge once, as the directed edge of one of its finite
    /// triangles.
    pub fn edges(&self) -> impl Iterator<Item = EdgeRef> + '_ {
        self.tris
            .iter()
            .enumerate()
            .filter(|(_, t)| t.is_live() && !t.is_ghost())
            .flat_map(move |(i, t)| {
                (0..3u32).filter_map(move |k| {
                    let twin = t.n[k as usize];
                    let keep = self.is_ghost_side(twin) || twin.tri() > i as u32;
                    keep.then_some(EdgeRef::new(i as u32, k))
                })
            })
    }

    /// Number of constrained edges (each counted once). Linear in the
    /// number of triangles; no predicate.
    pub fn constrained_edge_count(&self) -> usize {
        let sides: usize = self
            .tris
            .iter()
            .filter(|t| t.is_live())
            .map(|t| {
                t.flags
                    .iter()
                    .filter(|&&f| f & crate::records::EDGE_CONSTRAINED != 0)
                    .count()
            })
            .sum();
        sides / 2
    }

    /// Number of finite edges.
    pub fn edge_count(&self) -> usize {
        // Euler: E = V + F - 1 for a triangulated disk; for a chain, V - 1.
        if self.ghost_tri == NONE {
            self.chain.len().saturating_sub(1)
        } else {
            self.vertex_count() + self.triangle_count() - 1
        }
    }

    /// The convex hull, counter-clockwise, starting anywhere. Collinear
    /// points on hull edges are included (every vertex of the mesh is in the
    /// triangulation). For a mesh without triangles: its vertices in order
    /// along their line.
    pub fn hull(&self) -> Vec<VertexId> {
        if self.ghost_tri == NONE {
            return self.chain.iter().map(|&v| self.vid(v)).collect();
        }
        // Around GHOST the ghosts come clockwise as seen from the hull; the
        // ring visits hull vertices in the order of the ghosts' edges.
        let mut hull = Vec::with_capacity(self.hull_len);
        for e in self.raw_ring(GHOST) {
            // e is the ghost's side b -> a (apex GHOST) of hull edge a -> b.
            hull.push(self.vid(self.dest(e)));
        }
        hull.reverse();
        hull
    }

    /// The neighbours of a vertex, counter-clockwise. For a hull vertex the
    /// list runs from one hull neighbour through the interior to the other.
    /// In a mesh without triangles: its neighbours along the chain.
    pub fn vertex_neighbors(&self, v: VertexId) -> Result<Vec<VertexId>, MeshError> {
        let mut out = Vec::new();
        self.vertex_neighbors_into(v, &mut out)?;
        Ok(out)
    }

    /// [`Mesh::vertex_neighbors`] into a buffer the caller keeps (cleared
    /// first): no allocation once it is large enough, for loops that visit
    /// many vertices' rings (refinement's relocation asks for one per bad
    /// triangle's corner).
    pub fn vertex_neighbors_into(
        &self,
        v: VertexId,
        out: &mut Vec<VertexId>,
    ) -> Result<(), MeshError> {
        let raw = self.validate_vertex(v)?;
        out.clear();
        if self.verts[raw as usize].tri == NONE {
            out.extend(self.chain_neighbors(raw));
            return Ok(());
        }
        self.ring_after_ghost(raw, out, |e| {
            let x = self.org(e);
            (x != GHOST).then(|| self.vid(x))
        });
        Ok(())
    }

    /// Whether a vertex is on the convex hull (for a mesh without triangles:
    /// every vertex is).
    pub fn is_hull_vertex(&self, v: VertexId) -> Result<bool, MeshError> {
        let raw = self.validate_vertex(v)?;
        if self.verts[raw as usize].tri == NONE {
            return Ok(true);
        }
        Ok(self.raw_ring(raw).any(|e| self.is_ghost_side(e)))
    }

    /// The neighbours of `v` joined to it by a constraint, in one pass
    /// around it (empty, without allocating, in an unconstrained mesh).
    pub fn constrained_neighbors(&self, v: VertexId) -> Result<Vec<VertexId>, MeshError> {
        let raw = self.validate_vertex(v)?;
        if self.verts[raw as usize].tri == NONE {
            return Ok(Vec::new());
        }
        let mut out = Vec::new();
        for e in self.raw_ring(raw) {
            // e = x y v (apex v): its edge v -> x is lprev(e).
            let x = self.org(e);
            if x != GHOST && self.is_constraint_side(e.lprev()) {
                out.push(self.vid(x));
            }
        }
        Ok(out)
    }

    /// The finite triangles around a vertex, counter-clockwise (for a hull
    /// vertex, from the hull edge on one side round to the other).
    pub fn incident_triangles(&self, v: VertexId) -> Result<Vec<TriangleId>, MeshError> {
        let mut out = Vec::new();
        self.incident_triangles_into(v, &mut out)?;
        Ok(out)
    }

    /// [`Mesh::incident_triangles`] into a buffer the caller keeps (cleared
    /// first), as [`Mesh::vertex_neighbors_into`].
    pub fn incident_triangles_into(
        &self,
        v: VertexId,
        out: &mut Vec<TriangleId>,
    ) -> Result<(), MeshError> {
        let raw = self.validate_vertex(v)?;
        out.clear();
        if self.verts[raw as usize].tri == NONE {
            return Ok(());
        }
        self.ring_after_ghost(raw, out, |e| {
            (!self.is_ghost_side(e)).then(|| Mesh::tid(e.tri()))
        });
        Ok(())
    }

    /// `item` of each side round raw vertex `raw` (which has triangles),
    /// counter-clockwise, into `out`; `None` marks the ghost, and the list
    /// then starts after it (for a hull vertex: from one hull edge round to
    /// the other).
    fn ring_after_ghost<T>(&self, raw: u32, out: &mut Vec<T>, item: impl Fn(EdgeRef) -> Option<T>) {
        let mut ghost_at = None;
        for e in self.raw_ring(raw) {
            match item(e) {
                Some(x) => out.push(x),
                None => ghost_at = Some(out.len()),
            }
        }
        if let Some(g) = ghost_at {
            out.rotate_left(g);
        }
    }

    /// Number of finite edges at a vertex.
    pub fn degree(&self, v: VertexId) -> Result<usize, MeshError> {
        self.vertex_neighbors(v).map(|n| n.len())
    }

    fn chain_neighbors(&self, raw: u32) -> Vec<VertexId> {
        let Some(i) = self.chain.iter().position(|&x| x == raw) else {
            return Vec::new();
        };
        let mut out = Vec::new();
        if i > 0 {
            out.push(self.vid(self.chain[i - 1]));
        }
        if i + 1 < self.chain.len() {
            out.push(self.vid(self.chain[i + 1]));
        }
        out
    }
}
