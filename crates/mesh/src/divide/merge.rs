//! The merge step of Guibas and Stolfi's divide and conquer, on ghost
//! triangles: two Delaunay triangulations in one arena, every vertex of the
//! left one lexicographically below every vertex of the right one, zipped
//! into one along the seam between their hulls.

use std::cmp::Ordering;

use petal_predicates::{incircle_ccw, orient2d, CircleSide, DVec2, Orientation};

use super::lexicographic;

use crate::handles::{EdgeRef, GHOST};
use crate::mesh::Mesh;

/// A ghost triangle seen as the hull edge `a -> b` (counter-clockwise around
/// the finite side) that it closes: `side` is the ghost's side `b -> a`,
/// whose apex is the infinite vertex.
#[derive(Clone, Copy)]
struct Ghost {
    side: EdgeRef,
    a: u32,
    b: u32,
}

impl Ghost {
    fn t(self) -> u32 {
        self.side.tri()
    }
}

impl Mesh {
    fn ghost(&self, t: u32) -> Ghost {
        let side = self.ghost_side(t).expect("a ghost triangle");
        Ghost {
            side,
            a: self.dest(side),
            b: self.org(side),
        }
    }

    /// The ghost of the next hull edge (the one starting at `g.b`).
    fn next_ghost(&self, g: Ghost) -> Ghost {
        self.ghost(self.sym(g.side.lprev()).tri())
    }

    /// The ghost of the previous hull edge (the one ending at `g.a`).
    fn prev_ghost(&self, g: Ghost) -> Ghost {
        self.ghost(self.sym(g.side.lnext()).tri())
    }

    /// Writes corners and flags of a triangle the build owns (no journal:
    /// a failed build throws the arena away).
    fn set_tri(&mut self, t: u32, v: [u32; 3], flags: [u8; 3]) {
        let tri = &mut self.tris.unjournaled()[t as usize];
        tri.v = v;
        tri.flags = flags;
    }

    /// Makes `v` the apex of the side `e`.
    fn set_apex(&mut self, e: EdgeRef, v: u32) {
        self.tris.unjournaled()[e.tri() as usize].v[e.k()] = v;
    }

