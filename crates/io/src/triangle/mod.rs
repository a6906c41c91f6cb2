//! Triangle's file formats: `.node`, `.ele`, `.poly`, `.edge`, `.neigh`.
//!
//! Read as Triangle reads them: a `#` starts a comment to the end of its
//! line, blank lines are skipped, every record is one line, missing header
//! fields take Triangle's defaults, missing attributes and markers read as 0.
//! Stricter than Triangle where silence would hide a mistake: the first index
//! must be 0 or 1 and the rest consecutive, every count is honoured, and every
//! index is range-checked. Indices are 0-based in memory; `first_index`
//! remembers the file's numbering so that output can follow it.

use std::fmt::Display;

use petal_predicates::{check_point, DVec2};

use crate::IoError;

mod write;
pub use write::{
    write_edge, write_ele, write_ele_with_attributes, write_neigh, write_node, write_poly,
    MeshTables, SecondOrder,
};

/// A `.node` file (or the vertex section of a `.poly` file).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct NodeFile {
    /// The vertices, in file order.
    pub points: Vec<DVec2>,
    /// Attributes per vertex.
    pub attribute_count: usize,
    /// `points.len() * attribute_count` values, vertex by vertex.
    pub attributes: Vec<f64>,
    /// One boundary marker per vertex, when the file has them.
    pub markers: Option<Vec<i32>>,
    /// 0 or 1: the number of the first vertex in the file.
    pub first_index: usize,
}

/// An `.ele` file: triangles as 0-based vertex indices, counter-clockwise.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct EleFile {
    /// The triangles, counter-clockwise, as 0-based vertex indices.
    pub triangles: Vec<[usize; 3]>,
    /// Attributes per item.
    pub attribute_count: usize,
    /// The attributes, item by item.
    pub attributes: Vec<f64>,
    /// The number of the first item in the file (0 or 1).
    pub first_index: usize,
}

/// An `.edge` file.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct EdgeFile {
    /// The edges, as 0-based vertex indices.
    pub edges: Vec<[usize; 2]>,
    /// One boundary marker per item, when the file has them.
    pub markers: Option<Vec<i32>>,
    /// The number of the first item in the file (0 or 1).
    pub first_index: usize,
}

/// A `.neigh` file: for each triangle, the neighbour opposite each corner.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct NeighFile {
    /// For each triangle, the neighbour opposite each corner.
    pub neighbors: Vec<[Option<usize>; 3]>,
    /// The number of the first item in the file (0 or 1).
    pub first_index: usize,
}

/// A region of a `.poly` file: a point inside it, its attribute and its
/// maximum triangle area (`None` where the file gives a negative area or none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// A point inside it.
    pub point: DVec2,
    /// Its regional attribute.
    pub attribute: f64,
    /// Its maximum triangle area, if any.
    pub max_area: Option<f64>,
}

/// A `.poly` file: a planar straight-line graph.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct PolyFile {
    /// The vertices.
    pub nodes: NodeFile,
    /// Whether the vertices were in the `.poly` file itself (else they came
    /// from the `.node` file passed to [`parse_poly`]).
    pub nodes_in_poly: bool,
    /// The segments, as 0-based vertex indices.
    pub segments: Vec<[usize; 2]>,
    /// One boundary marker per segment, when the file has them.
    pub segment_markers: Option<Vec<i32>>,
    /// A point inside each hole.
    pub holes: Vec<DVec2>,
    /// The regional attributes and area limits.
    pub regions: Vec<Region>,
}

impl PolyFile {
    /// The graph for `petal_update::pslg::build_pslg`: the vertices, the
    /// segments with their markers (0 without), the holes and the regions.
    ///
    /// ```
    /// let text = "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
    /// let poly = petal_io::triangle::parse_poly(text, "t.poly", None).unwrap();
    /// let pslg = poly.to_pslg();
    /// assert_eq!((pslg.points.len(), pslg.segments.len()), (3, 3));
    /// let built = petal_update::pslg::build_pslg(&pslg, Default::default()).unwrap();
    /// assert_eq!(built.mesh.domain_triangles().count(), 1);
    /// ```
    pub fn to_pslg(&self) -> petal_update::pslg::Pslg {
        use petal_update::pslg::{Pslg, RegionSpec, Segment};
        Pslg {
            points: self.nodes.points.clone(),
            segments: self
                .segments
                .iter()
                .enumerate()
                .map(|(i, &[a, b])| Segment {
                    a,
                    b,
                    marker: self.segment_markers.as_ref().map_or(0, |m| m[i]),
                })
                .collect(),
            holes: self.holes.clone(),
            regions: self
                .regions
                .iter()
                .map(|r| RegionSpec {
                    point: r.point,
                    attribute: r.attribute,
                    max_area: r.max_area,
                })
                .collect(),
        }
    }
}

