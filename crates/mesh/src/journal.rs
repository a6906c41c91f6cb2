//! Transactions: an update that fails half-way leaves the mesh exactly as it
//! was.
//!
//! ```text
//! +--------------------------------------------------------------------+
//! | Every write to the mesh's records goes through the methods of this |
//! | module: the arenas are `Arena`s, which read like slices but have   |
//! | no `IndexMut`, so a write that skips the journal does not compile. |
//! | Inside `Mesh::atomically` each write first logs the record it      |
//! | overwrites (an undo log, Triangle's and databases' old answer); a  |
//! | failure replays the log backwards to the state at the start.       |
//! | Outside a transaction nothing is logged and a write costs one      |
//! | predictable branch.                                                |
//! |                                                                    |
//! | Transactions nest: an inner one that fails undoes its own part and |
//! | the outer one may go on (a segment insertion that meets a          |
//! | constraint, whose caller then splits it).                          |
//! |                                                                    |
//! | Slots appended inside a transaction are not logged when written:   |
//! | undoing the append drops them. Whole-arena rewrites (a mesh that   |
//! | collapses to a collinear chain) log a copy of everything.          |
//! +--------------------------------------------------------------------+
//! ```

use crate::arena::{Savepoint, Scalars, Undo, Whole};
use crate::handles::{TriangleId, VertexId};
use crate::mesh::Mesh;
use crate::records::{Tri, Vertex, STATE_MARK};

