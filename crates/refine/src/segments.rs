//! Subsegments: when they are encroached, where they split, and the rule
//! that spares triangles at small input angles.

use petal_mesh::edit::Edit;
use petal_mesh::{DVec2, EdgeRef, Mesh, MeshError, TriangleId, TriangleView, VertexId};
use petal_predicates::{in_diametral_circle, CircleSide};
use petal_update::{Mode, Update};

use crate::geometry::split_point;
use crate::{Cause, Encroached, RefineError, Refiner, Role, SteinerKind, Step};

impl Refiner {
    /// Whether the apex of a domain triangle on either side of `e`
    /// encroaches it. In a constrained Delaunay mesh a subsegment is
    /// encroached by a vertex it sees exactly when one of these does.
    pub(crate) fn encroached_by_apex(&self, e: EdgeRef) -> Result<bool, RefineError> {
        self.encroached_in_view(e, &self.mesh.triangle_view(e.triangle())?)
    }

    /// [`Refiner::encroached_by_apex`] with `e`'s triangle read already as
    /// `view`.
    fn encroached_in_view(&self, e: EdgeRef, view: &TriangleView) -> Result<bool, RefineError> {
        let k = e.corner();
        let (pa, pb) = (view.points[(k + 1) % 3], view.points[(k + 2) % 3]);
        if view.region != Mesh::OUTSIDE_REGION && encroaches(self.lens, pa, pb, view.points[k]) {
            return Ok(true);
        }
        let Some(twin) = self.mesh.twin(e)? else {
            return Ok(false);
        };
        let across = self.mesh.triangle_view(twin.triangle())?;
        Ok(across.region != Mesh::OUTSIDE_REGION
            && encroaches(self.lens, pa, pb, across.points[twin.corner()]))
    }

    /// Queues the constrained edge `k` of a triangle read as `view` if the
    /// apex on either side encroaches it (as [`Refiner::encroached_by_apex`],
    /// from what is read already: refinement asks this of every triangle
    /// it makes).
    pub(crate) fn consider_side(
        &mut self,
        t: TriangleId,
        view: &TriangleView,
        k: usize,
    ) -> Result<(), RefineError> {
        let ends = [view.corners[(k + 1) % 3], view.corners[(k + 2) % 3]];
        if self.options.split_segments != crate::SegmentSplits::All && self.is_protected(ends) {
            return Ok(());
        }
        if self.encroached_in_view(self.mesh.edge_of(t, k)?, view)? {
            self.encroached.push(Encroached {
                ends,
                forced: false,
            });
        }
        Ok(())
    }

    /// Splits an encroached subsegment; `None` when it is gone, no longer
    /// encroached, or cannot be split in floating point.
    pub(crate) fn split_subsegment(
        &mut self,
        segment: Encroached,
    ) -> Result<Option<Step>, RefineError> {
        let [a, b] = segment.ends;
        let Ok(Some(e)) = self.mesh.find_edge(a, b) else {
            return Ok(None);
        };
        if !self.mesh.is_constrained(e)? {
            return Ok(None);
        }
        if !segment.forced && !self.encroached_by_apex(e)? {
            return Ok(None);
        }
        let (pa, pb) = (self.mesh.position(a)?, self.mesh.position(b)?);
        let (role_a, role_b) = (self.role(a), self.role(b));
        // Shells around an end where another segment meets this one inside
        // a triangle next to it (Triangle's rule); both: around `b`.
        let shell_from = match self.segments_at_ends(e)? {
            (_, true) => Some(1),
            (true, false) => Some(0),
            (false, false) => None,
        };
        // Chew's rule, as Triangle applies it with diametral lenses: the
        // free vertices inside the diametral circle of a subsegment with no
        // segment at its ends go before it is split (they were placed for
        // triangles the split point now serves). What their deletions
        // change is queued after the split.
        let mut cleared = std::mem::take(&mut self.cleared);
        cleared.clear();
        if self.lens.is_some() && shell_from.is_none() {
            self.clear_diametral_circle(a, b, pa, pb, &mut cleared)?;
        }
        let original = match (role_a, role_b) {
            (Role::OnSegment(s), _) | (_, Role::OnSegment(s)) => s,
            _ => [a, b],
        };
        let marker = self.mesh.edge_marker(a, b)?;
        let candidates = split_candidates(pa, pb, split_point(pa, pb, shell_from));
        for p in candidates {
            if p == pa || p == pb || !p.is_finite() {
                continue;
            }
            match self.mesh.split_edge(a, b, p, &mut self.scratch) {
                Ok(v) => {
                    self.set_role(v, Role::OnSegment(original));
                    self.mesh.set_vertex_marker(v, marker)?;
                    self.steiner += 1;
                    self.report.segment += 1;
                    self.queue_star()?;
                    self.queue_corners(&cleared)?;
                    self.cleared = cleared;
                    return Ok(Some(Step {
                        vertex: v,
                        point: p,
                        kind: SteinerKind::Segment,
                        cause: Cause::Encroached([a, b]),
                    }));
                }
                // Off the line too far for a valid star, on an end, or
                // outside the predicates' range: the next candidate.
                Err(
                    MeshError::BadReplacement(_)
                    | MeshError::DuplicateVertex { .. }
                    | MeshError::BadPoint(_),
                ) => {}
                Err(other) => return Err(other.into()),
            }
        }
        self.queue_corners(&cleared)?;
        self.cleared = cleared;
        self.report.unsplittable.push([a, b]);
        self.unsplittable.insert(sorted_pair([a, b]));
        Ok(None)
    }

