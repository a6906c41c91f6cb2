//! Delaunay construction: incremental insertion in BRIO order, by Lawson's
//! flips inside the hull (`flips.rs`) and Bowyer–Watson cavities on and
//! outside it.

use std::cmp::Ordering;

use petal_predicates::{check_points, compare_along_line, orient2d, DVec2};

use crate::handles::{EdgeRef, VertexId, NONE};
use crate::locate::RawLocation;
use crate::mesh::Mesh;
use crate::records::Vertex;
use crate::sort::brio_order;
use crate::topology::Scratch;
use crate::MeshError;

/// An input point that repeated an earlier one and was merged into its vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Duplicate {
    /// The index of the repeated point in the input.
    pub input: usize,
    /// The vertex it was merged into.
    pub vertex: VertexId,
}

/// The result of [`Mesh::delaunay`].
#[derive(Clone, Debug, PartialEq)]
pub struct Built {
    /// The mesh.
    pub mesh: Mesh,
    /// For every input point, its vertex (a duplicate maps to the vertex of
    /// the point it repeats).
    pub input_vertex: Vec<VertexId>,
    /// The merged duplicates, in input order.
    pub duplicates: Vec<Duplicate>,
}

/// From the internal numbering of a construction (internal vertex `j` is
/// input point `order[j]`, and repeats internal vertex `same_as[j]`) to the
/// final one: kept input points in input order.
pub(crate) struct Numbering {
    /// The final index of each internal vertex, `NONE` for a repeat.
    pub new_index: Vec<u32>,
    /// How many vertices are kept.
    pub kept: usize,
    /// With repeats (else empty): the internal vertex of each input point.
    internal_of_input: Vec<u32>,
    /// With repeats: the first input index of each kept internal vertex.
    first: Option<Vec<u32>>,
}

impl Numbering {
    pub(crate) fn new(order: &[u32], same_as: &[u32]) -> Numbering {
        let n = order.len();
        // A repeated point keeps the vertex of its first occurrence in the
        // input, whichever copy the construction happened to insert.
        let repeats = same_as.iter().enumerate().any(|(j, &r)| r != j as u32);
        if !repeats {
            // Every point is kept, as itself.
            return Numbering {
                new_index: order.to_vec(),
                kept: n,
                internal_of_input: Vec::new(),
                first: None,
            };
        }
        let mut internal_of_input = vec![0u32; n];
        for (j, &i) in order.iter().enumerate() {
            internal_of_input[i as usize] = j as u32;
        }
        let first = {
            let mut first = vec![u32::MAX; n];
            for (j, &r) in same_as.iter().enumerate() {
                first[r as usize] = first[r as usize].min(order[j]);
            }
            first
        };
        let mut new_index = vec![NONE; n];
        let mut next = 0u32;
        for (i, &j) in internal_of_input.iter().enumerate() {
            let r = same_as[j as usize];
            if first[r as usize] == i as u32 {
                new_index[r as usize] = next;
                next += 1;
            }
        }
        Numbering {
            new_index,
            kept: next as usize,
            internal_of_input,
            first: Some(first),
        }
    }

    pub(crate) fn has_repeats(&self) -> bool {
        self.first.is_some()
    }

    /// Whether input point `i` repeats an earlier one.
    fn is_repeat(&self, i: usize, same_as: &[u32]) -> bool {
        let r = same_as[self.internal_of_input[i] as usize];
        match &self.first {
            Some(first) => first[r as usize] != i as u32,
            None => false,
        }
    }
}

/// More vertices than this cannot be numbered (triangle references are packed
/// as `triangle << 2 | corner` in a `u32`, and there are about twice as many
/// triangles as vertices).
const MAX_VERTICES: usize = (u32::MAX as usize) / 8;

