//! The merge step of Guibas and Stolfi's divide and conquer, on ghost
//! triangles: two Delaunay triangulations in one arena, every vertex of the
//! left one lexicographically below every vertex of the right one, zipped
//! into one along the seam between their hulls.

use std::cmp::Ordering;

use petal_predicates::{incircle_ccw, orient2d, CircleSide, DVec2, Orientation};

use super::lexicographic;

use crate::handles::GHOST;
use crate::mesh::Mesh;

/// A ghost triangle seen as the hull edge `a -> b` (counter-clockwise around
/// the finite side) that it closes, with the corner `k` of the infinite
/// vertex: `a` is at corner `k + 2`, `b` at `k + 1`.
#[derive(Clone, Copy)]
struct Ghost {
    t: u32,
    k: u32,
    a: u32,
    b: u32,
}

impl Mesh {
    fn ghost(&self, t: u32) -> Ghost {
        let v = self.tris[t as usize].v;
        let k = v
            .iter()
            .position(|&x| x == GHOST)
            .expect("a ghost triangle") as u32;
        Ghost {
            t,
            k,
            a: v[((k + 2) % 3) as usize],
            b: v[((k + 1) % 3) as usize],
        }
    }

    /// The ghost of the next hull edge (the one starting at `g.b`).
    fn next_ghost(&self, g: Ghost) -> Ghost {
        self.ghost(self.tris[g.t as usize].n[((g.k + 2) % 3) as usize] / 3)
    }

    /// The ghost of the previous hull edge (the one ending at `g.a`).
    fn prev_ghost(&self, g: Ghost) -> Ghost {
        self.ghost(self.tris[g.t as usize].n[((g.k + 1) % 3) as usize] / 3)
    }

    fn set_tri(&mut self, t: u32, v: [u32; 3], flags: [u8; 3]) {
        let tri = &mut self.tris.unjournaled()[t as usize];
        tri.v = v;
        tri.flags = flags;
    }

    fn link_ref(&mut self, t: u32, k: u32, other: u32) {
        self.link(t, k, other / 3, other % 3);
    }

    /// The ghost of the hull edge leaving hull vertex `v`, found by turning
    /// around `v`.
    /// `None` only if `v` is not on the hull (an internal error).
    fn ghost_leaving(&self, v: u32) -> Option<Ghost> {
        let mut t = self.verts[v as usize].tri;
        for _ in 0..self.tris.len() {
            let tri = self.tris[t as usize];
            if tri.is_ghost() {
                let g = self.ghost(t);
                return Some(if g.a == v { g } else { self.next_ghost(g) });
            }
            let c = tri.v.iter().position(|&x| x == v)? as u32;
            t = tri.n[((c + 1) % 3) as usize] / 3;
        }
        None
    }

