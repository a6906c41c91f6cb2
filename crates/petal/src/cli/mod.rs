//! The `petal` command line: Triangle's switches, for what petal does so far.
//!
//! `petal [-switches] input.node` triangulates the vertices of `input.node`
//! and writes `input.1.node` and `input.1.ele` (and more, by switch), as
//! Triangle does. See [`USAGE`].

mod markers;
mod ops;
mod outputs;
mod progress;
mod remesh;
mod switches;
mod triangulate;
mod write;

use std::io::Write;
use std::path::{Path, PathBuf};

use petal_io::IoError;
use petal_mesh::MeshError;

use triangulate::triangulate_file;

pub use ops::{apply_ops, parse_ops, Numbering, Op, OpTarget, OpsSummary, Repairing};
pub use switches::{parse_args, Args, Switches};

/// The embedded sample that `petal --sample DIR` writes and triangulates:
/// a PSLG (a five-petal flower with a hole and two regions).
pub const SAMPLE_POLY: &str = include_str!("../../samples/flower.poly");

/// `petal -h`.
pub const USAGE: &str = "\
petal [-prcAOPq[angle]a[area]U[angle]S[n]DYo2zenQVCINEBjh] [--svg FILE] [--svg-ids] [--ops FILE [--strict]] input[.node|.poly|.ele|.area]
petal --sample DIR
petal serve [FILE.node|FILE.poly] [--port N]   (the interactive page: petal serve -h)

Triangulates the vertices of input.node (exact Delaunay triangulation), or
with -p the planar straight-line graph of input.poly (exact constrained
Delaunay triangulation), and writes input.1.node and input.1.ele, as
Triangle does.

  -p  Read a .poly file: segments become constraints (crossing segments are
      split where they meet), holes and the outside are eaten.
  -c  With -p: keep the convex hull (enclose it with segments).
  -A  With -p: write each triangle's regional attribute in the .ele file.
  -O  With -p: ignore the holes.
  -P  With -p: do not write the .poly output.
  -q  Quality mesh: add Steiner points until no angle is below 20 degrees,
      or the angle that follows (-q30; below 60). Triangles at small input
      angles are left alone and counted under -V.
  -a  Area bound: -a0.1 for every triangle; -a alone takes each .poly
      region's own bound.
  -U  Largest angle allowed (aCute's switch): -q30U100 keeps every angle in
      [30, 100] degrees; --method acute by default then.
  -S  At most this many Steiner points (-S100; -S alone: none).
  -D  Conforming Delaunay (-L too): split segments until every triangle is Delaunay,
      not only constrained Delaunay (alone or with -q/-a).
  -Y  No Steiner points on the boundary (outer and holes); -YY: on no
      segment. Triangles the bound then cannot fix are counted under -V.
  -r  Refine a mesh: read input.node and input.ele (with -p input.poly,
      with -a alone input.area: a bound per triangle, <= 0 for none) and
      write input.2.* after refining it (-rq33, -ra, -rpq30a0.1). The mesh
      is rebuilt as the constrained Delaunay triangulation of its vertices,
      boundary and segments, which gives back any mesh Triangle or petal
      wrote.
  -o2 Second-order triangles: six nodes each, the corners and the
      midpoints of the sides opposite them (added to the .node file).
  -z  Number all output items from zero (the default is one).
  -e  Also write an edge list (.edge).
  -n  Also write the triangle neighbours (.neigh).
  -Q  Quiet: print nothing but errors.
  -V  Verbose: counts, quality statistics, milliseconds per phase, peak memory.
  -C  Check the consistency of the final mesh in exact arithmetic.
  -I  No iteration number in output names (input.node -> input.ele; with
      .node output that would replace the input, so it needs -N).
  -N  Do not write the .node file.
  -E  Do not write the .ele file.
  -B  No boundary markers in the output files.
  -j  Jettison duplicate vertices from the output .node file.
  -h  This help.
  --method M   Where -q puts a bad triangle's point: ruppert (circumcentres),
               offcenter (the default, as Triangle), acute (Erten and
               Ungor's locally optimal points).
  --no-relocate
               Never move a free vertex (aCute's relocation, on by default
               with every method, moves one where that makes its star good:
               40 or 42 degrees instead of 34 or 38, a fifth to two fifths
               fewer points), nor delete Steiner points at the end (below
               -q30, those whose deletion leaves every triangle good go:
               2% to 12% fewer points). Off, -q is Triangle's algorithm.
  --svg FILE   Draw the result as SVG (after -q/-a: triangles still bad in
               orange, those no Steiner point can fix in red).
  --svg-ids    Label the vertices in the SVG.
  --ops FILE   Replay updates on the triangulation, one a line: `mode any`,
               `mode delaunay` (the default), `iv X Y`, `dv I`, `ie I J`,
               `iec X1 Y1 X2 Y2`, `de I J`, `dec I J`; `#` comments. Vertex
               numbers are the input file's; new vertices continue them in
               order of creation. A failing line is reported with its line
               number and changes nothing; the run goes on.
  --strict     Stop at the first failing line (non-zero exit).
  --sample DIR Write petal's embedded sample (a flower with a hole and two
               regions) to DIR/sample.poly, triangulate it as
               `petal -peCVA --svg DIR/sample.svg DIR/sample.poly`.

Switches may be combined in one argument (-zeQ), as in Triangle. Outputs
are written together once everything has succeeded: a failed run leaves
none behind, and no output may replace an input.";

/// What can stop a run.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The command line is wrong; the message says how.
    #[error("{0}")]
    Usage(String),
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The mesh refused the input.
    #[error("{file}: {source}")]
    Mesh {
        /// The input file.
        file: String,
        /// What the mesh refused.
        source: MeshError,
    },
    /// The mesh failed its consistency check (an internal error).
    #[error("the mesh failed its consistency check:\n{0}")]
    Check(petal_mesh::CheckReport),
}

