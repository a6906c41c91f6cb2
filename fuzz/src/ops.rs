//! The operation-sequence fuzzer: a mesh built from a random point set (or
//! PSLG), then random updates in both forms, stale handles and
//! compactions. After every step the oracle of `oracle.rs` checks the mesh,
//! the constrained edges are compared with what the operation promises
//! (computed here from the points, not asked of the engine), and after every
//! error the mesh must be exactly as before and the error's claim true.

use std::collections::HashSet;
use std::fmt::Write as _;

use petal_mesh::{Mesh, MeshError, VertexId};
use petal_predicates::DVec2;
use petal_update::pslg::{
    build_pslg, Crossings, Pslg, PslgError, PslgOptions, RegionSpec, Segment,
};
use petal_update::{Mode, Update, UpdateError};

use crate::oracle::{self, orient, piece, properly_cross, split_at_vertices, unkey, Facts, Piece};
use crate::points::{point_near, point_set};
use crate::rng::Rng;

/// How a case's mesh is built.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Delaunay(Vec<DVec2>),
    Pslg {
        points: Vec<DVec2>,
        segments: Vec<(usize, usize)>,
        holes: Vec<DVec2>,
        regions: Vec<DVec2>,
        split: bool,
    },
}

/// One step. Vertices are named by their position in the list of every
/// handle the case has been given (stale ones included).
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    InsertVertex(DVec2, Mode),
    DeleteVertex(usize, Mode),
    DeleteWithConstraints(usize, Mode),
    InsertEdge(usize, usize, Mode),
    InsertClosedEdge(DVec2, DVec2, Mode),
    Splitting(usize, usize),
    DeleteEdge(usize, usize, Mode),
    DeleteClosedEdge(usize, usize, Mode),
    DeleteClosedSteiner(usize, usize),
    Compact,
}

/// A replayable case.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    pub start: Start,
    pub ops: Vec<Op>,
}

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

fn mode_word(m: Mode) -> &'static str {
    match m {
        Mode::Any => "any",
        Mode::Delaunay => "delaunay",
    }
}

impl Case {
    /// The case as fixture text (exact: floats in Rust's round-trip form).
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        let pt = |p: DVec2| format!("{:?} {:?}", p.x, p.y);
        match &self.start {
            Start::Delaunay(points) => {
                s.push_str("start delaunay\n");
                for &p in points {
                    let _ = writeln!(s, "point {}", pt(p));
                }
            }
            Start::Pslg {
                points,
                segments,
                holes,
                regions,
                split,
            } => {
                let _ = writeln!(s, "start pslg {}", if *split { "split" } else { "refuse" });
                for &p in points {
                    let _ = writeln!(s, "point {}", pt(p));
                }
                for &(a, b) in segments {
                    let _ = writeln!(s, "segment {a} {b}");
                }
                for &h in holes {
                    let _ = writeln!(s, "hole {}", pt(h));
                }
                for &r in regions {
                    let _ = writeln!(s, "region {}", pt(r));
                }
            }
        }
        for op in &self.ops {
            let line = match *op {
                Op::InsertVertex(p, m) => format!("iv {} {}", pt(p), mode_word(m)),
                Op::DeleteVertex(h, m) => format!("dv {h} {}", mode_word(m)),
                Op::DeleteWithConstraints(h, m) => format!("dvc {h} {}", mode_word(m)),
                Op::InsertEdge(a, b, m) => format!("ie {a} {b} {}", mode_word(m)),
                Op::InsertClosedEdge(p, q, m) => {
                    format!("iec {} {} {}", pt(p), pt(q), mode_word(m))
                }
                Op::Splitting(a, b) => format!("ies {a} {b}"),
                Op::DeleteEdge(a, b, m) => format!("de {a} {b} {}", mode_word(m)),
                Op::DeleteClosedEdge(a, b, m) => format!("dec {a} {b} {}", mode_word(m)),
                Op::DeleteClosedSteiner(a, b) => format!("des {a} {b}"),
                Op::Compact => "compact".to_string(),
            };
            let _ = writeln!(s, "op {line}");
        }
        s
    }

    /// Reads [`Case::to_text`]'s form; `#` starts a comment.
    pub fn from_text(text: &str) -> Result<Case, String> {
        let mut start: Option<Start> = None;
        let mut ops = Vec::new();
        let mut points = Vec::new();
        let mut segments = Vec::new();
        let mut holes = Vec::new();
        let mut regions = Vec::new();
        let mut pslg_split: Option<bool> = None;
        for (i, raw) in text.lines().enumerate() {
            let line = raw.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let w: Vec<&str> = line.split_whitespace().collect();
            let bad = || format!("line {}: cannot read `{line}`", i + 1);
            let f = |k: usize| -> Result<f64, String> {
                w.get(k).and_then(|t| t.parse().ok()).ok_or_else(bad)
            };
            let u = |k: usize| -> Result<usize, String> {
                w.get(k).and_then(|t| t.parse().ok()).ok_or_else(bad)
            };
            let m = |k: usize| -> Result<Mode, String> {
                match w.get(k).copied() {
                    Some("any") => Ok(Mode::Any),
                    Some("delaunay") => Ok(Mode::Delaunay),
                    _ => Err(bad()),
                }
            };
            let p = |k: usize| -> Result<DVec2, String> { Ok(DVec2::new(f(k)?, f(k + 1)?)) };
            match w[0] {
                "start" => match w.get(1).copied() {
                    Some("delaunay") => start = Some(Start::Delaunay(Vec::new())),
                    Some("pslg") => pslg_split = Some(w.get(2) == Some(&"split")),
                    _ => return Err(bad()),
                },
                "point" => points.push(p(1)?),
                "segment" => segments.push((u(1)?, u(2)?)),
                "hole" => holes.push(p(1)?),
                "region" => regions.push(p(1)?),
                "op" => ops.push(match w.get(1).copied().ok_or_else(bad)? {
                    "iv" => Op::InsertVertex(p(2)?, m(4)?),
                    "dv" => Op::DeleteVertex(u(2)?, m(3)?),
                    "dvc" => Op::DeleteWithConstraints(u(2)?, m(3)?),
                    "ie" => Op::InsertEdge(u(2)?, u(3)?, m(4)?),
                    "iec" => Op::InsertClosedEdge(p(2)?, p(4)?, m(6)?),
                    "ies" => Op::Splitting(u(2)?, u(3)?),
                    "de" => Op::DeleteEdge(u(2)?, u(3)?, m(4)?),
                    "dec" => Op::DeleteClosedEdge(u(2)?, u(3)?, m(4)?),
                    "des" => Op::DeleteClosedSteiner(u(2)?, u(3)?),
                    "compact" => Op::Compact,
                    _ => return Err(bad()),
                }),
                _ => return Err(bad()),
            }
        }
        let start = match (start, pslg_split) {
            (Some(Start::Delaunay(_)), _) => Start::Delaunay(points),
            (None, Some(split)) => Start::Pslg {
                points,
                segments,
                holes,
                regions,
                split,
            },
            _ => return Err("no `start` line".into()),
        };
        Ok(Case { start, ops })
    }
}

