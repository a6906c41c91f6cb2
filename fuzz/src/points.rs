//! Point sets that have broken triangulators before: grids, integer points
//! on one circle, tiny clusters, the ends of the accepted coordinate range,
//! duplicates and collinear runs.

use petal_predicates::DVec2;

use crate::rng::Rng;

/// Integer points on the circle of radius 5 or 25 (exactly cocircular).
fn circle_points(radius2: i64) -> Vec<DVec2> {
    let r = (radius2 as f64).sqrt() as i64;
    let mut out = Vec::new();
    for x in -r..=r {
        for y in -r..=r {
            if x * x + y * y == radius2 {
                out.push(DVec2::new(x as f64, y as f64));
            }
        }
    }
    out
}

/// A point family by name, for reports.
pub const FAMILIES: [&str; 7] = [
    "grid",
    "circle",
    "cluster",
    "range",
    "uniform",
    "collinear",
    "mixed",
];

/// `n` points of a random family, with a few duplicates mixed in; returns
/// the family's name too.
pub fn point_set(rng: &mut Rng, n: usize) -> (&'static str, Vec<DVec2>) {
    let family = rng.below(FAMILIES.len());
    let mut pts: Vec<DVec2> = match family {
        0 => {
            let side = 2 + rng.below(6);
            (0..n)
                .map(|_| DVec2::new(rng.below(side) as f64, rng.below(side) as f64))
                .collect()
        }
        1 => {
            let mut c = circle_points(*rng.pick(&[25, 625, 65 * 65]));
            c.push(DVec2::ZERO);
            (0..n).map(|_| *rng.pick(&c)).collect()
        }
        2 => {
            let base = DVec2::new(rng.unit() * 10.0, rng.unit() * 10.0);
            (0..n)
                .map(|_| base + DVec2::new(rng.below(9) as f64, rng.below(9) as f64) * 1e-9)
                .collect()
        }
        3 => {
            let scale = *rng.pick(&[2f64.powi(-130), 2f64.powi(190), 1e-30, 1e30]);
            (0..n)
                .map(|_| DVec2::new(rng.below(16) as f64 + 1.0, rng.below(16) as f64 + 1.0) * scale)
                .collect()
        }
        4 => (0..n)
            .map(|_| DVec2::new(rng.unit() * 4.0, rng.unit() * 4.0))
            .collect(),
        5 => {
            let d = DVec2::new(rng.below(3) as f64 + 1.0, rng.below(3) as f64);
            let mut v: Vec<DVec2> = (0..n).map(|_| d * rng.below(n + 2) as f64).collect();
            v.push(DVec2::new(0.5, 7.0));
            v
        }
        _ => (0..n)
            .map(|_| {
                if rng.chance(0.5) {
                    DVec2::new(rng.below(5) as f64, rng.below(5) as f64)
                } else {
                    DVec2::new(rng.unit() * 4.0, rng.unit() * 4.0)
                }
            })
            .collect(),
    };
    let dups = rng.below(3);
    for _ in 0..dups {
        if !pts.is_empty() {
            let q = *rng.pick(&pts);
            pts.push(q);
        }
    }
    (FAMILIES[family], pts)
}

/// A point near the points of `pts`: one of them, a midpoint of two
/// (often exactly on an edge), or a fresh one in their box.
pub fn point_near(rng: &mut Rng, pts: &[DVec2]) -> DVec2 {
    if pts.is_empty() {
        return DVec2::new(rng.unit(), rng.unit());
    }
    let a = *rng.pick(pts);
    let b = *rng.pick(pts);
    match rng.below(4) {
        0 => a,
        1 => (a + b) * 0.5,
        2 => a + (b - a) * 0.25,
        _ => {
            let (lo, hi) = pts
                .iter()
                .fold((a, a), |(lo, hi), &p| (lo.min(p), hi.max(p)));
            let span = (hi - lo).max(DVec2::splat(hi.abs().max_element() * 1e-3 + 1e-300));
            lo - span * 0.25 + span * 1.5 * DVec2::new(rng.unit(), rng.unit())
        }
    }
}
