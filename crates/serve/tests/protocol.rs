//! The page's protocol over real HTTP: every update form, refusals,
//! undo and redo, refinement slices, the side-by-side copy, files in and
//! out. After each reply the page's copy (rebuilt from deltas only) is
//! checked as a triangulation by `robust` directly, and compared with the
//! engine's mesh where the test can replay the same updates.

mod common;

use common::{model_of, open, start, Client, Model};
use petal_mesh::{DVec2, Mesh};
use petal_update::{Mode, Update};
use serde_json::{json, Value};

fn act(c: &mut Client, id: &str, model: &mut Model, body: Value) -> Value {
    let mut body = body;
    body["version"] = json!(model.version);
    let r = c.post(&format!("/api/session/{id}"), &body);
    assert_eq!(
        r.status,
        200,
        "{body}: {}",
        String::from_utf8_lossy(&r.body)
    );
    let v = r.json();
    model.apply(&v);
    model.check();
    v
}

/// A 6 x 6 grid with a little jitter, as a .node file.
fn grid_node() -> (String, Vec<DVec2>) {
    let pts: Vec<DVec2> = (0..36)
        .map(|i| {
            let (x, y) = ((i % 6) as f64, (i / 6) as f64);
            DVec2::new(
                x + 0.01 * ((i * 7 % 5) as f64),
                y + 0.013 * ((i * 3 % 4) as f64),
            )
        })
        .collect();
    let mut text = format!("{} 2 0 0\n", pts.len());
    for (i, p) in pts.iter().enumerate() {
        text.push_str(&format!("{} {} {}\n", i + 1, p.x, p.y));
    }
    (text, pts)
}

fn load(c: &mut Client, id: &str, model: &mut Model, name: &str, text: &str) -> Value {
    let r = c.raw(
        "POST",
        &format!("/api/session/{id}/load?name={name}"),
        &[("Content-Type", "text/plain")],
        text.as_bytes(),
    );
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    model.apply(&v);
    model.check();
    v
}

#[test]
fn every_update_form_keeps_the_page_copy_equal_to_the_engine() {
    let server = start(petal_serve::Config::default());
    let mut c = Client::new(server.address());
    let (id, mut model) = open(&mut c);
    model.check();
    let (text, pts) = grid_node();
    load(&mut c, &id, &mut model, "grid.node", &text);
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    assert!(model.same_mesh(&model_of(&mesh)));

    // The same updates on the engine and through the page, by slot.
    let d = Mode::Delaunay;
    let a = Mode::Any;
    let v = |m: &Mesh, i: u32| m.vertex(i as usize).unwrap();
    type Replay = Box<dyn Fn(&mut Mesh)>;
    let steps: Vec<(Value, Replay)> = vec![
        (
            json!({"op": "insert_vertex", "x": 2.5, "y": 2.5, "mode": "delaunay"}),
            Box::new(move |m| {
                m.insert_vertex(DVec2::new(2.5, 2.5), d).unwrap();
            }),
        ),
        (
            json!({"op": "insert_vertex", "x": 7.0, "y": 2.0, "mode": "any"}),
            Box::new(move |m| {
                m.insert_vertex(DVec2::new(7.0, 2.0), a).unwrap();
            }),
        ),
        (
            json!({"op": "delete_vertex", "v": 36, "mode": "any"}),
            Box::new(move |m| {
                m.delete_vertex(v(m, 36), a).unwrap();
            }),
        ),
        (
            json!({"op": "insert_edge", "a": 0, "b": 35, "mode": "any"}),
            Box::new(move |m| {
                m.insert_edge(v(m, 0), v(m, 35), a).unwrap();
            }),
        ),
        (
            json!({"op": "insert_closed_edge", "x1": 0.5, "y1": 4.4, "x2": 4.4, "y2": 0.6, "mode": "any"}),
            Box::new(move |m| {
                m.insert_closed_edge(DVec2::new(0.5, 4.4), DVec2::new(4.4, 0.6), a)
                    .unwrap();
            }),
        ),
        (
            json!({"op": "delete_closed_edge", "a": 0, "b": 1, "mode": "any"}),
            Box::new(move |m| {
                m.delete_closed_edge(v(m, 0), v(m, 1), a).unwrap();
            }),
        ),
        (
            json!({"op": "delete_vertex", "v": 5, "mode": "any"}),
            Box::new(move |m| {
                m.delete_vertex(v(m, 5), a).unwrap();
            }),
        ),
    ];
    for (body, engine) in steps {
        let reply = act(&mut c, &id, &mut model, body.clone());
        assert!(reply["refused"].is_null(), "{body}: {}", reply["refused"]);
        engine(&mut mesh);
        mesh.check().unwrap();
        assert!(model.same_mesh(&model_of(&mesh)), "after {body}");
        // An update's delta is local: far less than the whole mesh.
        let sent = reply["delta"]["triangles"].as_array().unwrap().len() / 5;
        assert!(sent < mesh.triangle_count(), "{body} sent {sent} triangles");
    }
}

