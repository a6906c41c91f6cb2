//! Point location: a visibility walk from a hint, and a grid of hints for
//! queries that bring none.

use petal_predicates::{orient2d, point_in_triangle, DVec2, Orientation, TrianglePosition};

use crate::caches::fill_empty_cells;
use crate::handles::{pred, succ, EdgeRef, TriangleId, VertexId, NONE};
use crate::mesh::Mesh;
use crate::sort::bounds;
use crate::MeshError;

/// Hull edges a walk from a ghost tries on each side of its own before it
/// walks inside.
const HULL_STEPS: usize = 8;

/// Where a point lies in a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// Strictly inside a finite triangle.
    InTriangle(TriangleId),
    /// In the interior of an edge (the side given is a finite triangle's).
    OnEdge(EdgeRef),
    /// At a vertex.
    OnVertex(VertexId),
    /// Outside the convex hull; the edge is a hull edge (directed
    /// counter-clockwise around the hull, the mesh on its left) that has the
    /// point strictly on its right.
    OutsideHull(EdgeRef),
    /// The mesh has no triangles (fewer than three points, or all collinear)
    /// and the point is not one of its vertices.
    NoTriangles,
}

/// [`Location`] in raw indices; `Outside` holds the ghost triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum RawLocation {
    InTriangle(u32),
    OnEdge(EdgeRef),
    OnVertex(u32),
    Outside(u32),
    Empty,
}

impl Mesh {
    /// Locates `p`, walking from where the previous walk ended.
    ///
    /// The walk is a visibility walk with a randomised choice among the edges
    /// that see `p` (so it cannot cycle on any triangulation); a step budget
    /// of three times the triangle count backs it with an exact scan, so it
    /// terminates on every input, even a corrupted mesh.
    pub fn locate(&self, p: DVec2) -> Location {
        self.locate_from(p, self.walk_hint.get())
    }

    /// Makes the next walk (of [`Mesh::locate`], [`Mesh::insert_delaunay`]
    /// and every update that locates a point) start at a triangle of `v`:
    /// the hint for an update near a known vertex, so that its cost does
    /// not grow with the mesh.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`] (the hint is then unchanged).
    pub fn set_walk_hint(&mut self, v: VertexId) -> Result<(), MeshError> {
        let raw = self.validate_vertex(v)?;
        let t = self.verts[raw as usize].tri;
        if t != NONE {
            self.walk_hint.set(t);
            self.hint_grid.explicit = true;
        }
        Ok(())
    }

    /// See [`Edit::locate_for_update`](crate::edit::Edit::locate_for_update).
    pub(crate) fn locate_for_update(&mut self, p: DVec2) -> Location {
        let start = self.start_for(p);
        let loc = self.walk(p, start);
        self.public_location(loc)
    }

