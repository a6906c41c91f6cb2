//! Local re-refinement: a refined mesh takes vertex and constraint
//! insertions and deletions through `Refiner::edit`, and `repair` restores
//! the bounds from what each changed. Checked after every repair by an
//! oracle of its own (robust's incircle, float angles with a margin), and
//! for locality by the Steiner points a repair adds.

use petal_mesh::{DVec2, VertexId};
use petal_refine::{Options, Placement, Refiner};
use petal_update::pslg::{build_pslg, Pslg, PslgOptions, Segment};
use petal_update::{Mode, Update};

mod common;
use common::{assert_constrained_delaunay, coord as c, smallest_angle, sorted};

/// Valid, constrained Delaunay, and every domain triangle within the
/// bounds or named by the report.
fn holds(refiner: &Refiner, q: f64, area: f64) {
    let mesh = refiner.mesh();
    assert_constrained_delaunay(mesh, "after a repair");
    let report = refiner.report();
    let named: std::collections::HashSet<[VertexId; 3]> = report
        .unfixable
        .iter()
        .map(|u| sorted(u.corners()))
        .collect();
    for t in mesh.domain_triangles() {
        let p = mesh.triangle_points(t).unwrap();
        let smallest = smallest_angle(p);
        let a = 0.5 * robust::orient2d(c(p[0]), c(p[1]), c(p[2]));
        let corners = sorted(mesh.triangle_vertices(t).unwrap());
        if smallest < q - 1e-9 {
            assert!(named.contains(&corners), "{p:?} at {smallest} degrees");
        }
        assert!(a <= area * (1.0 + 1e-9), "{p:?} of area {a}");
    }
}

fn square_with_hole() -> Pslg {
    let pts = [
        (0.0, 0.0),
        (10.0, 0.0),
        (10.0, 10.0),
        (0.0, 10.0),
        (4.0, 4.0),
        (6.0, 4.0),
        (6.0, 6.0),
        (4.0, 6.0),
    ];
    let mut segments = Vec::new();
    for base in [0, 4] {
        for k in 0..4 {
            segments.push(Segment {
                a: base + k,
                b: base + (k + 1) % 4,
                marker: 1,
            });
        }
    }
    Pslg {
        points: pts.iter().map(|&(x, y)| DVec2::new(x, y)).collect(),
        segments,
        holes: vec![DVec2::new(5.0, 5.0)],
        ..Pslg::default()
    }
}

struct Lcg(u64);

impl Lcg {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn repairs_after_insertions_and_deletions_stay_local() {
    let (q, area) = (30.0, 0.05);
    for placement in [Placement::OffCenter, Placement::LocallyOptimal] {
        let built = build_pslg(&square_with_hole(), PslgOptions::default()).unwrap();
        let options = Options {
            min_angle: Some(q),
            max_area: Some(area),
            placement,
            ..Options::default()
        };
        let mut refiner = Refiner::new(built.mesh, options).unwrap();
        let whole = refiner.run().unwrap().steiner();
        holds(&refiner, q, area);
        let mut rng = Lcg(7);
        let mut mine = Vec::new();
        let mut repaired = Vec::new();
        // Survey points anywhere in the outer part.
        for _ in 0..15 {
            let p = DVec2::new(0.5 + 9.0 * rng.unit(), 0.5 + 3.0 * rng.unit());
            if let Ok(v) = refiner.edit(|m| m.insert_vertex(p, Mode::Delaunay)) {
                mine.push(v);
                repaired.push(refiner.repair().unwrap());
                holds(&refiner, q, area);
            }
        }
        // Breaklines: short constraints between new points.
        for _ in 0..5 {
            let p = DVec2::new(0.5 + 9.0 * rng.unit(), 7.0 + 2.5 * rng.unit());
            let d = DVec2::new(rng.unit() - 0.5, rng.unit() - 0.5);
            if refiner
                .edit(|m| m.insert_closed_edge(p, p + d, Mode::Delaunay))
                .is_ok()
            {
                repaired.push(refiner.repair().unwrap());
                holds(&refiner, q, area);
            }
        }
        // Some survey points withdrawn.
        for &v in mine.iter().take(5) {
            if refiner.edit(|m| m.delete_vertex(v, Mode::Delaunay)).is_ok() {
                repaired.push(refiner.repair().unwrap());
                holds(&refiner, q, area);
            }
        }
        assert!(repaired.len() >= 20, "{repaired:?}");
        // Each repair is a small fraction of refining the whole again, and
        // all of them together too. A breakline that passes close to a
        // vertex brings a small feature and its grading with it (up to 95
        // points for one on this mesh of 1,600), so the bound on a single
        // repair is looser than on the sum.
        let largest = repaired.iter().copied().max().unwrap();
        assert!(
            largest * 10 < whole,
            "{placement:?}: a repair added {largest} points; the whole mesh took {whole}"
        );
        let total: usize = repaired.iter().sum();
        assert!(
            total * 3 < whole,
            "{placement:?}: {} repairs added {total} points; the whole mesh took {whole}",
            repaired.len()
        );
        // The vertices an edit made are kept by later repairs.
        for &v in &mine[5..] {
            assert!(refiner.mesh().contains(v));
        }
    }
}

#[test]
fn a_failed_edit_changes_nothing_and_queues_nothing() {
    let built = build_pslg(&square_with_hole(), PslgOptions::default()).unwrap();
    let options = Options {
        min_angle: Some(25.0),
        ..Options::default()
    };
    let mut refiner = Refiner::new(built.mesh, options).unwrap();
    refiner.run().unwrap();
    let before = refiner.mesh().clone();
    // Inside the hole's corner vertex: a duplicate.
    let err = refiner.edit(|m| m.insert_vertex(DVec2::new(4.0, 4.0), Mode::Delaunay));
    assert!(err.is_err());
    assert_eq!(refiner.mesh(), &before);
    assert_eq!(refiner.repair().unwrap(), 0);
    assert_eq!(refiner.mesh(), &before);
    // An edit that leaves the mesh not Delaunay is refused by repair.
    let far = DVec2::new(2.0, 2.0);
    refiner.edit(|m| m.insert_vertex(far, Mode::Any)).unwrap();
    assert!(refiner.repair().is_err());
}

/// A repair never runs the closing sweep (which visits every vertex): on
/// a mesh refined to 25 degrees, where a whole run sweeps, and handed to a
/// new refiner, repairs after insertions delete no point, and neither does
/// a run after them.
#[test]
fn a_repair_does_not_sweep() {
    let (q, area) = (25.0, 0.05);
    let built = build_pslg(&square_with_hole(), PslgOptions::default()).unwrap();
    let options = Options {
        min_angle: Some(q),
        max_area: Some(area),
        ..Options::default()
    };
    let mut first = Refiner::new(built.mesh, options).unwrap();
    first.run().unwrap();
    holds(&first, q, area);
    let mut refiner = Refiner::new(first.into_mesh(), options).unwrap();
    let mut rng = Lcg(11);
    let mut added = 0;
    for _ in 0..10 {
        let p = DVec2::new(0.5 + 9.0 * rng.unit(), 0.5 + 3.0 * rng.unit());
        if refiner.edit(|m| m.insert_vertex(p, Mode::Delaunay)).is_ok() {
            added += refiner.repair().unwrap();
            holds(&refiner, q, area);
        }
    }
    assert!(added > 0);
    assert_eq!(refiner.report().removed, 0);
    assert!(refiner.step().unwrap().is_none());
    assert_eq!(refiner.run().unwrap().removed, 0);
}
