//! `Mesh::check`: every invariant a test may rely on, reported in full.
//!
//! Layered as CGAL does: combinatorial first (links, rings, counts), then
//! geometric (exact orientation, hull convexity), then Delaunay where the
//! mesh claims it. Every violation is reported, not only the first, the way
//! Triangle's `-C` does.

use std::fmt;

use petal_predicates::{incircle_ccw, orient2d, CircleSide, Orientation};

use crate::handles::{EdgeRef, GHOST, NONE};
use crate::mesh::Mesh;
use crate::records::EDGE_CONSTRAINED;

/// One broken invariant. Vertices and triangles are raw slot indices: a
/// broken mesh may hold indices no handle can name.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Violation {
    /// A neighbour reference points at a dead or out-of-range triangle.
    #[error("triangle {triangle}: the neighbour across edge {edge} is dead or out of range")]
    DanglingNeighbour {
        /// The triangle's slot index.
        triangle: usize,
        /// The edge, by its opposite corner (0, 1 or 2).
        edge: usize,
    },
    /// Triangle `t`'s neighbour across edge `k` does not point back at `(t, k)`.
    #[error("triangle {triangle}: the neighbour across edge {edge} does not point back")]
    AsymmetricNeighbour {
        /// The triangle's slot index.
        triangle: usize,
        /// The edge, by its opposite corner (0, 1 or 2).
        edge: usize,
    },
    /// Twin edges do not have the same two vertices in opposite order.
    #[error("triangle {triangle}: edge {edge} and its twin do not join the same two vertices in opposite order")]
    TwinMismatch {
        /// The triangle's slot index.
        triangle: usize,
        /// The edge, by its opposite corner (0, 1 or 2).
        edge: usize,
    },
    /// Two triangles of different regions share an edge that is not a
    /// constraint (regions must be bounded by constraints).
    #[error("triangle {triangle}: edge {edge} separates two regions but is not a constraint")]
    RegionLeak {
        /// The triangle's slot index.
        triangle: usize,
        /// The edge, by its opposite corner (0, 1 or 2).
        edge: usize,
    },
    /// The two sides of an edge disagree about its flags (constrained).
    #[error(
        "triangle {triangle}: the two sides of edge {edge} disagree about its constraint flag"
    )]
    FlagMismatch {
        /// The triangle's slot index.
        triangle: usize,
        /// The edge, by its opposite corner (0, 1 or 2).
        edge: usize,
    },
    /// A triangle with a repeated corner, or more than one infinite corner.
    #[error("triangle {triangle} repeats a corner or has more than one infinite corner")]
    DegenerateCorners {
        /// The triangle's slot index.
        triangle: usize,
    },
    /// A finite triangle whose corners are not strictly counter-clockwise.
    #[error("triangle {triangle} is not strictly counter-clockwise")]
    NotCounterClockwise {
        /// The triangle's slot index.
        triangle: usize,
    },
    /// A vertex's incident triangle is dead or does not have it as a corner.
    #[error("vertex {vertex}: its incident triangle is dead or does not have it as a corner")]
    BadIncidentTriangle {
        /// The vertex (slot index).
        vertex: usize,
    },
    /// Walking around a vertex does not visit exactly the triangles that
    /// have it as a corner.
    #[error("vertex {vertex}: the walk around it visits {walked} triangles, {incident} have it as a corner")]
    BrokenRing {
        /// The vertex (slot index).
        vertex: usize,
        /// Triangles the walk visited.
        walked: usize,
        /// Triangles that have the vertex as a corner.
        incident: usize,
    },
    /// The hull turns clockwise at this vertex.
    #[error("the hull turns clockwise at vertex {vertex}")]
    HullNotConvex {
        /// The vertex (slot index).
        vertex: usize,
    },
    /// The counts do not satisfy Euler's formula for a triangulated disk.
    #[error("{vertices} vertices, {triangles} triangles and {hull} hull vertices do not satisfy Euler's formula")]
    EulerMismatch {
        /// Live vertices.
        vertices: usize,
        /// Finite triangles.
        triangles: usize,
        /// Hull vertices.
        hull: usize,
    },
    /// Counters kept by the mesh disagree with the arena.
    #[error("the mesh counts {stored} {what}, the arena holds {actual}")]
    CountMismatch {
        /// What is counted.
        what: &'static str,
        /// The mesh's count.
        stored: usize,
        /// The arena's count.
        actual: usize,
    },
    /// An edge marker names a pair of vertices that is not an edge.
    #[error("an edge marker names vertices {a} and {b}, which are not joined by an edge")]
    MarkerOnMissingEdge {
        /// One vertex (slot index).
        a: usize,
        /// The other.
        b: usize,
    },
    /// The opposite vertex across an unconstrained edge is strictly inside
    /// the triangle's circumcircle, in a mesh that claims to be Delaunay.
    #[error("triangle {triangle}: edge {edge} is not Delaunay (the far vertex is inside the circumcircle)")]
    NotDelaunay {
        /// The triangle's slot index.
        triangle: usize,
        /// The edge, by its opposite corner (0, 1 or 2).
        edge: usize,
    },
    /// In a mesh without triangles: the vertices are not collinear and in order.
    #[error("the collinear chain is out of order at position {position}")]
    BadChain {
        /// The position in the chain.
        position: usize,
    },
    /// [`Mesh::check_constraints`]: a segment the caller expects is not a
    /// constrained edge of the mesh (vertex slot indices).
    #[error("the expected constraint between vertices {a} and {b} is not a constrained edge")]
    MissingConstraint {
        /// One vertex (slot index).
        a: usize,
        /// The other.
        b: usize,
    },
    /// [`Mesh::check_constraints`]: a constrained edge the caller does not
    /// expect.
    #[error("the constrained edge between vertices {a} and {b} is not expected")]
    UnexpectedConstraint {
        /// One vertex (slot index).
        a: usize,
        /// The other.
        b: usize,
    },
    /// [`Mesh::check_constraints`]: an expected segment names a vertex that
    /// is no longer in the mesh.
    #[error("an expected constraint names vertex {index}, which is no longer in the mesh")]
    StaleConstraintEnd {
        /// The vertex's slot index.
        index: usize,
    },
}

