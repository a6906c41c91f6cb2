//! The one checker every output goes through.
//!
//! Triangles tile a simple polygon exactly when every triangle is strictly
//! counter-clockwise and their oriented edges cancel in pairs, leaving
//! exactly the polygon's boundary: the sum of the triangles' indicator
//! functions is then the polygon's winding number, 1 inside and 0 outside,
//! so there is neither overlap nor gap.

use std::collections::HashMap;

use petal_predicates::{orient2d, DVec2, Orientation};

/// What is wrong with a claimed triangulation.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Defect {
    #[error("{found} triangles, expected {expected}")]
    WrongCount { expected: usize, found: usize },
    #[error("triangle {triangle} names vertex {vertex}, which does not exist")]
    BadIndex { triangle: usize, vertex: usize },
    #[error("triangle {triangle} is not strictly counter-clockwise")]
    NotCounterClockwise { triangle: usize },
    #[error("the edge {from} -> {to} is left over: the triangles do not tile the polygon")]
    UnmatchedEdge { from: usize, to: usize },
}

fn net_edges(
    points: &[DVec2],
    triangles: &[[usize; 3]],
) -> Result<HashMap<(usize, usize), i64>, Defect> {
    let mut net: HashMap<(usize, usize), i64> = HashMap::with_capacity(triangles.len() * 3);
    for (i, t) in triangles.iter().enumerate() {
        if let Some(&v) = t.iter().find(|&&v| v >= points.len()) {
            return Err(Defect::BadIndex {
                triangle: i,
                vertex: v,
            });
        }
        if orient2d(points[t[0]], points[t[1]], points[t[2]]) != Orientation::CounterClockwise {
            return Err(Defect::NotCounterClockwise { triangle: i });
        }
        for k in 0..3 {
            add(&mut net, t[k], t[(k + 1) % 3], 1);
        }
    }
    Ok(net)
}

fn add(net: &mut HashMap<(usize, usize), i64>, a: usize, b: usize, w: i64) {
    let (key, w) = if a < b { ((a, b), w) } else { ((b, a), -w) };
    let e = net.entry(key).or_insert(0);
    *e += w;
    if *e == 0 {
        net.remove(&key);
    }
}

fn leftover(net: HashMap<(usize, usize), i64>) -> Result<(), Defect> {
    match net.into_iter().next() {
        None => Ok(()),
        Some(((a, b), w)) => {
            let (from, to) = if w > 0 { (a, b) } else { (b, a) };
            Err(Defect::UnmatchedEdge { from, to })
        }
    }
}

/// Verifies that `triangles` triangulate the simple polygon `points` (in
/// either orientation): `n - 2` strictly counter-clockwise triangles whose
/// edges cancel leaving the boundary. Linear expected time.
pub fn check_triangulation(points: &[DVec2], triangles: &[[usize; 3]]) -> Result<(), Defect> {
    let n = points.len();
    if triangles.len() + 2 != n {
        return Err(Defect::WrongCount {
            expected: n.saturating_sub(2),
            found: triangles.len(),
        });
    }
    let mut net = net_edges(points, triangles)?;
    let ccw: i64 = match signed_turn(points) {
        Some(Orientation::Clockwise) => -1,
        _ => 1,
    };
    for i in 0..n {
        add(&mut net, (i + 1) % n, i, ccw);
    }
    leftover(net)
}

/// Verifies a [`three_coins`](crate::three_coins) answer: the triangles fill
/// the region between the polygon and `hull` (counter-clockwise): their edges
/// cancel leaving the hull boundary minus the polygon boundary.
pub fn check_external(
    points: &[DVec2],
    hull: &[usize],
    triangles: &[[usize; 3]],
) -> Result<(), Defect> {
    let n = points.len();
    let mut net = net_edges(points, triangles)?;
    let ccw: i64 = match signed_turn(points) {
        Some(Orientation::Clockwise) => -1,
        _ => 1,
    };
    for i in 0..n {
        add(&mut net, i, (i + 1) % n, ccw);
    }
    for i in 0..hull.len() {
        add(&mut net, hull[(i + 1) % hull.len()], hull[i], 1);
    }
    leftover(net)
}

fn signed_turn(points: &[DVec2]) -> Option<Orientation> {
    crate::ccw_order(points).ok().map(|(_, o)| o)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_checker_refuses_overlaps_gaps_and_flips() {
        let sq = [
            DVec2::new(0., 0.),
            DVec2::new(1., 0.),
            DVec2::new(1., 1.),
            DVec2::new(0., 1.),
        ];
        assert_eq!(check_triangulation(&sq, &[[0, 1, 2], [0, 2, 3]]), Ok(()));
        assert_eq!(check_triangulation(&sq, &[[1, 2, 3], [3, 0, 1]]), Ok(()));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 1, 2], [0, 1, 3]]),
            Err(Defect::UnmatchedEdge { .. })
        ));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 2, 1], [0, 2, 3]]),
            Err(Defect::NotCounterClockwise { .. })
        ));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 1, 2]]),
            Err(Defect::WrongCount { .. })
        ));
        assert!(matches!(
            check_triangulation(&sq, &[[0, 1, 2], [0, 2, 9]]),
            Err(Defect::BadIndex { .. })
        ));
    }
}
