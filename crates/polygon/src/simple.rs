//! Is a polygon simple? The Shamos–Hoey sweep, on exact predicates.
//!
//! A vertical line sweeps the vertices in lexicographic order (x, then y:
//! the same as a sweep line turned by an infinitesimal angle, so vertical
//! edges need no special case). The edges it cuts are kept in a balanced
//! tree ordered from bottom to top (`sweep.rs`); an edge is compared only with its
//! neighbours when it enters, and its two neighbours with each other when it
//! leaves. Until the first intersection is passed the edges in the tree do
//! not cross, so their order is well defined, and the leftmost improper
//! contact is always between two edges that were neighbours at some event:
//! the sweep finds one if there is any, in O(n log n).

use std::cmp::Ordering;

use petal_predicates::{orient2d, segment_relation, DVec2, Orientation, SegmentRelation};

use crate::sweep::SweepSet;
use crate::PolygonError;

/// A coordinate as a key whose unsigned order is the coordinate's order,
/// with -0.0 the same key as +0.0 (as `==` and [`lex`] have it). Finite
/// coordinates only.
#[inline]
fn order_key(x: f64) -> u64 {
    let b = (x + 0.0).to_bits();
    if b >> 63 == 1 {
        !b
    } else {
        b | 1 << 63
    }
}

/// The vertex indices in lexicographic order of their points (ties by
/// index), sorted on integer keys rather than through the points: by x
/// alone (16-byte items sort faster than 24-byte ones), then each run of
/// equal x by y.
pub(crate) fn lexicographic_order(points: &[DVec2]) -> Vec<usize> {
    let mut keys: Vec<(u64, u32)> = points
        .iter()
        .enumerate()
        .map(|(i, p)| (order_key(p.x), i as u32))
        .collect();
    keys.sort_unstable();
    let mut run = 0;
    while run < keys.len() {
        let x = keys[run].0;
        let mut end = run + 1;
        while end < keys.len() && keys[end].0 == x {
            end += 1;
        }
        if end - run > 1 {
            keys[run..end].sort_unstable_by_key(|&(_, i)| (order_key(points[i as usize].y), i));
        }
        run = end;
    }
    keys.into_iter().map(|(_, i)| i as usize).collect()
}

/// Lexicographic order (x, then y) that agrees with `==`: -0.0 and +0.0 are
/// the same coordinate (`total_cmp` would put -0.0 first, and a sweep that
/// orders by one rule and matches by the other breaks). Coordinates are
/// checked finite before any sweep.
pub(crate) fn lex(a: DVec2, b: DVec2) -> Ordering {
    petal_predicates::lexicographic(a, b)
}

/// An edge in the sweep's tree: `left` is its lexicographically smaller end.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Active {
    pub(crate) left: DVec2,
    pub(crate) right: DVec2,
    pub(crate) edge: usize,
}

impl Active {
    /// The edge from `a` to `b`, numbered `edge`, either way round.
    pub(crate) fn new(a: DVec2, b: DVec2, edge: usize) -> Active {
        match lex(a, b) {
            Ordering::Greater => Active {
                left: b,
                right: a,
                edge,
            },
            _ => Active {
                left: a,
                right: b,
                edge,
            },
        }
    }
}

impl PartialEq for Active {
    fn eq(&self, other: &Self) -> bool {
        self.edge == other.edge
    }
}
impl Eq for Active {}