impl Mesh {
    /// The Delaunay triangulation of `points`.
    ///
    /// Vertices are numbered in input order, duplicates merged into the
    /// first occurrence's vertex and reported in [`Built::duplicates`]; with
    /// no duplicates vertex `i` is point `i`. Fewer than three distinct
    /// points, or all collinear, give a mesh with vertices and no triangles
    /// ([`Mesh::hull`] is then the points in order along their line).
    /// Where four or more points are cocircular the choice among the Delaunay
    /// triangulations is deterministic but unspecified (the same on every
    /// machine and thread count).
    ///
    /// Points are inserted one by one in a biased randomized order along a
    /// Hilbert curve; from 2^16 points on, the input is first cut into
    /// vertical strips built in parallel (feature `parallel`) and merged as
    /// in divide and conquer.
    ///
    /// # Errors
    /// [`MeshError::BadPoint`] for a NaN, infinite or out-of-range coordinate
    /// (see `petal_predicates::check_point`), naming the point.
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2};
    /// let pts = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0), DVec2::new(0.0, 0.0)];
    /// let built = Mesh::delaunay(&pts).unwrap();
    /// assert_eq!(built.mesh.vertex_count(), 3);
    /// assert_eq!(built.duplicates[0].input, 3);
    /// assert_eq!(built.input_vertex[3], built.input_vertex[0]);
    /// ```
    pub fn delaunay(points: &[DVec2]) -> Result<Built, MeshError> {
        check_points(points)?;
        if points.len() > MAX_VERTICES {
            return Err(MeshError::TooLarge { max: MAX_VERTICES });
        }
        if let Some(built) = crate::divide::delaunay_in_strips(points) {
            return Ok(built);
        }
        let order = brio_order(points);
        let (mesh, same_as) = Mesh::incremental(points, &order);
        Ok(mesh.finish(&order, &same_as))
    }

    /// The incremental core of [`Mesh::delaunay`]: inserts `points[order[j]]`
    /// as internal vertex `j`, for `j` in turn. Returns the mesh in that
    /// internal numbering and, for every internal vertex, the internal vertex
    /// it is (itself, or the earlier one whose point it repeats).
    ///
    /// Vertices are stored in insertion order while building, so that the
    /// points a walk and a cavity touch are near each other in memory too;
    /// [`Mesh::finish`] puts them back in input order.
    pub(crate) fn incremental(points: &[DVec2], order: &[u32]) -> (Mesh, Vec<u32>) {
        Mesh::incremental_by(points, order, true)
    }

    /// [`Mesh::incremental`], inserting the points inside a triangle or an
    /// edge by flips (`by_flips`) or, as every other point, by a
    /// Bowyer–Watson cavity: the same triangles either way (the tests
    /// compare them).
    pub(crate) fn incremental_by(
        points: &[DVec2],
        order: &[u32],
        by_flips: bool,
    ) -> (Mesh, Vec<u32>) {
        let n = order.len();
        let mut mesh = Mesh::new();
        mesh.verts = order
            .iter()
            .map(|&i| Vertex {
                pos: points[i as usize],
                tri: NONE,
                generation: 0,
                marker: 0,
            })
            .collect::<Vec<_>>()
            .into();
        mesh.live_verts = n;
        mesh.tris.reserve(2 * n + 8);
        let pos = |j: u32| mesh.verts[j as usize].pos;
        let mut same_as: Vec<u32> = (0..n as u32).collect();
        let mut rest = 0..n as u32;

        // Collinear prefix, until a point off its line makes the first fan.
        let mut chain: Vec<u32> = Vec::new();
        let mut apex = None;
        for j in rest.by_ref() {
            match chain.len() {
                0 => chain.push(j),
                1 if pos(j) == pos(chain[0]) => same_as[j as usize] = chain[0],
                1 => chain.push(j),
                _ => {
                    if orient2d(pos(chain[0]), pos(chain[1]), pos(j)).is_collinear() {
                        chain.push(j);
                    } else {
                        apex = Some(j);
                        break;
                    }
                }
            }
        }
        if chain.len() >= 2 {
            let (a, b) = (pos(chain[0]), pos(chain[1]));
            chain.sort_by(|&i, &j| {
                compare_along_line(a, b, pos(i), pos(j))
                    .then(order[i as usize].cmp(&order[j as usize]))
            });
            let mut kept: Vec<u32> = Vec::with_capacity(chain.len());
            for &j in &chain {
                match kept.last() {
                    Some(&k) if pos(k) == pos(j) => same_as[j as usize] = k,
                    _ => kept.push(j),
                }
            }
            chain = kept;
        }
        match apex {
            None => mesh.chain = chain,
            Some(apex) => {
                mesh.make_fan(&chain, apex);
                let mut scratch = Scratch::default();
                let mut hint = mesh.walk_hint.get();
                for j in rest {
                    match mesh.walk(mesh.verts[j as usize].pos, hint) {
                        RawLocation::OnVertex(v) => same_as[j as usize] = v,
                        RawLocation::InTriangle(t) if by_flips => {
                            mesh.insert_by_flips(j, t, &mut scratch.flips);
                        }
                        RawLocation::InTriangle(t) | RawLocation::Outside(t) => {
                            mesh.insert_in_cavity_unwarmed(j, t, &mut scratch);
                        }
                        RawLocation::OnEdge(e) => {
                            if !(by_flips && mesh.split_by_flips(j, e, &mut scratch.flips)) {
                                mesh.insert_in_cavity_unwarmed(j, e.tri(), &mut scratch);
                            }
                        }
                        RawLocation::Empty => {
                            unreachable!("a mesh with triangles locates every point")
                        }
                    }
                    hint = mesh.walk_hint.get();
                }
            }
        }
        (mesh, same_as)
    }

    /// Ends a construction whose internal vertex `j` is input point
    /// `order[j]`: back to input order, dropping duplicates (the kept input
    /// points are numbered in input order).
    pub(crate) fn finish(mut self, order: &[u32], same_as: &[u32]) -> Built {
        let numbering = Numbering::new(order, same_as);
        self.renumber_vertices(&numbering.new_index, numbering.kept);
        self.built(&numbering, same_as)
    }

    /// The result of a construction already renumbered by `numbering`.
    pub(crate) fn built(self, numbering: &Numbering, same_as: &[u32]) -> Built {
        if !numbering.has_repeats() {
            // A new mesh has never freed a vertex slot: generations are 0.
            let input_vertex = (0..numbering.kept as u32)
                .map(|index| VertexId {
                    index,
                    generation: 0,
                })
                .collect();
            return Built {
                mesh: self,
                input_vertex,
                duplicates: Vec::new(),
            };
        }
        let input_vertex: Vec<VertexId> = numbering
            .internal_of_input
            .iter()
            .map(|&j| VertexId {
                index: numbering.new_index[same_as[j as usize] as usize],
                // A new mesh has never freed a vertex slot.
                generation: 0,
            })
            .collect();
        let duplicates = (0..input_vertex.len())
            .filter(|&i| numbering.is_repeat(i, same_as))
            .map(|i| Duplicate {
                input: i,
                vertex: input_vertex[i],
            })
            .collect();
        Built {
            mesh: self,
            input_vertex,
            duplicates,
        }
    }

    /// Keeps the vertex slots whose `new_index` is not `NONE`, moving each to
    /// its new index (a permutation onto `0..kept`), and rewrites every
    /// reference.
    fn renumber_vertices(&mut self, new_index: &[u32], kept: usize) {
        let old = std::mem::take(&mut self.verts);
        let placeholder = Vertex {
            pos: DVec2::ZERO,
            tri: NONE,
            generation: 0,
            marker: 0,
        };
        let mut verts = vec![placeholder; kept];
        for (j, v) in old.iter().enumerate() {
            if new_index[j] != NONE {
                verts[new_index[j] as usize] = *v;
            }
        }
        self.verts = verts.into();
        self.live_verts = kept;
        for tri in self.tris.unjournaled().iter_mut().filter(|t| t.is_live()) {
            for v in tri.v.iter_mut() {
                if *v != crate::handles::GHOST {
                    *v = new_index[*v as usize];
                }
            }
        }
        for v in self.chain.iter_mut() {
            *v = new_index[*v as usize];
        }
    }

    /// Inserts a point into a Delaunay mesh, keeping it Delaunay
    /// (Bowyer–Watson: the triangles whose circumcircle holds the point are
    /// replaced by a star from it). Works inside, on an edge and outside the
    /// hull, and in a mesh that has no triangles yet.
    ///
    /// # Errors
    /// [`MeshError::BadPoint`] for a coordinate the predicates cannot take;
    /// [`MeshError::DuplicateVertex`] if the point is already a vertex;
    /// [`MeshError::NotDelaunay`] if an earlier update made the mesh a
    /// triangulation that is not Delaunay. The mesh is unchanged after an
    /// error.
    ///
    /// # Handle invalidation
    /// Triangle and edge handles become stale; vertex handles stay valid.
    pub fn insert_delaunay(&mut self, p: DVec2) -> Result<VertexId, MeshError> {
        check_points(&[p])?;
        // A mesh without triangles is trivially Delaunay, whatever it was.
        if !self.delaunay && self.ghost_tri != NONE {
            return Err(MeshError::NotDelaunay);
        }
        if self.verts.len() >= MAX_VERTICES {
            return Err(MeshError::TooLarge { max: MAX_VERTICES });
        }
        let hint = self.start_for(p);
        let loc = self.walk(p, hint);
        if let RawLocation::OnVertex(v) = loc {
            return Err(MeshError::DuplicateVertex {
                x: p.x,
                y: p.y,
                existing: self.vid(v),
            });
        }
        let v = self.alloc_vertex(p);
        match loc {
            RawLocation::InTriangle(t) | RawLocation::Outside(t) => {
                self.insert_in_cavity(v, t, &mut Scratch::default())
            }
            RawLocation::OnEdge(e) => {
                let split = self.unconstrain_for_split(e);
                self.insert_in_cavity(v, e.tri(), &mut Scratch::default());
                if let Some((x, y, marker)) = split {
                    self.constrain_halves(x, v, y, marker);
                }
            }
            RawLocation::OnVertex(_) => unreachable!("handled above"),
            RawLocation::Empty => self.insert_into_chain(v),
        }
        self.note_hint(v);
        Ok(self.vid(v))
    }

    /// Adds vertex `v` to a mesh without triangles: to the chain while it
    /// stays collinear, else the first fan.
    fn insert_into_chain(&mut self, v: u32) {
        let p = self.pos(v);
        if self.chain.len() < 2 {
            // Two points are sorted along the line they define.
            self.chain.push(v);
            return;
        }
        let (a, b) = (self.pos(self.chain[0]), self.pos(self.chain[1]));
        if orient2d(a, b, p).is_collinear() {
            let at = self
                .chain
                .partition_point(|&c| compare_along_line(a, b, self.pos(c), p) == Ordering::Less);
            self.chain.insert(at, v);
        } else {
            let chain = std::mem::take(&mut self.chain);
            self.make_fan(&chain, v);
            // The only triangulation of these points.
            self.delaunay = true;
        }
    }
}

impl Mesh {
    /// Before a point is inserted on edge `e`: if the edge is a constraint,
    /// clears the flag on both sides (so the cavity may cross it) and returns
    /// its ends and boundary marker, for [`Mesh::constrain_halves`].
    pub(crate) fn unconstrain_for_split(&mut self, e: EdgeRef) -> Option<(u32, u32, i32)> {
        if !self.is_constraint_side(e) {
            return None;
        }
        let (x, y) = (self.org(e), self.dest(e));
        // The marker first: a cleared constraint that kept one would count
        // as a marker off the constraints.
        let marker = self
            .put_marker(crate::records::edge_key(x, y), None)
            .unwrap_or(0);
        self.set_constraint_flag(e, false);
        Some((x, y, marker))
    }

    /// After a point `v` was inserted on the constraint `x y`: its two halves
    /// become constraints with the segment's boundary marker.
    pub(crate) fn constrain_halves(&mut self, x: u32, v: u32, y: u32, marker: i32) {
        for (a, b) in [(x, v), (v, y)] {
            if let Some(e) = self.raw_find_edge(a, b) {
                self.set_constraint_flag(e, true);
            }
            if marker != 0 {
                self.put_marker(crate::records::edge_key(a, b), Some(marker));
            }
        }
    }
}
