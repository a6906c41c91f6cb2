//! Local re-refinement after an update: the triangles an update changed
//! are queued again, and refinement runs from them; the rest of the mesh
//! is not looked at, so the cost follows the change, not the mesh (no
//! other refiner does this: Triangle, CGAL and spade refine a mesh whole).

use petal_mesh::{Mesh, MeshError, TriangleId, VertexId};

use crate::{RefineError, Refiner, Role};

impl Refiner {
    /// Applies `update` to the refined mesh as one transaction (an error
    /// leaves the mesh exactly as it was, and is returned), and remembers
    /// the triangles it changed for [`Refiner::repair`]. Vertices the
    /// update makes are input vertices from then on (never moved, kept by
    /// every later step), and so are the ends of the constraints it adds.
    ///
    /// The update must keep the mesh constrained Delaunay (the
    /// `Mode::Delaunay` forms of `petal_update::Update`); `repair` refuses
    /// a mesh that is not.
    ///
    /// ```
    /// use petal_mesh::{DVec2, Mesh};
    /// use petal_refine::{Options, Refiner};
    /// use petal_update::{Mode, Update};
    /// let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| DVec2::new(x, y));
    /// let mesh = Mesh::delaunay(&square).unwrap().mesh;
    /// let options = Options { min_angle: Some(30.0), max_area: Some(0.01), ..Options::default() };
    /// let mut refiner = Refiner::new(mesh, options).unwrap();
    /// refiner.run().unwrap();
    /// // A survey point arrives: insert it, then restore the bounds around it.
    /// refiner.edit(|m| m.insert_vertex(DVec2::new(0.3001, 0.7002), Mode::Delaunay)).unwrap();
    /// refiner.repair().unwrap();
    /// let report = refiner.report();
    /// assert_eq!(report.still_bad, 0);
    /// assert!(report.min_angle >= 30.0);
    /// ```
    pub fn edit<T, E>(&mut self, update: impl FnOnce(&mut Mesh) -> Result<T, E>) -> Result<T, E> {
        let (value, changes) = self.mesh.atomically_noting(update)?;
        for &v in &changes.new_vertices {
            self.set_role(v, Role::Input);
        }
        for &t in &changes.triangles {
            let Ok(corners) = self.mesh.triangle_vertices(t) else {
                continue;
            };
            // The ends of a constraint the update added through a free
            // vertex: that vertex is now an input vertex of a segment.
            for k in 0..3 {
                let constrained = self
                    .mesh
                    .edge_of(t, k)
                    .and_then(|e| self.mesh.is_constrained(e))
                    .unwrap_or(false);
                if constrained {
                    for v in [corners[(k + 1) % 3], corners[(k + 2) % 3]] {
                        if self.role(v) == Role::Free {
                            self.set_role(v, Role::Input);
                        }
                    }
                }
            }
            self.pending.push(corners);
        }
        // Vertex slots may have been freed and reused: queue entries are
        // checked for badness again when popped.
        self.slots_reused = true;
        Ok(value)
    }

    /// Restores the bounds after [`Refiner::edit`]: the triangles the edits
    /// changed (and their subsegments) are queued, and refinement runs
    /// until nothing is bad, spreading only as far as its Steiner points
    /// disturb. Returns the Steiner points it added. [`Refiner::report`]
    /// then measures the whole mesh again, if wanted. The closing sweep of
    /// unneeded points (see [`Options::relocate`](crate::Options::relocate))
    /// belongs to a whole run: a repair ends it and does not sweep.
    ///
    /// # Errors
    /// [`RefineError::NotDelaunay`] if an edit left the mesh not
    /// constrained Delaunay; otherwise as [`Refiner::run`].
    pub fn repair(&mut self) -> Result<usize, RefineError> {
        if !self.mesh.is_delaunay() && self.mesh.triangle_count() > 0 {
            return Err(RefineError::NotDelaunay);
        }
        // No closing sweep in a repair (nor after it): the sweep visits
        // every vertex, and a repair's cost follows the change.
        self.sweep = crate::removal::Sweep::Done;
        let before = self.steiner;
        for corners in std::mem::take(&mut self.pending) {
            if let Some(t) = find_triangle(&self.mesh, corners)? {
                self.consider_with_subsegments(t)?;
            }
        }
        while self.step()?.is_some() {}
        Ok(self.steiner - before)
    }
}

/// The triangle with these corners, if it is still there.
pub(crate) fn find_triangle(
    mesh: &Mesh,
    corners: [VertexId; 3],
) -> Result<Option<TriangleId>, MeshError> {
    if corners.iter().any(|&v| !mesh.contains(v)) {
        return Ok(None);
    }
    let Some(e) = mesh.find_edge(corners[0], corners[1])? else {
        return Ok(None);
    };
    for side in [Some(e), mesh.twin(e)?].into_iter().flatten() {
        let t = side.triangle();
        let mut have = mesh.triangle_vertices(t)?;
        let mut want = corners;
        have.sort();
        want.sort();
        if have == want {
            return Ok(Some(t));
        }
    }
    Ok(None)
}
