//! `petal --ops FILE`: replayable updates, one a line.
//!
//! ```text
//! # comments and blank lines are skipped
//! mode any | mode delaunay     (the form of the following lines; delaunay first)
//! iv X Y                       insert vertex
//! dv I                         delete vertex I
//! ie I J                       insert the edge between vertices I and J
//! iec X1 Y1 X2 Y2              insert an edge between two new points
//! de I J                       delete the edge I J, keep the vertices
//! dec I J                      delete the edge I J with both vertices
//! ```
//!
//! Vertex numbers are those of the input file (from its first index, 0 or
//! 1); each vertex an operation creates gets the next number, in order of
//! creation (an `iec` numbers its first point before its second; a point
//! that is already a vertex keeps that vertex's number). A deleted vertex's
//! number is not reused.

use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;
use petal_update::{Mode, Update, UpdateError};

use super::CliError;

/// One operation of an ops file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Op {
    /// `mode any` or `mode delaunay`: the form of the following updates.
    Mode(Mode),
    /// `iv x y`: insert a vertex.
    InsertVertex(DVec2),
    /// `dv n`: delete vertex n.
    DeleteVertex(usize),
    /// `ie n m`: insert the edge between two vertices.
    InsertEdge(usize, usize),
    /// `iec x y x y`: insert an edge between two new points.
    InsertClosedEdge(DVec2, DVec2),
    /// `de n m`: delete an edge, keeping its ends.
    DeleteEdge(usize, usize),
    /// `dec n m`: delete an edge with its ends.
    DeleteClosedEdge(usize, usize),
}

/// Parses an ops file; errors name the file, the line and what was
/// expected.
pub fn parse_ops(text: &str, file: &str) -> Result<Vec<(usize, Op)>, CliError> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let words: Vec<&str> = content.split_whitespace().collect();
        let bad = |what: &str| {
            CliError::Usage(format!("{file}:{line}: expected {what}, found `{content}`"))
        };
        let num = |k: usize| -> Result<f64, CliError> {
            let w = words.get(k).ok_or_else(|| bad("a number"))?;
            let x: f64 = w.parse().map_err(|_| bad("a number"))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(bad("a finite number"))
            }
        };
        let index = |k: usize| -> Result<usize, CliError> {
            let w = words.get(k).ok_or_else(|| bad("a vertex number"))?;
            w.parse().map_err(|_| bad("a vertex number"))
        };
        let arity = |n: usize, what: &str| -> Result<(), CliError> {
            if words.len() == n + 1 {
                Ok(())
            } else {
                Err(bad(what))
            }
        };
        let op = match words[0] {
            "mode" => {
                arity(1, "`mode any` or `mode delaunay`")?;
                match words[1] {
                    "any" => Op::Mode(Mode::Any),
                    "delaunay" => Op::Mode(Mode::Delaunay),
                    _ => return Err(bad("`mode any` or `mode delaunay`")),
                }
            }
            "iv" => {
                arity(2, "`iv X Y`")?;
                Op::InsertVertex(DVec2::new(num(1)?, num(2)?))
            }
            "dv" => {
                arity(1, "`dv I`")?;
                Op::DeleteVertex(index(1)?)
            }
            "ie" => {
                arity(2, "`ie I J`")?;
                Op::InsertEdge(index(1)?, index(2)?)
            }
            "iec" => {
                arity(4, "`iec X1 Y1 X2 Y2`")?;
                Op::InsertClosedEdge(DVec2::new(num(1)?, num(2)?), DVec2::new(num(3)?, num(4)?))
            }
            "de" => {
                arity(2, "`de I J`")?;
                Op::DeleteEdge(index(1)?, index(2)?)
            }
            "dec" => {
                arity(2, "`dec I J`")?;
                Op::DeleteClosedEdge(index(1)?, index(2)?)
            }
            _ => return Err(bad("an operation (mode, iv, dv, ie, iec, de, dec)")),
        };
        out.push((line, op));
    }
    Ok(out)
}

/// The user's vertex numbers: input numbers first, then one per vertex an
/// operation creates.
pub struct Numbering {
    first: usize,
    /// Number minus `first` -> vertex (stale once deleted).
    ids: Vec<VertexId>,
    known: std::collections::HashSet<VertexId>,
    inputs: usize,
    /// Slot index of a live vertex -> its (first) number, for messages.
    number_of_slot: std::collections::HashMap<usize, usize>,
}

impl Numbering {
    /// `input_vertex[i]` is the vertex of input point `i`.
    pub fn new(first: usize, input_vertex: &[VertexId]) -> Numbering {
        Numbering {
            first,
            ids: input_vertex.to_vec(),
            known: input_vertex.iter().copied().collect(),
            inputs: input_vertex.len(),
            number_of_slot: {
                let mut m = std::collections::HashMap::new();
                for (i, v) in input_vertex.iter().enumerate() {
                    m.entry(v.index()).or_insert(first + i);
                }
                m
            },
        }
    }

