//! The operation-sequence fuzzer: a mesh built from a random point set (or
//! PSLG), then random updates in both forms, stale handles and
//! compactions. After every step the oracle of `oracle.rs` checks the mesh,
//! the constrained edges are compared with what the operation promises
//! (computed here from the points, not asked of the engine), and after every
//! error the mesh must be exactly as before and the error's claim true.

use std::collections::HashSet;

use petal_mesh::{Mesh, MeshError, VertexId};
use petal_predicates::DVec2;
use petal_update::pslg::{
    build_pslg, Crossings, Pslg, PslgError, PslgOptions, RegionSpec, Segment,
};
use petal_update::{Mode, Update, UpdateError};

use crate::oracle::{self, orient, piece, properly_cross, split_at_vertices, unkey, Facts, Piece};
use crate::points::point_near;
use crate::rng::Rng;

pub use crate::case::{random_start, Case, Op, Start};

/// What a run of cases did.
#[derive(Clone, Debug, Default)]
pub struct Stats {
    pub cases: u64,
    pub operations: u64,
    pub done: u64,
    pub refused: u64,
    /// Refusals by the error's name.
    pub reasons: std::collections::BTreeMap<String, u64>,
    /// Whether the last step succeeded (and was not skipped).
    pub last_done: bool,
}

/// A defect: the case, how far it got, and what was wrong.
#[derive(Clone, Debug)]
pub struct Finding {
    pub case: Case,
    pub step: usize,
    pub message: String,
}

/// Runs a random case, choosing each operation from the mesh as it is then
/// (live handles, existing edges and constraints most of the time, stale
/// handles and arbitrary pairs some of the time), so that few operations
/// are refused for trivial reasons. The case, as far as it got, is kept for
/// the report.
pub fn run_random(rng: &mut Rng) -> Result<Stats, Box<Finding>> {
    let mut case = Case {
        start: random_start(rng),
        ops: Vec::new(),
    };
    let count = 1 + rng.below(50);
    let found = |case: &Case, step: usize, message: String| {
        Box::new(Finding {
            case: case.clone(),
            step,
            message,
        })
    };
    let mut run = match start(&case.start).map_err(|m| found(&case, 0, m))? {
        Some(r) => r,
        None => {
            return Ok(Stats {
                cases: 1,
                refused: 1,
                ..Stats::default()
            })
        }
    };
    run.stats.cases = 1;
    let mut pool: Vec<DVec2> = run
        .mesh
        .vertices()
        .filter_map(|v| run.mesh.position(v).ok())
        .collect();
    // Half the cases stay Delaunay throughout (one any-form update makes
    // every later Delaunay-form one a refusal), some stay any-form.
    let style = rng.below(10);
    for i in 0..count {
        let op = next_op(rng, &run, &mut pool, style);
        case.ops.push(op.clone());
        run.stats.operations += 1;
        step(&mut run, &op).map_err(|m| found(&case, i + 1, m))?;
    }
    Ok(run.stats)
}

