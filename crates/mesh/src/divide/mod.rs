//! Large Delaunay constructions in strips: the points are cut into vertical
//! strips at lexicographic order statistics of a regular sample (classified
//! in parallel), each strip is triangulated by the
//! incremental builder (in parallel, with the `parallel` feature), and
//! neighbouring strips are zipped together by the merge step of Guibas and
//! Stolfi's divide and conquer.
//!
//! Why strips and not a full divide and conquer: the incremental builder is
//! already fast on its own, and a merge is cheap (its work is the seam, about
//! the square root of the strip's size for spread-out points), so a few
//! strips give the parallel speed-up with no change to how small inputs are
//! built. The number of strips depends only on the number of points, never on
//! the number of threads, so a build gives the same mesh on every machine.
//!
//! The merge works on the ghost triangles directly: the hull of each strip
//! is a ring of ghosts, an edge the merge deletes is flipped into that ring
//! (so a strip's boundary may pass along an edge twice, once on each side),
//! and each triangle of the seam is a ghost that takes the other strip's
//! vertex in place of the infinite one.

use std::cmp::Ordering;
use std::sync::atomic::{AtomicU32, Ordering::Relaxed};

use petal_predicates::DVec2;

use crate::delaunay::{Built, Numbering};
use crate::handles::{GHOST, NONE};
use crate::mesh::Mesh;
use crate::records::{Tri, Vertex};
use crate::sort::brio_order;

mod merge;

/// Strips hold at least this many points.
const MIN_STRIP: usize = 1 << 15;
/// At most `2^MAX_DEPTH` strips: enough to keep 8 threads busy, few enough
/// that strips stay wide.
const MAX_DEPTH: u32 = 3;

/// How many times to halve `n` points: by size alone, so that the result
/// does not depend on the machine.
pub(crate) fn strip_depth(n: usize) -> u32 {
    let mut depth = 0;
    while depth < MAX_DEPTH && (n >> (depth + 1)) >= MIN_STRIP {
        depth += 1;
    }
    depth
}

fn lexicographic(a: DVec2, b: DVec2) -> Ordering {
    a.x.partial_cmp(&b.x)
        .unwrap_or(Ordering::Equal)
        .then(a.y.partial_cmp(&b.y).unwrap_or(Ordering::Equal))
}

/// Splitters come from a regular sample of this many points per strip: the
/// strips then hold equal shares of the points to within a few percent.
const SAMPLE_PER_STRIP: usize = 1024;

/// Points classified per parallel job.
const CHUNK: usize = 1 << 16;

/// One strip, triangulated on its own: `order[j]` is the input index of its
/// internal vertex `j`.
struct Strip {
    /// Its triangle arena (its vertices are not kept: the assembly takes
    /// the points from the input and the triangles from `tri_of_vertex`).
    tris: Vec<Tri>,
    free_tris: Vec<u32>,
    live_tris: usize,
    hull_len: usize,
    order: Vec<u32>,
    same_as: Vec<u32>,
    /// Its lexicographically smallest and largest vertices (internal).
    min: u32,
    max: u32,
    /// A triangle of each internal vertex, compact for the assembly's
    /// gather.
    tri_of_vertex: Vec<u32>,
}

/// [`Mesh::delaunay`] for inputs large enough to cut into strips (already
/// checked); `None` when the input is too small, or when a strip is
/// degenerate (all its points on a line), for the plain incremental build.
pub(crate) fn delaunay_in_strips(points: &[DVec2]) -> Option<Built> {
    delaunay_in_depth(points, strip_depth(points.len()))
}

