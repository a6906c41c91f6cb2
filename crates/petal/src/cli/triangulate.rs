//! One run on one input file, in phases: read, build, replay, check, write,
//! report. Each phase hands the next a named value, and the outputs are
//! staged so that nothing is written unless every phase succeeded.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use petal_io::svg::Mark;
use petal_io::triangle::{self, EleFile, NodeFile, PolyFile};
use petal_mesh::{Built, Mesh, VertexId};
use petal_update::pslg::{build_pslg, Crossings, PslgOptions};

use super::write::{final_tables, write_outputs, Written};
use super::{
    apply_ops, markers, ops, outputs, parse_ops, peak_memory_bytes, progress, read, remesh,
    switches, with_ext, Args, CliError, Numbering, Switches,
};

/// Progress lines, unless `-Q`.
pub(super) struct Log<'a> {
    out: &'a mut dyn Write,
    quiet: bool,
}

impl Log<'_> {
    pub(super) fn say(&mut self, line: String) {
        if !self.quiet {
            let _ = writeln!(self.out, "{line}");
        }
    }
}

/// What the read phase found: the input file (and the `.node` file a
/// `.poly` without vertices names), and every file the run reads, which no
/// output may replace.
struct Input {
    path: PathBuf,
    name: String,
    node: NodeFile,
    poly: Option<PolyFile>,
    /// With -r: the mesh's triangles, and the `.area` file's bounds.
    ele: Option<EleFile>,
    areas: Option<Vec<Option<f64>>>,
    read_from: Vec<PathBuf>,
}

/// Milliseconds per phase, for `-V`.
#[derive(Default)]
struct Timings {
    read: Duration,
    build: Duration,
    refine: Duration,
    check: Duration,
    write: Duration,
    files: usize,
}

