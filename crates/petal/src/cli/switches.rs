//! Triangle's switch syntax: letters combined in one argument (`-zeQ`).

use std::path::PathBuf;

use super::CliError;

/// The switches petal understands so far, named for what they do.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Switches {
    /// `-z`
    pub zero_based: bool,
    /// `-e`
    pub edges: bool,
    /// `-n`
    pub neighbors: bool,
    /// `-Q`
    pub quiet: bool,
    /// `-V`
    pub verbose: bool,
    /// `-C`
    pub check: bool,
    /// `-I`
    pub no_iteration: bool,
    /// `-N`
    pub no_node: bool,
    /// `-E`
    pub no_ele: bool,
    /// `-B`
    pub no_markers: bool,
    /// `-j`
    pub jettison: bool,
    /// `-h`
    pub help: bool,
    /// `-p`: read a planar straight-line graph (.poly).
    pub pslg: bool,
    /// `-c`: keep the convex hull (enclose it with segments).
    pub convex_hull: bool,
    /// `-A`: regional attributes in the .ele output.
    pub regional_attributes: bool,
    /// `-O`: ignore the holes of the .poly file.
    pub ignore_holes: bool,
    /// `-P`: do not write the .poly output.
    pub no_poly: bool,
    /// `-q[angle]`: refine to this smallest angle in degrees (20 when no
    /// number follows, as in Triangle).
    pub min_angle: Option<f64>,
    /// `-a<area>`: refine to this largest triangle area.
    pub max_area: Option<f64>,
    /// `-a` without a number: the .poly regions' area bounds.
    pub region_areas: bool,
    /// `-S[n]`: at most this many Steiner points (0 when no number follows).
    pub max_steiner: Option<usize>,
    /// `-Y`: how often given; once: no Steiner points on the boundary,
    /// twice: on no segment.
    pub no_bisect: u8,
    /// `-D`: conforming Delaunay (every triangle Delaunay, not only
    /// constrained Delaunay): subsegments are split while a vertex is in
    /// their diametral circle.
    pub conforming: bool,
    /// `-r`: refine a mesh read from `.node` and `.ele` files (with `-p`
    /// its `.poly`, with `-a` alone its `.area`).
    pub refine: bool,
    /// `-o2`: second-order triangles (six nodes, the three corners and the
    /// midpoints of the sides opposite them).
    pub second_order: bool,
    /// `--method ruppert|offcenter|acute`: where a bad triangle's Steiner
    /// point goes (circumcentres; Üngör's off-centres, the default as in
    /// Triangle; Erten and Üngör's locally optimal points, the default with
    /// `-U`).
    pub method: Option<Method>,
    /// `--no-relocate`: no relocation of free vertices (aCute's relocation
    /// is on by default with every method; `--relocate` is accepted and
    /// changes nothing).
    pub no_relocate: bool,
    /// `-U<angle>`: the largest angle allowed (aCute's switch), in degrees.
    pub max_angle: Option<f64>,
    /// Triangle's switches that change nothing in petal (`-X -i -F -l`),
    /// accepted and noted under `-V`.
    pub ignored: Vec<char>,
}

/// Where refinement puts a bad triangle's Steiner point (`--method`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// Ruppert's and Chew's circumcentres.
    Ruppert,
    /// Üngör's off-centres (Triangle's rule).
    #[default]
    OffCenter,
    /// Erten and Üngör's locally optimal Steiner points (aCute).
    Acute,
}

/// A parsed command line.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Args {
    /// The Triangle switches.
    pub switches: Switches,
    /// The input file (`.node` or `.poly`).
    pub input: Option<PathBuf>,
    /// `--svg FILE`: a picture of the result.
    pub svg: Option<PathBuf>,
    /// `--svg-ids`: label the vertices in the picture.
    pub svg_ids: bool,
    /// `--sample DIR`: run on the embedded sample, written to that directory.
    pub sample_dir: Option<PathBuf>,
    /// `--ops FILE`: updates to replay after the triangulation.
    pub ops: Option<PathBuf>,
    /// `--strict`: stop at the first operation that fails.
    pub strict: bool,
}

/// Triangle switches petal does not have yet, with where they will come from.
const LATER: &[(char, &str)] = &[
    (
        'u',
        "a user's triangle test (-u) is compiled into Triangle; in petal it is a closure, Refiner::with_unsuitable in the library",
    ),
    ('v', "Voronoi output (-v) is not planned yet"),
    (
        's',
        "petal inserts segments as constraints (-s splits them into the mesh instead); -D gives a conforming Delaunay mesh",
    ),
    ('g', "-g writes Geomview .off files, which petal does not"),
    ('w', "-w (weighted Delaunay triangulation) is not planned"),
    ('W', "-W (regular triangulation) is not planned"),
];