    /// Zips two Delaunay triangulations in this arena into one, given the
    /// largest vertex of the left one and the smallest of the right one.
    /// Every vertex of the left one must be lexicographically smaller than
    /// every vertex of the right one, and both must have triangles. Returns
    /// a ghost of the result; `None` if an internal check fails (then the
    /// arena is to be thrown away).
    pub(crate) fn merge_separated(&mut self, left_max: u32, right_min: u32) -> Option<u32> {
        let split = self.pos(right_min);
        // gl: the left boundary edge leaving l (towards the seam side);
        // gr: the right boundary edge entering r.
        let mut gl = self.ghost_leaving(left_max)?;
        let mut gr = self.prev_ghost(self.ghost_leaving(right_min)?);
        // The lower common tangent: move l clockwise and r counter-clockwise
        // while the other's neighbour lies strictly below the line l -> r.
        // Each move goes one hull edge on; more moves than hull edges would
        // mean the parts overlap.
        let mut moves = self.hull_len + 1;
        loop {
            moves = moves.checked_sub(1)?;
            let (l, r) = (self.pos(gl.a), self.pos(gr.b));
            let before_l = self.prev_ghost(gl);
            if orient2d(l, r, self.pos(before_l.a)) == Orientation::Clockwise {
                gl = before_l;
                continue;
            }
            let after_r = self.next_ghost(gr);
            if orient2d(l, r, self.pos(after_r.b)) == Orientation::Clockwise {
                gr = after_r;
                continue;
            }
            break;
        }
        // The hull edge l0 -> r0 gets a ghost, linked to the hull edges that
        // stay on either side.
        let (outer_left, outer_right) = (self.prev_ghost(gl), self.next_ghost(gr));
        let bottom = self.alloc_tri([gr.b, gl.a, GHOST]);
        self.link(bottom, 0, outer_left.t, (outer_left.k + 2) % 3);
        self.link(bottom, 1, outer_right.t, (outer_right.k + 1) % 3);
        // The edge r -> l that the next seam triangle stands on.
        let mut below = 3 * bottom + 2;
        loop {
            let (l, r) = (gl.a, gr.b);
            let (pl, pr) = (self.pos(l), self.pos(r));
            let mut left_ok = orient2d(pl, pr, self.pos(gl.b)) == Orientation::CounterClockwise;
            while left_ok {
                let Some(flipped) = self.drop_left_edge(gl, pl, pr, split) else {
                    break;
                };
                gl = flipped;
                left_ok = orient2d(pl, pr, self.pos(gl.b)) == Orientation::CounterClockwise;
            }
            let mut right_ok = orient2d(pl, pr, self.pos(gr.a)) == Orientation::CounterClockwise;
            while right_ok {
                let Some(flipped) = self.drop_right_edge(gr, pl, pr, split) else {
                    break;
                };
                gr = flipped;
                right_ok = orient2d(pl, pr, self.pos(gr.a)) == Orientation::CounterClockwise;
            }
            if !left_ok && !right_ok {
                break;
            }
            let take_right = !left_ok
                || (right_ok
                    && incircle_ccw(self.pos(gl.b), pl, pr, self.pos(gr.a)) == CircleSide::Inside);
            if take_right {
                // The ghost of rc -> r becomes (l, r, rc).
                let up = self.prev_ghost(gr);
                let (t, k) = (gr.t, gr.k);
                self.tris.unjournaled()[t as usize].v[k as usize] = l;
                self.link_ref(t, (k + 2) % 3, below);
                below = 3 * t + (k + 1) % 3;
                self.hull_len -= 1;
                self.verts.unjournaled()[r as usize].tri = t;
                gr = up;
            } else {
                // The ghost of l -> lc becomes (l, r, lc).
                let up = self.next_ghost(gl);
                let (t, k) = (gl.t, gl.k);
                self.tris.unjournaled()[t as usize].v[k as usize] = r;
                self.link_ref(t, (k + 1) % 3, below);
                below = 3 * t + (k + 2) % 3;
                self.hull_len -= 1;
                self.verts.unjournaled()[l as usize].tri = t;
                gl = up;
            }
        }
        // The upper tangent r -> l closes the seam.
        let top = self.alloc_tri([gl.a, gr.b, GHOST]);
        self.link_ref(top, 2, below);
        self.link(top, 0, gr.t, (gr.k + 2) % 3);
        self.link(top, 1, gl.t, (gl.k + 1) % 3);
        Some(top)
    }

