//! aCute's relocation (Erten and Üngör, "Quality triangulations with
//! locally optimal Steiner points", 2009): before a bad triangle gets a new
//! point, one of its free corners (a Steiner point off every segment) may
//! move instead, to a point `b` in the feasible regions of all the edges
//! of its link (each edge's petal and wedge: where the triangle on that
//! edge has every angle at the bound or above), where every triangle of
//! its new star is good. The mesh then keeps its size and loses a bad
//! triangle.
//!
//! The region is the intersection itself, clipped as a convex polygon, and
//! `b` its centroid. An earlier search projected the vertex onto the
//! petals in turn and ignored the wedges: on a smooth curve of 1e4
//! vertices refinement then reached 38 degrees and ran to the Steiner cap
//! at 40, where the clipped region reaches 40 with 52,906 points.
//!
//! The move is one transaction of the mesh: the vertex moves in place
//! (Lawson's flips from its star; or, where `b` is outside its link's
//! kernel, the constrained Delaunay deletion and an insertion), and the
//! new star is checked; anything short of a good star rolls the mesh back
//! to exactly what it was.

use petal_mesh::edit::{Edit, InPlace, SteinerOutcome};
use petal_mesh::{DVec2, Mesh, TriangleId, VertexId};
use petal_update::{Mode, Update};

use crate::geometry::shape;
use crate::{Cause, Refiner, Role, SteinerKind, Step};

impl Refiner {
    /// Tries to relocate one of the free vertices `which` of the bad
    /// triangle `corners`; the step if one moved.
    /// `region`: the bad triangle's, which is every star triangle's of a
    /// free corner (no constraint passes through a free vertex).
    pub(crate) fn try_relocation(
        &mut self,
        which: &[VertexId],
        corners: [VertexId; 3],
        region: u32,
    ) -> Result<Option<Step>, crate::RefineError> {
        for &a in which {
            // Free vertices are inside the domain, whose hull edges are
            // segments: never on the hull.
            if self.role(a) != Role::Free {
                continue;
            }
            let mut buffers = std::mem::take(&mut self.relocation_buffers);
            let found = self.feasible_place(a, &mut buffers);
            // Copies only for the few attempts that go on to a move.
            let place = found.map(|b| b.map(|b| (b, buffers.ring.clone(), buffers.link.clone())));
            self.relocation_buffers = buffers;
            let Some((b, ring, link)) = place? else {
                continue;
            };
            // The fan from b over the link must be good before the mesh is
            // touched (the new star is that fan when it is Delaunay).
            let fan_good = (0..link.len())
                .all(|i| self.meets_bounds(region, [b, link[i], link[(i + 1) % link.len()]]));
            if !fan_good {
                continue;
            }
            if let Some((v, written)) = self.move_vertex(a, b, &ring)? {
                self.relocations += 1;
                self.slots_reused = true;
                self.report.relocated += 1;
                self.set_role(v, Role::Free);
                // The triangles the move wrote: the new star, what is left
                // of the deletion's hole, and the neighbours whose links
                // were rewritten. No other triangle changed shape or apex.
                for t in written {
                    self.consider_with_subsegments(t)?;
                }
                return Ok(Some(Step {
                    vertex: v,
                    point: b,
                    kind: SteinerKind::Relocated,
                    cause: Cause::BadTriangle(corners),
                }));
            }
        }
        Ok(None)
    }

    /// Where the free vertex `a` may move: a point of its link's feasible
    /// region, its ring and link left in `buffers`; `None` if the region
    /// is empty.
    fn feasible_place(
        &self,
        a: VertexId,
        buffers: &mut RelocationBuffers,
    ) -> Result<Option<DVec2>, crate::RefineError> {
        self.mesh.vertex_neighbors_into(a, &mut buffers.ring)?;
        if buffers.ring.len() < 3 {
            return Ok(None);
        }
        buffers.link.clear();
        for &v in &buffers.ring {
            buffers.link.push(self.mesh.position(v)?);
        }
        Ok(self
            .feasible
            .point(&buffers.link, &mut buffers.polygon, &mut buffers.scratch))
    }

    /// Whether a triangle with these corners in `region` meets every bound.
    pub(crate) fn meets_bounds(&self, region: u32, points: [DVec2; 3]) -> bool {
        let s = shape(points);
        s.area2 > 0.0 && self.angles.admit(points, &s) && !self.too_big(region, points, &s)
    }

