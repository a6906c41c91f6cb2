//! Renumbering the arenas so that triangles and vertices near each other in
//! the plane are near each other in memory.

use crate::handles::{VertexId, GHOST, NONE};
use crate::mesh::Mesh;
use crate::records::{Tri, Vertex};
use crate::sort::hilbert_keys;
use petal_predicates::DVec2;

impl Mesh {
    /// Reorders the triangle arena along a Hilbert curve through the
    /// triangles' centroids and drops the free slots, so that an update
    /// touches few cache lines and pages of a very large mesh. The mesh is
    /// the same mesh (same vertices, triangles, links, flags and regions);
    /// triangle and edge handles become stale, vertex handles stay valid.
    ///
    /// Worth calling once after a large build that many local updates will
    /// follow: construction allocates triangles in insertion order, which
    /// scatters a neighbourhood over the arena. It costs a sort of the
    /// triangles.
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2};
    /// let pts: Vec<DVec2> = (0..100).map(|i| DVec2::new((i * 37 % 100) as f64, (i * 61 % 97) as f64)).collect();
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let before = mesh.canonical_text();
    /// mesh.compact_triangles();
    /// assert_eq!(mesh.canonical_text(), before);
    /// assert!(mesh.check().is_ok());
    /// ```
    pub fn compact_triangles(&mut self) {
        let live: Vec<u32> = (0..self.tris.len() as u32)
            .filter(|&t| self.tris[t as usize].is_live())
            .collect();
        let centres: Vec<DVec2> = live
            .iter()
            .map(|&t| {
                // A ghost sits at the middle of its hull edge.
                let (mut sum, mut count) = (DVec2::ZERO, 0.0);
                for &v in &self.tris[t as usize].v {
                    if v != GHOST {
                        sum += self.verts[v as usize].pos;
                        count += 1.0;
                    }
                }
                sum / count
            })
            .collect();
        let (order, new_id) = hilbert_renumbering(&live, &centres, self.tris.len());
        self.log_whole();
        let old = std::mem::take(&mut self.tris);
        let mut tris = with_headroom(order.len());
        tris.extend(order.iter().map(|&t| {
            let tri = old[t as usize];
            Tri {
                n: tri.n.map(|r| r.in_triangle(new_id[r.tri() as usize])),
                ..tri
            }
        }));
        self.tris = tris.into();
        self.free_tris.unjournaled().clear();
        for v in self.verts.unjournaled().iter_mut() {
            if v.tri != NONE {
                v.tri = new_id[v.tri as usize];
            }
        }
        if self.ghost_tri != NONE {
            self.ghost_tri = new_id[self.ghost_tri as usize];
        }
        self.walk_hint.set(self.ghost_tri);
    }

    /// Renumbers the vertex arena along a Hilbert curve through the points
    /// and drops the free slots, so that the points an update reads (a
    /// triangle's far corners, a vertex's ring) share cache lines. Returns,
    /// for each old slot index, the new handle of the vertex that lived
    /// there (`None` for a free slot).
    ///
    /// Every vertex handle issued before the call becomes stale, and is
    /// detected as such ([`MeshError::StaleVertex`](crate::MeshError::StaleVertex)):
    /// the new slots get a generation above every earlier one. Triangle and
    /// edge handles become stale too. Vertex markers and edge markers move
    /// with their vertices; data a caller keys by vertex is remapped with
    /// the returned table. Slot indices no longer follow the input order,
    /// so outputs numbered like the input (Triangle's files) want the
    /// table, or a mesh that was not compacted.
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2};
    /// let pts: Vec<DVec2> = (0..100).map(|i| DVec2::new((i * 37 % 100) as f64, (i * 61 % 97) as f64)).collect();
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let old = mesh.vertex(7).unwrap();
    /// let renumbered = mesh.compact_vertices();
    /// let new = renumbered[7].unwrap();
    /// assert_eq!(mesh.position(new), Ok(pts[7]));
    /// assert!(!mesh.contains(old));
    /// assert!(mesh.check().is_ok());
    /// ```
    pub fn compact_vertices(&mut self) -> Vec<Option<VertexId>> {
        // The next even generation above every one a handle may hold
        // (including handles of slots this call drops), so no earlier
        // handle matches a new slot, now or after later appends.
        let highest = self
            .verts
            .iter()
            .map(|v| v.generation)
            .max()
            .unwrap_or(0)
            .max(self.fresh_generation);
        let Some(generation) = (highest | 1).checked_add(1) else {
            // Generations are spent (2^31 compactions or reuses of one
            // slot): renumbering would reissue one, so the arena stays.
            return self.identity_renumbering();
        };
        self.log_whole();
        let live: Vec<u32> = (0..self.verts.len() as u32)
            .filter(|&v| self.verts[v as usize].generation & 1 == 0)
            .collect();
        let points: Vec<DVec2> = live.iter().map(|&v| self.verts[v as usize].pos).collect();
        let (order, new_id) = hilbert_renumbering(&live, &points, self.verts.len());
        self.fresh_generation = generation;
        let renumber = |v: u32| {
            if v == GHOST {
                GHOST
            } else {
                new_id[v as usize]
            }
        };
        let mut verts = with_headroom(order.len());
        verts.extend(order.iter().map(|&v| Vertex {
            generation,
            ..self.verts[v as usize]
        }));
        self.verts = verts.into();
        self.free_verts.unjournaled().clear();
        for t in self.tris.unjournaled().iter_mut().filter(|t| t.is_live()) {
            t.v = t.v.map(renumber);
        }
        for v in self.chain.iter_mut() {
            *v = renumber(*v);
        }
        self.edge_markers = std::mem::take(&mut self.edge_markers).renamed(renumber);
        // The grid names vertices by slot: rebuilt at its next use.
        self.hint_grid = Default::default();
        new_id
            .iter()
            .map(|&i| {
                (i != NONE).then_some(VertexId {
                    index: i,
                    generation,
                })
            })
            .collect()
    }

    /// Each slot's own handle: what [`Mesh::compact_vertices`] returns when
    /// it leaves the arena as it is.
    fn identity_renumbering(&self) -> Vec<Option<VertexId>> {
        (0..self.verts.len()).map(|i| self.vertex(i)).collect()
    }

    /// Both compactions: [`Mesh::compact_vertices`] (whose table it
    /// returns) and [`Mesh::compact_triangles`]. The layout for a large
    /// mesh that many local updates will follow: one update pair at a hint
    /// on a 1e6-vertex mesh touches about half the cache lines it touches
    /// in construction order (docs/performance.md, "Locality of an update at a hint").
    pub fn compact(&mut self) -> Vec<Option<VertexId>> {
        let renumbered = self.compact_vertices();
        self.compact_triangles();
        renumbered
    }
}

