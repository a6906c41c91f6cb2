//! The page in a real browser (Debian's chromium, headless, over
//! WebDriver): every interaction by mouse, the drawn copy checked against
//! the server's mesh after each, refinement steps, the side-by-side view,
//! and the figures the targets ask for. Screenshots go to
//! `target/browser-screenshots/`.

mod browser;
mod common;

use browser::{Browser, TempDir};
use common::{start, Client, Model};
use fantoccini::actions::{InputSource, KeyAction, KeyActions, MouseActions, PointerAction};
use fantoccini::actions::{MOUSE_BUTTON_LEFT, MOUSE_BUTTON_RIGHT};
use fantoccini::key::Key;
use fantoccini::Locator;
use serde_json::{json, Value};

/// The triangles as sorted corner coordinates with their flags (the
/// hull bits left out), from the page's `petal.triangles()`.
fn page_shape(v: &Value) -> Vec<(Vec<[u64; 2]>, u64)> {
    let xy = |p: &Value| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()];
    shape(
        v.as_array()
            .unwrap()
            .iter()
            .map(|t| ([xy(&t[0]), xy(&t[1]), xy(&t[2])], t[3].as_u64().unwrap())),
    )
}

fn model_shape(m: &Model) -> Vec<(Vec<[u64; 2]>, u64)> {
    shape(
        m.triangles
            .values()
            .map(|t| ([0, 1, 2].map(|k| m.vertices[&t[k]]), u64::from(t[3]))),
    )
}