    /// Moves `a` to `b` in one transaction, kept only if the new star is
    /// good and encroaches no subsegment; the vertex at `b` and the finite
    /// triangles the move changed. In place where the mesh can (`b` inside
    /// the kernel of `a`'s link, as the feasible region's points nearly
    /// always are: Lawson's flips then give the same constrained Delaunay
    /// triangulation); else `a` is deleted and `b` inserted.
    fn move_vertex(
        &mut self,
        a: VertexId,
        b: DVec2,
        ring: &[VertexId],
    ) -> Result<Option<(VertexId, Vec<TriangleId>)>, crate::RefineError> {
        let lens = self.lens;
        let splits = self.options.split_segments;
        let boundary = &self.boundary;
        let scratch = &mut self.scratch;
        let angles = self.angles;
        let moved = self
            .mesh
            .atomically_noting(|m: &mut Mesh| -> Result<VertexId, ()> {
                let mut encroaching = |ends: [VertexId; 2], [p, q]: [DVec2; 2]| {
                    !crate::is_protected(splits, boundary, ends) && crate::encroaches(lens, p, q, b)
                };
                // Angles only here (the caller checked areas on the fan).
                let good = |p: [DVec2; 3]| angles.admit(p, &shape(p));
                if m.move_interior_vertex_delaunay(a, b).map_err(|_| ())? == InPlace::Done {
                    m.incident_triangles_into(a, &mut scratch.new_triangles)
                        .map_err(|_| ())?;
                    // The star's sides opposite `a` are its cavity's
                    // boundary had `b` been inserted: Ruppert's rule holds
                    // for the constraints among them.
                    let star_clear = scratch.new_triangles.iter().all(|&t| {
                        m.triangle_view(t).is_ok_and(|view| {
                            let Some(k) = view.corners.iter().position(|&c| c == a) else {
                                return false;
                            };
                            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                            good(view.points)
                                && !(view.constrained[k]
                                    && encroaching(
                                        [view.corners[i], view.corners[j]],
                                        [view.points[i], view.points[j]],
                                    ))
                        })
                    });
                    return if star_clear { Ok(a) } else { Err(()) };
                }
                m.delete_vertex(a, Mode::Delaunay).map_err(|_| ())?;
                let start = m
                    .incident_triangles(ring[0])
                    .map_err(|_| ())?
                    .into_iter()
                    .find(|&t| {
                        m.triangle_region(t)
                            .is_ok_and(|r| r != Mesh::OUTSIDE_REGION)
                    })
                    .ok_or(())?;
                match m.insert_steiner(b, start, &mut encroaching, scratch) {
                    Ok(SteinerOutcome::Inserted(v)) => {
                        let star_good = scratch
                            .new_triangles
                            .iter()
                            .all(|&t| m.triangle_points(t).is_ok_and(good));
                        if star_good {
                            Ok(v)
                        } else {
                            Err(())
                        }
                    }
                    _ => Err(()),
                }
            });
        Ok(moved.ok().map(|(v, changes)| (v, changes.triangles)))
    }
}

/// What a relocation attempt works in, kept by the refiner between
/// attempts (most attempts end with an empty region, and allocating four
/// lists each time was a tenth of their cost).
#[derive(Default)]
pub(crate) struct RelocationBuffers {
    ring: Vec<VertexId>,
    link: Vec<DVec2>,
    polygon: Vec<DVec2>,
    scratch: Vec<DVec2>,
}

/// Where a new vertex may go for the triangles on the edges of its link
/// to meet an angle bound: Erten and Üngör's feasible region of each edge
/// `a -> b` (the new vertex on its left), the intersection of its petal
/// (the angle at the vertex) and its wedge (the angles at `a` and `b`).
///
/// Every piece is convex, so their intersection over a link is the link's
/// bounding box clipped by half-planes: each wedge's two sides, and the
/// chords of a polygon inscribed in the petal's arc between them (inside
/// the disk, so on the safe side). The wedge's sides meet the petal's
/// circle where the triangle's angle at `b` or `a` is the bound, which is
/// where the arc `2 angle` from `a` and `b` ends: only the arc between
/// those two points, `360 - 6 angle` degrees, needs chords.
pub(crate) struct FeasibleRegion {
    /// The bound's cosine and sine.
    turn: DVec2,
    /// Cosine and sine of `2 angle`: from `b` (round the petal's centre)
    /// to where the arc that needs chords begins.
    arc_start: DVec2,
    /// Cosine and sine of one chord's angle at the centre.
    arc_step: DVec2,
    /// `cot(angle)`: how far the centre is from the edge, in half-lengths.
    cot: f64,
    /// Whether the bound is below 60 degrees (else no triangle meets it).
    possible: bool,
    /// `cos(2 angle)`: the link's angle at each of its vertices holds two
    /// fan triangles' angles, so it must be at least twice the bound.
    cos_twice: f64,
}

