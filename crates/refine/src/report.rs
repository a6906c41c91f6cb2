//! What a refinement did and what it achieved, measured on the mesh.

use petal_mesh::VertexId;

use crate::geometry::{angles_degrees, shape};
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
            .saturating_sub(self.deleted)
    }
}

pub(crate) fn measure(refiner: &Refiner) -> Report {
    let mesh = refiner.mesh();
    let mut report = Report {
        min_angle: 180.0,
        ..refiner.report.clone()
    };
    for t in mesh.domain_triangles() {
        let Ok(points) = mesh.triangle_points(t) else {
            continue;
        };
        let angles = angles_degrees(points);
        let smallest = angles.iter().copied().fold(f64::INFINITY, f64::min);
        let largest = angles.iter().copied().fold(0.0, f64::max);
        report.triangles += 1;
        report.min_angle = report.min_angle.min(smallest);
        report.max_angle = report.max_angle.max(largest);
        report.max_area = report.max_area.max(shape(points).area2.abs() * 0.5);
        report.histogram[((smallest / 10.0) as usize).min(5)] += 1;
        if matches!(refiner.is_bad(t), Ok(Some(_))) {
            report.still_bad += 1;
        }
    }
    report
}
