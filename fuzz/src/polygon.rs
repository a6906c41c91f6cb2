//! The polygon fuzzer: random simple polygons (2-opt untangled point sets,
//! orthogonal grid walks), spirals, combs, stars with radial edges, signed
//! zeros and the whole coordinate range, in both orientations and several
//! rotations, through every API of `petal-polygon`, checked by a
//! brute-force checker written here.

use std::collections::HashMap;

use petal_polygon::{
    check_simple, kernel_point, three_coins, triangulate_edge_visible, triangulate_simple,
    triangulate_star_shaped, trusted, DVec2,
};

use crate::oracle::{orient, properly_cross, strictly_on};
use crate::rng::Rng;

/// A generated polygon and what it is known to be.
#[derive(Clone, Debug)]
pub struct Shape {
    pub name: &'static str,
    pub points: Vec<DVec2>,
    /// A point of its kernel (possibly on the kernel's boundary, as the
    /// origin of a star with a radial edge is), when it is known to have one.
    pub kernel: Option<DVec2>,
    /// Whether the kernel is known to have an interior (for `kernel_point`).
    pub wide_kernel: bool,
    /// An edge it is known to be visible from.
    pub visible_edge: Option<usize>,
    /// Whether it is known to be weakly externally visible.
    pub external: bool,
}

/// Brute-force simplicity: no two edges meet except neighbours at their
/// shared vertex, and no vertex repeats.
pub fn is_simple(p: &[DVec2]) -> bool {
    let n = p.len();
    if n < 3 {
        return false;
    }
    for i in 0..n {
        for j in i + 1..n {
            if p[i] == p[j] {
                return false;
            }
        }
    }
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        for j in i + 1..n {
            let (c, d) = (p[j], p[(j + 1) % n]);
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if properly_cross(a, b, c, d) {
                return false;
            }
            // Touching: a vertex of one edge inside the other.
            if strictly_on(c, a, b)
                || strictly_on(d, a, b)
                || strictly_on(a, c, d)
                || strictly_on(b, c, d)
            {
                return false;
            }
            if !adjacent && (a == c || a == d || b == c || b == d) {
                return false;
            }
        }
    }
    // Not all on one line.
    p.iter().any(|&q| orient(p[0], p[1], q) != 0.0)
}

