//! The closing sweep: once no triangle is bad, every Steiner point is
//! tried once for deletion, and goes if its deletion leaves every triangle
//! it changed within the bounds and encroaching no subsegment. Refinement
//! inserts points for the triangles of the moment; later points often make
//! an earlier one redundant, and nothing in the insertion rules ever takes
//! it back.
//!
//! A free point (off every segment) goes by its Delaunay deletion; a point
//! on a segment inside one region by its deletion and the subsegment
//! between its two neighbours on the segment (the two pieces at it made
//! one again). Points on a boundary between regions or of the domain stay.
//!
//! The test is the mesh's own: the edit runs in a transaction and is
//! rolled back unless what it changed is good. Most free candidates fail,
//! so a simulation of their deletion in floating point (the hole's
//! Delaunay triangulation, ear by ear) turns them away first without
//! touching the mesh; it only filters, and the exact deletion decides.

use petal_mesh::{DVec2, EdgeRef, Mesh, MeshError, TriangleId, TriangleView, VertexId};
use petal_update::{Mode, Update};

use crate::geometry::{shape, AngleBounds};
use crate::{Cause, FastSet, Refiner, Role, SegmentSplits, SizeBounds, SteinerKind, Step};

/// Where the sweep stands.
#[derive(Debug, Default)]
pub(crate) enum Sweep {
    /// Refinement is still inserting.
    #[default]
    NotStarted,
    /// The candidates left, last first.
    Running(Vec<VertexId>),
    Done,
}

impl Refiner {
    /// The next deletion of the sweep, starting it if it has not started;
    /// `None` when it is over.
    pub(crate) fn sweep_step(&mut self) -> Result<Option<Step>, crate::RefineError> {
        if matches!(self.sweep, Sweep::NotStarted) {
            // Points placed for a size bound stay: one goes only if the d - 2
            // triangles of its hole hold the area of its d, and the area-only
            // square of the benches (525,309 such points) gave none for a
            // third more time.
            let mut candidates: Vec<VertexId> = self
                .mesh
                .vertices()
                .filter(|&v| self.role(v) != Role::Input && !self.roles.for_size(v.index()))
                .collect();
            candidates.reverse();
            self.sweep = Sweep::Running(candidates);
        }
        let Sweep::Running(mut candidates) = std::mem::take(&mut self.sweep) else {
            self.sweep = Sweep::Done;
            return Ok(None);
        };
        let mut step = None;
        while let Some(v) = candidates.pop() {
            // Earlier deletions never remove another candidate, but the
            // mesh may have been edited between steps.
            let Ok(point) = self.mesh.position(v) else {
                continue;
            };
            let removed = match self.role(v) {
                Role::Free => self.try_removal(v)?,
                Role::OnSegment(_) => self.try_segment_removal(v)?,
                Role::Input => false,
            };
            if removed {
                step = Some(Step {
                    vertex: v,
                    point,
                    kind: SteinerKind::Removed,
                    cause: Cause::Unneeded,
                });
                break;
            }
        }
        self.sweep = if step.is_some() {
            Sweep::Running(candidates)
        } else {
            Sweep::Done
        };
        Ok(step)
    }

    /// Deletes the free vertex `v` if its hole is good; whether it did.
    fn try_removal(&mut self, v: VertexId) -> Result<bool, crate::RefineError> {
        let mut buffers = std::mem::take(&mut self.removal_buffers);
        // The region matters only to a size bound (a free vertex's star
        // lies in one region: no constraint passes through it).
        let region = if self.sizes().any() {
            self.mesh.incident_triangles_into(v, &mut buffers.star)?;
            match buffers.star.first() {
                Some(&t) => self.mesh.triangle_region(t)?,
                None => {
                    self.removal_buffers = buffers;
                    return Ok(false);
                }
            }
        } else {
            0
        };
        self.mesh.vertex_neighbors_into(v, &mut buffers.ring)?;
        buffers.link.clear();
        for &r in &buffers.ring {
            buffers.link.push(self.mesh.position(r)?);
        }
        let removed = self.hole_could_be_good(&buffers.link, region, &mut buffers.order)
            && self.delete_if_hole_good(v, region, &mut buffers);
        self.removal_buffers = buffers;
        if removed {
            self.slots_reused = true;
            self.steiner -= 1;
            self.report.removed += 1;
        }
        Ok(removed)
    }