#[test]
fn an_open_edge_goes_by_a_stabbing_segment_or_is_refused_with_the_reason() {
    let server = start(petal_serve::Config::default());
    let mut c = Client::new(server.address());
    let (id, mut model) = open(&mut c);
    let (text, _) = grid_node();
    load(&mut c, &id, &mut model, "grid.node", &text);
    // An interior edge: its two triangles make a convex quadrilateral in a
    // jittered grid, so a stabbing segment (the other diagonal) exists.
    let (a, b) = (7u32, 8u32);
    let before = model.clone();
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "delete_edge", "a": a, "b": b, "mode": "any"}),
    );
    assert!(reply["refused"].is_null(), "{}", reply["refused"]);
    let stab: Vec<u32> =
        serde_json::from_value(reply["highlight"]["stab"].clone()).expect("a stabbing segment");
    let p = |m: &Model, v: u32| {
        let q = m.vertices[&v];
        robust::Coord { x: q[0], y: q[1] }
    };
    let side = |u: u32, w: u32, x: u32| robust::orient2d(p(&model, u), p(&model, w), p(&model, x));
    assert!(
        side(a, b, stab[0]) * side(a, b, stab[1]) < 0.0,
        "the stab crosses the edge's line"
    );
    assert!(
        side(stab[0], stab[1], a) * side(stab[0], stab[1], b) < 0.0,
        "and the edge crosses the stab's"
    );
    let has_edge = |m: &Model, u: u32, w: u32| {
        m.triangles.values().any(|t| {
            let c = [t[0], t[1], t[2]];
            (0..3).any(|k| (c[k] == u && c[(k + 1) % 3] == w) || (c[k] == w && c[(k + 1) % 3] == u))
        })
    };
    assert!(has_edge(&before, a, b) && !has_edge(&model, a, b));
    assert!(has_edge(&model, stab[0], stab[1]));

    // A hull edge is in every triangulation: refused, with Savchenko's
    // reason, the edge named for the picture, and nothing changed.
    let hull_edge = model
        .triangles
        .values()
        .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
        .find(|&(u, w)| {
            !model.triangles.values().any(|t| {
                let c = [t[0], t[1], t[2]];
                (0..3).any(|k| c[k] == w && c[(k + 1) % 3] == u)
            })
        })
        .unwrap();
    let before = model.clone();
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "delete_edge", "a": hull_edge.0, "b": hull_edge.1, "mode": "any"}),
    );
    let refused = reply["refused"].as_str().expect("refused");
    assert!(
        refused.contains("every triangulation") && refused.contains("Fig. 3.4"),
        "{refused}"
    );
    assert_eq!(
        reply["highlight"]["unremovable"],
        json!([hull_edge.0, hull_edge.1])
    );
    assert_eq!(model, before);

    // Other refusals say why and change nothing either.
    for (body, says) in [
        (
            json!({"op": "insert_vertex", "x": 1.04, "y": 1.013, "mode": "any"}),
            "already",
        ),
        (
            json!({"op": "insert_vertex", "x": 2.5, "y": 2.5, "mode": "delaunay"}),
            "not Delaunay",
        ),
        (
            json!({"op": "insert_edge", "a": 3, "b": 3, "mode": "any"}),
            "two different vertices",
        ),
    ] {
        let before = model.clone();
        let reply = act(&mut c, &id, &mut model, body.clone());
        let refused = reply["refused"]
            .as_str()
            .unwrap_or_else(|| panic!("{body} was not refused"));
        assert!(refused.contains(says), "{body}: {refused}");
        assert_eq!(model, before);
    }
}

#[test]
fn undo_and_redo_walk_the_history_exactly() {
    let server = start(petal_serve::Config::default());
    let mut c = Client::new(server.address());
    let (id, mut model) = open(&mut c);
    let mut history = vec![model.shape()];
    for (x, y) in [(0.31, 0.42), (0.9, 0.15), (0.2, 1.1)] {
        act(
            &mut c,
            &id,
            &mut model,
            json!({"op": "insert_vertex", "x": x, "y": y}),
        );
        history.push(model.shape());
    }
    for k in (0..3).rev() {
        let reply = act(&mut c, &id, &mut model, json!({"op": "undo"}));
        assert_eq!(model.shape(), history[k]);
        assert_eq!(reply["status"]["redo"], json!(3 - k));
    }
    let reply = act(&mut c, &id, &mut model, json!({"op": "undo"}));
    assert_eq!(reply["refused"], json!("nothing to undo"));
    for shape in &history[1..] {
        act(&mut c, &id, &mut model, json!({"op": "redo"}));
        assert_eq!(&model.shape(), shape);
    }
    // A new change after an undo drops the redo entries.
    act(&mut c, &id, &mut model, json!({"op": "undo"}));
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "insert_vertex", "x": 0.5, "y": 0.5}),
    );
    assert_eq!(reply["status"]["redo"], json!(0));
}

