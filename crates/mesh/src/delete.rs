//! Deleting an interior vertex from a Delaunay mesh in place: the hole's
//! Delaunay ears are planned on the ring, then its d - 2 triangles are
//! written once into the slots of the d triangles around the vertex (the
//! last two freed), and only a degenerate (cocircular) plan needs Lawson's
//! flips after. No allocation but in that case, and O(d) work per ear for
//! a vertex of degree d.

use petal_predicates::{incircle_ccw, orient2d, CircleSide, DVec2, Orientation};

use crate::handles::{pred, EdgeRef, VertexId, NONE};
use crate::mesh::Mesh;
use crate::records::{edge_key, Tri, EDGE_CONSTRAINED, STATE_LIVE};
use crate::MeshError;

/// Above this degree the in-place method declines (for the general one).
/// Its arrays live on the stack and are initialised per deletion, so the
/// bound is kept near what Delaunay meshes have: of the vertices of 1e6
/// random points, 4 have degree 20 or more, 29 degree 14.
pub(crate) const MAX_DEGREE: usize = 20;

/// The neighbours of a vertex, counter-clockwise, and their points: the
/// first `len` entries are used.
pub(crate) struct Ring {
    pub(crate) vertices: [u32; MAX_DEGREE],
    pub(crate) points: [DVec2; MAX_DEGREE],
    /// Triangle `i` of the star is `(v, vertices[i], vertices[i + 1])`.
    pub(crate) tris: [u32; MAX_DEGREE],
    /// The side of the triangle outside triangle `i`'s edge opposite `v`
    /// (`vertices[i] -> vertices[i + 1]`), and that edge's flags.
    pub(crate) outer: [(EdgeRef, u8); MAX_DEGREE],
    pub(crate) len: usize,
}

impl Ring {
    pub(crate) const EMPTY: Ring = Ring {
        vertices: [0; MAX_DEGREE],
        points: [DVec2::ZERO; MAX_DEGREE],
        tris: [0; MAX_DEGREE],
        outer: [(EdgeRef::UNSET, 0); MAX_DEGREE],
        len: 0,
    };
}

/// A side of the hole's polygon while ears are cut: the side it is linked
/// to, its flags, and whether that side belongs to a planned triangle
/// (`owner`, its index in the plan, and its side), which gets linked back.
#[derive(Clone, Copy)]
struct HoleSide {
    twin: EdgeRef,
    flags: u8,
    owner: u32,
}

/// The planned hole: `planned` triangles, and whether the ring was
/// degenerate (then Lawson's flips settle it after the commit).
struct EarPlan {
    plan: [Planned; MAX_DEGREE],
    planned: usize,
    settle: bool,
}

/// A triangle of the plan: corners, the sides it links to, their flags,
/// and which of them are outside the hole (linked back at the commit).
#[derive(Clone, Copy)]
struct Planned {
    v: [u32; 3],
    n: [EdgeRef; 3],
    flags: [u8; 3],
    outer: [bool; 3],
}

impl Planned {
    const EMPTY: Planned = Planned {
        v: [0; 3],
        n: [EdgeRef::UNSET; 3],
        flags: [0; 3],
        outer: [false; 3],
    };
}

impl Mesh {
    /// See [`Edit::delete_interior_vertex_delaunay`](crate::edit::Edit::delete_interior_vertex_delaunay).
    pub(crate) fn delete_interior_vertex_delaunay(
        &mut self,
        v: VertexId,
    ) -> Result<bool, MeshError> {
        let raw = self.validate_vertex(v)?;
        if !self.delaunay || self.verts[raw as usize].tri == NONE {
            return Ok(false);
        }
        // One pass round v: its neighbours, and whether it is on the hull or
        // at a constraint (then the general method is the one to use).
        // Picking Delaunay ears costs O(d^2) per ear: fine for the degrees
        // of ordinary meshes, not for a vertex at the centre of a big fan,
        // which the general method (star triangulation and flips) handles.
        let mut star = Ring::EMPTY;
        if self.interior_ring(raw, &mut star).is_none() {
            return Ok(false);
        }
        free_the_outlying_slots(&mut star.tris[..star.len]);
        let spokes = star.vertices;
        let pv = self.pos(raw);
        let mut ears = EarPlan {
            plan: [Planned::EMPTY; MAX_DEGREE],
            planned: 0,
            settle: false,
        };
        if Self::plan_ears(&mut star, pv, &mut ears).is_none() {
            return Ok(false);
        }
        self.commit_ears(raw, &star.tris[..star.len], &spokes[..star.len], &ears);
        Ok(true)
    }