    /// Deletes the Steiner point `v` on a segment if the two subsegments at
    /// it can be one again: its deletion and the subsegment between its two
    /// neighbours on the segment, kept if every domain triangle that
    /// changed meets the bounds and encroaches no subsegment; whether it
    /// did. Only inside one region: a segment between regions, or of the
    /// domain's boundary, keeps its points.
    fn try_segment_removal(&mut self, v: VertexId) -> Result<bool, crate::RefineError> {
        // Its star in one region, not the outside: a segment inside the
        // domain (read before anything else: most segments bound it).
        let mut star = std::mem::take(&mut self.removal_buffers.star);
        self.mesh.incident_triangles_into(v, &mut star)?;
        let mut regions = star.iter().map(|&t| self.mesh.triangle_region(t));
        let first = regions.next().transpose()?;
        let mut inside = first.is_some_and(|r| r != Mesh::OUTSIDE_REGION);
        for r in regions {
            inside &= Some(r?) == first;
        }
        self.removal_buffers.star = star;
        if !inside || self.mesh.is_hull_vertex(v)? {
            return Ok(false);
        }
        let ends = self.mesh.constrained_neighbors(v)?;
        let [a, b] = ends[..] else { return Ok(false) };
        if self.is_protected([a, v]) || self.is_protected([v, b]) {
            return Ok(false);
        }
        let region = first.unwrap_or_default();
        if !self.sides_could_be_good(v, a, b, region)? {
            return Ok(false);
        }
        let marker = self.mesh.edge_marker(a, v)?;
        let sizes = SizeBounds::of(&self.options, &self.region_area, &self.unsuitable);
        let (angles, lens) = (self.angles, self.lens);
        let (splits, boundary) = (self.options.split_segments, &self.boundary);
        let removed = self
            .mesh
            .atomically(|m: &mut Mesh| -> Result<(), ()> {
                let ((), changes) = m.atomically_noting(|m: &mut Mesh| -> Result<(), ()> {
                    m.delete_vertex_and_constraints(v, Mode::Delaunay)
                        .map_err(|_| ())?;
                    m.insert_edge(a, b, Mode::Delaunay).map_err(|_| ())
                })?;
                // Rounding put v a little off the line a b: another vertex
                // may now split the edge, or a flip may have found it.
                match m.find_edge(a, b) {
                    Ok(Some(e)) if m.is_constrained(e) == Ok(true) => {}
                    _ => return Err(()),
                }
                m.set_edge_marker(a, b, marker).map_err(|_| ())?;
                for &t in &changes.triangles {
                    let view = m.triangle_view(t).map_err(|_| ())?;
                    if view.region != Mesh::OUTSIDE_REGION
                        && !good_and_clear(
                            &view,
                            view.region,
                            angles,
                            lens,
                            &sizes,
                            splits,
                            boundary,
                        )
                    {
                        return Err(());
                    }
                }
                Ok(())
            })
            .is_ok();
        if removed {
            self.slots_reused = true;
            self.steiner -= 1;
            self.report.removed += 1;
        }
        Ok(removed)
    }

