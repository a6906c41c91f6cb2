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