/// Triangles as sorted corner coordinates (bits, with -0 as 0: WebDriver's
/// JSON writes -0 as 0) and their flags without the hull bits, sorted.
fn shape(triangles: impl Iterator<Item = ([[f64; 2]; 3], u64)>) -> Vec<(Vec<[u64; 2]>, u64)> {
    let mut out: Vec<(Vec<[u64; 2]>, u64)> = triangles
        .map(|(corners, flags)| {
            let mut c: Vec<[u64; 2]> = corners
                .iter()
                .map(|p| [(p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits()])
                .collect();
            c.sort();
            (c, flags & 0b1_1111)
        })
        .collect();
    out.sort();
    out
}

/// The server's mesh of the page's session, fetched over HTTP, against
/// what the page holds and draws; returns the server's copy.
async fn check_page_against_server(b: &Browser, server: &mut Client, pane: usize) -> Model {
    b.settled().await;
    let id = b
        .js(&format!("return window.petal.panes[{pane}].id;"))
        .await;
    let r = server.post(
        &format!("/api/session/{}", id.as_str().unwrap()),
        &json!({"op": "sync", "version": 0}),
    );
    assert_eq!(r.status, 200, "{id}: {}", String::from_utf8_lossy(&r.body));
    let mut model = Model::default();
    model.apply(&r.json());
    model.check();
    let page = b
        .js(&format!("return window.petal.triangles({pane});"))
        .await;
    let (page, server) = (page_shape(&page), model_shape(&model));
    if page != server {
        let only_page: Vec<_> = page.iter().filter(|t| !server.contains(t)).collect();
        let only_server: Vec<_> = server.iter().filter(|t| !page.contains(t)).collect();
        panic!(
            "the page's copy differs from the server's mesh: {} triangles only on the page, {} only on the server; first {:?} / {:?}",
            only_page.len(),
            only_server.len(),
            only_page.first(),
            only_server.first()
        );
    }
    model
}

async fn status(b: &Browser) -> Value {
    b.js("return window.petal.panes[0].status;").await
}

async fn message(b: &Browser) -> (String, String) {
    let v = b
        .js("const m = document.getElementById('message'); return [m.textContent, m.className];")
        .await;
    (
        v[0].as_str().unwrap().to_string(),
        v[1].as_str().unwrap().to_string(),
    )
}

fn grid_file(dir: &TempDir) -> std::path::PathBuf {
    let mut text = String::from("36 2 0 0\n");
    for i in 0..36 {
        let (x, y) = ((i % 6) as f64, (i / 6) as f64);
        let (x, y) = (
            x + 0.01 * ((i * 7 % 5) as f64),
            y + 0.013 * ((i * 3 % 4) as f64),
        );
        text.push_str(&format!("{} {x} {y}\n", i + 1));
    }
    let path = dir.0.join("grid.node");
    std::fs::write(&path, text).unwrap();
    path
}

fn has_edge(m: &Model, a: [f64; 2], b: [f64; 2]) -> bool {
    let slot = |p: [f64; 2]| m.vertices.iter().find(|(_, &q)| q == p).map(|(&s, _)| s);
    let (Some(a), Some(b)) = (slot(a), slot(b)) else {
        return false;
    };
    m.triangles.values().any(|t| {
        let c = [t[0], t[1], t[2]];
        (0..3).any(|k| (c[k] == a && c[(k + 1) % 3] == b) || (c[k] == b && c[(k + 1) % 3] == a))
    })
}

/// An interior edge (two triangles on it, a convex quadrilateral) with
/// both ends above slot 5,
/// whose midpoint is well away from the segment `p q` and from `avoid`:
/// the ends' positions.
fn interior_edge(m: &Model, p: [f64; 2], q: [f64; 2], avoid: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let directed: std::collections::HashSet<(u32, u32)> = m
        .triangles
        .values()
        .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
        .collect();
    let away = |x: [f64; 2]| {
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        let along = ((x[0] - p[0]) * dx + (x[1] - p[1]) * dy) / (dx * dx + dy * dy);
        let t = along.clamp(0.0, 1.0);
        let line = ((x[0] - p[0] - t * dx).powi(2) + (x[1] - p[1] - t * dy).powi(2)).sqrt();
        line > 0.4 && avoid.iter().all(|a| (a[0] - x[0]).hypot(a[1] - x[1]) > 1.0)
    };
    // The apex across each directed edge, for the flip test: the edge's
    // quadrilateral is strictly convex, so the other diagonal stabs it.
    let apex: std::collections::HashMap<(u32, u32), u32> = m
        .triangles
        .values()
        .flat_map(|t| {
            [
                ((t[0], t[1]), t[2]),
                ((t[1], t[2]), t[0]),
                ((t[2], t[0]), t[1]),
            ]
        })
        .collect();
    let point = |v: u32| robust::Coord {
        x: m.vertices[&v][0],
        y: m.vertices[&v][1],
    };
    let convex = |a: u32, b: u32| {
        let (c, d) = (apex[&(a, b)], apex[&(b, a)]);
        robust::orient2d(point(c), point(d), point(a))
            * robust::orient2d(point(c), point(d), point(b))
            < 0.0
    };
    let mut edges: Vec<(u32, u32)> = directed
        .iter()
        .copied()
        .filter(|&(a, b)| a < b && a > 5 && directed.contains(&(b, a)) && convex(a, b))
        .collect();
    edges.sort();
    edges
        .into_iter()
        .map(|(a, b)| (m.vertices[&a], m.vertices[&b]))
        .find(|&(a, b)| away([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]))
        .expect("an interior edge")
}

async fn open_file(b: &Browser, path: &std::path::Path, vertices: u64) {
    let input = b.client.find(Locator::Css("#open")).await.unwrap();
    input.send_keys(&path.display().to_string()).await.unwrap();
    b.until(
        "the file to open",
        &format!("const s = window.petal.panes[0].status; return !!s && s.vertices === {vertices} && !!window.petal.panes[0].stats.lastLoadMs;"),
    )
    .await;
    b.settled().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_update_by_mouse_is_drawn_as_the_server_has_it() {
    let server = start(petal_serve::Config::default());
    let mut http = Client::new(server.address());
    let b = Browser::start(1200, 800).await;
    b.open_page(server.address()).await;
    check_page_against_server(&b, &mut http, 0).await;
    b.screenshot("01-opened-sample").await;

    // A file dropped on the page opens (the drop event a person's drag
    // makes, with the file in its DataTransfer).
    let files = TempDir::new("page-files");
    let text = std::fs::read_to_string(grid_file(&files)).unwrap();
    b.client
        .execute(
            "const dt = new DataTransfer(); dt.items.add(new File([arguments[0]], 'grid.node')); \
             document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true })); return true;",
            vec![json!(text)],
        )
        .await
        .unwrap();
    b.until(
        "the dropped file",
        "const s = window.petal.panes[0].status; return !!s && s.vertices === 36;",
    )
    .await;
    b.settled().await;
    assert_eq!(
        b.js("return document.getElementById('file').textContent;")
            .await,
        json!("grid.node")
    );
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert_eq!(m.vertices.len(), 36);

    // Click in empty space (off every edge): a vertex, drawn where it was
    // clicked.
    let p = [2.25, 2.6];
    b.click(b.at(0, p).await).await;
    b.until(
        "the vertex",
        "return window.petal.panes[0].status.vertices === 37;",
    )
    .await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    let (slot, &q) = m.vertices.iter().max_by_key(|(&s, _)| s).unwrap();
    assert!(
        (q[0] - p[0]).abs() < 0.05 && (q[1] - p[1]).abs() < 0.05,
        "inserted at {q:?}"
    );
    let pixel = b
        .js(&format!(
            "return window.petal.pixelAt(0, {}, {});",
            q[0], q[1]
        ))
        .await;
    let dark = (0..3).all(|k| pixel[k].as_u64().unwrap() < 120);
    assert!(dark, "no vertex drawn at the click: {pixel}");
    b.screenshot("02-insert-vertex").await;

    // Click the vertex: deleted.
    b.click(b.at(0, q).await).await;
    b.until(
        "the deletion",
        "return window.petal.panes[0].status.vertices === 36;",
    )
    .await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert!(!m.vertices.contains_key(slot) || m.vertices[slot] != q);
    b.screenshot("03-delete-vertex").await;

    // Delaunay form: drag a constraint across the grid, then click it: its
    // removal is undone by Lawson's flips, drawn dashed blue.
    // (From vertex 1 to 34: off the grid's diagonals, along which the
    // jittered vertices lie within a pixel or two of each other's edges.)
    let delaunay_grid = model_shape(&m);
    let (v1, v34) = (m.vertices[&1], m.vertices[&34]);
    b.drag(MOUSE_BUTTON_LEFT, b.at(0, v1).await, b.at(0, v34).await, 12)
        .await;
    b.settled().await;
    let c = check_page_against_server(&b, &mut http, 0).await;
    assert!(has_edge(&c, v1, v34), "the constraint is not in the mesh");
    b.screenshot("03a-insert-constraint").await;
    let mid = [(v1[0] + v34[0]) / 2.0, (v1[1] + v34[1]) / 2.0];
    b.click(b.at(0, mid).await).await;
    b.settled().await;
    let flips = b
        .js("const h = window.petal.panes[0].highlight; return h ? h.flips.length : -1;")
        .await;
    assert!(
        flips.as_i64().unwrap() > 0,
        "no flip shown: {flips} {:?}",
        message(&b).await
    );
    b.screenshot("03b-constraint-removed-by-flips").await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert_eq!(model_shape(&m), delaunay_grid);

    // Any triangulation from here: the three-coins forms.
    b.client
        .find(Locator::Css("#mode"))
        .await
        .unwrap()
        .select_by_value("any")
        .await
        .unwrap();

    // Drag from vertex to vertex: an edge across the grid.
    let (v0, v35) = (m.vertices[&0], m.vertices[&35]);
    b.drag(MOUSE_BUTTON_LEFT, b.at(0, v0).await, b.at(0, v35).await, 12)
        .await;
    b.settled().await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert!(has_edge(&m, v0, v35), "the dragged edge is not in the mesh");
    b.screenshot("04-insert-edge").await;

    // Click an interior edge: deleted by a stabbing segment, highlighted.
    let (a, c) = interior_edge(&m, v0, v35, &[]);
    let mid = [(a[0] + c[0]) / 2.0, (a[1] + c[1]) / 2.0];
    b.click(b.at(0, mid).await).await;
    b.settled().await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert_eq!(message(&b).await.1, "", "{:?}", message(&b).await);
    assert!(!has_edge(&m, a, c), "the clicked edge is still there");
    let stab = b
        .js("return window.petal.panes[0].highlight && window.petal.panes[0].highlight.stab;")
        .await;
    assert!(stab.is_array(), "no stabbing segment shown: {stab}");
    b.screenshot("05-delete-edge-by-stabbing-segment").await;

    // A hull edge cannot go: the refusal is shown, nothing changes.
    let (h0, h1) = (m.vertices[&1], m.vertices[&2]);
    assert!(has_edge(&m, h0, h1));
    let before = model_shape(&m);
    b.click(
        b.at(0, [(h0[0] + h1[0]) / 2.0, (h0[1] + h1[1]) / 2.0])
            .await,
    )
    .await;
    b.until(
        "the refusal",
        "return document.getElementById('message').className === 'refused';",
    )
    .await;
    let (text, _) = message(&b).await;
    assert!(
        text.contains("every triangulation") && text.contains("Fig. 3.4"),
        "{text}"
    );
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert_eq!(model_shape(&m), before);
    b.screenshot("06-refusal-fig-3-4").await;

    // Shift-click an edge: deleted with both its ends.
    let (e0, e1) = interior_edge(&m, v0, v35, &[mid]);
    let at = b
        .at(0, [(e0[0] + e1[0]) / 2.0, (e0[1] + e1[1]) / 2.0])
        .await;
    let keys = KeyActions::new("keys".into())
        .then(KeyAction::Down {
            value: Key::Shift.into(),
        })
        .pause(std::time::Duration::from_millis(0))
        .pause(std::time::Duration::from_millis(0))
        .then(KeyAction::Up {
            value: Key::Shift.into(),
        });
    let mouse = MouseActions::new("mouse".into())
        .then(PointerAction::MoveTo {
            duration: None,
            x: at.0,
            y: at.1,
        })
        .then(PointerAction::Down {
            button: MOUSE_BUTTON_LEFT,
        })
        .then(PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        })
        .pause(std::time::Duration::from_millis(0));
    b.client
        .perform_actions(fantoccini::actions::Actions::from(keys).and(mouse))
        .await
        .unwrap();
    b.client.release_actions().await.unwrap();
    b.until(
        "the closed edge deletion",
        "return window.petal.panes[0].status.vertices === 34;",
    )
    .await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert!(!m.vertices.values().any(|&p| p == e0 || p == e1));
    b.screenshot("07-delete-closed-edge").await;

    // Drag in empty space: an edge between two new points.
    let (p1, p2) = ([0.5, 4.5], [4.5, 0.55]);
    b.drag(MOUSE_BUTTON_LEFT, b.at(0, p1).await, b.at(0, p2).await, 12)
        .await;
    b.until(
        "the closed edge",
        "return window.petal.panes[0].status.vertices === 36;",
    )
    .await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    let news: Vec<[f64; 2]> = m
        .vertices
        .values()
        .copied()
        .filter(|p| (p[0] - 0.5).abs() < 0.05 || (p[0] - 4.5).abs() < 0.05)
        .collect();
    assert!(news.len() >= 2);
    b.screenshot("08-insert-closed-edge").await;

    // Click a hull corner (any form): the three-coins scan's lids join its
    // neighbours, over the pockets it fills; then undo it.
    let corner = m.vertices[&30];
    let before_corner = model_shape(&m);
    b.click(b.at(0, corner).await).await;
    b.settled().await;
    let lids = b
        .js("const h = window.petal.panes[0].highlight; return h ? h.lids.length : -1;")
        .await;
    assert!(lids.as_i64().unwrap() > 0, "no lid shown: {lids}");
    let after_corner = check_page_against_server(&b, &mut http, 0).await;
    assert!(!after_corner.vertices.values().any(|&p| p == corner));
    b.screenshot("08b-delete-hull-vertex-lids-and-pockets")
        .await;
    b.press("#undo").await;
    b.settled().await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert_eq!(
        model_shape(&m),
        before_corner,
        "undo gave back another mesh"
    );

    // Undo and redo by the buttons.
    let after = model_shape(&m);
    b.press("#undo").await;
    b.until(
        "the undo",
        "return window.petal.panes[0].status.vertices === 34;",
    )
    .await;
    check_page_against_server(&b, &mut http, 0).await;
    b.press("#redo").await;
    b.until(
        "the redo",
        "return window.petal.panes[0].status.vertices === 36;",
    )
    .await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert_eq!(model_shape(&m), after);

    // Pan with the right button and zoom with the wheel keep the mesh.
    let centre = b.at(0, [2.5, 2.5]).await;
    b.drag(
        MOUSE_BUTTON_RIGHT,
        centre,
        (centre.0 + 120.0, centre.1 + 40.0),
        8,
    )
    .await;
    let moved = b.at(0, [2.5, 2.5]).await;
    assert!(
        (moved.0 - centre.0 - 120.0).abs() < 2.0 && (moved.1 - centre.1 - 40.0).abs() < 2.0,
        "{centre:?} -> {moved:?}"
    );
    check_page_against_server(&b, &mut http, 0).await;
    b.screenshot("09-panned").await;
    b.close().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn refinement_steps_and_two_methods_side_by_side() {
    let server = start(petal_serve::Config::default());
    let mut http = Client::new(server.address());
    let b = Browser::start(1400, 800).await;
    b.open_page(server.address()).await;
    let start_vertices = status(&b).await["vertices"].as_u64().unwrap();

    b.press("#step10").await;
    b.until("ten points", "const r = window.petal.panes[0].status.refine; return !!r && r.steiner.reduce((a, b) => a + b, 0) === 10;").await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    let bad = m
        .triangles
        .values()
        .filter(|t| t[3] & (1 << 4) != 0)
        .count();
    assert!(bad > 0, "no bad triangle is marked after ten points");
    b.screenshot("10-refine-ten-points").await;

    b.press("#step-all").await;
    b.until(
        "the end",
        "const r = window.petal.panes[0].status.refine; return !!r && r.done;",
    )
    .await;
    let m = check_page_against_server(&b, &mut http, 0).await;
    assert_eq!(
        m.triangles
            .values()
            .filter(|t| t[3] & (1 << 4) != 0)
            .count(),
        0
    );
    let s = status(&b).await;
    assert!(s["refine"]["min_angle"].as_f64().unwrap() >= 30.0, "{s}");
    assert!(s["vertices"].as_u64().unwrap() > start_vertices);
    b.screenshot("11-refined-to-the-end").await;

    // Back to the start, then two methods beside each other, stopped after
    // the same numbers of Steiner points.
    for _ in 0..2 {
        b.press("#undo").await;
        b.settled().await;
    }
    assert_eq!(
        status(&b).await["vertices"].as_u64().unwrap(),
        start_vertices
    );
    b.client
        .find(Locator::Css("#method"))
        .await
        .unwrap()
        .select_by_value("acute")
        .await
        .unwrap();
    b.press("#compare").await;
    b.until(
        "the second pane",
        "return !!window.petal.panes[1].id && window.petal.panes[1].tslots > 0;",
    )
    .await;
    for _ in 0..3 {
        b.press("#step10").await;
        b.settled().await;
    }
    let counts = b
        .js("return window.petal.panes.map(p => p.status.refine.steiner.reduce((a, b) => a + b, 0));")
        .await;
    assert_eq!(counts, json!([30, 30]));
    let left = check_page_against_server(&b, &mut http, 0).await;
    let right = check_page_against_server(&b, &mut http, 1).await;
    assert_ne!(
        model_shape(&left),
        model_shape(&right),
        "the two methods placed the same points"
    );
    b.screenshot("12-acute-beside-circumcentres-30-points")
        .await;
    b.close().await;
}

/// Uniform points in the unit square as a .node file.
fn random_node(dir: &TempDir, n: usize, seed: u64) -> std::path::PathBuf {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut text = String::with_capacity(n * 44);
    text.push_str(&format!("{n} 2 0 0\n"));
    for i in 0..n {
        text.push_str(&format!("{} {} {}\n", i + 1, next(), next()));
    }
    let path = dir.0.join(format!("uniform-{n}.node"));
    std::fs::write(&path, text).unwrap();
    path
}

/// A click at a mesh point that makes the left pane's vertex count
/// `expected`: click to redrawn frame, and its parts (request, redraw, hit
/// test), in milliseconds.
async fn timed_click(b: &Browser, q: [f64; 2], expected: u64) -> (f64, (f64, f64, f64)) {
    b.js("window.petal.panes[0].stats.lastUpdateMs = null; return true;")
        .await;
    b.click(b.at(0, q).await).await;
    b.until(
        "the update",
        &format!("const p = window.petal.panes[0]; return p.status.vertices === {expected} && p.stats.lastUpdateMs !== null;"),
    )
    .await;
    let s = b
        .js("const s = window.petal.panes[0].stats; return [s.lastUpdateMs, s.lastRequestMs, s.lastDrawMs, s.lastHitMs];")
        .await;
    let ms = |k: usize| s[k].as_f64().unwrap();
    (ms(0), (ms(1), ms(2), ms(3)))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The targets' figures, reported (not asserted: the machine is shared):
/// click to redrawn frame on a 1e5-vertex mesh, and frame times while a
/// 1e6-triangle mesh pans.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn figures_update_and_pan_on_large_meshes() {
    let server = start(petal_serve::Config::default());
    let b = Browser::start(1200, 800).await;
    b.open_page(server.address()).await;
    let files = TempDir::new("page-figures");
    let mut report = String::new();

    open_file(&b, &random_node(&files, 100_000, 7), 100_000).await;
    let load = b.js("return window.petal.panes[0].stats.lastLoadMs;").await;
    // Clicks on vertices (at this zoom every click is near one): each
    // deletes it. Then zoomed in, clicks in empty triangles: each inserts.
    let mut updates = Vec::new();
    let mut parts = Vec::new();
    let mut expected = 100_000u64;
    for k in 0..5 {
        let v = b
            .js(&format!("const p = window.petal.panes[0]; let v = {}; while (!p.valive[v]) v++; return p.xy(v);", 1000 + 7919 * k))
            .await;
        let q = [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()];
        expected -= 1;
        let (total, split) = timed_click(&b, q, expected).await;
        updates.push(total);
        parts.push(split);
    }
    b.js("const p = window.petal.panes[0]; const [x, y] = p.toWorld(p.section.clientWidth / 2, p.section.clientHeight / 2); p.view.scale *= 40; const [nx, ny] = p.toWorld(p.section.clientWidth / 2, p.section.clientHeight / 2); p.view.ox += x - nx; p.view.oy += y - ny; p.draw(); return true;").await;
    for _ in 0..5 {
        // The centroid of a visible triangle that no click target is near.
        let target = b
            .js("const p = window.petal.panes[0]; for (let t = 0; t < p.tslots; t++) { if (!p.talive[t]) continue; const c = [0, 1, 2].map(k => p.xy(p.tri[3 * t + k])); const x = (c[0][0] + c[1][0] + c[2][0]) / 3, y = (c[0][1] + c[1][1] + c[2][1]) / 3; const [sx, sy] = p.toScreen(x, y); if (sx < 50 || sy < 50 || sx > p.section.clientWidth - 50 || sy > p.section.clientHeight - 50) continue; const h = p.hit(sx, sy); if (h.vertex === null && !h.edge) return [x, y]; } return null;")
            .await;
        let q = [target[0].as_f64().unwrap(), target[1].as_f64().unwrap()];
        expected += 1;
        let (total, split) = timed_click(&b, q, expected).await;
        updates.push(total);
        parts.push(split);
    }
    let delta = b.js("return window.petal.panes[0].highlight ? window.petal.panes[0].highlight.added.length : -1;").await;
    report.push_str(&format!(
        "1e5 vertices: opened in {:.0} ms; click to redrawn frame (5 deletions, then 5 insertions zoomed in), median {:.1} ms (hit test median {:.1} ms, request and reply median {:.1} ms, region redrawn median {:.1} ms; all: {}); the last update sent {} triangles\n",
        load.as_f64().unwrap(),
        median(updates.clone()),
        median(parts.iter().map(|p| p.2).collect()),
        median(parts.iter().map(|p| p.0).collect()),
        median(parts.iter().map(|p| p.1).collect()),
        updates.iter().map(|u| format!("{u:.1}")).collect::<Vec<_>>().join(", "),
        delta
    ));

    // The last insertion, redrawn at the cost of the change, highlighted.
    b.screenshot("13-uniform-1e5-zoomed-insertion").await;
    b.js("window.petal.panes[0].fit(); return true;").await;
    b.screenshot("14-uniform-1e5-after-updates").await;
    open_file(&b, &random_node(&files, 500_000, 11), 500_000).await;
    let load = b.js("return window.petal.panes[0].stats.lastLoadMs;").await;
    let triangles = status(&b).await["triangles"].as_u64().unwrap();
    b.until("the drawing", "return !window.petal.panes[0].drawing;")
        .await;
    let full = b.js("return window.petal.panes[0].stats.lastDrawMs;").await;
    let full_slice = b
        .js("return window.petal.panes[0].stats.longestSliceMs;")
        .await;
    b.js("window.petal.panes[0].stats.frames = []; return true;")
        .await;
    let centre = b.at(0, [0.5, 0.5]).await;
    b.drag(
        MOUSE_BUTTON_RIGHT,
        centre,
        (centre.0 + 200.0, centre.1 + 80.0),
        30,
    )
    .await;
    b.until(
        "the drawing after the pan",
        "return !window.petal.panes[0].drawing;",
    )
    .await;
    let settle_slice = b
        .js("return window.petal.panes[0].stats.longestSliceMs;")
        .await;
    let frames = b.js("return window.petal.panes[0].stats.frames;").await;
    let quick: Vec<f64> = frames
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["quick"] == json!(true))
        .map(|f| f["ms"].as_f64().unwrap())
        .collect();
    let settle: Vec<f64> = frames
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["quick"] == json!(false))
        .map(|f| f["ms"].as_f64().unwrap())
        .collect();
    assert!(!quick.is_empty(), "the pan drew no frame");
    report.push_str(&format!(
        "{triangles} triangles: opened in {:.0} ms (full drawing {:.0} ms in slices, the longest {:.0} ms); pan frames: {} drawn, median {:.1} ms, max {:.1} ms; redrawn after the pan in {:.0} ms (longest slice {:.0} ms)\n",
        load.as_f64().unwrap(),
        full.as_f64().unwrap(),
        full_slice.as_f64().unwrap_or(f64::NAN),
        quick.len(),
        median(quick.clone()),
        quick.iter().cloned().fold(0.0, f64::max),
        settle.last().copied().unwrap_or(f64::NAN),
        settle_slice.as_f64().unwrap_or(f64::NAN)
    ));
    b.screenshot("15-uniform-1e6-triangles-panned").await;
    eprint!("{report}");
    let dir = browser::screenshot_dir();
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("figures.txt"), &report).unwrap();
    b.close().await;
}
