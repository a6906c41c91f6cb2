//! The constrained Delaunay triangulation of a planar straight-line graph:
//! points, segments, holes and regions, as Triangle's `-p`.

use std::hash::BuildHasherDefault;

use petal_mesh::{Duplicate, IndexHasher, Location, Mesh, MeshError, TriangleId, VertexId};
use petal_predicates::DVec2;

use crate::UpdateError;

/// Maps keyed by vertex handles, with petal's cheap hasher.
type FastMap<K, V> = std::collections::HashMap<K, V, BuildHasherDefault<IndexHasher>>;

/// A segment between two input points, with its boundary marker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Segment {
    /// The index of its first point.
    pub a: usize,
    /// The index of its second point.
    pub b: usize,
    /// Its boundary marker (0: none).
    pub marker: i32,
}

/// A region seed: the triangles reachable from `point` without crossing a
/// segment get `attribute` and the area bound (used by refinement).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionSpec {
    /// A point inside the region.
    pub point: DVec2,
    /// The regional attribute.
    pub attribute: f64,
    /// The maximum triangle area in the region, if any.
    pub max_area: Option<f64>,
}

/// A planar straight-line graph.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pslg {
    /// How many points.
    pub points: Vec<DVec2>,
    /// The segments, as pairs of point indices.
    pub segments: Vec<Segment>,
    /// A point in each hole: the triangles around it, up to the segments,
    /// are eaten.
    pub holes: Vec<DVec2>,
    /// The regions.
    pub regions: Vec<RegionSpec>,
}

/// What to do when two segments cross.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Crossings {
    /// Refuse the graph with [`PslgError::SegmentsCross`].
    #[default]
    Refuse,
    /// Split both where they cross, as Triangle does, by snap rounding
    /// (the module docs of `crossing.rs`, and
    /// [`Update::insert_edge_splitting_crossings`](crate::Update::insert_edge_splitting_crossings)):
    /// a vertex at the double nearest the exact crossing, or the vertex
    /// already within the snap radius (2^-46 of the coordinates' magnitude)
    /// of it, with both segments re-routed through it. Segments through one
    /// exact point meet at one vertex; the number of new vertices is at
    /// most twice the number of segment pairs (plus 64), and a graph that
    /// would need more is refused with [`PslgError::TooManySplits`].
    Split,
}

/// Options of [`build_pslg`], named after Triangle's switches.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PslgOptions {
    /// `-c`: keep the whole convex hull (and close it with segments)
    /// instead of eating the triangles outside the segments.
    pub keep_convex_hull: bool,
    /// `-O`: ignore the holes.
    pub ignore_holes: bool,
    /// What to do where segments cross.
    pub crossings: Crossings,
}

/// The result of [`build_pslg`].
#[derive(Clone, Debug)]
pub struct PslgMesh {
    /// A constrained Delaunay mesh of the convex hull of the vertices; the
    /// triangles outside the domain are in [`Mesh::OUTSIDE_REGION`], those
    /// of region `i` of the input in region `i + 1`, the rest in region 0.
    pub mesh: Mesh,
    /// For every input point, its vertex (duplicates merged).
    pub input_vertex: Vec<VertexId>,
    /// Input points that repeat an earlier one.
    pub duplicates: Vec<Duplicate>,
    /// The constrained edges with their markers: every segment as the
    /// pieces it was split into (at vertices on it, and at crossings).
    pub segments: Vec<(VertexId, VertexId, i32)>,
    /// Segments skipped: degenerate (both ends one point) or repeated.
    pub merged_segments: usize,
    /// The vertices added where segments cross.
    pub steiner: Vec<VertexId>,
    /// The regions.
    pub regions: Vec<RegionSpec>,
}