/// How many chords stand for each petal's arc: over the arc's 120 degrees
/// at 40 degrees, a chord of 30 degrees strays 3.4% of the radius inside.
const ARC_CHORDS: usize = 4;

impl FeasibleRegion {
    /// For the bound `angle` (radians).
    pub(crate) fn new(angle: f64) -> FeasibleRegion {
        let arc = std::f64::consts::TAU - 6.0 * angle;
        FeasibleRegion {
            turn: DVec2::from_angle(angle),
            arc_start: DVec2::from_angle(2.0 * angle),
            arc_step: DVec2::from_angle(arc / ARC_CHORDS as f64),
            cot: 1.0 / angle.tan(),
            cos_twice: (2.0 * angle).cos(),
            possible: arc > 0.0,
        }
    }

    /// A point where every triangle of the fan over `link` (`link[i] ->
    /// link[i + 1]`, counter-clockwise round the vertex) meets the bound:
    /// the centroid of the regions' intersection, as far inside it as the
    /// shape allows; `None` if it is empty.
    fn point(
        &self,
        link: &[DVec2],
        polygon: &mut Vec<DVec2>,
        scratch: &mut Vec<DVec2>,
    ) -> Option<DVec2> {
        if !self.possible || !self.link_angles_allow(link) {
            return None;
        }
        let (lo, hi) = link.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        polygon.clear();
        polygon.extend([lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y)]);
        let back = DVec2::new(self.turn.x, -self.turn.y);
        let edges = || (0..link.len()).map(|i| (link[i], link[(i + 1) % link.len()]));
        // The wedges first, for every edge: two clips each against the
        // petal's four, and they empty most regions on their own.
        for (a, b) in edges() {
            let u = b - a;
            // The angle at a: left of the ray from a turned by the bound
            // from a -> b. The angle at b: right of the ray from b turned
            // back by it from b -> a.
            clip(polygon, scratch, a, a + self.turn.rotate(u));
            clip(polygon, scratch, b + back.rotate(-u), b);
            if polygon.len() < 3 {
                return None;
            }
        }
        for (a, b) in edges() {
            let u = b - a;
            // The petal: its centre on the left of a -> b, cot(angle) half
            // lengths from the midpoint; the chords from 2 angle past b.
            let centre = (a + b) * 0.5 + DVec2::new(-u.y, u.x) * (0.5 * self.cot);
            let mut corner = centre + self.arc_start.rotate(b - centre);
            for _ in 0..ARC_CHORDS {
                let next = centre + self.arc_step.rotate(corner - centre);
                clip(polygon, scratch, corner, next);
                corner = next;
            }
            if polygon.len() < 3 {
                return None;
            }
        }
        centroid(polygon).filter(|b| b.is_finite())
    }

    /// Whether every angle of the link (inside it, at its vertices) is at
    /// least twice the bound: needed for a non-empty region and much
    /// cheaper than clipping, which most links fail (94% of the attempts
    /// on the smooth curve at q40 find the region empty).
    fn link_angles_allow(&self, link: &[DVec2]) -> bool {
        let n = link.len();
        (0..n).all(|i| {
            let (prev, at, next) = (link[(i + n - 1) % n], link[i], link[(i + 1) % n]);
            let (to_next, to_prev) = (next - at, prev - at);
            // Inside the link is on the left of prev -> at -> next: the
            // angle turns counter-clockwise from to_next to to_prev.
            let reflex = to_next.perp_dot(to_prev) < 0.0;
            reflex
                || to_next.dot(to_prev)
                    <= self.cos_twice * (to_next.length_squared() * to_prev.length_squared()).sqrt()
        })
    }
}

/// Clips the convex polygon `region` to the left of the line `from -> to`
/// (Sutherland and Hodgman, one edge).
fn clip(region: &mut Vec<DVec2>, scratch: &mut Vec<DVec2>, from: DVec2, to: DVec2) {
    let d = to - from;
    let side = |x: DVec2| d.perp_dot(x - from);
    // Most clips (the petals' chords once the wedges have cut the region
    // down) leave every corner inside: one pass of tests, no copy.
    if region.iter().all(|&p| side(p) > 0.0) {
        return;
    }
    scratch.clear();
    let Some(&first) = region.first() else {
        return;
    };
    // The edges in order from the first corner, as the centroid's fan
    // starts there.
    let (mut p, mut sp) = (first, side(first));
    for &q in region[1..].iter().chain(std::iter::once(&first)) {
        let sq = side(q);
        if sp > 0.0 {
            scratch.push(p);
        }
        if (sp > 0.0) != (sq > 0.0) && sp != sq {
            let t = sp / (sp - sq);
            scratch.push(p + (q - p) * t);
        }
        (p, sp) = (q, sq);
    }
    std::mem::swap(region, scratch);
}