// ---- reading ---------------------------------------------------------------

struct Record<'a> {
    file: &'a str,
    line: usize,
    tokens: Vec<&'a str>,
}

impl Record<'_> {
    fn err(&self, message: impl Into<String>) -> IoError {
        IoError::parse(self.file, self.line, message)
    }

    fn int(&self, i: usize, what: impl Display) -> Result<i64, IoError> {
        let tok = self
            .tokens
            .get(i)
            .ok_or_else(|| self.err(format!("expected {what}, found the end of the line")))?;
        tok.parse::<i64>()
            .map_err(|_| self.err(format!("expected {what} (an integer), found `{tok}`")))
    }

    fn int_or(&self, i: usize, what: impl Display, default: i64) -> Result<i64, IoError> {
        if i < self.tokens.len() {
            self.int(i, what)
        } else {
            Ok(default)
        }
    }

    fn float(&self, i: usize, what: impl Display) -> Result<f64, IoError> {
        let tok = self
            .tokens
            .get(i)
            .ok_or_else(|| self.err(format!("expected {what}, found the end of the line")))?;
        tok.parse::<f64>()
            .map_err(|_| self.err(format!("expected {what} (a number), found `{tok}`")))
    }

    fn float_or(&self, i: usize, what: impl Display, default: f64) -> Result<f64, IoError> {
        if i < self.tokens.len() {
            self.float(i, what)
        } else {
            Ok(default)
        }
    }

    /// A boundary marker: an integer that fits in 32 bits, as Triangle's.
    fn marker(&self, i: usize) -> Result<i32, IoError> {
        let v = self.int_or(i, "a boundary marker", 0)?;
        i32::try_from(v).map_err(|_| {
            self.err(format!(
                "a boundary marker must lie in {} to {} (32 bits), found {v}",
                i32::MIN,
                i32::MAX
            ))
        })
    }

    fn count(&self, i: usize, what: impl Display + Copy, default: i64) -> Result<usize, IoError> {
        let v = self.int_or(i, what, default)?;
        usize::try_from(v).map_err(|_| self.err(format!("{what} must not be negative, found {v}")))
    }
}

struct Records<'a> {
    file: &'a str,
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    last_line: usize,
    /// The text's length in bytes: what sizes are measured against, since a
    /// header may claim anything.
    bytes: usize,
}

impl<'a> Records<'a> {
    fn new(text: &'a str, file: &'a str) -> Records<'a> {
        Records {
            file,
            lines: text.lines().enumerate(),
            last_line: 0,
            bytes: text.len(),
        }
    }

    /// Room to reserve for `count` records the header announces: no more
    /// than the text can hold (a record takes at least four bytes), so a
    /// header that claims billions reserves nothing it cannot fill.
    fn capacity(&self, count: usize) -> usize {
        count.min(self.bytes / 4 + 1)
    }

    fn next_record(&mut self) -> Option<Record<'a>> {
        for (i, line) in self.lines.by_ref() {
            self.last_line = i + 1;
            let content = line.split('#').next().unwrap_or("");
            let tokens: Vec<&str> = content.split_whitespace().collect();
            if !tokens.is_empty() {
                return Some(Record {
                    file: self.file,
                    line: i + 1,
                    tokens,
                });
            }
        }
        None
    }

    fn require(&mut self, what: impl Display) -> Result<Record<'a>, IoError> {
        self.next_record().ok_or_else(|| {
            IoError::parse(
                self.file,
                self.last_line + 1,
                format!("expected {what}, found the end of the file"),
            )
        })
    }
}

/// Checks the running number of item `k` (0-based) of a section, and learns
/// the numbering from the first.
fn check_number(
    rec: &Record,
    k: usize,
    first: &mut Option<usize>,
    what: &str,
) -> Result<(), IoError> {
    let n = rec.int(0, format_args!("the number of {what} {}", k + 1))?;
    match *first {
        None => {
            if n != 0 && n != 1 {
                return Err(rec.err(format!(
                    "the first {what} must be numbered 0 or 1, found {n}"
                )));
            }
            *first = Some(n as usize);
        }
        Some(f) => {
            if n != (k + f) as i64 {
                return Err(rec.err(format!(
                    "{what} numbers must be consecutive: expected {}, found {n}",
                    k + f
                )));
            }
        }
    }
    Ok(())
}