/// A random case.
pub fn random_case(rng: &mut Rng) -> Case {
    let n = 3 + rng.below(30);
    let (_, points) = point_set(rng, n);
    let start = if rng.chance(0.3) && points.len() >= 3 {
        let k = rng.below(6);
        let segments = (0..k)
            .map(|_| (rng.below(points.len()), rng.below(points.len())))
            .collect();
        let holes = (0..rng.below(2))
            .map(|_| point_near(rng, &points))
            .collect();
        let regions = (0..rng.below(3))
            .map(|_| point_near(rng, &points))
            .collect();
        Start::Pslg {
            points: points.clone(),
            segments,
            holes,
            regions,
            split: rng.chance(0.7),
        }
    } else {
        Start::Delaunay(points.clone())
    };
    let count = 1 + rng.below(50);
    // Handles are drawn from the first 2 n + count issued (the runner skips
    // an index that was never issued).
    let h = |rng: &mut Rng| rng.below(points.len() + count / 2 + 2);
    let mode = |rng: &mut Rng| {
        if rng.chance(0.6) {
            Mode::Delaunay
        } else {
            Mode::Any
        }
    };
    let mut pool = points.clone();
    let mut ops = Vec::with_capacity(count);
    for _ in 0..count {
        let op = match rng.below(20) {
            0..=4 => {
                let p = point_near(rng, &pool);
                pool.push(p);
                Op::InsertVertex(p, mode(rng))
            }
            5..=6 => Op::DeleteVertex(h(rng), mode(rng)),
            7 => Op::DeleteWithConstraints(h(rng), mode(rng)),
            8..=10 => Op::InsertEdge(h(rng), h(rng), mode(rng)),
            11 => {
                let (p, q) = (point_near(rng, &pool), point_near(rng, &pool));
                pool.extend([p, q]);
                Op::InsertClosedEdge(p, q, mode(rng))
            }
            12..=13 => Op::Splitting(h(rng), h(rng)),
            14..=15 => Op::DeleteEdge(h(rng), h(rng), mode(rng)),
            16 => Op::DeleteClosedEdge(h(rng), h(rng), mode(rng)),
            17 => Op::DeleteClosedSteiner(h(rng), h(rng)),
            _ => Op::Compact,
        };
        ops.push(op);
    }
    Case { start, ops }
}

