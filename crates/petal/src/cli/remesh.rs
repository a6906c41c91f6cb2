//! `-r`: a mesh read back from `.node` and `.ele` files (and `.poly`,
//! `.area`) to be refined further, as Triangle's `-r`.
//!
//! petal rebuilds the mesh rather than adopting its triangles: the
//! constrained Delaunay triangulation of its vertices, with the `.poly`
//! file's segments, every boundary edge of the `.ele` triangles, and every
//! edge of theirs that is not locally Delaunay (in a constrained Delaunay
//! mesh those are the segments it was made with) as constraints, and the
//! parts the triangles do not cover (concavities and holes) outside the
//! domain. Refinement needs a constrained Delaunay mesh; any mesh Triangle
//! or petal wrote is one, and comes back as it was (up to the diagonals of
//! cocircular points), its domain and boundary exactly.

use std::collections::HashMap;

use petal_io::triangle::{EleFile, NodeFile, PolyFile};
use petal_mesh::{DVec2, Mesh, MeshError, VertexId};
use petal_predicates::{incircle_ccw, orient2d, CircleSide, Orientation};

use super::CliError;

/// The edges the rebuilt mesh must keep: the boundary edges of the
/// triangles (the sides of one triangle only), each directed with its
/// triangle on the left, and the interior edges that are not locally
/// Delaunay (the far corner strictly inside the circle of the near
/// triangle).
///
/// # Errors
/// A triangle whose corners are collinear, or an edge that three or more
/// triangles share, or that two triangles share on the same side: the
/// `.ele` file is not a triangulation.
pub(super) fn kept_edges(
    points: &[DVec2],
    triangles: &[[usize; 3]],
    file: &str,
) -> Result<KeptEdges, CliError> {
    // Directed edge -> how many triangles have it on their left, and the
    // apex of the last.
    let mut sides: HashMap<(usize, usize), (u32, usize)> =
        HashMap::with_capacity(3 * triangles.len());
    for (i, t) in triangles.iter().enumerate() {
        let t = match orient2d(points[t[0]], points[t[1]], points[t[2]]) {
            Orientation::CounterClockwise => *t,
            Orientation::Clockwise => [t[0], t[2], t[1]],
            Orientation::Collinear => {
                return Err(CliError::Usage(format!(
                    "{file}: triangle {} has collinear corners",
                    i + 1
                )))
            }
        };
        for k in 0..3 {
            let side = sides.entry((t[(k + 1) % 3], t[(k + 2) % 3])).or_default();
            *side = (side.0 + 1, t[k]);
        }
    }
    let mut out = KeptEdges::default();
    for (&(a, b), &(n, apex)) in &sides {
        let (back, far) = sides.get(&(b, a)).copied().unwrap_or((0, 0));
        if n > 1 || back > 1 {
            return Err(CliError::Usage(format!(
                "{file}: the edge between vertices {} and {} has triangles overlapping on one side",
                a + 1,
                b + 1
            )));
        }
        if back == 0 {
            out.boundary.push([a, b]);
        } else if a < b
            && incircle_ccw(points[a], points[b], points[apex], points[far]) == CircleSide::Inside
        {
            out.interior.push([a, b]);
        }
    }
    // A stable order, so that runs are reproducible.
    out.boundary.sort_unstable();
    out.interior.sort_unstable();
    Ok(out)
}

/// What [`kept_edges`] finds.
#[derive(Debug, Default, PartialEq)]
pub(super) struct KeptEdges {
    /// Boundary edges, with their triangle on the left.
    pub boundary: Vec<[usize; 2]>,
    /// Interior edges that are not locally Delaunay.
    pub interior: Vec<[usize; 2]>,
}

/// The graph petal rebuilds the mesh from: the vertices of `node`, the
/// segments (and holes and regions) of `poly` if given, and every kept
/// edge of the mesh not already a segment (a boundary edge with marker 1,
/// as Triangle's boundary; an interior one with 0).
pub(super) fn graph_of_mesh(
    node: &NodeFile,
    poly: Option<&PolyFile>,
    kept: &KeptEdges,
) -> PolyFile {
    let mut graph = PolyFile {
        nodes: node.clone(),
        nodes_in_poly: false,
        ..PolyFile::default()
    };
    let key = |[a, b]: [usize; 2]| (a.min(b), a.max(b));
    let mut markers = Vec::new();
    if let Some(p) = poly {
        graph.segments = p.segments.clone();
        markers = p
            .segment_markers
            .clone()
            .unwrap_or_else(|| vec![0; p.segments.len()]);
        graph.holes = p.holes.clone();
        graph.regions = p.regions.clone();
    }
    let mut present: std::collections::HashSet<_> =
        graph.segments.iter().map(|&s| key(s)).collect();
    for (edges, marker) in [(&kept.boundary, 1), (&kept.interior, 0)] {
        for &e in edges {
            if present.insert(key(e)) {
                graph.segments.push(e);
                markers.push(marker);
            }
        }
    }
    graph.segment_markers = Some(markers);
    graph
}

/// Puts outside the domain every part of the rebuilt mesh that the `.ele`
/// triangles do not cover: what lies right of a boundary edge (directed
/// with its triangle on the left) up to the constraints around it.
pub(super) fn exclude_uncovered(
    mesh: &mut Mesh,
    input_vertex: &[VertexId],
    boundary: &[[usize; 2]],
) -> Result<(), MeshError> {
    for &[a, b] in boundary {
        let (va, vb) = (input_vertex[a], input_vertex[b]);
        // An edge a vertex on it split (or a crossing) has no single
        // piece: its neighbours bound the same parts.
        let Some(e) = mesh.find_edge(va, vb)? else {
            continue;
        };
        let right = if mesh.edge_vertices(e)? == [va, vb] {
            mesh.twin(e)?
        } else {
            Some(e)
        };
        let Some(right) = right else { continue };
        let t = right.triangle();
        if mesh.triangle_region(t)? != Mesh::OUTSIDE_REGION {
            mesh.flood_region(t, Mesh::OUTSIDE_REGION)?;
        }
    }
    Ok(())
}