fn index(
    rec: &Record,
    i: usize,
    what: impl Display + Copy,
    first_index: usize,
    count: usize,
) -> Result<usize, IoError> {
    let v = rec.int(i, what)?;
    let z = v.saturating_sub(first_index as i64);
    if z < 0 || z as usize >= count {
        let last = count as i64 - 1 + first_index as i64;
        return Err(rec.err(format!(
            "{what} is {v}, but the vertices are numbered {first_index} to {last}"
        )));
    }
    Ok(z as usize)
}

fn read_vertices(
    records: &mut Records,
    header: &Record,
    count: usize,
) -> Result<NodeFile, IoError> {
    let dim = header.int_or(1, "the dimension", 2)?;
    if dim != 2 {
        return Err(header.err(format!("the dimension must be 2, found {dim}")));
    }
    let attribute_count = header.count(2, "the number of attributes", 0)?;
    let has_markers = match header.int_or(3, "the number of boundary markers", 0)? {
        0 => false,
        1 => true,
        m => {
            return Err(header.err(format!(
                "the number of boundary markers must be 0 or 1, found {m}"
            )))
        }
    };
    // Missing attributes read as 0, as in Triangle, but only as many as the
    // text could have held: a header asking for 1e7 attributes of three
    // vertices is refused, not met with 240 MB of zeros.
    if attribute_count > 0 && count.saturating_mul(attribute_count) > records.bytes / 2 + 1024 {
        return Err(header.err(format!(
            "the header claims {attribute_count} attributes for each of {count} vertices, more numbers than a file of {} bytes can hold",
            records.bytes
        )));
    }
    let mut node = NodeFile {
        points: Vec::with_capacity(records.capacity(count)),
        attribute_count,
        attributes: Vec::new(),
        markers: has_markers.then(Vec::new),
        first_index: 0,
    };
    let mut first = None;
    for k in 0..count {
        let rec = records.require(format_args!("vertex {} of {count}", k + first.unwrap_or(0)))?;
        check_number(&rec, k, &mut first, "vertex")?;
        let x = rec.float(1, "an x coordinate")?;
        let y = rec.float(2, "a y coordinate")?;
        let p = check_point(DVec2::new(x, y)).map_err(|e| rec.err(e.to_string()))?;
        node.points.push(p);
        for a in 0..attribute_count {
            node.attributes
                .push(rec.float_or(3 + a, "an attribute", 0.0)?);
        }
        if let Some(m) = node.markers.as_mut() {
            m.push(rec.marker(3 + attribute_count)?);
        }
    }
    node.first_index = first.unwrap_or(0);
    Ok(node)
}

/// Reads a `.node` file. `file` names it in errors.
pub fn parse_node(text: &str, file: &str) -> Result<NodeFile, IoError> {
    let mut records = Records::new(text, file);
    let header =
        records.require("the header `<#vertices> <dimension> <#attributes> <#markers>`")?;
    let count = header.count(0, "the number of vertices", 0)?;
    read_vertices(&mut records, &header, count)
}

/// Reads an `.ele` file whose vertices are those of `nodes`.
pub fn parse_ele(text: &str, file: &str, nodes: &NodeFile) -> Result<EleFile, IoError> {
    let mut records = Records::new(text, file);
    let header = records.require("the header `<#triangles> <nodes per triangle> <#attributes>`")?;
    let count = header.count(0, "the number of triangles", 0)?;
    let per = header.count(1, "the number of nodes per triangle", 3)?;
    if per != 3 && per != 6 {
        return Err(header.err(format!("nodes per triangle must be 3 or 6, found {per}")));
    }
    let attribute_count = header.count(2, "the number of attributes", 0)?;
    if attribute_count > 0 && count.saturating_mul(attribute_count) > records.bytes / 2 + 1024 {
        return Err(header.err(format!(
            "the header claims {attribute_count} attributes for each of {count} triangles, more numbers than a file of {} bytes can hold",
            records.bytes
        )));
    }
    let mut ele = EleFile {
        triangles: Vec::with_capacity(records.capacity(count)),
        attribute_count,
        attributes: Vec::new(),
        first_index: 0,
    };
    let mut first = None;
    let n = nodes.points.len();
    for k in 0..count {
        let rec = records.require(format_args!(
            "triangle {} of {count}",
            k + first.unwrap_or(0)
        ))?;
        check_number(&rec, k, &mut first, "triangle")?;
        let mut t = [0; 3];
        for (c, slot) in t.iter_mut().enumerate() {
            *slot = index(
                &rec,
                1 + c,
                format_args!("corner {}", c + 1),
                nodes.first_index,
                n,
            )?;
        }
        // Second-order triangles: the three extra nodes are read and dropped.
        for c in 3..per {
            index(
                &rec,
                1 + c,
                format_args!("node {}", c + 1),
                nodes.first_index,
                n,
            )?;
        }
        ele.triangles.push(t);
        for a in 0..attribute_count {
            ele.attributes
                .push(rec.float_or(1 + per + a, "an attribute", 0.0)?);
        }
    }
    ele.first_index = first.unwrap_or(nodes.first_index);
    Ok(ele)
}

