//! The navigation algebra: Triangle's mesh manipulation primitives on
//! [`EdgeRef`] (see its table), the links between sides, the ring round a
//! vertex, and the allocation of records. The one module besides
//! `records.rs` and `handles.rs` that knows how a side is stored.

use petal_predicates::DVec2;

use crate::handles::{EdgeRef, TriangleId, GHOST, NONE};
use crate::mesh::Mesh;
use crate::records::{Tri, Vertex, EDGE_CONSTRAINED, RETIRED_GENERATION, STATE_LIVE};

impl Mesh {
    // ---- the navigation algebra (see the table on `EdgeRef`) ------------

    /// The record of the triangle a side belongs to.
    #[inline(always)]
    pub(crate) fn rec(&self, e: EdgeRef) -> &Tri {
        &self.tris[e.tri() as usize]
    }

    /// `sym(abc) -> ba*`: the same edge seen from the triangle across it
    /// (a ghost across a hull edge).
    #[inline(always)]
    pub(crate) fn sym(&self, e: EdgeRef) -> EdgeRef {
        self.rec(e).n[e.k()]
    }

    /// `org(abc) = a`.
    #[inline(always)]
    pub(crate) fn org(&self, e: EdgeRef) -> u32 {
        self.rec(e).org(e.k())
    }

    /// `dest(abc) = b`.
    #[inline(always)]
    pub(crate) fn dest(&self, e: EdgeRef) -> u32 {
        self.rec(e).dest(e.k())
    }

    /// `apex(abc) = c`.
    #[inline(always)]
    pub(crate) fn apex(&self, e: EdgeRef) -> u32 {
        self.rec(e).v[e.k()]
    }

    /// `onext(abc) -> ac*`: the next edge counter-clockwise around the
    /// origin.
    #[inline(always)]
    #[allow(dead_code)] // the hot loops use their expansions; refinement navigates with them
    pub(crate) fn onext(&self, e: EdgeRef) -> EdgeRef {
        self.sym(e.lprev())
    }

    /// `oprev(abc) -> a*b`: the next edge clockwise around the origin.
    #[inline(always)]
    #[allow(dead_code)] // the hot loops use their expansions; refinement navigates with them
    pub(crate) fn oprev(&self, e: EdgeRef) -> EdgeRef {
        self.sym(e).lnext()
    }

    /// The edge flags of a side (the same on both sides of an edge).
    #[inline(always)]
    pub(crate) fn side_flags(&self, e: EdgeRef) -> u8 {
        self.rec(e).flags[e.k()]
    }

    /// Whether the side is a constraint.
    #[inline(always)]
    pub(crate) fn is_constraint_side(&self, e: EdgeRef) -> bool {
        self.side_flags(e) & EDGE_CONSTRAINED != 0
    }

    /// Whether the side's triangle is a ghost.
    #[inline(always)]
    pub(crate) fn is_ghost_side(&self, e: EdgeRef) -> bool {
        self.rec(e).is_ghost()
    }

    /// Sets the flags of an edge on both of its sides: the one function
    /// that keeps the two copies equal.
    #[inline(always)]
    pub(crate) fn set_edge_flags(&mut self, e: EdgeRef, flags: u8) {
        let tris = &self.tris;
        self.edge_markers
            .note_edge(flags & EDGE_CONSTRAINED != 0, || {
                let tri = &tris[e.tri() as usize];
                crate::records::edge_key(tri.org(e.k()), tri.dest(e.k()))
            });
        let s = self.sym(e);
        self.tri_mut(e.tri() as usize).flags[e.k()] = flags;
        self.tri_mut(s.tri() as usize).flags[s.k()] = flags;
    }

    /// Marks an edge as a constraint on both sides, or clears the mark.
    #[inline(always)]
    pub(crate) fn set_constraint_flag(&mut self, e: EdgeRef, constrained: bool) {
        let flags = self.side_flags(e);
        let flags = if constrained {
            flags | EDGE_CONSTRAINED
        } else {
            flags & !EDGE_CONSTRAINED
        };
        self.set_edge_flags(e, flags);
    }

    /// The ghost side of a ghost triangle: the hull edge `b -> a` seen from
    /// outside (its `sym` is the hull edge `a -> b`, counter-clockwise
    /// around the mesh); `None` for a finite triangle.
    #[inline(always)]
    pub(crate) fn ghost_side(&self, t: u32) -> Option<EdgeRef> {
        self.tris[t as usize]
            .ghost_corner()
            .map(|k| EdgeRef::new(t, k as u32))
    }