/// The centroid of a convex polygon of positive area.
fn centroid(poly: &[DVec2]) -> Option<DVec2> {
    let o = poly[0];
    let (mut area2, mut sum) = (0.0, DVec2::ZERO);
    for w in poly[1..].windows(2) {
        let a = (w[0] - o).perp_dot(w[1] - o);
        area2 += a;
        sum += (o + w[0] + w[1]) * (a / 3.0);
    }
    (area2 > 0.0).then(|| sum / area2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The smallest angle of the fan from `b` over `link`, in degrees, by
    /// `atan2` of each corner (no code shared with the region).
    fn fan_min_angle(b: DVec2, link: &[DVec2]) -> f64 {
        let mut least = 180.0f64;
        for i in 0..link.len() {
            let t = [b, link[i], link[(i + 1) % link.len()]];
            if (t[1] - t[0]).perp_dot(t[2] - t[0]) <= 0.0 {
                return 0.0;
            }
            for k in 0..3 {
                let (u, w) = (t[(k + 1) % 3] - t[k], t[(k + 2) % 3] - t[k]);
                least = least.min(u.perp_dot(w).abs().atan2(u.dot(w)).to_degrees());
            }
        }
        least
    }

    /// Rings of 4 to 9 vertices at random radii and spacing round the
    /// origin, each tried at several bounds against a grid search of its
    /// bounding box: a point the region gives makes every fan triangle
    /// meet the bound, and where the grid finds a point 3 degrees better
    /// than the bound the region is not empty.
    #[test]
    fn the_region_holds_every_good_point_and_only_good_points() {
        let mut seed = 11u64;
        let mut unit = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut found, mut empty) = (0, 0);
        for _ in 0..300 {
            let n = 4 + (unit() * 6.0) as usize;
            let mut turns: Vec<f64> = (0..n).map(|_| 0.5 + unit()).collect();
            let total: f64 = turns.iter().sum();
            let mut at = unit() * std::f64::consts::TAU;
            let link: Vec<DVec2> = turns
                .iter_mut()
                .map(|t| {
                    at += *t / total * std::f64::consts::TAU;
                    DVec2::new(at.cos(), at.sin()) * (0.6 + 0.8 * unit())
                })
                .collect();
            for bound in [20.0f64, 30.0, 36.0, 40.0, 44.0] {
                let region = FeasibleRegion::new(bound.to_radians());
                let (mut polygon, mut scratch) = (Vec::new(), Vec::new());
                let point = region.point(&link, &mut polygon, &mut scratch);
                let grid_best = (0..=60)
                    .flat_map(|i| (0..=60).map(move |j| (i, j)))
                    .map(|(i, j)| {
                        let b =
                            DVec2::new(-1.4 + 2.8 * i as f64 / 60.0, -1.4 + 2.8 * j as f64 / 60.0);
                        fan_min_angle(b, &link)
                    })
                    .fold(0.0f64, f64::max);
                match point {
                    Some(b) => {
                        found += 1;
                        let least = fan_min_angle(b, &link);
                        assert!(
                            least >= bound - 1e-9,
                            "{link:?} at {bound}: {b} gives {least}"
                        );
                    }
                    None => {
                        empty += 1;
                        assert!(
                            grid_best < bound + 3.0,
                            "{link:?} at {bound}: empty, but a grid point gives {grid_best}"
                        );
                    }
                }
            }
        }
        assert!(found > 100 && empty > 100, "{found} found, {empty} empty");
    }

    /// At 60 degrees and above no triangle meets the bound.
    #[test]
    fn no_region_at_sixty_degrees() {
        let hexagon: Vec<DVec2> = (0..6)
            .map(|k| {
                let a = k as f64 * std::f64::consts::FRAC_PI_3;
                DVec2::new(a.cos(), a.sin())
            })
            .collect();
        let (mut polygon, mut scratch) = (Vec::new(), Vec::new());
        let near = FeasibleRegion::new(59.0f64.to_radians());
        let b = near
            .point(&hexagon, &mut polygon, &mut scratch)
            .expect("the centre");
        assert!(b.length() < 1e-2, "{b}");
        let at = FeasibleRegion::new(60.0f64.to_radians());
        assert_eq!(at.point(&hexagon, &mut polygon, &mut scratch), None);
    }
}
