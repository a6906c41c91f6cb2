//! Meshes from Triangle's files dropped on the page, and the page's
//! downloads: Triangle's `.node`, `.ele`, `.poly`, and SVG.

use petal_io::triangle::{self, MeshTables, PolyFile, Region};
use petal_mesh::{DVec2, Mesh, TriangleId, VertexId};
use petal_update::pslg::{build_pslg, Crossings, PslgOptions};

/// The sample the page opens with when the server was given no file: the
/// flower of `petal --sample` (five petals, a hole and two regions).
pub const SAMPLE: (&str, &str) = (
    "flower.poly",
    include_str!("../../petal/samples/flower.poly"),
);

/// Builds the mesh of a `.node` file (its Delaunay triangulation) or a
/// `.poly` file (its constrained Delaunay triangulation, holes and exterior
/// outside the domain, crossing segments split), chosen by the name's
/// extension. Errors are the reader's, naming the file and line.
pub fn mesh_of_file(name: &str, text: &str) -> Result<Mesh, String> {
    let extension = name.rsplit('.').next().unwrap_or("").to_ascii_lowercase();
    match extension.as_str() {
        "node" => {
            let node = triangle::parse_node(text, name).map_err(|e| e.to_string())?;
            Mesh::delaunay(&node.points)
                .map(|built| built.mesh)
                .map_err(|e| format!("{name}: {e}"))
        }
        "poly" => {
            let poly = triangle::parse_poly(text, name, None).map_err(|e| e.to_string())?;
            if poly.nodes.points.is_empty() && !poly.segments.is_empty() {
                return Err(format!(
                    "{name}: its vertices are in a .node file; drop a .poly file that lists them"
                ));
            }
            let options = PslgOptions {
                crossings: Crossings::Split,
                ..PslgOptions::default()
            };
            build_pslg(&poly.to_pslg(), options)
                .map(|built| built.mesh)
                .map_err(|e| format!("{name}: {}", e.numbered_from(poly.nodes.first_index)))
        }
        _ => Err(format!(
            "{name}: the page opens .node and .poly files (Triangle's formats)"
        )),
    }
}

/// A download: its file name's extension and its text.
pub fn download(mesh: &Mesh, what: &str) -> Option<(&'static str, String)> {
    // The vertices numbered densely from 1 in slot order, as Triangle
    // numbers a file it writes.
    let live: Vec<VertexId> = mesh.vertices().collect();
    let mut number = vec![usize::MAX; mesh.vertex_slots()];
    for (i, v) in live.iter().enumerate() {
        number[v.index()] = i;
    }
    let number_of = |v: VertexId| number[v.index()];
    let points: Vec<_> = live.iter().filter_map(|&v| mesh.position(v).ok()).collect();
    let markers: Vec<i32> = live
        .iter()
        .map(|&v| mesh.vertex_marker(v).unwrap_or(0))
        .collect();
    // The index tables only for the files made of them.
    let tables = || MeshTables::new(mesh, number_of);
    match what {
        "node" => Some((
            "node",
            triangle::write_node(&points, 0, &[], Some(&markers), 1),
        )),
        "ele" => Some(("ele", triangle::write_ele(&tables().triangles, 1))),
        "poly" => {
            let tables = tables();
            let mut segments = Vec::new();
            let mut segment_markers = Vec::new();
            for (edge, &marker) in tables.edges.iter().zip(&tables.edge_markers) {
                let (Some(&a), Some(&b)) = (live.get(edge[0]), live.get(edge[1])) else {
                    continue;
                };
                let constrained = mesh
                    .find_edge(a, b)
                    .ok()
                    .flatten()
                    .and_then(|e| mesh.is_constrained(e).ok())
                    .unwrap_or(false);
                if constrained {
                    segments.push(*edge);
                    segment_markers.push(marker);
                }
            }
            let poly = PolyFile {
                nodes: triangle::NodeFile {
                    points,
                    markers: Some(markers),
                    first_index: 1,
                    ..Default::default()
                },
                nodes_in_poly: true,
                segments,
                segment_markers: Some(segment_markers),
                holes: marker_points(mesh, |r| r == Mesh::OUTSIDE_REGION)
                    .into_iter()
                    .map(|(point, _)| point)
                    .collect(),
                regions: marker_points(mesh, |r| r != 0 && r != Mesh::OUTSIDE_REGION)
                    .into_iter()
                    .map(|(point, region)| Region {
                        point,
                        attribute: f64::from(region),
                        max_area: None,
                    })
                    .collect(),
            };
            Some(("poly", triangle::write_poly(&poly, true)))
        }
        "svg" => {
            let options = petal_io::svg::SvgOptions {
                legend: true,
                ..Default::default()
            };
            Some(("svg", petal_io::svg::mesh_svg(mesh, &options)))
        }
        _ => None,
    }
}