    /// The hole's plan, made on the ring alone (see
    /// [`Mesh::delete_interior_vertex_delaunay`]): `None` when no ear is
    /// flippable (`v` on every diagonal). Shrinks the ring's arrays as the
    /// ears are cut.
    #[inline(always)]
    fn plan_ears(star: &mut Ring, pv: DVec2, ears: &mut EarPlan) -> Option<()> {
        let Ring {
            vertices: ring,
            points: at,
            tris: slots,
            outer,
            len: mut d,
        } = star;
        let (slots, outer) = (&*slots, &*outer);
        let degree = d;
        // The hole's sides, as the ears are cut: at first the star's outer
        // sides, then the diagonals of the planned triangles.
        let mut sides = outer.map(|(twin, flags)| HoleSide {
            twin,
            flags,
            owner: NONE,
        });
        // The plan: triangle k goes into slot `slots[k]`; the last two
        // slots are freed.
        let plan = &mut ears.plan;
        let mut planned = 0;
        let connect = |plan: &mut [Planned; MAX_DEGREE], k: usize, side: usize, h: HoleSide| {
            plan[k].n[side] = h.twin;
            plan[k].flags[side] = h.flags;
            plan[k].outer[side] = h.owner == NONE;
            if h.owner != NONE {
                plan[h.owner as usize].n[h.twin.k()] = EdgeRef::new(slots[k], side as u32);
            }
        };
        let mut settle = false;
        // Where the scan for the next ear starts: just before the last cut.
        // Ears away from a cut keep their triangle and lose one rival
        // vertex, so the ones the last scan rejected mostly stay rejected;
        // starting at the cut finds the next ear without testing them
        // again (the scan still wraps round all of them).
        let mut from = 0;
        while d > 3 {
            // Ring positions wrap by a compare, not a division (this loop
            // is most of a deletion's arithmetic).
            let wrap = |x: usize| if x >= d { x - d } else { x };
            let flippable = |i: usize| {
                let (pp, pr, pn) = (at[wrap(i + d - 1)], at[i], at[wrap(i + 1)]);
                orient2d(pp, pr, pn) == Orientation::CounterClockwise
                    && orient2d(pp, pn, pv) == Orientation::CounterClockwise
            };
            // A Delaunay ear: no other ring vertex strictly inside its
            // circle. The hole's triangles are the Delaunay triangles of the
            // ring (no vertex outside it can be inside their circles), so
            // ears taken this way need no flips afterwards.
            let delaunay_ear = |i: usize| {
                let (pp, pr, pn) = (at[wrap(i + d - 1)], at[i], at[wrap(i + 1)]);
                (i + 2..i + d - 1)
                    .all(|j| incircle_ccw(pp, pr, pn, at[wrap(j)]) != CircleSide::Inside)
            };
            // The first flippable Delaunay ear from `from`: on random rings
            // one of the first ears tried (choosing by Devillers' power
            // instead costs an orientation test of every ear per round,
            // measured slower).
            let ear = match (0..d)
                .map(|j| wrap(from + j))
                .find(|&i| flippable(i) && delaunay_ear(i))
            {
                Some(i) => Some(i),
                None => {
                    // Degenerate rings (v on the diagonal of every Delaunay
                    // ear): any flippable ear, and Lawson's flips after.
                    settle = true;
                    (0..d).find(|&i| flippable(i))
                }
            };
            let i = ear?;
            // The ear (r-, r, r+): side 0 is r -> r+, side 2 is r- -> r,
            // side 1 the new diagonal r+ -> r-, which becomes the hole's
            // side in place of the two.
            let prev = wrap(i + d - 1);
            let k = planned;
            plan[k].v = [ring[prev], ring[i], ring[wrap(i + 1)]];
            connect(plan, k, 0, sides[i]);
            connect(plan, k, 2, sides[prev]);
            sides[prev] = HoleSide {
                twin: EdgeRef::new(slots[k], 1),
                flags: 0,
                owner: k as u32,
            };
            planned += 1;
            ring.copy_within(i + 1..d, i);
            at.copy_within(i + 1..d, i);
            sides.copy_within(i + 1..d, i);
            d -= 1;
            from = if i == 0 { d - 1 } else { i - 1 };
        }
        let k = planned;
        plan[k].v = [ring[0], ring[1], ring[2]];
        connect(plan, k, 0, sides[1]);
        connect(plan, k, 1, sides[2]);
        connect(plan, k, 2, sides[0]);
        planned += 1;
        debug_assert_eq!(planned, degree - 2);
        ears.planned = planned;
        ears.settle = settle;
        Some(())
    }

    /// Writes the planned triangles into the star's slots (the last two
    /// freed) and frees the vertex; nothing was written before.
    #[inline(always)]
    fn commit_ears(&mut self, raw: u32, slots: &[u32], spokes: &[u32], ears: &EarPlan) {
        let EarPlan {
            plan,
            planned,
            settle,
        } = ears;
        let (planned, settle, degree) = (*planned, *settle, slots.len());
        let region = self.tris[slots[0] as usize].region;
        if !self.edge_markers.is_empty() {
            for &r in &spokes[..degree] {
                self.put_marker(edge_key(raw, r), None);
            }
        }
        for &t in &slots[planned..degree] {
            self.free_tri(t);
        }
        let mut legalize: Vec<EdgeRef> = Vec::new();
        for (k, t) in plan[..planned].iter().enumerate() {
            let slot = slots[k];
            *self.tri_mut(slot as usize) = Tri {
                v: t.v,
                n: t.n,
                flags: t.flags,
                state: STATE_LIVE,
                region,
            };
            for side in 0..3 {
                if t.outer[side] {
                    self.set_sym(t.n[side], EdgeRef::new(slot, side as u32));
                }
                self.vert_mut(t.v[side] as usize).tri = slot;
            }
            if settle {
                legalize.extend((0..3).map(|k| EdgeRef::new(slot, k)));
            }
        }
        self.free_vertex_slot(raw);
        self.walk_hint.set(slots[planned - 1]);
        if settle {
            self.legalize_sides(&mut legalize);
        }
    }