/// Parses `args` (without the program name).
pub fn parse_args(args: &[String]) -> Result<Args, CliError> {
    let mut out = Args::default();
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--svg" => {
                let f = it
                    .next()
                    .ok_or_else(|| CliError::Usage("--svg needs a file name".into()))?;
                out.svg = Some(PathBuf::from(f));
            }
            "--svg-ids" => out.svg_ids = true,
            "--ops" => {
                let f = it
                    .next()
                    .ok_or_else(|| CliError::Usage("--ops needs a file name".into()))?;
                out.ops = Some(PathBuf::from(f));
            }
            "--strict" => out.strict = true,
            "--relocate" => out.switches.no_relocate = false,
            "--no-relocate" => out.switches.no_relocate = true,
            "--method" => {
                let m = it.next().map(String::as_str);
                out.switches.method = match m {
                    Some("ruppert") => Some(Method::Ruppert),
                    Some("offcenter") => Some(Method::OffCenter),
                    Some("acute") => Some(Method::Acute),
                    other => {
                        return Err(CliError::Usage(format!(
                            "--method takes ruppert, offcenter or acute, not {}",
                            other.unwrap_or("nothing")
                        )))
                    }
                };
            }
            "--sample" => {
                let d = it
                    .next()
                    .ok_or_else(|| CliError::Usage("--sample needs a directory".into()))?;
                out.sample_dir = Some(PathBuf::from(d));
            }
            "--help" => out.switches.help = true,
            s if s.starts_with("--") => {
                return Err(CliError::Usage(format!(
                    "unknown option `{s}` (try `petal -h`)"
                )))
            }
            s if s.starts_with('-') && s.len() > 1 => parse_switches(&s[1..], &mut out.switches)?,
            s => {
                if out.input.is_some() {
                    return Err(CliError::Usage(format!("more than one input file (`{s}`)")));
                }
                out.input = Some(PathBuf::from(s));
            }
        }
    }
    Ok(out)
}

/// Switches that Triangle uses to pick an algorithm or arithmetic; petal
/// has one of each, so they change nothing.
pub const IGNORED: &[(char, &str)] = &[
    (
        'X',
        "petal's predicates are always exact (Triangle's -X turns its exact arithmetic off)",
    ),
    (
        'i',
        "petal has one construction (incremental insertion, divide and conquer for large inputs)",
    ),
    (
        'F',
        "petal has one construction (incremental insertion, divide and conquer for large inputs)",
    ),
    (
        'l',
        "petal has one construction (incremental insertion, divide and conquer for large inputs)",
    ),
];

/// One argument of combined switches; `q`, `a`, `S` and `U` take the
/// number that follows them, as in Triangle (`-pq30a0.5S100`).
fn parse_switches(letters: &str, sw: &mut Switches) -> Result<(), CliError> {
    let mut rest = letters;
    while let Some(c) = rest.chars().next() {
        rest = &rest[c.len_utf8()..];
        if c == 'o' {
            // Triangle reads only `-o2`.
            rest = rest.strip_prefix('2').ok_or_else(|| {
                CliError::Usage("-o must be followed by 2 (-o2: second-order triangles)".into())
            })?;
            sw.second_order = true;
            continue;
        }
        if !matches!(c, 'q' | 'a' | 'S' | 'U') {
            set_switch(sw, c)?;
            continue;
        }
        let len = number_length(rest);
        let (number, tail) = rest.split_at(len);
        rest = tail;
        let value = |what: &str| -> Result<f64, CliError> {
            number
                .parse::<f64>()
                .map_err(|_| CliError::Usage(format!("-{c}{number}: {what} is not a number")))
        };
        match (c, number.is_empty()) {
            ('q', true) => sw.min_angle = Some(20.0),
            ('q', false) => {
                let angle = value("the angle")?;
                if !(0.0..60.0).contains(&angle) {
                    return Err(CliError::Usage(format!(
                        "-q{number}: the angle must be at least 0 and below 60 degrees"
                    )));
                }
                sw.min_angle = Some(angle);
            }
            ('a', true) => sw.region_areas = true,
            ('a', false) => {
                let area = value("the area")?;
                if !(area.is_finite() && area > 0.0) {
                    return Err(CliError::Usage(format!(
                        "-a{number}: the area must be a positive number"
                    )));
                }
                sw.max_area = Some(area);
            }
            ('S', true) => sw.max_steiner = Some(0),
            ('U', true) => {
                return Err(CliError::Usage(
                    "-U needs the largest angle allowed, in degrees (-U100)".into(),
                ))
            }
            ('U', false) => {
                let angle = value("the angle")?;
                if !(angle > 60.0 && angle < 180.0) {
                    return Err(CliError::Usage(format!(
                        "-U{number}: the largest angle must be above 60 and below 180 degrees"
                    )));
                }
                sw.max_angle = Some(angle);
            }
            (_, false) => {
                sw.max_steiner = Some(number.parse::<usize>().map_err(|_| {
                    CliError::Usage(format!("-S{number}: the count is not a whole number"))
                })?)
            }
            _ => unreachable!("only q, a, S and U take numbers"),
        }
    }
    Ok(())
}

