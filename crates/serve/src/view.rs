//! What the page has drawn, kept on the server, and the deltas that bring
//! the page up to date.
//!
//! The page mirrors the mesh by slot: vertex slot `i` and triangle slot `t`
//! of the mesh are entries `i` and `t` of the page's arrays. After each
//! change the server compares the mesh with this mirror and sends only the
//! entries that differ, so an update on a large mesh costs a few kilobytes
//! (a vertex insertion rewrites some six triangles). Slot indices are the
//! mesh's own, valid until the next change: the page names vertices by
//! them in its requests, and the session's version number tells it when it
//! is behind.

use petal_mesh::{Mesh, TriangleId};
use serde::Serialize;

/// Triangle flag: the side opposite corner `k` is a constraint (bit `k`).
pub const CONSTRAINED_SIDES: u8 = 0b111;
/// Triangle flag: outside the domain (a hole or a PSLG's exterior).
pub const OUTSIDE: u8 = 1 << 3;
/// Triangle flag: breaks the refinement's bounds.
pub const BAD: u8 = 1 << 4;
/// Triangle flag: the side opposite corner `k` is on the hull, with no
/// finite triangle beyond it (bit `5 + k`); the page then draws that edge
/// from this side, and every other edge from one of its two sides.
pub const HULL_SIDES: u8 = 0b111 << 5;

#[derive(Clone, Copy, Debug, PartialEq)]
struct TriangleEntry {
    corners: [u32; 3],
    flags: u8,
}

/// The page's copy of the mesh, by slot.
#[derive(Clone, Debug, Default)]
pub struct View {
    vertices: Vec<Option<[f64; 2]>>,
    triangles: Vec<Option<TriangleEntry>>,
}

/// The changes that bring the page's copy up to date; flat arrays, as the
/// page reads them straight into typed arrays.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Delta {
    /// Whether the page must drop what it has first (a new mesh).
    pub full: bool,
    /// `slot, x, y` for each vertex that is new or moved.
    pub vertices: Vec<f64>,
    /// Vertex slots that are empty now.
    pub vertices_removed: Vec<u32>,
    /// `slot, a, b, c, flags` for each triangle that is new or changed
    /// (corners counter-clockwise, as vertex slots).
    pub triangles: Vec<u32>,
    /// Triangle slots that are empty now.
    pub triangles_removed: Vec<u32>,
}

impl Delta {
    /// Whether nothing changed.
    pub fn is_empty(&self) -> bool {
        !self.full
            && self.vertices.is_empty()
            && self.vertices_removed.is_empty()
            && self.triangles.is_empty()
            && self.triangles_removed.is_empty()
    }
}

impl View {
    /// Everything, for a page that has nothing yet: the view is reset and
    /// filled from `mesh`.
    pub fn full(&mut self, mesh: &Mesh, bad: &dyn Fn(TriangleId) -> bool) -> Delta {
        // From an empty view nothing can be removed.
        *self = View::default();
        Delta {
            full: true,
            ..self.sync(mesh, bad)
        }
    }

    /// Compares the whole mesh with the view (after a change whose extent
    /// is unknown: an undo, refinement steps, a new mesh).
    pub fn sync(&mut self, mesh: &Mesh, bad: &dyn Fn(TriangleId) -> bool) -> Delta {
        let mut delta = Delta::default();
        self.sync_vertices(mesh, &mut delta);
        let mut live = vec![false; self.triangles.len()];
        for t in mesh.triangles() {
            if t.index() >= live.len() {
                live.resize(t.index() + 1, false);
            }
            live[t.index()] = true;
            self.sync_triangle(mesh, t.index(), Some(t), bad, &mut delta);
        }
        for (slot, &alive) in live.iter().enumerate() {
            if !alive {
                self.sync_triangle(mesh, slot, None, bad, &mut delta);
            }
        }
        delta
    }

