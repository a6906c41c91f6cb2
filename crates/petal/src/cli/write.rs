//! The output files: each staged by its own function from one numbering
//! of the vertices (Triangle's, from the input's first index or 0), and
//! the node table of a mesh that replayed updates changed.

use std::path::Path;

use petal_io::svg::{mesh_svg_labelled, Mark, SvgOptions};
use petal_io::triangle::{self, MeshTables, NodeFile, PolyFile, SecondOrder};
use petal_mesh::{Built, Mesh, VertexId};

use super::{output_base, outputs::Outputs, with_ext, Args, CliError, Numbering, Switches};

/// How the output files number the vertices.
struct OutputNumbers {
    /// The number of the first item (the input's first index, or 0 with -z).
    first: usize,
    /// Per vertex slot: the input index of its first occurrence.
    first_input: Vec<usize>,
    /// Per vertex slot: its row in the output `.node` (from 0). Without -j
    /// every input point keeps its input number and a triangle names the
    /// first occurrence of a repeated point; with -j the duplicates are
    /// dropped and the vertices numbered densely.
    row: Vec<usize>,
}

impl OutputNumbers {
    fn new(node: &NodeFile, built: &Built, sw: &Switches) -> OutputNumbers {
        let mesh = &built.mesh;
        // Slots are dense after a build, sparse after deletions: size by the
        // largest live slot.
        let slots = mesh.vertices().map(|v| v.index() + 1).max().unwrap_or(0);
        let mut first_input = vec![usize::MAX; slots];
        for (i, v) in built.input_vertex.iter().enumerate() {
            if first_input[v.index()] == usize::MAX {
                first_input[v.index()] = i;
            }
        }
        let row = if sw.jettison {
            let mut rank = vec![usize::MAX; slots];
            for (r, v) in mesh.vertices().enumerate() {
                rank[v.index()] = r;
            }
            rank
        } else {
            first_input.clone()
        };
        OutputNumbers {
            first: if sw.zero_based { 0 } else { node.first_index },
            first_input,
            row,
        }
    }

    fn of(&self, v: VertexId) -> usize {
        self.row[v.index()]
    }
}

/// What every output stage reads.
struct Stage<'a> {
    node: &'a NodeFile,
    built: &'a Built,
    poly: Option<&'a PolyFile>,
    sw: &'a Switches,
    numbers: OutputNumbers,
    base: std::path::PathBuf,
}

/// What a run writes: the vertex table, the mesh, the graph it came from,
/// and the triangles the picture marks.
pub(super) struct Written<'a> {
    pub node: &'a NodeFile,
    pub built: &'a Built,
    pub poly: Option<&'a PolyFile>,
    pub marks: &'a [([VertexId; 3], Mark)],
}

/// Stages the files the switches ask for (they go into place together, at
/// the caller's commit).
pub(super) fn write_outputs(
    input: &Path,
    written: &Written,
    args: &Args,
    staged: &mut Outputs,
    say: &mut dyn FnMut(String),
) -> Result<(), CliError> {
    let sw = &args.switches;
    let Written {
        node, built, poly, ..
    } = *written;
    let stage = Stage {
        node,
        built,
        poly,
        sw,
        numbers: OutputNumbers::new(node, built, sw),
        base: output_base(input, sw.no_iteration),
    };
    // The index tables cost about as much as the mesh itself: build them only
    // for files that need them.
    let tables = if !sw.no_ele || sw.edges || sw.neighbors || sw.second_order {
        MeshTables::new(&built.mesh, |v| stage.numbers.of(v))
    } else {
        MeshTables::default()
    };
    // -o2: the midpoints are numbered after every row of the .node file.
    let second_order = sw
        .second_order
        .then(|| tables.second_order(stage.node_rows()));
    if !sw.no_node {
        stage.node_file(second_order.as_ref(), staged, say)?;
    }
    if !sw.no_ele {
        stage.ele_file(&tables, second_order.as_ref(), staged, say)?;
    }
    // With -r and no -p the graph is the mesh's own, and no .poly is
    // written (as Triangle).
    if let (Some(poly), false, true) = (poly, sw.no_poly, sw.pslg) {
        stage.poly_file(poly, staged, say)?;
    }
    let first = stage.numbers.first;
    if sw.edges {
        let path = with_ext(&stage.base, "edge");
        say(format!("Writing {}.", path.display()));
        let m = (!sw.no_markers).then_some(tables.edge_markers.as_slice());
        staged.stage(&path, &triangle::write_edge(&tables.edges, m, first))?;
    }
    if sw.neighbors {
        let path = with_ext(&stage.base, "neigh");
        say(format!("Writing {}.", path.display()));
        staged.stage(&path, &triangle::write_neigh(&tables.neighbors, first))?;
    }
    if let Some(svg) = &args.svg {
        say(format!("Writing {}.", svg.display()));
        let opts = SvgOptions {
            vertex_ids: args.svg_ids,
            legend: true,
            marks: written.marks.to_vec(),
            ..SvgOptions::default()
        };
        // Labelled as the output files number the vertices.
        let label = |v: VertexId| (stage.numbers.of(v) + first).to_string();
        staged.stage(svg, &mesh_svg_labelled(&built.mesh, &opts, &label))?;
    }
    Ok(())
}