/// Why a graph was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PslgError {
    /// The mesh refused a point.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// A segment names a point that does not exist.
    #[error("segment {index} names point {point}, but there are only {count} points")]
    BadSegment {
        /// The segment's index.
        index: usize,
        /// A point inside the region.
        point: usize,
        /// How many points there are.
        count: usize,
    },
    /// Two segments cross (with `Crossings::Refuse`).
    #[error("segment {segment} crosses segment {other}")]
    SegmentsCross {
        /// The segment's index in the input.
        segment: usize,
        /// The other segment's index.
        other: usize,
    },
    /// [`Crossings::Split`] reached its cap on new vertices (or eight times
    /// as many steps).
    #[error("splitting crossing segments did not settle within {limit} new vertices")]
    TooManySplits {
        /// The cap on new vertices.
        limit: usize,
    },
    /// Inserting a segment failed.
    #[error("segment {segment}: {source}")]
    Update {
        /// The segment's index in the input.
        segment: usize,
        /// What went wrong underneath.
        source: UpdateError,
    },
    /// The built mesh failed `build_pslg`'s own final check of its answer
    /// (the listed segments are exactly the mesh's constrained edges). Not
    /// reached on any input we know of; reported instead of a wrong mesh.
    #[error("internal error, reported instead of a wrong answer: {0}")]
    Internal(PslgInternal),
    /// Every point lies on one line: there is no triangle, so no segment
    /// can bound anything.
    #[error(
        "all {points} points are collinear, so there is no triangle for the segments to bound"
    )]
    /// Every point lies on one line.
    AllCollinear {
        /// How many points.
        points: usize,
    },
}

/// What `build_pslg`'s final check of its own answer found
/// ([`PslgError::Internal`]).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PslgInternal {
    /// A segment went in, but its edge is not a constraint.
    #[error("segment {a}-{b} went in but is not a constrained edge of the mesh")]
    NotConstrained {
        /// The index of its first point.
        a: VertexId,
        /// The index of its second point.
        b: VertexId,
    },
    /// The mesh's constrained edges are not the listed segments.
    #[error("the mesh has {constrained} constrained edges, but {listed} segments are listed")]
    CountMismatch {
        /// Constrained edges in the mesh.
        constrained: usize,
        /// Segments listed.
        listed: usize,
    },
    /// A segment is listed twice.
    #[error("segment {a}-{b} is listed twice")]
    ListedTwice {
        /// The index of its first point.
        a: VertexId,
        /// The index of its second point.
        b: VertexId,
    },
}

impl PslgError {
    /// The same error with segment and point numbers counted from `first`
    /// (a file's first index) instead of 0, for messages in the numbering
    /// the user wrote.
    pub fn numbered_from(self, first: usize) -> PslgError {
        match self {
            PslgError::BadSegment {
                index,
                point,
                count,
            } => PslgError::BadSegment {
                index: index + first,
                point: point + first,
                count,
            },
            PslgError::SegmentsCross { segment, other } => PslgError::SegmentsCross {
                segment: segment + first,
                other: other.saturating_add(first),
            },
            PslgError::Update { segment, source } => PslgError::Update {
                segment: segment + first,
                source,
            },
            other => other,
        }
    }
}

/// The order to insert the segments in (as a stack: the last one first),
/// given them in input order. The constrained Delaunay triangulation does
/// not depend on it, but the work does:
///
/// * Segments that come as chains (boundaries listed edge after edge, as
///   in most `.poly` files: nine in ten consecutive segments share an
///   endpoint) keep their order. Each insertion starts where the last one
///   ended, and the chain already in place keeps the next crossing short;
///   reordering a spiky polygon's edges made some cross 235 triangles
///   instead of at most 85.
/// * Scattered segments go along a Hilbert curve through their midpoints,
///   so each insertion walks triangles the last one left in cache (on 1e5
///   segments in a 1e6-point mesh, a third less time).
fn insertion_order(
    pslg: &Pslg,
    unique: Vec<(usize, VertexId, VertexId)>,
) -> Vec<(usize, VertexId, VertexId)> {
    let chained = unique
        .windows(2)
        .filter(|w| {
            [w[0].1, w[0].2]
                .iter()
                .any(|v| *v == w[1].1 || *v == w[1].2)
        })
        .count();
    if 10 * chained >= 9 * unique.len().saturating_sub(1) {
        // `unique` was gathered last segment first: popping it goes forwards.
        return unique;
    }
    let midpoints: Vec<DVec2> = unique
        .iter()
        .map(|&(i, _, _)| {
            let s = &pslg.segments[i];
            0.5 * pslg.points[s.a] + 0.5 * pslg.points[s.b]
        })
        .collect();
    petal_mesh::hilbert_order(&midpoints)
        .into_iter()
        .rev()
        .map(|j| unique[j as usize])
        .collect()
}

