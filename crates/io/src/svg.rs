//! SVG pictures of meshes.
//!
//! Coordinates are mapped affinely onto a canvas of a fixed pixel width
//! before they are written, so a mesh at 1e-30 or at 1e30, or far from the
//! origin, draws the same as one in the unit square: SVG renderers work in
//! single precision and would otherwise lose it. Stroke widths and dot sizes
//! are in canvas pixels for the same reason.

use std::fmt::Write as _;

use petal_mesh::{Mesh, VertexId};

use crate::point;
use petal_predicates::DVec2;

/// What to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct SvgOptions {
    /// Canvas width in pixels (the height follows the aspect ratio).
    pub width: f64,
    /// Label every vertex with its index.
    pub vertex_ids: bool,
    /// Draw the vertices as dots.
    pub vertices: bool,
    /// Outline the domain's boundary (the convex hull for a mesh of points;
    /// a PSLG's segments and the edges of its eaten holes and concavities),
    /// and, dashed, the convex hull where it is not the boundary.
    pub hull: bool,
    /// A small legend of the line styles drawn, in the top left corner
    /// (off by default: it can cover a small figure; the command line's
    /// `--svg` turns it on).
    pub legend: bool,
    /// Draw constrained edges thicker, in another colour.
    pub constrained: bool,
    /// Line width of ordinary edges, in pixels.
    pub stroke_width: f64,
    /// Triangles to fill in a warning colour, by their corners (in any
    /// order): what refinement left bad, and why.
    pub marks: Vec<([VertexId; 3], Mark)>,
}

/// Why a triangle is marked in the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mark {
    /// It breaks a quality bound (drawn orange).
    Bad,
    /// It breaks a bound that no Steiner point can fix: at a small input
    /// angle, at the limit of floating point, or against a segment that
    /// may not be split (drawn red).
    Unfixable,
}

impl Mark {
    fn fill(self) -> &'static str {
        match self {
            Mark::Bad => "#f5b041",
            Mark::Unfixable => "#e74c3c",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Mark::Bad => "still bad",
            Mark::Unfixable => "unfixable",
        }
    }
}

impl Default for SvgOptions {
    fn default() -> Self {
        SvgOptions {
            width: 800.0,
            vertex_ids: false,
            vertices: true,
            hull: true,
            legend: false,
            constrained: true,
            stroke_width: 1.0,
            marks: Vec::new(),
        }
    }
}

/// A drawing surface in mesh coordinates; what [`mesh_svg`] draws on, and
/// what figures draw extra items on.
pub struct SvgCanvas {
    origin: DVec2,
    scale: f64,
    height: f64,
    width: f64,
    body: String,
}

impl SvgCanvas {
    /// A canvas `width` pixels wide showing the box `lo..hi` with a margin.
    pub fn new(lo: DVec2, hi: DVec2, width: f64) -> SvgCanvas {
        let width = if width.is_finite() && width > 0.0 {
            width
        } else {
            800.0
        };
        let extent = hi - lo;
        let span = extent.max_element();
        let margin = 0.04 * width;
        let inner = width - 2.0 * margin;
        let scale = if span > 0.0 && span.is_finite() {
            inner / span
        } else {
            1.0
        };
        let height = (extent.y * scale).max(0.0) + 2.0 * margin;
        let width = (extent.x * scale).max(0.0) + 2.0 * margin;
        SvgCanvas {
            origin: lo - DVec2::splat(margin / scale),
            scale,
            height,
            width,
            body: String::new(),
        }
    }

    /// Canvas pixels of a mesh point (y up in the mesh, down in SVG).
    pub fn map(&self, p: DVec2) -> DVec2 {
        let q = (p - self.origin) * self.scale;
        DVec2::new(q.x, self.height - q.y)
    }

    /// A closed polygon with an SVG style (attributes).
    pub fn polygon(&mut self, pts: &[DVec2], style: &str) {
        let mut d = String::new();
        for p in pts {
            let q = self.map(*p);
            let _ = write!(d, "{:.2},{:.2} ", q.x, q.y);
        }
        let _ = writeln!(self.body, r#"<polygon points="{}" {style}/>"#, d.trim_end());
    }

    /// A line segment with an SVG style.
    pub fn line(&mut self, a: DVec2, b: DVec2, style: &str) {
        let (a, b) = (self.map(a), self.map(b));
        let _ = writeln!(
            self.body,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" {style}/>"#,
            a.x, a.y, b.x, b.y
        );
    }

    /// A dot of `radius` at `p` with an SVG style.
    pub fn dot(&mut self, p: DVec2, radius: f64, style: &str) {
        let q = self.map(p);
        let _ = writeln!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{radius}" {style}/>"#,
            q.x, q.y
        );
    }