pub(crate) fn delaunay_in_depth(points: &[DVec2], depth: u32) -> Option<Built> {
    if depth == 0 {
        return None;
    }
    let (members, bounds) = split_into_strips(points, 1 << depth);
    let pieces: Vec<&[u32]> = bounds.windows(2).map(|w| &members[w[0]..w[1]]).collect();
    let strips = build_strips(points, pieces)?;
    drop(members);

    // The internal numbering puts the strips side by side; the mesh is
    // assembled directly in the final numbering.
    let mut order = Vec::with_capacity(points.len());
    let mut same_as = Vec::with_capacity(points.len());
    let mut offsets = Vec::with_capacity(strips.len());
    let mut tri_total = 0;
    for strip in &strips {
        let vo = order.len() as u32;
        offsets.push((vo, tri_total as u32));
        tri_total += strip.tris.len();
        order.extend_from_slice(&strip.order);
        same_as.extend(strip.same_as.iter().map(|&j| j + vo));
    }
    let numbering = Numbering::new(&order, &same_as);
    let new_index = &numbering.new_index;
    let mut mesh = Mesh::new();
    for (strip, &(_, to)) in strips.iter().zip(&offsets) {
        mesh.free_tris
            .unjournaled()
            .extend(strip.free_tris.iter().map(|&t| t + to));
        mesh.live_tris += strip.live_tris;
        mesh.hull_len += strip.hull_len;
    }
    mesh.live_verts = numbering.kept;
    place_vertices(&mut mesh, points, &strips, &offsets, &order, &numbering);
    // Neighbours zip pairwise, then pairs of pairs, and so on. A group is
    // its smallest and largest vertices (those of its first and last strip).
    let groups: Vec<(u32, u32)> = strips
        .iter()
        .zip(&offsets)
        .map(|(strip, &(vo, _))| {
            let final_of = |j: u32| new_index[(vo + j) as usize];
            (final_of(strip.min), final_of(strip.max))
        })
        .collect();
    // The triangles strip by strip, each strip freed once copied, so that
    // the build never holds two copies of the whole arena.
    // Each merge adds two ghosts.
    mesh.tris
        .unjournaled()
        .reserve_exact(tri_total + 2 * strips.len());
    for (strip, &(vo, to)) in strips.into_iter().zip(&offsets) {
        let map = |tri: &Tri| {
            if !tri.is_live() {
                return *tri;
            }
            Tri {
                v: tri.v.map(|x| {
                    if x == GHOST {
                        GHOST
                    } else {
                        new_index[(x + vo) as usize]
                    }
                }),
                n: tri.n.map(|r| r.shifted(to)),
                ..*tri
            }
        };
        extend_mapped(mesh.tris.unjournaled(), &strip.tris, map);
    }
    let ghost = zip_groups(&mut mesh, groups)?;
    mesh.ghost_tri = ghost;
    mesh.walk_hint.set(ghost);
    Some(mesh.built(&numbering, &same_as))
}

/// The vertex arena in the final numbering: each strip scatters a triangle
/// of each of its kept vertices (and, with repeats, the input point it is)
/// to the vertex's final index.
fn place_vertices(
    mesh: &mut Mesh,
    points: &[DVec2],
    strips: &[Strip],
    offsets: &[(u32, u32)],
    order: &[u32],
    numbering: &Numbering,
) {
    let new_index = &numbering.new_index;
    // Disjoint writes, so relaxed atomics make them safe in parallel.
    let repeats = numbering.has_repeats();
    let tri_of_final: Vec<AtomicU32> = (0..numbering.kept).map(|_| AtomicU32::new(NONE)).collect();
    let input_of_final: Vec<AtomicU32> = if repeats {
        (0..numbering.kept).map(|_| AtomicU32::new(NONE)).collect()
    } else {
        Vec::new()
    };
    let jobs: Vec<(&Strip, u32, u32)> = strips
        .iter()
        .zip(offsets)
        .map(|(strip, &(vo, to))| (strip, vo, to))
        .collect();
    for_each_job(jobs, |(strip, vo, to)| {
        for (j, &t) in strip.tri_of_vertex.iter().enumerate() {
            let g = vo as usize + j;
            let f = new_index[g];
            if f != NONE {
                tri_of_final[f as usize].store(t + to, Relaxed);
                if repeats {
                    input_of_final[f as usize].store(order[g], Relaxed);
                }
            }
        }
    });
    collect_indexed(numbering.kept, mesh.verts.unjournaled(), |f| {
        // Without repeats final vertex f is input point f.
        let input = if repeats {
            input_of_final[f].load(Relaxed) as usize
        } else {
            f
        };
        Vertex {
            pos: points[input],
            tri: tri_of_final[f].load(Relaxed),
            generation: 0,
            marker: 0,
        }
    });
}

