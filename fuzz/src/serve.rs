//! The interactive page's sessions: random request sequences (every
//! action, stale versions, slots that hold nothing, refinement with every
//! method and some bad bounds, undo, redo, whole-mesh syncs) against
//! `petal_serve::session::Session`, the page's side played by a mirror
//! that sees only the deltas.
//!
//! Oracle: after every request the mesh is valid (`check`), the mirror
//! equals the mesh slot for slot, a refusal or an error left the mesh
//! exactly as it was (`==`), and the version moved exactly when the mesh
//! did.

use std::collections::BTreeMap;

use petal_mesh::{DVec2, Mesh};
use petal_serve::protocol::{Action, MethodName, ModeName, Reply, Request};
use petal_serve::session::{Session, SessionError};
use petal_serve::view::Delta;

use crate::points::point_near;
use crate::rng::Rng;

/// The page's copy, by slot.
#[derive(Default)]
struct Mirror {
    vertices: BTreeMap<u32, [f64; 2]>,
    triangles: BTreeMap<u32, [u32; 3]>,
}

impl Mirror {
    fn apply(&mut self, d: &Delta) -> Result<(), String> {
        if d.full {
            *self = Mirror::default();
        }
        for &s in &d.vertices_removed {
            self.vertices.remove(&s).ok_or(format!(
                "delta removes vertex {s}, which the page does not have"
            ))?;
        }
        for c in d.vertices.chunks(3) {
            self.vertices.insert(c[0] as u32, [c[1], c[2]]);
        }
        for &s in &d.triangles_removed {
            self.triangles.remove(&s).ok_or(format!(
                "delta removes triangle {s}, which the page does not have"
            ))?;
        }
        for c in d.triangles.chunks(5) {
            self.triangles.insert(c[0], [c[1], c[2], c[3]]);
        }
        Ok(())
    }

    fn matches(&self, mesh: &Mesh) -> Result<(), String> {
        let vertices: BTreeMap<u32, [f64; 2]> = mesh
            .vertices()
            .filter_map(|v| {
                mesh.position(v)
                    .ok()
                    .map(|p| (v.index() as u32, [p.x, p.y]))
            })
            .collect();
        if vertices != self.vertices {
            return Err(format!(
                "the page's vertices differ from the mesh's ({} against {})",
                self.vertices.len(),
                vertices.len()
            ));
        }
        let triangles: BTreeMap<u32, [u32; 3]> = mesh
            .triangles()
            .filter_map(|t| {
                let c = mesh.triangle_vertices(t).ok()?;
                Some((t.index() as u32, c.map(|v| v.index() as u32)))
            })
            .collect();
        if triangles != self.triangles {
            return Err(format!(
                "the page's triangles differ from the mesh's ({} against {})",
                self.triangles.len(),
                triangles.len()
            ));
        }
        Ok(())
    }
}

fn random_action(rng: &mut Rng, mesh: &Mesh, points: &[DVec2]) -> Action {
    let slots = mesh.vertex_slots().max(1) as u32;
    // Mostly live vertices, sometimes a slot that holds nothing.
    let slot = |rng: &mut Rng| {
        if rng.chance(0.1) {
            slots + rng.below(3) as u32
        } else {
            rng.below(slots as usize) as u32
        }
    };
    match rng.below(12) {
        0..=2 => {
            let p = point_near(rng, points);
            Action::InsertVertex { x: p.x, y: p.y }
        }
        3 | 4 => Action::DeleteVertex { v: slot(rng) },
        5 => Action::InsertEdge {
            a: slot(rng),
            b: slot(rng),
        },
        6 => {
            let (p, q) = (point_near(rng, points), point_near(rng, points));
            Action::InsertClosedEdge {
                x1: p.x,
                y1: p.y,
                x2: q.x,
                y2: q.y,
            }
        }
        7 => Action::DeleteEdge {
            a: slot(rng),
            b: slot(rng),
        },
        8 => Action::DeleteClosedEdge {
            a: slot(rng),
            b: slot(rng),
        },
        9 => Action::Refine {
            method: *rng.pick(&[
                MethodName::Circumcenter,
                MethodName::OffCenter,
                MethodName::Acute,
            ]),
            min_angle: *rng.pick(&[0.0, 20.0, 30.0, 33.0, 70.0]),
            max_angle: rng.chance(0.2).then(|| *rng.pick(&[100.0, 120.0, 30.0])),
            max_area: rng.chance(0.2).then(|| *rng.pick(&[0.05, 0.5, -1.0])),
            relocate: rng.chance(0.7),
            steps: Some(1 + rng.below(20) as u64),
            resume: rng.chance(0.3),
        },
        10 => rng.pick(&[Action::Undo, Action::Redo]).clone(),
        _ => Action::Sync,
    }
}