impl Mesh {
    /// Runs `f` as one transaction: if it returns `Err`, every change it
    /// made to the mesh is undone, so the mesh is exactly (`==`) as it was
    /// before the call, and the error is passed on. Transactions nest.
    ///
    /// The updates of `petal-update` run in one each, so that an internal
    /// failure half-way through a compound update (a crossing split, a
    /// closed edge) changes nothing; a caller can group several updates
    /// into one all-or-nothing step the same way. The undo log costs one
    /// record copy per write while a transaction is open, and nothing
    /// otherwise.
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2, MeshError};
    /// let mut mesh = Mesh::delaunay(&[DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap().mesh;
    /// let before = mesh.clone();
    /// let result: Result<(), MeshError> = mesh.atomically(|m| {
    ///     m.insert_delaunay(DVec2::new(0.25, 0.25))?;
    ///     m.insert_delaunay(DVec2::new(0.25, 0.25))?; // a duplicate: fails
    ///     Ok(())
    /// });
    /// assert!(result.is_err());
    /// assert_eq!(mesh, before);
    /// ```
    pub fn atomically<T, E>(&mut self, f: impl FnOnce(&mut Mesh) -> Result<T, E>) -> Result<T, E> {
        self.begin();
        match f(self) {
            Ok(v) => {
                self.commit();
                Ok(v)
            }
            Err(e) => {
                self.rollback();
                Err(e)
            }
        }
    }

    /// [`Mesh::atomically`], also returning what `f` changed: the live
    /// finite triangles it wrote or made, and the vertices it made. For a
    /// caller that keeps something over the mesh up to date at the cost of
    /// the change (quality refinement repairs exactly these triangles).
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2, MeshError};
    /// let pts = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)].map(|(x, y)| DVec2::new(x, y));
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let (v, changes) = mesh
    ///     .atomically_noting(|m| m.insert_delaunay(DVec2::new(1.0, 1.0)))
    ///     .unwrap();
    /// assert_eq!(changes.new_vertices, vec![v]);
    /// // The new vertex's star, and what its flips changed.
    /// assert!(changes.triangles.len() >= 3);
    /// assert!(changes.triangles.iter().all(|&t| mesh.triangle_vertices(t).is_ok()));
    /// # Ok::<(), MeshError>(())
    /// ```
    pub fn atomically_noting<T, E>(
        &mut self,
        f: impl FnOnce(&mut Mesh) -> Result<T, E>,
    ) -> Result<(T, Changes), E> {
        self.begin();
        let (log_start, tris_before, verts_before) =
            (self.journal.log.len(), self.tris.len(), self.verts.len());
        let value = match f(self) {
            Ok(v) => v,
            Err(e) => {
                self.rollback();
                return Err(e);
            }
        };
        let entries = &self.journal.log[log_start..];
        let mut tris: Vec<u32> =
            Vec::with_capacity(self.tris.len().saturating_sub(tris_before) + entries.len());
        tris.extend(tris_before as u32..self.tris.len() as u32);
        let mut verts: Vec<u32> = (verts_before as u32..self.verts.len() as u32).collect();
        let mut whole = false;
        for entry in entries {
            match *entry {
                Undo::Tri(t, _) | Undo::FreeTriPop(t) => tris.push(t),
                Undo::FreeVertPop(v) => verts.push(v),
                Undo::Whole(_) => whole = true,
                _ => {}
            }
        }
        self.commit();
        if whole {
            // Every slot there was or is: a rewrite may also shrink the
            // arena (a mesh that collapses to a chain has no triangles).
            tris = (0..self.tris.len().max(tris_before) as u32).collect();
        } else {
            // One entry per slot by the mark bit (clear between operations,
            // set and cleared here unjournaled), so that the sort below
            // orders a few dozen slots, not every write: a relocation's
            // deletion and insertion write each record several times.
            let arena = self.tris.unjournaled();
            tris.retain(|&t| match arena.get_mut(t as usize) {
                Some(tri) if tri.state & STATE_MARK != 0 => false,
                Some(tri) => {
                    tri.state |= STATE_MARK;
                    true
                }
                None => true,
            });
            for &t in &tris {
                if let Some(tri) = arena.get_mut(t as usize) {
                    tri.state &= !STATE_MARK;
                }
            }
        }
        tris.sort_unstable();
        tris.dedup();
        verts.sort_unstable();
        verts.dedup();
        let (finite, vacated): (Vec<u32>, Vec<u32>) = tris.into_iter().partition(|&t| {
            self.tris
                .get(t as usize)
                .is_some_and(|tri| tri.is_live() && !tri.is_ghost())
        });
        let changes = Changes {
            triangles: finite.into_iter().map(TriangleId).collect(),
            vacated: vacated.into_iter().map(|t| t as usize).collect(),
            new_vertices: verts
                .into_iter()
                .filter(|&v| self.verts[v as usize].generation % 2 == 0)
                .map(|v| self.vid(v))
                .collect(),
        };
        Ok((value, changes))
    }

    fn begin(&mut self) {
        let level = Savepoint {
            log_len: self.journal.log.len(),
            tris_len: self.tris.len(),
            verts_len: self.verts.len(),
            scalars: Scalars {
                ghost_tri: self.ghost_tri,
                live_tris: self.live_tris,
                live_verts: self.live_verts,
                hull_len: self.hull_len,
                delaunay: self.delaunay,
                fresh_generation: self.fresh_generation,
                chain: self.chain.clone(),
            },
        };
        self.journal.tris_floor = level.tris_len;
        self.journal.verts_floor = level.verts_len;
        self.journal.levels.push(level);
        self.journal.recording = true;
    }

    fn commit(&mut self) {
        self.journal.levels.pop();
        match self.journal.levels.last() {
            Some(outer) => {
                self.journal.tris_floor = outer.tris_len;
                self.journal.verts_floor = outer.verts_len;
            }
            None => self.journal.end_outermost(),
        }
    }

    fn rollback(&mut self) {
        // `atomically` pairs every rollback with its begin.
        let Some(level) = self.journal.levels.pop() else {
            return;
        };
        while self.journal.log.len() > level.log_len {
            let Some(entry) = self.journal.log.pop() else {
                break;
            };
            match entry {
                Undo::Tri(t, tri) => self.tris.unjournaled()[t as usize] = tri,
                Undo::TriPush => {
                    self.tris.unjournaled().pop();
                }
                Undo::Vert(v, vert) => self.verts.unjournaled()[v as usize] = vert,
                Undo::VertPush => {
                    self.verts.unjournaled().pop();
                }
                Undo::FreeTriPop(t) => self.free_tris.unjournaled().push(t),
                Undo::FreeTriPush => {
                    self.free_tris.unjournaled().pop();
                }
                Undo::FreeVertPop(v) => self.free_verts.unjournaled().push(v),
                Undo::FreeVertPush => {
                    self.free_verts.unjournaled().pop();
                }
                Undo::Marker(key, old) => match old {
                    Some(m) => {
                        self.edge_markers.unjournaled().insert(key, m);
                    }
                    None => {
                        self.edge_markers.unjournaled().remove(&key);
                    }
                },
                Undo::Whole(whole) => {
                    let w = *whole;
                    *self.tris.unjournaled() = w.tris;
                    *self.verts.unjournaled() = w.verts;
                    *self.free_tris.unjournaled() = w.free_tris;
                    *self.free_verts.unjournaled() = w.free_verts;
                    *self.edge_markers.unjournaled() = w.markers;
                }
            }
        }
        debug_assert_eq!(self.tris.len(), level.tris_len);
        debug_assert_eq!(self.verts.len(), level.verts_len);
        let s = level.scalars;
        self.ghost_tri = s.ghost_tri;
        self.live_tris = s.live_tris;
        self.live_verts = s.live_verts;
        self.hull_len = s.hull_len;
        self.delaunay = s.delaunay;
        self.fresh_generation = s.fresh_generation;
        self.chain = s.chain;
        match self.journal.levels.last() {
            Some(outer) => {
                self.journal.tris_floor = outer.tris_len;
                self.journal.verts_floor = outer.verts_len;
            }
            None => self.journal.end_outermost(),
        }
        // Caches that may name what was undone. The hint grid is kept: its
        // cells are checked when read (a freed or popped slot gives the
        // walk hint instead), so a stale cell is only a worse start, and
        // rebuilding it after every refused move cost a refinement with
        // relocation a tenth of its instructions (lakes q20).
        self.walk_hint.set(self.ghost_tri);
        self.hint_grid.explicit = false;
    }

    // ---- journaled writes ------------------------------------------------

    /// The triangle record `t`, to write.
    #[inline(always)]
    pub(crate) fn tri_mut(&mut self, t: usize) -> &mut Tri {
        if self.journal.recording {
            self.log_tri(t);
        }
        &mut self.tris.unjournaled()[t]
    }

    #[cold]
    #[inline(never)]
    fn log_tri(&mut self, t: usize) {
        if t < self.journal.tris_floor {
            self.journal.log.push(Undo::Tri(t as u32, self.tris[t]));
        }
    }

    /// Appends a triangle record; returns its slot.
    #[inline]
    pub(crate) fn push_tri(&mut self, tri: Tri) -> u32 {
        if self.journal.recording {
            self.log(Undo::TriPush);
        }
        self.tris.unjournaled().push(tri);
        (self.tris.len() - 1) as u32
    }

    /// The vertex record `v`, to write.
    #[inline(always)]
    pub(crate) fn vert_mut(&mut self, v: usize) -> &mut Vertex {
        if self.journal.recording {
            self.log_vert(v);
        }
        &mut self.verts.unjournaled()[v]
    }

    #[cold]
    #[inline(never)]
    fn log_vert(&mut self, v: usize) {
        if v < self.journal.verts_floor {
            self.journal.log.push(Undo::Vert(v as u32, self.verts[v]));
        }
    }

    #[cold]
    #[inline(never)]
    fn log(&mut self, entry: Undo) {
        self.journal.log.push(entry);
    }

    /// Appends a vertex record; returns its slot.
    #[inline]
    pub(crate) fn push_vert(&mut self, vert: Vertex) -> u32 {
        if self.journal.recording {
            self.log(Undo::VertPush);
        }
        self.verts.unjournaled().push(vert);
        (self.verts.len() - 1) as u32
    }

    #[inline]
    pub(crate) fn pop_free_tri(&mut self) -> Option<u32> {
        let t = self.free_tris.unjournaled().pop()?;
        if self.journal.recording {
            self.log(Undo::FreeTriPop(t));
        }
        Some(t)
    }

    #[inline]
    pub(crate) fn push_free_tri(&mut self, t: u32) {
        if self.journal.recording {
            self.log(Undo::FreeTriPush);
        }
        self.free_tris.unjournaled().push(t);
    }

    #[inline]
    pub(crate) fn pop_free_vert(&mut self) -> Option<u32> {
        let v = self.free_verts.unjournaled().pop()?;
        if self.journal.recording {
            self.log(Undo::FreeVertPop(v));
        }
        Some(v)
    }

    #[inline]
    pub(crate) fn push_free_vert(&mut self, v: u32) {
        if self.journal.recording {
            self.log(Undo::FreeVertPush);
        }
        self.free_verts.unjournaled().push(v);
    }

    /// Sets (`Some`) or clears (`None`) the marker stored for a sorted
    /// vertex pair; returns the marker it replaces.
    pub(crate) fn put_marker(&mut self, key: (u32, u32), marker: Option<i32>) -> Option<i32> {
        let old = match marker {
            Some(m) => self.edge_markers.unjournaled().insert(key, m),
            None => self.edge_markers.unjournaled().remove(&key),
        };
        if marker.is_some() && !self.edge_markers.may_be_loose() {
            let constrained = self
                .raw_find_edge(key.0, key.1)
                .is_some_and(|e| self.is_constraint_side(e));
            self.edge_markers.note_edge(constrained, || key);
        }
        if self.journal.active() && old != marker {
            self.journal.log.push(Undo::Marker(key, old));
        }
        old
    }

    /// Before a write that rewrites whole arenas: inside a transaction, a
    /// copy of them, to restore on failure.
    pub(crate) fn log_whole(&mut self) {
        if self.journal.active() {
            let whole = Whole {
                tris: self.tris.unjournaled().clone(),
                verts: self.verts.unjournaled().clone(),
                free_tris: self.free_tris.unjournaled().clone(),
                free_verts: self.free_verts.unjournaled().clone(),
                markers: self.edge_markers.unjournaled().clone(),
            };
            self.journal.log.push(Undo::Whole(Box::new(whole)));
            // Appends after a whole copy are restored by it: log nothing
            // more per record until this level ends.
            self.journal.tris_floor = 0;
            self.journal.verts_floor = 0;
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::{Mesh, MeshError};
    use petal_predicates::DVec2;

    fn grid() -> Mesh {
        let pts: Vec<DVec2> = (0..25)
            .map(|i| DVec2::new((i % 5) as f64, (i / 5) as f64))
            .collect();
        Mesh::delaunay(&pts).unwrap().mesh
    }

    #[test]
    fn an_inner_failure_undoes_only_its_own_part() {
        let mut mesh = grid();
        let before = mesh.clone();
        let outer: Result<(), MeshError> = mesh.atomically(|m| {
            m.insert_delaunay(DVec2::new(0.5, 0.5))?;
            let after_first = m.clone();
            let inner: Result<(), MeshError> = m.atomically(|m| {
                m.insert_delaunay(DVec2::new(1.5, 1.5))?;
                m.insert_delaunay(DVec2::new(7.0, 7.0))?;
                m.insert_delaunay(DVec2::new(1.5, 1.5))?; // duplicate
                Ok(())
            });
            assert!(inner.is_err());
            assert_eq!(*m, after_first);
            m.insert_delaunay(DVec2::new(2.5, 2.5))?;
            Ok(())
        });
        assert!(outer.is_ok());
        assert_ne!(mesh, before);
        assert_eq!(mesh.vertex_count(), 27);
        assert!(mesh.check().is_ok());
    }

    #[test]
    fn an_outer_failure_undoes_committed_inner_parts() {
        let mut mesh = grid();
        let a = mesh.vertex(0).unwrap();
        let b = mesh.vertex(6).unwrap();
        mesh.set_constrained(a, b, true).unwrap();
        mesh.set_edge_marker(a, b, 7).unwrap();
        let before = mesh.clone();
        let outer: Result<(), MeshError> = mesh.atomically(|m| {
            m.atomically(|m| {
                m.insert_delaunay(DVec2::new(-3.0, 2.0))?;
                m.set_edge_marker(a, b, 0)?;
                m.compact();
                Ok::<(), MeshError>(())
            })?;
            m.insert_delaunay(DVec2::new(9.0, -1.0))?;
            Err(MeshError::NotDelaunay)
        });
        assert!(outer.is_err());
        assert_eq!(mesh, before);
        assert_eq!(mesh.edge_marker(a, b), Ok(7));
        assert!(mesh.check().is_ok());
        // Still usable afterwards, outside any transaction.
        mesh.insert_delaunay(DVec2::new(0.25, 3.5)).unwrap();
        assert!(mesh.check().is_ok());
    }
}

/// What a transaction changed ([`Mesh::atomically_noting`]).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Changes {
    /// The live finite triangles it wrote or made (valid until the next
    /// change of the mesh).
    pub triangles: Vec<TriangleId>,
    /// The live vertices it made.
    pub new_vertices: Vec<VertexId>,
    /// The slot indices of the triangles it wrote that are no longer
    /// finite triangles (freed, or turned into ghosts): with
    /// [`Changes::triangles`], every slot whose finite triangle changed, for
    /// a caller that mirrors the mesh (the interactive page sends exactly
    /// these).
    pub vacated: Vec<usize>,
}
