//! Inputs shared by petal's benchmarks: the same points go to petal and to
//! every peer in one run.

use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;

/// A small deterministic generator (PCG-style LCG), so every run and every
/// peer sees the same points.
pub struct Lcg(u64);

impl Lcg {
    pub fn new(seed: u64) -> Lcg {
        Lcg(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Uniform random points in the unit square.
pub fn uniform(n: usize, seed: u64) -> Vec<DVec2> {
    let mut r = Lcg::new(seed);
    (0..n)
        .map(|_| DVec2::new(r.next_f64(), r.next_f64()))
        .collect()
}

/// The integer grid `side x side`: every unit square is four cocircular points.
pub fn grid(side: usize) -> Vec<DVec2> {
    (0..side * side)
        .map(|i| DVec2::new((i % side) as f64, (i / side) as f64))
        .collect()
}

/// Points on the unit circle (rounded to f64, so nearly but not exactly
/// cocircular): the input where exact incircle tests fall back to their slow
/// paths most often.
pub fn circle(n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

/// `n` points in 50 tight clusters of very different sizes.
pub fn clustered(n: usize, seed: u64) -> Vec<DVec2> {
    let mut r = Lcg::new(seed);
    let centres: Vec<(DVec2, f64)> = (0..50)
        .map(|i| {
            (
                DVec2::new(r.next_f64(), r.next_f64()),
                1e-4 * (1.3f64).powi(i % 20),
            )
        })
        .collect();
    (0..n)
        .map(|i| {
            let (c, s) = centres[i % centres.len()];
            // Box-Muller for a round cluster.
            let (u, v) = (r.next_f64().max(1e-300), r.next_f64());
            let rad = (-2.0 * u.ln()).sqrt() * s;
            c + DVec2::new(
                rad * (std::f64::consts::TAU * v).cos(),
                rad * (std::f64::consts::TAU * v).sin(),
            )
        })
        .collect()
}

/// A star-shaped polygon around the origin: `n` vertices at increasing
/// angles with random radii in [0.5, 1.5).
pub fn star_polygon(n: usize, seed: u64) -> Vec<DVec2> {
    let mut r = Lcg::new(seed);
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * (i as f64 + 0.5 * r.next_f64()) / n as f64;
            let rad = 0.5 + r.next_f64();
            DVec2::new(rad * a.cos(), rad * a.sin())
        })
        .collect()
}

/// A polygon visible from its last edge (from (1, 0) back to (0, 0)): a
/// chain monotone in x below it, at random depths.
pub fn pocket_polygon(n: usize, seed: u64) -> Vec<DVec2> {
    let mut r = Lcg::new(seed);
    let m = n.saturating_sub(2).max(1);
    let mut v = vec![DVec2::ZERO];
    v.extend((0..m).map(|i| DVec2::new((i as f64 + 1.0) / (m as f64 + 1.0), -0.1 - r.next_f64())));
    v.push(DVec2::new(1.0, 0.0));
    v
}

/// A weakly externally visible polygon: the unit square's bottom side
/// replaced by a zig-zag of pockets.
pub fn pocketed_square(n: usize, seed: u64) -> Vec<DVec2> {
    let mut r = Lcg::new(seed);
    let m = n.saturating_sub(4).max(1);
    let mut v = vec![DVec2::ZERO];
    v.extend((0..m).map(|i| {
        DVec2::new(
            (i as f64 + 1.0) / (m as f64 + 1.0),
            if i % 2 == 0 { 0.4 * r.next_f64() } else { 0.0 },
        )
    }));
    v.push(DVec2::new(1.0, 0.0));
    v.push(DVec2::new(1.0, 1.0));
    v.push(DVec2::new(0.0, 1.0));
    v
}

/// The update-at-a-hint workload: a random live vertex of `mesh` (picked by
/// slot, read from the mesh itself: a table of handles would add its own
/// cache miss on a large mesh, which is the bench's cost, not the update's)
/// and a point near it, at most a quarter of the mean spacing of `n`
/// uniform points away on each axis. `None` for a free slot.
pub fn near_random_vertex(mesh: &Mesh, n: usize, r: &mut Lcg) -> Option<(VertexId, DVec2)> {
    let slots = mesh.vertex_slots();
    let v = mesh.vertex((r.next_f64() * slots as f64) as usize)?;
    let offset = DVec2::new(r.next_f64() - 0.5, r.next_f64() - 0.5) * (0.5 / (n as f64).sqrt());
    Some((v, mesh.position(v).ok()? + offset))
}

/// A PSLG for the refinement benches: points, closed loops of segments
/// (by point index), hole seeds.
#[derive(Default)]
pub struct Graph {
    pub points: Vec<DVec2>,
    pub segments: Vec<[usize; 2]>,
    pub holes: Vec<DVec2>,
}

impl Graph {
    fn add_loop(&mut self, loop_points: &[DVec2]) {
        let first = self.points.len();
        let n = loop_points.len();
        self.points.extend_from_slice(loop_points);
        self.segments
            .extend((0..n).map(|i| [first + i, first + (i + 1) % n]));
    }

    /// As petal's PSLG.
    pub fn pslg(&self) -> petal_update::pslg::Pslg {
        use petal_update::pslg::{Pslg, Segment};
        Pslg {
            points: self.points.clone(),
            segments: self
                .segments
                .iter()
                .map(|&[a, b]| Segment { a, b, marker: 1 })
                .collect(),
            holes: self.holes.clone(),
            ..Pslg::default()
        }
    }
}

/// A smooth closed curve of `n` vertices: a circle with a gentle
/// three-lobed wobble, so its vertices are nearly cocircular.
pub fn smooth_curve(n: usize) -> Graph {
    let ring: Vec<DVec2> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            let r = 1.0 + 0.05 * (3.0 * t).sin();
            DVec2::new(r * t.cos(), r * t.sin())
        })
        .collect();
    let mut g = Graph::default();
    g.add_loop(&ring);
    g
}