    /// The user's number of the vertex in slot `index` (for messages).
    fn number(&self, index: usize) -> usize {
        self.number_of_slot.get(&index).copied().unwrap_or(index)
    }

    /// An error of an update, with vertices named by the user's numbers.
    fn describe(&self, e: UpdateError) -> String {
        e.named(&|v| self.number(v.index())).to_string()
    }

    fn vertex(&self, number: usize) -> Result<VertexId, String> {
        number
            .checked_sub(self.first)
            .and_then(|i| self.ids.get(i).copied())
            .ok_or_else(|| format!("there is no vertex {number}"))
    }

    /// Like [`Numbering::vertex`], and a deleted vertex is an error too.
    fn live_vertex(&self, mesh: &Mesh, number: usize) -> Result<VertexId, String> {
        let v = self.vertex(number)?;
        mesh.position(v)
            .map(|_| v)
            .map_err(|_| format!("vertex {number} no longer exists (it was deleted)"))
    }

    pub(crate) fn add(&mut self, v: VertexId) {
        if self.known.insert(v) {
            self.number_of_slot
                .insert(v.index(), self.first + self.ids.len());
            self.ids.push(v);
        }
    }

    /// The vertices of the input points, in input order.
    pub fn input_vertices(&self) -> &[VertexId] {
        &self.ids[..self.known_inputs()]
    }

    fn known_inputs(&self) -> usize {
        self.inputs
    }

    /// The live vertices, each once, in the order of their (first) numbers.
    pub fn live(&self, mesh: &Mesh) -> Vec<VertexId> {
        let mut seen = std::collections::HashSet::new();
        self.ids
            .iter()
            .copied()
            .filter(|&v| mesh.position(v).is_ok() && seen.insert(v))
            .collect()
    }

    /// Every number (counted from 0) whose vertex lives, with the vertex, in
    /// order: repeated input points keep their own numbers.
    pub fn live_rows(&self, mesh: &Mesh) -> Vec<(usize, VertexId, DVec2)> {
        self.ids
            .iter()
            .copied()
            .enumerate()
            .filter_map(|(number, v)| Some((number, v, mesh.position(v).ok()?)))
            .collect()
    }
}

/// What [`apply_ops`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpsSummary {
    /// Operations that succeeded.
    pub done: usize,
    /// Operations that were refused (the mesh unchanged by each).
    pub failed: usize,
}

/// Runs the operations in order. A failing line is reported through `fail`
/// (its number and why) and leaves the mesh as it was before it; with
/// `strict` the run stops there with an error.
pub fn apply_ops(
    target: &mut dyn OpTarget,
    numbering: &mut Numbering,
    ops: &[(usize, Op)],
    file: &str,
    strict: bool,
    fail: &mut dyn FnMut(String),
) -> Result<OpsSummary, CliError> {
    let mut mode = Mode::Delaunay;
    let mut summary = OpsSummary::default();
    // Only a PSLG's build eats triangles; no update does.
    let mesh = target.mesh();
    let eaten_anywhere = mesh
        .triangles()
        .any(|t| mesh.triangle_region(t) == Ok(Mesh::OUTSIDE_REGION));
    for &(line, op) in ops {
        let mesh = target.mesh();
        let result = match op {
            Op::InsertVertex(p) if eaten_anywhere => refuse_outside_domain(mesh, &[p]),
            Op::InsertClosedEdge(p, q) if eaten_anywhere => refuse_outside_domain(mesh, &[p, q]),
            _ => Ok(()),
        }
        .and_then(|()| target.apply(&mut |m| run_one(m, numbering, op, &mut mode)));
        match result {
            Ok(()) => summary.done += 1,
            Err(why) => {
                summary.failed += 1;
                let message = format!("{file}:{line}: {why}");
                if strict {
                    return Err(CliError::Usage(message));
                }
                fail(message);
            }
        }
    }
    Ok(summary)
}

/// Where replayed operations go: a mesh, or a refiner that restores its
/// bounds after each one.
pub trait OpTarget {
    /// The mesh the operations change.
    fn mesh(&self) -> &Mesh;
    /// Runs one operation on the mesh.
    fn apply(&mut self, op: &mut dyn FnMut(&mut Mesh) -> Result<(), String>) -> Result<(), String>;
}

impl OpTarget for Mesh {
    fn mesh(&self) -> &Mesh {
        self
    }

    fn apply(&mut self, op: &mut dyn FnMut(&mut Mesh) -> Result<(), String>) -> Result<(), String> {
        op(self)
    }
}

