//! One page's mesh: the updates and refinement steps it asks for, undo and
//! redo, and the deltas that keep the page's copy equal to the mesh.

use std::collections::HashSet;
use std::time::{Duration, Instant};

use petal_mesh::{Changes, Mesh, TriangleId, VertexId};
use petal_predicates::{segment_relation, DVec2, SegmentRelation};
use petal_refine::{Options, Placement, Refiner, SteinerKind};
use petal_update::{Mode, Update, UpdateError};

use crate::protocol::{
    Action, Highlight, MethodName, ModeName, RefineStatus, Reply, Request, Status,
};
use crate::view::View;

/// Undo entries kept at most, and the memory they may take per session (a
/// whole mesh each: simple and exact, and a person makes few changes a
/// minute; on a 1e5-vertex mesh that is a dozen steps back).
const UNDO_ENTRIES: usize = 64;
const UNDO_BYTES: usize = 256 << 20;
/// How long one slice of "refine to the end" runs before the page draws.
const REFINE_SLICE: Duration = Duration::from_millis(250);
/// How long a request for a number of steps may hold its session at most
/// (a page asking for 10^18 steps gets a slice and `done: false`).
const REFINE_REQUEST: Duration = Duration::from_secs(5);
/// Steiner points highlighted per reply at most.
const HIGHLIGHTED_STEINER: usize = 4096;

/// A request the session cannot take: the page's fault, not the mesh's.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SessionError {
    /// The page is behind: it made its request against an older mesh.
    #[error("the page is at version {page}, the mesh at {mesh}: ask for the whole mesh again")]
    Behind {
        /// The page's version.
        page: u64,
        /// The session's.
        mesh: u64,
    },
    /// A vertex slot that holds no vertex.
    #[error("there is no vertex {0}")]
    NoVertex(u32),
    /// A number that is not finite.
    #[error("the coordinates must be finite numbers")]
    NotFinite,
}

/// An update, ready to run on the mesh.
type Edit = dyn FnOnce(&mut Mesh) -> Result<(), UpdateError>;

/// The refinement settings a refiner was made for.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Settings {
    method: MethodName,
    min_angle: f64,
    max_angle: Option<f64>,
    max_area: Option<f64>,
    relocate: bool,
}

enum State {
    Editing(Box<Mesh>),
    Refining {
        refiner: Box<Refiner>,
        settings: Settings,
        /// Edits made since the last step: the next refinement repairs
        /// around them first (`Refiner::repair`).
        edited: bool,
    },
}

impl State {
    fn mesh(&self) -> &Mesh {
        match self {
            State::Editing(mesh) => mesh,
            State::Refining { refiner, .. } => refiner.mesh(),
        }
    }

    fn into_mesh(self) -> Mesh {
        match self {
            State::Editing(mesh) => *mesh,
            State::Refining { refiner, .. } => refiner.into_mesh(),
        }
    }
}

/// One page's mesh and history.
pub struct Session {
    state: State,
    view: View,
    version: u64,
    undo: Vec<Mesh>,
    redo: Vec<Mesh>,
    name: String,
    last_used: Instant,
}

impl Session {
    /// A session on `mesh`, read from the file `name`.
    pub fn new(mesh: Mesh, name: String) -> Session {
        Session {
            state: State::Editing(Box::new(mesh)),
            view: View::default(),
            version: 1,
            undo: Vec::new(),
            redo: Vec::new(),
            name,
            last_used: Instant::now(),
        }
    }

    /// The mesh as it is.
    pub fn mesh(&self) -> &Mesh {
        self.state.mesh()
    }

    /// The file name the mesh came from.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// When the page last asked for something.
    pub fn last_used(&self) -> Instant {
        self.last_used
    }

    /// The whole mesh, for a page that has nothing yet.
    pub fn full(&mut self) -> Reply {
        self.last_used = Instant::now();
        let bad = self.bad_set();
        let delta = self
            .view
            .full(self.state.mesh(), &|t| bad.contains(&t.index()));
        self.reply(delta)
    }

    /// Replaces the mesh with one read from a file (undoable).
    pub fn load(&mut self, mesh: Mesh, name: String) -> Reply {
        self.last_used = Instant::now();
        self.remember();
        self.state = State::Editing(Box::new(mesh));
        self.name = name;
        self.version += 1;
        self.full()
    }

