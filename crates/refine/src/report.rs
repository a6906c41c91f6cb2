//! What a refinement did and what it achieved, measured on the mesh.

use petal_mesh::{DVec2, VertexId};

use crate::geometry::{angles_degrees, largest_angle_cos, shape};
use crate::Refiner;

/// A bad triangle refinement left alone, and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unfixable {
    /// It stands on a small angle between two input segments: no Steiner
    /// point fixes it (its corners when it was met).
    SmallInputAngle([VertexId; 3]),
    /// Its Steiner point could not be placed in floating point (on a
    /// vertex, or refused by the exact checks), or the subsegments it
    /// waited for could not be split.
    Precision([VertexId; 3]),
    /// Its Steiner point encroaches, or lies beyond, a segment that may not
    /// be split ([`SegmentSplits`](crate::SegmentSplits), Triangle's `-Y`).
    ProtectedSegment([VertexId; 3]),
}

impl Unfixable {
    /// The triangle's corners when it was left alone.
    pub fn corners(&self) -> [VertexId; 3] {
        match *self {
            Unfixable::SmallInputAngle(c)
            | Unfixable::Precision(c)
            | Unfixable::ProtectedSegment(c) => c,
        }
    }
}

/// The report of a refinement: its Steiner points, and the quality of the
/// mesh it left (measured on the mesh, over the domain's triangles).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// Steiner points on segments.
    pub segment: usize,
    /// Steiner points at circumcentres.
    pub circumcenter: usize,
    /// Steiner points at off-centres.
    pub off_center: usize,
    /// Steiner points on other Voronoi edges (aCute's type II).
    pub voronoi_edge: usize,
    /// Steiner points at other triangles' circumcentres (aCute's sinks).
    pub sink: usize,
    /// Free vertices moved instead of a new point (aCute's relocation).
    pub relocated: usize,
    /// Steiner points deleted again: free vertices inside the diametral
    /// circle of a subsegment about to be split (Chew's rule, with
    /// diametral lenses, as Triangle).
    pub deleted: usize,
    /// Steiner points the closing sweep deleted (free ones, and ones on a
    /// segment inside the domain whose two subsegments became one): each
    /// deletion left every triangle it changed within every bound.
    pub removed: usize,
    /// Bad triangles left alone (each time one was met).
    pub unfixable: Vec<Unfixable>,
    /// Subsegments that could not be split (too short for floating point).
    pub unsplittable: Vec<[VertexId; 2]>,
    /// Whether the Steiner cap ended the run with work left.
    pub capped: bool,
    /// The domain's triangles.
    pub triangles: usize,
    /// The smallest angle, in degrees (180 for an empty domain).
    pub min_angle: f64,
    /// The largest angle, in degrees (0 for an empty domain).
    pub max_angle: f64,
    /// The largest triangle area (0 for an empty domain).
    pub max_area: f64,
    /// Domain triangles that still break a bound.
    pub still_bad: usize,
    /// Smallest angles in 10-degree bins: `histogram[i]` counts the
    /// triangles whose smallest angle is in `[10 i, 10 (i + 1))` degrees.
    pub histogram: [usize; 6],
}

impl Report {
    /// The Steiner points in the mesh: all inserted, less those deleted.
    pub fn steiner(&self) -> usize {
        (self.segment + self.circumcenter + self.off_center + self.voronoi_edge + self.sink)
            .saturating_sub(self.deleted + self.removed)
    }
}

/// `sin^2` of the histogram's bin edges, 10 to 50 degrees: the smallest
/// angle of a triangle is at most 60 degrees, where `sin^2` grows with the
/// angle, so the bins are found without an angle per triangle (three
/// `atan2` per triangle were 3% of a whole refinement).
fn bin_edges() -> [f64; 5] {
    [10.0f64, 20.0, 30.0, 40.0, 50.0].map(|d| d.to_radians().sin().powi(2))
}

pub(crate) fn measure(refiner: &Refiner) -> Report {
    let mesh = refiner.mesh();
    let mut report = Report {
        min_angle: 180.0,
        ..refiner.report.clone()
    };
    let edges = bin_edges();
    // The triangles with the smallest `sin^2` of their smallest angle and
    // the smallest cosine of their largest: their angles are measured at
    // the end.
    let mut thinnest: Option<(f64, [DVec2; 3])> = None;
    let mut widest: Option<(f64, [DVec2; 3])> = None;
    for t in mesh.domain_triangles() {
        let Ok(view) = mesh.triangle_view(t) else {
            continue;
        };
        let points = view.points;
        let s = shape(points);
        let cos_max = largest_angle_cos(points);
        report.triangles += 1;
        if thinnest.is_none_or(|(x, _)| s.sin2_min < x) {
            thinnest = Some((s.sin2_min, points));
        }
        if widest.is_none_or(|(x, _)| cos_max < x) {
            widest = Some((cos_max, points));
        }
        report.max_area = report.max_area.max(s.area2.abs() * 0.5);
        report.histogram[edges.iter().filter(|&&e| s.sin2_min >= e).count()] += 1;
        if refiner.rank(&view).is_some() {
            report.still_bad += 1;
        }
    }
    if let Some((_, p)) = thinnest {
        report.min_angle = angles_degrees(p).into_iter().fold(f64::INFINITY, f64::min);
    }
    if let Some((_, p)) = widest {
        report.max_angle = angles_degrees(p).into_iter().fold(0.0, f64::max);
    }
    report
}