/// All the violations [`Mesh::check`] found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CheckReport {
    /// Every violation found, in the order the checks ran.
    pub violations: Vec<Violation>,
}

impl fmt::Display for CheckReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} mesh invariant(s) violated:", self.violations.len())?;
        for v in &self.violations {
            writeln!(f, "  {v}")?;
        }
        Ok(())
    }
}

impl std::error::Error for CheckReport {}

impl Mesh {
    /// Verifies the whole mesh in exact arithmetic and reports every
    /// violated invariant.
    ///
    /// Checked: neighbour links (live, symmetric, same vertices), edge flags
    /// agree on both sides, corners distinct, every finite triangle strictly
    /// counter-clockwise, every vertex's incident triangle and ring, hull
    /// convexity, Euler's formula, the stored counters, edge markers on
    /// existing edges, and the Delaunay property for unconstrained edges when
    /// [`Mesh::is_delaunay`] claims it. Linear time.
    pub fn check(&self) -> Result<(), CheckReport> {
        let mut out = Vec::new();
        if self.ghost_tri == NONE {
            self.check_chain(&mut out);
        } else {
            self.check_links(&mut out);
            if out.is_empty() {
                self.check_rings(&mut out);
            }
            if out.is_empty() {
                self.check_geometry(&mut out);
            }
        }
        self.check_counts(&mut out);
        if out.is_empty() {
            Ok(())
        } else {
            Err(CheckReport { violations: out })
        }
    }

