//! Erten and Üngör's locally optimal Steiner points (aCute, "Quality
//! triangulations with locally optimal Steiner points", 2009): for a bad
//! triangle `p q r` with shortest edge `p q`, the point of the petal of
//! `p q` (the disk through `p` and `q` from whose points `p q` subtends at
//! least the bound, on `r`'s side) that is furthest from every vertex.
//!
//! The furthest point from the vertices, within a region, lies on the
//! Voronoi diagram: at a Voronoi vertex (a circumcentre) inside the petal,
//! or where a Voronoi edge leaves it (along an edge, the distance to its two
//! sites grows away from their midpoint, so the best point of the edge's
//! part in the petal is an end of that part). The candidates, by the paper's
//! types: where the dual of `p q` leaves the petal (type I, Üngör's
//! off-centre), where another Voronoi edge does (type II), a circumcentre
//! other than `p q r`'s (type III, a sink), and `p q r`'s own circumcentre
//! (type IV). The search walks the Voronoi edges from `p q r` that cross
//! the petal, a few triangles deep, never across a constraint (in a
//! constrained Delaunay mesh a constraint cuts the diagram).

use petal_mesh::{DVec2, Mesh, TriangleId, TriangleView};

use crate::geometry::{circumcenter, shape, AngleBounds};

/// How many triangles the search visits at most: the petal is about the
/// size of `p q r`'s neighbourhood, and a bad triangle's petal meets a
/// handful of Voronoi edges.
const MAX_VISITS: usize = 12;

/// What [`locally_optimal`]'s walk over the Voronoi diagram works in,
/// kept by the refiner between bad triangles (a fixed array of views cost
/// more to fill than the walk that read it).
#[derive(Default)]
pub(crate) struct Walk {
    visited: Vec<TriangleId>,
    frontier: Vec<(TriangleId, TriangleView, DVec2)>,
}

/// The kind of a locally optimal point (the paper's types).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PetalType {
    /// On the dual of the shortest edge (the off-centre).
    DualEdge,
    /// On another Voronoi edge, at the petal's boundary.
    VoronoiEdge,
    /// Another triangle's circumcentre (a sink).
    Sink,
    /// The bad triangle's circumcentre.
    Circumcenter,
}

/// The petal of the directed edge `p -> q` for the angle whose
/// `tan(angle / 2)` is `tan_half`: the disk on the left of `p -> q`
/// through `p` and `q` of radius `|p q| / (2 sin angle)`, cut by the line
/// `p q`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Petal {
    p: DVec2,
    q: DVec2,
    centre: DVec2,
    radius2: f64,
}

impl Petal {
    pub(crate) fn new(p: DVec2, q: DVec2, tan_half: f64) -> Petal {
        let d = q - p;
        let half = 0.5 * d.length();
        // cot(angle) from tan(angle / 2): (1 - t^2) / (2 t).
        let cot = (1.0 - tan_half * tan_half) / (2.0 * tan_half);
        let normal = DVec2::new(-d.y, d.x) * 0.5; // length: half
        let centre = (p + q) * 0.5 + normal * cot;
        let radius2 = half * half * (1.0 + cot * cot);
        Petal {
            p,
            q,
            centre,
            radius2,
        }
    }

    /// The petal's far point on the bisector of `p q`: Üngör's off-centre,
    /// from which `p q` subtends exactly the petal's angle.
    fn top(&self) -> DVec2 {
        let m = (self.p + self.q) * 0.5;
        self.centre + (self.centre - m).normalize_or_zero() * self.radius2.sqrt()
    }

    /// Whether `x` is inside the petal, strictly on the left of `p -> q`.
    pub(crate) fn contains(&self, x: DVec2) -> bool {
        (x - self.centre).length_squared() < self.radius2
            && (self.q - self.p).perp_dot(x - self.p) > 0.0
    }

    /// Where the segment `a b` crosses the petal's circle on the left of
    /// `p -> q` (none, one or two points).
    fn crossings(&self, a: DVec2, b: DVec2) -> impl Iterator<Item = DVec2> + '_ {
        let d = b - a;
        let f = a - self.centre;
        let (qa, qb, qc) = (
            d.length_squared(),
            2.0 * f.dot(d),
            f.length_squared() - self.radius2,
        );
        let disc = qb * qb - 4.0 * qa * qc;
        let roots = if qa > 0.0 && disc >= 0.0 {
            let s = disc.sqrt();
            [(-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa)]
        } else {
            [f64::NAN, f64::NAN]
        };
        roots
            .into_iter()
            .filter(|t| (0.0..=1.0).contains(t))
            .map(move |t| a + d * t)
            .filter(move |&x| (self.q - self.p).perp_dot(x - self.p) > 0.0)
    }
}