    /// Compares only the given triangle slots (what a transaction wrote:
    /// [`petal_mesh::Changes`]), and every vertex (a vertex scan is a
    /// tenth of a triangle scan, and deletions free vertex slots that the
    /// transaction's triangle list does not name).
    pub fn sync_changes(
        &mut self,
        mesh: &Mesh,
        changes: &petal_mesh::Changes,
        bad: &dyn Fn(TriangleId) -> bool,
    ) -> Delta {
        let mut delta = Delta::default();
        self.sync_vertices(mesh, &mut delta);
        for &t in &changes.triangles {
            self.sync_triangle(mesh, t.index(), Some(t), bad, &mut delta);
        }
        for &slot in &changes.vacated {
            self.sync_triangle(mesh, slot, None, bad, &mut delta);
        }
        delta
    }

    fn sync_vertices(&mut self, mesh: &Mesh, delta: &mut Delta) {
        let slots = mesh.vertex_slots();
        if self.vertices.len() < slots {
            self.vertices.resize(slots, None);
        }
        for (slot, entry) in self.vertices.iter_mut().enumerate() {
            let now = mesh
                .vertex(slot)
                .and_then(|v| mesh.position(v).ok())
                .map(|p| [p.x, p.y]);
            if now == *entry {
                continue;
            }
            match now {
                Some([x, y]) => delta.vertices.extend([slot as f64, x, y]),
                None => delta.vertices_removed.push(slot as u32),
            }
            *entry = now;
        }
        while self.vertices.last() == Some(&None) {
            self.vertices.pop();
        }
    }

    fn sync_triangle(
        &mut self,
        mesh: &Mesh,
        slot: usize,
        t: Option<TriangleId>,
        bad: &dyn Fn(TriangleId) -> bool,
        delta: &mut Delta,
    ) {
        let now = t.and_then(|t| entry(mesh, t, bad));
        if self.triangles.len() <= slot {
            if now.is_none() {
                return;
            }
            self.triangles.resize(slot + 1, None);
        }
        if self.triangles[slot] == now {
            return;
        }
        match now {
            Some(e) => delta.triangles.extend([
                slot as u32,
                e.corners[0],
                e.corners[1],
                e.corners[2],
                u32::from(e.flags),
            ]),
            None => delta.triangles_removed.push(slot as u32),
        }
        self.triangles[slot] = now;
    }

    /// The vertex slots the view holds.
    pub fn vertex_count(&self) -> usize {
        self.vertices.iter().flatten().count()
    }

    /// The triangles the view holds.
    pub fn triangle_count(&self) -> usize {
        self.triangles.iter().flatten().count()
    }
}