/// Zips neighbouring groups of strips pairwise, then pairs of pairs, and so
/// on, to one mesh; returns a ghost of it. A group is its smallest and
/// largest vertices (those of its first and last strip).
fn zip_groups(mesh: &mut Mesh, mut groups: Vec<(u32, u32)>) -> Option<u32> {
    let mut ghost = NONE;
    while groups.len() > 1 {
        groups = groups
            .chunks(2)
            .map(|pair| match *pair {
                [(first, left_max), (right_min, last)] => {
                    ghost = mesh.merge_separated(left_max, right_min)?;
                    Some((first, last))
                }
                [alone] => Some(alone),
                _ => None,
            })
            .collect::<Option<_>>()?;
    }
    Some(ghost)
}

/// Cuts the points into at most `strips` vertical strips, left to right:
/// the input indices of each strip, in input order, as `members[bounds[k]..
/// bounds[k + 1]]`, with no strip empty.
///
/// The cuts are lexicographic order statistics of a regular sample (so they
/// depend on the input alone, never on the threads), and a point equal to a
/// cut goes to its left: repeated points stay in one strip, and every point
/// of a strip is lexicographically smaller than every point right of it.
fn split_into_strips(points: &[DVec2], strips: usize) -> (Vec<u32>, Vec<usize>) {
    let cuts = sample_cuts(points, strips);
    let strips = cuts.len() + 1;
    // Counting the cuts below p, without branches: a binary search would
    // mispredict on nearly every point.
    let strip_of = |p: DVec2| {
        cuts.iter()
            .map(|c| usize::from((c.x < p.x) | ((c.x == p.x) & (c.y < p.y))))
            .sum::<usize>()
    };
    // Pass one: each chunk labels its points and counts them per strip.
    let mut label = vec![0u8; points.len()];
    let chunks = points.len().div_ceil(CHUNK);
    let mut counts = vec![0usize; chunks * strips];
    let jobs: Vec<_> = points
        .chunks(CHUNK)
        .zip(label.chunks_mut(CHUNK))
        .zip(counts.chunks_mut(strips))
        .collect();
    for_each_job(jobs, |((chunk, labels), count)| {
        for (&p, l) in chunk.iter().zip(labels) {
            let k = strip_of(p);
            *l = k as u8;
            count[k] += 1;
        }
    });
    // Pass two: each chunk writes its points into its own stretch of each
    // strip, so the strips keep input order.
    let mut bounds = vec![0usize; strips + 1];
    for k in 0..strips {
        let total: usize = (0..chunks).map(|c| counts[c * strips + k]).sum();
        bounds[k + 1] = bounds[k] + total;
    }
    let mut members = vec![0u32; points.len()];
    let mut per_chunk: Vec<Vec<&mut [u32]>> =
        (0..chunks).map(|_| Vec::with_capacity(strips)).collect();
    let mut rest: &mut [u32] = &mut members;
    for k in 0..strips {
        for (c, slots) in per_chunk.iter_mut().enumerate() {
            let (mine, tail) = std::mem::take(&mut rest).split_at_mut(counts[c * strips + k]);
            slots.push(mine);
            rest = tail;
        }
    }
    let jobs: Vec<_> = label.chunks(CHUNK).zip(per_chunk).enumerate().collect();
    for_each_job(jobs, |(c, (labels, mut slots))| {
        let mut next = vec![0usize; slots.len()];
        for (i, &l) in labels.iter().enumerate() {
            let k = l as usize;
            slots[k][next[k]] = (c * CHUNK + i) as u32;
            next[k] += 1;
        }
    });
    bounds.dedup();
    (members, bounds)
}

/// Up to `strips - 1` distinct cuts, increasing: evenly spaced order
/// statistics of a regular sample of the points.
fn sample_cuts(points: &[DVec2], strips: usize) -> Vec<DVec2> {
    let n = points.len();
    let m = (SAMPLE_PER_STRIP * strips).min(n);
    let mut sample: Vec<DVec2> = (0..m).map(|i| points[i * n / m]).collect();
    sample.sort_unstable_by(|&a, &b| lexicographic(a, b));
    let mut cuts: Vec<DVec2> = (1..strips).map(|j| sample[j * m / strips]).collect();
    // Repeated cuts would make empty strips (dropped by the caller too).
    cuts.dedup();
    cuts
}

