//! Deleting an interior vertex from a Delaunay mesh in place: its degree is
//! brought down to three by flips, the last three triangles become one, and
//! Lawson's flips settle the hole. No allocation beyond a small stack, and
//! nothing but O(d) work per flip for a vertex of degree d.

use petal_predicates::{incircle_ccw, orient2d, CircleSide, DVec2, Orientation};

use crate::handles::{VertexId, GHOST, NONE};
use crate::mesh::{edge_key, Mesh, EDGE_CONSTRAINED};
use crate::MeshError;

/// Above this degree the in-place method declines.
const MAX_DEGREE: usize = 32;

/// The neighbours of a vertex, counter-clockwise, and their points: the
/// first `len` entries are used.
struct Ring {
    vertices: [u32; MAX_DEGREE],
    points: [DVec2; MAX_DEGREE],
    len: usize,
}

impl Mesh {
    /// Deletes vertex `v` from a mesh that claims to be (constrained)
    /// Delaunay, keeping it so, when `v` is an interior vertex with no
    /// constraint at it; returns `Ok(false)` without changing anything
    /// otherwise (a hull vertex, a constraint, a mesh that does not claim
    /// Delaunay), for the caller's general method.
    ///
    /// While `v` has more than three neighbours, an edge `v r` whose ear
    /// `(r-, r, r+)` is strictly convex with `v` strictly on the far side of
    /// `r- r+`, and whose circle holds no other ring vertex, is flipped: the
    /// ear is a triangle of the result (the hole's triangles are the
    /// Delaunay triangles of its ring) and `v` loses a neighbour. The last
    /// three triangles around `v` become one. When no such ear exists
    /// (cocircular rings) any flippable ear is taken and Lawson's flips
    /// from the new triangles settle the hole; when no ear is flippable at
    /// all (`v` on every diagonal) nothing changes and the answer is
    /// `Ok(false)`. The flips are planned on the ring before the first one.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`].
    pub fn delete_interior_vertex_delaunay(&mut self, v: VertexId) -> Result<bool, MeshError> {
        let raw = self.validate_vertex(v)?;
        if !self.delaunay || self.verts[raw as usize].tri == NONE {
            return Ok(false);
        }
        // One pass round v: its neighbours, and whether it is on the hull or
        // at a constraint (then the general method is the one to use).
        // Picking Delaunay ears costs O(d^2) per ear: fine for the degrees
        // of ordinary meshes, not for a vertex at the centre of a big fan,
        // which the general method (star triangulation and flips) handles.
        let Some(Ring {
            vertices: mut ring,
            points: mut at,
            len: mut d,
        }) = self.interior_ring(raw)
        else {
            return Ok(false);
        };
        let pv = self.pos(raw);
        let mut plan = [0u32; MAX_DEGREE];
        let mut planned = 0;
        let mut settle = false;
        while d > 3 {
            let flippable = |i: usize| {
                let (pp, pr, pn) = (at[(i + d - 1) % d], at[i], at[(i + 1) % d]);
                orient2d(pp, pr, pn) == Orientation::CounterClockwise
                    && orient2d(pp, pn, pv) == Orientation::CounterClockwise
            };
            // A Delaunay ear: no other ring vertex strictly inside its
            // circle. The hole's triangles are the Delaunay triangles of the
            // ring (no vertex outside it can be inside their circles), so
            // ears taken this way need no flips afterwards.
            let delaunay_ear = |i: usize| {
                let (pp, pr, pn) = (at[(i + d - 1) % d], at[i], at[(i + 1) % d]);
                (2..d - 1).all(|j| incircle_ccw(pp, pr, pn, at[(i + j) % d]) != CircleSide::Inside)
            };
            // The first flippable Delaunay ear: on random rings one of the
            // first ears tried (choosing by Devillers' power instead costs
            // an orientation test of every ear per round, measured slower).
            let ear = match (0..d).find(|&i| flippable(i) && delaunay_ear(i)) {
                Some(i) => Some(i),
                None => {
                    // Degenerate rings (v on the diagonal of every Delaunay
                    // ear): any flippable ear, and Lawson's flips after.
                    settle = true;
                    (0..d).find(|&i| flippable(i))
                }
            };
            let Some(i) = ear else { return Ok(false) };
            plan[planned] = ring[i];
            planned += 1;
            ring.copy_within(i + 1..d, i);
            at.copy_within(i + 1..d, i);
            d -= 1;
        }
        // Only a degenerate plan needs Lawson afterwards.
        let mut legalize: Vec<u32> = Vec::new();
        for &r in &plan[..planned] {
            // The triangle (v, r, r+): its edge v -> r, opposite corner k + 2.
            let e = self
                .raw_ring(raw)
                .find(|e| self.tris[e.tri() as usize].v[((e.k() + 1) % 3) as usize] == r)
                .ok_or_else(|| MeshError::BadReplacement {
                    why: "internal: a planned flip lost its edge".to_string(),
                })?;
            if !self.edge_markers.is_empty() {
                self.edge_markers.remove(&edge_key(raw, r));
            }
            let [_, _, u0, u2] = self.flip(e.tri(), (e.k() + 2) % 3);
            // The flip made the ear (r-, r, r+) a triangle of its own: its
            // sides 0 and 2 are ring edges, side 1 the new diagonal.
            if settle {
                legalize.extend([u0, u2, u0 + 1]);
            }
        }
        // Three triangles (v, a, b), (v, b, c), (v, c, a) become (a, b, c).
        let mut around = [(0u32, 0u32); 3];
        let mut count = 0;
        for e in self.raw_ring(raw) {
            if count < 3 {
                around[count] = (e.tri(), e.k());
            }
            count += 1;
        }
        if count != 3 {
            return Err(MeshError::BadReplacement {
                why: "internal: the reduced star is not three triangles".to_string(),
            });
        }
        let t0 = around[0].0;
        let outer = around.map(|(t, k)| {
            let tri = &self.tris[t as usize];
            (
                tri.n[k as usize],
                tri.flags[k as usize],
                tri.v[((k + 1) % 3) as usize],
            )
        });
        let region = self.tris[t0 as usize].region;
        if !self.edge_markers.is_empty() {
            for &(t, _) in &around {
                let tri = self.tris[t as usize];
                for x in tri.v {
                    if x != raw && x != GHOST {
                        self.edge_markers.remove(&edge_key(raw, x));
                    }
                }
            }
        }
        for &(t, _) in &around[1..] {
            self.free_tri(t);
        }
        // around[i] = (v, x_i, x_{i+1}) counter-clockwise; the new triangle
        // is (x_0, x_1, x_2), its side opposite x_{i+2} is x_i -> x_{i+1}.
        let xs = [outer[0].2, outer[1].2, outer[2].2];
        {
            let nt = &mut self.tris[t0 as usize];
            nt.v = xs;
            nt.region = region;
        }
        for (i, &(twin, flags, _)) in outer.iter().enumerate() {
            let side = ((i + 2) % 3) as u32;
            self.link(t0, side, twin / 3, twin % 3);
            self.tris[t0 as usize].flags[side as usize] = flags;
            if settle {
                legalize.push(3 * t0 + side);
            }
        }
        for x in xs {
            self.verts[x as usize].tri = t0;
        }
        let slot = &mut self.verts[raw as usize];
        slot.generation = slot.generation.wrapping_add(1);
        slot.tri = NONE;
        self.live_verts -= 1;
        self.free_verts.push(raw);
        self.walk_hint.set(t0);
        // Ear sides may have been reused by the merge; every side on the
        // stack is re-read before it is tested, so stale ones are harmless.
        if settle {
            self.legalize_sides(&mut legalize);
        }
        Ok(true)
    }

