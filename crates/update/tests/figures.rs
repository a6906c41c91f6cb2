//! Savchenko's Figures 2.0, 2.1, 3.1 and 3.2 on a small point set, each as an
//! SVG snapshot before and after the update (what changed drawn in red)
//! and as the canonical text of the result.

use petal_io::svg::{mesh_canvas, SvgCanvas, SvgOptions};
use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;
use petal_update::{Mode, Update};

fn base() -> Mesh {
    let p: Vec<DVec2> = [
        (0.0, 0.0),
        (4.0, -1.0),
        (8.0, 0.5),
        (9.0, 5.0),
        (6.0, 8.0),
        (1.0, 7.0),
        (-1.0, 3.5),
        (3.0, 3.0),
        (5.5, 4.0),
        (4.0, 6.0),
        (6.5, 1.5),
        (2.0, 1.0),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    Mesh::delaunay(&p).unwrap().mesh
}

fn opts() -> SvgOptions {
    SvgOptions {
        width: 360.0,
        vertex_ids: true,
        ..SvgOptions::default()
    }
}

fn canvas(mesh: &Mesh) -> SvgCanvas {
    mesh_canvas(mesh, &opts())
}

fn red_dot(c: &mut SvgCanvas, p: DVec2) {
    c.dot(p, 5.0, r##"fill="#c0392b""##);
}

fn red_line(c: &mut SvgCanvas, a: DVec2, b: DVec2) {
    c.line(a, b, r##"stroke="#c0392b" stroke-width="3""##);
}

fn checked(m: &Mesh) {
    assert!(m.check().is_ok(), "{}", m.check().unwrap_err());
}

fn v(m: &Mesh, i: usize) -> VertexId {
    m.vertex(i).unwrap()
}

#[test]
fn fig_2_0_vertex_insertion() {
    let mut m = base();
    insta::assert_snapshot!("fig_2_0_before_svg", canvas(&m).finish());
    // A: p inside a triangle, p' on an edge (between vertices 7 and 8).
    let p = DVec2::new(4.0, 2.0);
    let q = (m.position(v(&m, 7)).unwrap() + m.position(v(&m, 8)).unwrap()) / 2.0;
    m.insert_vertex(p, Mode::Any).unwrap();
    m.insert_vertex(q, Mode::Any).unwrap();
    checked(&m);
    let mut c = canvas(&m);
    red_dot(&mut c, p);
    red_dot(&mut c, q);
    insta::assert_snapshot!("fig_2_0_a_svg", c.finish());
    // B: outside the hull, joined to every visible hull vertex.
    let r = DVec2::new(11.0, 1.0);
    m.insert_vertex(r, Mode::Any).unwrap();
    checked(&m);
    let mut c = canvas(&m);
    red_dot(&mut c, r);
    insta::assert_snapshot!("fig_2_0_b_svg", c.finish());
    insta::assert_snapshot!("fig_2_0_text", m.canonical_text());
}

#[test]
fn fig_2_1_vertex_deletion() {
    let mut m = base();
    // A: an interior vertex leaves a star-shaped hole.
    let inner = v(&m, 7);
    let at = m.position(inner).unwrap();
    m.delete_vertex(inner, Mode::Any).unwrap();
    checked(&m);
    let mut c = canvas(&m);
    red_dot(&mut c, at);
    insta::assert_snapshot!("fig_2_1_a_svg", c.finish());
    // B: a hull vertex leaves an externally visible chain; three-coins gives
    // the new hull piece 6 -> 1 and fills the pocket under it (vertex 11).
    let hull_vertex = v(&m, 0);
    let at = m.position(hull_vertex).unwrap();
    m.delete_vertex(hull_vertex, Mode::Any).unwrap();
    checked(&m);
    let mut c = canvas(&m);
    red_dot(&mut c, at);
    insta::assert_snapshot!("fig_2_1_b_svg", c.finish());
    insta::assert_snapshot!("fig_2_1_text", m.canonical_text());
}

#[test]
fn fig_3_1_open_edge_insertion() {
    let mut m = base();
    let (a, b) = (v(&m, 6), v(&m, 10));
    m.insert_edge(a, b, Mode::Any).unwrap();
    checked(&m);
    assert!(m.find_edge(a, b).unwrap().is_some());
    let mut c = canvas(&m);
    red_line(&mut c, m.position(a).unwrap(), m.position(b).unwrap());
    insta::assert_snapshot!("fig_3_1_svg", c.finish());
    insta::assert_snapshot!("fig_3_1_text", m.canonical_text());
}

#[test]
fn fig_3_2_closed_edge_insertion() {
    let mut m = base();
    let (p, q) = (DVec2::new(1.5, 5.0), DVec2::new(7.5, 2.5));
    let (a, b) = m.insert_closed_edge(p, q, Mode::Any).unwrap();
    checked(&m);
    assert!(m.find_edge(a, b).unwrap().is_some());
    let mut c = canvas(&m);
    red_line(&mut c, p, q);
    red_dot(&mut c, p);
    red_dot(&mut c, q);
    insta::assert_snapshot!("fig_3_2_svg", c.finish());
    insta::assert_snapshot!("fig_3_2_text", m.canonical_text());
}