#[cfg(feature = "parallel")]
fn build_strips(points: &[DVec2], pieces: Vec<&[u32]>) -> Option<Vec<Strip>> {
    use rayon::prelude::*;
    pieces
        .into_par_iter()
        .map(|piece| build_strip(points, piece))
        .collect()
}

#[cfg(not(feature = "parallel"))]
fn build_strips(points: &[DVec2], pieces: Vec<&[u32]>) -> Option<Vec<Strip>> {
    pieces
        .into_iter()
        .map(|piece| build_strip(points, piece))
        .collect()
}

/// Appends `f` of each item of `items` to `out`, computed in parallel.
#[cfg(feature = "parallel")]
fn extend_mapped<T: Sync, U: Send>(
    out: &mut Vec<U>,
    items: &[T],
    f: impl Fn(&T) -> U + Sync + Send,
) {
    use rayon::prelude::*;
    out.par_extend(items.par_iter().with_min_len(1 << 12).map(f));
}

#[cfg(not(feature = "parallel"))]
fn extend_mapped<T, U>(out: &mut Vec<U>, items: &[T], f: impl Fn(&T) -> U) {
    out.extend(items.iter().map(f));
}

/// Runs `f` on each job, in parallel.
#[cfg(feature = "parallel")]
fn for_each_job<T: Send>(jobs: Vec<T>, f: impl Fn(T) + Sync + Send) {
    use rayon::prelude::*;
    jobs.into_par_iter().for_each(f);
}

#[cfg(not(feature = "parallel"))]
fn for_each_job<T>(jobs: Vec<T>, f: impl Fn(T)) {
    jobs.into_iter().for_each(f);
}

/// Sets `out` to `f(0), f(1), ..., f(len - 1)`, computed in parallel.
#[cfg(feature = "parallel")]
fn collect_indexed<T: Send>(len: usize, out: &mut Vec<T>, f: impl Fn(usize) -> T + Sync + Send) {
    use rayon::prelude::*;
    (0..len)
        .into_par_iter()
        .with_min_len(1 << 12)
        .map(f)
        .collect_into_vec(out);
}

#[cfg(not(feature = "parallel"))]
fn collect_indexed<T>(len: usize, out: &mut Vec<T>, f: impl Fn(usize) -> T) {
    out.clear();
    out.extend((0..len).map(f));
}