/// For each segment, whether it is the last in input order among the
/// segments with its two endpoints (either direction); segments from a
/// vertex to itself are marked false. Linear time: the segments are
/// bucketed by their smaller endpoint (a counting sort over the vertices),
/// and each bucket is compared within itself (sorted when it is large).
/// A hash set of a million pairs costs a cache miss per segment; this
/// reads and writes arrays in order, or nearly.
fn distinct_segments(
    segments: &[Segment],
    vertex_count: usize,
    endpoints: impl Fn(&Segment) -> (usize, usize),
) -> Vec<bool> {
    let keys: Vec<(u32, u32)> = segments
        .iter()
        .map(|s| {
            let (a, b) = endpoints(s);
            (a.min(b) as u32, a.max(b) as u32)
        })
        .collect();
    let buckets = keys
        .iter()
        .map(|k| k.0 as usize + 1)
        .max()
        .unwrap_or(0)
        .max(vertex_count);
    let mut start = vec![0u32; buckets + 1];
    for &(lo, _) in &keys {
        start[lo as usize + 1] += 1;
    }
    for v in 0..buckets {
        start[v + 1] += start[v];
    }
    // Each bucket lists its segments by decreasing index, so the first of
    // equal keys in a bucket is the last in input order.
    let mut fill = start.clone();
    let mut order = vec![0u32; keys.len()];
    for (i, &(lo, _)) in keys.iter().enumerate().rev() {
        order[fill[lo as usize] as usize] = i as u32;
        fill[lo as usize] += 1;
    }
    drop(fill);
    let mut keep = vec![false; keys.len()];
    for v in 0..buckets {
        let bucket = &mut order[start[v] as usize..start[v + 1] as usize];
        let sorted = bucket.len() > 8;
        if sorted {
            // Stable: equal partners keep decreasing index order.
            bucket.sort_by_key(|&i| keys[i as usize].1);
        }
        for p in 0..bucket.len() {
            let i = bucket[p] as usize;
            let (lo, hi) = keys[i];
            let repeated = if sorted {
                p > 0 && keys[bucket[p - 1] as usize].1 == hi
            } else {
                bucket[..p].iter().any(|&j| keys[j as usize].1 == hi)
            };
            keep[i] = lo != hi && !repeated;
        }
    }
    keep
}

/// The constrained Delaunay triangulation of `pslg`: the Delaunay
/// triangulation of its points, each segment inserted as a constraint
/// (cavities re-triangulated on both sides; points on a segment split it;
/// repeated and overlapping segments merge), then, unless
/// [`PslgOptions::keep_convex_hull`], the triangles reachable from the hull
/// without crossing a segment eaten, and those around each hole point;
/// regions flooded from their seeds.
///
/// ```
/// use petal_update::pslg::{build_pslg, Pslg, PslgOptions, Segment};
/// use petal_mesh::DVec2;
/// // A square with a square hole.
/// let mut g = Pslg::default();
/// for (x, y) in [(0., 0.), (4., 0.), (4., 4.), (0., 4.), (1., 1.), (3., 1.), (3., 3.), (1., 3.)] {
///     g.points.push(DVec2::new(x, y));
/// }
/// for k in 0..4 {
///     g.segments.push(Segment { a: k, b: (k + 1) % 4, marker: 1 });
///     g.segments.push(Segment { a: 4 + k, b: 4 + (k + 1) % 4, marker: 2 });
/// }
/// g.holes.push(DVec2::new(2.0, 2.0));
/// let built = build_pslg(&g, PslgOptions::default()).unwrap();
/// assert_eq!(built.mesh.domain_triangles().count(), 8);
/// assert!(built.mesh.check().is_ok());
/// ```
pub fn build_pslg(pslg: &Pslg, opts: PslgOptions) -> Result<PslgMesh, PslgError> {
    check_segment_ends(pslg)?;
    let built = Mesh::delaunay(&pslg.points)?;
    let mut mesh = built.mesh;
    if mesh.triangle_count() == 0 && !pslg.segments.is_empty() {
        return Err(PslgError::AllCollinear {
            points: pslg.points.len(),
        });
    }
    let (unique, merged) = unique_segments(pslg, &built.input_vertex);
    let work = insertion_order(pslg, unique);
    let mut inserted = insert_segments(&mut mesh, work, pslg.segments.len(), opts.crossings)?;
    let steiner = std::mem::take(&mut inserted.steiner);
    let mut segments = listed_segments(&mut mesh, pslg, inserted)?;
    if opts.keep_convex_hull {
        enclose_hull(&mut mesh, &mut segments)?;
    } else {
        eat_exterior(&mut mesh)?;
    }
    if !opts.ignore_holes {
        for &h in &pslg.holes {
            if let Some(t) = triangle_at(&mesh, h) {
                if mesh.triangle_region(t)? != Mesh::OUTSIDE_REGION {
                    mesh.flood_region(t, Mesh::OUTSIDE_REGION)?;
                }
            }
        }
    }
    for (i, r) in pslg.regions.iter().enumerate() {
        if let Some(t) = triangle_at(&mesh, r.point) {
            if mesh.triangle_region(t)? != Mesh::OUTSIDE_REGION {
                mesh.flood_region(t, i as u32 + 1)?;
            }
        }
    }
    // The last part of the promise: with each listed segment a constrained
    // edge, listed once, the counts agree exactly when the list is the set.
    if mesh.constrained_edge_count() != segments.len() {
        return Err(PslgError::Internal(PslgInternal::CountMismatch {
            constrained: mesh.constrained_edge_count(),
            listed: segments.len(),
        }));
    }
    Ok(PslgMesh {
        mesh,
        input_vertex: built.input_vertex,
        duplicates: built.duplicates,
        segments,
        merged_segments: merged,
        steiner,
        regions: pslg.regions.clone(),
    })
}