impl Stage<'_> {
    /// How many rows the `.node` file has before any -o2 midpoints.
    fn node_rows(&self) -> usize {
        if self.sw.jettison {
            self.built.mesh.vertex_count()
        } else {
            self.node.points.len()
        }
    }

    /// The `.node` file. With -p the mesh holds Triangle's markers
    /// (markers.rs); without, a vertex keeps its input marker and a hull
    /// vertex's 0 becomes 1. With -o2 the midpoints follow, with the mean
    /// of their ends' attributes and their edge's marker (Triangle's rule).
    fn node_file(
        &self,
        second_order: Option<&SecondOrder>,
        staged: &mut Outputs,
        say: &mut dyn FnMut(String),
    ) -> Result<(), CliError> {
        let (node, mesh, numbers) = (self.node, &self.built.mesh, &self.numbers);
        let hull: std::collections::HashSet<usize> =
            mesh.hull().iter().map(|v| v.index()).collect();
        let marker_of = |i: usize, v: VertexId, in_mesh: bool| {
            if self.poly.is_some() && in_mesh {
                mesh.vertex_marker(v).unwrap_or(0)
            } else {
                output_marker(node, i, in_mesh && hull.contains(&v.index()))
            }
        };
        let (mut points, mut attrs, mut markers): (Vec<_>, Vec<f64>, Vec<i32>) = if self.sw.jettison
        {
            let mut attrs = Vec::new();
            let mut markers = Vec::new();
            let mut points = Vec::new();
            for v in mesh.vertices() {
                let i = numbers.first_input[v.index()];
                points.push(node.points[i]);
                attrs.extend_from_slice(
                    &node.attributes[i * node.attribute_count..(i + 1) * node.attribute_count],
                );
                markers.push(marker_of(i, v, true));
            }
            (points, attrs, markers)
        } else {
            // A duplicate is not part of the mesh: it keeps its input marker.
            let markers = (0..node.points.len())
                .map(|i| {
                    let v = self.built.input_vertex[i];
                    marker_of(i, v, numbers.first_input[v.index()] == i)
                })
                .collect();
            (node.points.clone(), node.attributes.clone(), markers)
        };
        let k = node.attribute_count;
        for &([a, b], marker) in second_order.map_or(&[][..], |s| s.midpoints.as_slice()) {
            points.push((points[a] + points[b]) * 0.5);
            for j in 0..k {
                attrs.push(0.5 * (attrs[a * k + j] + attrs[b * k + j]));
            }
            markers.push(marker);
        }
        let path = with_ext(&self.base, "node");
        say(format!("Writing {}.", path.display()));
        let m = (!self.sw.no_markers).then_some(markers.as_slice());
        staged.stage(
            &path,
            &triangle::write_node(&points, node.attribute_count, &attrs, m, numbers.first),
        )
    }

    /// The `.ele` file; with -A each triangle's regional attribute (region
    /// i + 1 is the `.poly`'s region i; 0 elsewhere).
    fn ele_file(
        &self,
        tables: &MeshTables,
        second_order: Option<&SecondOrder>,
        staged: &mut Outputs,
        say: &mut dyn FnMut(String),
    ) -> Result<(), CliError> {
        let path = with_ext(&self.base, "ele");
        say(format!("Writing {}.", path.display()));
        let attributes: Option<Vec<f64>> = (self.sw.regional_attributes && self.poly.is_some())
            .then(|| {
                let regions = self.poly.map_or(&[][..], |p| p.regions.as_slice());
                tables
                    .regions
                    .iter()
                    .map(|&r| {
                        (r as usize)
                            .checked_sub(1)
                            .and_then(|i| regions.get(i))
                            .map_or(0.0, |spec| spec.attribute)
                    })
                    .collect()
            });
        let (attributes, first) = (attributes.as_deref(), self.numbers.first);
        let text = match second_order {
            Some(s) => triangle::write_ele_with_attributes(&s.triangles, attributes, first),
            None => triangle::write_ele_with_attributes(&tables.triangles, attributes, first),
        };
        staged.stage(&path, &text)
    }

    /// The `.poly` file: the segments as they are now (every constrained
    /// edge of the domain, with its marker), the holes and the regions.
    fn poly_file(
        &self,
        poly: &PolyFile,
        staged: &mut Outputs,
        say: &mut dyn FnMut(String),
    ) -> Result<(), CliError> {
        let mesh = &self.built.mesh;
        let mut segments = Vec::new();
        let mut markers = Vec::new();
        // Segments in holes and eaten concavities go with their triangles.
        let in_domain = |t: petal_mesh::TriangleId| {
            mesh.triangle_region(t)
                .is_ok_and(|r| r != Mesh::OUTSIDE_REGION)
        };
        for e in mesh.edges().filter(|&e| mesh.is_constrained(e) == Ok(true)) {
            let kept = in_domain(e.triangle())
                || mesh
                    .twin(e)
                    .ok()
                    .flatten()
                    .is_some_and(|f| in_domain(f.triangle()));
            if !kept {
                continue;
            }
            if let Ok([a, b]) = mesh.edge_vertices(e) {
                segments.push([self.numbers.of(a), self.numbers.of(b)]);
                markers.push(mesh.edge_marker(a, b).unwrap_or(0));
            }
        }
        let out_poly = PolyFile {
            nodes: NodeFile {
                points: Vec::new(),
                attribute_count: self.node.attribute_count,
                attributes: Vec::new(),
                markers: self.node.markers.as_ref().map(|_| Vec::new()),
                first_index: self.numbers.first,
            },
            nodes_in_poly: false,
            segments,
            segment_markers: (!self.sw.no_markers).then_some(markers),
            holes: poly.holes.clone(),
            regions: poly.regions.clone(),
        };
        let path = with_ext(&self.base, "poly");
        say(format!("Writing {}.", path.display()));
        staged.stage(&path, &triangle::write_poly(&out_poly, false))
    }
}