    /// At the left boundary edge `g` = l -> lc: if the left triangle on it,
    /// (l, lc, x), has `x` strictly inside the circle through l, r and lc,
    /// the edge l lc is not Delaunay in the merged triangulation; it is
    /// flipped into the boundary ring, which then runs l -> x -> lc. Returns
    /// the ghost of l -> x. The right triangulation's points are those from
    /// `split` on.
    fn drop_left_edge(&mut self, g: Ghost, pl: DVec2, pr: DVec2, split: DVec2) -> Option<Ghost> {
        let twin = self.tris[g.t as usize].n[g.k as usize];
        let (tl, j) = (twin / 3, twin % 3);
        let tri = self.tris[tl as usize];
        let x = tri.v[j as usize];
        // Only a left triangle is dropped: along an edge the boundary passes
        // twice, the other side may be the infinite vertex or the seam.
        if x == GHOST
            || lexicographic(self.pos(x), split) != Ordering::Less
            || incircle_ccw(pl, pr, self.pos(g.b), self.pos(x)) != CircleSide::Inside
        {
            return None;
        }
        let (l, lc) = (g.a, g.b);
        // tri = (x, l, lc) from corner j; its outer sides lc -> x and x -> l.
        let (lc_x, lc_x_flags) = (
            tri.n[((j + 1) % 3) as usize],
            tri.flags[((j + 1) % 3) as usize],
        );
        let (x_l, x_l_flags) = (
            tri.n[((j + 2) % 3) as usize],
            tri.flags[((j + 2) % 3) as usize],
        );
        let next = self.tris[g.t as usize].n[((g.k + 2) % 3) as usize];
        // Slot g: the ghost of l -> x. Its side l -> (infinite) is linked
        // when it joins the seam or the final hull.
        self.set_tri(g.t, [x, l, GHOST], [0, 0, x_l_flags]);
        self.tris.unjournaled()[g.t as usize].region = tri.region;
        self.link_ref(g.t, 2, x_l);
        // Slot tl: the ghost of x -> lc.
        self.set_tri(tl, [lc, x, GHOST], [0, 0, lc_x_flags]);
        self.link(g.t, 1, tl, 0);
        self.link_ref(tl, 1, next);
        self.link_ref(tl, 2, lc_x);
        self.hull_len += 1;
        self.verts.unjournaled()[l as usize].tri = g.t;
        self.verts.unjournaled()[lc as usize].tri = tl;
        self.verts.unjournaled()[x as usize].tri = g.t;
        Some(self.ghost(g.t))
    }

    /// The mirror of [`Mesh::drop_left_edge`] at the right boundary edge
    /// `g` = rc -> r with the right triangle (rc, r, y): the ring then runs
    /// rc -> y -> r. Returns the ghost of y -> r.
    fn drop_right_edge(&mut self, g: Ghost, pl: DVec2, pr: DVec2, split: DVec2) -> Option<Ghost> {
        let twin = self.tris[g.t as usize].n[g.k as usize];
        let (tr, j) = (twin / 3, twin % 3);
        let tri = self.tris[tr as usize];
        let y = tri.v[j as usize];
        if y == GHOST
            || lexicographic(self.pos(y), split) == Ordering::Less
            || incircle_ccw(pl, pr, self.pos(g.a), self.pos(y)) != CircleSide::Inside
        {
            return None;
        }
        let (rc, r) = (g.a, g.b);
        // tri = (y, rc, r) from corner j; its outer sides r -> y and y -> rc.
        let (r_y, r_y_flags) = (
            tri.n[((j + 1) % 3) as usize],
            tri.flags[((j + 1) % 3) as usize],
        );
        let (y_rc, y_rc_flags) = (
            tri.n[((j + 2) % 3) as usize],
            tri.flags[((j + 2) % 3) as usize],
        );
        let above = self.tris[g.t as usize].n[((g.k + 1) % 3) as usize];
        // Slot g: the ghost of y -> r; its side (infinite) -> r is linked
        // when it joins the seam or the final hull.
        self.set_tri(g.t, [r, y, GHOST], [0, 0, r_y_flags]);
        self.tris.unjournaled()[g.t as usize].region = tri.region;
        self.link_ref(g.t, 2, r_y);
        // Slot tr: the ghost of rc -> y.
        self.set_tri(tr, [y, rc, GHOST], [0, 0, y_rc_flags]);
        self.link(tr, 1, g.t, 0);
        self.link_ref(tr, 0, above);
        self.link_ref(tr, 2, y_rc);
        self.hull_len += 1;
        self.verts.unjournaled()[r as usize].tri = g.t;
        self.verts.unjournaled()[rc as usize].tri = tr;
        self.verts.unjournaled()[y as usize].tri = g.t;
        Some(self.ghost(g.t))
    }
}
