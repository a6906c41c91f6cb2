//! Mesh quality statistics, as Triangle's `-V` prints them.
//!
//! These are measurements for people, in floating point; no decision of
//! petal depends on them.

use std::fmt;

use petal_mesh::Mesh;

use crate::point;
use petal_predicates::DVec2;

/// Sizes and shape measures of a mesh's triangles.
#[derive(Clone, Debug, PartialEq)]
pub struct QualityStats {
    /// Vertices written.
    pub vertices: usize,
    /// Triangles of the domain.
    pub triangles: usize,
    /// Edges of the domain.
    pub edges: usize,
    /// Edges on the domain's boundary.
    pub hull_edges: usize,
    /// The smallest triangle area.
    pub smallest_area: f64,
    /// The largest triangle area.
    pub largest_area: f64,
    /// The shortest edge.
    pub shortest_edge: f64,
    /// The longest edge.
    pub longest_edge: f64,
    /// The shortest altitude of any triangle.
    pub shortest_altitude: f64,
    /// Triangle's aspect ratio: longest edge over shortest altitude.
    pub largest_aspect_ratio: f64,
    /// In degrees.
    pub smallest_angle: f64,
    /// In degrees.
    pub largest_angle: f64,
    /// Angles (three per triangle) in 10-degree bins, 0-10 to 170-180.
    pub angle_histogram: [usize; 18],
}

fn angle(at: DVec2, a: DVec2, b: DVec2) -> f64 {
    let (u, v) = (a - at, b - at);
    u.perp_dot(v).abs().atan2(u.dot(v)).to_degrees()
}

/// Measures the mesh as it is written: the domain's triangles (a PSLG's
/// eaten holes and concavities left out), their edges and vertices, and the
/// edges on the domain's boundary.
pub fn quality_stats(mesh: &Mesh) -> QualityStats {
    let in_domain = |t: petal_mesh::TriangleId| {
        mesh.triangle_region(t)
            .is_ok_and(|r| r != Mesh::OUTSIDE_REGION)
    };
    let mut corners = std::collections::HashSet::new();
    for t in mesh.domain_triangles() {
        if let Ok(vs) = mesh.triangle_vertices(t) {
            corners.extend(vs);
        }
    }
    let (mut edges, mut boundary) = (0, 0);
    let domain_edges: Vec<_> = mesh
        .edges()
        .filter(|&e| {
            let here = in_domain(e.triangle());
            let there = mesh
                .twin(e)
                .ok()
                .flatten()
                .is_some_and(|f| in_domain(f.triangle()));
            if here || there {
                edges += 1;
                boundary += usize::from(here != there);
            }
            here || there
        })
        .collect();
    let collinear = mesh.triangle_count() == 0;
    let mut s = QualityStats {
        vertices: if collinear {
            mesh.vertex_count()
        } else {
            corners.len()
        },
        triangles: mesh.domain_triangles().count(),
        edges: if collinear { mesh.edge_count() } else { edges },
        hull_edges: if collinear {
            mesh.hull_len().saturating_sub(1)
        } else {
            boundary
        },
        smallest_area: f64::INFINITY,
        largest_area: 0.0,
        shortest_edge: f64::INFINITY,
        longest_edge: 0.0,
        shortest_altitude: f64::INFINITY,
        largest_aspect_ratio: 0.0,
        smallest_angle: 180.0,
        largest_angle: 0.0,
        angle_histogram: [0; 18],
    };
    for t in mesh.domain_triangles() {
        let Ok(p) = mesh.triangle_points(t) else {
            continue;
        };
        let area = 0.5 * (p[1] - p[0]).perp_dot(p[2] - p[0]).abs();
        s.smallest_area = s.smallest_area.min(area);
        s.largest_area = s.largest_area.max(area);
        let mut longest: f64 = 0.0;
        for k in 0..3 {
            let len = (p[(k + 1) % 3] - p[(k + 2) % 3]).length();
            longest = longest.max(len);
            let a = angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            s.smallest_angle = s.smallest_angle.min(a);
            s.largest_angle = s.largest_angle.max(a);
            s.angle_histogram[((a / 10.0) as usize).min(17)] += 1;
        }
        let altitude = 2.0 * area / longest;
        s.shortest_altitude = s.shortest_altitude.min(altitude);
        if altitude > 0.0 {
            s.largest_aspect_ratio = s.largest_aspect_ratio.max(longest / altitude);
        }
    }
    for &e in &domain_edges {
        if let Ok([a, b]) = mesh.edge_vertices(e) {
            let len = (point(mesh, a) - point(mesh, b)).length();
            s.shortest_edge = s.shortest_edge.min(len);
            s.longest_edge = s.longest_edge.max(len);
        }
    }
    if mesh.triangle_count() == 0 {
        let hull = mesh.hull();
        for w in hull.windows(2) {
            let len = (point(mesh, w[0]) - point(mesh, w[1])).length();
            s.shortest_edge = s.shortest_edge.min(len);
            s.longest_edge = s.longest_edge.max(len);
        }
    }
    s
}

impl fmt::Display for QualityStats {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "  Mesh vertices: {}", self.vertices)?;
        writeln!(f, "  Mesh triangles: {}", self.triangles)?;
        writeln!(f, "  Mesh edges: {}", self.edges)?;
        writeln!(f, "  Mesh exterior boundary edges: {}", self.hull_edges)?;
        if self.triangles == 0 {
            return Ok(());
        }
        writeln!(f)?;
        writeln!(f, "Mesh quality statistics:")?;
        writeln!(f)?;
        writeln!(
            f,
            "  Smallest area: {:16.5e}   |  Largest area: {:16.5e}",
            self.smallest_area, self.largest_area
        )?;
        writeln!(
            f,
            "  Shortest edge: {:16.5e}   |  Longest edge: {:16.5e}",
            self.shortest_edge, self.longest_edge
        )?;
        writeln!(
            f,
            "  Shortest altitude: {:12.5e}   |  Largest aspect ratio: {:8.5}",
            self.shortest_altitude, self.largest_aspect_ratio
        )?;
        writeln!(f)?;
        writeln!(
            f,
            "  Smallest angle: {:15.5}   |  Largest angle: {:15.5}",
            self.smallest_angle, self.largest_angle
        )?;
        writeln!(f)?;
        writeln!(f, "  Angle histogram:")?;
        for i in 0..9 {
            writeln!(
                f,
                "    {:3} - {:3} degrees: {:8}    |    {:3} - {:3} degrees: {:8}",
                i * 10,
                i * 10 + 10,
                self.angle_histogram[i],
                90 + i * 10,
                100 + i * 10,
                self.angle_histogram[9 + i]
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_isosceles_triangles() {
        let pts = [
            DVec2::new(0., 0.),
            DVec2::new(1., 0.),
            DVec2::new(1., 1.),
            DVec2::new(0., 1.),
        ];
        let m = Mesh::delaunay(&pts).unwrap().mesh;
        let s = quality_stats(&m);
        assert_eq!((s.triangles, s.edges, s.hull_edges), (2, 5, 4));
        assert!((s.smallest_angle - 45.0).abs() < 1e-9 && (s.largest_angle - 90.0).abs() < 1e-9);
        assert_eq!(s.angle_histogram[4], 4);
        assert_eq!(s.angle_histogram[9], 2);
        assert_eq!(s.angle_histogram.iter().sum::<usize>(), 6);
        assert!((s.longest_edge - 2f64.sqrt()).abs() < 1e-12);
        assert_eq!(s.smallest_area, 0.5);
        assert!(s.to_string().contains("Angle histogram"));
    }
}