/// A text input; a file that is not UTF-8 text is refused naming the line
/// and byte where it stops being text.
fn read(path: &Path) -> Result<String, CliError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| IoError::Io {
        file: file.clone(),
        source,
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = valid.iter().filter(|&&b| b == b'\n').count() + 1;
        IoError::Parse {
            file: file.clone(),
            line,
            message: format!(
                "not a text file: the byte at offset {} is not UTF-8",
                valid.len()
            ),
        }
        .into()
    })
}

fn write(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text).map_err(|source| {
        IoError::Io {
            file: path.display().to_string(),
            source,
        }
        .into()
    })
}

/// The output base name: `a/b.node` -> `a/b.1`, `a/b.1.node` -> `a/b.2`,
/// and with `-I` the input's own base.
pub fn output_base(input: &Path, no_iteration: bool) -> PathBuf {
    let name = input
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let stem = name
        .strip_suffix(".node")
        .or_else(|| name.strip_suffix(".poly"))
        .unwrap_or(&name)
        .to_string();
    let out = if no_iteration {
        stem
    } else {
        match stem.rsplit_once('.') {
            Some((head, num)) if !num.is_empty() && num.bytes().all(|b| b.is_ascii_digit()) => {
                format!("{head}.{}", decimal_successor(num))
            }
            _ => format!("{stem}.1"),
        }
    };
    input.with_file_name(out)
}

/// The decimal string one more than `digits` (any length: no wrap-round,
/// `x.18446744073709551615` is followed by `x.18446744073709551616`).
fn decimal_successor(digits: &str) -> String {
    let mut out: Vec<u8> = digits.bytes().collect();
    for d in out.iter_mut().rev() {
        if *d == b'9' {
            *d = b'0';
        } else {
            *d += 1;
            return String::from_utf8(out).unwrap_or_default();
        }
    }
    let mut s = String::from("1");
    s.push_str(std::str::from_utf8(&out).unwrap_or_default());
    s
}

fn with_ext(base: &Path, ext: &str) -> PathBuf {
    let mut s = base.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// Peak resident memory of this process in bytes (Linux `VmHWM`), if known.
pub fn peak_memory_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Runs the command line with `args` (without the program name), printing
/// its report to `out` and warnings about refused `--ops` lines to `err`.
pub fn run(args: &[String], out: &mut dyn Write, err: &mut dyn Write) -> Result<(), CliError> {
    if args.first().map(String::as_str) == Some("serve") {
        return serve(&args[1..], out);
    }
    let args = parse_args(args)?;
    if args.switches.help {
        let _ = writeln!(out, "{USAGE}");
        return Ok(());
    }
    if let Some(dir) = &args.sample_dir {
        return run_sample(dir, out, err);
    }
    let input = args
        .input
        .clone()
        .ok_or_else(|| CliError::Usage("no input file given (try `petal -h`)".into()))?;
    triangulate_file(&input, &args, out, err)
}

/// `petal serve ...`: the interactive page (petal-serve), with the
/// default `serve` feature.
#[cfg(feature = "serve")]
fn serve(args: &[String], out: &mut dyn Write) -> Result<(), CliError> {
    petal_serve::cli::run(args, out).map_err(|e| CliError::Usage(format!("serve: {e}")))
}

#[cfg(not(feature = "serve"))]
fn serve(_: &[String], _: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Usage(
        "this petal was built without the `serve` feature: build it with it, or run petal-serve"
            .into(),
    ))
}

fn run_sample(dir: &Path, out: &mut dyn Write, err: &mut dyn Write) -> Result<(), CliError> {
    std::fs::create_dir_all(dir).map_err(|source| IoError::Io {
        file: dir.display().to_string(),
        source,
    })?;
    let poly = dir.join("sample.poly");
    write(&poly, SAMPLE_POLY)?;
    let args = Args {
        switches: Switches {
            pslg: true,
            edges: true,
            check: true,
            verbose: true,
            regional_attributes: true,
            ..Switches::default()
        },
        input: Some(poly.clone()),
        svg: Some(dir.join("sample.svg")),
        svg_ids: false,
        sample_dir: None,
        ops: None,
        strict: false,
    };
    triangulate_file(&poly, &args, out, err)
}