    /// The ghost of the hull edge leaving hull vertex `v`, found by turning
    /// around `v`.
    /// `None` only if `v` is not on the hull (an internal error).
    fn ghost_leaving(&self, v: u32) -> Option<Ghost> {
        let e = self.raw_ring(v).find(|&e| self.is_ghost_side(e))?;
        let g = self.ghost(e.tri());
        Some(if g.a == v { g } else { self.next_ghost(g) })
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
        self.bond(EdgeRef::new(bottom, 0), outer_left.side.lprev());
        self.bond(EdgeRef::new(bottom, 1), outer_right.side.lnext());
        // The edge r -> l that the next seam triangle stands on.
        let mut below = EdgeRef::new(bottom, 2);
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
                self.set_apex(gr.side, l);
                self.bond(gr.side.lprev(), below);
                below = gr.side.lnext();
                self.hull_len -= 1;
                self.verts.unjournaled()[r as usize].tri = gr.t();
                gr = up;
            } else {
                // The ghost of l -> lc becomes (l, r, lc).
                let up = self.next_ghost(gl);
                self.set_apex(gl.side, r);
                self.bond(gl.side.lnext(), below);
                below = gl.side.lprev();
                self.hull_len -= 1;
                self.verts.unjournaled()[l as usize].tri = gl.t();
                gl = up;
            }
        }
        // The upper tangent r -> l closes the seam.
        let top = self.alloc_tri([gl.a, gr.b, GHOST]);
        self.bond(EdgeRef::new(top, 2), below);
        self.bond(EdgeRef::new(top, 0), gr.side.lprev());
        self.bond(EdgeRef::new(top, 1), gl.side.lnext());
        Some(top)
    }

    /// At the left boundary edge `g` = l -> lc: if the left triangle on it,
    /// (l, lc, x), has `x` strictly inside the circle through l, r and lc,
    /// the edge l lc is not Delaunay in the merged triangulation; it is
    /// flipped into the boundary ring, which then runs l -> x -> lc. Returns
    /// the ghost of l -> x. The right triangulation's points are those from
    /// `split` on.
    fn drop_left_edge(&mut self, g: Ghost, pl: DVec2, pr: DVec2, split: DVec2) -> Option<Ghost> {
        let twin = self.sym(g.side);
        let tl = twin.tri();
        let x = self.apex(twin);
        // Only a left triangle is dropped: along an edge the boundary passes
        // twice, the other side may be the infinite vertex or the seam.
        if x == GHOST
            || lexicographic(self.pos(x), split) != Ordering::Less
            || incircle_ccw(pl, pr, self.pos(g.b), self.pos(x)) != CircleSide::Inside
        {
            return None;
        }
        let (l, lc) = (g.a, g.b);
        // twin = l -> lc with apex x; its outer sides lc -> x and x -> l.
        let region = self.rec(twin).region;
        let (lc_x, lc_x_flags) = (self.sym(twin.lnext()), self.side_flags(twin.lnext()));
        let (x_l, x_l_flags) = (self.sym(twin.lprev()), self.side_flags(twin.lprev()));
        let next = self.sym(g.side.lprev());
        let gt = g.t();
        // Slot g: the ghost of l -> x. Its side l -> (infinite) is linked
        // when it joins the seam or the final hull.
        self.set_tri(gt, [x, l, GHOST], [0, 0, x_l_flags]);
        self.tris.unjournaled()[gt as usize].region = region;
        self.bond(EdgeRef::new(gt, 2), x_l);
        // Slot tl: the ghost of x -> lc.
        self.set_tri(tl, [lc, x, GHOST], [0, 0, lc_x_flags]);
        self.bond(EdgeRef::new(gt, 1), EdgeRef::new(tl, 0));
        self.bond(EdgeRef::new(tl, 1), next);
        self.bond(EdgeRef::new(tl, 2), lc_x);
        self.hull_len += 1;
        self.verts.unjournaled()[l as usize].tri = gt;
        self.verts.unjournaled()[lc as usize].tri = tl;
        self.verts.unjournaled()[x as usize].tri = gt;
        Some(self.ghost(gt))
    }

    /// The mirror of [`Mesh::drop_left_edge`] at the right boundary edge
    /// `g` = rc -> r with the right triangle (rc, r, y): the ring then runs
    /// rc -> y -> r. Returns the ghost of y -> r.
    fn drop_right_edge(&mut self, g: Ghost, pl: DVec2, pr: DVec2, split: DVec2) -> Option<Ghost> {
        let twin = self.sym(g.side);
        let tr = twin.tri();
        let y = self.apex(twin);
        if y == GHOST
            || lexicographic(self.pos(y), split) == Ordering::Less
            || incircle_ccw(pl, pr, self.pos(g.a), self.pos(y)) != CircleSide::Inside
        {
            return None;
        }
        let (rc, r) = (g.a, g.b);
        // twin = rc -> r with apex y; its outer sides r -> y and y -> rc.
        let region = self.rec(twin).region;
        let (r_y, r_y_flags) = (self.sym(twin.lnext()), self.side_flags(twin.lnext()));
        let (y_rc, y_rc_flags) = (self.sym(twin.lprev()), self.side_flags(twin.lprev()));
        let above = self.sym(g.side.lnext());
        let gt = g.t();
        // Slot g: the ghost of y -> r; its side (infinite) -> r is linked
        // when it joins the seam or the final hull.
        self.set_tri(gt, [r, y, GHOST], [0, 0, r_y_flags]);
        self.tris.unjournaled()[gt as usize].region = region;
        self.bond(EdgeRef::new(gt, 2), r_y);
        // Slot tr: the ghost of rc -> y.
        self.set_tri(tr, [y, rc, GHOST], [0, 0, y_rc_flags]);
        self.bond(EdgeRef::new(tr, 1), EdgeRef::new(gt, 0));
        self.bond(EdgeRef::new(tr, 0), above);
        self.bond(EdgeRef::new(tr, 2), y_rc);
        self.hull_len += 1;
        self.verts.unjournaled()[r as usize].tri = gt;
        self.verts.unjournaled()[rc as usize].tri = tr;
        self.verts.unjournaled()[y as usize].tri = gt;
        Some(self.ghost(gt))
    }
}