/// The node table and vertex map of the mesh after replayed updates: a row
/// for each number whose vertex lives, in the order of the numbers. Input
/// points keep their attributes and markers, and a repeated input point
/// keeps its row (as a duplicate of its first occurrence, the way the
/// build reports it) while that vertex lives; new vertices have zero
/// attributes and marker 0.
pub(super) fn final_tables(
    node: &NodeFile,
    numbering: &Numbering,
    mesh: Mesh,
) -> (NodeFile, Built) {
    let rows = numbering.live_rows(&mesh);
    let k = node.attribute_count;
    let inputs = numbering.input_vertices().len();
    let mut points = Vec::with_capacity(rows.len());
    let mut attributes = Vec::with_capacity(rows.len() * k);
    let mut markers = Vec::with_capacity(rows.len());
    let mut input_vertex = Vec::with_capacity(rows.len());
    let mut duplicates = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for (row, &(number, v, at)) in rows.iter().enumerate() {
        if number < inputs {
            points.push(node.points[number]);
            attributes.extend_from_slice(&node.attributes[number * k..(number + 1) * k]);
            markers.push(node.markers.as_ref().map_or(0, |m| m[number]));
        } else {
            points.push(at);
            attributes.extend(std::iter::repeat_n(0.0, k));
            markers.push(0);
        }
        if !seen.insert(v) {
            duplicates.push(petal_mesh::Duplicate {
                input: row,
                vertex: v,
            });
        }
        input_vertex.push(v);
    }
    let out_node = NodeFile {
        points,
        attribute_count: k,
        attributes,
        markers: node.markers.as_ref().map(|_| markers),
        first_index: node.first_index,
    };
    let built = Built {
        mesh,
        input_vertex,
        duplicates,
    };
    (out_node, built)
}

/// Triangle's rule: a vertex keeps its input marker; a hull vertex whose
/// marker is 0 gets 1.
fn output_marker(node: &NodeFile, i: usize, on_hull: bool) -> i32 {
    let m = node.markers.as_ref().map_or(0, |m| m[i]);
    if m == 0 && on_hull {
        1
    } else {
        m
    }
}
