//! Savchenko's Figures 4.1-4.3 on small inputs, kept as SVG snapshots a
//! reviewer can open (`tests/snapshots/`), and as text.

use petal_io::svg::SvgCanvas;
use petal_polygon::{three_coins, triangulate_edge_visible, triangulate_star_shaped, DVec2};

fn pts(v: &[(f64, f64)]) -> Vec<DVec2> {
    v.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

fn canvas(p: &[DVec2], extra: &[DVec2]) -> SvgCanvas {
    let all: Vec<DVec2> = p.iter().chain(extra).copied().collect();
    let lo = all
        .iter()
        .fold(DVec2::splat(f64::INFINITY), |a, b| a.min(*b));
    let hi = all
        .iter()
        .fold(DVec2::splat(f64::NEG_INFINITY), |a, b| a.max(*b));
    SvgCanvas::new(lo, hi, 360.0)
}

fn draw_triangles(c: &mut SvgCanvas, p: &[DVec2], tris: &[[usize; 3]], fill: &str) {
    for t in tris {
        c.polygon(
            &[p[t[0]], p[t[1]], p[t[2]]],
            &format!(r##"fill="{fill}" stroke="#2b5d8a" stroke-width="1""##),
        );
    }
}

fn outline(c: &mut SvgCanvas, p: &[DVec2]) {
    c.polygon(p, r##"fill="none" stroke="#111" stroke-width="2""##);
    for (i, q) in p.iter().enumerate() {
        c.dot(*q, 2.5, r##"fill="#111""##);
        c.label(*q, &i.to_string());
    }
}

fn text(tris: &[[usize; 3]]) -> String {
    tris.iter()
        .map(|t| format!("{} {} {}\n", t[0], t[1], t[2]))
        .collect()
}

/// Fig. 4.1: the scan closes each pocket with a lid and triangulates it.
#[test]
fn fig_4_1_three_coins_closes_pockets() {
    let p = pts(&[
        (0., 0.),
        (3., 1.),
        (5., 0.),
        (6., 3.),
        (5., 4.),
        (6., 6.),
        (3., 5.),
        (2., 6.),
        (0., 6.),
        (1., 3.),
    ]);
    let ext = three_coins(&p).unwrap();
    let mut c = canvas(&p, &[]);
    draw_triangles(&mut c, &p, &ext.triangles, "#f6e3c5");
    let hull: Vec<DVec2> = ext.hull.iter().map(|&i| p[i]).collect();
    c.polygon(
        &hull,
        r##"fill="none" stroke="#c0392b" stroke-width="1.5" stroke-dasharray="5,3""##,
    );
    outline(&mut c, &p);
    let mut t = format!("hull {:?}\n", ext.hull);
    for pk in &ext.pockets {
        t.push_str(&format!(
            "pocket lid {:?} triangles {:?}\n",
            pk.lid,
            &ext.triangles[pk.triangles.clone()]
        ));
    }
    insta::assert_snapshot!("fig_4_1_text", t);
    insta::assert_snapshot!("fig_4_1_svg", c.finish());
}

/// Fig. 4.2: an edge-visible polygon, triangulated from its visibility edge.
#[test]
fn fig_4_2_edge_visible() {
    let p = pts(&[
        (0., 0.),
        (1., -2.),
        (2., -1.),
        (3., -3.),
        (4., -3.),
        (5., -1.),
        (6., -2.),
        (7., 0.),
    ]);
    let t = triangulate_edge_visible(&p, 7).unwrap();
    let mut c = canvas(&p, &[]);
    draw_triangles(&mut c, &p, &t.triangles, "#dbe9f6");
    outline(&mut c, &p);
    c.line(p[7], p[0], r##"stroke="#c0392b" stroke-width="3""##);
    insta::assert_snapshot!("fig_4_2_text", text(&t.triangles));
    insta::assert_snapshot!("fig_4_2_svg", c.finish());
}

/// Fig. 4.3: a star-shaped polygon triangulated from a kernel point (shown
/// in red; no Steiner point is needed, see ARCHITECTURE.md).
#[test]
fn fig_4_3_star_shaped() {
    let p = pts(&[
        (4., 0.),
        (2., 1.),
        (3., 4.),
        (0., 2.),
        (-3., 4.),
        (-2., 0.),
        (-4., -3.),
        (0., -1.),
        (3., -4.),
    ]);
    let k = DVec2::new(0.0, 0.5);
    let t = triangulate_star_shaped(&p, k).unwrap();
    let mut c = canvas(&p, &[k]);
    draw_triangles(&mut c, &p, &t.triangles, "#e3f2dc");
    outline(&mut c, &p);
    c.dot(k, 4.0, r##"fill="#c0392b""##);
    insta::assert_snapshot!("fig_4_3_text", text(&t.triangles));
    insta::assert_snapshot!("fig_4_3_svg", c.finish());
}

/// Fig. 4.3 by Savchenko's own method, on an input where it is exact: the
/// visibility edge from vertex 3 through the kernel point meets the far
/// side at the Steiner point (0, -1), which is representable, so every
/// predicate below is still exact. The two edge-visible halves are
/// triangulated, then the Steiner point is removed and its hole (visible
/// from the edge it lay on) triangulated again. The library's
/// `triangulate_star_shaped` does not need the point at all.
#[test]
fn fig_4_3_savchenko_method_with_steiner_point() {
    let mut q = pts(&[
        (4., 0.),
        (2., 1.),
        (3., 4.),
        (0., 2.),
        (-3., 4.),
        (-2., 0.),
        (-4., -3.),
        (-1., -1.),
        (1., -1.),
        (4., -4.),
    ]);
    let n = q.len();
    let k = DVec2::new(0.0, 0.5);
    let s = n; // the Steiner point, on edge 7 -> 8
    q.push(DVec2::new(0.0, -1.0));
    let half = |ids: &[usize]| -> Vec<[usize; 3]> {
        let local: Vec<DVec2> = ids.iter().map(|&i| q[i]).collect();
        let t = triangulate_edge_visible(&local, ids.len() - 1).unwrap();
        t.triangles.iter().map(|t| t.map(|j| ids[j])).collect()
    };
    let mut with_steiner = half(&[3, 4, 5, 6, 7, s]);
    with_steiner.extend(half(&[s, 8, 9, 0, 1, 2, 3]));
    // Remove the Steiner point: its triangles (s, x, y) leave the chain of
    // edges x -> y from 8 round to 7, closed by the edge 7 -> 8 it lay on.
    let (around, mut kept): (Vec<[usize; 3]>, Vec<[usize; 3]>) =
        with_steiner.iter().partition(|t| t.contains(&s));
    let next: std::collections::HashMap<usize, usize> = around
        .iter()
        .map(|t| {
            let r = t.iter().position(|&v| v == s).unwrap();
            (t[(r + 1) % 3], t[(r + 2) % 3])
        })
        .collect();
    let mut hole = vec![8];
    while *hole.last().unwrap() != 7 {
        hole.push(next[hole.last().unwrap()]);
    }
    kept.extend(half(&hole));
    let p = &q[..n];
    assert_eq!(petal_polygon::check_triangulation(p, &kept), Ok(()));

    let mut c = canvas(&q, &[k]);
    draw_triangles(&mut c, &q, &with_steiner, "#e3f2dc");
    outline(&mut c, p);
    c.line(q[3], q[s], r##"stroke="#c0392b" stroke-width="2.5""##);
    c.dot(k, 4.0, r##"fill="#c0392b""##);
    c.dot(q[s], 4.0, r##"fill="#8e44ad""##);
    c.label(q[s], "s");
    let mut after = canvas(&q, &[k]);
    draw_triangles(&mut after, &q, &kept, "#e3f2dc");
    outline(&mut after, p);
    let mut t = format!("with the Steiner point ({s} = s):\n{}", text(&with_steiner));
    t.push_str(&format!(
        "hole around s: {hole:?}\nafter removing s:\n{}",
        text(&kept)
    ));
    insta::assert_snapshot!("fig_4_3_savchenko_text", t);
    insta::assert_snapshot!("fig_4_3_savchenko_svg", c.finish());
    insta::assert_snapshot!("fig_4_3_savchenko_after_svg", after.finish());
}
