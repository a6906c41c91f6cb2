//! What refinement is asked for, what it may refuse, and what each step
//! reports: the public vocabulary of the crate.

use petal_mesh::{DVec2, MeshError, VertexId};

/// Where a bad triangle's Steiner point goes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Placement {
    /// The circumcentre (Ruppert; Chew's second algorithm).
    Circumcenter,
    /// Üngör's off-centre: on the bisector of the shortest edge, no
    /// farther than needed for the bound (Triangle's default since 1.6);
    /// fewer Steiner points than circumcentres.
    #[default]
    OffCenter,
    /// Erten and Üngör's locally optimal point (aCute): the point of the
    /// shortest edge's petal furthest from every vertex, an off-centre, a
    /// point on another Voronoi edge, a sink (another circumcentre) or the
    /// circumcentre, whichever is furthest.
    LocallyOptimal,
}

/// When a vertex encroaches a subsegment (and the subsegment is split).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Encroachment {
    /// Inside the subsegment's diametral circle: the angle it subtends is
    /// obtuse (Ruppert). Every triangle then ends Delaunay in the ordinary
    /// sense along the segments too.
    #[default]
    DiametralCircle,
    /// Inside the subsegment's diametral lens: the angle it subtends is at
    /// least 180 degrees less twice the angle bound (Chew; Triangle's rule
    /// unless `-D`). Fewer segment splits, so fewer Steiner points.
    DiametralLens,
}

/// Which segments may take Steiner points (Triangle's `-Y` and `-YY`).
///
/// A protected segment is never split. A Steiner point that encroaches only
/// protected segments is inserted all the same (Triangle's rule), and a
/// bad triangle whose point lies beyond a protected segment is left alone
/// and reported ([`Unfixable::ProtectedSegment`](crate::Unfixable::ProtectedSegment)): the angle bound then
/// holds only away from those segments.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SegmentSplits {
    /// Every segment may be split.
    #[default]
    All,
    /// Segments with the domain on one side only (the outer boundary and
    /// the holes' boundaries) stay whole (`-Y`).
    InteriorOnly,
    /// No segment is split (`-YY`).
    Never,
}

/// What to refine to. The default asks for nothing but the domain's
/// conformity; its placement is the off-centre, with aCute's relocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The smallest angle allowed, in degrees (`-q`), below 60.
    pub min_angle: Option<f64>,
    /// The largest angle allowed, in degrees (aCute's `-U`), above 60 and
    /// below 180. Every triangle above it is split as a thin one is; the
    /// locally optimal placement then keeps its candidates where the new
    /// triangle on the shortest edge has every angle between the bounds
    /// (Erten and Üngör's slice). No termination guarantee comes with it:
    /// the Steiner cap ends a run that cannot reach it.
    pub max_angle: Option<f64>,
    /// The largest triangle area allowed (`-a`).
    pub max_area: Option<f64>,
    /// Use each region's own area bound where it has one (`-a` without a
    /// number): region `i + 1` of the mesh takes `regions[i]`.
    pub region_areas: bool,
    /// Where Steiner points go.
    pub placement: Placement,
    /// Which vertices encroach a subsegment.
    pub encroachment: Encroachment,
    /// At most this many Steiner points (`-S`).
    pub max_steiner: Option<usize>,
    /// Which segments may be split (`-Y`, `-YY`).
    pub split_segments: SegmentSplits,
    /// aCute's relocation, with every placement (on by default): before a
    /// triangle a little below the bound gets a new point, a free corner of
    /// it moves, if the feasible regions of its link's edges meet and their
    /// common point makes its whole new star good. It takes the locally
    /// optimal points from 38 degrees to 42 and the off-centres from 34 to
    /// 40, and saves a fifth of the points at 34 with the former, two fifths
    /// with the latter (docs/performance.md). With it, for angle bounds
    /// below 30 degrees, a closing sweep deletes the Steiner points whose
    /// deletion leaves every triangle it changes good
    /// ([`SteinerKind::Removed`]). Off, the off-centres are Triangle's
    /// algorithm and the circumcentres Ruppert's.
    pub relocate: bool,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            min_angle: None,
            max_angle: None,
            max_area: None,
            region_areas: false,
            placement: Placement::default(),
            encroachment: Encroachment::default(),
            max_steiner: None,
            split_segments: SegmentSplits::default(),
            relocate: true,
        }
    }
}

/// Why refinement cannot start.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RefineError {
    /// The angle bound is not a number in `[0, 60)` degrees.
    #[error("the minimum angle must be at least 0 and below 60 degrees, not {0}")]
    BadAngle(f64),
    /// The area bound is not a positive number.
    #[error("the maximum area must be a positive number, not {0}")]
    BadArea(f64),
    /// The largest-angle bound is not above 60 and below 180 degrees.
    #[error("the maximum angle must be above 60 and below 180 degrees, not {0}")]
    BadMaxAngle(f64),
    /// The mesh is not constrained Delaunay (refinement keeps that
    /// property and needs it from the start).
    #[error("refinement needs a constrained Delaunay mesh")]
    NotDelaunay,
    /// The mesh refused an operation it should have taken: a bug, reported
    /// rather than hidden.
    #[error("internal error: the mesh refused a refinement step: {0}")]
    Mesh(#[from] MeshError),
}

/// What a Steiner point is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SteinerKind {
    /// On a segment, splitting an encroached subsegment.
    Segment,
    /// A bad triangle's circumcentre.
    Circumcenter,
    /// A bad triangle's off-centre (aCute's type I).
    OffCenter,
    /// A point where a Voronoi edge other than the shortest edge's dual
    /// leaves the petal (aCute's type II).
    VoronoiEdge,
    /// Another triangle's circumcentre inside the petal (aCute's type III,
    /// a sink).
    Sink,
    /// No new point: a free corner of the bad triangle moved to where its
    /// star is good (aCute's relocation; `Step::vertex` is the vertex at
    /// its new place).
    Relocated,
    /// No new point: a Steiner point deleted by the closing sweep (a free
    /// one, or one on a segment inside the domain, whose two subsegments
    /// become one), since the triangles meet every bound without it
    /// (`Step::vertex` is its handle, stale from then on; `Step::point`
    /// where it was).
    Removed,
}

/// One step of refinement: the point inserted (or moved, or deleted), and
/// why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The new vertex (the moved one, the deleted one).
    pub vertex: VertexId,
    /// Where it is.
    pub point: DVec2,
    /// What it is.
    pub kind: SteinerKind,
    /// The subsegment it split, or the bad triangle it was for.
    pub cause: Cause,
}

/// Why a step was taken.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cause {
    /// The subsegment between these vertices was encroached.
    Encroached([VertexId; 2]),
    /// The triangle with these corners was bad.
    BadTriangle([VertexId; 3]),
    /// No triangle was bad any more, and the vertex was not needed (the
    /// closing sweep of [`SteinerKind::Removed`]).
    Unneeded,
}