fn entry(mesh: &Mesh, t: TriangleId, bad: &dyn Fn(TriangleId) -> bool) -> Option<TriangleEntry> {
    let corners = mesh.triangle_vertices(t).ok()?;
    let mut flags = 0u8;
    for k in 0..3 {
        let constrained = mesh
            .edge_of(t, k)
            .and_then(|e| mesh.is_constrained(e))
            .unwrap_or(false);
        if constrained {
            flags |= 1 << k;
        }
        let hull = mesh
            .edge_of(t, k)
            .and_then(|e| mesh.twin(e))
            .is_ok_and(|twin| twin.is_none());
        if hull {
            flags |= 1 << (5 + k);
        }
    }
    if mesh.triangle_region(t).ok()? == Mesh::OUTSIDE_REGION {
        flags |= OUTSIDE;
    } else if bad(t) {
        flags |= BAD;
    }
    Some(TriangleEntry {
        corners: corners.map(|v| v.index() as u32),
        flags,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use petal_mesh::DVec2;
    use petal_update::{Mode, Update};

    /// The page's side: a delta applied to a copy by slot.
    #[derive(Default)]
    struct Page {
        vertices: std::collections::BTreeMap<u32, [f64; 2]>,
        triangles: std::collections::BTreeMap<u32, [u32; 4]>,
    }

    impl Page {
        fn apply(&mut self, d: &Delta) {
            if d.full {
                *self = Page::default();
            }
            for &s in &d.vertices_removed {
                assert!(
                    self.vertices.remove(&s).is_some(),
                    "removed vertex {s} unknown"
                );
            }
            for c in d.vertices.chunks(3) {
                self.vertices.insert(c[0] as u32, [c[1], c[2]]);
            }
            for &s in &d.triangles_removed {
                assert!(
                    self.triangles.remove(&s).is_some(),
                    "removed triangle {s} unknown"
                );
            }
            for c in d.triangles.chunks(5) {
                self.triangles.insert(c[0], [c[1], c[2], c[3], c[4]]);
            }
        }

        fn matches(&self, mesh: &Mesh) {
            let tris: std::collections::BTreeMap<u32, [u32; 4]> = mesh
                .triangles()
                .map(|t| {
                    let e = entry(mesh, t, &|_| false).unwrap();
                    let [a, b, c] = e.corners;
                    (t.index() as u32, [a, b, c, u32::from(e.flags)])
                })
                .collect();
            assert_eq!(self.triangles, tris);
            let verts: std::collections::BTreeMap<u32, [f64; 2]> = mesh
                .vertices()
                .map(|v| {
                    let p = mesh.position(v).unwrap();
                    (v.index() as u32, [p.x, p.y])
                })
                .collect();
            assert_eq!(self.vertices, verts);
        }
    }

    #[test]
    fn deltas_of_updates_keep_a_page_equal_to_the_mesh() {
        let pts: Vec<DVec2> = (0..25)
            .map(|i| DVec2::new((i % 5) as f64, (i / 5) as f64))
            .collect();
        let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
        let mut view = View::default();
        let mut page = Page::default();
        page.apply(&view.full(&mesh, &|_| false));
        page.matches(&mesh);
        let mut inserted = Vec::new();
        for i in 0..40 {
            let p = DVec2::new(0.1 + (i as f64 * 0.37) % 3.9, 0.2 + (i as f64 * 0.61) % 3.7);
            let noted = mesh.atomically_noting(|m| m.insert_vertex(p, Mode::Delaunay));
            let (v, changes) = noted.unwrap();
            inserted.push(v);
            let d = view.sync_changes(&mesh, &changes, &|_| false);
            assert!(
                d.triangles.len() <= 5 * 40,
                "a delta of {} numbers",
                d.triangles.len()
            );
            page.apply(&d);
            page.matches(&mesh);
        }
        for v in inserted.into_iter().step_by(3) {
            let (_, changes) = mesh
                .atomically_noting(|m| m.delete_vertex(v, Mode::Any))
                .unwrap();
            page.apply(&view.sync_changes(&mesh, &changes, &|_| false));
            page.matches(&mesh);
        }
        // A whole comparison after all that finds nothing left to send.
        assert!(view.sync(&mesh, &|_| false).is_empty());
        mesh.check().unwrap();
    }

    /// Found by the serve fuzzer: a deletion that leaves no triangle (the
    /// rest collinear) rewrites the arenas whole and shrinks them; the
    /// delta must still remove every triangle the page had.
    #[test]
    fn a_mesh_that_collapses_to_a_chain_leaves_the_page_no_triangle() {
        let pts = [
            DVec2::ZERO,
            DVec2::X,
            DVec2::new(2.0, 0.0),
            DVec2::new(1.0, 1.0),
        ];
        let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
        let mut view = View::default();
        let mut page = Page::default();
        page.apply(&view.full(&mesh, &|_| false));
        let apex = mesh.vertex(3).unwrap();
        let ((), changes) = mesh
            .atomically_noting(|m| m.delete_vertex(apex, Mode::Any))
            .unwrap();
        assert_eq!(mesh.triangle_count(), 0);
        page.apply(&view.sync_changes(&mesh, &changes, &|_| false));
        page.matches(&mesh);
        assert!(page.triangles.is_empty());
    }

    #[test]
    fn a_full_delta_replaces_a_bigger_mesh() {
        let big: Vec<DVec2> = (0..100)
            .map(|i| DVec2::new((i % 10) as f64, (i / 10) as f64))
            .collect();
        let small = [DVec2::ZERO, DVec2::X, DVec2::Y];
        let mut view = View::default();
        let mut page = Page::default();
        page.apply(&view.full(&Mesh::delaunay(&big).unwrap().mesh, &|_| false));
        let mesh = Mesh::delaunay(&small).unwrap().mesh;
        page.apply(&view.full(&mesh, &|_| false));
        page.matches(&mesh);
        assert_eq!((view.vertex_count(), view.triangle_count()), (3, 1));
    }
}