/// The `live` slots (of an arena of `slots`) sorted along a Hilbert curve
/// through their `points`, and each old slot's new index (`NONE` for the
/// others).
fn hilbert_renumbering(live: &[u32], points: &[DVec2], slots: usize) -> (Vec<u32>, Vec<u32>) {
    let keys = hilbert_keys(points);
    let mut keyed: Vec<u64> = live
        .iter()
        .zip(&keys)
        .map(|(&i, &k)| (u64::from(k) << 32) | u64::from(i))
        .collect();
    keyed.sort_unstable();
    let order: Vec<u32> = keyed.iter().map(|&o| (o & 0xFFFF_FFFF) as u32).collect();
    let mut new_id = vec![NONE; slots];
    for (i, &old) in order.iter().enumerate() {
        new_id[old as usize] = i as u32;
    }
    (order, new_id)
}

/// An arena of `len` slots with room for an eighth more: an exactly sized
/// arena would be copied whole by the first insertion after a compaction
/// (about 100 ms at 1e6 vertices, a stall an interactive caller sees).
fn with_headroom<T>(len: usize) -> Vec<T> {
    Vec::with_capacity(len + len / 8 + 16)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Delaunay mesh of `n` integer points scattered over a square.
    fn scattered_mesh(n: usize) -> Mesh {
        let pts: Vec<DVec2> = (0..n)
            .map(|i| DVec2::new(((i * 7919) % 1009) as f64, ((i * 104_729) % 997) as f64))
            .collect();
        Mesh::delaunay(&pts).unwrap().mesh
    }

    #[test]
    fn compaction_keeps_the_mesh_and_its_updates() {
        let mut mesh = scattered_mesh(3000);
        // Free slots from updates, then compaction.
        for i in (0..3000).step_by(7) {
            let v = mesh.vertex(i).unwrap();
            mesh.delete_interior_vertex_delaunay(v).unwrap();
        }
        let before = mesh.canonical_text();
        mesh.compact_triangles();
        assert_eq!(mesh.canonical_text(), before);
        assert!(mesh.check().is_ok());
        assert_eq!(mesh.tris.len(), mesh.live_tris);
        // Updates go on as before.
        let count = mesh.vertex_count();
        let v = mesh.insert_delaunay(DVec2::new(500.5, 400.25)).unwrap();
        assert!(mesh.delete_interior_vertex_delaunay(v).unwrap());
        assert!(mesh.check().is_ok());
        assert_eq!(mesh.vertex_count(), count);
        let mut empty = Mesh::new();
        empty.compact_triangles();
        assert!(empty.check().is_ok());
    }

    /// The triangles as position triples, rotated to their smallest point
    /// and sorted: equal for the same mesh under any numbering.
    fn triangles_by_position(mesh: &Mesh) -> Vec<[(u64, u64); 3]> {
        let mut tris: Vec<[(u64, u64); 3]> = mesh
            .triangles()
            .map(|t| {
                let mut p = mesh
                    .triangle_vertices(t)
                    .unwrap()
                    .map(|v| mesh.position(v).unwrap())
                    .map(|p| (p.x.to_bits(), p.y.to_bits()));
                let m = (0..3).min_by_key(|&i| p[i]).unwrap();
                p.rotate_left(m);
                p
            })
            .collect();
        tris.sort_unstable();
        tris
    }

    #[test]
    fn vertex_compaction_renumbers_and_stales_every_old_handle() {
        let mut mesh = scattered_mesh(2000);
        // Freed slots, reused slots (generation 2) and markers.
        let mut removed = Vec::new();
        for i in (0..2000).step_by(5) {
            let v = mesh.vertex(i).unwrap();
            // `false`: a hull vertex, kept.
            if mesh.delete_interior_vertex_delaunay(v).unwrap() {
                removed.push(v);
            }
        }
        let reused = mesh.insert_delaunay(DVec2::new(500.5, 400.25)).unwrap();
        assert_eq!(reused.generation, 2);
        let marked = mesh.vertex(1).unwrap();
        mesh.set_vertex_marker(marked, 7).unwrap();
        let [a, b] = mesh.edge_vertices(mesh.edges().next().unwrap()).unwrap();
        mesh.set_edge_marker(a, b, 9).unwrap();
        let old: Vec<VertexId> = mesh.vertices().collect();
        let old_points: Vec<DVec2> = old.iter().map(|&v| mesh.position(v).unwrap()).collect();
        let before = triangles_by_position(&mesh);

        let renumbered = mesh.compact();
        assert!(mesh.check().is_ok());
        assert_eq!(triangles_by_position(&mesh), before);
        assert_eq!(mesh.vertex_count(), old.len());
        assert_eq!(mesh.verts.len(), old.len());
        for (&v, &p) in old.iter().zip(&old_points) {
            let new = renumbered[v.index()].expect("a live vertex keeps a slot");
            assert_eq!(mesh.position(new).unwrap(), p);
            assert!(
                mesh.validate_vertex(v).is_err(),
                "old handle {v:?} still valid"
            );
        }
        for v in removed {
            if v.index() != reused.index() {
                assert_eq!(renumbered[v.index()], None);
            }
            assert!(mesh.validate_vertex(v).is_err());
        }
        let marked_now = renumbered[marked.index()].unwrap();
        assert_eq!(mesh.vertex_marker(marked_now).unwrap(), 7);
        let (a2, b2) = (
            renumbered[a.index()].unwrap(),
            renumbered[b.index()].unwrap(),
        );
        assert_eq!(mesh.edge_marker(a2, b2), Ok(9));
        // Neighbouring slots hold nearby points: the Hilbert order.
        let mean_gap: f64 = (1..mesh.verts.len())
            .map(|i| mesh.verts[i].pos.distance(mesh.verts[i - 1].pos))
            .sum::<f64>()
            / (mesh.verts.len() - 1) as f64;
        assert!(mean_gap < 100.0, "mean step {mean_gap} along the new order");
        // Updates go on, with the grid of insertion hints rebuilt.
        for i in 0..600 {
            let p = DVec2::new(0.37 + (i * 13 % 1000) as f64, 0.61 + (i * 29 % 990) as f64);
            let v = mesh.insert_delaunay(p).unwrap();
            if i % 2 == 0 {
                assert!(mesh.delete_interior_vertex_delaunay(v).unwrap());
            }
        }
        assert!(mesh.check().is_ok());
        let mut empty = Mesh::new();
        assert!(empty.compact().is_empty());
        assert!(empty.check().is_ok());
    }
}