/// Every segment names two existing points.
fn check_segment_ends(pslg: &Pslg) -> Result<(), PslgError> {
    let n = pslg.points.len();
    for (index, s) in pslg.segments.iter().enumerate() {
        for point in [s.a, s.b] {
            if point >= n {
                return Err(PslgError::BadSegment {
                    index,
                    point,
                    count: n,
                });
            }
        }
    }
    Ok(())
}

/// The segments to insert, as (input index, from, to), each pair of
/// vertices once (its last occurrence, whose marker Triangle keeps) and no
/// loops; and how many were merged away.
fn unique_segments(
    pslg: &Pslg,
    input_vertex: &[VertexId],
) -> (Vec<(usize, VertexId, VertexId)>, usize) {
    let endpoints = |s: &Segment| (input_vertex[s.a], input_vertex[s.b]);
    let first_of_duplicates = distinct_segments(&pslg.segments, pslg.points.len(), |s| {
        let (a, b) = endpoints(s);
        (a.index(), b.index())
    });
    let mut merged = 0;
    let mut unique = Vec::with_capacity(pslg.segments.len());
    for (i, s) in pslg.segments.iter().enumerate().rev() {
        // Loops (a == b) are marked false too.
        if !first_of_duplicates[i] {
            merged += 1;
            continue;
        }
        let (a, b) = endpoints(s);
        unique.push((i, a, b));
    }
    (unique, merged)
}

/// What the insertion of the segments left for the final pass.
struct Inserted {
    /// The constrained pieces in the order they went in (spatially
    /// coherent), each with the input segment it came from.
    recorded: Vec<((VertexId, VertexId), usize)>,
    /// Which input segment each piece came from, when pieces can be shared
    /// or taken over (built only then: a map of a million pieces costs a
    /// cache miss per access).
    owner: Option<FastMap<(VertexId, VertexId), usize>>,
    /// Whether a split at a crossing took recorded pieces out again.
    split_any: bool,
    /// The vertices added at crossings.
    steiner: Vec<VertexId>,
}

fn owner_map(
    recorded: &[((VertexId, VertexId), usize)],
    capacity: usize,
) -> FastMap<(VertexId, VertexId), usize> {
    let mut map: FastMap<(VertexId, VertexId), usize> =
        FastMap::with_capacity_and_hasher(recorded.len().max(capacity), Default::default());
    map.extend(recorded.iter().copied());
    map
}

