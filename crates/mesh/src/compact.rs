//! Renumbering the triangle arena so that triangles near each other in the
//! plane are near each other in memory.

use crate::handles::{GHOST, NONE};
use crate::mesh::{Mesh, Tri};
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
        let keys = hilbert_keys(&centres);
        let mut order: Vec<u64> = live
            .iter()
            .zip(&keys)
            .map(|(&t, &k)| (u64::from(k) << 32) | u64::from(t))
            .collect();
        order.sort_unstable();
        let mut new_id = vec![NONE; self.tris.len()];
        for (i, &o) in order.iter().enumerate() {
            new_id[(o & 0xFFFF_FFFF) as usize] = i as u32;
        }
        let old = std::mem::take(&mut self.tris);
        self.tris = order
            .iter()
            .map(|&o| {
                let tri = old[(o & 0xFFFF_FFFF) as usize];
                Tri {
                    n: tri.n.map(|r| 3 * new_id[(r / 3) as usize] + r % 3),
                    ..tri
                }
            })
            .collect();
        self.free_tris.clear();
        for v in self.verts.iter_mut() {
            if v.tri != NONE {
                v.tri = new_id[v.tri as usize];
            }
        }
        if self.ghost_tri != NONE {
            self.ghost_tri = new_id[self.ghost_tri as usize];
        }
        self.walk_hint.set(self.ghost_tri);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compaction_keeps_the_mesh_and_its_updates() {
        let pts: Vec<DVec2> = (0..3000)
            .map(|i| DVec2::new(((i * 7919) % 1009) as f64, ((i * 104_729) % 997) as f64))
            .collect();
        let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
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
}