    /// Carries out one request.
    ///
    /// # Errors
    /// [`SessionError`] for a request the page should not have made; a
    /// refusal of the mesh is a [`Reply`] with `refused` set, and leaves
    /// the mesh exactly as it was.
    pub fn apply(&mut self, request: Request) -> Result<Reply, SessionError> {
        self.last_used = Instant::now();
        if matches!(request.action, Action::Sync) {
            return Ok(self.full());
        }
        if request.version != self.version {
            return Err(SessionError::Behind {
                page: request.version,
                mesh: self.version,
            });
        }
        let mode = match request.mode {
            ModeName::Any => Mode::Any,
            ModeName::Delaunay => Mode::Delaunay,
        };
        match request.action {
            Action::Undo => Ok(self.undo_redo(true)),
            Action::Redo => Ok(self.undo_redo(false)),
            Action::Refine {
                method,
                min_angle,
                max_angle,
                max_area,
                relocate,
                steps,
                resume,
            } => {
                let settings = Settings {
                    method,
                    min_angle,
                    max_angle,
                    max_area,
                    relocate,
                };
                Ok(self.refine(settings, steps, resume))
            }
            Action::Sync => Ok(self.full()),
            edit => self.edit(edit, mode),
        }
    }

    fn vertex(&self, slot: u32) -> Result<VertexId, SessionError> {
        self.mesh()
            .vertex(slot as usize)
            .ok_or(SessionError::NoVertex(slot))
    }

    fn edit(&mut self, action: Action, mode: Mode) -> Result<Reply, SessionError> {
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        let op: Box<Edit> = match action {
            Action::InsertVertex { x, y } => {
                if !finite(&[x, y]) {
                    return Err(SessionError::NotFinite);
                }
                Box::new(move |m| m.insert_vertex(DVec2::new(x, y), mode).map(|_| ()))
            }
            Action::DeleteVertex { v } => {
                let v = self.vertex(v)?;
                Box::new(move |m| match mode {
                    Mode::Delaunay => m.delete_vertex_and_constraints(v, mode),
                    Mode::Any => m.delete_vertex(v, mode),
                })
            }
            Action::InsertEdge { a, b } => {
                let (a, b) = (self.vertex(a)?, self.vertex(b)?);
                Box::new(move |m| m.insert_edge(a, b, mode))
            }
            Action::InsertClosedEdge { x1, y1, x2, y2 } => {
                if !finite(&[x1, y1, x2, y2]) {
                    return Err(SessionError::NotFinite);
                }
                let (p, q) = (DVec2::new(x1, y1), DVec2::new(x2, y2));
                Box::new(move |m| m.insert_closed_edge(p, q, mode).map(|_| ()))
            }
            Action::DeleteEdge { a, b } => {
                let (a, b) = (self.vertex(a)?, self.vertex(b)?);
                Box::new(move |m| m.delete_edge(a, b, mode))
            }
            Action::DeleteClosedEdge { a, b } => {
                let (a, b) = (self.vertex(a)?, self.vertex(b)?);
                Box::new(move |m| m.delete_closed_edge(a, b, mode))
            }
            // `apply` takes these itself; were one to arrive here, the page
            // gets the mesh as it is rather than a panic.
            Action::Refine { .. } | Action::Undo | Action::Redo | Action::Sync => {
                return Ok(self.full());
            }
        };
        let deleted_edge = match action {
            Action::DeleteEdge { a, b } if mode == Mode::Any => Some([a, b]),
            _ => None,
        };
        let before = self.mesh().clone();
        let hull_before = hull_edges(&before);
        // The update, telling what its flips made.
        let op = move |m: &mut Mesh| {
            m.record_flips(true);
            let result = op(m);
            let flips = m.take_flips();
            m.record_flips(false);
            result.map(|()| flips)
        };
        // An any-form update ends a refinement (the mesh stops being
        // constrained Delaunay); a Delaunay-form one goes through the
        // refiner, which repairs around it at the next refinement step.
        let result = match (&mut self.state, mode) {
            (
                State::Refining {
                    refiner, edited, ..
                },
                Mode::Delaunay,
            ) => {
                let r = refiner.edit(op);
                if r.is_ok() {
                    *edited = true;
                }
                r.map(|flips| (flips, None))
            }
            _ => {
                let state = std::mem::replace(&mut self.state, State::Editing(Box::default()));
                let mut mesh = state.into_mesh();
                let r = mesh
                    .atomically_noting(op)
                    .map(|(flips, changes)| (flips, Some(changes)));
                self.state = State::Editing(Box::new(mesh));
                r
            }
        };
        match result {
            Err(e) => {
                let mut reply = self.reply(Default::default());
                reply.refused = Some(explain(&e));
                if let UpdateError::EdgeUnremovable { a, b } = e {
                    reply.highlight.unremovable = Some([a.index() as u32, b.index() as u32]);
                }
                Ok(reply)
            }
            Ok((flips, changes)) => {
                self.push_undo(before);
                self.redo.clear();
                self.version += 1;
                let mut reply = self.sync(changes.as_ref());
                reply.highlight.flips = flips.iter().map(|e| e.map(|v| v.index() as u32)).collect();
                reply.highlight.lids = hull_edges(self.mesh())
                    .into_iter()
                    .filter(|e| !hull_before.contains(e))
                    .map(|(a, b)| [a, b])
                    .collect();
                if let Some([a, b]) = deleted_edge {
                    reply.highlight.stab = changes
                        .as_ref()
                        .and_then(|c| stabbing_edge(self.mesh(), c, [a, b]));
                }
                Ok(reply)
            }
        }
    }