/// Inserts the work list of segments, splitting at crossings (snap
/// rounding, `crate::crossing`) or refusing them as `crossings` says.
fn insert_segments(
    mesh: &mut Mesh,
    mut work: Vec<(usize, VertexId, VertexId)>,
    input_segments: usize,
    crossings: Crossings,
) -> Result<Inserted, PslgError> {
    let segment_count = work.len();
    let mut out = Inserted {
        recorded: Vec::with_capacity(work.len()),
        owner: None,
        split_any: false,
        steiner: Vec::new(),
    };
    // Whether some segment went in as more than one piece.
    let mut multi_piece = false;
    let mut pieces: Vec<(VertexId, VertexId)> = Vec::new();
    // Only a guard: crossings snap (crate::crossing), so cascades die out.
    let budget = crate::crossing::Budget::new(input_segments, 0);
    let mut steps = 0usize;
    while let Some((i, a, b)) = work.pop() {
        steps += 1;
        pieces.clear();
        match crate::edge::insert_open_delaunay_pieces(mesh, a, b, &mut pieces) {
            Ok(()) => {
                multi_piece |= pieces.len() > 1;
                for &piece in &pieces {
                    if let Some(map) = out.owner.as_mut() {
                        map.insert(ordered(piece), i);
                    }
                    out.recorded.push((ordered(piece), i));
                }
            }
            Err(UpdateError::Mesh(MeshError::CrossesConstraint { a: cx, b: cy })) => {
                let map = out
                    .owner
                    .get_or_insert_with(|| owner_map(&out.recorded, segment_count));
                let other = map.get(&ordered((cx, cy))).copied().unwrap_or(usize::MAX);
                if crossings == Crossings::Refuse {
                    return Err(PslgError::SegmentsCross {
                        segment: other.min(i),
                        other: other.max(i),
                    });
                }
                if steps > budget.steps || out.steiner.len() > budget.vertices {
                    return Err(PslgError::TooManySplits {
                        limit: budget.vertices,
                    });
                }
                let c = crate::crossing::resolve(mesh, a, b, cx, cy)
                    .map_err(|source| PslgError::Update { segment: i, source })?;
                out.split_any = true;
                let v = c.vertex;
                if c.created {
                    out.steiner.push(v);
                }
                // Both segments through the new vertex: the taken-out
                // constraints first (their pieces were constraints already),
                // then this one.
                let mut halves = vec![(i, v, b), (i, a, v)];
                for (x, y, _) in c.deferred {
                    let owner_of = map.get(&ordered((x, y))).copied().unwrap_or(i);
                    halves.extend([(owner_of, v, y), (owner_of, x, v)]);
                }
                for ((x, y), placed) in c.placed {
                    let owner_of = map.get(&ordered((x, y))).copied().unwrap_or(i);
                    for piece in placed {
                        map.insert(ordered(piece), owner_of);
                        out.recorded.push((ordered(piece), owner_of));
                    }
                }
                work.extend(halves.into_iter().filter(|&(_, u, w)| u != w));
            }
            Err(source) => return Err(PslgError::Update { segment: i, source }),
        }
    }
    // Without crossings and with one piece per segment, every piece is a
    // distinct input segment (duplicates were merged): no map needed.
    if out.owner.is_none() && multi_piece {
        out.owner = Some(owner_map(&out.recorded, segment_count));
    }
    Ok(out)
}

/// The final pass: each recorded piece, in the order the pieces went in
/// (neighbouring pieces one after the other, their edges still in cache),
/// checked to be a constrained edge and given its segment's marker; a
/// piece a later segment took over is done at that segment's record.
/// Returns the list sorted, checked to name no piece twice.
fn listed_segments(
    mesh: &mut Mesh,
    pslg: &Pslg,
    inserted: Inserted,
) -> Result<Vec<(VertexId, VertexId, i32)>, PslgError> {
    let Inserted {
        recorded,
        mut owner,
        split_any,
        ..
    } = inserted;
    let mut segments = Vec::with_capacity(recorded.len());
    mesh.reserve_edge_markers(recorded.len());
    for (piece, i) in recorded {
        if let Some(map) = owner.as_mut() {
            if map.get(&piece) != Some(&i) {
                continue;
            }
            map.remove(&piece);
        }
        let (a, b) = piece;
        // Without splits this checks a promise: later segments can only
        // refuse to cross a piece or run along it. A split takes pieces
        // out, and those are not listed.
        let constrained = match mesh.find_edge(a, b)? {
            Some(e) => mesh.is_constrained(e)?,
            None => false,
        };
        if !constrained {
            if split_any {
                continue;
            }
            return Err(PslgError::Internal(PslgInternal::NotConstrained { a, b }));
        }
        let marker = pslg.segments[i].marker;
        if marker != 0 {
            mesh.set_edge_marker(a, b, marker)?;
        }
        segments.push((a, b, marker));
    }
    segments.sort_unstable_by_key(|&(a, b, _)| (a.index(), b.index()));
    verify_distinct(&segments)?;
    Ok(segments)
}