/// The smallest angle of a triangle, in degrees.
fn smallest_angle(p: [[f64; 2]; 3]) -> f64 {
    (0..3)
        .map(|k| {
            let (a, b, c) = (p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            let u = [b[0] - a[0], b[1] - a[1]];
            let w = [c[0] - a[0], c[1] - a[1]];
            let cos = (u[0] * w[0] + u[1] * w[1]) / (u[0].hypot(u[1]) * w[0].hypot(w[1]));
            cos.clamp(-1.0, 1.0).acos().to_degrees()
        })
        .fold(180.0, f64::min)
}

#[test]
fn refinement_goes_in_slices_and_two_methods_compare_side_by_side() {
    let server = start(petal_serve::Config::default());
    let mut c = Client::new(server.address());
    let (id, mut model) = open(&mut c);
    // The classic algorithms (no relocation), whose counts compare below.
    let refine = |method: &str, steps: Option<u64>, resume: bool| json!({"op": "refine", "method": method, "min_angle": 30.0, "relocate": false, "steps": steps, "resume": resume});
    // The copy for the other method, from the same mesh.
    let r = c.post("/api/session", &json!({"fork": id}));
    assert_eq!(r.status, 200);
    let forked = r.json();
    let other = forked["id"].as_str().unwrap().to_string();
    let mut other_model = Model::default();
    other_model.apply(&forked);
    assert_eq!(other_model.shape(), model.shape());

    for (session, m, method) in [
        (&id, &mut model, "off_center"),
        (&other, &mut other_model, "circumcenter"),
    ] {
        let reply = act(&mut c, session, m, refine(method, Some(10), false));
        let counts: Vec<usize> =
            serde_json::from_value(reply["status"]["refine"]["steiner"].clone()).unwrap();
        assert_eq!(counts.iter().sum::<usize>(), 10, "{method}: {counts:?}");
        assert_eq!(reply["highlight"]["steiner"].as_array().unwrap().len(), 30);
        let mut reply = act(&mut c, session, m, refine(method, None, false));
        while reply["status"]["refine"]["done"] != json!(true) {
            assert!(reply["refused"].is_null(), "{}", reply["refused"]);
            reply = act(&mut c, session, m, refine(method, None, true));
        }
        let bad_flag = 1 << 4;
        assert_eq!(reply["status"]["refine"]["bad"], json!(0));
        for t in m.triangles.values() {
            assert_eq!(t[3] & bad_flag, 0, "a triangle is still marked bad");
            if t[3] & (1 << 3) == 0 {
                let corners = [t[0], t[1], t[2]].map(|v| m.vertices[&v]);
                assert!(smallest_angle(corners) > 29.999, "{method}: {corners:?}");
            }
        }
    }
    // Circumcentres add more points than off-centres on the same input.
    assert!(other_model.vertices.len() > model.vertices.len());
    // One undo takes back the whole run to the end (its first slice), the
    // next the ten points.
    act(&mut c, &id, &mut model, json!({"op": "undo"}));
    let reply = act(&mut c, &id, &mut model, json!({"op": "undo"}));
    assert_eq!(reply["status"]["refine"], Value::Null);
    assert_eq!(model.shape(), other_model_start(&mut c));
}

fn other_model_start(c: &mut Client) -> Vec<[[u64; 2]; 3]> {
    open(c).1.shape()
}

#[test]
fn files_go_in_and_come_out_in_triangles_formats() {
    let server = start(petal_serve::Config::default());
    let mut c = Client::new(server.address());
    let (id, mut model) = open(&mut c);
    let r = c.get(&format!("/api/session/{id}/download/flower.node"));
    assert_eq!(r.status, 200);
    assert!(r.headers["content-disposition"].contains("flower.node"));
    let node = String::from_utf8(r.body).unwrap();
    let nodes = petal_io::triangle::parse_node(&node, "flower.node").unwrap();
    assert_eq!(nodes.points.len(), model.vertices.len());
    let r = c.get(&format!("/api/session/{id}/download/flower.ele"));
    let ele =
        petal_io::triangle::parse_ele(std::str::from_utf8(&r.body).unwrap(), "flower.ele", &nodes)
            .unwrap();
    let domain = model
        .triangles
        .values()
        .filter(|t| t[3] & (1 << 3) == 0)
        .count();
    assert_eq!(ele.triangles.len(), domain);
    let r = c.get(&format!("/api/session/{id}/download/flower.svg"));
    assert_eq!(r.headers["content-type"], "image/svg+xml");
    let r = c.get(&format!("/api/session/{id}/download/flower.poly"));
    let poly = String::from_utf8(r.body).unwrap();
    // The .poly saved opens again as the same domain.
    load(&mut c, &id, &mut model, "again.poly", &poly);
    assert_eq!(
        model
            .triangles
            .values()
            .filter(|t| t[3] & (1 << 3) == 0)
            .count(),
        domain
    );
    // A file the readers refuse is a 422 with the reader's message, and
    // the mesh stays.
    let before = model.clone();
    let r = c.raw(
        "POST",
        &format!("/api/session/{id}/load?name=bad.node"),
        &[],
        b"3 2 0 0\n1 0 0\n2 1 x\n",
    );
    assert_eq!(r.status, 422);
    assert!(r.error().contains("bad.node"), "{}", r.error());
    let r = c.get(&format!("/api/session/{id}/download/flower.exe"));
    assert_eq!(r.status, 404);
    let reply = act(&mut c, &id, &mut model, json!({"op": "sync"}));
    assert_eq!(reply["delta"]["full"], json!(true));
    assert_eq!(model.shape(), before.shape());
}

#[test]
fn a_deleted_hull_vertex_shows_the_lids_of_the_three_coins_scan() {
    let server = start(petal_serve::Config::default());
    let mut c = Client::new(server.address());
    let (id, mut model) = open(&mut c);
    let (text, _) = grid_node();
    load(&mut c, &id, &mut model, "grid.node", &text);
    let hull = |m: &Model| -> std::collections::HashSet<(u32, u32)> {
        let directed: std::collections::HashSet<(u32, u32)> = m
            .triangles
            .values()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .collect();
        directed
            .iter()
            .copied()
            .filter(|&(a, b)| !directed.contains(&(b, a)))
            .collect()
    };
    let before = hull(&model);
    // Vertex 0, the grid's corner: its neighbours on the hull are joined
    // by the new hull edges (lids) over the chain it leaves.
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "delete_vertex", "v": 0, "mode": "any"}),
    );
    assert!(reply["refused"].is_null(), "{}", reply["refused"]);
    let lids: Vec<[u32; 2]> = serde_json::from_value(reply["highlight"]["lids"].clone()).unwrap();
    assert!(!lids.is_empty());
    let after = hull(&model);
    for [a, b] in &lids {
        assert!(after.contains(&(*a, *b)), "lid {a} {b} is not a hull edge");
        assert!(
            !before.contains(&(*a, *b)),
            "lid {a} {b} was a hull edge before"
        );
    }
    let new_edges: Vec<_> = after.difference(&before).collect();
    assert_eq!(new_edges.len(), lids.len(), "every new hull edge is a lid");
    // An interior update changes no hull edge.
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "insert_vertex", "x": 2.3, "y": 2.6}),
    );
    assert_eq!(reply["highlight"]["lids"], json!([]));
}