/// One session: a random start and 40 requests. Returns the requests made.
pub fn run_one(rng: &mut Rng) -> Result<u64, String> {
    let (family, mesh, points) = if rng.chance(0.2) {
        let (name, text) = petal_serve::files::SAMPLE;
        let mesh = petal_serve::files::mesh_of_file(name, text).map_err(|e| e.to_string())?;
        let points = mesh
            .vertices()
            .filter_map(|v| mesh.position(v).ok())
            .collect();
        ("flower", Some(mesh), points)
    } else {
        crate::refine::random_input(rng)?
    };
    let Some(mesh) = mesh else { return Ok(0) };
    let mut session = Session::new(mesh, "fuzz".into());
    let mut mirror = Mirror::default();
    let first = session.full();
    mirror.apply(&first.delta)?;
    mirror.matches(session.mesh())?;
    let mut version = first.version;
    let mut requests = 0;
    let mut log: Vec<String> = vec![format!("start: {family}, points {points:?}")];
    for step in 0..40 {
        let action = random_action(rng, session.mesh(), &points);
        let mode = if rng.chance(0.5) {
            ModeName::Delaunay
        } else {
            ModeName::Any
        };
        let stale = rng.chance(0.05);
        let asked = if stale {
            version + 1 + rng.below(3) as u64
        } else {
            version
        };
        let before = session.mesh().clone();
        log.push(format!("{action:?} in {mode:?} at version {asked}"));
        let what = format!(
            "{family}, request {step}: {action:?} in {mode:?} at version {asked}\n  after: {}",
            log.join("\n  ")
        );
        let result: Result<Reply, SessionError> = session.apply(Request {
            version: asked,
            mode,
            action: action.clone(),
        });
        requests += 1;
        match result {
            Err(e) => {
                if session.mesh() != &before {
                    return Err(format!("{what}: refused ({e}) but the mesh changed"));
                }
                if stale
                    && !matches!(e, SessionError::Behind { .. })
                    && !matches!(action, Action::Sync)
                {
                    return Err(format!("{what}: a stale page got {e}"));
                }
            }
            Ok(reply) => {
                if stale && !matches!(action, Action::Sync) {
                    return Err(format!("{what}: a stale page's request was carried out"));
                }
                mirror
                    .apply(&reply.delta)
                    .map_err(|e| format!("{what}: {e}"))?;
                if reply.refused.is_some()
                    && !matches!(action, Action::Refine { .. })
                    && session.mesh() != &before
                {
                    return Err(format!(
                        "{what}: refused ({:?}) but the mesh changed",
                        reply.refused
                    ));
                }
                let changed = session.mesh() != &before;
                if changed && reply.version == version {
                    return Err(format!("{what}: the mesh changed, the version did not"));
                }
                version = reply.version;
            }
        }
        session
            .mesh()
            .check()
            .map_err(|r| format!("{what}: invalid mesh: {r}"))?;
        mirror
            .matches(session.mesh())
            .map_err(|e| format!("{what}: {e}"))?;
    }
    Ok(requests)
}