/// Runs a random case, choosing each operation from the mesh as it is then
/// (live handles, existing edges and constraints most of the time, stale
/// handles and arbitrary pairs some of the time), so that few operations
/// are refused for trivial reasons. The case, as far as it got, is kept for
/// the report.
pub fn run_random(rng: &mut Rng) -> Result<Stats, Box<Finding>> {
    let mut case = random_case(rng);
    let count = case.ops.len();
    case.ops.clear();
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
    let mut pool: Vec<DVec2> = run.mesh.vertices().map(|v| run.mesh.position(v)).collect();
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
            .filter(|&e| run.mesh.is_constrained(e))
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
fn out_of_range(v: f64) -> bool {
    !v.is_finite() || (v != 0.0 && !(2f64.powi(-142)..=2f64.powi(201)).contains(&v.abs()))
}

struct Run {
    mesh: Mesh,
    issued: Vec<VertexId>,
    alive: Vec<bool>,
    stats: Stats,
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

    fn handle(&self, i: usize) -> Option<VertexId> {
        self.issued.get(i).copied()
    }

    fn pos(&self, slot: usize) -> Result<DVec2, String> {
        let v = self
            .mesh
            .vertex(slot)
            .ok_or_else(|| format!("an error names vertex {slot}, which is not live"))?;
        Ok(self.mesh.position(v))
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
                .map(|&(a, b, _)| piece(built.mesh.position(a), built.mesh.position(b)))
                .collect();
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
fn handles_of(op: &Op) -> Vec<usize> {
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
                if run.mesh.position(v) != p {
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
            let p = run.mesh.try_position(v).ok();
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
                    let (pa, pb) = (run.mesh.position(a), run.mesh.position(b));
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
                if run.mesh.position(u) != p || run.mesh.position(w) != q {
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
                    let (pa, pb) = (run.mesh.position(a), run.mesh.position(b));
                    let tol = tolerance(&after);
                    let mut segs = as_segments(&e0);
                    segs.push((pa, pb));
                    covered(&segs, &after.constraints, tol)?;
                    // A vertex added at a crossing lies (within the bends)
                    // on two of the segments: the new one and one it
                    // crossed, or two old ones whose halves met again.
                    for v in added {
                        let q = run.mesh.position(v);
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
                    let pc = piece(run.mesh.position(a), run.mesh.position(b));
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
            let ends = (run.mesh.try_position(a).ok(), run.mesh.try_position(b).ok());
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
            if stale.iter().any(|&v| run.mesh.validate_vertex(v).is_ok()) {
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
            claim_holds(run, &facts, op, &e)?;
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

/// Whether what the error says is so, decided here.
fn claim_holds(run: &Run, f: &Facts, op: &Op, e: &UpdateError) -> Result<(), String> {
    let bad = |what: &str| Err(format!("{op:?}: the error `{e}` is not so: {what}"));
    let edge_between = |a: usize, b: usize| -> Result<Option<Piece>, String> {
        let pc = piece(run.pos(a)?, run.pos(b)?);
        Ok(f.edges.contains(&pc).then_some(pc))
    };
    let endpoints = |op: &Op| -> Option<(DVec2, DVec2)> {
        let pos = |i: usize| run.handle(i).and_then(|v| run.mesh.try_position(v).ok());
        match *op {
            Op::InsertEdge(i, j, _) | Op::Splitting(i, j) => Some((pos(i)?, pos(j)?)),
            Op::InsertClosedEdge(p, q, _) => Some((p, q)),
            _ => None,
        }
    };
    match e {
        UpdateError::Mesh(MeshError::DuplicateVertex { x, y, existing }) => {
            if run.pos(*existing)? != DVec2::new(*x, *y) {
                return bad("no vertex there");
            }
        }
        UpdateError::Mesh(MeshError::BadPoint(_)) => {
            let pts: Vec<DVec2> = match *op {
                Op::InsertVertex(p, _) => vec![p],
                Op::InsertClosedEdge(p, q, _) => vec![p, q],
                _ => vec![],
            };
            if !pts.iter().any(|p| out_of_range(p.x) || out_of_range(p.y)) {
                return bad("the point is in range");
            }
        }
        UpdateError::Mesh(MeshError::StaleVertex { .. }) => {
            let used: Vec<usize> = match *op {
                Op::DeleteVertex(i, _) | Op::DeleteWithConstraints(i, _) => vec![i],
                Op::InsertEdge(i, j, _)
                | Op::Splitting(i, j)
                | Op::DeleteEdge(i, j, _)
                | Op::DeleteClosedEdge(i, j, _)
                | Op::DeleteClosedSteiner(i, j) => vec![i, j],
                _ => vec![],
            };
            if !used
                .iter()
                .any(|&i| !run.alive.get(i).copied().unwrap_or(false))
            {
                return bad("every handle is live");
            }
        }
        UpdateError::CrossesConstraint { a, b }
        | UpdateError::Mesh(MeshError::CrossesConstraint { a, b }) => {
            let pc = edge_between(*a, *b)?.ok_or("no such edge")?;
            let Some((p, q)) = endpoints(op) else {
                return bad("not an edge insertion");
            };
            let (x, y) = (unkey(pc.0), unkey(pc.1));
            if !f.constraints.contains(&pc) || !properly_cross(p, q, x, y) {
                return bad("the segment does not cross that constraint");
            }
        }
        UpdateError::VertexInConstraint { vertex, other } => {
            let pc = edge_between(*vertex, *other)?;
            if !pc.is_some_and(|pc| f.constraints.contains(&pc)) {
                return bad("no constraint between them");
            }
        }
        UpdateError::ConstrainedEdge { a, b } => {
            if !edge_between(*a, *b)?.is_some_and(|pc| f.constraints.contains(&pc)) {
                return bad("not a constraint");
            }
        }
        UpdateError::DelaunayEdge { a, b } => {
            if edge_between(*a, *b)?.is_none_or(|pc| f.constraints.contains(&pc)) {
                return bad("not an unconstrained edge");
            }
        }
        UpdateError::Mesh(MeshError::NoSuchEdge { a, b }) => {
            if edge_between(*a, *b)?.is_some() {
                return bad("the edge exists");
            }
        }
        UpdateError::EdgeUnremovable { a, b } => {
            let (pa, pb) = (run.pos(*a)?, run.pos(*b)?);
            for &p in &f.vertices {
                for &q in &f.vertices {
                    if properly_cross(pa, pb, p, q) {
                        return bad("a segment between two other vertices crosses it");
                    }
                }
            }
        }
        UpdateError::StabsCrossConstraints { a, b, .. } => {
            // Every segment between two vertices that crosses a - b crosses
            // a constraint too.
            let (pa, pb) = (run.pos(*a)?, run.pos(*b)?);
            for &p in &f.vertices {
                for &q in &f.vertices {
                    if properly_cross(pa, pb, p, q)
                        && !f
                            .constraints
                            .iter()
                            .any(|&(x, y)| properly_cross(p, q, unkey(x), unkey(y)))
                    {
                        return bad(&format!("{p} - {q} crosses it and no constraint"));
                    }
                }
            }
        }
        UpdateError::SameVertex { .. } | UpdateError::SamePoint { .. } => {}
        UpdateError::NoTriangles => {
            if !f.triangles.is_empty() {
                return bad("the mesh has triangles");
            }
        }
        UpdateError::Mesh(MeshError::NotDelaunay) => {
            if run.mesh.is_delaunay() {
                return bad("the mesh claims Delaunay");
            }
        }
        UpdateError::Mesh(MeshError::SeparatesRegions { a, b, left, right }) => {
            let pc = edge_between(*a, *b)?.ok_or("no such edge")?;
            let regions = &f.edge_regions[&pc];
            if left == right || !f.constraints.contains(&pc) {
                return bad("not a constraint between two regions");
            }
            if regions.len() == 2 && regions[0] == regions[1] {
                return bad("the same region on both sides");
            }
        }
        UpdateError::Mesh(MeshError::ConstraintWouldVanish { vertex, a, b }) => {
            let mut gone = vec![run.pos(*vertex)?];
            // A closed edge goes with both ends: the claim is about what is
            // left after both.
            if let Op::DeleteClosedEdge(i, j, _) | Op::DeleteClosedSteiner(i, j) = *op {
                for k in [i, j] {
                    if let Some(p) = run.handle(k).and_then(|v| run.mesh.try_position(v).ok()) {
                        gone.push(p);
                    }
                }
            }
            let pc = edge_between(*a, *b)?.ok_or("no such edge")?;
            let rest: Vec<DVec2> = f
                .vertices
                .iter()
                .copied()
                .filter(|p| !gone.contains(p))
                .collect();
            let collinear =
                rest.len() < 3 || rest.iter().all(|&p| orient(rest[0], rest[1], p) == 0.0);
            if !f.constraints.contains(&pc) || !collinear {
                return bad("the rest is not collinear, or no such constraint");
            }
        }
        UpdateError::CrossingOutOfRange { x, y, .. } => {
            if !out_of_range(*x) && !out_of_range(*y) {
                return bad("the crossing is in range");
            }
        }
        // Bounded refusals of the crossing splits: legitimate answers, but
        // worth a look when they appear.
        UpdateError::CrossingsDidNotSettle { .. } | UpdateError::RegionBoundaryCrowded { .. } => {
            return Err(format!("{op:?}: {e} (a cascade the bounds refused)"));
        }
        other => return Err(format!("{op:?}: unexpected error `{other}`")),
    }
    Ok(())
}