/// The `.area` file's bounds, found by where a triangle is: the bound of
/// the input triangle that holds its centroid (a uniform grid over the
/// input triangles, each cell listing the triangles whose boxes meet it).
pub(super) struct AreaBounds {
    corners: Vec<[DVec2; 3]>,
    bounds: Vec<Option<f64>>,
    lo: DVec2,
    cell: f64,
    columns: usize,
    rows: usize,
    cells: Vec<Vec<u32>>,
}

impl AreaBounds {
    pub(super) fn new(points: &[DVec2], ele: &EleFile, bounds: Vec<Option<f64>>) -> AreaBounds {
        let corners: Vec<[DVec2; 3]> = ele.triangles.iter().map(|t| t.map(|i| points[i])).collect();
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for p in corners.iter().flatten() {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        let size = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
        // About one triangle per cell.
        let n = corners.len().max(1) as f64;
        let cell = (size.x * size.y / n)
            .sqrt()
            .max(size.max_element() / 4096.0);
        let columns = ((size.x / cell) as usize + 1).min(4096);
        let rows = ((size.y / cell) as usize + 1).min(4096);
        let mut index = AreaBounds {
            corners,
            bounds,
            lo,
            cell,
            columns,
            rows,
            cells: vec![Vec::new(); columns * rows],
        };
        for (i, c) in index.corners.iter().enumerate() {
            let (a, b) = (c[0].min(c[1]).min(c[2]), c[0].max(c[1]).max(c[2]));
            let ((x0, y0), (x1, y1)) = (index.cell_of(a), index.cell_of(b));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    index.cells[y * columns + x].push(i as u32);
                }
            }
        }
        index
    }

    fn cell_of(&self, p: DVec2) -> (usize, usize) {
        let q = (p - self.lo) / self.cell;
        let clamp = |v: f64, n: usize| (v.max(0.0) as usize).min(n - 1);
        (clamp(q.x, self.columns), clamp(q.y, self.rows))
    }

    /// The bound at `p`: that of a triangle holding it (on its boundary
    /// counts), or none.
    pub(super) fn bound_at(&self, p: DVec2) -> Option<f64> {
        let (x, y) = self.cell_of(p);
        self.cells[y * self.columns + x]
            .iter()
            .map(|&i| i as usize)
            .find(|&i| {
                let [a, b, c] = self.corners[i];
                [orient2d(a, b, p), orient2d(b, c, p), orient2d(c, a, p)]
                    .iter()
                    .all(|&o| o != Orientation::Clockwise)
            })
            .and_then(|i| self.bounds[i])
    }

    /// Whether a triangle is larger than the bound where it lies.
    pub(super) fn too_large(&self, corners: [DVec2; 3], area: f64) -> bool {
        let centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
        self.bound_at(centroid).is_some_and(|bound| area > bound)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_edges_of_a_square_with_a_missing_triangle() {
        let points = [(0., 0.), (1., 0.), (1., 1.), (0., 1.), (0.5, 0.5)]
            .map(|(x, y)| DVec2::new(x, y))
            .to_vec();
        // Four fans round the centre, one of them given clockwise.
        let tris = [[0, 1, 4], [1, 2, 4], [3, 2, 4]];
        let edges = kept_edges(&points, &tris, "t.ele").unwrap();
        // The boundary of three of the four fans: the three outer sides
        // and the two spokes of the missing one.
        assert_eq!(edges.boundary, vec![[0, 1], [1, 2], [2, 3], [3, 4], [4, 0]]);
        assert!(edges.interior.is_empty());
        let overlap = [[0, 1, 4], [0, 1, 2]];
        assert!(kept_edges(&points, &overlap, "t.ele").is_err());
        let flat = [[0, 4, 2]];
        let err = kept_edges(&points, &flat, "t.ele").unwrap_err().to_string();
        assert!(err.contains("collinear"), "{err}");
    }

    #[test]
    fn an_edge_that_is_not_locally_delaunay_is_kept() {
        // A long thin quadrilateral split along its long diagonal.
        let points = [(0., 0.), (4., -0.5), (8., 0.), (4., 0.5)]
            .map(|(x, y)| DVec2::new(x, y))
            .to_vec();
        let edges = kept_edges(&points, &[[0, 1, 2], [0, 2, 3]], "t.ele").unwrap();
        assert_eq!(edges.interior, vec![[0, 2]]);
        let edges = kept_edges(&points, &[[0, 1, 3], [1, 2, 3]], "t.ele").unwrap();
        assert!(edges.interior.is_empty());
    }

    #[test]
    fn area_bounds_are_found_where_the_triangle_is() {
        let points = [(0., 0.), (2., 0.), (2., 2.), (0., 2.)]
            .map(|(x, y)| DVec2::new(x, y))
            .to_vec();
        let ele = EleFile {
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            ..EleFile::default()
        };
        let index = AreaBounds::new(&points, &ele, vec![Some(0.1), None]);
        assert_eq!(index.bound_at(DVec2::new(1.5, 0.5)), Some(0.1));
        assert_eq!(index.bound_at(DVec2::new(0.5, 1.5)), None);
        assert_eq!(index.bound_at(DVec2::new(3.0, 0.5)), None);
        let small = [(1.4, 0.4), (1.6, 0.4), (1.6, 0.6)].map(|(x, y)| DVec2::new(x, y));
        assert!(!index.too_large(small, 0.02));
        assert!(index.too_large(small, 0.2));
    }
}
