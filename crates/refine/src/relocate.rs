//! aCute's relocation (Erten and Üngör, "Quality triangulations with
//! locally optimal Steiner points", 2009): before a bad triangle gets a new
//! point, one of its free corners (a Steiner point off every segment) may
//! move instead, to a point `b` inside the petals of all the edges of its
//! link, where every triangle of its new star is good. The mesh then keeps
//! its size and loses a bad triangle.
//!
//! The move is one transaction of the mesh: the vertex is deleted (the
//! constrained Delaunay deletion), `b` is inserted, and the new star is
//! checked; anything short of a good star rolls the mesh back to exactly
//! what it was.

use petal_mesh::edit::{Edit, SteinerOutcome};
use petal_mesh::{DVec2, Mesh, TriangleId, VertexId};
use petal_update::{Mode, Update};

use crate::geometry::shape;
use crate::petal::Petal;
use crate::{Cause, Refiner, Role, SteinerKind, Step};

/// Rounds of projection onto the petals in search of a point in all.
const ROUNDS: usize = 6;

impl Refiner {
    /// Tries to relocate a free corner of the bad triangle `corners`;
    /// the step if one moved.
    /// `region`: the bad triangle's, which is every star triangle's of a
    /// free corner (no constraint passes through a free vertex).
    pub(crate) fn try_relocation(
        &mut self,
        corners: [VertexId; 3],
        region: u32,
    ) -> Result<Option<Step>, crate::RefineError> {
        for a in corners {
            // Free vertices are inside the domain, whose hull edges are
            // segments: never on the hull.
            if self.role(a) != Role::Free {
                continue;
            }
            let ring = self.mesh.vertex_neighbors(a)?;
            if ring.len() < 3 {
                continue;
            }
            let link: Vec<DVec2> = ring
                .iter()
                .map(|&v| self.mesh.position(v))
                .collect::<Result<_, _>>()?;
            let start = self.mesh.position(a)?;
            let Some(b) = point_in_petals(&link, start, self.petal_tan_half) else {
                continue;
            };
            // The fan from b over the link must be good before the mesh is
            // touched (the new star is that fan when it is Delaunay).
            let fan_good = (0..link.len())
                .all(|i| self.meets_bounds(region, [b, link[i], link[(i + 1) % link.len()]]));
            if !fan_good {
                continue;
            }
            if let Some(v) = self.move_vertex(a, b, &ring)? {
                self.relocations += 1;
                self.slots_reused = true;
                self.report.relocated += 1;
                self.set_role(v, Role::Free);
                // Everything around the link may have changed.
                let mut touched: Vec<TriangleId> = Vec::new();
                for &x in ring.iter().chain(std::iter::once(&v)) {
                    for t in self.mesh.incident_triangles(x)? {
                        if !touched.contains(&t) {
                            touched.push(t);
                        }
                    }
                }
                for t in touched {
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

    /// Whether a triangle with these corners in `region` meets every bound.
    pub(crate) fn meets_bounds(&self, region: u32, points: [DVec2; 3]) -> bool {
        let s = shape(points);
        s.area2 > 0.0 && self.angles.admit(points, &s) && !self.too_big(region, points, &s)
    }

    /// Deletes `a` and inserts `b` in one transaction, kept only if the
    /// new star is good and encroaches no subsegment; the new vertex.
    fn move_vertex(
        &mut self,
        a: VertexId,
        b: DVec2,
        ring: &[VertexId],
    ) -> Result<Option<VertexId>, crate::RefineError> {
        let lens = self.lens;
        let splits = self.options.split_segments;
        let boundary = &self.boundary;
        let scratch = &mut self.scratch;
        let angles = self.angles;
        let moved = self
            .mesh
            .atomically(|m: &mut Mesh| -> Result<VertexId, ()> {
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
                let mut encroaching = |ends: [VertexId; 2], [p, q]: [DVec2; 2]| {
                    !crate::is_protected(splits, boundary, ends) && crate::encroaches(lens, p, q, b)
                };
                match m.insert_steiner(b, start, &mut encroaching, scratch) {
                    Ok(SteinerOutcome::Inserted(v)) => {
                        // Angles only here (the caller checked areas on the fan).
                        let good = scratch.new_triangles.iter().all(|&t| {
                            m.triangle_points(t)
                                .is_ok_and(|p| angles.admit(p, &shape(p)))
                        });
                        if good {
                            Ok(v)
                        } else {
                            Err(())
                        }
                    }
                    _ => Err(()),
                }
            });
        Ok(moved.ok())
    }
}

/// A point inside every petal of the link's edges (`link[i] ->
/// link[i + 1]`, counter-clockwise round the vertex, so the vertex is on
/// their left), found by projecting `start` onto each petal in turn, a
/// little inside; `None` if the rounds end outside one.
fn point_in_petals(link: &[DVec2], start: DVec2, tan_half: f64) -> Option<DVec2> {
    let petals: Vec<Petal> = (0..link.len())
        .map(|i| Petal::new(link[i], link[(i + 1) % link.len()], tan_half))
        .collect();
    let mut b = start;
    for _ in 0..ROUNDS {
        let mut moved = false;
        for petal in &petals {
            if let Some(inside) = petal.pull_inside(b) {
                b = inside;
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    (b.is_finite() && petals.iter().all(|p| p.contains(b))).then_some(b)
}