fn next_op(rng: &mut Rng, run: &Run, pool: &mut Vec<DVec2>, style: usize) -> Op {
    let live: Vec<usize> = (0..run.issued.len()).filter(|&i| run.alive[i]).collect();
    let any = |rng: &mut Rng| rng.below(run.issued.len().max(1));
    let handle = |rng: &mut Rng| {
        if live.is_empty() || rng.chance(0.1) {
            any(rng)
        } else {
            *rng.pick(&live)
        }
    };
    let index_of =
        |v: VertexId| (0..run.issued.len()).find(|&i| run.alive[i] && run.issued[i] == v);
    // An edge of the mesh (a constraint, half the time there are any).
    let edge = |rng: &mut Rng| -> Option<(usize, usize)> {
        let all: Vec<_> = run.mesh.edges().collect();
        let constrained: Vec<_> = all
            .iter()
            .copied()
            .filter(|&e| run.mesh.is_constrained(e) == Ok(true))
            .collect();
        let from = if !constrained.is_empty() && rng.chance(0.5) {
            &constrained
        } else {
            &all
        };
        if from.is_empty() {
            return None;
        }
        let [a, b] = run.mesh.edge_vertices(*rng.pick(from)).ok()?;
        Some((index_of(a)?, index_of(b)?))
    };
    let mode = |rng: &mut Rng| match style {
        0..=4 => Mode::Delaunay,
        5..=6 => Mode::Any,
        _ if rng.chance(0.6) => Mode::Delaunay,
        _ => Mode::Any,
    };
    let pair = |rng: &mut Rng| {
        if rng.chance(0.6) {
            if let Some(e) = edge(rng) {
                return e;
            }
        }
        (handle(rng), handle(rng))
    };
    match rng.below(20) {
        0..=4 => {
            let p = point_near(rng, pool);
            pool.push(p);
            Op::InsertVertex(p, mode(rng))
        }
        5..=6 => Op::DeleteVertex(handle(rng), mode(rng)),
        7 => Op::DeleteWithConstraints(handle(rng), mode(rng)),
        8..=10 => Op::InsertEdge(handle(rng), handle(rng), mode(rng)),
        11 => {
            let (p, q) = (point_near(rng, pool), point_near(rng, pool));
            pool.extend([p, q]);
            Op::InsertClosedEdge(p, q, mode(rng))
        }
        // Splitting is Delaunay-form only, the Steiner deletion any-form
        // only: each where the case's style allows it.
        12..=13 if (5..=6).contains(&style) => Op::InsertEdge(handle(rng), handle(rng), Mode::Any),
        12..=13 => Op::Splitting(handle(rng), handle(rng)),
        14..=15 => {
            let (a, b) = pair(rng);
            Op::DeleteEdge(a, b, mode(rng))
        }
        16 => {
            let (a, b) = pair(rng);
            Op::DeleteClosedEdge(a, b, mode(rng))
        }
        17 if style <= 4 => {
            let (a, b) = pair(rng);
            Op::DeleteClosedEdge(a, b, Mode::Delaunay)
        }
        17 => {
            let (a, b) = pair(rng);
            Op::DeleteClosedSteiner(a, b)
        }
        18 => Op::Compact,
        _ => {
            let p = point_near(rng, pool);
            pool.push(p);
            Op::InsertVertex(p, mode(rng))
        }
    }
}

/// Whether a coordinate is outside the range the exact predicates accept.
pub(crate) fn out_of_range(v: f64) -> bool {
    !v.is_finite() || (v != 0.0 && !(2f64.powi(-142)..=2f64.powi(201)).contains(&v.abs()))
}

pub(crate) struct Run {
    pub(crate) mesh: Mesh,
    pub(crate) issued: Vec<VertexId>,
    pub(crate) alive: Vec<bool>,
    pub(crate) stats: Stats,
}

impl Run {
    fn issue(&mut self, v: VertexId) {
        self.issued.push(v);
        self.alive.push(true);
    }

    fn forget(&mut self, v: VertexId) {
        for (h, a) in self.issued.iter().zip(self.alive.iter_mut()) {
            if *h == v {
                *a = false;
            }
        }
    }

    pub(crate) fn handle(&self, i: usize) -> Option<VertexId> {
        self.issued.get(i).copied()
    }

    pub(crate) fn pos(&self, slot: usize) -> Result<DVec2, String> {
        let v = self
            .mesh
            .vertex(slot)
            .ok_or_else(|| format!("an error names vertex {slot}, which is not live"))?;
        self.mesh.position(v).map_err(|e| e.to_string())
    }
}

/// Pieces of `e` with an end at `p`.
fn without_vertex(e: &HashSet<Piece>, p: DVec2) -> HashSet<Piece> {
    let k = oracle::key(p);
    e.iter()
        .filter(|pc| pc.0 != k && pc.1 != k)
        .copied()
        .collect()
}

fn as_segments(e: &HashSet<Piece>) -> Vec<(DVec2, DVec2)> {
    e.iter().map(|&(a, b)| (unkey(a), unkey(b))).collect()
}

