//! What happens to a bad triangle popped from the queue, in three phases:
//! whether it is left alone (at a small input angle) or one of its free
//! corners moves (aCute's relocation), where its Steiner point goes (the
//! placement rule), and what the insertion of that point does (inserted,
//! or refused for the subsegments it encroaches, which are split first).

use petal_mesh::edit::{Edit, SteinerOutcome};
use petal_mesh::{DVec2, MeshError, VertexId};

use crate::geometry::{circumcenter, off_center, shape, Shape};
use crate::queue::Bad;
use crate::segments::{encroaches, sorted_pair};
use crate::{
    is_protected, petal, Cause, Encroached, Placement, RefineError, Refiner, Role, SteinerKind,
    Step, Unfixable,
};

/// A bad triangle read from the mesh: what every phase needs of it.
struct BadTriangle {
    points: [DVec2; 3],
    shape: Shape,
    region: u32,
    /// Larger than its area bound (or the user's test says so).
    too_big: bool,
    /// Some angle out of bounds.
    thin: bool,
}

impl BadTriangle {
    /// The ends of its shortest edge, and the corner opposite.
    fn shortest_edge(&self) -> (usize, usize, usize) {
        let k = self.shape.smallest_corner;
        ((k + 1) % 3, (k + 2) % 3, k)
    }
}

impl Refiner {
    /// Fixes the bad triangle `bad`, whose corners are `corners`: the step
    /// that did (a move or a new point), or `None` if it was left alone or
    /// waits for subsegment splits.
    pub(crate) fn fix_triangle(
        &mut self,
        bad: Bad,
        corners: [VertexId; 3],
    ) -> Result<Option<Step>, RefineError> {
        let points = self.mesh.triangle_points(bad.triangle)?;
        let s = shape(points);
        let region = self.mesh.triangle_region(bad.triangle)?;
        let triangle = BadTriangle {
            points,
            shape: s,
            region,
            too_big: self.too_big(region, points, &s),
            thin: !self.angles.admit(points, &s),
        };
        let (p, q, _) = triangle.shortest_edge();
        // Only thinness is excused by a small input angle: a triangle too
        // large is split there as anywhere (Triangle's rule too).
        if !triangle.too_big && self.on_small_input_angle(corners[p], corners[q])? {
            self.report
                .unfixable
                .push(Unfixable::SmallInputAngle(corners));
            return Ok(None);
        }
        if let Some(step) = self.relocate_a_corner(&triangle, corners)? {
            return Ok(Some(step));
        }
        let (point, kind) = self.steiner_point(&bad, &triangle);
        self.insert_for_triangle(bad, corners, point, kind)
    }

    /// aCute: first try to move a free corner (at most one move per
    /// Steiner point and input vertex, so the moves end), of a triangle
    /// whose smallest angle is above half the bound (its circumcentre is
    /// nearer than its off-centre); a thinner one takes its off-centre.
    /// Trying every bad triangle finds the same moves (within 0.5% of the
    /// points on the bench curves) in 15% more time. A triangle bad only by
    /// its size is split: no move makes a triangle smaller.
    ///
    /// Every free corner is tried, the ends of the shortest edge first.
    /// Measured (`refine_compare`, off-centres): trying only those two
    /// below 36 degrees, as before, took 39% more points on the smooth
    /// curve at q30 (184,455 against 132,632) and 2% to 5% more on the
    /// lakes, for 4% to 7% fewer instructions there; at 42 degrees the
    /// 300-vertex curve of the tests needs the third corner to reach the
    /// bound.
    fn relocate_a_corner(
        &mut self,
        triangle: &BadTriangle,
        corners: [VertexId; 3],
    ) -> Result<Option<Step>, RefineError> {
        if !(self.options.relocate
            && self.relocations < self.steiner + self.inputs
            && triangle.shape.sin2_min >= self.almost_good
            && triangle.thin)
        {
            return Ok(None);
        }
        let (p, q, k) = triangle.shortest_edge();
        self.try_relocation(
            &[corners[p], corners[q], corners[k]],
            corners,
            triangle.region,
        )
    }

    /// Where the placement rule puts the Steiner point of a bad triangle,
    /// and what kind of point that is.
    fn steiner_point(&mut self, bad: &Bad, triangle: &BadTriangle) -> (DVec2, SteinerKind) {
        let [a, b, c] = triangle.points;
        let cc = circumcenter(a, b, c);
        let (p, q, k) = triangle.shortest_edge();
        // A triangle bad only by its size takes its circumcentre under
        // every placement: the petal is about angles (and with no angle
        // bound it is the whole neighbourhood, searched for nothing).
        match self.options.placement {
            Placement::Circumcenter => (cc, SteinerKind::Circumcenter),
            Placement::LocallyOptimal if !triangle.thin => (cc, SteinerKind::Circumcenter),
            Placement::OffCenter => {
                let o = off_center(triangle.points[p], triangle.points[q], cc, self.offset);
                let kind = if o == cc {
                    SteinerKind::Circumcenter
                } else {
                    SteinerKind::OffCenter
                };
                (o, kind)
            }
            Placement::LocallyOptimal => {
                // With a largest-angle bound, candidates are kept to
                // Erten and Üngör's slice.
                let slice = self.angles.cos_max.map(|_| self.angles);
                match petal::locally_optimal(
                    &self.mesh,
                    bad.triangle,
                    k,
                    self.petal_tan_half,
                    slice,
                    &mut self.petal_walk,
                ) {
                    Some((x, petal::PetalType::DualEdge)) => (x, SteinerKind::OffCenter),
                    Some((x, petal::PetalType::VoronoiEdge)) => (x, SteinerKind::VoronoiEdge),
                    Some((x, petal::PetalType::Sink)) => (x, SteinerKind::Sink),
                    Some((x, petal::PetalType::Circumcenter)) => (x, SteinerKind::Circumcenter),
                    None => (cc, SteinerKind::Circumcenter),
                }
            }
        }
    }

