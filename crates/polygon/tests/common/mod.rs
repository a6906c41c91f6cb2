//! Helpers the polygon test files share.

use petal_polygon::{DVec2, Orientation};
use petal_predicates::{orient2d, point_on_segment, OnSegment};

pub fn pts(v: &[(i64, i64)]) -> Vec<DVec2> {
    v.iter()
        .map(|&(x, y)| DVec2::new(x as f64, y as f64))
        .collect()
}

/// Integer points sorted by angle around the origin (ties: nearer first),
/// exactly: half-plane, then orientation, then squared distance.
pub fn star_polygon(mut v: Vec<(i64, i64)>) -> Option<Vec<DVec2>> {
    v.retain(|&p| p != (0, 0));
    v.sort_unstable();
    v.dedup();
    let half = |p: (i64, i64)| {
        if p.1 > 0 || (p.1 == 0 && p.0 > 0) {
            0
        } else {
            1
        }
    };
    v.sort_by(|&a, &b| {
        half(a).cmp(&half(b)).then_with(|| {
            let cross = a.0 * b.1 - a.1 * b.0;
            0.cmp(&cross)
                .then((a.0 * a.0 + a.1 * a.1).cmp(&(b.0 * b.0 + b.1 * b.1)))
        })
    });
    let p = pts(&v);
    let n = p.len();
    if n < 3 {
        return None;
    }
    // Each edge must keep the origin weakly on its left (angular gaps below pi)
    // and at least one must turn around it.
    let ok = (0..n).all(|i| orient2d(p[i], p[(i + 1) % n], DVec2::ZERO) != Orientation::Clockwise)
        && (0..n)
            .any(|i| orient2d(p[i], p[(i + 1) % n], DVec2::ZERO) == Orientation::CounterClockwise)
        && (0..n).all(|i| point_on_segment(DVec2::ZERO, p[i], p[(i + 1) % n]) == OnSegment::Off);
    ok.then_some(p)
}