    fn refine(&mut self, settings: Settings, steps: Option<u64>, resume: bool) -> Reply {
        let state = std::mem::replace(&mut self.state, State::Editing(Box::default()));
        let mut note = None;
        // A new refiner may change the mesh before any step (the domain's
        // hull edges become segments): the mesh it started from is then
        // the undo entry, and the change counts.
        let (mut refiner, edited, started_from) = match state {
            State::Refining {
                refiner,
                settings: s,
                edited,
            } if s == settings => (refiner, edited, None),
            other => {
                let mesh = other.into_mesh();
                let options = Options {
                    min_angle: Some(settings.min_angle),
                    max_angle: settings.max_angle,
                    max_area: settings.max_area,
                    placement: match settings.method {
                        MethodName::Circumcenter => Placement::Circumcenter,
                        MethodName::OffCenter => Placement::OffCenter,
                        MethodName::Acute => Placement::LocallyOptimal,
                    },
                    relocate: settings.relocate,
                    ..Options::default()
                };
                match Refiner::new(mesh.clone(), options) {
                    Ok(refiner) => (Box::new(refiner), false, Some(mesh)),
                    Err(e) => {
                        self.state = State::Editing(Box::new(mesh));
                        let mut reply = self.reply(Default::default());
                        reply.refused = Some(match e {
                            petal_refine::RefineError::NotDelaunay => "refinement needs a constrained Delaunay mesh: this one was changed in the any-triangulation form (undo those changes, or reopen the file)".to_string(),
                            e => e.to_string(),
                        });
                        return reply;
                    }
                }
            }
        };
        let prepared = started_from.as_ref().is_some_and(|m| m != refiner.mesh());
        let before = match started_from {
            Some(mesh) => Some(mesh),
            None => (!resume).then(|| refiner.mesh().clone()),
        };
        let mut highlight = Vec::new();
        let mut done = false;
        let mut failure = None;
        if edited {
            match refiner.repair() {
                Ok(n) => note = Some(format!("repaired around the edits with {n} Steiner points")),
                Err(e) => failure = Some(e.to_string()),
            }
        }
        let started = Instant::now();
        let mut taken = 0u64;
        while failure.is_none() && steps.is_none_or(|n| taken < n) {
            let budget = if steps.is_none() {
                REFINE_SLICE
            } else {
                REFINE_REQUEST
            };
            if started.elapsed() > budget {
                break;
            }
            match refiner.step() {
                Ok(Some(step)) => {
                    taken += 1;
                    if highlight.len() < 3 * HIGHLIGHTED_STEINER {
                        highlight.extend([step.point.x, step.point.y, kind_index(step.kind)]);
                    }
                }
                Ok(None) => {
                    done = true;
                    break;
                }
                Err(e) => failure = Some(e.to_string()),
            }
        }
        let changed = taken > 0 || edited || prepared;
        self.state = State::Refining {
            refiner,
            settings,
            edited: false,
        };
        if let Some(before) = before.filter(|_| changed) {
            self.push_undo(before);
            self.redo.clear();
        }
        if changed {
            self.version += 1;
        }
        let mut reply = self.sync(None);
        reply.highlight.steiner = highlight;
        reply.note = note;
        reply.refused = failure;
        if let Some(status) = reply.status.refine.as_mut() {
            status.done = done;
        }
        reply
    }

    fn undo_redo(&mut self, undo: bool) -> Reply {
        let (from, to) = if undo {
            (&mut self.undo, &mut self.redo)
        } else {
            (&mut self.redo, &mut self.undo)
        };
        let Some(mesh) = from.pop() else {
            let mut reply = self.reply(Default::default());
            reply.refused = Some(format!("nothing to {}", if undo { "undo" } else { "redo" }));
            return reply;
        };
        let state = std::mem::replace(&mut self.state, State::Editing(Box::new(mesh)));
        to.push(state.into_mesh());
        self.version += 1;
        self.sync(None)
    }