    /// The floating-point filter for a segment point `v` between `a` and
    /// `b`: the subsegment `a b` cuts its hole in two, each side a polygon
    /// of the ring from one end to the other, triangulated as the hole of a
    /// deleted vertex is.
    fn sides_could_be_good(
        &mut self,
        v: VertexId,
        a: VertexId,
        b: VertexId,
        region: u32,
    ) -> Result<bool, crate::RefineError> {
        let mut buffers = std::mem::take(&mut self.removal_buffers);
        self.mesh.vertex_neighbors_into(v, &mut buffers.ring)?;
        let ring = &buffers.ring;
        let (Some(i), Some(j)) = (
            ring.iter().position(|&x| x == a),
            ring.iter().position(|&x| x == b),
        ) else {
            self.removal_buffers = buffers;
            return Ok(false);
        };
        let m = ring.len();
        let mut good = true;
        for (from, to) in [(i, j), (j, i)] {
            buffers.link.clear();
            let mut k = from;
            loop {
                buffers.link.push(self.mesh.position(ring[k])?);
                if k == to {
                    break;
                }
                k = (k + 1) % m;
            }
            good &= self.hole_could_be_good(&buffers.link, region, &mut buffers.order);
            if !good {
                break;
            }
        }
        self.removal_buffers = buffers;
        Ok(good)
    }

    /// The floating-point filter: whether deleting a vertex whose link is
    /// `link` (counter-clockwise) could leave a good hole. The hole's
    /// triangles share its area, so one is above the area bound if their
    /// mean is; then the hole is triangulated as the deletion would, by
    /// cutting ears whose circumcircle holds no other remaining link
    /// vertex, each ear tested as it is cut.
    fn hole_could_be_good(&self, link: &[DVec2], region: u32, order: &mut Vec<usize>) -> bool {
        let d = link.len();
        if d < 3 {
            return false;
        }
        let sizes = self.sizes();
        if let Some(bound) = sizes.bound(region) {
            // From the first link vertex: no cancellation far from the origin.
            let o = link[0];
            let area2: f64 = (1..d - 1)
                .map(|i| (link[i] - o).perp_dot(link[i + 1] - o))
                .sum();
            if area2 * 0.5 > bound * (d - 2) as f64 {
                return false;
            }
        }
        let good = |p: [DVec2; 3]| {
            let s = shape(p);
            s.area2 > 0.0 && self.angles.admit(p, &s) && !sizes.too_big(region, p, s.area2)
        };
        order.clear();
        order.extend(0..d);
        while order.len() > 3 {
            let m = order.len();
            let ear = (0..m).find(|&i| {
                let [a, b, c] = [order[(i + m - 1) % m], order[i], order[(i + 1) % m]];
                let (pa, pb, pc) = (link[a], link[b], link[c]);
                (pb - pa).perp_dot(pc - pa) > 0.0
                    && order
                        .iter()
                        .all(|&j| j == a || j == b || j == c || !in_circle(pa, pb, pc, link[j]))
            });
            // Rounding found no ear: leave the decision to the mesh.
            let Some(i) = ear else { return true };
            let [a, b, c] = [order[(i + m - 1) % m], order[i], order[(i + 1) % m]];
            if !good([link[a], link[b], link[c]]) {
                return false;
            }
            order.remove(i);
        }
        good([link[order[0]], link[order[1]], link[order[2]]])
    }

    /// Deletes `v` (the constrained Delaunay deletion) in a transaction,
    /// kept only if every triangle of its hole meets the bounds and none
    /// encroaches a subsegment on its side; whether it was kept.
    fn delete_if_hole_good(
        &mut self,
        v: VertexId,
        region: u32,
        buffers: &mut RemovalBuffers,
    ) -> bool {
        let sizes = SizeBounds::of(&self.options, &self.region_area, &self.unsuitable);
        let (angles, lens) = (self.angles, self.lens);
        let (splits, boundary) = (self.options.split_segments, &self.boundary);
        let RemovalBuffers {
            ring, hole, sides, ..
        } = buffers;
        self.mesh
            .atomically(|m: &mut Mesh| -> Result<(), ()> {
                m.delete_vertex(v, Mode::Delaunay).map_err(|_| ())?;
                hole_triangles(m, ring, hole, sides).map_err(|_| ())?;
                for &(t, _) in hole.iter() {
                    let view = m.triangle_view(t).map_err(|_| ())?;
                    if !good_and_clear(&view, region, angles, lens, &sizes, splits, boundary) {
                        return Err(());
                    }
                }
                Ok(())
            })
            .is_ok()
    }
}