    /// A label beside a point, on a white halo so that it reads over edges.
    pub fn label(&mut self, p: DVec2, text: &str) {
        let q = self.map(p);
        let esc = text.replace('&', "&amp;").replace('<', "&lt;");
        let _ = writeln!(
            self.body,
            r##"<text x="{:.2}" y="{:.2}" font-size="10" font-family="sans-serif" fill="#222" stroke="white" stroke-width="2.5" paint-order="stroke">{esc}</text>"##,
            q.x + 2.5,
            q.y - 2.5
        );
    }

    /// A legend in the top left corner: a line of each style and its name.
    pub fn legend(&mut self, entries: &[(&str, &str)]) {
        if entries.is_empty() {
            return;
        }
        let height = 14.0 * entries.len() as f64 + 8.0;
        let _ = writeln!(
            self.body,
            r##"<rect x="4" y="4" width="132" height="{height}" fill="white" fill-opacity="0.85" stroke="#999" stroke-width="0.5"/>"##
        );
        for (i, (style, name)) in entries.iter().enumerate() {
            let y = 16.0 + 14.0 * i as f64;
            let _ = writeln!(
                self.body,
                r#"<line x1="10" y1="{:.1}" x2="34" y2="{:.1}" {style}/>"#,
                y - 4.0,
                y - 4.0
            );
            let _ = writeln!(
                self.body,
                r##"<text x="40" y="{y:.1}" font-size="10" font-family="sans-serif" fill="#222">{name}</text>"##
            );
        }
    }

    /// The SVG document.
    pub fn finish(self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w:.2} {h:.2}\" width=\"{w:.0}\" height=\"{h:.0}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{}</svg>\n",
            self.body,
            w = self.width,
            h = self.height
        )
    }
}