    fn remember(&mut self) {
        let mesh = self.mesh().clone();
        self.push_undo(mesh);
        self.redo.clear();
    }

    fn push_undo(&mut self, mesh: Mesh) {
        self.undo.push(mesh);
        let bytes = |m: &Mesh| m.vertex_slots() * 64 + m.triangle_count() * 72;
        while self.undo.len() > UNDO_ENTRIES
            || (self.undo.len() > 1 && self.undo.iter().map(bytes).sum::<usize>() > UNDO_BYTES)
        {
            self.undo.remove(0);
        }
    }

    fn bad_set(&self) -> HashSet<usize> {
        match &self.state {
            State::Editing(_) => HashSet::new(),
            State::Refining { refiner, .. } => refiner.bad_triangles().map(|t| t.index()).collect(),
        }
    }

    fn sync(&mut self, changes: Option<&Changes>) -> Reply {
        let bad = self.bad_set();
        let is_bad = |t: TriangleId| bad.contains(&t.index());
        let delta = match changes {
            Some(c) if bad.is_empty() => self.view.sync_changes(self.state.mesh(), c, &is_bad),
            _ => self.view.sync(self.state.mesh(), &is_bad),
        };
        self.reply(delta)
    }

    fn reply(&self, delta: crate::view::Delta) -> Reply {
        let mesh = self.mesh();
        let refine = match &self.state {
            State::Editing(_) => None,
            State::Refining { refiner, .. } => {
                let r = refiner.report();
                Some(RefineStatus {
                    steiner: [
                        r.segment,
                        r.circumcenter,
                        r.off_center,
                        r.voronoi_edge,
                        r.sink,
                        r.relocated,
                        r.removed,
                    ],
                    deleted: r.deleted,
                    done: false,
                    bad: r.still_bad,
                    unfixable: r.unfixable.len(),
                    min_angle: r.min_angle,
                    max_angle: r.max_angle,
                })
            }
        };
        Reply {
            version: self.version,
            delta,
            refused: None,
            note: None,
            highlight: Highlight::default(),
            status: Status {
                vertices: mesh.vertex_count(),
                triangles: mesh.triangle_count(),
                delaunay: mesh.is_delaunay(),
                undo: self.undo.len(),
                redo: self.redo.len(),
                refine,
            },
        }
    }
}

fn kind_index(kind: SteinerKind) -> f64 {
    match kind {
        SteinerKind::Segment => 0.0,
        SteinerKind::Circumcenter => 1.0,
        SteinerKind::OffCenter => 2.0,
        SteinerKind::VoronoiEdge => 3.0,
        SteinerKind::Sink => 4.0,
        SteinerKind::Relocated => 5.0,
        SteinerKind::Removed => 6.0,
    }
}

/// The message a person reads for a refused update; the unremovable edge
/// with Savchenko's explanation.
fn explain(e: &UpdateError) -> String {
    match e {
        UpdateError::EdgeUnremovable { .. } => {
            format!("{e} (Savchenko, \"Updating Triangulations\", Fig. 3.4 A)")
        }
        e => e.to_string(),
    }
}

/// The hull's edges, counter-clockwise, as slot pairs.
fn hull_edges(mesh: &Mesh) -> HashSet<(u32, u32)> {
    let hull = mesh.hull();
    if mesh.triangle_count() == 0 {
        return HashSet::new();
    }
    (0..hull.len())
        .map(|i| {
            let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
            (a.index() as u32, b.index() as u32)
        })
        .collect()
}

/// The edge that replaced the deleted edge `a b`: among the triangles the
/// update wrote, the edge whose segment crosses `a b` (exactly).
fn stabbing_edge(mesh: &Mesh, changes: &Changes, [a, b]: [u32; 2]) -> Option<[u32; 2]> {
    let pa = mesh.position(mesh.vertex(a as usize)?).ok()?;
    let pb = mesh.position(mesh.vertex(b as usize)?).ok()?;
    for &t in &changes.triangles {
        let corners = mesh.triangle_vertices(t).ok()?;
        for k in 0..3 {
            let (u, v) = (corners[(k + 1) % 3], corners[(k + 2) % 3]);
            let (pu, pv) = (mesh.position(u).ok()?, mesh.position(v).ok()?);
            if segment_relation(pa, pb, pu, pv) == SegmentRelation::Crossing {
                return Some([u.index() as u32, v.index() as u32]);
            }
        }
    }
    None
}