    /// One entry of a vertex's ring from a side `e` facing the vertex: the
    /// ring vertex `org(e)`, reached along `lprev(e)`, with the triangle,
    /// its outer side (`e` itself: its sym and flags) and the vertex's
    /// point, read here so that its load overlaps the walk's chain of
    /// dependent triangle loads. `None` at a ghost or a constraint.
    #[inline(always)]
    fn ring_entry(&self, e: EdgeRef) -> Option<(u32, u32, EdgeRef, u8, DVec2)> {
        // One read of the record serves every primitive of `e`.
        let (tri, k) = (self.rec(e), e.k());
        let ok = !tri.is_ghost() && tri.flags[pred(k)] & EDGE_CONSTRAINED == 0;
        let x = tri.org(k);
        ok.then(|| (x, e.tri(), tri.n[k], tri.flags[k], self.pos(x)))
    }

    /// The neighbours of `raw` counter-clockwise and their points, when it
    /// is an interior vertex with no constraint at it and degree at most
    /// `MAX_DEGREE`. The ring is walked both ways at once, from the
    /// vertex's triangle until the two walks meet: the two chains of
    /// dependent loads overlap, which halves the wait on a cold mesh.
    pub(crate) fn interior_ring(&self, raw: u32, ring: &mut Ring) -> Option<()> {
        let start = self.side_facing(self.verts[raw as usize].tri, raw)?;
        // A side with apex raw gives one entry of the ring.
        let take = |e: EdgeRef| self.ring_entry(e);
        // The next side with apex raw counter-clockwise, and clockwise:
        // onext(lprev(e)).lnext() and oprev(lprev(e)).lnext(), written as
        // the sym of one side of e's own triangle (lprev twice is lnext).
        let ccw = |e: EdgeRef| self.sym(e.lnext()).lnext();
        let cw = |e: EdgeRef| self.sym(e.lprev()).lprev();
        // Forward entries fill the arrays from the front, backward ones
        // from the back; the back part is moved up behind the front at the
        // end (no second set of arrays to copy from).
        let put =
            |ring: &mut Ring, i: usize, (x, t, twin, flags, at): (u32, u32, EdgeRef, u8, DVec2)| {
                ring.vertices[i] = x;
                ring.tris[i] = t;
                ring.outer[i] = (twin, flags);
                ring.points[i] = at;
            };
        let (mut nf, mut nb) = (1, 0);
        put(ring, 0, take(start)?);
        let (mut forward, mut backward) = (start, start);
        loop {
            let e = ccw(forward);
            if e == backward {
                break;
            }
            if nf + nb == MAX_DEGREE {
                return None;
            }
            put(ring, nf, take(e)?);
            nf += 1;
            forward = e;
            let e = cw(backward);
            if e == forward {
                break;
            }
            if nf + nb == MAX_DEGREE {
                return None;
            }
            put(ring, MAX_DEGREE - 1 - nb, take(e)?);
            nb += 1;
            backward = e;
        }
        let back = MAX_DEGREE - nb..MAX_DEGREE;
        ring.vertices.copy_within(back.clone(), nf);
        ring.tris.copy_within(back.clone(), nf);
        ring.outer.copy_within(back.clone(), nf);
        ring.points.copy_within(back, nf);
        ring.len = nf + nb;
        Some(())
    }
}

/// Moves the two slots farthest (in arena order) from the mean of the
/// star's slots to the end, where the deletion frees them. An insertion
/// takes its two extra triangles from the free list, that is from wherever
/// the last deletion was; freeing those same outliers here, rather than
/// two of the neighbourhood's own slots, keeps a neighbourhood in the
/// arena block a compaction gave it, however many updates pass through.
/// (Two outliers among at least four slots cannot pull the mean past the
/// middle of the gap between them and the rest, so they stay the
/// farthest.)
fn free_the_outlying_slots(slots: &mut [u32]) {
    let d = slots.len();
    let mean = slots.iter().map(|&s| u64::from(s)).sum::<u64>() / d as u64;
    for end in [d - 1, d - 2] {
        let far = (0..=end)
            .max_by_key(|&i| u64::from(slots[i]).abs_diff(mean))
            .unwrap_or(end);
        slots.swap(far, end);
    }
}