impl PartialOrd for Active {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Active {
    /// Bottom to top along the sweep line, for edges that do not cross: the
    /// edge that entered later is above the other when its left end (or, if
    /// that lies on the other's line, its right end) is left of the other's
    /// direction. Contacts make ties, broken by edge number; the sweep
    /// reports such a pair before the order could matter.
    fn cmp(&self, other: &Self) -> Ordering {
        if self.edge == other.edge {
            return Ordering::Equal;
        }
        let (first, second, flipped) = match lex(self.left, other.left) {
            Ordering::Greater => (other, self, true),
            _ => (self, other, false),
        };
        let mut side = orient2d(first.left, first.right, second.left);
        if side == Orientation::Collinear {
            side = orient2d(first.left, first.right, second.right);
        }
        let order = match side {
            Orientation::CounterClockwise => Ordering::Less,
            Orientation::Clockwise => Ordering::Greater,
            Orientation::Collinear => first.edge.cmp(&second.edge),
        };
        if flipped {
            order.reverse()
        } else {
            order
        }
    }
}

/// Checks that the closed polygon `points` (edge `k` from vertex `k` to
/// vertex `k + 1`) is simple: no vertex repeats, and two edges meet only
/// when they are consecutive, at their shared vertex. Exact, O(n log n).
///
/// # Errors
/// [`PolygonError::TooFewVertices`], [`PolygonError::BadPoint`],
/// [`PolygonError::RepeatedVertex`] (two vertices at the same point, which
/// pinches the polygon), [`PolygonError::SelfIntersecting`] (two edges that
/// cross, touch or overlap).
///
/// ```
/// use petal_polygon::{check_simple, PolygonError, DVec2};
/// let square = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)].map(|(x, y)| DVec2::new(x, y));
/// assert!(check_simple(&square).is_ok());
/// let bowtie = [(0., 0.), (1., 1.), (1., 0.), (0., 1.)].map(|(x, y)| DVec2::new(x, y));
/// assert_eq!(check_simple(&bowtie), Err(PolygonError::SelfIntersecting { edge: 0, other: 2 }));
/// ```
pub fn check_simple(points: &[DVec2]) -> Result<(), PolygonError> {
    let n = points.len();
    if n < 3 {
        return Err(PolygonError::TooFewVertices { count: n });
    }
    for (index, &p) in points.iter().enumerate() {
        petal_predicates::check_point(p)
            .map_err(|error| PolygonError::BadPoint { index, error })?;
    }
    sweep(points, &lexicographic_order(points), |_, _| {})
}

/// How far along the order a finger walks before a descent takes over.
const FINGER_STEPS: usize = 8;
/// How far along the polygon, each way, the sweep looks for a finger.
const FINGER_REACH: usize = 16;

/// Whether the edges `e` (from vertex `e` to the next) and `f` of the
/// polygon `points` meet where a simple polygon's edges may not: an error
/// naming them if so.
#[inline]
fn edges_meet(points: &[DVec2], e: usize, f: usize) -> Result<(), PolygonError> {
    let n = points.len();
    let next = |i: usize| if i + 1 == n { 0 } else { i + 1 };
    let crossing = Err(PolygonError::SelfIntersecting {
        edge: e.min(f),
        other: e.max(f),
    });
    // Consecutive edges a -> b -> c meet beyond b only when they fold
    // back on one line: a and c on the same side of b.
    let fold = |a: usize, b: usize, c: usize| {
        let (a, b, c) = (points[a], points[b], points[c]);
        orient2d(a, b, c) == Orientation::Collinear && lex(a, b) == lex(c, b)
    };
    let first_second = if next(e) == f {
        Some((e, f))
    } else if next(f) == e {
        Some((f, e))
    } else {
        None
    };
    if let Some((first, second)) = first_second {
        return if fold(first, second, next(second)) {
            crossing
        } else {
            Ok(())
        };
    }
    let (a, b) = (points[e], points[next(e)]);
    let (c, d) = (points[f], points[next(f)]);
    match segment_relation(a, b, c, d) {
        SegmentRelation::Disjoint => Ok(()),
        _ => crossing,
    }
}

/// The sweep of [`check_simple`] over `points` (checked finite), visiting
/// them in `events` order (their [`lexicographic_order`]), with a hook
/// for what builds on it: once the sweep has passed vertex `v`, `passed(v,
/// below)` gets the edge directly below `v` among those the sweep line cuts
/// that do not end at `v` (for the monotone decomposition, which needs
/// exactly that edge at its split, merge and upper vertices).
///
/// Most vertices cost no descent: where one edge ends and the next begins,
/// the new edge takes the old one's node (a simple polygon's next edge
/// comes exactly where the last one left off, which two comparisons
/// confirm), and where two begin, the second goes beside the first. The
/// first of those two walks the order from a finger, the nearest edge along
/// the polygon that the sweep line cuts, and descends from the root only
/// when no finger is near (on star-shaped polygons with random radii, a
/// tenth of those vertices at 1e6). A comparison that does not confirm
/// falls back to the descent, so the answer is the classic sweep's.
pub(crate) fn sweep(
    points: &[DVec2],
    events: &[usize],
    mut passed: impl FnMut(usize, Option<usize>),
) -> Result<(), PolygonError> {
    let n = points.len();
    for w in events.windows(2) {
        if points[w[0]] == points[w[1]] {
            return Err(PolygonError::RepeatedVertex {
                index: w[0].max(w[1]),
                previous: w[0].min(w[1]),
            });
        }
    }
    // Neighbouring indices around the polygon, without a division.
    let next = |i: usize| if i + 1 == n { 0 } else { i + 1 };
    let prev = |i: usize| if i == 0 { n - 1 } else { i - 1 };
    let active = |edge: usize| Active::new(points[edge], points[next(edge)], edge);
    let meet = |e: usize, f: usize| edges_meet(points, e, f);
    // An edge just placed between `below` and `above`: compared with
    // both; the edge below is the caller's.
    let placed = |edge: usize,
                  (below, above): (Option<usize>, Option<usize>)|
     -> Result<Option<usize>, PolygonError> {
        if let Some(x) = below {
            meet(x, edge)?;
        }
        if let Some(y) = above {
            meet(edge, y)?;
        }
        Ok(below)
    };
    let mut set = SweepSet::new(n);
    // The classic step for one edge that begins at the sweep line: a
    // descent, and the new neighbours compared.
    let insert = |set: &mut SweepSet, item: Active| placed(item.edge, set.insert(item));
    for &v in events {
        // The two edges at v: the one arriving (v - 1 -> v) and the one leaving.
        let (arriving, leaving) = (active(prev(v)), active(v));
        let ends = |a: &Active| a.right == points[v];
        let below = match (ends(&arriving), ends(&leaving)) {
            (true, true) => {
                let (low, high) = set.remove(arriving.edge);
                if let (Some(x), Some(y)) = (low, high) {
                    meet(x, y)?;
                }
                let (low2, high2) = set.remove(leaving.edge);
                if let (Some(x), Some(y)) = (low2, high2) {
                    meet(x, y)?;
                }
                if low == Some(leaving.edge) {
                    low2
                } else {
                    low
                }
            }
            (true, false) | (false, true) => {
                let (old, new) = if ends(&arriving) {
                    (arriving, leaving)
                } else {
                    (leaving, arriving)
                };
                match set.replace(old.edge, new) {
                    Some(neighbours) => placed(new.edge, neighbours)?,
                    None => {
                        if let (Some(x), Some(y)) = set.remove(old.edge) {
                            meet(x, y)?;
                        }
                        insert(&mut set, new)?
                    }
                }
            }
            (false, false) => {
                let (low, high) = match arriving.cmp(&leaving) {
                    Ordering::Greater => (leaving, arriving),
                    _ => (arriving, leaving),
                };
                // A finger: the nearest edge along the polygon that the
                // sweep line cuts (the edges next to v's are most often
                // cut, since v's neighbours both come after v).
                let finger = (1..FINGER_REACH.min(n / 2))
                    .flat_map(|k| [(v + k) % n, (v + n - 1 - k) % n])
                    .find(|&e| set.contains(e));
                let below = match finger.and_then(|f| set.insert_near(f, low, FINGER_STEPS)) {
                    Some(neighbours) => placed(low.edge, neighbours)?,
                    None => insert(&mut set, low)?,
                };
                match set.insert_above(low.edge, high) {
                    Some(neighbours) => placed(high.edge, neighbours)?,
                    None => insert(&mut set, high)?,
                };
                below
            }
        };
        passed(v, below);
    }
    Ok(())
}
