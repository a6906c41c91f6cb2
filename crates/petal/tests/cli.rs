//! The `petal` program end to end: files written as Triangle writes them,
//! switches, and one-line errors with a non-zero exit for bad input.

use petal_io::triangle::{parse_edge, parse_ele, parse_neigh, parse_node};
use proptest::prelude::*;

mod common;
use common::{petal, tmp};

const SQUARE: &str = "# square with a centre and a duplicate\n6 2 1 1\n0 0 0 10 0\n1 2 0 11 0\n2 2 2 12 7\n3 0 2 13 0\n4 1 1 14 0\n5 2 0 15 0\n";

#[test]
fn writes_triangle_files_numbered_as_the_input() {
    let d = tmp("basic");
    let input = d.join("sq.node");
    std::fs::write(&input, SQUARE).unwrap();
    let (code, out, err) = petal(&["-enC", input.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("duplicate vertex at (2, 0)"), "{out}");
    assert!(out.contains("the mesh is consistent and Delaunay"), "{out}");
    let node = parse_node(
        &std::fs::read_to_string(d.join("sq.1.node")).unwrap(),
        "sq.1.node",
    )
    .unwrap();
    // SQUARE counts from 0, and so does the output (Triangle's rule: the
    // input's first index, unless -z asks for 0).
    assert_eq!(node.first_index, 0);
    assert_eq!(
        node.points.len(),
        6,
        "without -j the duplicate stays in the .node file"
    );
    assert_eq!(node.attributes, vec![10., 11., 12., 13., 14., 15.]);
    // Hull vertices with marker 0 get 1; the set marker 7 stays; the centre is 0.
    assert_eq!(node.markers, Some(vec![1, 1, 7, 1, 0, 0]));
    let ele = parse_ele(
        &std::fs::read_to_string(d.join("sq.1.ele")).unwrap(),
        "sq.1.ele",
        &node,
    )
    .unwrap();
    assert_eq!(ele.triangles.len(), 4);
    assert!(ele
        .triangles
        .iter()
        .all(|t| t.contains(&4) && !t.contains(&5)));
    let edge = parse_edge(
        &std::fs::read_to_string(d.join("sq.1.edge")).unwrap(),
        "sq.1.edge",
        &node,
    )
    .unwrap();
    assert_eq!(edge.edges.len(), 8);
    assert_eq!(
        edge.markers
            .as_ref()
            .unwrap()
            .iter()
            .filter(|&&m| m == 1)
            .count(),
        4
    );
    let neigh = parse_neigh(
        &std::fs::read_to_string(d.join("sq.1.neigh")).unwrap(),
        "sq.1.neigh",
        0,
    )
    .unwrap();
    assert_eq!(neigh.neighbors.len(), 4);
    for (t, n) in neigh.neighbors.iter().enumerate() {
        // Neighbour i is opposite corner i: it shares the other two corners.
        for (i, nb) in n.iter().enumerate() {
            if let Some(u) = nb {
                let shared: Vec<usize> = (1..3).map(|k| ele.triangles[t][(i + k) % 3]).collect();
                assert!(shared.iter().all(|v| ele.triangles[*u].contains(v)));
            }
        }
    }
}

#[test]
fn zero_based_jettison_and_suppressed_outputs() {
    let d = tmp("zj");
    let input = d.join("sq.node");
    std::fs::write(&input, SQUARE).unwrap();
    let (code, out, _) = petal(&["-zjQB", input.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(out.is_empty(), "-Q prints nothing: {out}");
    let node = parse_node(&std::fs::read_to_string(d.join("sq.1.node")).unwrap(), "n").unwrap();
    assert_eq!(
        (node.first_index, node.points.len(), node.markers.is_none()),
        (0, 5, true)
    );
    let (code, _, _) = petal(&[
        "-QNE",
        "-I",
        "--svg",
        d.join("p.svg").to_str().unwrap(),
        d.join("sq.1.node").to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert!(std::fs::read_to_string(d.join("p.svg"))
        .unwrap()
        .starts_with("<svg"));
    assert!(!d.join("sq.1.ele").exists() || std::fs::read_to_string(d.join("sq.1.ele")).is_ok());
    assert!(!d.join("sq.2.ele").exists(), "-E writes no .ele");
}

#[test]
fn iteration_numbers_increase() {
    let d = tmp("iter");
    std::fs::write(d.join("a.1.node"), SQUARE).unwrap();
    let (code, _, err) = petal(&["-Q", d.join("a.1").to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(d.join("a.2.node").exists() && d.join("a.2.ele").exists());
}

#[test]
fn verbose_prints_statistics_and_timings() {
    let d = tmp("verbose");
    std::fs::write(d.join("s.node"), SQUARE).unwrap();
    let (code, out, _) = petal(&["-V", d.join("s.node").to_str().unwrap()]);
    assert_eq!(code, 0);
    for want in [
        "Mesh triangles: 4",
        "Smallest angle:",
        "Angle histogram:",
        "Triangulation:",
        "Reading:",
        "Writing:",
    ] {
        assert!(out.contains(want), "missing {want:?} in\n{out}");
    }
}

#[test]
fn sample_writes_its_outputs() {
    let d = tmp("sample");
    let (code, out, err) = petal(&["--sample", d.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("consistent and Delaunay"), "{out}");
    assert!(out.contains("A duplicate vertex"), "{out}");
    for f in [
        "sample.poly",
        "sample.1.node",
        "sample.1.ele",
        "sample.1.edge",
        "sample.1.poly",
        "sample.svg",
    ] {
        assert!(d.join(f).exists(), "{f}");
    }
}

#[test]
fn bad_input_is_one_line_and_exit_1() {
    let d = tmp("bad");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["-x".into(), "a.node".into()], "unknown switch -x"),
        (vec!["-v".into(), "a.poly".into()], "not supported yet"),
        (vec!["-q61".into(), "a.node".into()], "below 60 degrees"),
        (vec!["-a0".into(), "a.node".into()], "positive number"),
        (
            vec!["-p".into(), d.join("none.poly").display().to_string()],
            "none.poly",
        ),
        (
            vec![d.join("missing.node").display().to_string()],
            "missing.node",
        ),
        (vec![], "no input file"),
    ];
    for (args, want) in cases {
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, _, err) = petal(&refs);
        assert_eq!(code, 1, "{args:?}");
        assert!(
            err.starts_with("petal: ") && err.contains(want) && err.trim_end().lines().count() == 1,
            "{args:?}: {err}"
        );
    }
    let files = [
        (
            "trunc.node",
            "3 2 0 0\n1 0 0\n2 1 0\n",
            "trunc.node:4: expected vertex 3 of 3",
        ),
        (
            "dim.node",
            "3 3 0 0\n",
            "dim.node:1: the dimension must be 2",
        ),
        (
            "nan.node",
            "3 2 0 0\n1 0 0\n2 nan 0\n3 0 1\n",
            "nan.node:3:",
        ),
        (
            "text.node",
            "hello\n",
            "text.node:1: expected the number of vertices",
        ),
    ];
    for (name, text, want) in files {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        let (code, _, err) = petal(&[p.to_str().unwrap()]);
        assert_eq!(code, 1, "{name}");
        assert!(err.contains(want), "{name}: {err}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Arbitrary bytes and mangled .node files never panic the command line:
    /// each run either succeeds or returns an error.
    #[test]
    fn garbage_never_panics(text in "[0-9 .e#\\-\\nnaif]{0,200}", flip in 0usize..200) {
        let d = std::env::temp_dir().join(format!("petal-prop-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let mut t = format!("4 2 0 0\n1 0 0\n2 1 0\n3 0 1\n4 1 1\n{text}");
        if flip < t.len() && t.is_char_boundary(flip) && t.is_char_boundary(flip + 1) {
            t.replace_range(flip..flip + 1, "x");
        }
        let p = d.join("g.node");
        std::fs::write(&p, &t).unwrap();
        let args = vec!["-QC".to_string(), p.display().to_string()];
        let mut sink = Vec::new();
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| petal::cli::run(&args, &mut sink, &mut std::io::sink())));
        prop_assert!(result.is_ok(), "panicked on {t:?}");
        // A consistent check is part of success.
        if let Ok(Err(petal::cli::CliError::Check(r))) = result { prop_assert!(false, "{r}") }
    }
}

#[test]
fn ops_replay_updates_and_report_failing_lines() {
    let d = tmp("ops");
    let input = d.join("sq.node");
    std::fs::write(&input, SQUARE).unwrap();
    let ops = d.join("edit.ops");
    // Numbers from 0 as in SQUARE; vertex 5 repeats vertex 1. New vertices
    // are 6, 7, 8.
    std::fs::write(
        &ops,
        "# a session\n\
         iv 1 0.5\n\
         iv 1 0.5   # a duplicate: refused\n\
         mode any\n\
         ie 0 2     # through vertex 4: two pieces\n\
         dv 4\n\
         dv 4       # gone already: refused\n\
         iec 0.5 1.5 1.5 1.8\n\
         dec 7 8\n\
         de 0 1     # a hull edge: in every triangulation\n\
         dv 99      # no such vertex\n",
    )
    .unwrap();
    let (code, out, err) = petal(&[
        "-zC",
        "--ops",
        ops.to_str().unwrap(),
        input.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    for line in [
        ":3: the point (1, 0.5) is already vertex 6",
        ":7: vertex 4 no longer exists (it was deleted)",
        ":10: the edge between vertices 0 and 1 is in every triangulation",
        ":11: there is no vertex 99",
    ] {
        // Refusals are warnings: on standard error, not in the report.
        assert!(err.contains(line), "{line} in\n{err}");
        assert!(!out.contains(line), "{line} in stdout");
    }
    assert!(out.contains("6 operations done, 4 refused"), "{out}");
    assert!(out.contains("the mesh is consistent."), "{out}");
    let node = parse_node(&std::fs::read_to_string(d.join("sq.1.node")).unwrap(), "n").unwrap();
    // 5 distinct input points - vertex 4 + vertex 6 (iv) = 5 vertices, and
    // the repeated input point 5 keeps its row: 6.
    assert_eq!(node.points.len(), 6);
    let ele = parse_ele(
        &std::fs::read_to_string(d.join("sq.1.ele")).unwrap(),
        "e",
        &node,
    )
    .unwrap();
    assert_eq!(ele.triangles.len(), 2 * 5 - 2 - 4);
    // --strict stops at the first refusal, with a non-zero exit.
    let (code, _, err) = petal(&[
        "-zQ",
        "--strict",
        "--ops",
        ops.to_str().unwrap(),
        input.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(err.contains(":3:"), "{err}");
    // A malformed ops file is one line naming the file and line.
    std::fs::write(&ops, "iv 1\n").unwrap();
    let (code, _, err) = petal(&[
        "-Q",
        "--ops",
        ops.to_str().unwrap(),
        input.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("edit.ops:1: expected `iv X Y`"), "{err}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// Random ops files on a small grid: every run succeeds with a mesh that
    /// passes its check (refused lines are reported, not fatal), whatever
    /// the operations and numbers.
    #[test]
    fn random_ops_never_break_the_mesh(lines in proptest::collection::vec(
        prop_oneof![
            Just("mode any".to_string()),
            Just("mode delaunay".to_string()),
            (-2i32..7, -2i32..7).prop_map(|(x, y)| format!("iv {} {}", f64::from(x) / 2.0, f64::from(y) / 2.0)),
            (0usize..30).prop_map(|i| format!("dv {i}")),
            (0usize..30, 0usize..30).prop_map(|(i, j)| format!("ie {i} {j}")),
            (0usize..30, 0usize..30).prop_map(|(i, j)| format!("de {i} {j}")),
            (0usize..30, 0usize..30).prop_map(|(i, j)| format!("dec {i} {j}")),
            (-2i32..7, -2i32..7, -2i32..7, -2i32..7).prop_map(|(a, b, c, d)| format!("iec {a} {b} {c} {d}")),
        ], 0..40)
    ) {
        let d = std::env::temp_dir().join(format!("petal-ops-prop-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let node: String = std::iter::once("16 2 0 0\n".to_string())
            .chain((0..16).map(|i| format!("{} {} {}\n", i, i % 4, i / 4)))
            .collect();
        let p = d.join("g.node");
        std::fs::write(&p, node).unwrap();
        let ops = d.join("g.ops");
        std::fs::write(&ops, lines.join("\n")).unwrap();
        let args = vec!["-QCNE".to_string(), "--ops".to_string(), ops.display().to_string(), p.display().to_string()];
        let mut sink = Vec::new();
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| petal::cli::run(&args, &mut sink, &mut std::io::sink())));
        prop_assert!(result.is_ok(), "panicked on {lines:?}");
        if let Ok(Err(e)) = result { prop_assert!(false, "{e}: {lines:?}") }
    }
}

#[test]
fn pslg_with_holes_regions_and_a_separate_node_file() {
    let d = tmp("poly");
    let poly = d.join("frame.poly");
    // A 4x4 square with a 2x2 hole, one region (attribute 42) in the frame,
    // segment markers 5 outside and 6 around the hole.
    std::fs::write(
        &poly,
        "8 2 0 1\n1 0 0 0\n2 4 0 0\n3 4 4 0\n4 0 4 0\n5 1 1 0\n6 3 1 0\n7 3 3 0\n8 1 3 0\n\
         8 1\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n5 5 6 6\n6 6 7 6\n7 7 8 6\n8 8 5 6\n\
         1\n1 2 2\n1\n1 0.5 0.5 42 -1\n",
    )
    .unwrap();
    let (code, out, err) = petal(&["-pAeC", poly.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("the mesh is consistent"), "{out}");
    let node = parse_node(
        &std::fs::read_to_string(d.join("frame.1.node")).unwrap(),
        "n",
    )
    .unwrap();
    assert_eq!(node.points.len(), 8);
    let ele_text = std::fs::read_to_string(d.join("frame.1.ele")).unwrap();
    let ele = parse_ele(&ele_text, "e", &node).unwrap();
    assert_eq!(ele.triangles.len(), 8);
    assert_eq!(ele.attribute_count, 1);
    assert!(ele.attributes.iter().all(|&a| a == 42.0), "{ele_text}");
    let out_poly = petal_io::triangle::parse_poly(
        &std::fs::read_to_string(d.join("frame.1.poly")).unwrap(),
        "p",
        Some(&node),
    )
    .unwrap();
    assert_eq!(out_poly.segments.len(), 8);
    assert_eq!(out_poly.holes.len(), 1);
    let mut markers = out_poly.segment_markers.clone().unwrap();
    markers.sort();
    assert_eq!(markers, vec![5, 5, 5, 5, 6, 6, 6, 6]);
    // -O keeps the hole filled; -c the hull (here the same square).
    let (code, _, err) = petal(&["-pOQ", poly.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let ele = parse_ele(
        &std::fs::read_to_string(d.join("frame.1.ele")).unwrap(),
        "e",
        &node,
    )
    .unwrap();
    assert_eq!(ele.triangles.len(), 10);
    // A .poly with no vertices reads the .node of the same name.
    let poly2 = d.join("tri.poly");
    std::fs::write(d.join("tri.node"), "3 2 0 0\n1 0 0\n2 2 0\n3 0 2\n").unwrap();
    std::fs::write(&poly2, "0 2 0 0\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n").unwrap();
    let (code, _, err) = petal(&["-pQ", poly2.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(d.join("tri.1.ele").exists());
    // A .poly implies -p, as in Triangle; and -p finds x.poly from `x` or
    // `x.node`.
    for name in [poly.clone(), d.join("frame"), d.join("frame.node")] {
        let _ = std::fs::remove_file(d.join("frame.1.poly"));
        let flags = if name == poly { "-Q" } else { "-pQ" };
        let (code, _, err) = petal(&[flags, name.to_str().unwrap()]);
        assert_eq!(code, 0, "{}: {err}", name.display());
        assert!(d.join("frame.1.poly").exists(), "{}", name.display());
    }
    // Crossing segments split (Triangle's way).
    let cross = d.join("x.poly");
    std::fs::write(
        &cross,
        "4 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 0 2\n2 0\n1 1 3\n2 2 4\n0\n",
    )
    .unwrap();
    let (code, out, err) = petal(&["-pcC", cross.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("1 vertices were added where segments cross"),
        "{out}"
    );
    let node = parse_node(&std::fs::read_to_string(d.join("x.1.node")).unwrap(), "n").unwrap();
    assert_eq!(node.points.len(), 5);
}

// ---- issue 14, part 3: the command line never hurts a file --------------

/// The files in `d`, sorted.
fn listing(d: &std::path::Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn headers_that_claim_more_than_the_file_holds_are_refused() {
    let d = tmp("claims");
    for (name, text) in [
        ("a.node", "3 2 99999999999 0\n1 0 0\n2 1 0\n3 0 1\n"),
        ("b.node", "3 2 10000000 0\n1 0 0\n2 1 0\n3 0 1\n"),
        ("c.node", "99999999999 2 0 0\n1 0 0\n2 1 0\n3 0 1\n"),
    ] {
        let input = d.join(name);
        std::fs::write(&input, text).unwrap();
        let (code, _, err) = petal(&["-Q", input.to_str().unwrap()]);
        assert_ne!(code, 0, "{name}");
        assert!(err.contains(&format!("{name}:")), "{err}");
    }
    assert_eq!(listing(&d), ["a.node", "b.node", "c.node"]);
}

#[test]
fn no_output_may_replace_an_input() {
    let d = tmp("same");
    let input = d.join("x.node");
    std::fs::write(&input, SQUARE).unwrap();
    let path = input.to_str().unwrap();
    let (code, _, err) = petal(&["-Q", "--svg", path, path]);
    assert_ne!(code, 0);
    assert!(err.contains("it is an input"), "{err}");
    assert_eq!(std::fs::read_to_string(&input).unwrap(), SQUARE);
    // -I names the output after the input itself.
    let (code, _, err) = petal(&["-QI", path]);
    assert_ne!(code, 0);
    assert!(err.contains("it is an input"), "{err}");
    assert_eq!(std::fs::read_to_string(&input).unwrap(), SQUARE);
    // ... unless the .node output is off.
    let (code, _, err) = petal(&["-QIN", path]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(listing(&d), ["x.ele", "x.node"]);
}

#[test]
fn a_failed_run_leaves_nothing_behind() {
    let d = tmp("atomic");
    let input = d.join("x.node");
    std::fs::write(&input, SQUARE).unwrap();
    let path = input.to_str().unwrap();
    // An SVG in a directory that does not exist.
    let svg = d.join("missing").join("x.svg");
    let (code, _, _) = petal(&["-Qe", "--svg", svg.to_str().unwrap(), path]);
    assert_ne!(code, 0);
    assert_eq!(listing(&d), ["x.node"]);
    // An output name taken by a directory.
    std::fs::create_dir(d.join("x.1.ele")).unwrap();
    let (code, _, err) = petal(&["-Qe", path]);
    assert_ne!(code, 0);
    assert!(err.contains("directory"), "{err}");
    assert_eq!(listing(&d), ["x.1.ele", "x.node"]);
    // A failing --strict replay.
    let ops = d.join("bad.ops");
    std::fs::write(&ops, "dv 99\n").unwrap();
    std::fs::remove_dir(d.join("x.1.ele")).unwrap();
    let (code, _, _) = petal(&["-Q", "--strict", "--ops", ops.to_str().unwrap(), path]);
    assert_ne!(code, 0);
    assert_eq!(listing(&d), ["bad.ops", "x.node"]);
}

#[test]
fn iteration_numbers_do_not_wrap() {
    let d = tmp("iteration");
    let input = d.join("x.18446744073709551615.node");
    std::fs::write(&input, SQUARE).unwrap();
    let (code, _, err) = petal(&["-Q", input.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        d.join("x.18446744073709551616.node").exists(),
        "{:?}",
        listing(&d)
    );
    assert!(!d.join("x.0.node").exists());
}

#[test]
fn markers_beyond_32_bits_are_refused_naming_the_line() {
    let d = tmp("markers");
    let input = d.join("m.node");
    std::fs::write(&input, "3 2 0 1\n1 0 0 1\n2 1 0 4294967297\n3 0 1 0\n").unwrap();
    let (code, _, err) = petal(&["-Q", input.to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(
        err.contains("m.node:3:") && err.contains("32 bits"),
        "{err}"
    );
    let poly = d.join("p.poly");
    std::fs::write(
        &poly,
        "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 1\n1 1 2 1\n2 2 3 -4294967297\n3 3 1 1\n0\n",
    )
    .unwrap();
    let (code, _, err) = petal(&["-pQ", poly.to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(err.contains("p.poly:7:"), "{err}");
}

#[test]
fn binary_input_is_named_with_its_line() {
    let d = tmp("binary");
    let input = d.join("b.node");
    std::fs::write(&input, b"3 2 0 0\n1 0 0\n2 1 \xff\xfe 0\n3 0 1\n").unwrap();
    let (code, _, err) = petal(&["-Q", input.to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(
        err.contains("b.node:3:") && err.contains("not a text file"),
        "{err}"
    );
}

// ---- issue 14, part 4: Triangle's switches and statistics ---------------

#[test]
fn statistics_describe_the_written_mesh_and_ignored_switches_are_noted() {
    let d = tmp("stats");
    let poly = d.join("frame.poly");
    // A 4x4 square with a 2x2 hole and a point inside the hole.
    std::fs::write(
        &poly,
        "9 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 1 1\n6 3 1\n7 3 3\n8 1 3\n9 2 2.5\n\
         8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 2 2\n",
    )
    .unwrap();
    let (code, out, err) = petal(&["-pVXil", poly.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    // The written mesh: 8 triangles of the frame, its 8 vertices, 16 edges
    // of which 8 bound it; the input had 9 vertices.
    for line in [
        "Input vertices: 9",
        "Mesh vertices: 8",
        "Mesh triangles: 8",
        "Mesh edges: 16",
        "Mesh exterior boundary edges: 8",
        "Note: -X changes nothing",
        "Note: -i changes nothing",
    ] {
        assert!(out.contains(line), "{line} in\n{out}");
    }
    let ele = std::fs::read_to_string(d.join("frame.1.ele")).unwrap();
    assert_eq!(
        ele.split_whitespace().take(3).collect::<Vec<_>>(),
        ["8", "3", "0"],
        "{ele}"
    );
    // Help by -H and -?; other switches refused by name.
    for help in ["-H", "-?"] {
        let (code, out, _) = petal(&[help]);
        assert_eq!(code, 0);
        assert!(out.contains("Triangulates the vertices"), "{out}");
    }
    for (switch, word) in [
        ("-g", "Geomview"),
        ("-w", "weighted"),
        ("-W", "regular"),
        ("-s", "conforming"),
    ] {
        let (code, _, err) = petal(&[switch, poly.to_str().unwrap()]);
        assert_ne!(code, 0);
        assert!(err.contains(word), "{switch}: {err}");
    }
}

#[test]
fn ops_refuse_points_outside_the_domain_and_keep_duplicates() {
    let d = tmp("domain");
    let poly = d.join("frame.poly");
    // A 4x4 square with a 2x2 hole; vertex 9 repeats vertex 1.
    std::fs::write(
        &poly,
        "9 2 0 1\n1 0 0 0\n2 4 0 0\n3 4 4 0\n4 0 4 0\n5 1 1 0\n6 3 1 0\n7 3 3 0\n8 1 3 0\n9 0 0 3\n\
         8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 2 2\n",
    )
    .unwrap();
    let ops = d.join("edit.ops");
    std::fs::write(
        &ops,
        "iv 2 2     # in the hole\niv 9 9     # outside\niv 0.5 2   # in the frame\n",
    )
    .unwrap();
    let (code, out, err) = petal(&["-p", "--ops", ops.to_str().unwrap(), poly.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("edit.ops:1: the point (2, 2) is outside the domain"),
        "{err}"
    );
    assert!(
        err.contains("edit.ops:2: the point (9, 9) is outside the domain"),
        "{err}"
    );
    assert!(out.contains("1 operations done, 2 refused"), "{out}");
    let node = parse_node(
        &std::fs::read_to_string(d.join("frame.1.node")).unwrap(),
        "n",
    )
    .unwrap();
    // The 8 input vertices, the repeated one (kept, with its marker 3), and
    // the new vertex: 10 rows, in the order of their numbers.
    assert_eq!(node.points.len(), 10);
    assert_eq!(node.points[8], petal::DVec2::new(0.0, 0.0));
    assert_eq!(node.markers.as_ref().unwrap()[8], 3);
    assert_eq!(node.points[9], petal::DVec2::new(0.5, 2.0));
}

/// Issue 14, 1.2 through the command line: the constraint (1,1)-(1,2),
/// whose triangles the segment (0.25,0.25)-(9.1875,22.0625) both crosses,
/// is in the written .poly (it was missing, with exit 0).
#[test]
fn a_dangling_segment_is_written_to_the_output_poly() {
    let d = tmp("dangling");
    let poly = d.join("w.poly");
    std::fs::write(
        &poly,
        "6 2 0 0\n0 0 1\n1 0.25 0.25\n2 2 5\n3 9.1875 22.0625\n4 1 1\n5 1 2\n2 1\n0 4 5 3\n1 1 3 4\n0\n",
    )
    .unwrap();
    let (code, _, err) = petal(&["-pcQ", poly.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let node = parse_node(&std::fs::read_to_string(d.join("w.1.node")).unwrap(), "n").unwrap();
    let out = petal_io::triangle::parse_poly(
        &std::fs::read_to_string(d.join("w.1.poly")).unwrap(),
        "p",
        Some(&node),
    )
    .unwrap();
    let markers = out.segment_markers.unwrap();
    let has = |a: usize, b: usize, m: i32| {
        out.segments
            .iter()
            .zip(&markers)
            .any(|(s, &k)| (*s == [a, b] || *s == [b, a]) && k == m)
    };
    assert!(has(4, 5, 3), "{:?}", out.segments);
    assert!(has(1, 3, 4), "{:?}", out.segments);
}
