//! SVG pictures of meshes.
//!
//! Coordinates are mapped affinely onto a canvas of a fixed pixel width
//! before they are written, so a mesh at 1e-30 or at 1e30, or far from the
//! origin, draws the same as one in the unit square: SVG renderers work in
//! single precision and would otherwise lose it. Stroke widths and dot sizes
//! are in canvas pixels for the same reason.

use std::fmt::Write as _;

use petal_mesh::{Mesh, VertexId};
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
    /// Outline the convex hull.
    pub hull: bool,
    /// Draw constrained edges thicker, in another colour.
    pub constrained: bool,
    /// Line width of ordinary edges, in pixels.
    pub stroke_width: f64,
}

impl Default for SvgOptions {
    fn default() -> Self {
        SvgOptions {
            width: 800.0,
            vertex_ids: false,
            vertices: true,
            hull: true,
            constrained: true,
            stroke_width: 1.0,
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

    pub fn polygon(&mut self, pts: &[DVec2], style: &str) {
        let mut d = String::new();
        for p in pts {
            let q = self.map(*p);
            let _ = write!(d, "{:.2},{:.2} ", q.x, q.y);
        }
        let _ = writeln!(self.body, r#"<polygon points="{}" {style}/>"#, d.trim_end());
    }

    pub fn line(&mut self, a: DVec2, b: DVec2, style: &str) {
        let (a, b) = (self.map(a), self.map(b));
        let _ = writeln!(
            self.body,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" {style}/>"#,
            a.x, a.y, b.x, b.y
        );
    }

    pub fn dot(&mut self, p: DVec2, radius: f64, style: &str) {
        let q = self.map(p);
        let _ = writeln!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{radius}" {style}/>"#,
            q.x, q.y
        );
    }

    pub fn label(&mut self, p: DVec2, text: &str) {
        let q = self.map(p);
        let esc = text.replace('&', "&amp;").replace('<', "&lt;");
        let _ = writeln!(
            self.body,
            r##"<text x="{:.2}" y="{:.2}" font-size="11" font-family="sans-serif" fill="#333">{esc}</text>"##,
            q.x + 3.0,
            q.y - 3.0
        );
    }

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
        let p = mesh.position(v);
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
/// add their own items on top.
pub fn mesh_canvas(mesh: &Mesh, opts: &SvgOptions) -> SvgCanvas {
    let (lo, hi) = mesh_bounds(mesh);
    let mut c = SvgCanvas::new(lo, hi, opts.width);
    let sw = opts.stroke_width;
    // Drawn in canonical order (each triangle from its smallest vertex, the
    // list sorted), so a picture depends on the mesh and not on its arena.
    let mut triangles: Vec<[VertexId; 3]> = mesh
        .domain_triangles()
        .filter_map(|t| mesh.triangle_vertices(t).ok())
        .map(|v| {
            let m = (0..3).min_by_key(|&i| v[i]).unwrap_or(0);
            [v[m], v[(m + 1) % 3], v[(m + 2) % 3]]
        })
        .collect();
    triangles.sort_unstable();
    for v in triangles {
        let p = v.map(|v| mesh.position(v));
        c.polygon(
            &p,
            &format!(
                r##"fill="#dbe9f6" stroke="#2b5d8a" stroke-width="{sw}" stroke-linejoin="round""##
            ),
        );
    }
    if opts.hull {
        let hull: Vec<DVec2> = mesh.hull().iter().map(|&v| mesh.position(v)).collect();
        if mesh.triangle_count() == 0 {
            for w in hull.windows(2) {
                c.line(
                    w[0],
                    w[1],
                    &format!(r##"stroke="#111" stroke-width="{}""##, 2.0 * sw),
                );
            }
        } else {
            c.polygon(
                &hull,
                &format!(r##"fill="none" stroke="#111" stroke-width="{}""##, 2.0 * sw),
            );
        }
    }
    if opts.constrained {
        let mut constrained: Vec<[VertexId; 2]> = mesh
            .edges()
            .filter(|&e| mesh.is_constrained(e))
            .filter_map(|e| mesh.edge_vertices(e).ok())
            .map(|[a, b]| if a < b { [a, b] } else { [b, a] })
            .collect();
        constrained.sort_unstable();
        for [a, b] in constrained {
            {
                c.line(
                    mesh.position(a),
                    mesh.position(b),
                    &format!(r##"stroke="#c0392b" stroke-width="{}""##, 3.0 * sw),
                );
            }
        }
    }
    if opts.vertices || opts.vertex_ids {
        for v in mesh.vertices() {
            let p = mesh.position(v);
            if opts.vertices {
                c.dot(p, 2.0 * sw, r##"fill="#111""##);
            }
            if opts.vertex_ids {
                c.label(p, &v.index().to_string());
            }
        }
    }
    c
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
