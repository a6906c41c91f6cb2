//! The `petal` command line: Triangle's switches, for what petal does so far.
//!
//! `petal [-switches] input.node` triangulates the vertices of `input.node`
//! and writes `input.1.node` and `input.1.ele` (and more, by switch), as
//! Triangle does. See [`USAGE`].

mod markers;
mod ops;
mod outputs;
mod switches;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use petal_io::svg::{mesh_svg_labelled, SvgOptions};
use petal_io::triangle::{self, MeshTables, NodeFile, PolyFile};
use petal_io::IoError;
use petal_mesh::{Mesh, MeshError, VertexId};
use petal_update::pslg::{build_pslg, Crossings, Pslg, PslgOptions, RegionSpec, Segment};

pub use ops::{apply_ops, parse_ops, Numbering, Op, OpsSummary};
pub use switches::{parse_args, Args, Switches};

/// The embedded sample that `petal --sample DIR` writes and triangulates:
/// a PSLG (a five-petal flower with a hole and two regions).
pub const SAMPLE_POLY: &str = include_str!("../../samples/flower.poly");

/// `petal -h`.
pub const USAGE: &str = "\
petal [-pcAOPzenQVCINEBjh] [--svg FILE] [--svg-ids] [--ops FILE [--strict]] input[.node|.poly]
petal --sample DIR

Triangulates the vertices of input.node (exact Delaunay triangulation), or
with -p the planar straight-line graph of input.poly (exact constrained
Delaunay triangulation), and writes input.1.node and input.1.ele, as
Triangle does.

  -p  Read a .poly file: segments become constraints (crossing segments are
      split where they meet), holes and the outside are eaten.
  -c  With -p: keep the convex hull (enclose it with segments).
  -A  With -p: write each triangle's regional attribute in the .ele file.
  -O  With -p: ignore the holes.
  -P  With -p: do not write the .poly output.
  -z  Number all output items from zero (the default is one).
  -e  Also write an edge list (.edge).
  -n  Also write the triangle neighbours (.neigh).
  -Q  Quiet: print nothing but errors.
  -V  Verbose: counts, quality statistics, milliseconds per phase, peak memory.
  -C  Check the consistency of the final mesh in exact arithmetic.
  -I  No iteration number in output names (input.node -> input.ele; with
      .node output that would replace the input, so it needs -N).
  -N  Do not write the .node file.
  -E  Do not write the .ele file.
  -B  No boundary markers in the output files.
  -j  Jettison duplicate vertices from the output .node file.
  -h  This help.
  --svg FILE   Draw the result as SVG.
  --svg-ids    Label the vertices in the SVG.
  --ops FILE   Replay updates on the triangulation, one a line: `mode any`,
               `mode delaunay` (the default), `iv X Y`, `dv I`, `ie I J`,
               `iec X1 Y1 X2 Y2`, `de I J`, `dec I J`; `#` comments. Vertex
               numbers are the input file's; new vertices continue them in
               order of creation. A failing line is reported with its line
               number and changes nothing; the run goes on.
  --strict     Stop at the first failing line (non-zero exit).
  --sample DIR Write petal's embedded sample (a flower with a hole and two
               regions) to DIR/sample.poly, triangulate it as
               `petal -peCVA --svg DIR/sample.svg DIR/sample.poly`.

Switches may be combined in one argument (-zeQ), as in Triangle. Outputs
are written together once everything has succeeded: a failed run leaves
none behind, and no output may replace an input.";

/// What can stop a run.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The command line is wrong; the message says how.
    #[error("{0}")]
    Usage(String),
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The mesh refused the input.
    #[error("{file}: {source}")]
    Mesh {
        /// The input file.
        file: String,
        /// What the mesh refused.
        source: MeshError,
    },
    /// The mesh failed its consistency check (an internal error).
    #[error("the mesh failed its consistency check:\n{0}")]
    Check(petal_mesh::CheckReport),
}

/// A text input; a file that is not UTF-8 text is refused naming the line
/// and byte where it stops being text.
fn read(path: &Path) -> Result<String, CliError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| IoError::Io {
        file: file.clone(),
        source,
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = valid.iter().filter(|&&b| b == b'\n').count() + 1;
        IoError::Parse {
            file: file.clone(),
            line,
            message: format!(
                "not a text file: the byte at offset {} is not UTF-8",
                valid.len()
            ),
        }
        .into()
    })
}

fn write(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text).map_err(|source| {
        IoError::Io {
            file: path.display().to_string(),
            source,
        }
        .into()
    })
}

