//! An independent check of a mesh: read through the public API only, every
//! fact decided by `robust`'s predicates or by brute force here, nothing
//! taken from `Mesh::check`.

use std::collections::{HashMap, HashSet};

use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;

/// A point as an exact hashable key (`-0.0` read as `0.0`).
pub type Key = (u64, u64);

pub fn key(p: DVec2) -> Key {
    let z = |v: f64| if v == 0.0 { 0.0f64 } else { v };
    (z(p.x).to_bits(), z(p.y).to_bits())
}

/// An unordered pair of points.
pub type Piece = (Key, Key);

pub fn piece(a: DVec2, b: DVec2) -> Piece {
    let (ka, kb) = (key(a), key(b));
    if ka <= kb {
        (ka, kb)
    } else {
        (kb, ka)
    }
}

fn c(p: DVec2) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// `robust`'s orientation of `a b p`: its sign.
pub fn orient(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    robust::orient2d(c(a), c(b), c(p))
}

/// Whether `p` lies strictly inside the segment `a b`.
pub fn strictly_on(p: DVec2, a: DVec2, b: DVec2) -> bool {
    orient(a, b, p) == 0.0 && p != a && p != b && {
        let (lo, hi) = (a.min(b), a.max(b));
        p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y
    }
}

/// Whether the open segments `a b` and `c d` cross at one interior point.
pub fn properly_cross(a: DVec2, b: DVec2, p: DVec2, q: DVec2) -> bool {
    let s = |x: f64| x.partial_cmp(&0.0).map_or(0, |o| o as i32);
    s(orient(a, b, p)) * s(orient(a, b, q)) < 0 && s(orient(p, q, a)) * s(orient(p, q, b)) < 0
}

/// What the oracle read off a valid mesh.
#[derive(Clone, Debug, Default)]
pub struct Facts {
    pub vertices: Vec<DVec2>,
    /// Triangles as point triples, counter-clockwise.
    pub triangles: Vec<[DVec2; 3]>,
    /// Constrained edges as point pairs.
    pub constraints: HashSet<Piece>,
    /// Every edge, as point pairs.
    pub edges: HashSet<Piece>,
    /// For each edge: the regions of the triangles on its sides (one for a
    /// hull edge).
    pub edge_regions: HashMap<Piece, Vec<u32>>,
}