    /// The side of triangle `t` whose apex is `v`, if `v` is a corner.
    #[inline(always)]
    pub(crate) fn side_facing(&self, t: u32, v: u32) -> Option<EdgeRef> {
        let k = self.tris[t as usize].v.iter().position(|&x| x == v)?;
        Some(EdgeRef::new(t, k as u32))
    }

    /// Points side `e` at `f` (one way: `f` is linked back by the caller,
    /// or is a side being rebuilt).
    #[inline(always)]
    pub(crate) fn set_sym(&mut self, e: EdgeRef, f: EdgeRef) {
        self.tri_mut(e.tri() as usize).n[e.k()] = f;
    }

    /// Links two sides as each other's `sym` (Triangle's `bond`).
    #[inline(always)]
    pub(crate) fn bond(&mut self, e: EdgeRef, f: EdgeRef) {
        self.tri_mut(e.tri() as usize).n[e.k()] = f;
        self.tri_mut(f.tri() as usize).n[f.k()] = e;
    }

    #[inline]
    pub(crate) fn pos(&self, v: u32) -> DVec2 {
        self.verts[v as usize].pos
    }

    /// The corners around raw vertex `v`, counter-clockwise: for each triangle
    /// around `v` (ghosts included), the edge opposite `v`'s corner.
    pub(crate) fn raw_ring(&self, v: u32) -> RawRing<'_> {
        let start = if v == GHOST {
            self.ghost_tri
        } else {
            self.verts[v as usize].tri
        };
        let first = if start == NONE {
            None
        } else {
            self.side_facing(start, v)
        };
        RawRing {
            mesh: self,
            first,
            cur: first,
            guard: self.tris.len() + 1,
        }
    }

    pub(crate) fn alloc_tri(&mut self, v: [u32; 3]) -> u32 {
        let tri = Tri {
            v,
            n: [EdgeRef::NONE; 3],
            flags: [0; 3],
            state: STATE_LIVE,
            region: 0,
        };
        if v.contains(&GHOST) {
            self.hull_len += 1;
        }
        self.live_tris += 1;
        if let Some(t) = self.pop_free_tri() {
            *self.tri_mut(t as usize) = tri;
            t
        } else {
            self.push_tri(tri)
        }
    }

    /// A slot for a triangle the caller writes whole (and counts) at once.
    #[inline]
    pub(crate) fn new_tri_slot(&mut self) -> u32 {
        match self.pop_free_tri() {
            Some(t) => t,
            None => self.push_tri(Tri {
                v: [NONE; 3],
                n: [EdgeRef::NONE; 3],
                flags: [0; 3],
                state: 0,
                region: 0,
            }),
        }
    }

    pub(crate) fn free_tri(&mut self, t: u32) {
        let tri = self.tri_mut(t as usize);
        let ghost = tri.is_ghost();
        tri.state = 0;
        if ghost {
            self.hull_len -= 1;
        }
        self.live_tris -= 1;
        self.push_free_tri(t);
    }

    /// Reads a word of triangle `t`'s record and of vertex `v`'s, for the
    /// cache line to be on its way before the code that needs it: on a mesh
    /// larger than the cache, loads whose addresses are known early then
    /// overlap instead of each waiting for the test before it.
    #[inline]
    pub(crate) fn warm_up(&self, t: u32, v: u32) {
        if let Some(r) = self.tris.get(t as usize) {
            std::hint::black_box(r.state);
        }
        if let Some(r) = self.verts.get(v as usize) {
            std::hint::black_box(r.tri);
        }
    }

    #[inline]
    pub(crate) fn set_vertex_tri(&mut self, v: u32, t: u32) {
        if v == GHOST {
            self.ghost_tri = t;
        } else {
            self.vert_mut(v as usize).tri = t;
        }
    }

    pub(crate) fn alloc_vertex(&mut self, pos: DVec2) -> u32 {
        self.live_verts += 1;
        if let Some(i) = self.pop_free_vert() {
            let slot = self.vert_mut(i as usize);
            // Odd (free) to even: never wraps, retired slots are not free.
            slot.generation += 1;
            slot.pos = pos;
            slot.tri = NONE;
            slot.marker = 0;
            i
        } else {
            self.push_vert(Vertex {
                pos,
                tri: NONE,
                generation: self.fresh_generation,
                marker: 0,
            })
        }
    }

    /// Frees the slot of the live vertex `raw`: its generation turns odd,
    /// so every handle to it is stale. A slot whose generation would wrap
    /// round (after 2^31 reuses) is retired instead of going on the free
    /// list: reusing it would reissue generation 0.
    pub(crate) fn free_vertex_slot(&mut self, raw: u32) {
        let slot = self.vert_mut(raw as usize);
        debug_assert!(slot.generation & 1 == 0, "freeing a free slot");
        slot.generation += 1;
        slot.tri = NONE;
        let retired = slot.generation == RETIRED_GENERATION;
        self.live_verts -= 1;
        if !retired {
            self.push_free_vert(raw);
        }
    }
}

