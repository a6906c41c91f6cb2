//! Sequences the `serve` fuzzer found, replayed on a session; each test is
//! named after what it found.

use petal_mesh::{DVec2, Mesh};
use petal_serve::protocol::{Action, MethodName, ModeName, Request};
use petal_serve::session::Session;

fn replay(points: &[(f64, f64)], requests: Vec<(Action, ModeName)>) -> Session {
    let pts: Vec<DVec2> = points.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let mut session = Session::new(mesh, "fixture".into());
    let mut version = session.full().version;
    for (i, (action, mode)) in requests.into_iter().enumerate() {
        let what = format!("request {i}: {action:?}");
        if let Ok(reply) = session.apply(Request {
            version,
            mode,
            action,
        }) {
            version = reply.version;
        }
        session
            .mesh()
            .check()
            .unwrap_or_else(|r| panic!("{what}: {r}"));
    }
    session
}

/// Found by the serve fuzzer (seed 1797618312154651918): in a cluster
/// 1e-9 wide, a subsegment split at a point rounding put off its line
/// carved a cavity all the way round vertex 6, and the star left it
/// without triangles. The star check now refuses a cavity with a vertex
/// inside (`Refusal::VertexOrphaned`) and the split is reported.
#[test]
fn acute_refinement_after_edits_in_a_1e_9_cluster_keeps_every_vertex_linked() {
    use Action::*;
    use ModeName::{Any, Delaunay};
    let refine = |method, min_angle, steps| Refine {
        method,
        min_angle,
        max_angle: None,
        max_area: None,
        // As when it was found: relocation then came with aCute only.
        relocate: matches!(method, MethodName::Acute),
        steps: Some(steps),
        resume: false,
    };
    let closed = |x1, y1, x2, y2| InsertClosedEdge { x1, y1, x2, y2 };
    let at = |x, y| InsertVertex { x, y };
    replay(
        &[
            (7.601833171858065, 6.297514170938107),
            (7.601833172858065, 6.2975141669381065),
            (7.601833176858064, 6.297514170938107),
        ],
        vec![
            (refine(MethodName::Circumcenter, 20.0, 5), Any),
            (DeleteVertex { v: 1 }, Delaunay),
            (at(7.609821784977887, 6.299898079292183), Delaunay),
            (
                closed(
                    7.601833172608065,
                    6.297514167938107,
                    7.601833172358065,
                    6.297514168938107,
                ),
                Delaunay,
            ),
            (
                closed(
                    7.601833174858065,
                    6.297514168938107,
                    7.601833173858065,
                    6.297514167938107,
                ),
                Any,
            ),
            (at(7.60317195972247, 6.297648716514109), Delaunay),
            (Undo, Delaunay),
            (at(7.601833173858065, 6.297514167938107), Delaunay),
            (at(7.601833172858065, 6.2975141669381065), Delaunay),
            (
                closed(
                    7.601833176858064,
                    6.297514170938107,
                    7.601833172858065,
                    6.2975141669381065,
                ),
                Any,
            ),
            (at(7.601833175858064, 6.297514169938107), Delaunay),
            (Sync, Any),
            (at(7.601833171858065, 6.297514170938107), Any),
            (Sync, Delaunay),
            (InsertEdge { a: 5, b: 4 }, Any),
            (at(7.601833173858065, 6.297514167938107), Delaunay),
            (Redo, Any),
            (
                closed(
                    7.601833173108065,
                    6.297514170938107,
                    7.601833174858065,
                    6.297514168938107,
                ),
                Delaunay,
            ),
            (DeleteEdge { a: 7, b: 6 }, Delaunay),
            (
                closed(
                    7.601833171858065,
                    6.297514170938107,
                    7.601833174358065,
                    6.297514170938107,
                ),
                Delaunay,
            ),
            (refine(MethodName::Acute, 33.0, 19), Any),
        ],
    );
}