/// The output base name: `a/b.node` -> `a/b.1`, `a/b.1.node` -> `a/b.2`,
/// and with `-I` the input's own base.
pub fn output_base(input: &Path, no_iteration: bool) -> PathBuf {
    let name = input
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let stem = name
        .strip_suffix(".node")
        .or_else(|| name.strip_suffix(".poly"))
        .unwrap_or(&name)
        .to_string();
    let out = if no_iteration {
        stem
    } else {
        match stem.rsplit_once('.') {
            Some((head, num)) if !num.is_empty() && num.bytes().all(|b| b.is_ascii_digit()) => {
                format!("{head}.{}", decimal_successor(num))
            }
            _ => format!("{stem}.1"),
        }
    };
    input.with_file_name(out)
}

/// The decimal string one more than `digits` (any length: no wrap-round,
/// `x.18446744073709551615` is followed by `x.18446744073709551616`).
fn decimal_successor(digits: &str) -> String {
    let mut out: Vec<u8> = digits.bytes().collect();
    for d in out.iter_mut().rev() {
        if *d == b'9' {
            *d = b'0';
        } else {
            *d += 1;
            return String::from_utf8(out).unwrap_or_default();
        }
    }
    let mut s = String::from("1");
    s.push_str(std::str::from_utf8(&out).unwrap_or_default());
    s
}

