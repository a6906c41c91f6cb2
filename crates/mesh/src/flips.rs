//! Insertion by flips (Lawson's): the bulk build's path for a point strictly
//! inside a finite triangle or an edge between two. The triangle is split
//! in three (the two in four), and each edge opposite the new vertex is
//! flipped while the vertex lies strictly inside the circle of the
//! triangle across it. Points outside the hull or on it take the cavity
//! path.
//!
//! The result is the Bowyer–Watson insertion's, triangle for triangle: a
//! flip removes the triangle across an edge only when the new point is
//! strictly inside its circle (in conflict), and none in conflict can stay
//! in the Delaunay triangulation the flips end at. What differs is the
//! work: no cavity list, no boundary list, each record written where it
//! is, and about three flips per point on average.

use petal_predicates::{incircle_ccw, CircleSide};

use crate::handles::EdgeRef;
use crate::mesh::Mesh;
use crate::records::Tri;

impl Mesh {
    /// Inserts raw vertex `v` (allocated, with no triangle yet), whose point
    /// lies strictly inside the finite triangle `t`, in a mesh without
    /// constraints that is Delaunay; `stack` is scratch.
    pub(crate) fn insert_by_flips(&mut self, v: u32, t: u32, stack: &mut Vec<EdgeRef>) {
        let old = self.tris[t as usize];
        debug_assert!(!old.is_ghost() && old.flags == [0; 3]);
        let [a, b, c] = old.v;
        let [across_a, across_b, across_c] = old.n;
        // t becomes (a, b, v); u is (b, c, v) and w is (c, a, v). In each,
        // side 2 (opposite v) is an edge of the old triangle, side 0 leads
        // to the next triangle counter-clockwise round v, side 1 to the
        // previous one.
        let u = self.new_tri_slot();
        let w = self.new_tri_slot();
        let side = EdgeRef::new;
        self.put_star_triangle(t, [a, b, v], [u, w], across_c, &old);
        self.put_star_triangle(u, [b, c, v], [w, t], across_a, &old);
        self.put_star_triangle(w, [c, a, v], [t, u], across_b, &old);
        // `c` may have named `t`, which no longer has it.
        self.vert_mut(c as usize).tri = u;
        self.vert_mut(v as usize).tri = t;
        self.live_tris += 2;
        stack.clear();
        stack.extend([side(t, 2), side(u, 2), side(w, 2)]);
        self.flip_round(v, stack);
        // Every flip keeps `v` in both of its triangles, so `t` still has it.
        self.walk_hint.set(t);
    }

    /// [`Mesh::insert_by_flips`] for a point strictly inside the edge `e`
    /// between two finite triangles, which become four; `false`, with
    /// nothing changed, when a side of `e` is outside the hull (the
    /// cavity path takes those).
    pub(crate) fn split_by_flips(&mut self, v: u32, e: EdgeRef, stack: &mut Vec<EdgeRef>) -> bool {
        let twin = self.sym(e);
        let (left, right) = (*self.rec(e), *self.rec(twin));
        if left.is_ghost() || right.is_ghost() {
            return false;
        }
        debug_assert!(left.flags == [0; 3] && right.flags == [0; 3]);
        // e = a -> b in (a, b, c); twin = b -> a in (b, a, d). Across the
        // other sides: b -> c and c -> a of the left, a -> d and d -> b of
        // the right.
        let (c, a, b, d) = (self.apex(e), self.org(e), self.dest(e), self.apex(twin));
        let [across_a, across_b] = [e.lnext(), e.lprev()].map(|o| self.sym(o));
        let [across_b_right, across_a_right] = [twin.lnext(), twin.lprev()].map(|o| self.sym(o));
        // Round v counter-clockwise: (b, c, v), (c, a, v), (a, d, v),
        // (d, b, v), each with side 2 on the old triangles' boundary.
        let (t, u) = (e.tri(), twin.tri());
        let (bc, da) = (self.new_tri_slot(), self.new_tri_slot());
        let side = EdgeRef::new;
        self.put_star_triangle(bc, [b, c, v], [t, da], across_a, &left);
        self.put_star_triangle(t, [c, a, v], [u, bc], across_b, &left);
        self.put_star_triangle(u, [a, d, v], [da, t], across_b_right, &right);
        self.put_star_triangle(da, [d, b, v], [bc, u], across_a_right, &right);
        // `b` may have named either old triangle, neither of which has it.
        self.vert_mut(b as usize).tri = bc;
        self.vert_mut(v as usize).tri = t;
        self.live_tris += 2;
        stack.clear();
        stack.extend([side(bc, 2), side(t, 2), side(u, 2), side(da, 2)]);
        self.flip_round(v, stack);
        self.walk_hint.set(t);
        true
    }