/// Reads `mesh` and checks everything a triangulation of its vertices must
/// satisfy. `Err` says what is wrong.
pub fn check(mesh: &Mesh) -> Result<Facts, String> {
    let mut f = Facts::default();
    let ids: Vec<VertexId> = mesh.vertices().collect();
    if ids.len() != mesh.vertex_count() {
        return Err(format!(
            "vertex_count {} but {} vertices listed",
            mesh.vertex_count(),
            ids.len()
        ));
    }
    let mut seen = HashSet::new();
    for &v in &ids {
        let p = mesh
            .position(v)
            .map_err(|e| format!("listed vertex {v:?}: {e}"))?;
        if !seen.insert(key(p)) {
            return Err(format!("two vertices at {p}"));
        }
        f.vertices.push(p);
    }
    // Directed edges of the finite triangles.
    let mut directed: HashMap<(Key, Key), (usize, usize)> = HashMap::new();
    let tris: Vec<_> = mesh.triangles().collect();
    if tris.len() != mesh.triangle_count() {
        return Err("triangle_count disagrees with the listing".into());
    }
    for (i, &t) in tris.iter().enumerate() {
        let vs = mesh.triangle_vertices(t).map_err(|e| e.to_string())?;
        let ps = [
            crate::ops::live(mesh, vs[0])?,
            crate::ops::live(mesh, vs[1])?,
            crate::ops::live(mesh, vs[2])?,
        ];
        if orient(ps[0], ps[1], ps[2]) <= 0.0 {
            return Err(format!("triangle {ps:?} is not strictly counter-clockwise"));
        }
        f.triangles.push(ps);
        let region = mesh.triangle_region(t).map_err(|e| e.to_string())?;
        for k in 0..3 {
            let (a, b) = (ps[(k + 1) % 3], ps[(k + 2) % 3]);
            if directed.insert((key(a), key(b)), (i, k)).is_some() {
                return Err(format!("the directed edge {a} -> {b} is in two triangles"));
            }
            let e = mesh.edge_of(t, k).map_err(|e| e.to_string())?;
            let ends = mesh.edge_vertices(e).map_err(|e| e.to_string())?;
            if piece(
                crate::ops::live(mesh, ends[0])?,
                crate::ops::live(mesh, ends[1])?,
            ) != piece(a, b)
            {
                return Err("edge_of names another edge".into());
            }
            let pc = piece(a, b);
            f.edges.insert(pc);
            f.edge_regions.entry(pc).or_default().push(region);
            if mesh.is_constrained(e).map_err(|e| e.to_string())? {
                f.constraints.insert(pc);
            }
        }
    }
    if tris.is_empty() {
        // No triangles: the vertices must be collinear.
        if f.vertices.len() >= 3 {
            let (a, b) = (f.vertices[0], f.vertices[1]);
            if f.vertices.iter().any(|&p| orient(a, b, p) != 0.0) {
                return Err("no triangles, but the vertices are not collinear".into());
            }
        }
        return Ok(f);
    }
    // Both sides of an interior edge agree on the constraint flag; the
    // neighbour API names the triangle across.
    for (i, &t) in tris.iter().enumerate() {
        let nb = mesh.triangle_neighbors(t).map_err(|e| e.to_string())?;
        let ps = f.triangles[i];
        for k in 0..3 {
            let (a, b) = (ps[(k + 1) % 3], ps[(k + 2) % 3]);
            let across = directed.get(&(key(b), key(a))).map(|&(j, _)| tris[j]);
            if across != nb[k] {
                return Err(format!("the neighbour across {a} -> {b} is misnamed"));
            }
            if let Some(&(j, m)) = directed.get(&(key(b), key(a))) {
                let here = mesh.is_constrained(mesh.edge_of(t, k).map_err(|e| e.to_string())?);
                let there =
                    mesh.is_constrained(mesh.edge_of(tris[j], m).map_err(|e| e.to_string())?);
                if here != there {
                    return Err(format!(
                        "the sides of {a} - {b} disagree about the constraint"
                    ));
                }
            }
        }
    }
    // The hull: the edges without a twin form one convex cycle.
    let mut next: HashMap<Key, Key> = HashMap::new();
    let mut point_of: HashMap<Key, DVec2> = HashMap::new();
    for (&(a, b), _) in directed.iter() {
        if !directed.contains_key(&(b, a)) && next.insert(a, b).is_some() {
            return Err("two hull edges leave one vertex".into());
        }
    }
    for &p in &f.vertices {
        point_of.insert(key(p), p);
    }
    let start = *next.keys().next().ok_or("no hull")?;
    let mut cycle = vec![start];
    let mut at = next[&start];
    while at != start {
        if cycle.len() > next.len() {
            return Err("the hull edges do not close into one cycle".into());
        }
        cycle.push(at);
        at = *next.get(&at).ok_or("the hull breaks off")?;
    }
    if cycle.len() != next.len() {
        return Err("the hull edges form more than one cycle".into());
    }
    let h = cycle.len();
    for i in 0..h {
        let (a, b, cc) = (
            point_of[&cycle[i]],
            point_of[&cycle[(i + 1) % h]],
            point_of[&cycle[(i + 2) % h]],
        );
        if orient(a, b, cc) < 0.0 {
            return Err(format!("the hull turns right at {b}"));
        }
    }
    if f.vertices.len() <= 200 {
        for i in 0..h {
            let (a, b) = (point_of[&cycle[i]], point_of[&cycle[(i + 1) % h]]);
            if let Some(p) = f.vertices.iter().find(|&&p| orient(a, b, p) < 0.0) {
                return Err(format!("vertex {p} is outside the hull edge {a} -> {b}"));
            }
        }
        // No vertex inside a triangle or an edge except its corners.
        for t in &f.triangles {
            for &p in &f.vertices {
                if t.contains(&p) {
                    continue;
                }
                let inside = (0..3).all(|k| orient(t[k], t[(k + 1) % 3], p) >= 0.0);
                if inside {
                    return Err(format!("vertex {p} lies in triangle {t:?}"));
                }
            }
        }
    }
    // Euler, for a triangulated disk: T = 2V - h - 2.
    if f.triangles.len() + h + 2 != 2 * f.vertices.len() {
        return Err(format!(
            "Euler: {} triangles, {} vertices, {} on the hull",
            f.triangles.len(),
            f.vertices.len(),
            h
        ));
    }
    // Regions are bounded by constraints (hull edges have one side).
    for (pc, regions) in &f.edge_regions {
        if regions.len() == 2 && regions[0] != regions[1] && !f.constraints.contains(pc) {
            return Err(format!(
                "regions {regions:?} meet across an unconstrained edge"
            ));
        }
    }
    // The empty-circle property where the mesh claims it.
    if mesh.is_delaunay() {
        for (&(a, b), &(i, k)) in &directed {
            let Some(&(j, m)) = directed.get(&(b, a)) else {
                continue;
            };
            if f.constraints.contains(&(a.min(b), a.max(b))) {
                continue;
            }
            let t = f.triangles[i];
            let d = f.triangles[j][m];
            let _ = k;
            if robust::incircle(c(t[0]), c(t[1]), c(t[2]), c(d)) > 0.0 {
                return Err(format!(
                    "{d} is inside the circle of {t:?}, across an unconstrained edge"
                ));
            }
        }
    }
    Ok(f)
}

/// The pieces of `segments` between the vertices of `vertices` lying
/// exactly on them.
pub fn split_at_vertices(segments: &[(DVec2, DVec2)], vertices: &[DVec2]) -> HashSet<Piece> {
    let mut out = HashSet::new();
    for &(a, b) in segments {
        let mut on: Vec<DVec2> = vertices
            .iter()
            .copied()
            .filter(|&p| strictly_on(p, a, b))
            .collect();
        let d = b - a;
        on.sort_by(|p, q| {
            (*p - a)
                .dot(d)
                .partial_cmp(&(*q - a).dot(d))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let mut prev = a;
        for p in on.into_iter().chain([b]) {
            out.insert(piece(prev, p));
            prev = p;
        }
    }
    out
}

/// Points of pieces back from keys.
pub fn unkey(k: Key) -> DVec2 {
    DVec2::new(f64::from_bits(k.0), f64::from_bits(k.1))
}