/// Segments or edges with their optional markers.
type Segments = (Vec<[usize; 2]>, Option<Vec<i32>>);

fn read_segments(records: &mut Records, nodes: &NodeFile, what: &str) -> Result<Segments, IoError> {
    let header = records.require(format_args!("the {what} header `<#{what}s> <#markers>`"))?;
    let count = header.count(0, format_args!("the number of {what}s"), 0)?;
    let has_markers = header.int_or(1, "the number of boundary markers", 0)? != 0;
    let mut segs = Vec::with_capacity(records.capacity(count));
    let mut markers = has_markers.then(Vec::new);
    let mut first = None;
    for k in 0..count {
        let rec = records.require(format_args!("{what} {} of {count}", k + first.unwrap_or(0)))?;
        check_number(&rec, k, &mut first, what)?;
        let a = index(
            &rec,
            1,
            "the first endpoint",
            nodes.first_index,
            nodes.points.len(),
        )?;
        let b = index(
            &rec,
            2,
            "the second endpoint",
            nodes.first_index,
            nodes.points.len(),
        )?;
        segs.push([a, b]);
        if let Some(m) = markers.as_mut() {
            m.push(rec.marker(3)?);
        }
    }
    Ok((segs, markers))
}

/// Reads a `.poly` file. When its vertex count is 0 the vertices come from
/// `node` (Triangle reads the `.node` file of the same name); it is an error
/// if none is given then.
pub fn parse_poly(text: &str, file: &str, node: Option<&NodeFile>) -> Result<PolyFile, IoError> {
    let mut records = Records::new(text, file);
    let header =
        records.require("the header `<#vertices> <dimension> <#attributes> <#markers>`")?;
    let count = header.count(0, "the number of vertices", 0)?;
    let (nodes, nodes_in_poly) = if count > 0 {
        (read_vertices(&mut records, &header, count)?, true)
    } else {
        match node {
            Some(n) => (n.clone(), false),
            None => {
                return Err(
                    header.err("the .poly file lists no vertices, and no .node file was given")
                );
            }
        }
    };
    let (segments, segment_markers) = read_segments(&mut records, &nodes, "segment")?;
    let mut holes = Vec::new();
    if let Some(h) = records.next_record() {
        let count = h.count(0, "the number of holes", 0)?;
        for k in 0..count {
            let rec = records.require(format_args!("hole {} of {count}", k + 1))?;
            let p = DVec2::new(rec.float(1, "a hole's x")?, rec.float(2, "a hole's y")?);
            holes.push(check_point(p).map_err(|e| rec.err(e.to_string()))?);
        }
    }
    let mut regions = Vec::new();
    if let Some(h) = records.next_record() {
        let count = h.count(0, "the number of regions", 0)?;
        for k in 0..count {
            let rec = records.require(format_args!("region {} of {count}", k + 1))?;
            let p = DVec2::new(rec.float(1, "a region's x")?, rec.float(2, "a region's y")?);
            let point = check_point(p).map_err(|e| rec.err(e.to_string()))?;
            let attribute = rec.float_or(3, "a regional attribute", 0.0)?;
            let area = rec.float_or(4, "a maximum area", -1.0)?;
            regions.push(Region {
                point,
                attribute,
                max_area: (area > 0.0).then_some(area),
            });
        }
    }
    if let Some(extra) = records.next_record() {
        return Err(extra.err("unexpected data after the regions section"));
    }
    Ok(PolyFile {
        nodes,
        nodes_in_poly,
        segments,
        segment_markers,
        holes,
        regions,
    })
}