    /// Writes triangle `slot` as `corners`, `(x, y, v)` of the new vertex
    /// `v`'s star: side 0 to the next triangle counter-clockwise round `v`,
    /// side 1 to the previous one, side 2 to `outer` (linked back), with
    /// the state and region of the old triangle `from` it was cut from.
    #[inline(always)]
    fn put_star_triangle(
        &mut self,
        slot: u32,
        corners: [u32; 3],
        [next, prev]: [u32; 2],
        outer: EdgeRef,
        from: &Tri,
    ) {
        *self.tri_mut(slot as usize) = Tri {
            v: corners,
            n: [EdgeRef::new(next, 1), EdgeRef::new(prev, 0), outer],
            flags: [0; 3],
            state: from.state,
            region: from.region,
        };
        self.set_sym(outer, EdgeRef::new(slot, 2));
    }

    /// Lawson's flips round the new vertex `v`: each side on `stack` is
    /// opposite `v` in a triangle of its star.
    #[inline(always)]
    fn flip_round(&mut self, v: u32, stack: &mut Vec<EdgeRef>) {
        let p = self.pos(v);
        while let Some(e) = stack.pop() {
            // `e` is the side opposite `v` of a triangle of its star.
            let twin = self.sym(e);
            let across = self.rec(twin);
            if across.is_ghost() {
                continue;
            }
            let [x, y, z] = across.v.map(|q| self.pos(q));
            if incircle_ccw(x, y, z, p) == CircleSide::Inside {
                // The flip makes (v, org, far) and (far, dest, v): their
                // sides opposite `v` are the two to test next.
                let [first, last] = self.flip_in_build(e);
                stack.extend([first, last]);
            }
        }
    }

    /// [`Mesh::flip`] for a mesh with no constraint, flag or marker, where
    /// only the two sides opposite the apex of `e` are wanted back: `e` is
    /// `a -> b` in `(c, a, b)`, across from `(d, b, a)`; they become
    /// `(c, a, d)` and `(d, b, c)`, and the sides returned are `a -> d` and
    /// `d -> b`.
    #[inline(always)]
    fn flip_in_build(&mut self, e: EdgeRef) -> [EdgeRef; 2] {
        let twin = self.sym(e);
        let (t, u) = (e.tri(), twin.tri());
        let (c, a, b, d) = (self.apex(e), self.org(e), self.dest(e), self.apex(twin));
        let [bc, ca] = [e.lnext(), e.lprev()].map(|o| self.sym(o));
        let [ad, db] = [twin.lnext(), twin.lprev()].map(|o| self.sym(o));
        let side = EdgeRef::new;
        {
            let nt = self.tri_mut(t as usize);
            nt.v = [c, a, d];
            nt.n = [ad, side(u, 1), ca];
        }
        {
            let nu = self.tri_mut(u as usize);
            nu.v = [d, b, c];
            nu.n = [bc, side(t, 1), db];
        }
        self.set_sym(ad, side(t, 0));
        self.set_sym(ca, side(t, 2));
        self.set_sym(bc, side(u, 0));
        self.set_sym(db, side(u, 2));
        self.vert_mut(a as usize).tri = t;
        self.vert_mut(b as usize).tri = u;
        [side(t, 0), side(u, 2)]
    }
}

#[cfg(test)]
mod tests {
    use petal_predicates::DVec2;
    use proptest::prelude::*;

    use crate::mesh::Mesh;
    use crate::sort::brio_order;

    /// The build by flips and the build by cavities, in the same order,
    /// make the same triangles (canonical text: sorted, slot-free).
    fn same_both_ways(points: &[DVec2]) {
        let order = brio_order(points);
        let (flips, same_as) = Mesh::incremental_by(points, &order, true);
        let (cavities, same_as_too) = Mesh::incremental_by(points, &order, false);
        assert_eq!(same_as, same_as_too);
        let [flips, cavities] = [flips, cavities].map(|m| m.finish(&order, &same_as).mesh);
        flips.check().unwrap();
        assert_eq!(flips.canonical_text(), cavities.canonical_text());
    }

    #[test]
    fn a_cocircular_grid_and_collinear_runs_give_the_cavities_triangles() {
        let grid: Vec<DVec2> = (0..900)
            .map(|i| DVec2::new(f64::from(i % 30), f64::from(i / 30)))
            .collect();
        same_both_ways(&grid);
        let mut runs: Vec<DVec2> = (0..300)
            .map(|i| DVec2::new(f64::from(i) / 299.0, 0.5))
            .collect();
        runs.extend((0..200).map(|i| DVec2::new(0.25, f64::from(i) / 199.0)));
        runs.extend(
            (0..50)
                .map(|i| DVec2::new(f64::from(i * 7 % 50) / 50.0, f64::from(i * 13 % 50) / 50.0)),
        );
        same_both_ways(&runs);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        #[test]
        fn lattice_points_give_the_cavities_triangles(
            points in prop::collection::vec((0i32..24, 0i32..24), 3..400),
            scale in prop::sample::select(vec![1.0, 1e-9, 3.7e7]),
        ) {
            let points: Vec<DVec2> = points
                .iter()
                .map(|&(x, y)| DVec2::new(f64::from(x), f64::from(y)) * scale)
                .collect();
            same_both_ways(&points);
        }
    }
}
