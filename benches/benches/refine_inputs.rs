//! The refinement bench inputs and the two runners (petal, Triangle 1.6),
//! shared by `benches/refine.rs` and `examples/refine_compare.rs`.

use std::ffi::CString;

use petal_benches::{lakes, narrow_fan, smooth_curve, spiky_polygon, unit_square, Graph};
use petal_refine::{Encroachment, Options, Placement, Refiner};
use petal_update::pslg::{build_pslg, PslgOptions};

/// One input with its bounds: Triangle's switches and petal's options
/// (the example prints `name`, the bench uses `input` and `bounds`).
#[allow(dead_code)]
pub struct Case {
    /// The input (the criterion group is `refine_<input>`).
    pub input: &'static str,
    /// The bounds (the criterion parameter).
    pub bounds: &'static str,
    pub name: &'static str,
    pub graph: Graph,
    pub min_angle: Option<f64>,
    pub max_area: Option<f64>,
    /// The domain is the convex hull (no faces to exclude).
    pub convex: bool,
    /// A cap on the Steiner points of every engine (Triangle's `-S`), for
    /// bounds no engine is sure to reach.
    pub max_steiner: Option<usize>,
    /// Whether spade runs it: spade's `refine` does not end at 34 degrees
    /// on the spiky polygon, so the q34 cases are petal's and Triangle's.
    pub spade: bool,
}

#[allow(dead_code)]
pub fn cases() -> Vec<Case> {
    cases_named("")
}

/// The cases whose name contains `filter`, only those inputs made (the
/// smooth curves take a tenth of a second each, which the profiling
/// drivers would otherwise count).
#[allow(dead_code)]
pub fn cases_named(filter: &str) -> Vec<Case> {
    let mut out = Vec::new();
    let mut case = |input: &'static str, graph: fn() -> Graph, q: Option<f64>, a: Option<f64>| {
        let bounds = match (q, a) {
            (Some(q), _) => leak(format!("q{q}")),
            (None, Some(a)) => leak(format!("a{a:e}")),
            (None, None) => "none",
        };
        let name = format!("{input}_{bounds}");
        if !name.contains(filter) {
            return;
        }
        out.push(Case {
            input,
            bounds,
            name: leak(name),
            graph: graph(),
            min_angle: q,
            max_area: a,
            convex: input.starts_with("fan") || input.starts_with("unit"),
            max_steiner: None,
            spade: q.is_none_or(|q| q < 34.0),
        });
    };
    // 34 degrees: where aCute is measured against Triangle, just above
    // what Ruppert-style refinement reaches reliably in practice.
    for q in [20.0, 30.0, 33.0, 34.0] {
        case("smooth_1e5", || smooth_curve(100_000), Some(q), None);
        case("lakes_1e4", || lakes(10_000, 3), Some(q), None);
        case("spiky_1e3", || spiky_polygon(1_000, 1.0), Some(q), None);
        case("fan_0.1deg", || narrow_fan(0.1), Some(q), None);
    }
    case("unit_square", unit_square, None, Some(1e-6));
    out
}

#[allow(dead_code)]
fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// What a run produced (the bench reads the count, the example all).
#[allow(dead_code)]
pub struct Outcome {
    pub steiner: usize,
    pub triangles: usize,
    pub min_angle: f64,
}

/// petal as the CLI's `-q` runs it: off-centres, and aCute's relocation of
/// free vertices.
#[allow(dead_code)]
pub fn petal_refine_run(case: &Case) -> Outcome {
    petal_run_with(case, Placement::OffCenter, true)
}

/// [`petal_refine_run`] without aCute's relocation (`--no-relocate`):
/// Triangle's algorithm.
#[allow(dead_code)]
pub fn petal_unmoved_run(case: &Case) -> Outcome {
    petal_run_with(case, Placement::OffCenter, false)
}

/// petal with Erten and Üngör's locally optimal points and their
/// relocation of free vertices (aCute, `--method acute`).
#[allow(dead_code)]
pub fn petal_acute_run(case: &Case) -> Outcome {
    petal_run_with(case, Placement::LocallyOptimal, true)
}

/// [`petal_acute_run`] without the relocation (`--no-relocate`).
#[allow(dead_code)]
pub fn petal_acute_unmoved_run(case: &Case) -> Outcome {
    petal_run_with(case, Placement::LocallyOptimal, false)
}

/// petal's options for a case: Triangle's rules (diametral lenses, as
/// Triangle 1.6 uses with `-q`), the case's bounds and cap.
pub fn petal_options(case: &Case, placement: Placement, relocate: bool) -> Options {
    Options {
        min_angle: case.min_angle,
        max_area: case.max_area,
        encroachment: Encroachment::DiametralLens,
        placement,
        relocate,
        max_steiner: case.max_steiner,
        ..Options::default()
    }
}

#[allow(dead_code)]
fn petal_run_with(case: &Case, placement: Placement, relocate: bool) -> Outcome {
    let built = build_pslg(&case.graph.pslg(), PslgOptions::default()).expect("a valid PSLG");
    let options = petal_options(case, placement, relocate);
    let mut refiner = Refiner::new(built.mesh, options).expect("valid options");
    let report = refiner.run().expect("refinement runs");
    Outcome {
        steiner: report.steiner(),
        triangles: report.triangles,
        min_angle: report.min_angle,
    }
}