fn same(expected: &HashSet<Piece>, got: &HashSet<Piece>, what: &str) -> Result<(), String> {
    if expected == got {
        return Ok(());
    }
    let missing: Vec<_> = expected
        .difference(got)
        .map(|&(a, b)| (unkey(a), unkey(b)))
        .collect();
    let extra: Vec<_> = got
        .difference(expected)
        .map(|&(a, b)| (unkey(a), unkey(b)))
        .collect();
    Err(format!(
        "{what}: constraints missing {missing:?}, unexpected {extra:?}"
    ))
}

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * t - p).length()
}

/// After a splitting insertion: every old constraint and the new segment
/// are still joined end to end by constrained edges that stay within `tol`
/// of them, and every constrained edge lies within `tol` of one of them.
fn covered(before: &[(DVec2, DVec2)], after: &HashSet<Piece>, tol: f64) -> Result<(), String> {
    for &(a, b) in before {
        let near = |k: oracle::Key| distance_to_segment(unkey(k), a, b) <= tol;
        let mut seen = HashSet::new();
        let mut stack = vec![oracle::key(a)];
        let mut reached = false;
        while let Some(k) = stack.pop() {
            if k == oracle::key(b) {
                reached = true;
                break;
            }
            if !seen.insert(k) {
                continue;
            }
            for &(x, y) in after {
                let other = if x == k {
                    y
                } else if y == k {
                    x
                } else {
                    continue;
                };
                if near(other) {
                    stack.push(other);
                }
            }
        }
        if !reached {
            return Err(format!(
                "the constraint {a} - {b} is no longer joined end to end"
            ));
        }
    }
    for &(x, y) in after {
        let (p, q) = (unkey(x), unkey(y));
        if !before.iter().any(|&(a, b)| {
            distance_to_segment(p, a, b) <= tol && distance_to_segment(q, a, b) <= tol
        }) {
            return Err(format!("the constraint {p} - {q} lies on no segment"));
        }
    }
    Ok(())
}

/// Runs one case to the end or to its first defect.
pub fn run_case(case: &Case) -> Result<Stats, Box<Finding>> {
    let found = |step: usize, message: String| {
        Box::new(Finding {
            case: case.clone(),
            step,
            message,
        })
    };
    let mut run = match start(&case.start).map_err(|m| found(0, m))? {
        Some(r) => r,
        None => {
            return Ok(Stats {
                cases: 1,
                refused: 1,
                ..Stats::default()
            })
        }
    };
    run.stats.cases = 1;
    for (i, op) in case.ops.iter().enumerate() {
        run.stats.operations += 1;
        step(&mut run, op).map_err(|m| found(i + 1, m))?;
    }
    Ok(run.stats)
}