/// Triangulates one input as the switches say and writes the outputs.
pub(super) fn triangulate_file(
    input: &Path,
    args: &Args,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> Result<(), CliError> {
    let (path, switches) = resolve_input(input, &args.switches)?;
    let sw = &switches;
    let mut log = Log {
        out,
        quiet: sw.quiet,
    };
    let mut time = Timings::default();

    let t = Instant::now();
    let mut input = if sw.refine {
        read_mesh(path, sw, args.ops.as_ref(), &mut log)?
    } else {
        read_input(path, sw.pslg, args.ops.as_ref(), &mut log)?
    };
    time.read = t.elapsed();
    let input_vertices = input.node.points.len();

    let t = Instant::now();
    let (built, region_areas) = build(&input, sw, &mut log)?;
    time.build = t.elapsed();
    for d in &built.duplicates {
        let p = input.node.points[d.input];
        log.say(format!(
            "Warning:  A duplicate vertex at ({}, {}) appeared and was ignored.",
            p.x, p.y
        ));
    }

    let t = Instant::now();
    let (built, refiner) = refine(built, sw, &region_areas, &input, &mut log)?;
    time.refine = t.elapsed();

    // With refinement, --ops go through the refiner, which repairs the
    // bounds after each one.
    let (node, built, refined) = replay(
        std::mem::take(&mut input.node),
        built,
        refiner,
        args,
        &mut log,
        err,
    )?;

    let t = Instant::now();
    // A failed check is the run's error, and then nothing is written.
    if sw.check {
        built.mesh.check().map_err(CliError::Check)?;
    }
    time.check = t.elapsed();

    let t = Instant::now();
    let read_from: Vec<&Path> = input.read_from.iter().map(PathBuf::as_path).collect();
    let mut staged = outputs::Outputs::new(&read_from);
    let marks = refined.as_ref().map_or(&[][..], |r| r.marks.as_slice());
    let written = Written {
        node: &node,
        built: &built,
        poly: input.poly.as_ref(),
        marks,
    };
    write_outputs(
        &input.path,
        &written,
        // The switches as the input's name completed them (`.poly`: -p).
        &Args {
            switches: switches.clone(),
            ..args.clone()
        },
        &mut staged,
        &mut |s| log.say(s),
    )?;
    time.files = staged.commit()?;
    time.write = t.elapsed();

    if sw.verbose && !sw.quiet {
        report(log.out, sw, &built, input_vertices, &time);
        if let Some(r) = &refined {
            refinement_report(log.out, &r.report);
        }
    }
    if sw.check && !sw.quiet {
        let kind = if built.mesh.is_delaunay() {
            " and Delaunay"
        } else {
            ""
        };
        log.say(format!(
            "Checking consistency of the mesh: the mesh is consistent{kind}."
        ));
    }
    Ok(())
}

/// Triangle's rules for the input name: `.node` and `.poly` are stripped,
/// and `.poly` implies -p; then -p reads `name.poly`, else `name.node` (so
/// `-p x` and `-p x.node` read `x.poly`, and `a.1` reads `a.1.node`).
fn resolve_input(input: &Path, switches: &Switches) -> Result<(PathBuf, Switches), CliError> {
    let given = input.display().to_string();
    let mut switches = switches.clone();
    switches.pslg |= given.ends_with(".poly");
    // Triangle: an `.ele` name implies -r, an `.area` name -r and -a.
    switches.refine |= given.ends_with(".ele") || given.ends_with(".area");
    switches.region_areas |= given.ends_with(".area");
    let stem = [".node", ".poly", ".ele", ".area"]
        .iter()
        .find_map(|ext| given.strip_suffix(ext))
        .unwrap_or(&given);
    // With -r the run is named for the .node file, and reads the rest.
    let ext = if switches.pslg && !switches.refine {
        "poly"
    } else {
        "node"
    };
    Ok((with_ext(Path::new(stem), ext), switches))
}

/// Reads the `.node` file, or the `.poly` file and, when it lists no
/// vertices, the `.node` file of the same name.
fn read_input(
    path: PathBuf,
    pslg: bool,
    ops: Option<&PathBuf>,
    log: &mut Log,
) -> Result<Input, CliError> {
    let name = path.display().to_string();
    log.say(format!("Opening {name}."));
    let mut read_from: Vec<PathBuf> = vec![path.clone()];
    read_from.extend(ops.cloned());
    if !pslg {
        let node = triangle::parse_node(&read(&path)?, &name)?;
        return Ok(Input {
            path,
            name,
            node,
            poly: None,
            ele: None,
            areas: None,
            read_from,
        });
    }
    let text = read(&path)?;
    let lists_none = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .find(|l| !l.is_empty())
        .and_then(|l| l.split_whitespace().next())
        == Some("0");
    let poly = if lists_none {
        let node_path = path.with_extension("node");
        let node_name = node_path.display().to_string();
        log.say(format!("Opening {node_name}."));
        let node = triangle::parse_node(&read(&node_path)?, &node_name)?;
        read_from.push(node_path);
        triangle::parse_poly(&text, &name, Some(&node))?
    } else {
        triangle::parse_poly(&text, &name, None)?
    };
    Ok(Input {
        path,
        name,
        node: poly.nodes.clone(),
        poly: Some(poly),
        ele: None,
        areas: None,
        read_from,
    })
}

/// -r: the `.node` and `.ele` files of a mesh, its `.poly` file with -p
/// (whose vertices are the `.node` file's), its `.area` file with -a alone.
fn read_mesh(
    node_path: PathBuf,
    sw: &Switches,
    ops: Option<&PathBuf>,
    log: &mut Log,
) -> Result<Input, CliError> {
    let mut read_from: Vec<PathBuf> = ops.into_iter().cloned().collect();
    let mut open = |ext: &str, log: &mut Log| -> Result<(PathBuf, String, String), CliError> {
        let path = node_path.with_extension(ext);
        let name = path.display().to_string();
        log.say(format!("Opening {name}."));
        let text = read(&path)?;
        read_from.push(path.clone());
        Ok((path, name, text))
    };
    let (_, node_name, text) = open("node", log)?;
    let node = triangle::parse_node(&text, &node_name)?;
    let (_, ele_name, text) = open("ele", log)?;
    let ele = triangle::parse_ele(&text, &ele_name, &node)?;
    let poly = if sw.pslg {
        let (_, poly_name, text) = open("poly", log)?;
        let poly = triangle::parse_poly(&text, &poly_name, Some(&node))?;
        if poly.nodes_in_poly {
            return Err(CliError::Usage(format!(
                "{poly_name}: with -r the vertices come from {node_name}; the .poly file must list none"
            )));
        }
        Some(poly)
    } else {
        None
    };
    let areas = if sw.region_areas {
        let (_, area_name, text) = open("area", log)?;
        Some(triangle::parse_area(
            &text,
            &area_name,
            ele.triangles.len(),
        )?)
    } else {
        None
    };
    Ok(Input {
        path: node_path,
        name: node_name,
        node,
        poly,
        ele: Some(ele),
        areas,
        read_from,
    })
}

/// The Delaunay triangulation of the vertices, or the constrained one of
/// the PSLG with Triangle's markers; with the regions' area bounds.
fn build(
    input: &Input,
    sw: &Switches,
    log: &mut Log,
) -> Result<(Built, Vec<Option<f64>>), CliError> {
    // -r: the graph of the mesh (its boundary edges as segments).
    let mesh_graph = match &input.ele {
        Some(ele) => {
            let kept = remesh::kept_edges(&input.node.points, &ele.triangles, &input.name)?;
            let graph = remesh::graph_of_mesh(&input.node, input.poly.as_ref(), &kept);
            Some((kept.boundary, graph))
        }
        None => None,
    };
    let boundary = mesh_graph.as_ref().map(|(edges, _)| edges);
    let poly = mesh_graph
        .as_ref()
        .map(|(_, graph)| graph)
        .or(input.poly.as_ref());
    let Some(poly) = poly else {
        log.say("Constructing Delaunay triangulation by incremental insertion (BRIO order, Lawson's flips, exact predicates; large inputs in parallel strips zipped by divide-and-conquer merges).".into());
        let built = Mesh::delaunay(&input.node.points).map_err(|source| CliError::Mesh {
            file: input.name.clone(),
            source,
        })?;
        return Ok((built, Vec::new()));
    };
    log.say(
        "Constructing constrained Delaunay triangulation (segments as constraints, exact predicates)."
            .into(),
    );
    let pslg = poly.to_pslg();
    let opts = PslgOptions {
        keep_convex_hull: sw.convex_hull,
        ignore_holes: sw.ignore_holes,
        crossings: Crossings::Split,
    };
    let pm = build_pslg(&pslg, opts).map_err(|e| {
        CliError::Usage(format!(
            "{}: {}",
            input.name,
            e.numbered_from(poly.nodes.first_index)
        ))
    })?;
    if pm.merged_segments > 0 {
        log.say(format!(
            "Warning:  {} repeated or degenerate segments were merged.",
            pm.merged_segments
        ));
    }
    if !pm.steiner.is_empty() {
        log.say(format!(
            "Warning:  {} vertices were added where segments cross.",
            pm.steiner.len()
        ));
    }
    let mut mesh = pm.mesh;
    if let Some(edges) = boundary {
        remesh::exclude_uncovered(&mut mesh, &pm.input_vertex, edges).map_err(|source| {
            CliError::Mesh {
                file: input.name.clone(),
                source,
            }
        })?;
    }
    // Triangle's markers: the input's on the vertices (a repeated point
    // keeps its first occurrence's), then the segments' and the
    // boundary's (markers.rs).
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
    let region_areas = pm.regions.iter().map(|r| r.max_area).collect();
    let built = Built {
        mesh,
        input_vertex: pm.input_vertex,
        duplicates: pm.duplicates,
    };
    Ok((built, region_areas))
}

/// `-q`, `-a`, `-S`: Delaunay refinement of the built mesh; the report for
/// `-V`. Without those switches the mesh is returned as it is.
fn refine(
    mut built: Built,
    sw: &Switches,
    region_areas: &[Option<f64>],
    input: &Input,
    log: &mut Log,
) -> Result<(Built, Option<Refining>), CliError> {
    let name = input.name.as_str();
    if sw.min_angle.is_none()
        && sw.max_area.is_none()
        && sw.max_angle.is_none()
        && !sw.region_areas
        && !sw.conforming
    {
        return Ok((built, None));
    }
    log.say("Adding Steiner points to enforce quality.".into());
    let options = petal_refine::Options {
        min_angle: sw.min_angle,
        max_area: sw.max_area,
        region_areas: sw.region_areas,
        max_steiner: sw.max_steiner,
        // Triangle's rule unless -D: subsegments are encroached within
        // their diametral lens.
        encroachment: if sw.conforming {
            petal_refine::Encroachment::DiametralCircle
        } else {
            petal_refine::Encroachment::DiametralLens
        },
        max_angle: sw.max_angle,
        relocate: !sw.no_relocate,
        // aCute's placement by default with -U, as in aCute.
        placement: match sw.method {
            Some(switches::Method::Ruppert) => petal_refine::Placement::Circumcenter,
            Some(switches::Method::OffCenter) => petal_refine::Placement::OffCenter,
            Some(switches::Method::Acute) => petal_refine::Placement::LocallyOptimal,
            None if sw.max_angle.is_some() => petal_refine::Placement::LocallyOptimal,
            None => petal_refine::Placement::OffCenter,
        },
        split_segments: match sw.no_bisect {
            0 => petal_refine::SegmentSplits::All,
            1 => petal_refine::SegmentSplits::InteriorOnly,
            _ => petal_refine::SegmentSplits::Never,
        },
    };
    let mesh = std::mem::take(&mut built.mesh);
    let mut refiner = petal_refine::Refiner::with_regions(mesh, options, region_areas)
        .map_err(|e| CliError::Usage(format!("{name}: {e}")))?;
    // -ra: each input triangle's bound, wherever its area now lies.
    if let (Some(ele), Some(areas)) = (&input.ele, &input.areas) {
        let bounds = remesh::AreaBounds::new(&input.node.points, ele, areas.clone());
        refiner = refiner.with_unsuitable(move |corners, area| bounds.too_large(corners, area));
    }
    let show = progress::wanted(sw.quiet, std::io::stderr().is_terminal());
    let report =
        progress::run(&mut refiner, show).map_err(|e| CliError::Usage(format!("{name}: {e}")))?;
    if report.capped {
        log.say(format!(
            "Warning:  the Steiner point limit ({}) ended refinement with {} triangles still bad.",
            report.steiner(),
            report.still_bad
        ));
    }
    Ok((built, Some((refiner, report))))
}

/// A refiner holding the mesh, and its report so far.
type Refining = (petal_refine::Refiner, petal_refine::Report);

/// The report for -V and the triangles --svg marks: what stayed bad, and
/// what of it no point could fix.
fn finish_refinement(refiner: &petal_refine::Refiner, report: petal_refine::Report) -> Refined {
    let sorted = |mut c: [VertexId; 3]| {
        c.sort_unstable();
        c
    };
    let unfixable: std::collections::HashSet<[VertexId; 3]> = report
        .unfixable
        .iter()
        .map(|u| sorted(u.corners()))
        .collect();
    let mesh = refiner.mesh();
    let marks = refiner
        .bad_triangles()
        .filter_map(|t| mesh.triangle_vertices(t).ok())
        .map(|c| {
            let mark = if unfixable.contains(&sorted(c)) {
                Mark::Unfixable
            } else {
                Mark::Bad
            };
            (c, mark)
        })
        .collect();
    Refined { report, marks }
}

/// What refinement reports, and the triangles the picture marks.
struct Refined {
    report: petal_refine::Report,
    marks: Vec<([VertexId; 3], Mark)>,
}

/// `-V` after refinement: Steiner points by kind, the angles reached, and
/// what stayed bad.
fn refinement_report(out: &mut dyn Write, r: &petal_refine::Report) {
    let _ = writeln!(out);
    let _ = writeln!(out, "Refinement:");
    let _ = writeln!(out, "  Steiner points on segments:     {}", r.segment);
    let _ = writeln!(out, "  Steiner points at circumcentres: {}", r.circumcenter);
    let _ = writeln!(out, "  Steiner points at off-centres:  {}", r.off_center);
    if r.deleted > 0 {
        let _ = writeln!(
            out,
            "  Free vertices deleted again:    {} (in a diametral circle before its split)",
            r.deleted
        );
    }
    if r.relocated > 0 {
        let _ = writeln!(out, "  Free vertices relocated:        {}", r.relocated);
    }
    if r.removed > 0 {
        let _ = writeln!(
            out,
            "  Steiner points removed:         {} (not needed at the end)",
            r.removed
        );
    }
    if r.voronoi_edge + r.sink > 0 {
        let _ = writeln!(
            out,
            "  Steiner points on Voronoi edges: {}, at sinks: {}",
            r.voronoi_edge, r.sink
        );
    }
    let _ = writeln!(
        out,
        "  Angles: smallest {:.4}, largest {:.4} degrees; largest area {:.6e}",
        r.min_angle, r.max_angle, r.max_area
    );
    let _ = writeln!(
        out,
        "  Triangles still bad: {} (left at small input angles or by precision: {}; unsplittable subsegments: {})",
        r.still_bad,
        r.unfixable.len(),
        r.unsplittable.len()
    );
    let bins: Vec<String> = r
        .histogram
        .iter()
        .enumerate()
        .map(|(i, n)| format!("{}-{}: {n}", 10 * i, 10 * (i + 1)))
        .collect();
    let _ = writeln!(out, "  Smallest angles (degrees): {}", bins.join(", "));
}

/// Replays `--ops` on the mesh; the output then describes the final mesh,
/// its surviving vertices numbered densely in the order of their numbers.
/// Vertices added where segments cross are numbered after the input's.
fn replay(
    node: NodeFile,
    mut built: Built,
    mut refining: Option<Refining>,
    args: &Args,
    log: &mut Log,
    err: &mut dyn Write,
) -> Result<(NodeFile, Built, Option<Refined>), CliError> {
    // After refinement the mesh is the refiner's until the end.
    let finish = |built: &mut Built, refining: Option<Refining>, ops_ran: bool| {
        refining.map(|(refiner, report)| {
            let report = if ops_ran { refiner.report() } else { report };
            let refined = finish_refinement(&refiner, report);
            built.mesh = refiner.into_mesh();
            refined
        })
    };
    let mesh = refining.as_ref().map_or(&built.mesh, |(r, _)| r.mesh());
    let extra_vertices = mesh.vertex_count() + built.duplicates.len() != node.points.len();
    if args.ops.is_none() && !extra_vertices {
        let refined = finish(&mut built, refining, false);
        return Ok((node, built, refined));
    }
    let mut numbering = Numbering::new(node.first_index, &built.input_vertex);
    for v in mesh.vertices() {
        numbering.add(v);
    }
    let mut ops_ran = false;
    if let Some(path) = &args.ops {
        let file = path.display().to_string();
        let ops = parse_ops(&read(path)?, &file)?;
        let t = Instant::now();
        let mut failures = Vec::new();
        let mut fail = |m| failures.push(m);
        let mut repairing;
        let target: &mut dyn ops::OpTarget = match refining.as_mut() {
            Some((refiner, _)) => {
                repairing = ops::Repairing(refiner);
                &mut repairing
            }
            None => &mut built.mesh,
        };
        let summary = apply_ops(target, &mut numbering, &ops, &file, args.strict, &mut fail)?;
        ops_ran = true;
        if let Some((refiner, _)) = &refining {
            for v in refiner.mesh().vertices() {
                numbering.add(v);
            }
        }
        for f in &failures {
            let _ = writeln!(err, "{f}");
        }
        log.say(format!(
            "Replayed {}: {} operations done, {} refused, in {:.3} ms.",
            file,
            summary.done,
            summary.failed,
            t.elapsed().as_secs_f64() * 1e3
        ));
    }
    let refined = finish(&mut built, refining, ops_ran);
    let (node, built) = final_tables(&node, &numbering, built.mesh);
    Ok((node, built, refined))
}

/// `-V`: ignored switches, quality statistics, timings and memory.
fn report(
    out: &mut dyn Write,
    sw: &Switches,
    built: &Built,
    input_vertices: usize,
    time: &Timings,
) {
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
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let _ = writeln!(out, "  Reading:       {:10.3}", ms(time.read));
    let _ = writeln!(out, "  Triangulation: {:10.3}", ms(time.build));
    if time.refine > Duration::ZERO {
        let _ = writeln!(out, "  Refinement:    {:10.3}", ms(time.refine));
    }
    if sw.check {
        let _ = writeln!(out, "  Checking:      {:10.3}", ms(time.check));
    }
    let _ = writeln!(
        out,
        "  Writing:       {:10.3}  ({} files)",
        ms(time.write),
        time.files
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