/// The pieces of the mesh whose region passes `wanted`, each a set of
/// triangles joined across unconstrained edges, in the order their first
/// triangles come: one triangle of each.
fn pieces(mesh: &Mesh, wanted: impl Fn(u32) -> bool) -> Vec<TriangleId> {
    let mut seen = std::collections::HashSet::new();
    let mut firsts = Vec::new();
    for t in mesh.triangles() {
        let region = mesh.triangle_region(t).unwrap_or(0);
        if !wanted(region) || !seen.insert(t) {
            continue;
        }
        firsts.push(t);
        let mut stack = vec![t];
        while let Some(u) = stack.pop() {
            let Ok(next) = mesh.triangle_neighbors(u) else {
                continue;
            };
            for (k, n) in next.into_iter().enumerate() {
                let open = mesh
                    .edge_of(u, k)
                    .and_then(|e| mesh.is_constrained(e))
                    .is_ok_and(|c| !c);
                if let Some(n) = n.filter(|_| open) {
                    if mesh.triangle_region(n).ok() == Some(region) && seen.insert(n) {
                        stack.push(n);
                    }
                }
            }
        }
    }
    firsts
}

/// A point inside each piece (a triangle's centroid) and the piece's
/// region: Triangle's hole and region points, so that the `.poly` written
/// reads back as the same domain.
fn marker_points(mesh: &Mesh, wanted: impl Fn(u32) -> bool) -> Vec<(DVec2, u32)> {
    pieces(mesh, wanted)
        .into_iter()
        .filter_map(|t| Some((mesh.triangle_points(t).ok()?, mesh.triangle_region(t).ok()?)))
        .map(|([a, b, c], region)| ((a + b + c) / 3.0, region))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sample_builds_and_its_downloads_read_back() {
        let mesh = mesh_of_file(SAMPLE.0, SAMPLE.1).unwrap();
        mesh.check().unwrap();
        let (_, node) = download(&mesh, "node").unwrap();
        let (_, ele) = download(&mesh, "ele").unwrap();
        let (_, poly) = download(&mesh, "poly").unwrap();
        let nodes = triangle::parse_node(&node, "mesh.node").unwrap();
        assert_eq!(nodes.points.len(), mesh.vertex_count());
        let eles = triangle::parse_ele(&ele, "mesh.ele", &nodes).unwrap();
        assert_eq!(eles.triangles.len(), mesh.domain_triangles().count());
        let back = triangle::parse_poly(&poly, "mesh.poly", None).unwrap();
        assert_eq!(back.segments.len(), mesh.constrained_edge_count());
        // The .poly written reads back as a mesh with the same constraints.
        let again = mesh_of_file("mesh.poly", &poly).unwrap();
        again.check().unwrap();
        assert_eq!(
            again.constrained_edge_count(),
            mesh.constrained_edge_count()
        );
        assert!(download(&mesh, "svg").unwrap().1.contains("<svg"));
        assert!(download(&mesh, "exe").is_none());
    }

    #[test]
    fn bad_files_say_what_is_wrong() {
        let e = mesh_of_file("a.node", "3 2 0 0\n1 0 0\n2 1 x\n").unwrap_err();
        assert!(e.contains("a.node"), "{e}");
        let e = mesh_of_file("a.txt", "").unwrap_err();
        assert!(e.contains(".node and .poly"), "{e}");
        let e = mesh_of_file("b.poly", "0 2 0 0\n1 0\n1 1 2\n").unwrap_err();
        assert!(e.contains("b.poly"), "{e}");
    }
}