/// The incremental build of one strip; `None` if it has no triangles.
fn build_strip(points: &[DVec2], piece: &[u32]) -> Option<Strip> {
    let local: Vec<DVec2> = piece.iter().map(|&i| points[i as usize]).collect();
    let local_order = brio_order(&local);
    let (mesh, same_as) = Mesh::incremental(&local, &local_order);
    if mesh.ghost_tri == NONE {
        return None;
    }
    let by_position = |&a: &u32, &b: &u32| lexicographic(mesh.pos(a), mesh.pos(b));
    let kept = || (0..same_as.len() as u32).filter(|&j| same_as[j as usize] == j);
    let min = kept().min_by(by_position).expect("a strip has points");
    let max = kept().max_by(by_position).expect("a strip has points");
    let order = local_order.iter().map(|&j| piece[j as usize]).collect();
    let tri_of_vertex = mesh.verts.iter().map(|v| v.tri).collect();
    Some(Strip {
        tris: mesh.tris.into_vec(),
        free_tris: mesh.free_tris.into_vec(),
        live_tris: mesh.live_tris,
        hull_len: mesh.hull_len,
        order,
        same_as,
        min,
        max,
        tri_of_vertex,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sort::SplitMix;

    /// The build in `2^depth` strips, checked; `None` if a strip has no
    /// triangles.
    fn by_strips(points: &[DVec2], depth: u32) -> Option<Built> {
        let built = delaunay_in_depth(points, depth)?;
        let report = built.mesh.check();
        assert!(report.is_ok(), "depth {depth}: {report:?}");
        Some(built)
    }

    fn sequential(points: &[DVec2]) -> Built {
        let order = brio_order(points);
        let (mesh, same_as) = Mesh::incremental(points, &order);
        mesh.finish(&order, &same_as)
    }

    fn random(n: usize, seed: u64) -> Vec<DVec2> {
        let mut rng = SplitMix(seed);
        let mut unit = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        (0..n).map(|_| DVec2::new(unit(), unit())).collect()
    }

    /// Checks the contract of `split_into_strips` and returns the strips.
    fn checked_split(points: &[DVec2], strips: usize) -> Vec<Vec<u32>> {
        let (members, bounds) = split_into_strips(points, strips);
        assert_eq!(bounds[0], 0);
        assert_eq!(*bounds.last().unwrap(), points.len());
        let parts: Vec<Vec<u32>> = bounds
            .windows(2)
            .map(|w| members[w[0]..w[1]].to_vec())
            .collect();
        assert!(parts.len() <= strips && parts.iter().all(|p| !p.is_empty()));
        let mut seen = vec![false; points.len()];
        for part in &parts {
            assert!(part.windows(2).all(|w| w[0] < w[1]), "input order kept");
            for &i in part {
                assert!(!std::mem::replace(&mut seen[i as usize], true));
            }
        }
        for w in parts.windows(2) {
            let left_max = w[0]
                .iter()
                .map(|&i| points[i as usize])
                .max_by(|&a, &b| lexicographic(a, b));
            let right_min = w[1]
                .iter()
                .map(|&i| points[i as usize])
                .min_by(|&a, &b| lexicographic(a, b));
            assert_eq!(
                lexicographic(left_max.unwrap(), right_min.unwrap()),
                Ordering::Less
            );
        }
        parts
    }

    #[test]
    fn strips_partition_the_points_in_order() {
        let points = random(50_000, 3);
        let parts = checked_split(&points, 8);
        assert_eq!(parts.len(), 8);
        // Within a few percent of equal shares.
        assert!(
            parts
                .iter()
                .all(|p| p.len().abs_diff(50_000 / 8) < 50_000 / 40),
            "{:?}",
            parts.iter().map(Vec::len).collect::<Vec<_>>()
        );
        // Columns of repeated x and repeated points: equal points never part.
        let column: Vec<DVec2> = (0..40_000)
            .map(|i| DVec2::new((i % 7) as f64, (i % 3) as f64))
            .collect();
        let parts = checked_split(&column, 8);
        assert!(parts.len() <= 8);
        let same: Vec<DVec2> = vec![DVec2::new(1.0, 2.0); 5000];
        assert_eq!(checked_split(&same, 8).len(), 1);
    }

    #[test]
    fn depth_depends_on_size_only() {
        assert_eq!(strip_depth(1000), 0);
        assert_eq!(strip_depth(MIN_STRIP * 2), 1);
        assert_eq!(strip_depth(MIN_STRIP * 4 + 1), 2);
        assert_eq!(strip_depth(usize::MAX / 2), MAX_DEPTH);
    }

    #[test]
    fn random_points_give_the_unique_delaunay_triangulation() {
        let small = (0..300).map(|seed| (8 + (seed as usize * 37) % 300, 100 + seed));
        for (n, seed) in [(6, 1), (20, 2), (100, 3), (1000, 4), (5000, 5)]
            .into_iter()
            .chain(small)
        {
            let points = random(n, seed);
            let expected = sequential(&points).mesh.canonical_text();
            for depth in 1..=3 {
                if n >> depth < 3 {
                    continue;
                }
                if let Some(built) = delaunay_in_depth(&points, depth) {
                    assert!(built.mesh.check().is_ok());
                    assert_eq!(built.mesh.canonical_text(), expected, "n {n} depth {depth}");
                }
            }
        }
    }

    #[test]
    fn grids_with_collinear_and_cocircular_points() {
        for side in [3usize, 4, 7, 16, 33] {
            let points: Vec<DVec2> = (0..side * side)
                .map(|i| DVec2::new((i % side) as f64, (i / side) as f64))
                .collect();
            for depth in 1..=3 {
                if let Some(built) = delaunay_in_depth(&points, depth) {
                    let report = built.mesh.check();
                    assert!(report.is_ok(), "side {side} depth {depth}: {report:?}");
                    assert_eq!(built.mesh.triangle_count(), 2 * (side - 1) * (side - 1));
                }
            }
        }
    }

    #[test]
    fn columns_sharing_x_across_the_cut_and_duplicates() {
        // Few distinct x values: cuts fall inside a column.
        let mut rng = SplitMix(9);
        let mut points: Vec<DVec2> = (0..3000)
            .map(|_| {
                let x = (rng.next_u64() % 5) as f64;
                let y = (rng.next_u64() % 1000) as f64 / 7.0;
                DVec2::new(x, y)
            })
            .collect();
        points.extend_from_within(0..200);
        for depth in 1..=3 {
            // Eight strips of this input are single columns.
            let Some(built) = by_strips(&points, depth) else {
                assert_eq!(depth, 3);
                continue;
            };
            let seq = sequential(&points);
            assert_eq!(built.mesh.vertex_count(), seq.mesh.vertex_count());
            assert_eq!(built.mesh.triangle_count(), seq.mesh.triangle_count());
            assert_eq!(built.duplicates.len(), seq.duplicates.len());
            for (i, &v) in built.input_vertex.iter().enumerate() {
                assert_eq!(built.mesh.position(v).unwrap(), points[i]);
            }
        }
    }

    #[test]
    fn points_on_a_circle_and_clusters() {
        let circle: Vec<DVec2> = (0..2000)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 2000.0;
                DVec2::new(a.cos(), a.sin())
            })
            .collect();
        let mut clusters = random(3000, 11);
        for p in clusters.iter_mut() {
            *p = (*p * 8.0).floor() + *p * 1e-6;
        }
        let mut rng = SplitMix(12);
        let tiny: Vec<DVec2> = (0..3000)
            .map(|_| {
                let c = DVec2::new((rng.next_u64() % 4) as f64, (rng.next_u64() % 4) as f64);
                c + DVec2::new(rng.next_u64() as f64, rng.next_u64() as f64) * 1e-30
            })
            .collect();
        for points in [circle, clusters, tiny] {
            for depth in 1..=3 {
                let built = by_strips(&points, depth).expect("strips have triangles");
                assert_eq!(
                    built.mesh.triangle_count(),
                    sequential(&points).mesh.triangle_count()
                );
            }
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]

        /// Small integer coordinates: repeats, collinear runs, cocircular
        /// quadruples and shared x across cuts everywhere. Whenever the strips
        /// have triangles, the merged mesh passes its check and has the
        /// vertices, triangles and repeats of the plain build.
        #[test]
        fn integer_points_in_strips(
            coords in proptest::collection::vec((0i32..12, 0i32..12), 48..300),
            depth in 1u32..=3,
            scale in proptest::prop_oneof![proptest::strategy::Just(1.0), proptest::strategy::Just(1e-30), proptest::strategy::Just(1e30)],
        ) {
            let points: Vec<DVec2> = coords
                .iter()
                .map(|&(x, y)| DVec2::new(f64::from(x), f64::from(y)) * scale)
                .collect();
            if let Some(built) = by_strips(&points, depth) {
                let seq = sequential(&points);
                proptest::prop_assert_eq!(built.mesh.vertex_count(), seq.mesh.vertex_count());
                proptest::prop_assert_eq!(built.mesh.triangle_count(), seq.mesh.triangle_count());
                proptest::prop_assert_eq!(&built.duplicates, &seq.duplicates);
                proptest::prop_assert_eq!(&built.input_vertex, &seq.input_vertex);
            }
        }
    }

    #[test]
    fn degenerate_strips_fall_back() {
        // The left half is a vertical line: no triangles there.
        let mut points: Vec<DVec2> = (0..101).map(|i| DVec2::new(0.0, i as f64)).collect();
        points.extend(random(100, 3).into_iter().map(|p| p + DVec2::new(1.0, 0.0)));
        assert!(delaunay_in_depth(&points, 1).is_none());
        let same: Vec<DVec2> = vec![DVec2::new(1.0, 2.0); 50];
        assert!(delaunay_in_depth(&same, 1).is_none());
    }
}