/// A map-like outline (a wobbly coast) with round lakes as holes:
/// `segments` segments in all, a quarter of them on the lakes.
pub fn lakes(segments: usize, seed: u64) -> Graph {
    let mut r = Lcg::new(seed);
    let coast_n = segments * 3 / 4;
    let coast: Vec<DVec2> = (0..coast_n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / coast_n as f64;
            let rad = 10.0 * (1.0 + 0.08 * (5.0 * t).sin() + 0.03 * (17.0 * t).cos())
                + 0.004 * r.next_f64();
            DVec2::new(rad * t.cos(), rad * t.sin())
        })
        .collect();
    let mut g = Graph::default();
    g.add_loop(&coast);
    let lakes = 25;
    let per_lake = (segments - coast_n) / lakes;
    for k in 0..lakes {
        let (gx, gy) = ((k % 5) as f64 - 2.0, (k / 5) as f64 - 2.0);
        let centre = DVec2::new(3.0 * gx, 3.0 * gy);
        let radius = 0.6 + 0.5 * r.next_f64();
        let lake: Vec<DVec2> = (0..per_lake)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / per_lake as f64;
                centre + DVec2::new(t.cos(), t.sin()) * radius * (1.0 + 0.1 * (4.0 * t).sin())
            })
            .collect();
        g.add_loop(&lake);
        g.holes.push(centre);
    }
    g
}

/// A star-shaped polygon of `n` vertices with sharp spikes: every fourth
/// vertex reaches far out, the spike's angle shrinking down to `min_angle`
/// degrees.
pub fn spiky_polygon(n: usize, min_angle: f64) -> Graph {
    let spikes = n / 4;
    let ring: Vec<DVec2> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            let r = if i % 4 == 0 {
                // A spike between neighbours at radius 1, 2 pi / n away:
                // its half angle is about atan(sin(step) / (r - 1)).
                let k = (i / 4) as f64 / spikes.max(1) as f64;
                let angle = (min_angle + k * (30.0 - min_angle)).to_radians();
                let step = std::f64::consts::TAU / n as f64;
                1.0 + step.sin() / (angle / 2.0).tan()
            } else {
                1.0
            };
            DVec2::new(r * t.cos(), r * t.sin())
        })
        .collect();
    let mut g = Graph::default();
    g.add_loop(&ring);
    g
}

/// A square with two segments from its corner that meet at `angle`
/// degrees, inside it.
pub fn narrow_fan(angle: f64) -> Graph {
    let mut g = Graph::default();
    g.add_loop(&[
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(2.0, 2.0),
        DVec2::new(0.0, 2.0),
    ]);
    let a = angle.to_radians();
    let base = g.points.len();
    g.points.push(DVec2::new(1.5, 0.5));
    g.points
        .push(DVec2::new(1.5, 0.5) + DVec2::new(a.cos(), a.sin()) * 0.4 * -1.0);
    g.points.push(DVec2::new(1.1, 0.5));
    g.segments.push([base, base + 1]);
    g.segments.push([base, base + 2]);
    g
}

/// The unit square.
pub fn unit_square() -> Graph {
    let mut g = Graph::default();
    g.add_loop(&[
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
    ]);
    g
}