    /// Locates `p`, walking from a triangle of `hint` (a vertex near `p`).
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`].
    pub fn locate_near(&self, p: DVec2, hint: VertexId) -> Result<Location, MeshError> {
        let v = self.validate_vertex(hint)?;
        Ok(self.locate_from(p, self.verts[v as usize].tri))
    }

    fn locate_from(&self, p: DVec2, start: u32) -> Location {
        let loc = self.walk(p, start);
        self.public_location(loc)
    }

    pub(crate) fn public_location(&self, loc: RawLocation) -> Location {
        match loc {
            RawLocation::InTriangle(t) => Location::InTriangle(TriangleId(t)),
            RawLocation::OnEdge(e) => Location::OnEdge(e),
            RawLocation::OnVertex(v) => Location::OnVertex(self.vid(v)),
            RawLocation::Outside(g) => {
                let side = self.ghost_side(g).unwrap_or(EdgeRef::new(g, 0));
                Location::OutsideHull(self.sym(side))
            }
            RawLocation::Empty => Location::NoTriangles,
        }
    }

    /// The walk itself, in raw indices.
    ///
    /// A walk that starts at a ghost first looks along the hull, up to
    /// `HULL_STEPS` edges each way.
    pub(crate) fn walk(&self, p: DVec2, start: u32) -> RawLocation {
        if self.ghost_tri == NONE {
            return self.locate_in_chain(p);
        }
        let mut t = match self.tris.get(start as usize) {
            Some(tri) if tri.is_live() => start,
            _ => self.ghost_tri,
        };
        if let Some(k) = self.tris[t as usize].ghost_corner() {
            // A start outside the hull (the last insertion made the hull
            // there) tries its hull edge and the ones next to it, both
            // ways: a point beyond one of them is found without a walk
            // across the inside (on points in convex position, a circle,
            // that walk crosses long thin triangles).
            let side = |g: u32| self.ghost_side(g).unwrap_or(EdgeRef::new(g, 0));
            let beyond = |g: u32| {
                let e = side(g);
                orient2d(self.pos(self.org(e)), self.pos(self.dest(e)), p).is_ccw()
            };
            // Across lnext of a ghost side is the previous hull edge's
            // ghost; across lprev, the next one's.
            let back_of = |g: u32| self.sym(side(g).lnext()).tri();
            let ahead_of = |g: u32| self.sym(side(g).lprev()).tri();
            let (mut back, mut ahead) = (t, t);
            let mut found = beyond(t).then_some(t);
            for _ in 0..HULL_STEPS {
                if found.is_some() {
                    break;
                }
                back = back_of(back);
                ahead = ahead_of(ahead);
                found = [back, ahead].into_iter().find(|&g| beyond(g));
            }
            if let Some(g) = found {
                self.walk_hint.set(g);
                return RawLocation::Outside(g);
            }
            t = self.sym(EdgeRef::new(t, k as u32)).tri();
        }
        // Cheap per-walk randomness, seeded by the query so walks are repeatable.
        let mut rng = (p.x.to_bits() ^ p.y.to_bits().rotate_left(17)) | 1;
        // The corner whose edge the walk came in by (3: none).
        let mut came_from = 3usize;
        let budget = 3 * self.live_tris + 16;
        for _ in 0..budget {
            let tri = &self.tris[t as usize];
            // The three corners are read before any test: on a mesh larger
            // than the cache their loads then overlap instead of waiting on
            // each test's branch.
            let corners = tri.v.map(|v| self.pos(v));
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            // A uniform start edge by multiply-shift, not a division.
            let r = (((rng & 0xFFFF_FFFF) * 3) >> 32) as usize;
            let mut zeros = 0u32;
            let mut zero_edge = 0usize;
            let mut next = EdgeRef::NONE;
            let mut k = pred(r);
            for _ in 0..3 {
                k = succ(k);
                if k == came_from {
                    continue;
                }
                match orient2d(corners[succ(k)], corners[pred(k)], p) {
                    Orientation::Clockwise => {
                        next = tri.n[k];
                        break;
                    }
                    Orientation::Collinear => {
                        zeros += 1;
                        zero_edge = k;
                    }
                    Orientation::CounterClockwise => {}
                }
            }
            if next == EdgeRef::NONE {
                self.walk_hint.set(t);
                return match zeros {
                    0 => RawLocation::InTriangle(t),
                    1 => RawLocation::OnEdge(EdgeRef::new(t, zero_edge as u32)),
                    _ => {
                        // Two edge lines through p: p is the corner they share,
                        // the one whose opposite edge is not a zero edge.
                        let corner = (0..3)
                            .find(|&c| {
                                let (a, b) = (self.pos(tri.org(c)), self.pos(tri.dest(c)));
                                !orient2d(a, b, p).is_collinear()
                            })
                            .unwrap_or(0);
                        RawLocation::OnVertex(tri.v[corner])
                    }
                };
            }
            let u = next.tri();
            if self.tris[u as usize].is_ghost() {
                self.walk_hint.set(u);
                return RawLocation::Outside(u);
            }
            t = u;
            came_from = next.k();
        }
        self.locate_by_scan(p)
    }

    /// Exact location by looking at every triangle: the walk's fallback.
    fn locate_by_scan(&self, p: DVec2) -> RawLocation {
        for (t, tri) in self.tris.iter().enumerate() {
            if !tri.is_live() || tri.is_ghost() {
                continue;
            }
            let [a, b, c] = tri.v.map(|v| self.pos(v));
            match point_in_triangle(p, a, b, c) {
                TrianglePosition::Inside => return RawLocation::InTriangle(t as u32),
                TrianglePosition::OnEdge(k) => {
                    return RawLocation::OnEdge(EdgeRef::new(t as u32, k as u32))
                }
                TrianglePosition::OnVertex(k) => return RawLocation::OnVertex(tri.v[k]),
                TrianglePosition::Outside => {}
            }
        }
        for (t, tri) in self.tris.iter().enumerate() {
            if let Some(k) = tri.ghost_corner() {
                if tri.is_live()
                    && orient2d(self.pos(tri.org(k)), self.pos(tri.dest(k)), p).is_ccw()
                {
                    return RawLocation::Outside(t as u32);
                }
            }
        }
        RawLocation::Empty
    }

    fn locate_in_chain(&self, p: DVec2) -> RawLocation {
        match self.chain.iter().find(|&&v| self.pos(v) == p) {
            Some(&v) => RawLocation::OnVertex(v),
            None => RawLocation::Empty,
        }
    }
}

/// Hints for queries without one: a uniform grid over the mesh's bounding
/// box, each cell naming a vertex in or near it, so that a query starts its
/// walk a few triangles from its answer (jump and walk).
///
/// Built in linear time; about two vertices per cell.
///
/// # Handle invalidation
/// The locator remembers vertices. After updates it stays correct (a deleted
/// hint vertex falls back to the mesh's own hint) but may get slower: rebuild
/// it after large changes.
///
/// ```
/// use petal_mesh::{Mesh, PointLocator, Location, DVec2};
/// let pts: Vec<DVec2> = (0..100).map(|i| DVec2::new((i % 10) as f64, (i / 10) as f64 + 0.01 * (i % 3) as f64)).collect();
/// let mesh = Mesh::delaunay(&pts).unwrap().mesh;
/// let locator = PointLocator::new(&mesh);
/// assert!(matches!(locator.locate(&mesh, DVec2::new(4.5, 4.4)), Location::InTriangle(_)));
/// assert!(matches!(locator.locate(&mesh, DVec2::new(40.0, 4.4)), Location::OutsideHull(_)));
/// ```
#[derive(Clone, Debug)]
pub struct PointLocator {
    origin: DVec2,
    inv_cell: DVec2,
    nx: usize,
    ny: usize,
    cells: Vec<VertexId>,
}

impl PointLocator {
    /// Builds the locator for `mesh` in linear time.
    pub fn new(mesh: &Mesh) -> PointLocator {
        let pts: Vec<(DVec2, VertexId)> = mesh
            .vertices()
            .filter_map(|v| Some((mesh.position(v).ok()?, v)))
            .collect();
        let positions: Vec<DVec2> = pts.iter().map(|p| p.0).collect();
        let (lo, hi) = bounds(&positions);
        let extent = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
        let target_cells = (pts.len() / 2).max(1) as f64;
        let aspect = (extent.x / extent.y).clamp(1e-6, 1e6);
        let nx = ((target_cells * aspect).sqrt().ceil() as usize).clamp(1, 1 << 12);
        let ny = ((target_cells / nx as f64).ceil() as usize).clamp(1, 1 << 12);
        let inv_cell = DVec2::new(nx as f64 / extent.x, ny as f64 / extent.y);
        let mut filled: Vec<Option<VertexId>> = vec![None; nx * ny];
        let cell_of = |p: DVec2| -> usize {
            let q = (p - lo) * inv_cell;
            let cx = (q.x.max(0.0) as usize).min(nx - 1);
            let cy = (q.y.max(0.0) as usize).min(ny - 1);
            cy * nx + cx
        };
        for &(p, v) in &pts {
            filled[cell_of(p)] = Some(v);
        }
        fill_empty_cells(&mut filled, nx, ny, None);
        let fallback = mesh.vertices().next();
        let cells = match fallback {
            Some(f) => filled.into_iter().map(|c| c.unwrap_or(f)).collect(),
            None => Vec::new(),
        };
        PointLocator {
            origin: lo,
            inv_cell,
            nx,
            ny,
            cells,
        }
    }

    /// The vertex this locator would start a walk for `p` from.
    pub fn hint(&self, p: DVec2) -> Option<VertexId> {
        if self.cells.is_empty() {
            return None;
        }
        let q = (p - self.origin) * self.inv_cell;
        // NaN-safe: `as usize` maps NaN to 0, and the clamps keep in range.
        let cx = (q.x.max(0.0) as usize).min(self.nx - 1);
        let cy = (q.y.max(0.0) as usize).min(self.ny - 1);
        Some(self.cells[cy * self.nx + cx])
    }

    /// Locates `p` in `mesh` (the mesh this locator was built for).
    pub fn locate(&self, mesh: &Mesh, p: DVec2) -> Location {
        match self.hint(p) {
            // A hint the mesh has deleted since is only a worse start.
            Some(v) => mesh.locate_near(p, v).unwrap_or_else(|_| mesh.locate(p)),
            None => mesh.locate(p),
        }
    }
}
