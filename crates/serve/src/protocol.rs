//! The page's requests and the server's replies, as JSON.
//!
//! Every request names the session's version it was made against; a page
//! that is behind (another tab changed the mesh, or a reply was lost) gets
//! a `409` and asks for the whole mesh again, so a slot number in a request
//! always means the vertex the person saw.

use serde::{Deserialize, Serialize};

use crate::view::Delta;

/// The form of an update: Savchenko's any-triangulation algorithms, or
/// (constrained) Delaunay.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ModeName {
    /// `petal_update::Mode::Any`.
    Any,
    /// `petal_update::Mode::Delaunay`.
    #[default]
    Delaunay,
}

/// Where refinement puts a bad triangle's point.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum MethodName {
    /// Ruppert's and Chew's circumcentres.
    Circumcenter,
    /// Üngör's off-centres (Triangle's rule).
    #[default]
    OffCenter,
    /// Erten and Üngör's locally optimal points (aCute).
    Acute,
}

/// One request on a session.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Request {
    /// The version the page is at (from its last reply).
    pub version: u64,
    /// The form of the update (ignored by the other actions).
    #[serde(default)]
    pub mode: ModeName,
    /// What to do.
    #[serde(flatten)]
    pub action: Action,
}

/// What a request asks for. Vertices are named by slot, as in the deltas.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum Action {
    /// Insert a vertex at a point.
    InsertVertex {
        /// The point.
        x: f64,
        /// The point.
        y: f64,
    },
    /// Delete a vertex (with its constraints, in Delaunay form).
    DeleteVertex {
        /// The vertex slot.
        v: u32,
    },
    /// Insert the edge between two vertices (Savchenko's open edge).
    InsertEdge {
        /// One end.
        a: u32,
        /// The other end.
        b: u32,
    },
    /// Insert an edge between two new points (Savchenko's closed edge).
    InsertClosedEdge {
        /// First point.
        x1: f64,
        /// First point.
        y1: f64,
        /// Second point.
        x2: f64,
        /// Second point.
        y2: f64,
    },
    /// Delete an edge and keep its ends (a stabbing segment, or the
    /// answer that there is none).
    DeleteEdge {
        /// One end.
        a: u32,
        /// The other end.
        b: u32,
    },
    /// Delete an edge with both its ends.
    DeleteClosedEdge {
        /// One end.
        a: u32,
        /// The other end.
        b: u32,
    },
    /// Refinement steps toward the bounds.
    Refine {
        /// Where the points go.
        #[serde(default)]
        method: MethodName,
        /// The smallest angle, in degrees.
        min_angle: f64,
        /// The largest angle, in degrees, if bounded.
        #[serde(default)]
        max_angle: Option<f64>,
        /// The largest area, if bounded.
        #[serde(default)]
        max_area: Option<f64>,
        /// aCute's relocation of free vertices (the default); `false`:
        /// the method's classic algorithm, which only inserts.
        #[serde(default = "yes")]
        relocate: bool,
        /// How many Steiner points at most; none: to the end (in slices of
        /// a quarter second, `done` says when it is). A request holds its
        /// session five seconds at most, whatever it asks.
        #[serde(default)]
        steps: Option<u64>,
        /// A further slice of the same run: no new undo entry.
        #[serde(default)]
        resume: bool,
    },
    /// Undo the last change.
    Undo,
    /// Redo the last undone change.
    Redo,
    /// The whole mesh again (a page that fell behind).
    Sync,
}

/// serde's default for a switch that is on unless asked otherwise.
fn yes() -> bool {
    true
}

/// The server's answer to a request.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Reply {
    /// The session's version after the request.
    pub version: u64,
    /// What changed.
    pub delta: Delta,
    /// Why nothing changed, when the mesh refused (the mesh is exactly as
    /// it was).
    pub refused: Option<String>,
    /// A note on what happened (what the refinement did, a repair).
    pub note: Option<String>,
    /// What to highlight for a moment.
    pub highlight: Highlight,
    /// Counts for the page's status line.
    pub status: Status,
}

/// What the update did, beyond the triangles it changed (which the page
/// highlights from the delta itself).
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Highlight {
    /// The stabbing segment that replaced a deleted open edge (vertex
    /// slots).
    pub stab: Option<[u32; 2]>,
    /// The edge that could not be deleted, with the vertices that see it
    /// (Savchenko Fig. 3.4 A): slots.
    pub unremovable: Option<[u32; 2]>,
    /// The hull edges the update made (vertex slots): the lids of the
    /// three-coins scan over the chain a deleted hull vertex leaves (its
    /// pockets are the new triangles under them), or the edges to a vertex
    /// inserted outside the hull.
    pub lids: Vec<[u32; 2]>,
    /// The edges Lawson flips made (vertex slots): where a Delaunay-form
    /// update restored the property after its hole or cavity was filled.
    pub flips: Vec<[u32; 2]>,
    /// `x, y, kind` of each Steiner point of the last refinement slice
    /// (kind: the index in [`STEINER_KINDS`]), the first 4096.
    pub steiner: Vec<f64>,
}

/// The names of the Steiner point kinds, as [`Highlight::steiner`] numbers
/// them.
pub const STEINER_KINDS: [&str; 7] = [
    "segment",
    "circumcenter",
    "off_center",
    "voronoi_edge",
    "sink",
    "relocated",
    "removed",
];

/// The status line.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Status {
    /// Live vertices.
    pub vertices: usize,
    /// Finite triangles (with holes).
    pub triangles: usize,
    /// Whether the mesh claims the (constrained) Delaunay property.
    pub delaunay: bool,
    /// Undo entries.
    pub undo: usize,
    /// Redo entries.
    pub redo: usize,
    /// The refinement, while one is going.
    pub refine: Option<RefineStatus>,
}

/// Where a refinement stands.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct RefineStatus {
    /// Steiner points by kind, in the order of [`STEINER_KINDS`].
    pub steiner: [usize; 7],
    /// Free vertices deleted again (Chew's rule).
    pub deleted: usize,
    /// Whether nothing is left to do.
    pub done: bool,
    /// Domain triangles still breaking a bound.
    pub bad: usize,
    /// Triangles left alone as unfixable.
    pub unfixable: usize,
    /// The smallest angle, in degrees.
    pub min_angle: f64,
    /// The largest angle, in degrees.
    pub max_angle: f64,
}

/// A new session (or a copy of one, for the side-by-side view).
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
pub struct Open {
    /// The session whose mesh the new one starts from.
    #[serde(default)]
    pub fork: Option<String>,
}

/// The reply to [`Open`].
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Opened {
    /// The session's name, for the URLs of its requests.
    pub id: String,
    /// The file the mesh came from.
    pub name: String,
    /// The first reply: the whole mesh.
    #[serde(flatten)]
    pub reply: Reply,
}
