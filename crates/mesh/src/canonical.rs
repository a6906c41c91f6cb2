//! A text form of a mesh that does not depend on arena order, for snapshots
//! and for comparing meshes built in different ways.

use std::fmt::Write;

use crate::mesh::Mesh;

impl Mesh {
    /// The mesh as text: `vertices N`, one `index x y` line each (shortest
    /// round-trip decimal), then `triangles M`, each triangle rotated to start
    /// at its smallest vertex index, the list sorted, followed by `region R`
    /// or `outside` when its region is not 0. Two meshes with the same
    /// vertices and triangles give the same text, however they were built.
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2};
    /// let m = Mesh::delaunay(&[DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0)]).unwrap().mesh;
    /// assert_eq!(m.canonical_text(), "vertices 3\n0 0 0\n1 1 0\n2 0 1\ntriangles 1\n0 1 2\n");
    /// ```
    pub fn canonical_text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "vertices {}", self.vertex_count());
        for v in self.vertices() {
            let p = self.pos(v.index);
            let _ = writeln!(s, "{} {} {}", v.index(), p.x, p.y);
        }
        let tris = self.canonical_triangles();
        let _ = writeln!(s, "triangles {}", tris.len());
        // Regions only where a mesh has them, so plain meshes read as before.
        let mut region: std::collections::HashMap<[usize; 3], u32> = Default::default();
        for t in self.triangles() {
            let tri = &self.tris[t.index()];
            if tri.region != 0 {
                let mut v = tri.v.map(|x| x as usize);
                let m = (0..3).min_by_key(|&i| v[i]).unwrap_or(0);
                v.rotate_left(m);
                region.insert(v, tri.region);
            }
        }
        for t in tris {
            let [a, b, c] = t;
            match region.get(&t) {
                Some(&Mesh::OUTSIDE_REGION) => {
                    let _ = writeln!(s, "{a} {b} {c} outside");
                }
                Some(r) => {
                    let _ = writeln!(s, "{a} {b} {c} region {r}");
                }
                None => {
                    let _ = writeln!(s, "{a} {b} {c}");
                }
            }
        }
        s
    }

    /// The finite triangles as vertex-index triples, each rotated to start at
    /// its smallest index (orientation kept), sorted.
    pub fn canonical_triangles(&self) -> Vec<[usize; 3]> {
        let mut tris: Vec<[usize; 3]> = self
            .triangles()
            .map(|t| {
                let mut v = self.tris[t.index()].v.map(|x| x as usize);
                let m = (0..3).min_by_key(|&i| v[i]).unwrap_or(0);
                v.rotate_left(m);
                v
            })
            .collect();
        tris.sort_unstable();
        tris
    }
}