fn with_ext(base: &Path, ext: &str) -> PathBuf {
    let mut s = base.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// Peak resident memory of this process in bytes (Linux `VmHWM`), if known.
pub fn peak_memory_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Runs the command line with `args` (without the program name), printing
/// its report to `out` and warnings about refused `--ops` lines to `err`.
pub fn run(args: &[String], out: &mut dyn Write, err: &mut dyn Write) -> Result<(), CliError> {
    let args = parse_args(args)?;
    if args.switches.help {
        let _ = writeln!(out, "{USAGE}");
        return Ok(());
    }
    if let Some(dir) = &args.sample_dir {
        return run_sample(dir, out, err);
    }
    let input = args
        .input
        .clone()
        .ok_or_else(|| CliError::Usage("no input file given (try `petal -h`)".into()))?;
    triangulate_file(&input, &args, out, err)
}

fn run_sample(dir: &Path, out: &mut dyn Write, err: &mut dyn Write) -> Result<(), CliError> {
    std::fs::create_dir_all(dir).map_err(|source| IoError::Io {
        file: dir.display().to_string(),
        source,
    })?;
    let poly = dir.join("sample.poly");
    write(&poly, SAMPLE_POLY)?;
    let args = Args {
        switches: Switches {
            pslg: true,
            edges: true,
            check: true,
            verbose: true,
            regional_attributes: true,
            ..Switches::default()
        },
        input: Some(poly.clone()),
        svg: Some(dir.join("sample.svg")),
        svg_ids: false,
        sample_dir: None,
        ops: None,
        strict: false,
    };
    triangulate_file(&poly, &args, out, err)
}

fn triangulate_file(
    input: &Path,
    args: &Args,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    // Triangle's rules for the input name: `.node` and `.poly` are
    // stripped, and `.poly` implies -p; then -p reads `name.poly`, else
    // `name.node` (so `-p x` and `-p x.node` read `x.poly`, and `a.1`
    // reads `a.1.node`).
    let given = input.display().to_string();
    if given.ends_with(".ele") || given.ends_with(".area") {
        return Err(CliError::Usage(format!(
            "{given}: refining a mesh (-r) comes with petal-refine"
        )));
    }
    let mut switches = args.switches.clone();
    switches.pslg |= given.ends_with(".poly");
    let sw = &switches;
    let stem = given
        .strip_suffix(".node")
        .or_else(|| given.strip_suffix(".poly"))
        .unwrap_or(&given);
    let input = with_ext(Path::new(stem), if sw.pslg { "poly" } else { "node" });
    let name = input.display().to_string();
    let mut say = |s: String| {
        if !sw.quiet {
            let _ = writeln!(out, "{s}");
        }
    };
    let t0 = Instant::now();
    say(format!("Opening {name}."));
    // Every file this run reads, which no output may replace.
    let mut inputs: Vec<PathBuf> = vec![input.clone()];
    inputs.extend(args.ops.iter().cloned());
    let (node, poly) = if sw.pslg {
        let text = read(&input)?;
        // A .poly that lists no vertices takes them from the .node file of
        // the same name.
        let lists_none = text
            .lines()
            .map(|l| l.split('#').next().unwrap_or("").trim())
            .find(|l| !l.is_empty())
            .and_then(|l| l.split_whitespace().next())
            == Some("0");
        let poly = if lists_none {
            let node_path = input.with_extension("node");
            let node_name = node_path.display().to_string();
            say(format!("Opening {node_name}."));
            let node = triangle::parse_node(&read(&node_path)?, &node_name)?;
            inputs.push(node_path.clone());
            triangle::parse_poly(&text, &name, Some(&node))?
        } else {
            triangle::parse_poly(&text, &name, None)?
        };
        (poly.nodes.clone(), Some(poly))
    } else {
        (triangle::parse_node(&read(&input)?, &name)?, None)
    };
    let t_read = t0.elapsed();
    let input_vertices = node.points.len();

    let t1 = Instant::now();
    let built = match &poly {
        None => {
            say("Constructing Delaunay triangulation by incremental insertion (BRIO order, exact predicates; large inputs in parallel strips zipped by divide-and-conquer merges).".into());
            Mesh::delaunay(&node.points).map_err(|source| CliError::Mesh {
                file: name.clone(),
                source,
            })?
        }
        Some(poly) => {
            say("Constructing constrained Delaunay triangulation (segments as constraints, exact predicates).".into());
            let pslg = Pslg {
                points: poly.nodes.points.clone(),
                segments: poly
                    .segments
                    .iter()
                    .enumerate()
                    .map(|(i, &[a, b])| Segment {
                        a,
                        b,
                        marker: poly.segment_markers.as_ref().map_or(0, |m| m[i]),
                    })
                    .collect(),
                holes: poly.holes.clone(),
                regions: poly
                    .regions
                    .iter()
                    .map(|r| RegionSpec {
                        point: r.point,
                        attribute: r.attribute,
                        max_area: r.max_area,
                    })
                    .collect(),
            };
            let opts = PslgOptions {
                keep_convex_hull: sw.convex_hull,
                ignore_holes: sw.ignore_holes,
                crossings: Crossings::Split,
            };
            let pm = build_pslg(&pslg, opts).map_err(|e| {
                CliError::Usage(format!(
                    "{name}: {}",
                    e.numbered_from(poly.nodes.first_index)
                ))
            })?;
            if pm.merged_segments > 0 {
                say(format!(
                    "Warning:  {} repeated or degenerate segments were merged.",
                    pm.merged_segments
                ));
            }
            if !pm.steiner.is_empty() {
                say(format!(
                    "Warning:  {} vertices were added where segments cross.",
                    pm.steiner.len()
                ));
            }
            let mut mesh = pm.mesh;
            // Triangle's markers: the input's on the vertices (a repeated
            // point keeps its first occurrence's), then the segments' and
            // the boundary's (markers.rs).
            if let Some(m) = &poly.nodes.markers {
                for (i, &v) in pm.input_vertex.iter().enumerate().rev() {
                    let _ = mesh.set_vertex_marker(v, m[i]);
                }
            }
            let segments: Vec<(VertexId, VertexId, i32)> = pslg
                .segments
                .iter()
                .map(|s| (pm.input_vertex[s.a], pm.input_vertex[s.b], s.marker))
                .collect();
            markers::assign_pslg_markers(&mut mesh, &segments, sw.convex_hull);
            petal_mesh::Built {
                mesh,
                input_vertex: pm.input_vertex,
                duplicates: pm.duplicates,
            }
        }
    };
    let t_build = t1.elapsed();
    for d in &built.duplicates {
        let p = node.points[d.input];
        say(format!(
            "Warning:  A duplicate vertex at ({}, {}) appeared and was ignored.",
            p.x, p.y
        ));
    }

    // Replayed updates: the output then describes the final mesh, its
    // surviving vertices numbered densely in the order of their numbers.
    let extra_vertices = built.mesh.vertex_count() + built.duplicates.len() != node.points.len();
    let (node, built) = match &args.ops {
        None if !extra_vertices => (node, built),
        None => {
            // Vertices added where segments cross: numbered after the input's.
            let mut numbering = Numbering::new(node.first_index, &built.input_vertex);
            for v in built.mesh.vertices() {
                numbering.add(v);
            }
            final_tables(&node, &numbering, built.mesh)
        }
        Some(path) => {
            let file = path.display().to_string();
            let ops = parse_ops(&read(path)?, &file)?;
            let t = Instant::now();
            let mut built = built;
            let mut numbering = Numbering::new(node.first_index, &built.input_vertex);
            for v in built.mesh.vertices() {
                numbering.add(v);
            }
            let mut failures = Vec::new();
            let summary = apply_ops(
                &mut built.mesh,
                &mut numbering,
                &ops,
                &file,
                args.strict,
                &mut |m| failures.push(m),
            )?;
            for f in &failures {
                let _ = writeln!(err, "{f}");
            }
            say_to(
                out,
                sw.quiet,
                format!(
                    "Replayed {}: {} operations done, {} refused, in {:.3} ms.",
                    file,
                    summary.done,
                    summary.failed,
                    t.elapsed().as_secs_f64() * 1e3
                ),
            );
            final_tables(&node, &numbering, built.mesh)
        }
    };
    let mut say = |s: String| {
        if !sw.quiet {
            let _ = writeln!(out, "{s}");
        }
    };

    let t2 = Instant::now();
    // A failed check is the run's error, and then nothing is written.
    if sw.check {
        built.mesh.check().map_err(CliError::Check)?;
    }
    let t_check = t2.elapsed();

    let t3 = Instant::now();
    let input_paths: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    let mut staged = outputs::Outputs::new(&input_paths);
    write_outputs(
        &input,
        &node,
        &built,
        poly.as_ref(),
        args,
        &mut staged,
        &mut say,
    )?;
    let outputs = staged.commit()?;
    let t_write = t3.elapsed();

    if sw.verbose && !sw.quiet {
        for &c in &sw.ignored {
            if let Some((_, why)) = switches::IGNORED.iter().find(|&&(l, _)| l == c) {
                let _ = writeln!(out, "Note: -{c} changes nothing: {why}.");
            }
        }
        let stats = petal_io::stats::quality_stats(&built.mesh);
        let _ = writeln!(out);
        let _ = writeln!(out, "Statistics:");
        let _ = writeln!(out);
        let _ = writeln!(out, "  Input vertices: {input_vertices}");
        let _ = writeln!(
            out,
            "  Duplicate vertices merged: {}",
            built.duplicates.len()
        );
        let _ = write!(out, "{stats}");
        let _ = writeln!(out);
        let _ = writeln!(out, "Timings (milliseconds):");
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        let _ = writeln!(out, "  Reading:       {:10.3}", ms(t_read));
        let _ = writeln!(out, "  Triangulation: {:10.3}", ms(t_build));
        if sw.check {
            let _ = writeln!(out, "  Checking:      {:10.3}", ms(t_check));
        }
        let _ = writeln!(
            out,
            "  Writing:       {:10.3}  ({} files)",
            ms(t_write),
            outputs
        );
        let _ = writeln!(
            out,
            "Memory: {} bytes per triangle slot, {} bytes per vertex slot",
            Mesh::BYTES_PER_TRIANGLE,
            Mesh::BYTES_PER_VERTEX
        );
        if let Some(b) = peak_memory_bytes() {
            let _ = writeln!(
                out,
                "  Peak resident memory: {:.1} MiB",
                b as f64 / (1024.0 * 1024.0)
            );
        }
    }
    if sw.check && !sw.quiet {
        let kind = if built.mesh.is_delaunay() {
            " and Delaunay"
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "Checking consistency of the mesh: the mesh is consistent{kind}."
        );
    }
    Ok(())
}

/// Stages the files the switches ask for (they go into place together, at
/// the caller's commit).
fn write_outputs(
    input: &Path,
    node: &NodeFile,
    built: &petal_mesh::Built,
    poly: Option<&PolyFile>,
    args: &Args,
    staged: &mut outputs::Outputs,
    say: &mut dyn FnMut(String),
) -> Result<(), CliError> {
    let sw = &args.switches;
    let mesh = &built.mesh;
    // Triangle numbers output from the input's first index (0 or 1), and
    // from 0 under -z.
    let first = if sw.zero_based { 0 } else { node.first_index };
    // Output numbering: without -j every input point keeps its input number,
    // and a triangle names the first occurrence of a repeated point; with -j
    // the duplicates are dropped and the vertices numbered densely.
    // The input index of each vertex's first occurrence.
    // Slots are dense after a build, sparse after deletions: size by the
    // largest live slot.
    let slots = mesh.vertices().map(|v| v.index() + 1).max().unwrap_or(0);
    let mut first_input = vec![usize::MAX; slots];
    for (i, v) in built.input_vertex.iter().enumerate() {
        if first_input[v.index()] == usize::MAX {
            first_input[v.index()] = i;
        }
    }
    let number: Vec<usize> = if sw.jettison {
        let mut rank = vec![usize::MAX; slots];
        for (r, v) in mesh.vertices().enumerate() {
            rank[v.index()] = r;
        }
        rank
    } else {
        first_input.clone()
    };
    let num = |v: VertexId| number[v.index()];
    let base = output_base(input, sw.no_iteration);
    let markers_wanted = !sw.no_markers;
    if !sw.no_node {
        let hull: std::collections::HashSet<usize> =
            mesh.hull().iter().map(|v| v.index()).collect();
        // With -p the mesh holds Triangle's markers (markers.rs); without,
        // a vertex keeps its input marker and a hull vertex's 0 becomes 1.
        let marker_of = |i: usize, v: VertexId, in_mesh: bool| {
            if poly.is_some() && in_mesh {
                mesh.vertex_marker(v).unwrap_or(0)
            } else {
                output_marker(node, i, in_mesh && hull.contains(&v.index()))
            }
        };
        let (points, attrs, markers): (Vec<_>, Vec<f64>, Vec<i32>) = if sw.jettison {
            let mut attrs = Vec::new();
            let mut markers = Vec::new();
            let mut points = Vec::new();
            for v in mesh.vertices() {
                let i = first_input[v.index()];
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
                    let v = built.input_vertex[i];
                    marker_of(i, v, first_input[v.index()] == i)
                })
                .collect();
            (node.points.clone(), node.attributes.clone(), markers)
        };
        let path = with_ext(&base, "node");
        say(format!("Writing {}.", path.display()));
        let m = markers_wanted.then_some(markers.as_slice());
        staged.stage(
            &path,
            &triangle::write_node(&points, node.attribute_count, &attrs, m, first),
        )?;
    }
    // The index tables cost about as much as the mesh itself: build them only
    // for files that need them.
    let tables = if !sw.no_ele || sw.edges || sw.neighbors {
        MeshTables::new(mesh, num)
    } else {
        MeshTables::default()
    };
    if !sw.no_ele {
        let path = with_ext(&base, "ele");
        say(format!("Writing {}.", path.display()));
        // -A: each triangle's regional attribute (region i + 1 is the .poly's
        // region i; 0 elsewhere).
        let attributes: Option<Vec<f64>> = (sw.regional_attributes && poly.is_some()).then(|| {
            let regions = poly.map_or(&[][..], |p| p.regions.as_slice());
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
        staged.stage(
            &path,
            &triangle::write_ele_with_attributes(&tables.triangles, attributes.as_deref(), first),
        )?;
    }
    if let (Some(poly), false) = (poly, sw.no_poly) {
        // The segments as they are now: every constrained edge, with its marker.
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
                segments.push([num(a), num(b)]);
                markers.push(mesh.edge_marker(a, b).unwrap_or(0));
            }
        }
        let out_poly = PolyFile {
            nodes: NodeFile {
                points: Vec::new(),
                attribute_count: node.attribute_count,
                attributes: Vec::new(),
                markers: node.markers.as_ref().map(|_| Vec::new()),
                first_index: first,
            },
            nodes_in_poly: false,
            segments,
            segment_markers: markers_wanted.then_some(markers),
            holes: poly.holes.clone(),
            regions: poly.regions.clone(),
        };
        let path = with_ext(&base, "poly");
        say(format!("Writing {}.", path.display()));
        staged.stage(&path, &triangle::write_poly(&out_poly, false))?;
    }
    if sw.edges {
        let path = with_ext(&base, "edge");
        say(format!("Writing {}.", path.display()));
        let m = markers_wanted.then_some(tables.edge_markers.as_slice());
        staged.stage(&path, &triangle::write_edge(&tables.edges, m, first))?;
    }
    if sw.neighbors {
        let path = with_ext(&base, "neigh");
        say(format!("Writing {}.", path.display()));
        staged.stage(&path, &triangle::write_neigh(&tables.neighbors, first))?;
    }
    if let Some(svg) = &args.svg {
        say(format!("Writing {}.", svg.display()));
        let opts = SvgOptions {
            vertex_ids: args.svg_ids,
            legend: true,
            ..SvgOptions::default()
        };
        // Labelled as the output files number the vertices.
        let label = |v: VertexId| (number[v.index()] + first).to_string();
        staged.stage(svg, &mesh_svg_labelled(mesh, &opts, &label))?;
    }
    Ok(())
}

fn say_to(out: &mut dyn Write, quiet: bool, s: String) {
    if !quiet {
        let _ = writeln!(out, "{s}");
    }
}

/// The node table and vertex map of the mesh after replayed updates: a row
/// for each number whose vertex lives, in the order of the numbers. Input
/// points keep their attributes and markers, and a repeated input point
/// keeps its row (as a duplicate of its first occurrence, the way the
/// build reports it) while that vertex lives; new vertices have zero
/// attributes and marker 0.
fn final_tables(
    node: &NodeFile,
    numbering: &Numbering,
    mesh: Mesh,
) -> (NodeFile, petal_mesh::Built) {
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
    let built = petal_mesh::Built {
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