    /// Deletes the free vertices that are apexes of the subsegment `a b`
    /// inside its diametral circle, on either side, until none is; the
    /// corners of the triangles the deletions made go in `made`.
    fn clear_diametral_circle(
        &mut self,
        a: VertexId,
        b: VertexId,
        pa: DVec2,
        pb: DVec2,
        made: &mut Vec<[VertexId; 3]>,
    ) -> Result<(), RefineError> {
        // A bound on the deletions per split (each removes one vertex).
        for _ in 0..64 {
            let Some(e) = self.mesh.find_edge(a, b)? else {
                break;
            };
            let mut victim = None;
            for side in [Some(e), self.mesh.twin(e)?].into_iter().flatten() {
                let t = side.triangle();
                if self.mesh.triangle_region(t)? == Mesh::OUTSIDE_REGION {
                    continue;
                }
                let v = self.mesh.triangle_vertices(t)?[side.corner()];
                let pv = self.mesh.position(v)?;
                if self.role(v) == Role::Free && (pa - pv).dot(pb - pv) < 0.0 {
                    victim = Some(v);
                    break;
                }
            }
            let Some(v) = victim else { break };
            // A free vertex is interior and off every constraint: its
            // Delaunay deletion retriangulates the hole of its star from
            // its ring, so the triangles it makes are those with every
            // corner on the ring (a triangle outside the hole with that
            // property is only looked at again). Read from the mesh after
            // the deletion instead of from a journal of it: a third of a
            // clearing's cost on the fan.
            let mut ring = std::mem::take(&mut self.ring);
            self.mesh.vertex_neighbors_into(v, &mut ring)?;
            match self.mesh.delete_vertex(v, Mode::Delaunay) {
                Ok(()) => {
                    self.report.deleted += 1;
                    self.slots_reused = true;
                    let result = self.hole_triangles(&ring, made);
                    self.ring = ring;
                    result?;
                }
                // Refused (it changed nothing): leave the vertex.
                Err(_) => {
                    self.ring = ring;
                    break;
                }
            }
        }
        Ok(())
    }

    /// Appends to `made` the corners of the triangles that fill the hole a
    /// deleted vertex left, `ring` its ring (counter-clockwise), in the
    /// order of their slots.
    fn hole_triangles(
        &mut self,
        ring: &[VertexId],
        made: &mut Vec<[VertexId; 3]>,
    ) -> Result<(), RefineError> {
        let (mut hole, mut stack) = (
            std::mem::take(&mut self.hole),
            std::mem::take(&mut self.hole_sides),
        );
        let found = crate::removal::hole_triangles(&self.mesh, ring, &mut hole, &mut stack);
        hole.sort_unstable_by_key(|&(t, _)| t);
        made.extend(hole.iter().map(|&(_, corners)| corners));
        (self.hole, self.hole_sides) = (hole, stack);
        Ok(found?)
    }

    /// Queues the triangles with these corners that are still there.
    fn queue_corners(&mut self, corners: &[[VertexId; 3]]) -> Result<(), RefineError> {
        for &c in corners {
            if let Some(t) = crate::repair::find_triangle(&self.mesh, c)? {
                self.consider_with_subsegments(t)?;
            }
        }
        Ok(())
    }

    /// Whether another subsegment leaves each end of `e` as a side of one
    /// of the (domain) triangles on `e`: the ends where segments meet at
    /// less than 180 degrees.
    pub(crate) fn segments_at_ends(&self, e: EdgeRef) -> Result<(bool, bool), RefineError> {
        let (mut at_org, mut at_dest) = (false, false);
        for (side, flipped) in [(Some(e), false), (self.mesh.twin(e)?, true)] {
            let Some(side) = side else { continue };
            let view = self.mesh.triangle_view(side.triangle())?;
            if view.region == Mesh::OUTSIDE_REGION {
                continue;
            }
            let k = side.corner();
            // Corner k is the apex; apex -> org is opposite corner k + 2,
            // dest -> apex opposite corner k + 1.
            let org_side = view.constrained[(k + 2) % 3];
            let dest_side = view.constrained[(k + 1) % 3];
            let (o, d) = if flipped {
                (dest_side, org_side)
            } else {
                (org_side, dest_side)
            };
            at_org |= o;
            at_dest |= d;
        }
        Ok((at_org, at_dest))
    }