/// `-c`: the hull edges become segments (marker 1 where they had none).
fn enclose_hull(
    mesh: &mut Mesh,
    segments: &mut Vec<(VertexId, VertexId, i32)>,
) -> Result<(), PslgError> {
    let hull = mesh.hull();
    for k in 0..hull.len() {
        let (a, b) = (hull[k], hull[(k + 1) % hull.len()]);
        if let Some(e) = mesh.find_edge(a, b)? {
            if !mesh.is_constrained(e)? {
                mesh.set_constrained(a, b, true)?;
                if mesh.edge_marker(a, b)? == 0 {
                    mesh.set_edge_marker(a, b, 1)?;
                }
                segments.push((a, b, 1));
            }
        }
    }
    Ok(())
}

/// Without `-c`: the triangles outside the segments, reached from every
/// hull edge that is not a segment, leave the domain (they stay in the
/// mesh, which still covers its hull).
fn eat_exterior(mesh: &mut Mesh) -> Result<(), PslgError> {
    let hull = mesh.hull();
    for k in 0..hull.len() {
        let (a, b) = (hull[k], hull[(k + 1) % hull.len()]);
        if let Some(e) = mesh.find_edge(a, b)? {
            let t = e.triangle();
            if !mesh.is_constrained(e)? && mesh.triangle_region(t)? != Mesh::OUTSIDE_REGION {
                mesh.flood_region(t, Mesh::OUTSIDE_REGION)?;
            }
        }
    }
    mesh.set_exterior_region(Mesh::OUTSIDE_REGION);
    Ok(())
}

/// Part of the promise of [`PslgMesh::segments`], before the convex hull
/// is added: no segment (sorted, ends in slot order) is listed twice. With
/// each listed one checked to be a constrained edge and the count checked
/// at the end, the list is exactly the mesh's set of constrained edges.
fn verify_distinct(segments: &[(VertexId, VertexId, i32)]) -> Result<(), PslgError> {
    if let Some(w) = segments
        .windows(2)
        .find(|w| (w[0].0, w[0].1) == (w[1].0, w[1].1))
    {
        return Err(PslgError::Internal(PslgInternal::ListedTwice {
            a: w[0].0,
            b: w[0].1,
        }));
    }
    Ok(())
}

fn ordered((a, b): (VertexId, VertexId)) -> (VertexId, VertexId) {
    (a.min(b), a.max(b))
}

/// The triangle a seed point names: the one containing it (a side of the
/// edge, or any triangle at the vertex, it lies on).
fn triangle_at(mesh: &Mesh, p: DVec2) -> Option<TriangleId> {
    match mesh.locate(p) {
        Location::InTriangle(t) => Some(t),
        Location::OnEdge(e) => Some(e.triangle()),
        Location::OnVertex(v) => mesh.incident_triangles(v).ok()?.first().copied(),
        Location::OutsideHull(_) | Location::NoTriangles => None,
    }
}

#[cfg(test)]
mod tests {
    use super::{distinct_segments, Segment};

    /// Against the definition, on random segments over few vertices (many
    /// repeats, both directions, loops) and a hub with big buckets.
    #[test]
    fn distinct_segments_keeps_the_last_of_each_pair() {
        let mut r = 7u64;
        let mut next = |m: u64| {
            r ^= r << 13;
            r ^= r >> 7;
            r ^= r << 17;
            (r % m) as usize
        };
        for (vertices, count, hub) in [(5, 40, false), (30, 200, false), (200, 600, true)] {
            let segments: Vec<Segment> = (0..count)
                .map(|_| {
                    let a = if hub && next(2) == 0 {
                        0
                    } else {
                        next(vertices)
                    };
                    Segment {
                        a,
                        b: next(vertices),
                        marker: 0,
                    }
                })
                .collect();
            let keep = distinct_segments(&segments, vertices as usize, |s| (s.a, s.b));
            for (i, s) in segments.iter().enumerate() {
                let key = (s.a.min(s.b), s.a.max(s.b));
                let later = segments[i + 1..]
                    .iter()
                    .any(|t| (t.a.min(t.b), t.a.max(t.b)) == key);
                assert_eq!(keep[i], s.a != s.b && !later, "segment {i} {key:?}");
            }
        }
    }
}
