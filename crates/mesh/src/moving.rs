//! Moving an interior vertex in place in a constrained Delaunay mesh: the
//! vertex takes its new point, and Lawson's flips from its star restore the
//! property. aCute's relocation moves a Steiner point a little way inside
//! its own link; deleting it and inserting the new point gives the same
//! triangulation (the constrained Delaunay one of the new point set) at
//! several times the cost, as the hole's ears and the new cavity are found
//! from scratch where the star usually needs no flip at all.

use petal_predicates::{check_points, orient2d, DVec2};

use crate::delete::Ring;
use crate::handles::{EdgeRef, VertexId, NONE};
use crate::mesh::Mesh;
use crate::MeshError;

impl Mesh {
    /// See [`Edit::move_interior_vertex_delaunay`](crate::edit::Edit::move_interior_vertex_delaunay).
    pub(crate) fn move_interior_vertex_delaunay(
        &mut self,
        v: VertexId,
        to: DVec2,
    ) -> Result<bool, MeshError> {
        check_points(&[to])?;
        let raw = self.validate_vertex(v)?;
        if !self.delaunay || self.verts[raw as usize].tri == NONE {
            return Ok(false);
        }
        let mut ring = Ring::EMPTY;
        if self.interior_ring(raw, &mut ring).is_none() {
            return Ok(false);
        }
        let n = ring.len;
        let points = &ring.points[..n];
        // Strictly inside the kernel of the link: every triangle of the
        // star stays counter-clockwise, so the star is still a
        // triangulation of the same polygon, and no other vertex can be at
        // `to` (the polygon's interior holds `v` alone).
        let in_kernel = (0..n).all(|i| orient2d(points[i], points[(i + 1) % n], to).is_ccw());
        if !in_kernel {
            return Ok(false);
        }
        self.vert_mut(raw as usize).pos = to;
        // The star's records are not rewritten, but their shapes changed:
        // logged as written, they are among a transaction's `Changes`.
        for &t in &ring.tris[..n] {
            let _ = self.tri_mut(t as usize);
        }
        // Only the star's triangles changed shape, so only their sides (the
        // spokes and the link's edges) can have stopped being locally
        // Delaunay; each flip queues the sides around it.
        let mut stack: Vec<EdgeRef> = Vec::with_capacity(3 * n);
        for &t in &ring.tris[..n] {
            stack.extend((0..3).map(|k| EdgeRef::new(t, k)));
        }
        self.legalize_sides(&mut stack);
        Ok(true)
    }
}