    /// Whether a bad triangle stands on a small input angle: its shortest
    /// edge joins Steiner points on two segments from one input vertex,
    /// meeting there at less than 60 degrees, at equal distances from it
    /// (the concentric shells put them there), so no Steiner point can fix
    /// it (Triangle's rule, with the angle checked).
    pub(crate) fn on_small_input_angle(
        &self,
        p: VertexId,
        q: VertexId,
    ) -> Result<bool, RefineError> {
        let (Role::OnSegment(s), Role::OnSegment(t)) = (self.role(p), self.role(q)) else {
            return Ok(false);
        };
        if s == t || (s[0] == t[1] && s[1] == t[0]) {
            return Ok(false);
        }
        let Some(&apex) = s.iter().find(|&&x| t.contains(&x)) else {
            return Ok(false);
        };
        let z = self.mesh.position(apex)?;
        let (u, w) = (self.mesh.position(p)? - z, self.mesh.position(q)? - z);
        let (dp, dq) = (u.length_squared(), w.length_squared());
        // The segments meet at less than 60 degrees (Miller, Pav and
        // Walkington's rule is about small input angles; Triangle leaves
        // this out, and then also spares triangles at wide ones).
        let dot = u.dot(w);
        let small = dot > 0.0 && dot * dot > 0.25 * dp * dq;
        Ok(small && dp < 1.001 * dq && dp > 0.999 * dq)
    }
}

/// Whether `c` encroaches the subsegment `a b`: inside its diametral
/// circle (exact), and with a lens, also subtending at least 180 degrees
/// less twice the bound: `cos(acb) <= -cos(2 q)`, i.e. the dot product's
/// square at least `cos^2(2 q) |ca|^2 |cb|^2` (a choice among valid meshes,
/// so in floating point).
pub(crate) fn encroaches(lens: Option<f64>, a: DVec2, b: DVec2, c: DVec2) -> bool {
    if in_diametral_circle(a, b, c) != CircleSide::Inside {
        return false;
    }
    match lens {
        None => true,
        Some(cos2) => {
            let (u, w) = (a - c, b - c);
            let dot = u.dot(w);
            dot * dot >= cos2 * u.length_squared() * w.length_squared()
        }
    }
}

pub(crate) fn sorted_pair([a, b]: [VertexId; 2]) -> [VertexId; 2] {
    if a <= b {
        [a, b]
    } else {
        [b, a]
    }
}

/// Split points to try for the subsegment `a b`, the first choice first:
/// rounding puts a computed point a little off the segment's line, and at
/// a hull edge the inner side would make the hull reflex, so the point is
/// also tried a few ulps to either side (Triangle accepts the same
/// deviation from the segment).
///
/// Lazily: nearly every split takes the first.
pub(crate) fn split_candidates(a: DVec2, b: DVec2, first: DVec2) -> impl Iterator<Item = DVec2> {
    let along = b - a;
    // One step of iterative refinement towards the line (as Triangle
    // does): the residual of the orientation, along the normal.
    let residual = along.perp_dot(first - a) / along.length_squared();
    let normal_step = DVec2::new(-along.y, along.x);
    let refined = first - normal_step * residual;
    let first = if refined.is_finite() { refined } else { first };
    // Axis-parallel segments have exact points on their line.
    let on_axis = if along.x == 0.0 {
        Some(DVec2::new(a.x, first.y))
    } else if along.y == 0.0 {
        Some(DVec2::new(first.x, a.y))
    } else {
        None
    };
    let normal = normal_step.normalize_or_zero();
    let ulp = first.abs().max_element().max(f64::MIN_POSITIVE) * f64::EPSILON;
    let nudged = [1.0, 2.0, 4.0, 16.0, 64.0]
        .into_iter()
        .flat_map(move |k| [first + normal * (ulp * k), first - normal * (ulp * k)]);
    [first, (a + b) * 0.5]
        .into_iter()
        .chain(on_axis)
        .chain(nudged)
}

/// Makes every hull edge that bounds a domain triangle a constraint, so
/// that refinement conforms to the hull as to any other boundary.
pub(crate) fn constrain_domain_hull(mesh: &mut Mesh) -> Result<(), MeshError> {
    let hull = mesh.hull();
    if mesh.triangle_count() == 0 || hull.len() < 3 {
        return Ok(());
    }
    for i in 0..hull.len() {
        let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
        let Some(e) = mesh.find_edge(a, b)? else {
            continue;
        };
        // `find_edge` gives the finite side.
        let inside = mesh
            .triangle_region(e.triangle())
            .is_ok_and(|r| r != Mesh::OUTSIDE_REGION);
        if inside && !mesh.is_constrained(e)? {
            mesh.set_constrained(a, b, true)?;
        }
    }
    Ok(())
}