/// Whether a domain triangle read as `view` meets every bound and none of
/// its constrained sides (not protected) is encroached by its apex.
fn good_and_clear(
    view: &TriangleView,
    region: u32,
    angles: AngleBounds,
    lens: Option<f64>,
    sizes: &SizeBounds,
    splits: SegmentSplits,
    boundary: &FastSet<[VertexId; 2]>,
) -> bool {
    let p = view.points;
    let s = shape(p);
    if !(s.area2 > 0.0 && angles.admit(p, &s) && !sizes.too_big(region, p, s.area2)) {
        return false;
    }
    !(0..3).any(|k| {
        let ends = [view.corners[(k + 1) % 3], view.corners[(k + 2) % 3]];
        view.constrained[k]
            && !crate::is_protected(splits, boundary, ends)
            && crate::encroaches(lens, p[(k + 1) % 3], p[(k + 2) % 3], p[k])
    })
}

/// Whether `d` is inside the circle through `a b c` (counter-clockwise),
/// in floating point: the filter's test, never the mesh's.
fn in_circle(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (u, w, x) = (a - d, b - d, c - d);
    let det = u.length_squared() * w.perp_dot(x) - w.length_squared() * u.perp_dot(x)
        + x.length_squared() * u.perp_dot(w);
    det > 0.0
}

/// What a removal attempt works in, kept between attempts.
#[derive(Default)]
pub(crate) struct RemovalBuffers {
    star: Vec<TriangleId>,
    ring: Vec<VertexId>,
    link: Vec<DVec2>,
    order: Vec<usize>,
    hole: Vec<(TriangleId, [VertexId; 3])>,
    sides: Vec<EdgeRef>,
}

/// The triangles that fill the hole a deleted vertex left, `ring` its ring
/// (counter-clockwise), in `hole`: from the triangle left of the first ring
/// edge, every triangle reached across edges that are not ring edges.
pub(crate) fn hole_triangles(
    mesh: &Mesh,
    ring: &[VertexId],
    hole: &mut Vec<(TriangleId, [VertexId; 3])>,
    stack: &mut Vec<EdgeRef>,
) -> Result<(), MeshError> {
    hole.clear();
    stack.clear();
    let m = ring.len();
    let Some(first) = mesh.find_edge(ring[0], ring[1 % m])? else {
        return Ok(());
    };
    let is_ring_edge = |[x, y]: [VertexId; 2]| {
        ring.iter()
            .position(|&r| r == x)
            .is_some_and(|i| ring[(i + 1) % m] == y)
    };
    stack.push(first);
    // A hole of m ring vertices holds m - 2 triangles.
    while let Some(side) = stack.pop() {
        let t = side.triangle();
        if hole.len() >= m || hole.iter().any(|&(u, _)| u == t) {
            continue;
        }
        hole.push((t, mesh.triangle_vertices(t)?));
        for next in [side.lnext(), side.lprev()] {
            if !is_ring_edge(mesh.edge_vertices(next)?) {
                if let Some(across) = mesh.twin(next)? {
                    stack.push(across);
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::in_circle;
    use petal_mesh::DVec2;

    #[test]
    fn the_filters_circle_test_agrees_with_robust_away_from_the_circle() {
        let (a, b, c) = (
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
        );
        for (d, inside) in [
            (DVec2::new(0.5, 0.5), true),
            (DVec2::new(0.9, 0.9), true),
            (DVec2::new(1.1, 1.1), false),
            (DVec2::new(-0.5, -0.5), false),
        ] {
            let exact = robust::incircle(
                robust::Coord { x: a.x, y: a.y },
                robust::Coord { x: b.x, y: b.y },
                robust::Coord { x: c.x, y: c.y },
                robust::Coord { x: d.x, y: d.y },
            ) > 0.0;
            assert_eq!(in_circle(a, b, c, d), inside);
            assert_eq!(exact, inside);
        }
    }
}