    /// Inserts the Steiner point of a bad triangle, unless it encroaches a
    /// subsegment (then those are queued to split, and the triangle waits)
    /// or cannot be placed in floating point (then the triangle is left and
    /// reported).
    fn insert_for_triangle(
        &mut self,
        bad: Bad,
        corners: [VertexId; 3],
        point: DVec2,
        kind: SteinerKind,
    ) -> Result<Option<Step>, RefineError> {
        if !point.is_finite() || petal_predicates::check_point(point).is_err() {
            self.report.unfixable.push(Unfixable::Precision(corners));
            return Ok(None);
        }
        let lens = self.lens;
        let (splits, boundary) = (self.options.split_segments, &self.boundary);
        let mut encroaching = |ends: [VertexId; 2], [a, b]: [DVec2; 2]| {
            !is_protected(splits, boundary, ends) && encroaches(lens, a, b, point)
        };
        let outcome =
            self.mesh
                .insert_steiner(point, bad.triangle, &mut encroaching, &mut self.scratch);
        match outcome {
            Ok(SteinerOutcome::Inserted(v)) => {
                if bad.rank.tier == crate::queue::Tier::Large {
                    self.roles.set_free_for_size(v.index());
                } else {
                    self.set_role(v, Role::Free);
                }
                self.steiner += 1;
                match kind {
                    SteinerKind::OffCenter => self.report.off_center += 1,
                    SteinerKind::VoronoiEdge => self.report.voronoi_edge += 1,
                    SteinerKind::Sink => self.report.sink += 1,
                    SteinerKind::Circumcenter
                    | SteinerKind::Segment
                    | SteinerKind::Relocated
                    | SteinerKind::Removed => self.report.circumcenter += 1,
                }
                self.queue_star()?;
                // Rounding can put the point outside its triangle (the
                // circumcentre of a right triangle a few ulps wide lands
                // on the grid corner beyond its hypotenuse): then the
                // triangle is still there, and waits its turn again.
                if self.mesh.triangle_vertices(bad.triangle).ok() == Some(corners) {
                    self.wait(bad, corners);
                }
                Ok(Some(Step {
                    vertex: v,
                    point,
                    kind,
                    cause: Cause::BadTriangle(corners),
                }))
            }
            Ok(SteinerOutcome::Encroaches) => {
                let edges = std::mem::take(&mut self.scratch.encroached);
                self.wait_for_splits(bad, corners, &edges);
                self.scratch.encroached = edges;
                Ok(None)
            }
            Ok(SteinerOutcome::OnConstraint { a, b }) => {
                self.wait_for_splits(bad, corners, &[[a, b]]);
                Ok(None)
            }
            Ok(SteinerOutcome::Blocked { a, b }) => {
                // The point lies beyond a segment: split the segment (with
                // diametral circles a vertex of the triangle encroaches it;
                // with lenses maybe none does, and Chew's rule splits it).
                self.wait_for_splits(bad, corners, &[[a, b]]);
                Ok(None)
            }
            Ok(SteinerOutcome::OnVertex(_)) | Err(MeshError::BadReplacement(_)) => {
                self.report.unfixable.push(Unfixable::Precision(corners));
                Ok(None)
            }
            Err(other) => Err(other.into()),
        }
    }

    /// Ruppert's rule for a refused point: the subsegments it encroaches
    /// are split first (whether or not a vertex encroaches them), and the
    /// triangle waits in the queue; unless none of them can be split.
    fn wait_for_splits(&mut self, bad: Bad, corners: [VertexId; 3], edges: &[[VertexId; 2]]) {
        if !edges.is_empty() && edges.iter().all(|&ends| self.is_protected(ends)) {
            self.report
                .unfixable
                .push(Unfixable::ProtectedSegment(corners));
            return;
        }
        let mut any = false;
        for &ends in edges {
            if self.is_protected(ends) {
                continue;
            }
            let constrained = matches!(
                self.mesh.find_edge(ends[0], ends[1]),
                Ok(Some(e)) if self.mesh.is_constrained(e) == Ok(true)
            );
            if constrained && !self.unsplittable.contains(&sorted_pair(ends)) {
                self.encroached.push(Encroached { ends, forced: true });
                any = true;
            }
        }
        if any {
            self.wait(bad, corners);
        } else {
            self.report.unfixable.push(Unfixable::Precision(corners));
        }
    }
}