/// The bounding box of a mesh's vertices.
pub fn mesh_bounds(mesh: &Mesh) -> (DVec2, DVec2) {
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for v in mesh.vertices() {
        let p = point(mesh, v);
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if lo.x > hi.x {
        (DVec2::ZERO, DVec2::ONE)
    } else {
        (lo, hi)
    }
}

/// Draws `mesh` onto a fresh canvas and returns the canvas, for figures that
/// add their own items on top. Vertex labels are slot indices.
pub fn mesh_canvas(mesh: &Mesh, opts: &SvgOptions) -> SvgCanvas {
    mesh_canvas_labelled(mesh, opts, &|v| v.index().to_string())
}

/// [`mesh_canvas`] with vertex labels from `label` (a file's numbering, say).
pub fn mesh_canvas_labelled(
    mesh: &Mesh,
    opts: &SvgOptions,
    label: &dyn Fn(VertexId) -> String,
) -> SvgCanvas {
    let (lo, hi) = mesh_bounds(mesh);
    let mut c = SvgCanvas::new(lo, hi, opts.width);
    let sw = opts.stroke_width;
    let mut marks_drawn = draw_triangles(mesh, opts, &mut c);
    let edges = EdgeClasses::of(mesh);
    let constraint_style = format!(r##"stroke="#c0392b" stroke-width="{}""##, 2.5 * sw);
    let boundary_style = format!(r##"stroke="#111" stroke-width="{}""##, 2.0 * sw);
    let hull_style = format!(r##"stroke="#777" stroke-width="{sw}" stroke-dasharray="4 3""##);
    let mut legend: Vec<(&str, &str)> = Vec::new();
    if opts.constrained && !edges.inner_constraints.is_empty() {
        draw_lines(mesh, &edges.inner_constraints, &constraint_style, &mut c);
        legend.push((&constraint_style, "constraint"));
    }
    if opts.hull {
        draw_lines(mesh, &edges.boundary, &boundary_style, &mut c);
        if !edges.boundary.is_empty() {
            legend.push((&boundary_style, "domain boundary"));
        }
        draw_lines(mesh, &edges.outer_hull, &hull_style, &mut c);
        if !edges.outer_hull.is_empty() {
            legend.push((&hull_style, "convex hull"));
        }
    }
    marks_drawn.sort_by_key(|m| m.name());
    let mark_styles: Vec<(String, Mark)> = marks_drawn
        .iter()
        .map(|&m| {
            (
                format!(r##"stroke="{}" stroke-width="{}""##, m.fill(), 6.0 * sw),
                m,
            )
        })
        .collect();
    for (style, m) in &mark_styles {
        legend.push((style, m.name()));
    }
    if opts.legend {
        c.legend(&legend);
    }
    if opts.vertices || opts.vertex_ids {
        for v in mesh.vertices() {
            let p = point(mesh, v);
            if opts.vertices {
                c.dot(p, 2.0 * sw, r##"fill="#111""##);
            }
            if opts.vertex_ids {
                c.label(p, &label(v));
            }
        }
    }
    c
}

/// Draws the domain's triangles, in canonical order (each from its
/// smallest vertex, the list sorted) so that a picture depends on the mesh
/// and not on its arena; marked triangles in their mark's colour, the
/// others in their region's tint. Returns the marks drawn.
fn draw_triangles(mesh: &Mesh, opts: &SvgOptions, c: &mut SvgCanvas) -> Vec<Mark> {
    let mut triangles: Vec<([VertexId; 3], u32)> = mesh
        .domain_triangles()
        .filter_map(|t| {
            Some((
                mesh.triangle_vertices(t).ok()?,
                mesh.triangle_region(t).ok()?,
            ))
        })
        .map(|(v, r)| {
            let m = (0..3).min_by_key(|&i| v[i]).unwrap_or(0);
            ([v[m], v[(m + 1) % 3], v[(m + 2) % 3]], r)
        })
        .collect();
    triangles.sort_unstable();
    // Regions (a PSLG's regional attributes) in their own tints.
    const TINTS: [&str; 4] = ["#dbe9f6", "#dff2dc", "#f8e8d4", "#ece0f4"];
    let sorted = |mut v: [VertexId; 3]| {
        v.sort_unstable();
        v
    };
    let marks: std::collections::HashMap<[VertexId; 3], Mark> =
        opts.marks.iter().map(|&(v, m)| (sorted(v), m)).collect();
    let mut marks_drawn: Vec<Mark> = Vec::new();
    let sw = opts.stroke_width;
    for (v, region) in triangles {
        let p = v.map(|v| point(mesh, v));
        let tint = match marks.get(&sorted(v)) {
            Some(&mark) => {
                if !marks_drawn.contains(&mark) {
                    marks_drawn.push(mark);
                }
                mark.fill()
            }
            None => TINTS[region as usize % TINTS.len()],
        };
        c.polygon(
            &p,
            &format!(
                r##"fill="{tint}" stroke="#2b5d8a" stroke-width="{sw}" stroke-linejoin="round""##
            ),
        );
    }
    marks_drawn
}

/// Each finite edge of a mesh once, by what it is, each list sorted.
struct EdgeClasses {
    /// Constraints inside the domain.
    inner_constraints: Vec<[VertexId; 2]>,
    /// The domain's boundary.
    boundary: Vec<[VertexId; 2]>,
    /// The rest of the convex hull.
    outer_hull: Vec<[VertexId; 2]>,
}

impl EdgeClasses {
    fn of(mesh: &Mesh) -> EdgeClasses {
        let in_domain = |t: petal_mesh::TriangleId| {
            mesh.triangle_region(t)
                .is_ok_and(|r| r != Mesh::OUTSIDE_REGION)
        };
        let mut classes = EdgeClasses {
            inner_constraints: Vec::new(),
            boundary: Vec::new(),
            outer_hull: Vec::new(),
        };
        for e in mesh.edges() {
            let Ok([a, b]) = mesh.edge_vertices(e) else {
                continue;
            };
            let key = if a < b { [a, b] } else { [b, a] };
            let here = in_domain(e.triangle());
            let twin = mesh.twin(e).ok().flatten();
            let there = twin.is_some_and(|f| in_domain(f.triangle()));
            if here != there {
                classes.boundary.push(key);
            } else if here && mesh.is_constrained(e) == Ok(true) {
                classes.inner_constraints.push(key);
            } else if twin.is_none() {
                classes.outer_hull.push(key);
            }
        }
        if mesh.triangle_count() == 0 {
            // A chain of collinear points: its pieces are the boundary.
            for w in mesh.hull().windows(2) {
                classes.boundary.push([w[0], w[1]]);
            }
        }
        for list in [
            &mut classes.inner_constraints,
            &mut classes.boundary,
            &mut classes.outer_hull,
        ] {
            list.sort_unstable();
        }
        classes
    }
}

/// Draws the edges `list` of `mesh` in `style`.
fn draw_lines(mesh: &Mesh, list: &[[VertexId; 2]], style: &str, c: &mut SvgCanvas) {
    for [a, b] in list {
        c.line(point(mesh, *a), point(mesh, *b), style);
    }
}

/// An SVG picture of `mesh`.
///
/// ```
/// use petal_mesh::{Mesh, DVec2};
/// use petal_io::svg::{mesh_svg, SvgOptions};
/// let m = Mesh::delaunay(&[DVec2::new(0.0, 0.0), DVec2::new(1e30, 0.0), DVec2::new(0.0, 1e30)]).unwrap().mesh;
/// let svg = mesh_svg(&m, &SvgOptions::default());
/// assert!(svg.starts_with("<svg") && svg.contains("<polygon"));
/// ```
pub fn mesh_svg(mesh: &Mesh, opts: &SvgOptions) -> String {
    mesh_canvas(mesh, opts).finish()
}

/// [`mesh_svg`] with vertex labels from `label`.
pub fn mesh_svg_labelled(
    mesh: &Mesh,
    opts: &SvgOptions,
    label: &dyn Fn(VertexId) -> String,
) -> String {
    mesh_canvas_labelled(mesh, opts, label).finish()
}