/// Builds the case's mesh and checks it; `None` when the build is refused
/// for a reason that holds.
fn start(start: &Start) -> Result<Option<Run>, String> {
    let mut run = Run {
        mesh: Mesh::new(),
        issued: Vec::new(),
        alive: Vec::new(),
        stats: Stats::default(),
    };
    match start {
        Start::Delaunay(points) => match Mesh::delaunay(points) {
            Ok(built) => {
                run.mesh = built.mesh;
                let ids: Vec<VertexId> = run.mesh.vertices().collect();
                for v in ids {
                    run.issue(v);
                }
            }
            Err(MeshError::BadPoint(_))
                if points
                    .iter()
                    .any(|p| out_of_range(p.x) || out_of_range(p.y)) =>
            {
                return Ok(None)
            }
            Err(e) => return Err(format!("Mesh::delaunay refused: {e}")),
        },
        Start::Pslg {
            points,
            segments,
            holes,
            regions,
            split,
        } => {
            let graph = Pslg {
                points: points.clone(),
                segments: segments
                    .iter()
                    .map(|&(a, b)| Segment { a, b, marker: 2 })
                    .collect(),
                holes: holes.clone(),
                regions: regions
                    .iter()
                    .enumerate()
                    .map(|(i, &point)| RegionSpec {
                        point,
                        attribute: i as f64,
                        max_area: None,
                    })
                    .collect(),
            };
            let opts = PslgOptions {
                crossings: if *split {
                    Crossings::Split
                } else {
                    Crossings::Refuse
                },
                ..PslgOptions::default()
            };
            let built = match build_pslg(&graph, opts) {
                Ok(b) => b,
                Err(PslgError::SegmentsCross { segment, other }) if !*split => {
                    let s = |i: usize| segments[i];
                    let ((a, b), (c, d)) = (s(segment), s(other));
                    let (a, b, c, d) = (points[a], points[b], points[c], points[d]);
                    if properly_cross(a, b, c, d) {
                        return Ok(None);
                    }
                    return Err(format!("SegmentsCross claimed for {a}-{b} and {c}-{d}"));
                }
                Err(PslgError::AllCollinear { .. }) => {
                    let (a, b) = (points[0], points[1]);
                    if points.iter().all(|&p| orient(a, b, p) == 0.0) {
                        return Ok(None);
                    }
                    return Err("AllCollinear claimed for points that are not".into());
                }
                Err(PslgError::Mesh(MeshError::BadPoint(_)))
                    if points
                        .iter()
                        .any(|p| out_of_range(p.x) || out_of_range(p.y)) =>
                {
                    return Ok(None)
                }
                Err(PslgError::Update { .. } | PslgError::Mesh(MeshError::BadPoint(_)))
                    if holes
                        .iter()
                        .chain(regions.iter())
                        .any(|p| out_of_range(p.x) || out_of_range(p.y)) =>
                {
                    return Ok(None)
                }
                Err(e) => return Err(format!("build_pslg refused: {e}")),
            };
            let facts = oracle::check(&built.mesh)?;
            let wanted: Vec<(DVec2, DVec2)> = segments
                .iter()
                .filter(|&&(a, b)| points[a] != points[b])
                .map(|&(a, b)| (points[a], points[b]))
                .collect();
            if *split {
                let tol = tolerance(&facts);
                covered(&wanted, &facts.constraints, tol)?;
            } else {
                same(
                    &split_at_vertices(&wanted, &facts.vertices),
                    &facts.constraints,
                    "build_pslg",
                )?;
            }
            let listed: HashSet<Piece> = built
                .segments
                .iter()
                .map(|&(a, b, _)| Ok(piece(live(&built.mesh, a)?, live(&built.mesh, b)?)))
                .collect::<Result<_, String>>()?;
            same(&facts.constraints, &listed, "build_pslg's segment list")?;
            run.mesh = built.mesh;
            let ids: Vec<VertexId> = run.mesh.vertices().collect();
            for v in ids {
                run.issue(v);
            }
        }
    }
    oracle::check(&run.mesh)?;
    Ok(Some(run))
}

/// Snap tolerance for bent segments: well above petal's snap radius
/// (2^-46 of the magnitude), to allow for a few bends in a row.
fn tolerance(f: &Facts) -> f64 {
    let m = f
        .vertices
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    m * 2f64.powi(-36)
}

/// The handle indices an operation names.
pub(crate) fn handles_of(op: &Op) -> Vec<usize> {
    match *op {
        Op::DeleteVertex(i, _) | Op::DeleteWithConstraints(i, _) => vec![i],
        Op::InsertEdge(i, j, _)
        | Op::Splitting(i, j)
        | Op::DeleteEdge(i, j, _)
        | Op::DeleteClosedEdge(i, j, _)
        | Op::DeleteClosedSteiner(i, j) => vec![i, j],
        _ => vec![],
    }
}

fn step(run: &mut Run, op: &Op) -> Result<(), String> {
    let stale = handles_of(op)
        .iter()
        .any(|&i| i < run.issued.len() && !run.alive[i]);
    let r = step_checked(run, op);
    if r.is_ok() && stale && run.stats.last_done {
        return Err(format!("{op:?} succeeded with a stale handle"));
    }
    r
}