#[test]
fn a_constraint_removed_in_delaunay_form_shows_its_flips() {
    let server = start(petal_serve::Config::default());
    let mut c = Client::new(server.address());
    let (id, mut model) = open(&mut c);
    let (text, _) = grid_node();
    load(&mut c, &id, &mut model, "grid.node", &text);
    let delaunay = model.shape();
    // The long diagonal as a constraint, then without it: Lawson's flips
    // take the mesh back to the Delaunay one (unique: no four points of
    // the jittered grid are cocircular).
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "insert_edge", "a": 0, "b": 35, "mode": "delaunay"}),
    );
    assert!(reply["refused"].is_null(), "{}", reply["refused"]);
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "delete_edge", "a": 0, "b": 35, "mode": "delaunay"}),
    );
    assert!(reply["refused"].is_null(), "{}", reply["refused"]);
    let flips: Vec<[u32; 2]> = serde_json::from_value(reply["highlight"]["flips"].clone()).unwrap();
    assert!(!flips.is_empty(), "no flip shown");
    let edges: std::collections::HashSet<(u32, u32)> = model
        .triangles
        .values()
        .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
        .map(|(a, b)| (a.min(b), a.max(b)))
        .collect();
    for [a, b] in &flips {
        assert!(
            edges.contains(&((*a).min(*b), (*a).max(*b))),
            "flip {a} {b} is no edge"
        );
    }
    assert_eq!(model.shape(), delaunay);
    // An update without flips shows none.
    let reply = act(
        &mut c,
        &id,
        &mut model,
        json!({"op": "insert_vertex", "x": 2.3, "y": 2.6, "mode": "any"}),
    );
    assert_eq!(reply["highlight"]["flips"], json!([]));
}