/// Iterator behind [`Mesh::raw_ring`]. The guard stops it on a corrupted
/// mesh instead of looping; [`Mesh::check`] reports such a ring.
pub(crate) struct RawRing<'a> {
    mesh: &'a Mesh,
    first: Option<EdgeRef>,
    cur: Option<EdgeRef>,
    guard: usize,
}

impl Iterator for RawRing<'_> {
    type Item = EdgeRef;
    fn next(&mut self) -> Option<EdgeRef> {
        let cur = self.cur?;
        if self.guard == 0 {
            self.cur = None;
            return None;
        }
        self.guard -= 1;
        // `cur` has apex v: the next side counter-clockwise facing v is
        // onext(lprev(cur)).lnext(), that is sym(lnext(cur)).lnext() (lprev
        // twice is lnext), one read fewer.
        let next = Some(self.mesh.sym(cur.lnext()).lnext());
        self.cur = if next == self.first { None } else { next };
        Some(cur)
    }
}

impl Mesh {
    /// A handle for a raw triangle index (crate-internal helper for iterators).
    #[inline]
    pub(crate) fn tid(t: u32) -> TriangleId {
        TriangleId(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use petal_predicates::DVec2;

    /// Every identity of the table on `EdgeRef`, on every side of a mesh
    /// with a hull, ghosts and interior vertices.
    #[test]
    fn the_primitives_obey_their_table() {
        let mut points: Vec<DVec2> = (0..60)
            .map(|i| {
                let t = i as f64 * 0.7;
                DVec2::new(
                    t.cos() * (1.0 + 0.01 * i as f64),
                    t.sin() * 0.8 + 0.003 * i as f64,
                )
            })
            .collect();
        points.push(DVec2::new(0.1, 0.05));
        let mesh = crate::Mesh::delaunay(&points).unwrap().mesh;
        let mut sides = 0;
        for t in 0..mesh.tris.len() as u32 {
            if !mesh.tris[t as usize].is_live() {
                continue;
            }
            for k in 0..3 {
                let e = EdgeRef::new(t, k);
                let (a, b, c) = (mesh.org(e), mesh.dest(e), mesh.apex(e));
                // sym(abc) -> ba*
                let s = mesh.sym(e);
                assert_eq!((mesh.org(s), mesh.dest(s)), (b, a));
                assert_eq!(mesh.sym(s), e);
                // lnext(abc) -> bca, lprev(abc) -> cab
                let n = e.lnext();
                assert_eq!((mesh.org(n), mesh.dest(n), mesh.apex(n)), (b, c, a));
                let p = e.lprev();
                assert_eq!((mesh.org(p), mesh.dest(p), mesh.apex(p)), (c, a, b));
                assert_eq!(n.lprev(), e);
                assert_eq!(e.lnext().lnext().lnext(), e);
                // onext(abc) -> ac*, oprev(abc) -> a*b
                let on = mesh.onext(e);
                assert_eq!((mesh.org(on), mesh.dest(on)), (a, c));
                let op = mesh.oprev(e);
                assert_eq!((mesh.org(op), mesh.apex(op)), (a, b));
                assert_eq!(mesh.oprev(on), e);
                assert_eq!(mesh.onext(op), e);
                assert_eq!(e.triangle().index(), t as usize);
                assert_eq!(e.corner(), k as usize);
                sides += 1;
            }
        }
        assert_eq!(sides, 3 * mesh.live_tris);
        assert!(mesh.hull_len() > 3 && mesh.triangle_count() > 60);
    }

    /// The ring round a vertex visits each of its triangles once, each
    /// seen from the side that faces the vertex.
    #[test]
    fn the_ring_round_a_vertex_faces_it() {
        let points: Vec<DVec2> = (0..49)
            .map(|i| DVec2::new((i % 7) as f64 + 0.01 * (i / 7) as f64, (i / 7) as f64))
            .collect();
        let mesh = crate::Mesh::delaunay(&points).unwrap().mesh;
        for v in 0..points.len() as u32 {
            let ring: Vec<EdgeRef> = mesh.raw_ring(v).collect();
            let around = (0..mesh.tris.len())
                .filter(|&t| mesh.tris[t].is_live() && mesh.tris[t].v.contains(&v))
                .count();
            assert_eq!(ring.len(), around);
            for e in &ring {
                assert_eq!(mesh.apex(*e), v);
            }
            // Consecutive sides share an edge: dest of one is org of the next.
            for w in ring.windows(2) {
                assert_eq!(mesh.dest(w[0]), mesh.org(w[1]));
            }
        }
    }
}