/// Reads an `.edge` file over the vertices of `nodes`.
pub fn parse_edge(text: &str, file: &str, nodes: &NodeFile) -> Result<EdgeFile, IoError> {
    let mut records = Records::new(text, file);
    let (edges, markers) = read_segments(&mut records, nodes, "edge")?;
    Ok(EdgeFile {
        edges,
        markers,
        first_index: nodes.first_index,
    })
}

/// Reads an `.area` file: one area bound per triangle of an `.ele` file
/// of `triangle_count` triangles (Triangle's `-ra`); a bound that is not
/// positive means none, as in Triangle.
pub fn parse_area(
    text: &str,
    file: &str,
    triangle_count: usize,
) -> Result<Vec<Option<f64>>, IoError> {
    let mut records = Records::new(text, file);
    let header = records.require("the header `<#triangles>`")?;
    let count = header.count(0, "the number of triangles", 0)?;
    if count != triangle_count {
        return Err(header.err(format!(
            "the .ele file has {triangle_count} triangles, but this file gives {count} areas"
        )));
    }
    let mut areas = Vec::with_capacity(records.capacity(count));
    let mut first = None;
    for k in 0..count {
        let rec = records.require(format_args!(
            "triangle {} of {count}",
            k + first.unwrap_or(0)
        ))?;
        check_number(&rec, k, &mut first, "triangle")?;
        let area = rec.float(1, "the area bound")?;
        if area.is_nan() || area == f64::INFINITY {
            return Err(rec.err(format!("the area bound {area} is not a number")));
        }
        areas.push((area > 0.0).then_some(area));
    }
    Ok(areas)
}