    /// The neighbours of `raw` counter-clockwise and their points, when it
    /// is an interior vertex with no constraint at it and degree at most
    /// `MAX_DEGREE`. The ring is walked both ways at once, from the
    /// vertex's triangle until the two walks meet: the two chains of
    /// dependent loads overlap, which halves the wait on a cold mesh.
    fn interior_ring(&self, raw: u32) -> Option<Ring> {
        let start = self.verts[raw as usize].tri;
        let c0 = self.tris[start as usize].v.iter().position(|&x| x == raw)? as u32;
        // Triangle t with raw at corner c gives the ring vertex at corner
        // c + 1, reached from raw along the edge opposite c + 2.
        let take = |t: u32, c: u32| -> Option<u32> {
            let tri = &self.tris[t as usize];
            let ok = !tri.is_ghost() && tri.flags[((c + 2) % 3) as usize] & EDGE_CONSTRAINED == 0;
            ok.then_some(tri.v[((c + 1) % 3) as usize])
        };
        // Counter-clockwise: across the edge opposite c + 1, where raw is the
        // corner after the twin's; clockwise: across the edge opposite
        // c + 2, where raw is the corner two after the twin's.
        let ccw = |t: u32, c: u32| {
            let r = self.tris[t as usize].n[((c + 1) % 3) as usize];
            (r / 3, (r % 3 + 1) % 3)
        };
        let cw = |t: u32, c: u32| {
            let r = self.tris[t as usize].n[((c + 2) % 3) as usize];
            (r / 3, (r % 3 + 2) % 3)
        };
        let mut forward = [0u32; MAX_DEGREE];
        let mut backward = [0u32; MAX_DEGREE];
        let (mut nf, mut nb) = (1, 0);
        forward[0] = take(start, c0)?;
        let (mut ft, mut fc) = (start, c0);
        let (mut bt, mut bc) = (start, c0);
        loop {
            let (t, c) = ccw(ft, fc);
            if t == bt {
                break;
            }
            if nf + nb == MAX_DEGREE {
                return None;
            }
            forward[nf] = take(t, c)?;
            nf += 1;
            (ft, fc) = (t, c);
            let (t, c) = cw(bt, bc);
            if t == ft {
                break;
            }
            if nf + nb == MAX_DEGREE {
                return None;
            }
            backward[nb] = take(t, c)?;
            nb += 1;
            (bt, bc) = (t, c);
        }
        let mut ring = forward;
        for i in 0..nb {
            ring[nf + i] = backward[nb - 1 - i];
        }
        let d = nf + nb;
        let mut at = [DVec2::ZERO; MAX_DEGREE];
        for i in 0..d {
            at[i] = self.pos(ring[i]);
        }
        Some(Ring {
            vertices: ring,
            points: at,
            len: d,
        })
    }
}
