//! The refinement fuzzer: random point sets (the degenerate families of
//! `points.rs`) and random polygons as PSLGs (the shapes of `polygon.rs`,
//! at scales down to 2^-120 and up to 2^180), random angle and area
//! bounds, placements and encroachment rules, each run to its end under a
//! Steiner cap. The oracle shares no code with the engine: `robust`'s
//! incircle on every unconstrained edge of a domain triangle, the input
//! vertices where they were, the area bound, and every triangle below the
//! angle bound named in the report (or the cap reported). A run that
//! returns an error, panics or breaks a claim is a finding.

use std::collections::HashSet;

use petal_mesh::{DVec2, Mesh, VertexId};
use petal_refine::{Encroachment, Options, Placement, Refiner, SegmentSplits};
use petal_update::pslg::{build_pslg, Crossings, Pslg, PslgOptions, Segment};

use crate::points::point_set;
use crate::polygon::{is_simple, random_shape};
use crate::rng::Rng;

/// Steiner points per case: enough for real refinement of small inputs,
/// few enough that a case takes milliseconds.
const CAP: usize = 4_000;

/// One random input and its bounds; returns the Steiner points inserted.
pub fn run_one(rng: &mut Rng) -> Result<usize, String> {
    let (name, mesh, input) = random_input(rng)?;
    let Some(mesh) = mesh else { return Ok(0) };
    let (lo, hi) = input
        .iter()
        .fold((input[0], input[0]), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    let extent = (hi - lo).max_element();
    let min_angle = match rng.below(4) {
        0 => None,
        1 => Some(rng.unit() * 20.0),
        2 => Some(20.0 + rng.unit() * 14.0),
        _ => Some(*rng.pick(&[20.0, 30.0, 33.0, 34.0, 40.0])),
    };
    let max_area = (min_angle.is_none() || rng.chance(0.3))
        .then(|| extent * extent * *rng.pick(&[0.5, 0.05, 0.01, 0.002]));
    let max_angle = rng
        .chance(0.2)
        .then(|| *rng.pick(&[95.0, 100.0, 110.0, 120.0]));
    let options = Options {
        min_angle,
        max_area,
        max_angle,
        relocate: rng.chance(0.3),
        placement: *rng.pick(&[
            Placement::Circumcenter,
            Placement::OffCenter,
            Placement::LocallyOptimal,
        ]),
        encroachment: *rng.pick(&[Encroachment::DiametralCircle, Encroachment::DiametralLens]),
        max_steiner: Some(CAP),
        split_segments: if rng.chance(0.75) {
            SegmentSplits::All
        } else {
            *rng.pick(&[SegmentSplits::InteriorOnly, SegmentSplits::Never])
        },
        ..Options::default()
    };
    let what = format!("{name}, {options:?}, input points {input:?}");
    let length = constrained_length(&mesh);
    let mut refiner = Refiner::new(mesh, options).map_err(|e| format!("{what}: refused: {e}"))?;
    let report = refiner
        .run()
        .map_err(|e| format!("{what}: run failed: {e}"))?;
    check(&refiner, &input, &options, &report).map_err(|e| format!("{what}: {e}"))?;
    let after = constrained_length(refiner.mesh());
    // Refinement adds the domain's hull as segments where the input had
    // none; it never shortens what there was.
    if after < length * (1.0 - 1e-9) {
        return Err(format!(
            "{what}: constraints of length {length} became {after}"
        ));
    }
    if rng.chance(0.25) {
        edit_and_repair(rng, &mut refiner, lo, hi).map_err(|e| format!("{what}: {e}"))?;
        let report = refiner.report();
        check(&refiner, &input, &options, &report)
            .map_err(|e| format!("{what}: after edits and repairs: {e}"))?;
    }
    Ok(report.steiner())
}

/// A few updates of the refined mesh through `Refiner::edit` (survey
/// points in and out of the box, and some of them deleted again), each
/// repaired: a refused edit must leave the mesh as it was.
fn edit_and_repair(
    rng: &mut Rng,
    refiner: &mut Refiner,
    lo: DVec2,
    hi: DVec2,
) -> Result<(), String> {
    use petal_update::{Mode, Update};
    let mut made: Vec<VertexId> = Vec::new();
    for _ in 0..1 + rng.below(6) {
        let before = refiner.mesh().clone();
        let size = hi - lo;
        let p = lo - size * 0.1 + size * 1.2 * DVec2::new(rng.unit(), rng.unit());
        let refused = match (rng.below(3), made.last().copied()) {
            (2, Some(v)) => {
                made.pop();
                refiner
                    .edit(|m| m.delete_vertex(v, Mode::Delaunay))
                    .is_err()
            }
            _ => match refiner.edit(|m| m.insert_vertex(p, Mode::Delaunay)) {
                Ok(v) => {
                    made.push(v);
                    false
                }
                Err(_) => true,
            },
        };
        if refused && refiner.mesh() != &before {
            return Err("a refused edit changed the mesh".into());
        }
        refiner
            .repair()
            .map_err(|e| format!("the repair after an edit failed: {e}"))?;
    }
    Ok(())
}

pub(crate) type Input = (&'static str, Option<Mesh>, Vec<DVec2>);

/// Segments inside (and across) the polygon: from its vertices to new
/// points in its box and between new points, a pair of them at a small
/// angle now and then (as the bench's fan), crossings split. The new
/// points are not in the checked input list: those outside the domain go
/// with it.
fn add_inner_segments(rng: &mut Rng, pslg: &mut Pslg) {
    let n = pslg.points.len();
    let (lo, hi) = pslg
        .points
        .iter()
        .fold((pslg.points[0], pslg.points[0]), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        });
    let size = hi - lo;
    for _ in 0..1 + rng.below(3) {
        let p = lo + size * DVec2::new(rng.unit(), rng.unit());
        let from = if rng.chance(0.5) {
            rng.below(n)
        } else {
            pslg.points
                .push(lo + size * DVec2::new(rng.unit(), rng.unit()));
            pslg.points.len() - 1
        };
        let segment_to = |pslg: &mut Pslg, q: DVec2| {
            pslg.points.push(q);
            let b = pslg.points.len() - 1;
            pslg.segments.push(Segment {
                a: from,
                b,
                marker: 5,
            });
        };
        segment_to(pslg, p);
        if rng.chance(0.3) {
            // A second segment from the same end at a small angle.
            let (o, d) = (pslg.points[from], p - pslg.points[from]);
            let turn = DVec2::from_angle((0.1 + rng.unit() * 5.0).to_radians());
            segment_to(pslg, o + turn.rotate(d));
        }
    }
}

/// The total length of the mesh's constrained edges: refinement splits and
/// joins subsegments but keeps every segment whole.
fn constrained_length(mesh: &Mesh) -> f64 {
    mesh.edges()
        .filter(|&e| mesh.is_constrained(e).unwrap_or(false))
        .filter_map(|e| mesh.edge_vertices(e).ok())
        .filter_map(|[a, b]| Some((mesh.position(b).ok()? - mesh.position(a).ok()?).length()))
        .sum()
}

pub(crate) fn random_input(rng: &mut Rng) -> Result<Input, String> {
    if rng.chance(0.5) {
        let n = 3 + rng.below(40);
        let (family, points) = point_set(rng, n);
        let mesh = Mesh::delaunay(&points).ok().map(|b| b.mesh);
        let mesh = mesh.filter(|m| m.triangle_count() > 0);
        return Ok((family, mesh, points));
    }
    let shape = random_shape(rng);
    if !is_simple(&shape.points) {
        return Ok((shape.name, None, shape.points));
    }
    let n = shape.points.len();
    let mut pslg = Pslg {
        points: shape.points.clone(),
        segments: (0..n)
            .map(|i| Segment {
                a: i,
                b: (i + 1) % n,
                marker: 1,
            })
            .collect(),
        ..Pslg::default()
    };
    if rng.chance(0.4) {
        add_inner_segments(rng, &mut pslg);
    }
    let opts = PslgOptions {
        crossings: Crossings::Split,
        ..PslgOptions::default()
    };
    let mesh = build_pslg(&pslg, opts).ok().map(|b| b.mesh);
    Ok((shape.name, mesh, shape.points))
}

fn check(
    refiner: &Refiner,
    input: &[DVec2],
    options: &Options,
    report: &petal_refine::Report,
) -> Result<(), String> {
    let mesh = refiner.mesh();
    mesh.check().map_err(|r| format!("invalid mesh: {r}"))?;
    let c = |q: DVec2| robust::Coord { x: q.x, y: q.y };
    // Every input point is still a vertex.
    let positions: HashSet<(u64, u64)> = mesh
        .vertices()
        .filter_map(|v| mesh.position(v).ok())
        .map(|p| (p.x.to_bits(), p.y.to_bits()))
        .collect();
    for p in input {
        let key = ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits());
        let alt = (p.x.to_bits(), p.y.to_bits());
        if !positions.contains(&key) && !positions.contains(&alt) {
            return Err(format!("input point {p:?} is gone"));
        }
    }
    let named: HashSet<[VertexId; 3]> = report
        .unfixable
        .iter()
        .map(|u| sorted(u.corners()))
        .collect();
    let cos = options.min_angle.map(|q| q.to_radians().cos());
    for t in mesh.domain_triangles() {
        let p = mesh.triangle_points(t).map_err(|e| e.to_string())?;
        for k in 0..3 {
            let e = mesh.edge_of(t, k).map_err(|e| e.to_string())?;
            if mesh.is_constrained(e).map_err(|e| e.to_string())? {
                continue;
            }
            if let Some(twin) = mesh.twin(e).map_err(|e| e.to_string())? {
                let d = mesh
                    .triangle_points(twin.triangle())
                    .map_err(|e| e.to_string())?[twin.corner()];
                if robust::incircle(c(p[0]), c(p[1]), c(p[2]), c(d)) > 0.0 {
                    return Err(format!("triangle {p:?} is not Delaunay across {e:?}"));
                }
            }
        }
        let corners = mesh.triangle_vertices(t).map_err(|e| e.to_string())?;
        let excused = report.capped || named.contains(&sorted(corners));
        let area = robust::orient2d(c(p[0]), c(p[1]), c(p[2])) * 0.5;
        if let Some(bound) = options.max_area {
            if area > bound * (1.0 + 1e-9) && !excused {
                return Err(format!("triangle {p:?} has area {area} over {bound}"));
            }
        }
        if let Some(wide) = options.max_angle {
            let c = wide.to_radians().cos();
            let too_wide = (0..3).any(|k| {
                let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
                u.dot(w)
                    < c * (u.length_squared() * w.length_squared()).sqrt() * (1.0 + 1e-9) - 1e-300
            });
            if too_wide && !excused {
                return Err(format!(
                    "triangle {p:?} is above {wide} degrees and not reported"
                ));
            }
        }
        if let Some(cos) = cos {
            let thin = (0..3).any(|k| {
                let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
                let d = u.dot(w);
                d > 0.0
                    && d * d > cos * cos * u.length_squared() * w.length_squared() * (1.0 + 1e-9)
            });
            if thin && !excused {
                return Err(format!(
                    "triangle {p:?} is below the angle bound and not reported"
                ));
            }
        }
    }
    if report.steiner() > CAP {
        return Err(format!(
            "{} Steiner points, over the cap {CAP}",
            report.steiner()
        ));
    }
    Ok(())
}

fn sorted(mut c: [VertexId; 3]) -> [VertexId; 3] {
    c.sort();
    c
}
