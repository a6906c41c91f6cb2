//! Replays every fuzzer finding in `tests/fixtures/` through the oracle
//! that found it (see `tests/fixtures/README.md`).

use std::path::{Path, PathBuf};

use petal_fuzz::ops::{run_case, Case};
use petal_fuzz::polygon::{run_shape, Shape};
use petal_fuzz::rng::Rng;
use petal_predicates::DVec2;

fn fixtures(kind: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures")
        .join(kind);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no fixtures in {}", dir.display());
    files
}

#[test]
fn operation_fixtures_pass_the_oracle() {
    for path in fixtures("ops") {
        let text = std::fs::read_to_string(&path).unwrap();
        let case = Case::from_text(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        // The text form is exact: it reads back to the same case.
        assert_eq!(Case::from_text(&case.to_text()).unwrap(), case);
        if let Err(f) = run_case(&case) {
            panic!("{}: step {}: {}", path.display(), f.step, f.message);
        }
    }
}

#[test]
fn polygon_fixtures_pass_the_oracle() {
    for path in fixtures("polygon") {
        let text = std::fs::read_to_string(&path).unwrap();
        let mut shape = Shape {
            name: "fixture",
            points: Vec::new(),
            kernel: None,
            wide_kernel: false,
            visible_edge: None,
            external: false,
        };
        for line in text.lines() {
            if let Some(expect) = line.strip_prefix("# expect: ") {
                let w: Vec<&str> = expect.split_whitespace().collect();
                match w[0] {
                    "kernel" => {
                        shape.kernel =
                            Some(DVec2::new(w[1].parse().unwrap(), w[2].parse().unwrap()))
                    }
                    "wide-kernel" => shape.wide_kernel = true,
                    "visible" => shape.visible_edge = Some(w[1].parse().unwrap()),
                    "external" => shape.external = true,
                    other => panic!("{}: unknown expectation {other}", path.display()),
                }
                continue;
            }
            let content = line.split('#').next().unwrap().trim();
            if content.is_empty() {
                continue;
            }
            let mut it = content
                .split_whitespace()
                .map(|t| t.parse::<f64>().unwrap());
            shape
                .points
                .push(DVec2::new(it.next().unwrap(), it.next().unwrap()));
        }
        let mut rng = Rng::new(1);
        if let Err(m) = run_shape(&mut rng, &shape) {
            panic!("{}: {m}", path.display());
        }
    }
}

#[test]
fn reader_fixtures_are_answered_with_file_and_line() {
    use petal_io::triangle::{parse_ele, parse_node, parse_poly};
    let node = parse_node("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n", "base.node").unwrap();
    for path in fixtures("readers") {
        let text = std::fs::read_to_string(&path).unwrap();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let ext = path.extension().unwrap().to_string_lossy().into_owned();
        let message = match ext.as_str() {
            "node" => parse_node(&text, &name).err().map(|e| e.to_string()),
            "ele" => parse_ele(&text, &name, &node).err().map(|e| e.to_string()),
            "poly" => parse_poly(&text, &name, Some(&node))
                .err()
                .map(|e| e.to_string()),
            "ops" => petal::cli::parse_ops(&text, &name)
                .err()
                .map(|e| e.to_string()),
            other => panic!("{name}: no reader for .{other}"),
        };
        if let Some(m) = message {
            assert!(m.starts_with(&format!("{name}:")), "{name}: {m}");
            let line: usize = m[name.len() + 1..]
                .split(':')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            assert!(line > 0, "{m}");
        }
    }
}