    /// [`Mesh::check`], and that the constrained edges of the mesh are
    /// exactly `expected` (each pair in either order; repeats allowed):
    /// an update that loses a constraint's flag, or flags an edge nobody
    /// asked for, leaves a mesh that is valid on its own, so only the
    /// caller, who knows which segments should be there, can catch it.
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2, Violation};
    /// let pts = [DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ONE];
    /// let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    /// let (a, b) = (mesh.vertex(0).unwrap(), mesh.vertex(1).unwrap());
    /// mesh.set_constrained(a, b, true).unwrap();
    /// assert!(mesh.check_constraints(&[(b, a)]).is_ok());
    /// let c = mesh.vertex(3).unwrap();
    /// let report = mesh.check_constraints(&[(a, b), (b, c)]).unwrap_err();
    /// assert_eq!(report.violations, [Violation::MissingConstraint { a: 1, b: 3 }]);
    /// ```
    pub fn check_constraints(
        &self,
        expected: &[(crate::VertexId, crate::VertexId)],
    ) -> Result<(), CheckReport> {
        let mut out = match self.check() {
            Ok(()) => Vec::new(),
            Err(report) => report.violations,
        };
        let mut wanted: crate::fasthash::FastSet<(u32, u32)> = Default::default();
        for &(a, b) in expected {
            let (Ok(ra), Ok(rb)) = (self.validate_vertex(a), self.validate_vertex(b)) else {
                let stale = if self.validate_vertex(a).is_err() {
                    a
                } else {
                    b
                };
                out.push(Violation::StaleConstraintEnd {
                    index: stale.index(),
                });
                continue;
            };
            let key = crate::records::edge_key(ra, rb);
            if !wanted.insert(key) {
                continue;
            }
            if !self
                .raw_find_edge(ra, rb)
                .is_some_and(|e| self.is_constraint_side(e))
            {
                out.push(Violation::MissingConstraint {
                    a: key.0 as usize,
                    b: key.1 as usize,
                });
            }
        }
        for e in self.edges() {
            if !self.is_constraint_side(e) {
                continue;
            }
            let Ok([a, b]) = self.edge_vertices(e) else {
                continue;
            };
            let key = crate::records::edge_key(a.index, b.index);
            if !wanted.contains(&key) {
                out.push(Violation::UnexpectedConstraint {
                    a: key.0 as usize,
                    b: key.1 as usize,
                });
            }
        }
        if out.is_empty() {
            Ok(())
        } else {
            Err(CheckReport { violations: out })
        }
    }

    fn check_chain(&self, out: &mut Vec<Violation>) {
        if self.live_tris != 0 {
            out.push(Violation::CountMismatch {
                what: "triangles in a mesh without ghosts",
                stored: 0,
                actual: self.live_tris,
            });
        }
        let c = &self.chain;
        if c.len() != self.live_verts {
            out.push(Violation::CountMismatch {
                what: "chain length",
                stored: self.live_verts,
                actual: c.len(),
            });
        }
        for i in 2..c.len() {
            let (a, b, p) = (self.pos(c[0]), self.pos(c[1]), self.pos(c[i]));
            let ordered = petal_predicates::compare_along_line(a, b, self.pos(c[i - 1]), p)
                == std::cmp::Ordering::Less;
            if !orient2d(a, b, p).is_collinear() || !ordered {
                out.push(Violation::BadChain { position: i });
            }
        }
        if c.len() == 2 && self.pos(c[0]) == self.pos(c[1]) {
            out.push(Violation::BadChain { position: 1 });
        }
    }

    fn check_links(&self, out: &mut Vec<Violation>) {
        for (t, tri) in self.tris.iter().enumerate() {
            if !tri.is_live() {
                continue;
            }
            let ghosts = tri.v.iter().filter(|&&v| v == GHOST).count();
            let [a, b, c] = tri.v;
            if ghosts > 1 || a == b || b == c || a == c {
                out.push(Violation::DegenerateCorners { triangle: t });
                continue;
            }
            for k in 0..3 {
                let twin = tri.n[k];
                // Read with `get`: a corrupted reference must be reported,
                // not followed.
                let (u, j) = (twin.tri() as usize, twin.k());
                let Some(ut) = self.tris.get(u).filter(|x| x.is_live()) else {
                    out.push(Violation::DanglingNeighbour {
                        triangle: t,
                        edge: k,
                    });
                    continue;
                };
                if ut.n[j] != EdgeRef::new(t as u32, k as u32) {
                    out.push(Violation::AsymmetricNeighbour {
                        triangle: t,
                        edge: k,
                    });
                }
                if ut.org(j) != tri.dest(k) || ut.dest(j) != tri.org(k) {
                    out.push(Violation::TwinMismatch {
                        triangle: t,
                        edge: k,
                    });
                }
                if (ut.flags[j] ^ tri.flags[k]) & EDGE_CONSTRAINED != 0 && t < u {
                    out.push(Violation::FlagMismatch {
                        triangle: t,
                        edge: k,
                    });
                }
                if tri.flags[k] & EDGE_CONSTRAINED == 0
                    && ut.region != tri.region
                    && !tri.is_ghost()
                    && !ut.is_ghost()
                    && t < u
                {
                    out.push(Violation::RegionLeak {
                        triangle: t,
                        edge: k,
                    });
                }
            }
        }
    }

    fn check_rings(&self, out: &mut Vec<Violation>) {
        let mut incident = vec![0usize; self.verts.len()];
        let mut ghost_incident = 0usize;
        for tri in self.tris.iter().filter(|t| t.is_live()) {
            for &v in &tri.v {
                if v == GHOST {
                    ghost_incident += 1;
                } else if let Some(c) = incident.get_mut(v as usize) {
                    *c += 1;
                }
            }
        }
        for (i, vert) in self.verts.iter().enumerate() {
            if vert.generation % 2 == 1 {
                continue;
            }
            let ok = vert.tri != NONE
                && self
                    .tris
                    .get(vert.tri as usize)
                    .is_some_and(|t| t.is_live() && t.v.contains(&(i as u32)));
            if !ok {
                out.push(Violation::BadIncidentTriangle { vertex: i });
                continue;
            }
            let walked = self.raw_ring(i as u32).count();
            if walked != incident[i] {
                out.push(Violation::BrokenRing {
                    vertex: i,
                    walked,
                    incident: incident[i],
                });
            }
        }
        let ghost_ok = self
            .tris
            .get(self.ghost_tri as usize)
            .is_some_and(|t| t.is_live() && t.is_ghost());
        let walked = if ghost_ok {
            self.raw_ring(GHOST).count()
        } else {
            0
        };
        if walked != ghost_incident || ghost_incident != self.hull_len {
            out.push(Violation::BrokenRing {
                vertex: usize::MAX,
                walked,
                incident: ghost_incident,
            });
        }
    }

    fn check_geometry(&self, out: &mut Vec<Violation>) {
        for (t, tri) in self.tris.iter().enumerate() {
            if !tri.is_live() || tri.is_ghost() {
                continue;
            }
            let [a, b, c] = tri.v.map(|v| self.pos(v));
            if orient2d(a, b, c) != Orientation::CounterClockwise {
                out.push(Violation::NotCounterClockwise { triangle: t });
                continue;
            }
            if !self.delaunay {
                continue;
            }
            for k in 0..3 {
                if tri.flags[k] & EDGE_CONSTRAINED != 0 {
                    continue;
                }
                let d = self.apex(tri.n[k]);
                if d != GHOST && incircle_ccw(a, b, c, self.pos(d)) == CircleSide::Inside {
                    out.push(Violation::NotDelaunay {
                        triangle: t,
                        edge: k,
                    });
                }
            }
        }
        let hull: Vec<u32> = self.hull().iter().map(|v| v.index).collect();
        let h = hull.len();
        for i in 0..h {
            let (a, b, c) = (hull[i], hull[(i + 1) % h], hull[(i + 2) % h]);
            if orient2d(self.pos(a), self.pos(b), self.pos(c)) == Orientation::Clockwise {
                out.push(Violation::HullNotConvex { vertex: b as usize });
            }
        }
        let (n, f) = (self.live_verts, self.triangle_count());
        if f + h + 2 != 2 * n {
            out.push(Violation::EulerMismatch {
                vertices: n,
                triangles: f,
                hull: h,
            });
        }
        for &(a, b) in self.edge_markers.keys() {
            if self.raw_find_edge(a, b).is_none() {
                out.push(Violation::MarkerOnMissingEdge {
                    a: a as usize,
                    b: b as usize,
                });
            }
        }
    }

    fn check_counts(&self, out: &mut Vec<Violation>) {
        let live_t = self.tris.iter().filter(|t| t.is_live()).count();
        if live_t != self.live_tris {
            out.push(Violation::CountMismatch {
                what: "live triangles",
                stored: self.live_tris,
                actual: live_t,
            });
        }
        let live_v = self.verts.iter().filter(|v| v.generation % 2 == 0).count();
        if live_v != self.live_verts {
            out.push(Violation::CountMismatch {
                what: "live vertices",
                stored: self.live_verts,
                actual: live_v,
            });
        }
        let free_t = self.tris.len() - live_t;
        if free_t != self.free_tris.len() {
            out.push(Violation::CountMismatch {
                what: "free triangles",
                stored: self.free_tris.len(),
                actual: free_t,
            });
        }
        let retired = self
            .verts
            .iter()
            .filter(|v| v.generation == crate::records::RETIRED_GENERATION)
            .count();
        let free_v = self.verts.len() - live_v - retired;
        if free_v != self.free_verts.len() {
            out.push(Violation::CountMismatch {
                what: "free vertices",
                stored: self.free_verts.len(),
                actual: free_v,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use petal_predicates::DVec2;

    fn square() -> Mesh {
        let pts = [
            DVec2::new(0., 0.),
            DVec2::new(2., 0.),
            DVec2::new(2., 1.),
            DVec2::new(0., 1.1),
            DVec2::new(1., 0.5),
        ];
        Mesh::delaunay(&pts).unwrap().mesh
    }

    fn finite(m: &Mesh) -> usize {
        m.tris
            .iter()
            .position(|t| t.is_live() && !t.is_ghost())
            .unwrap()
    }

    #[test]
    fn a_clean_mesh_passes() {
        assert_eq!(square().check(), Ok(()));
    }

    #[test]
    fn swapped_corners_are_reported() {
        let mut m = square();
        let t = finite(&m);
        m.tris.unjournaled()[t].v.swap(0, 1);
        let report = m.check().unwrap_err();
        assert!(
            report
                .violations
                .iter()
                .any(|v| matches!(v, Violation::TwinMismatch { .. })),
            "{report}"
        );
    }

    #[test]
    fn broken_link_is_reported() {
        let mut m = square();
        let t = finite(&m);
        m.tris.unjournaled()[t].n[0] = m.tris[t].n[1];
        let report = m.check().unwrap_err();
        assert!(
            report
                .violations
                .iter()
                .any(|v| matches!(v, Violation::AsymmetricNeighbour { .. })),
            "{report}"
        );
    }

    #[test]
    fn moved_vertex_breaks_orientation_or_delaunay() {
        let mut m = square();
        m.verts.unjournaled()[4].pos = DVec2::new(2.5, 0.5);
        let report = m.check().unwrap_err();
        assert!(
            report.violations.iter().any(|v| matches!(
                v,
                Violation::NotCounterClockwise { .. } | Violation::NotDelaunay { .. }
            )),
            "{report}"
        );
    }

    #[test]
    fn non_convex_hull_is_reported() {
        // Move a hull vertex inward across the line of its hull neighbours.
        let pts = [
            DVec2::new(0., 0.),
            DVec2::new(4., 0.),
            DVec2::new(4., 4.),
            DVec2::new(0., 4.),
            DVec2::new(2., -1.),
        ];
        let mut m = Mesh::delaunay(&pts).unwrap().mesh;
        m.verts.unjournaled()[4].pos = DVec2::new(2., 0.5);
        m.delaunay = false;
        let report = m.check().unwrap_err();
        assert!(
            report
                .violations
                .iter()
                .any(|v| matches!(v, Violation::HullNotConvex { vertex: 4 })),
            "{report}"
        );
    }

    #[test]
    fn wrong_counter_is_reported() {
        let mut m = square();
        m.live_verts += 1;
        assert!(m.check().is_err());
    }

    #[test]
    fn flag_on_one_side_only_is_reported() {
        let mut m = square();
        let t = finite(&m);
        m.tris.unjournaled()[t].flags[0] = EDGE_CONSTRAINED;
        let report = m.check().unwrap_err();
        assert!(
            report
                .violations
                .iter()
                .any(|v| matches!(v, Violation::FlagMismatch { .. })),
            "{report}"
        );
    }
}