/// Counter-clockwise, by the turn at the lexicographically smallest vertex.
fn is_ccw(p: &[DVec2]) -> bool {
    let n = p.len();
    let m = (0..n)
        .min_by(|&i, &j| {
            (p[i].x, p[i].y)
                .partial_cmp(&(p[j].x, p[j].y))
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(0);
    orient(p[(m + n - 1) % n], p[m], p[(m + 1) % n]) > 0.0
}

/// That `tris` triangulate the simple polygon `p`.
pub fn triangulates(p: &[DVec2], tris: &[[usize; 3]]) -> Result<(), String> {
    let n = p.len();
    if tris.len() + 2 != n {
        return Err(format!("{} triangles for {n} vertices", tris.len()));
    }
    let mut used: HashMap<(usize, usize), i32> = HashMap::new();
    for t in tris {
        if t.iter().any(|&v| v >= n) || orient(p[t[0]], p[t[1]], p[t[2]]) <= 0.0 {
            return Err(format!("triangle {t:?} is bad"));
        }
        for k in 0..3 {
            *used.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    let ccw = is_ccw(p);
    for i in 0..n {
        let (a, b) = if ccw {
            (i, (i + 1) % n)
        } else {
            ((i + 1) % n, i)
        };
        if used.remove(&(a, b)) != Some(1) || used.contains_key(&(b, a)) {
            return Err(format!("boundary edge {a} -> {b} is not used once"));
        }
    }
    for (&(a, b), &c) in &used {
        if c != 1 || used.get(&(b, a)) != Some(&1) {
            return Err(format!("edge {a} -> {b} is not matched"));
        }
    }
    Ok(())
}

/// The convex hull of `p` by brute force: the vertices on its boundary
/// (collinear ones included), as a set.
fn hull_set(p: &[DVec2]) -> Vec<usize> {
    let n = p.len();
    let mut on = Vec::new();
    for i in 0..n {
        // On the boundary iff some line through it has every point weakly on one side.
        let boundary = (0..n).filter(|&j| j != i).any(|j| {
            (0..n).all(|k| orient(p[i], p[j], p[k]) >= 0.0)
                || (0..n).all(|k| orient(p[i], p[j], p[k]) <= 0.0)
        });
        if boundary {
            on.push(i);
        }
    }
    on
}

/// Random shapes of known kinds.
pub fn random_shape(rng: &mut Rng) -> Shape {
    let mut s = match rng.below(6) {
        0 => two_opt(rng),
        1 => star(rng),
        2 => comb(rng),
        3 => spiral(rng),
        4 => pocket(rng),
        _ => grid_walk(rng),
    };
    // Powers of two keep every exact property (collinear runs, radial
    // edges); other scales round, so only shapes that claim nothing but
    // what the oracle checks itself take them.
    let claims = s.kernel.is_some() || s.visible_edge.is_some() || s.external;
    let scale = if claims {
        *rng.pick(&[
            1.0,
            2f64.powi(-30),
            2f64.powi(30),
            2f64.powi(-120),
            2f64.powi(180),
        ])
    } else {
        *rng.pick(&[1.0, 1e-9, 1e9, 2f64.powi(-120), 2f64.powi(180), 3.0])
    };
    for p in s.points.iter_mut() {
        *p *= scale;
    }
    if let Some(k) = s.kernel.as_mut() {
        *k *= scale;
    }
    // Signed zeros.
    if rng.chance(0.3) {
        for p in s.points.iter_mut() {
            if p.x == 0.0 && rng.chance(0.5) {
                p.x = -0.0;
            }
            if p.y == 0.0 && rng.chance(0.5) {
                p.y = -0.0;
            }
        }
    }
    s
}

/// A random point set untangled by 2-opt moves into a simple polygon.
fn two_opt(rng: &mut Rng) -> Shape {
    let n = 4 + rng.below(14);
    let side = 3 + rng.below(12) as u64;
    let mut p: Vec<DVec2> = (0..n)
        .map(|_| {
            DVec2::new(
                rng.below(side as usize) as f64,
                rng.below(side as usize) as f64,
            )
        })
        .collect();
    p.sort_by(|a, b| (a.x, a.y).partial_cmp(&(b.x, b.y)).unwrap());
    p.dedup();
    for _ in 0..2000 {
        let n = p.len();
        let mut changed = false;
        'outer: for i in 0..n {
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue;
                }
                let (a, b, c, d) = (p[i], p[i + 1], p[j], p[(j + 1) % n]);
                if properly_cross(a, b, c, d) {
                    p[i + 1..=j].reverse();
                    changed = true;
                    break 'outer;
                }
            }
        }
        if !changed {
            break;
        }
    }
    Shape {
        name: "2-opt",
        points: p,
        kernel: None,
        wide_kernel: false,
        visible_edge: None,
        external: false,
    }
}

/// A star around the origin with integer directions, some doubled into
/// radial edges.
fn star(rng: &mut Rng) -> Shape {
    let mut dirs: Vec<(i64, i64)> = Vec::new();
    let n = 4 + rng.below(9);
    while dirs.len() < n {
        let d = (rng.below(13) as i64 - 6, rng.below(13) as i64 - 6);
        if d != (0, 0)
            && !dirs
                .iter()
                .any(|&e| e.0 * d.1 == e.1 * d.0 && e.0 * d.0 + e.1 * d.1 > 0)
        {
            dirs.push(d);
        }
    }
    dirs.sort_by(|a, b| {
        (a.1 as f64)
            .atan2(a.0 as f64)
            .partial_cmp(&(b.1 as f64).atan2(b.0 as f64))
            .unwrap()
    });
    let mut points = Vec::new();
    let mut radial = false;
    for &(x, y) in &dirs {
        let s = 1 + rng.below(3) as i64;
        points.push(DVec2::new((x * s) as f64, (y * s) as f64));
        if rng.chance(0.3) {
            radial = true;
            let t = s + 1 + rng.below(2) as i64;
            points.push(DVec2::new((x * t) as f64, (y * t) as f64));
        }
    }
    let wraps = (0..dirs.len()).all(|i| {
        let (a, b) = (dirs[i], dirs[(i + 1) % dirs.len()]);
        a.0 * b.1 - a.1 * b.0 > 0
    });
    Shape {
        name: "star",
        points,
        kernel: wraps.then_some(DVec2::ZERO),
        // Without radial edges the origin is strictly inside every edge's
        // half-plane, so the kernel has an interior.
        wide_kernel: wraps && !radial,
        visible_edge: None,
        external: false,
    }
}

/// A comb: teeth hanging from a bar, open upwards (externally visible,
/// and visible from the bar's bottom edge).
fn comb(rng: &mut Rng) -> Shape {
    let teeth = 1 + rng.below(6);
    let w = 2.0 * teeth as f64;
    let mut p = vec![DVec2::new(0.0, 0.0), DVec2::new(w, 0.0), DVec2::new(w, 3.0)];
    for k in (0..teeth).rev() {
        let x = 2.0 * k as f64;
        let depth = 1.0 + rng.below(2) as f64 * 0.5;
        p.extend([
            DVec2::new(x + 1.5, 3.0),
            DVec2::new(x + 1.0, 3.0 - depth),
            DVec2::new(x + 0.5, 3.0),
        ]);
    }
    p.push(DVec2::new(0.0, 3.0));
    Shape {
        name: "comb",
        points: p,
        kernel: None,
        wide_kernel: false,
        visible_edge: Some(0),
        external: true,
    }
}

/// A square spiral strip (not externally visible once it turns twice).
fn spiral(rng: &mut Rng) -> Shape {
    let turns = 1 + rng.below(3) as i64;
    let mut outer = Vec::new();
    let mut inner = Vec::new();
    for k in 0..(4 * turns) {
        let r = (k + 2) as f64;
        let (x, y) = match k % 4 {
            0 => (r, -r + 1.0),
            1 => (r, r),
            2 => (-r, r),
            _ => (-r, -r),
        };
        outer.push(DVec2::new(x, y));
        let r2 = r - 1.0;
        let (x, y) = match k % 4 {
            0 => (r2, -r2 + 1.0),
            1 => (r2, r2),
            2 => (-r2, r2),
            _ => (-r2, -r2),
        };
        inner.push(DVec2::new(x, y));
    }
    let mut points = outer;
    points.extend(inner.into_iter().rev());
    Shape {
        name: "spiral",
        points,
        kernel: None,
        wide_kernel: false,
        visible_edge: None,
        external: false,
    }
}

/// An x-monotone chain under the edge from its last vertex back to its
/// first: visible from that edge.
fn pocket(rng: &mut Rng) -> Shape {
    let n = 3 + rng.below(12);
    let mut p = vec![DVec2::new(0.0, 0.0)];
    for i in 1..n - 1 {
        p.push(DVec2::new(i as f64, -1.0 - rng.below(4) as f64));
    }
    p.push(DVec2::new((n - 1) as f64, 0.0));
    let last = p.len() - 1;
    Shape {
        name: "pocket",
        points: p,
        kernel: None,
        wide_kernel: false,
        visible_edge: Some(last),
        external: true,
    }
}

/// An orthogonal polygon: the boundary of a random set of grid cells that
/// is a staircase (always simple).
fn grid_walk(rng: &mut Rng) -> Shape {
    let steps = 2 + rng.below(6);
    let mut p = vec![DVec2::new(0.0, 0.0)];
    let (mut x, mut y) = (0.0, 0.0);
    for _ in 0..steps {
        x += 1.0 + rng.below(3) as f64;
        p.push(DVec2::new(x, y));
        y += 1.0 + rng.below(3) as f64;
        p.push(DVec2::new(x, y));
    }
    p.push(DVec2::new(0.0, y));
    Shape {
        name: "staircase",
        points: p,
        kernel: None,
        wide_kernel: false,
        visible_edge: None,
        external: true,
    }
}

/// Runs every API on one shape, in both orientations and some rotations.
pub fn run_shape(rng: &mut Rng, shape: &Shape) -> Result<u64, String> {
    let mut calls = 0;
    let n = shape.points.len();
    for reversed in [false, true] {
        let rotations: Vec<usize> = if n <= 12 {
            (0..n).collect()
        } else {
            (0..4).map(|_| rng.below(n)).collect()
        };
        for r in rotations {
            let mut p = shape.points.clone();
            if reversed {
                p.reverse();
            }
            p.rotate_left(r);
            let edge = shape.visible_edge.map(|e| {
                // Where edge e (vertex e to e + 1) went.
                let (a, b) = (shape.points[e], shape.points[(e + 1) % n]);
                let i = p.iter().position(|&q| q == a).unwrap_or(0);
                let j = p.iter().position(|&q| q == b).unwrap_or(0);
                if (i + 1) % n == j {
                    i
                } else {
                    j
                }
            });
            calls += one(&p, shape, edge).map_err(|m| format!("{} {p:?}: {m}", shape.name))?;
        }
    }
    Ok(calls)
}

fn one(p: &[DVec2], shape: &Shape, edge: Option<usize>) -> Result<u64, String> {
    let simple = is_simple(p);
    let mut calls = 1;
    if check_simple(p).is_ok() != simple {
        return Err(format!("check_simple says {}", !simple));
    }
    if !simple {
        return Ok(calls);
    }
    calls += 1;
    let t = triangulate_simple(p).map_err(|e| format!("triangulate_simple: {e}"))?;
    triangulates(p, &t.triangles).map_err(|m| format!("triangulate_simple: {m}"))?;
    if let Some(k) = shape.kernel {
        calls += 1;
        let t = triangulate_star_shaped(p, k).map_err(|e| format!("star: {e}"))?;
        triangulates(p, &t.triangles).map_err(|m| format!("star: {m}"))?;
    }
    if shape.wide_kernel {
        calls += 1;
        let kp = kernel_point(p).map_err(|e| format!("kernel_point: {e}"))?;
        let ccw = is_ccw(p);
        let n = p.len();
        for i in 0..n {
            let (a, b) = (p[i], p[(i + 1) % n]);
            let s = orient(a, b, kp);
            if (ccw && s <= 0.0) || (!ccw && s >= 0.0) {
                return Err(format!("kernel_point {kp} is not strictly inside edge {i}"));
            }
        }
    }
    if let Some(e) = edge {
        calls += 1;
        let t = triangulate_edge_visible(p, e).map_err(|er| format!("edge-visible: {er}"))?;
        triangulates(p, &t.triangles).map_err(|m| format!("edge-visible: {m}"))?;
    }
    calls += 2;
    let hull_truth = hull_set(p);
    for result in [three_coins(p), trusted::three_coins(p)] {
        match result {
            Ok(ext) => {
                let mut got = ext.hull.clone();
                got.sort_unstable();
                if got != hull_truth {
                    return Err(format!(
                        "three_coins hull {:?}, true {hull_truth:?}",
                        ext.hull
                    ));
                }
                // The pockets plus the polygon tile the hull: the polygon's
                // triangulation and the pocket triangles together have the
                // hull's area, checked exactly by edge cancellation against
                // the hull cycle.
                let mut used: HashMap<(usize, usize), i32> = HashMap::new();
                for t in &ext.triangles {
                    if orient(p[t[0]], p[t[1]], p[t[2]]) <= 0.0 {
                        return Err(format!("pocket triangle {t:?} not ccw"));
                    }
                    for k in 0..3 {
                        *used.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
                        *used.entry((t[(k + 1) % 3], t[k])).or_default() -= 1;
                    }
                }
                let n = p.len();
                let ccw = is_ccw(p);
                for i in 0..n {
                    let (a, b) = if ccw {
                        (i, (i + 1) % n)
                    } else {
                        ((i + 1) % n, i)
                    };
                    *used.entry((a, b)).or_default() += 1;
                    *used.entry((b, a)).or_default() -= 1;
                }
                let h = ext.hull.len();
                for i in 0..h {
                    let (a, b) = (ext.hull[i], ext.hull[(i + 1) % h]);
                    *used.entry((a, b)).or_default() -= 1;
                    *used.entry((b, a)).or_default() += 1;
                }
                if let Some((e, _)) = used.iter().find(|(_, &c)| c != 0) {
                    return Err(format!("three_coins pockets do not fill the hull at {e:?}"));
                }
            }
            Err(e) => {
                if shape.external {
                    return Err(format!(
                        "three_coins refused an externally visible polygon: {e}"
                    ));
                }
            }
        }
    }
    Ok(calls)
}