/// A candidate point: where, how far from its nearest vertices, and its
/// type.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    point: DVec2,
    clearance2: f64,
    kind: PetalType,
}

/// The locally optimal point for the bad triangle `bad`, whose shortest
/// edge is opposite corner `k` (its ends `p`, `q` in counter-clockwise
/// order, so the triangle is on the left of `p -> q`), for the bound whose
/// `tan(angle / 2)` is `tan_half`; with `slice`, only candidates inside it
/// (unless none is: then the best of all). `None` when no candidate is
/// found (a degenerate triangle): the caller falls back to the
/// circumcentre.
pub(crate) fn locally_optimal(
    mesh: &Mesh,
    bad: TriangleId,
    k: usize,
    tan_half: f64,
    slice: Option<AngleBounds>,
    walk: &mut Walk,
) -> Option<(DVec2, PetalType)> {
    let view = mesh.triangle_view(bad).ok()?;
    let pts = view.points;
    let (p, q) = (pts[(k + 1) % 3], pts[(k + 2) % 3]);
    let petal = Petal::new(p, q, tan_half);
    // The best candidate, and the best inside the slice.
    let mut best: Option<Candidate> = None;
    let mut best_in_slice: Option<Candidate> = None;
    let mut offer = |c: Candidate| {
        if !c.point.is_finite() {
            return;
        }
        if best.is_none_or(|b| c.clearance2 > b.clearance2) {
            best = Some(c);
        }
        let admitted = slice.is_some_and(|s| {
            let t = [p, q, c.point];
            s.admit(t, &shape(t))
        });
        if admitted && best_in_slice.is_none_or(|b| c.clearance2 > b.clearance2) {
            best_in_slice = Some(c);
        }
    };
    let centre_of = |c: [DVec2; 3]| -> Option<(DVec2, f64)> {
        let cc = circumcenter(c[0], c[1], c[2]);
        cc.is_finite().then(|| (cc, (cc - c[0]).length_squared()))
    };
    // The bad triangle's circumcentre (type IV) when inside the petal.
    let (cc0, r0) = centre_of(pts)?;
    if petal.contains(cc0) {
        offer(Candidate {
            point: cc0,
            clearance2: r0,
            kind: PetalType::Circumcenter,
        });
    } else {
        // The dual of p q leaves the petal at its top (type I), the side
        // of p q is not crossed for it: the dual may end at a constraint.
        let top = petal.top();
        offer(Candidate {
            point: top,
            clearance2: (top - p).length_squared(),
            kind: PetalType::DualEdge,
        });
    }
    // The Voronoi edges from the bad triangle's circumcentre, and on: at
    // most MAX_VISITS triangles, each entered once.
    let Walk { visited, frontier } = walk;
    visited.clear();
    visited.push(bad);
    frontier.clear();
    frontier.push((bad, view, cc0));
    while let Some((t, here, cc)) = frontier.pop() {
        let Ok(neighbours) = mesh.triangle_neighbors(t) else {
            continue;
        };
        for (side, other) in neighbours.into_iter().enumerate() {
            let Some(other) = other else {
                continue;
            };
            if here.constrained[side] {
                continue;
            }
            let Ok(there) = mesh.triangle_view(other) else {
                continue;
            };
            if there.region == Mesh::OUTSIDE_REGION {
                continue;
            }
            let Some((cc_other, r_other)) = centre_of(there.points) else {
                continue;
            };
            // The dual of the side between t and other: its sites are the
            // side's ends.
            let site = here.points[(side + 1) % 3];
            let is_dual_of_pq = t == bad && side == k;
            let mut crossed = is_dual_of_pq;
            for x in petal.crossings(cc, cc_other) {
                crossed = true;
                if !is_dual_of_pq {
                    offer(Candidate {
                        point: x,
                        clearance2: (x - site).length_squared(),
                        kind: PetalType::VoronoiEdge,
                    });
                }
            }
            let inside = petal.contains(cc_other);
            if inside {
                offer(Candidate {
                    point: cc_other,
                    clearance2: r_other,
                    kind: PetalType::Sink,
                });
            }
            if (crossed || inside || petal.contains(cc))
                && !visited.contains(&other)
                && visited.len() < MAX_VISITS
            {
                visited.push(other);
                frontier.push((other, there, cc_other));
            }
        }
    }
    best_in_slice.or(best).map(|c| (c.point, c.kind))
}