#[allow(dead_code)]
fn switches(case: &Case) -> String {
    let mut s = String::from("pzQ");
    if let Some(q) = case.min_angle {
        s.push_str(&format!("q{q}"));
    }
    if let Some(a) = case.max_area {
        s.push_str(&format!("a{a:.12}"));
    }
    if let Some(n) = case.max_steiner {
        s.push_str(&format!("S{n}"));
    }
    s
}

/// Triangle 1.6 through `triangle-rs` with the switches of the case.
#[allow(dead_code)]
pub fn triangle_refine(case: &Case) -> Outcome {
    use triangle_rs::{triangulate, triangulateio, trifree};
    let g = &case.graph;
    let mut pts: Vec<f64> = g.points.iter().flat_map(|p| [p.x, p.y]).collect();
    let mut segs: Vec<i32> = g
        .segments
        .iter()
        .flat_map(|&[a, b]| [a as i32, b as i32])
        .collect();
    let mut holes: Vec<f64> = g.holes.iter().flat_map(|p| [p.x, p.y]).collect();
    let mut input = triangulateio {
        pointlist: pts.as_mut_ptr(),
        numberofpoints: g.points.len() as i32,
        segmentlist: segs.as_mut_ptr(),
        numberofsegments: g.segments.len() as i32,
        holelist: if holes.is_empty() {
            std::ptr::null_mut()
        } else {
            holes.as_mut_ptr()
        },
        numberofholes: g.holes.len() as i32,
        ..Default::default()
    };
    let mut out = triangulateio::default();
    let sw = CString::new(switches(case)).expect("no NUL");
    // SAFETY: `input` points at live vectors of the sizes it states; Triangle
    // allocates every output array of `out`, freed below with trifree.
    unsafe {
        triangulate(
            sw.as_ptr() as *mut _,
            &mut input,
            &mut out,
            std::ptr::null_mut(),
        );
        let n = out.numberofpoints as usize;
        let p = std::slice::from_raw_parts(out.pointlist, 2 * n);
        let nt = out.numberoftriangles as usize;
        let tl = std::slice::from_raw_parts(out.trianglelist, 3 * nt);
        let mut min_angle = 180.0f64;
        for t in 0..nt {
            let at = |k: usize| {
                (
                    p[2 * tl[3 * t + k] as usize],
                    p[2 * tl[3 * t + k] as usize + 1],
                )
            };
            for k in 0..3 {
                let (a, b, c) = (at(k), at((k + 1) % 3), at((k + 2) % 3));
                let (ux, uy, wx, wy) = (b.0 - a.0, b.1 - a.1, c.0 - a.0, c.1 - a.1);
                min_angle = min_angle.min(
                    (ux * wy - uy * wx)
                        .abs()
                        .atan2(ux * wx + uy * wy)
                        .to_degrees(),
                );
            }
        }
        for ptr in [
            out.pointlist as *mut i32,
            out.pointmarkerlist,
            out.trianglelist,
            out.segmentlist,
            out.segmentmarkerlist,
        ] {
            if !ptr.is_null() {
                trifree(ptr);
            }
        }
        Outcome {
            steiner: n - g.points.len(),
            triangles: nt,
            min_angle,
        }
    }
}

/// spade 2's `refine` on the same graph: its constrained Delaunay bulk load,
/// then refinement to the same angle (or area) bound, faces outside the
/// domain excluded where the domain is not convex (spade finds them by
/// parity from the outside; on the fan its dangling segments would flip the
/// parity and exclude every face). Its added vertices are capped at 4e6,
/// since spade does not always end at high bounds on its own.
#[allow(dead_code)]
pub fn spade_refine(case: &Case) -> Outcome {
    use spade::{
        AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation,
    };
    let g = &case.graph;
    let vertices: Vec<Point2<f64>> = g.points.iter().map(|p| Point2::new(p.x, p.y)).collect();
    let edges: Vec<[usize; 2]> = g.segments.clone();
    let mut cdt: ConstrainedDelaunayTriangulation<Point2<f64>> =
        ConstrainedDelaunayTriangulation::bulk_load_cdt(vertices, edges).expect("a valid PSLG");
    let mut params = RefinementParameters::<f64>::new()
        .exclude_outer_faces(!case.convex)
        .with_max_additional_vertices(case.max_steiner.unwrap_or(4_000_000))
        .with_angle_limit(AngleLimit::from_deg(case.min_angle.unwrap_or(0.0)));
    if let Some(a) = case.max_area {
        params = params.with_max_allowed_area(a);
    }
    let result = cdt.refine(params);
    let excluded: std::collections::HashSet<usize> =
        result.excluded_faces.iter().map(|f| f.index()).collect();
    let mut min_angle = 180.0f64;
    let mut triangles = 0;
    for face in cdt.inner_faces() {
        if excluded.contains(&face.fix().index()) {
            continue;
        }
        triangles += 1;
        let [a, b, c] = face.positions();
        for (o, u, w) in [(a, b, c), (b, c, a), (c, a, b)] {
            let (ux, uy, wx, wy) = (u.x - o.x, u.y - o.y, w.x - o.x, w.y - o.y);
            min_angle = min_angle.min(
                (ux * wy - uy * wx)
                    .abs()
                    .atan2(ux * wx + uy * wy)
                    .to_degrees(),
            );
        }
    }
    Outcome {
        steiner: cdt.num_vertices() - g.points.len(),
        triangles,
        min_angle,
    }
}
