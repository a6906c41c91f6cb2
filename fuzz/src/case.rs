//! A fuzz case: how its mesh is built, its operations, their exact text
//! form (the fixtures in `tests/fixtures/ops/`), and random cases.

use std::fmt::Write as _;

use petal_predicates::DVec2;
use petal_update::Mode;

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

pub(crate) fn mode_word(m: Mode) -> &'static str {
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

/// How a random case starts: a point set of a random family, built as a
/// Delaunay mesh or (three times in ten) as a PSLG. Its operations are
/// chosen from the mesh as it goes (`ops::run_random`).
pub fn random_start(rng: &mut Rng) -> Start {
    let n = 3 + rng.below(30);
    let (_, points) = point_set(rng, n);
    if rng.chance(0.3) && points.len() >= 3 {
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
    }
}
