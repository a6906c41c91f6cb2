//! Small meshes kept as canonical text and as SVG a reviewer can open
//! (`crates/io/tests/snapshots/*.snap`; `cargo xtask review` to accept changes).

use petal_io::svg::{mesh_svg, SvgOptions};
use petal_mesh::{DVec2, Mesh};

fn mesh(points: &[(f64, f64)]) -> Mesh {
    let pts: Vec<DVec2> = points.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let m = Mesh::delaunay(&pts).unwrap().mesh;
    m.check().unwrap();
    m
}

fn svg(m: &Mesh) -> String {
    mesh_svg(
        m,
        &SvgOptions {
            width: 320.0,
            vertex_ids: true,
            ..SvgOptions::default()
        },
    )
}

#[test]
fn square_with_centre() {
    let m = mesh(&[(0., 0.), (2., 0.), (2., 2.), (0., 2.), (1., 1.)]);
    insta::assert_snapshot!("square_with_centre_text", m.canonical_text());
    insta::assert_snapshot!("square_with_centre_svg", svg(&m));
}

#[test]
fn cocircular_grid_3x3() {
    let pts: Vec<(f64, f64)> = (0..9).map(|i| ((i % 3) as f64, (i / 3) as f64)).collect();
    let m = mesh(&pts);
    insta::assert_snapshot!("grid_3x3_text", m.canonical_text());
    insta::assert_snapshot!("grid_3x3_svg", svg(&m));
}

#[test]
fn collinear_chain_and_apex() {
    let m = mesh(&[(0., 0.), (3., 0.), (1., 0.), (2., 0.), (1.5, 1.)]);
    insta::assert_snapshot!("chain_and_apex_text", m.canonical_text());
    insta::assert_snapshot!("chain_and_apex_svg", svg(&m));
}

#[test]
fn collinear_only() {
    let m = mesh(&[(0., 0.), (2., 2.), (1., 1.)]);
    insta::assert_snapshot!("collinear_only_text", m.canonical_text());
    insta::assert_snapshot!("collinear_only_svg", svg(&m));
}

#[test]
fn huge_coordinates_draw_like_small_ones() {
    let small = mesh(&[(0., 0.), (2., 0.), (2., 2.), (0., 2.), (1., 1.2)]);
    let s = 2f64.powi(180);
    let huge = mesh(&[
        (0., 0.),
        (2. * s, 0.),
        (2. * s, 2. * s),
        (0., 2. * s),
        (s, 1.2 * s),
    ]);
    assert_eq!(svg(&small), svg(&huge));
}