/// The length of the number at the start of `s`: digits, a point, and an
/// exponent (`e` followed by an optional sign and digits).
fn number_length(s: &str) -> usize {
    let bytes = s.as_bytes();
    let mut i = 0;
    while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
        i += 1;
    }
    if i > 0 && i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
        let mut j = i + 1;
        if j < bytes.len() && (bytes[j] == b'+' || bytes[j] == b'-') {
            j += 1;
        }
        if j < bytes.len() && bytes[j].is_ascii_digit() {
            while j < bytes.len() && bytes[j].is_ascii_digit() {
                j += 1;
            }
            i = j;
        }
    }
    i
}

fn set_switch(sw: &mut Switches, c: char) -> Result<(), CliError> {
    if IGNORED.iter().any(|&(l, _)| l == c) {
        if !sw.ignored.contains(&c) {
            sw.ignored.push(c);
        }
        return Ok(());
    }
    let flag = match c {
        'z' => &mut sw.zero_based,
        'e' => &mut sw.edges,
        'n' => &mut sw.neighbors,
        'Q' => &mut sw.quiet,
        'V' => &mut sw.verbose,
        'C' => &mut sw.check,
        'I' => &mut sw.no_iteration,
        'N' => &mut sw.no_node,
        'E' => &mut sw.no_ele,
        'B' => &mut sw.no_markers,
        'j' => &mut sw.jettison,
        // Triangle prints its help for -h, -H and -?.
        'h' | 'H' | '?' => &mut sw.help,
        'p' => &mut sw.pslg,
        'c' => &mut sw.convex_hull,
        'A' => &mut sw.regional_attributes,
        'O' => &mut sw.ignore_holes,
        'P' => &mut sw.no_poly,
        'r' => &mut sw.refine,
        // Triangle reads -L as -D.
        'D' | 'L' => &mut sw.conforming,
        'Y' => {
            sw.no_bisect = sw.no_bisect.saturating_add(1);
            return Ok(());
        }
        _ => {
            return Err(CliError::Usage(match LATER.iter().find(|(l, _)| *l == c) {
                Some((_, why)) => format!("switch -{c} is not supported yet: {why}"),
                None => format!("unknown switch -{c} (try `petal -h`)"),
            }))
        }
    };
    *flag = true;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Args, CliError> {
        parse_args(&s.split_whitespace().map(String::from).collect::<Vec<_>>())
    }

    #[test]
    fn combined_switches() {
        let a = parse("-zeQ -n in.node --svg o.svg").unwrap();
        assert!(
            a.switches.zero_based && a.switches.edges && a.switches.quiet && a.switches.neighbors
        );
        assert_eq!(a.input, Some(PathBuf::from("in.node")));
        assert_eq!(a.svg, Some(PathBuf::from("o.svg")));
    }

    #[test]
    fn quality_switches_take_their_numbers() {
        let a = parse("-pq30a0.5e-2S100V x.poly").unwrap().switches;
        assert!(a.pslg && a.verbose);
        assert_eq!(a.min_angle, Some(30.0));
        assert_eq!(a.max_area, Some(0.005));
        assert_eq!(a.max_steiner, Some(100));
        let b = parse("-qaS x.poly").unwrap().switches;
        assert_eq!(
            (b.min_angle, b.max_area, b.region_areas, b.max_steiner),
            (Some(20.0), None, true, Some(0))
        );
        let c = parse("-q32.5 -a x.poly -a2").unwrap().switches;
        assert_eq!(
            (c.min_angle, c.max_area, c.region_areas),
            (Some(32.5), Some(2.0), true)
        );
        assert!(parse("-q3.3.3 x.poly")
            .unwrap_err()
            .to_string()
            .contains("not a number"));
        assert!(parse("-S1.5 x.poly")
            .unwrap_err()
            .to_string()
            .contains("whole number"));
        assert_eq!(
            parse("-pq --method acute x.poly").unwrap().switches.method,
            Some(Method::Acute)
        );
        let u = parse("-pq30U100 x.poly").unwrap().switches;
        assert_eq!((u.min_angle, u.max_angle), (Some(30.0), Some(100.0)));
        assert!(parse("-pU x.poly")
            .unwrap_err()
            .to_string()
            .contains("-U needs"));
        assert!(parse("-pU50 x.poly")
            .unwrap_err()
            .to_string()
            .contains("above 60"));
        assert!(parse("-pq --method best x.poly")
            .unwrap_err()
            .to_string()
            .contains("ruppert, offcenter or acute"));
        let d = parse("-pDYo2 -Y x.poly").unwrap().switches;
        assert!(d.conforming && d.second_order);
        assert_eq!(d.no_bisect, 2);
        assert!(parse("-po3 x.poly")
            .unwrap_err()
            .to_string()
            .contains("-o must be followed by 2"));
    }

    #[test]
    fn unknown_and_later_switches_say_why() {
        assert!(parse("-x a.node")
            .unwrap_err()
            .to_string()
            .contains("unknown switch -x"));
        assert!(parse("-pv a.node")
            .unwrap_err()
            .to_string()
            .contains("-v is not supported yet"));
        assert!(parse("--svg")
            .unwrap_err()
            .to_string()
            .contains("needs a file"));
        assert!(parse("a.node b.node")
            .unwrap_err()
            .to_string()
            .contains("more than one input"));
    }
}