fn step_checked(run: &mut Run, op: &Op) -> Result<(), String> {
    run.stats.last_done = false;
    let before = run.mesh.clone();
    let facts = oracle::check(&run.mesh)?;
    let e0 = facts.constraints.clone();
    let h = |i: usize| run.handle(i);
    // Ops on handles never issued are skipped (the generator overshoots).
    let result: Result<(), UpdateError> = match *op {
        Op::InsertVertex(p, mode) => match run.mesh.insert_vertex(p, mode) {
            Ok(v) => {
                if run.mesh.position(v) != Ok(p) {
                    return Err("insert_vertex put the vertex elsewhere".into());
                }
                run.issue(v);
                let after = oracle::check(&run.mesh)?;
                let want = split_at_vertices(&as_segments(&e0), &[p]);
                same(&want, &after.constraints, "insert_vertex")?;
                Ok(())
            }
            Err(e) => Err(e),
        },
        Op::DeleteVertex(i, mode) | Op::DeleteWithConstraints(i, mode) => {
            let Some(v) = h(i) else { return Ok(()) };
            let with = matches!(op, Op::DeleteWithConstraints(..));
            let p = run.mesh.position(v).ok();
            let r = if with {
                run.mesh.delete_vertex_and_constraints(v, mode)
            } else {
                run.mesh.delete_vertex(v, mode)
            };
            match r {
                Ok(()) => {
                    let p = p.ok_or("a stale handle deleted something")?;
                    run.forget(v);
                    let after = oracle::check(&run.mesh)?;
                    if after.vertices.contains(&p) {
                        return Err("the deleted vertex is still there".into());
                    }
                    let want = if with {
                        without_vertex(&e0, p)
                    } else {
                        e0.clone()
                    };
                    same(&want, &after.constraints, "delete_vertex")?;
                    Ok(())
                }
                Err(e) => Err(e),
            }
        }
        Op::InsertEdge(i, j, mode) => {
            let (Some(a), Some(b)) = (h(i), h(j)) else {
                return Ok(());
            };
            match run.mesh.insert_edge(a, b, mode) {
                Ok(()) => {
                    let after = oracle::check(&run.mesh)?;
                    let (pa, pb) = (live(&run.mesh, a)?, live(&run.mesh, b)?);
                    let pieces = split_at_vertices(&[(pa, pb)], &after.vertices);
                    if let Some(&(x, y)) = pieces.iter().find(|pc| !after.edges.contains(pc)) {
                        return Err(format!("insert_edge left out {} - {}", unkey(x), unkey(y)));
                    }
                    let mut want = e0.clone();
                    if mode == Mode::Delaunay {
                        want.extend(pieces);
                    }
                    same(&want, &after.constraints, "insert_edge")?;
                    Ok(())
                }
                Err(e) => Err(e),
            }
        }
        Op::InsertClosedEdge(p, q, mode) => match run.mesh.insert_closed_edge(p, q, mode) {
            Ok((u, w)) => {
                if run.mesh.position(u) != Ok(p) || run.mesh.position(w) != Ok(q) {
                    return Err("insert_closed_edge returned other vertices".into());
                }
                run.issue(u);
                run.issue(w);
                let after = oracle::check(&run.mesh)?;
                let mut want = split_at_vertices(&as_segments(&e0), &[p, q]);
                let pieces = split_at_vertices(&[(p, q)], &after.vertices);
                if let Some(&(x, y)) = pieces.iter().find(|pc| !after.edges.contains(pc)) {
                    return Err(format!(
                        "insert_closed_edge left out {} - {}",
                        unkey(x),
                        unkey(y)
                    ));
                }
                if mode == Mode::Delaunay {
                    want.extend(pieces);
                }
                same(&want, &after.constraints, "insert_closed_edge")?;
                Ok(())
            }
            Err(e) => Err(e),
        },
        Op::Splitting(i, j) => {
            let (Some(a), Some(b)) = (h(i), h(j)) else {
                return Ok(());
            };
            match run.mesh.insert_edge_splitting_crossings(a, b) {
                Ok(added) => {
                    let after = oracle::check(&run.mesh)?;
                    let (pa, pb) = (live(&run.mesh, a)?, live(&run.mesh, b)?);
                    let tol = tolerance(&after);
                    let mut segs = as_segments(&e0);
                    segs.push((pa, pb));
                    covered(&segs, &after.constraints, tol)?;
                    // A vertex added at a crossing lies (within the bends)
                    // on two of the segments: the new one and one it
                    // crossed, or two old ones whose halves met again.
                    for v in added {
                        let q = live(&run.mesh, v)?;
                        let on = segs
                            .iter()
                            .filter(|&&(x, y)| distance_to_segment(q, x, y) <= tol)
                            .count();
                        if on < 2 {
                            return Err(format!("the crossing vertex {q} lies on {on} segments"));
                        }
                        run.issue(v);
                    }
                    Ok(())
                }
                Err(e) => Err(e),
            }
        }
        Op::DeleteEdge(i, j, mode) => {
            let (Some(a), Some(b)) = (h(i), h(j)) else {
                return Ok(());
            };
            match run.mesh.delete_edge(a, b, mode) {
                Ok(()) => {
                    let after = oracle::check(&run.mesh)?;
                    let pc = piece(live(&run.mesh, a)?, live(&run.mesh, b)?);
                    let mut want = e0.clone();
                    want.remove(&pc);
                    if mode == Mode::Any && after.edges.contains(&pc) {
                        return Err("delete_edge (any) kept the edge".into());
                    }
                    same(&want, &after.constraints, "delete_edge")?;
                    Ok(())
                }
                Err(e) => Err(e),
            }
        }
        Op::DeleteClosedEdge(i, j, _) | Op::DeleteClosedSteiner(i, j) => {
            let (Some(a), Some(b)) = (h(i), h(j)) else {
                return Ok(());
            };
            let ends = (run.mesh.position(a).ok(), run.mesh.position(b).ok());
            let r = match *op {
                Op::DeleteClosedEdge(_, _, mode) => run.mesh.delete_closed_edge(a, b, mode),
                _ => run.mesh.delete_closed_edge_steiner(a, b).map(|_| ()),
            };
            match r {
                Ok(()) => {
                    let (Some(pa), Some(pb)) = ends else {
                        return Err("a stale handle deleted an edge".into());
                    };
                    run.forget(a);
                    run.forget(b);
                    let after = oracle::check(&run.mesh)?;
                    let want = without_vertex(&without_vertex(&e0, pa), pb);
                    same(&want, &after.constraints, "delete_closed_edge")?;
                    Ok(())
                }
                Err(e) => Err(e),
            }
        }
        Op::Compact => {
            let renumbered = run.mesh.compact();
            for a in run.alive.iter_mut() {
                *a = false;
            }
            let stale: Vec<VertexId> = run.issued.clone();
            for v in renumbered.into_iter().flatten() {
                run.issue(v);
            }
            let after = oracle::check(&run.mesh)?;
            same(&e0, &after.constraints, "compact")?;
            if stale.iter().any(|&v| run.mesh.contains(v)) {
                return Err("a handle from before compact() is still valid".into());
            }
            Ok(())
        }
    };
    match result {
        Ok(()) => {
            run.stats.done += 1;
            run.stats.last_done = !matches!(op, Op::Compact);
            Ok(())
        }
        Err(e) => {
            if run.mesh != before {
                return Err(format!("the mesh changed although the update failed: {e}"));
            }
            crate::claims::claim_holds(run, &facts, op, &e)?;
            run.stats.refused += 1;
            let name = format!("{e:?}");
            let name = name
                .split(|c: char| c == ' ' || c == '{' || c == '(' && !name.starts_with("Mesh("))
                .next()
                .unwrap_or("")
                .to_string();
            *run.stats.reasons.entry(name).or_default() += 1;
            Ok(())
        }
    }
}

/// The point of a handle the engine handed out as live: a stale one is a
/// finding.
pub(crate) fn live(mesh: &Mesh, v: VertexId) -> Result<DVec2, String> {
    mesh.position(v)
        .map_err(|e| format!("a handle the engine gave out is not live: {e}"))
}