/// A refined mesh under `--ops`: each operation is a refiner edit, and
/// the bounds are repaired around what it changed before the next. The
/// Steiner points of the repairs are numbered after every vertex the
/// operations make (the caller adds them at the end), so the operations'
/// own numbers do not depend on the repairs.
pub struct Repairing<'a>(pub &'a mut petal_refine::Refiner);

impl OpTarget for Repairing<'_> {
    fn mesh(&self) -> &Mesh {
        self.0.mesh()
    }

    fn apply(&mut self, op: &mut dyn FnMut(&mut Mesh) -> Result<(), String>) -> Result<(), String> {
        // One transaction: an operation that would leave the mesh not
        // Delaunay (`mode any`) is undone, since refinement needs it.
        self.0.edit(|m| {
            op(m)?;
            if m.is_delaunay() {
                Ok(())
            } else {
                Err(
                    "with -q or -a the mesh stays Delaunay: `mode any` operations are refused"
                        .to_string(),
                )
            }
        })?;
        self.0
            .repair()
            .map(|_| ())
            .map_err(|e| format!("the repair after it failed: {e}"))
    }
}

/// A new vertex must fall in the domain: where a PSLG's holes and exterior
/// were eaten, inserting one would put a vertex no output shows.
fn refuse_outside_domain(mesh: &Mesh, points: &[DVec2]) -> Result<(), String> {
    use petal_mesh::Location;
    let eaten = |t: petal_mesh::TriangleId| {
        mesh.triangle_region(t)
            .is_ok_and(|r| r == Mesh::OUTSIDE_REGION)
    };
    for &p in points {
        let outside = match mesh.locate(p) {
            Location::InTriangle(t) => eaten(t),
            Location::OnEdge(e) => {
                eaten(e.triangle())
                    && mesh
                        .twin(e)
                        .ok()
                        .flatten()
                        .is_none_or(|f| eaten(f.triangle()))
            }
            Location::OutsideHull(_) => true,
            Location::OnVertex(_) | Location::NoTriangles => false,
        };
        if outside {
            return Err(format!(
                "the point ({}, {}) is outside the domain (in a hole, or outside the PSLG's boundary)",
                p.x, p.y
            ));
        }
    }
    Ok(())
}

fn run_one(
    mesh: &mut Mesh,
    numbering: &mut Numbering,
    op: Op,
    mode: &mut Mode,
) -> Result<(), String> {
    let vertex = |n: &Numbering, m: &Mesh, i: usize| n.live_vertex(m, i);
    let result = match op {
        Op::Mode(m) => {
            *mode = m;
            Ok(())
        }
        Op::InsertVertex(p) => mesh.insert_vertex(p, *mode).map(|v| numbering.add(v)),
        Op::DeleteVertex(i) => {
            let v = vertex(numbering, mesh, i)?;
            mesh.delete_vertex(v, *mode)
        }
        Op::InsertEdge(i, j) => {
            let (a, b) = (vertex(numbering, mesh, i)?, vertex(numbering, mesh, j)?);
            mesh.insert_edge(a, b, *mode)
        }
        Op::InsertClosedEdge(p, q) => mesh.insert_closed_edge(p, q, *mode).map(|(a, b)| {
            numbering.add(a);
            numbering.add(b);
        }),
        Op::DeleteEdge(i, j) => {
            let (a, b) = (vertex(numbering, mesh, i)?, vertex(numbering, mesh, j)?);
            mesh.delete_edge(a, b, *mode)
        }
        Op::DeleteClosedEdge(i, j) => {
            let (a, b) = (vertex(numbering, mesh, i)?, vertex(numbering, mesh, j)?);
            mesh.delete_closed_edge(a, b, *mode)
        }
    };
    result.map_err(|e| numbering.describe(e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_operation_and_names_bad_lines() {
        let ops = parse_ops(
            "# header\nmode any\niv 1 2\ndv 3 # trailing\nie 1 2\niec 0 0 1 1\nde 4 5\ndec 6 7\n\nmode delaunay\n",
            "f.ops",
        )
        .unwrap();
        assert_eq!(ops.len(), 8);
        assert_eq!(ops[0], (2, Op::Mode(Mode::Any)));
        assert_eq!(ops[1], (3, Op::InsertVertex(DVec2::new(1.0, 2.0))));
        assert_eq!(ops[2], (4, Op::DeleteVertex(3)));
        for (text, want) in [
            ("iv 1", "f.ops:1: expected `iv X Y`"),
            ("iv 1 nan", "f.ops:1: expected a finite number"),
            ("dv -1", "f.ops:1: expected a vertex number"),
            ("flip 1 2", "f.ops:1: expected an operation"),
            ("mode fast", "f.ops:1: expected `mode any`"),
        ] {
            let err = parse_ops(text, "f.ops").unwrap_err().to_string();
            assert!(err.starts_with(want), "{err}");
        }
    }
}