/// Reads a `.neigh` file for `triangle_count` triangles numbered from
/// `first_index`.
pub fn parse_neigh(text: &str, file: &str, first_index: usize) -> Result<NeighFile, IoError> {
    let mut records = Records::new(text, file);
    let header = records.require("the header `<#triangles> <#neighbours per triangle>`")?;
    let count = header.count(0, "the number of triangles", 0)?;
    let per = header.count(1, "neighbours per triangle", 3)?;
    if per != 3 {
        return Err(header.err(format!("neighbours per triangle must be 3, found {per}")));
    }
    let mut neighbors = Vec::with_capacity(records.capacity(count));
    let mut first = None;
    for k in 0..count {
        let rec = records.require(format_args!(
            "triangle {} of {count}",
            k + first.unwrap_or(first_index)
        ))?;
        check_number(&rec, k, &mut first, "triangle")?;
        let mut n = [None; 3];
        for (c, slot) in n.iter_mut().enumerate() {
            let v = rec.int(1 + c, "a neighbour")?;
            if v >= 0 {
                let z = v - first_index as i64;
                if z < 0 || z as usize >= count {
                    return Err(rec.err(format!("neighbour {v} is not a triangle of this file")));
                }
                *slot = Some(z as usize);
            } else if v != -1 {
                return Err(rec.err(format!("a missing neighbour is written -1, found {v}")));
            }
        }
        neighbors.push(n);
    }
    Ok(NeighFile {
        neighbors,
        first_index,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn area_files_give_a_bound_or_none_per_triangle() {
        let areas = parse_area("# bounds\n3\n1 0.5\n2 -1\n3 0 # none\n", "a.area", 3).unwrap();
        assert_eq!(areas, vec![Some(0.5), None, None]);
        let zero_based = parse_area("2\n0 1e-3\n1 2\n", "a.area", 2).unwrap();
        assert_eq!(zero_based, vec![Some(1e-3), Some(2.0)]);
        for (text, want) in [
            ("2\n1 0.5\n2 0.5\n", "the .ele file has 3 triangles"),
            ("3\n1 0.5\n2 x\n3 1\n", "a.area:3"),
            ("3\n1 0.5\n2 nan\n3 1\n", "not a number"),
            ("3\n1 0.5\n2 0.5\n", "expected triangle 3 of 3"),
        ] {
            let err = parse_area(text, "a.area", 3).unwrap_err().to_string();
            assert!(err.contains(want), "{text:?}: {err}");
        }
    }

    #[test]
    fn node_errors_name_line_and_expectation() {
        let cases = [
            ("", "1: expected the header"),
            ("2 3 0 0\n", "1: the dimension must be 2, found 3"),
            (
                "2 2 0 0\n1 0 0\n",
                "3: expected vertex 2 of 2, found the end of the file",
            ),
            (
                "2 2 0 0\n1 0 0\n3 1 1\n",
                "3: vertex numbers must be consecutive: expected 2, found 3",
            ),
            (
                "1 2 0 0\n5 0 0\n",
                "2: the first vertex must be numbered 0 or 1, found 5",
            ),
            (
                "1 2 0 0\n0 zero 0\n",
                "2: expected an x coordinate (a number), found `zero`",
            ),
            (
                "1 2 0 0\n0 0\n",
                "2: expected a y coordinate, found the end of the line",
            ),
            ("1 2 0 0\n0 nan 0\n", "2: point (NaN, 0)"),
            ("1 2 0 0\n0 1e-320 0\n", "magnitude is outside"),
            (
                "-1 2 0 0\n",
                "1: the number of vertices must not be negative",
            ),
            ("1 2 0 2\n", "boundary markers must be 0 or 1"),
        ];
        for (text, want) in cases {
            let err = parse_node(text, "f.node").unwrap_err().to_string();
            assert!(
                err.starts_with("f.node:") && err.contains(want),
                "{text:?}: {err}"
            );
        }
    }

    #[test]
    fn node_round_trip_with_attributes_markers_and_comments() {
        let text = "# header next\n3 2 2 1 # trailing\n\n0 0.5 -1e3 7 8 2\n1 1 2 # no attributes or marker\n2 3 4 1 1 -5\n";
        let node = parse_node(text, "t.node").unwrap();
        assert_eq!(node.first_index, 0);
        assert_eq!(node.attributes, vec![7., 8., 0., 0., 1., 1.]);
        assert_eq!(node.markers, Some(vec![2, 0, -5]));
        let out = write_node(
            &node.points,
            2,
            &node.attributes,
            node.markers.as_deref(),
            0,
        );
        assert_eq!(parse_node(&out, "out.node").unwrap(), node);
    }

    #[test]
    fn ele_poly_edge_neigh_round_trip() {
        let node = parse_node("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n", "q.node").unwrap();
        let ele = parse_ele("2 3 0\n1 1 2 3\n2 1 3 4\n", "q.ele", &node).unwrap();
        assert_eq!(ele.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(
            parse_ele(&write_ele(&ele.triangles, 1), "o.ele", &node).unwrap(),
            ele
        );
        let bad = parse_ele("1 3 0\n1 1 2 9\n", "q.ele", &node)
            .unwrap_err()
            .to_string();
        assert!(
            bad.contains("q.ele:2: corner 3 is 9, but the vertices are numbered 1 to 4"),
            "{bad}"
        );

        let poly_text = "0 2 0 0\n2 1\n1 1 2 5\n2 3 4 6\n1\n1 0.5 0.5\n1\n1 0.2 0.2 3 0.1\n";
        let poly = parse_poly(poly_text, "q.poly", Some(&node)).unwrap();
        assert_eq!(poly.segments, vec![[0, 1], [2, 3]]);
        assert_eq!(poly.segment_markers, Some(vec![5, 6]));
        assert_eq!(poly.holes, vec![DVec2::new(0.5, 0.5)]);
        assert_eq!(poly.regions[0].max_area, Some(0.1));
        assert_eq!(
            parse_poly(&write_poly(&poly, true), "o.poly", None)
                .unwrap()
                .segments,
            poly.segments
        );
        assert!(parse_poly(poly_text, "q.poly", None)
            .unwrap_err()
            .to_string()
            .contains("no .node file"));

        let edge = parse_edge("2 1\n1 1 2 1\n2 2 3 0\n", "q.edge", &node).unwrap();
        assert_eq!(
            parse_edge(
                &write_edge(&edge.edges, edge.markers.as_deref(), 1),
                "o",
                &node
            )
            .unwrap(),
            edge
        );

        let neigh = parse_neigh("2 3\n1 -1 2 -1\n2 -1 -1 1\n", "q.neigh", 1).unwrap();
        assert_eq!(neigh.neighbors[0], [None, Some(1), None]);
        assert_eq!(
            parse_neigh(&write_neigh(&neigh.neighbors, 1), "o", 1).unwrap(),
            neigh
        );
        assert!(parse_neigh("1 3\n1 -2 -1 -1\n", "n", 1).is_err());
    }

    #[test]
    fn poly_with_trailing_garbage_is_refused() {
        let text = "1 2 0 0\n0 0 0\n0 0\n0\n0\nextra\n";
        let err = parse_poly(text, "g.poly", None).unwrap_err().to_string();
        assert!(err.contains("g.poly:6: unexpected data"), "{err}");
    }
}
