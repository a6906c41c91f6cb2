//! Quality refinement of constrained Delaunay meshes: Steiner points until
//! every triangle meets an angle bound and an area bound, as Triangle's
//! `-q` and `-a` (Fleischmann's dissertation §5.6, "Steiner Points and
//! Steiner Triangulation"; Ruppert 1995; Chew 1993; Üngör's off-centres;
//! Shewchuk, "Delaunay refinement algorithms for triangular mesh
//! generation", 2002).
//!
//! # The loop
//! Two queues: constrained edges (subsegments) that are encroached (a
//! vertex inside their diametral circle), and bad triangles: too large
//! ones first, largest first, then those with an angle below the bound,
//! shortest edge first (`queue.rs` says why). Encroached
//! subsegments go first: each is split on a concentric shell (or at its
//! midpoint), so that the circumcentre of every triangle then lies inside
//! the domain. A bad triangle gets its circumcentre, its off-centre, or
//! ([`Placement::LocallyOptimal`]) Erten and Üngör's locally optimal point
//! ("Quality triangulations with locally optimal Steiner points", 2009),
//! unless that point encroaches a subsegment: then it is not inserted, the
//! subsegments it encroaches are split instead, and the triangle waits
//! (Ruppert's rule,
//! Fleischmann Fig. 5.9). Before a triangle a little below the bound gets
//! a point, a free corner of it may move instead (Erten and Üngör's
//! relocation, with every placement unless [`Options::relocate`] is off).
//! Once no triangle is bad, below 30° a closing sweep tries each Steiner
//! point off the domain's boundary once and deletes those the bounds do
//! not need ([`SteinerKind::Removed`]).
//! Every insertion, move and deletion is the mesh's in-place constrained
//! Delaunay update, so the mesh stays constrained Delaunay after every step.
//!
//! # Termination
//! Ruppert's argument bounds the Steiner points for angle bounds up to
//! 20.7° when input angles are at least 60°; concentric shells extend it in
//! practice to small input angles and bounds near 34°. Three rules make
//! every run end whatever the input:
//! * a triangle whose shortest edge joins two Steiner points on two
//!   segments that meet at an input vertex, at equal distances from it, is
//!   left alone (it stands on a small input angle, and no point fixes it)
//!   and reported;
//! * a point that rounding cannot place (on an existing vertex, or a split
//!   the exact checks refuse) is not inserted, and its triangle or segment
//!   is reported;
//! * a cap on the Steiner points ([`Options::max_steiner`]; by default
//!   `10^6 + 64 n` for `n` input vertices, plus four times the domain's
//!   area over the area bound) ends the run with a valid mesh and says so.
//!
//! ```
//! use petal_mesh::{DVec2, Mesh};
//! use petal_refine::{Options, Refiner};
//! let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| DVec2::new(x, y));
//! let mesh = Mesh::delaunay(&square).unwrap().mesh;
//! let options = Options { min_angle: Some(30.0), max_area: Some(0.01), ..Options::default() };
//! let mut refiner = Refiner::new(mesh, options).unwrap();
//! let report = refiner.run().unwrap();
//! assert!(report.min_angle >= 30.0);
//! assert!(report.max_area <= 0.01);
//! assert!(refiner.mesh().check().is_ok());
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod fix;
mod geometry;
mod options;
mod petal;
mod queue;
mod relocate;
mod removal;
mod repair;
mod report;
mod segments;

use std::collections::{HashMap, HashSet};
use std::hash::BuildHasherDefault;

use petal_mesh::edit::SteinerScratch;
use petal_mesh::{DVec2, EdgeRef, Mesh, MeshError, TriangleId, TriangleView, VertexId};

use geometry::{off_center_offset, petal_tan_half, shape, AngleBounds, Shape};
pub use options::{
    Cause, Encroachment, Options, Placement, RefineError, SegmentSplits, SteinerKind, Step,
};
use queue::{slots, Bad, BadQueue, Rank};
pub use report::{Report, Unfixable};
use segments::{constrain_domain_hull, encroaches, sorted_pair};

/// The closing sweep of unneeded Steiner points runs for angle bounds below
/// this (degrees). Measured (`refine_compare`, callgrind `refine_prof`):
/// it saves 2% to 12% of the points at q20 to q28 for 5% to 7% more
/// instructions, but at q30 to q34, where relocation has already taken
/// most such points, 0% to 4% for 8% to 14% more; with a size bound alone
/// (the unit square at 1e-6) nothing, for a quarter more time.
const SWEEP_BELOW: f64 = 30.0;

/// The refiner's maps and sets are keyed by vertex slots it makes itself:
/// the mesh's cheap hasher, not SipHash (whose cost showed in profiles of
/// the segment roles and the waits).
type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<petal_mesh::IndexHasher>>;
type FastSet<K> = HashSet<K, BuildHasherDefault<petal_mesh::IndexHasher>>;

/// What a vertex is, for the rules that depend on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    Input,
    /// A Steiner point on the input segment between these input vertices.
    OnSegment([VertexId; 2]),
    Free,
}

/// The role of every vertex slot, one byte each: the segment of a Steiner
/// point on a segment, which few vertices have, is kept beside. A slot past
/// the end is free (most Steiner points are, and cost nothing here).
#[derive(Default)]
struct Roles {
    kinds: Vec<RoleKind>,
    segment: FastMap<u32, [VertexId; 2]>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum RoleKind {
    Input,
    OnSegment,
    Free,
    /// Free, inserted for a triangle too large (not thin): the closing
    /// sweep passes it by.
    FreeForSize,
}

impl Roles {
    fn inputs(slots: usize) -> Roles {
        Roles {
            kinds: vec![RoleKind::Input; slots],
            segment: FastMap::default(),
        }
    }

    fn get(&self, slot: usize) -> Role {
        match self.kinds.get(slot) {
            Some(RoleKind::Input) => Role::Input,
            Some(RoleKind::OnSegment) => self
                .segment
                .get(&(slot as u32))
                .map_or(Role::Free, |&s| Role::OnSegment(s)),
            Some(RoleKind::Free | RoleKind::FreeForSize) | None => Role::Free,
        }
    }

    /// Marks a free vertex as inserted for a size bound.
    fn set_free_for_size(&mut self, slot: usize) {
        self.set(slot, Role::Free);
        if slot >= self.kinds.len() {
            self.kinds.resize(slot + 1, RoleKind::Free);
        }
        self.kinds[slot] = RoleKind::FreeForSize;
    }

    /// Whether the vertex was inserted for a size bound.
    fn for_size(&self, slot: usize) -> bool {
        self.kinds.get(slot) == Some(&RoleKind::FreeForSize)
    }

    fn set(&mut self, slot: usize, role: Role) {
        if slot >= self.kinds.len() {
            if role == Role::Free {
                return;
            }
            self.kinds.resize(slot + 1, RoleKind::Free);
        }
        if self.kinds[slot] == RoleKind::OnSegment {
            self.segment.remove(&(slot as u32));
        }
        self.kinds[slot] = match role {
            Role::Input => RoleKind::Input,
            Role::Free => RoleKind::Free,
            Role::OnSegment(s) => {
                self.segment.insert(slot as u32, s);
                RoleKind::OnSegment
            }
        };
    }
}

/// The corners of the queued triangle `t` if its slot still holds the
/// triangle queued with these corner slots; `None` once it is gone.
fn current_corners(mesh: &Mesh, t: TriangleId, corners: [u32; 3]) -> Option<[VertexId; 3]> {
    mesh.triangle_vertices(t)
        .ok()
        .filter(|&c| slots(c) == corners)
}

/// A subsegment to split: `forced` when a refused Steiner point encroached
/// it (it is split whether or not a vertex encroaches it now).
#[derive(Clone, Copy, Debug)]
struct Encroached {
    ends: [VertexId; 2],
    forced: bool,
}

/// Delaunay refinement of one mesh, step by step or to the end.
pub struct Refiner {
    mesh: Mesh,
    options: Options,
    /// The angle bounds (`sin^2` of the smallest, 0 without one; the
    /// cosine of the largest).
    angles: AngleBounds,
    /// For the diametral lens: `cos^2` of twice the angle bound.
    lens: Option<f64>,
    offset: f64,
    /// `tan(angle / 2)` of the petal's angle, matched to `offset`.
    petal_tan_half: f64,
    /// Where a relocated vertex may go (for the bound itself: the petals
    /// of the Steiner points are a little smaller, matched to the
    /// off-centres, but a move is checked against the bound exactly).
    feasible: relocate::FeasibleRegion,
    relocation_buffers: relocate::RelocationBuffers,
    /// The locally optimal point's walk, kept between bad triangles.
    petal_walk: petal::Walk,
    /// The triangles a subsegment split's deletions made (Chew's rule),
    /// kept between splits.
    cleared: Vec<[VertexId; 3]>,
    /// A deleted vertex's ring and the triangles of its hole, kept
    /// between the deletions of Chew's rule.
    ring: Vec<VertexId>,
    hole: Vec<(TriangleId, [VertexId; 3])>,
    hole_sides: Vec<EdgeRef>,
    /// `sin^2` of half the bound: aCute moves a corner only of a triangle
    /// whose smallest angle is above that.
    almost_good: f64,
    /// Vertices moved so far (aCute's relocation), bounded so that moves
    /// cannot go on for ever.
    relocations: usize,
    /// The input vertices.
    inputs: usize,
    region_area: Vec<Option<f64>>,
    roles: Roles,
    bad: BadQueue,
    /// How often each bad triangle (by its corners' slots) has waited for
    /// subsegment splits or a point rounding put outside it; kept beside
    /// the queue, since few triangles ever wait.
    waits: FastMap<[u32; 3], u16>,
    encroached: Vec<Encroached>,
    scratch: SteinerScratch,
    cap: usize,
    steiner: usize,
    /// Subsegments floating point cannot split: a triangle whose point
    /// encroaches only these is left alone, so that no triangle waits
    /// forever for a split that cannot happen.
    unsplittable: FastSet<[VertexId; 2]>,
    /// Under [`SegmentSplits::InteriorOnly`]: the boundary subsegments (as
    /// sorted pairs), which never change since none is split.
    boundary: FastSet<[VertexId; 2]>,
    unsuitable: Option<Unsuitable>,
    /// The triangles are to be tested again before the next step.
    requeue: bool,
    /// Triangles edits changed, by their corners, for `repair`.
    pending: Vec<[VertexId; 3]>,
    /// A vertex slot may have been freed and reused (a relocation, an
    /// edit): queue entries are tested for badness again when popped.
    slots_reused: bool,
    report: Report,
    /// The closing sweep of unneeded Steiner points.
    sweep: removal::Sweep,
    removal_buffers: removal::RemovalBuffers,
}

/// The size criteria of a refinement: the global and regional area bounds
/// and the user's test.
pub(crate) struct SizeBounds<'a> {
    global: Option<f64>,
    regional: Option<&'a [Option<f64>]>,
    unsuitable: Option<&'a Unsuitable>,
}

impl<'a> SizeBounds<'a> {
    fn of(
        options: &Options,
        region_area: &'a [Option<f64>],
        unsuitable: &'a Option<Unsuitable>,
    ) -> SizeBounds<'a> {
        SizeBounds {
            global: options.max_area,
            regional: options.region_areas.then_some(region_area),
            unsuitable: unsuitable.as_ref(),
        }
    }

    /// The area bound in `region`: the tighter of its own and the global.
    pub(crate) fn bound(&self, region: u32) -> Option<f64> {
        let own = match self.regional {
            Some(areas) if region > 0 => areas.get(region as usize - 1).copied().flatten(),
            _ => None,
        };
        match (own, self.global) {
            (Some(r), Some(g)) => Some(r.min(g)),
            (r, g) => r.or(g),
        }
    }

    /// Whether a triangle with these corners and doubled area `area2` in
    /// `region` breaks the area bound or the user's test.
    pub(crate) fn too_big(&self, region: u32, points: [DVec2; 3], area2: f64) -> bool {
        let area = area2 * 0.5;
        self.bound(region).is_some_and(|bound| area > bound)
            || self.unsuitable.is_some_and(|f| f(points, area))
    }

    /// Whether any size criterion is set.
    pub(crate) fn any(&self) -> bool {
        self.global.is_some() || self.regional.is_some() || self.unsuitable.is_some()
    }
}

/// A user's test of a triangle, as Triangle's `triunsuitable` but without
/// recompiling: given its corners (counter-clockwise) and its area, true
/// when it must be split. See [`Refiner::with_unsuitable`].
pub type Unsuitable = Box<dyn Fn([DVec2; 3], f64) -> bool + Send>;

impl Refiner {
    /// Prepares the refinement of a constrained Delaunay mesh (from
    /// [`Mesh::delaunay`] or `petal_update::pslg::build_pslg`): every
    /// vertex already there counts as an input vertex, every constrained
    /// edge as a segment, and the hull edges of the domain become segments
    /// (as in Triangle, a mesh conforms to its convex hull).
    ///
    /// # Errors
    /// [`RefineError::BadAngle`], [`RefineError::BadArea`],
    /// [`RefineError::NotDelaunay`].
    pub fn new(mesh: Mesh, options: Options) -> Result<Refiner, RefineError> {
        Refiner::with_regions(mesh, options, &[])
    }

    /// [`Refiner::new`] with the area bounds of the PSLG's regions, for
    /// [`Options::region_areas`]: region `i + 1` of the mesh has bound
    /// `region_areas[i]`.
    ///
    /// # Errors
    /// As [`Refiner::new`].
    pub fn with_regions(
        mut mesh: Mesh,
        options: Options,
        region_areas: &[Option<f64>],
    ) -> Result<Refiner, RefineError> {
        let angle = options.min_angle.unwrap_or(0.0);
        if !(0.0..60.0).contains(&angle) {
            return Err(RefineError::BadAngle(angle));
        }
        if let Some(wide) = options.max_angle {
            if !(wide > 60.0 && wide < 180.0) {
                return Err(RefineError::BadMaxAngle(wide));
            }
        }
        for area in options.max_area.iter().chain(region_areas.iter().flatten()) {
            if !(area.is_finite() && *area > 0.0) {
                return Err(RefineError::BadArea(*area));
            }
        }
        if !mesh.is_delaunay() && mesh.triangle_count() > 0 {
            return Err(RefineError::NotDelaunay);
        }
        constrain_domain_hull(&mut mesh)?;
        // What a hull split makes beyond the hull (slivers against nearly
        // collinear hull edges) is outside the domain, whatever the
        // exterior was before.
        mesh.set_exterior_region(Mesh::OUTSIDE_REGION);
        let inputs = mesh.vertex_count();
        let domain_area: f64 = mesh
            .domain_triangles()
            .filter_map(|t| mesh.triangle_points(t).ok())
            .map(|p| shape(p).area2.abs() * 0.5)
            .sum();
        let smallest_area = options
            .max_area
            .into_iter()
            .chain(region_areas.iter().flatten().copied())
            .fold(f64::INFINITY, f64::min);
        let by_area = if smallest_area.is_finite() {
            (4.0 * domain_area / smallest_area).min(1e9) as usize
        } else {
            0
        };
        let cap = options
            .max_steiner
            .unwrap_or(1_000_000 + 64 * inputs + by_area);
        // A relative margin far above the float error of `shape` (about
        // 1e-15) and far below any angle that matters: a triangle the
        // engine accepts then meets the bound exactly, not to within
        // rounding.
        let sin2_bound = angle.to_radians().sin().powi(2) * (1.0 + 1e-12);
        let mut refiner = Refiner {
            roles: Roles::inputs(mesh.vertex_slots()),
            mesh,
            options,
            angles: AngleBounds {
                sin2_min: sin2_bound,
                cos_max: options
                    .max_angle
                    .map(|wide| wide.to_radians().cos() - 1e-12),
            },
            lens: (options.encroachment == Encroachment::DiametralLens && angle > 0.0)
                .then(|| (2.0 * angle.to_radians()).cos().powi(2)),
            offset: off_center_offset(angle.max(1.0).to_radians()),
            petal_tan_half: petal_tan_half(angle.max(1.0).to_radians()),
            feasible: relocate::FeasibleRegion::new(angle.to_radians() * (1.0 + 1e-3)),
            relocation_buffers: Default::default(),
            petal_walk: Default::default(),
            cleared: Vec::new(),
            ring: Vec::new(),
            hole: Vec::new(),
            hole_sides: Vec::new(),
            almost_good: (0.5 * angle).to_radians().sin().powi(2),
            relocations: 0,
            inputs,
            region_area: region_areas.to_vec(),
            bad: BadQueue::default(),
            waits: FastMap::default(),
            encroached: Vec::new(),
            scratch: SteinerScratch::default(),
            cap,
            steiner: 0,
            unsplittable: FastSet::default(),
            boundary: FastSet::default(),
            unsuitable: None,
            requeue: false,
            pending: Vec::new(),
            slots_reused: false,
            report: Report::default(),
            sweep: removal::Sweep::default(),
            removal_buffers: removal::RemovalBuffers::default(),
        };
        if options.split_segments == SegmentSplits::InteriorOnly {
            refiner.boundary = boundary_subsegments(&refiner.mesh)?;
        }
        refiner.queue_everything()?;
        Ok(refiner)
    }

    /// Adds a user's size criterion (a sizing function): every domain
    /// triangle for which `unsuitable(corners, area)` holds is split, as
    /// one too large for an area bound, besides the angle and area bounds
    /// of the options. The function should hold only for triangles above
    /// some size, as a sizing field does; one that keeps holding ends at
    /// the Steiner cap ([`Options::max_steiner`]).
    ///
    /// ```
    /// use petal_mesh::{DVec2, Mesh};
    /// use petal_refine::{Options, Refiner};
    /// let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| DVec2::new(x, y));
    /// let mesh = Mesh::delaunay(&square).unwrap().mesh;
    /// let options = Options { min_angle: Some(25.0), ..Options::default() };
    /// // Small triangles near the origin, larger ones away from it.
    /// let graded = |p: [DVec2; 3], area: f64| {
    ///     let centre = (p[0] + p[1] + p[2]) / 3.0;
    ///     area > 1e-4 + 0.01 * centre.length_squared()
    /// };
    /// let mut refiner = Refiner::new(mesh, options).unwrap().with_unsuitable(graded);
    /// let report = refiner.run().unwrap();
    /// assert_eq!(report.still_bad, 0);
    /// assert!(report.min_angle >= 25.0);
    /// ```
    pub fn with_unsuitable(
        mut self,
        unsuitable: impl Fn([DVec2; 3], f64) -> bool + Send + 'static,
    ) -> Refiner {
        self.unsuitable = Some(Box::new(unsuitable));
        // The next step tests every triangle again (one already queued may
        // be queued twice: the second is skipped once the first is split).
        self.requeue = true;
        self
    }

    /// The mesh, as refined so far (constrained Delaunay after every step).
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The mesh, as refined so far.
    pub fn into_mesh(self) -> Mesh {
        self.mesh
    }

    /// The domain's triangles that break a bound now (after [`run`],
    /// those refinement left: see [`Report::unfixable`] for why).
    ///
    /// [`run`]: Refiner::run
    pub fn bad_triangles(&self) -> impl Iterator<Item = TriangleId> + '_ {
        self.mesh
            .domain_triangles()
            .filter(|&t| matches!(self.is_bad(t), Ok(Some(_))))
    }

    /// How much work is queued: bad triangles and encroached subsegments
    /// waiting (some may be gone by their turn), for progress displays.
    pub fn queued(&self) -> usize {
        self.bad.len() + self.encroached.len()
    }

    /// Steiner points inserted so far.
    pub fn steiner_count(&self) -> usize {
        self.steiner
    }

    /// Runs to the end and reports on the result.
    ///
    /// # Errors
    /// [`RefineError::Mesh`] if the mesh refuses a step it should take (a
    /// bug; the mesh is then valid, as after the last step).
    pub fn run(&mut self) -> Result<Report, RefineError> {
        while self.step()?.is_some() {}
        Ok(self.report())
    }

    /// The report on the mesh as it is now: the Steiner points by kind,
    /// the angles and areas achieved, and what stayed bad and why.
    pub fn report(&self) -> Report {
        report::measure(self)
    }

    /// Inserts the next Steiner point; `None` when no triangle is bad any
    /// more (or none can be fixed, or the cap is reached).
    ///
    /// # Errors
    /// As [`Refiner::run`].
    pub fn step(&mut self) -> Result<Option<Step>, RefineError> {
        if std::mem::take(&mut self.requeue) {
            self.queue_everything()?;
        }
        loop {
            if self.steiner >= self.cap {
                self.report.capped = !self.encroached.is_empty() || !self.bad.is_empty();
                return Ok(None);
            }
            if let Some(segment) = self.encroached.pop() {
                if let Some(step) = self.split_subsegment(segment)? {
                    return Ok(Some(step));
                }
                continue;
            }
            let Some(bad) = self.bad.pop() else {
                if self.sweeps() {
                    return self.sweep_step();
                }
                return Ok(None);
            };
            let corners = match current_corners(&self.mesh, bad.triangle, bad.corners) {
                Some(c) => c,
                // The triangle is gone (its slot may hold another).
                None => {
                    if !self.waits.is_empty() {
                        self.waits.remove(&bad.corners);
                    }
                    continue;
                }
            };
            // A relocation frees a vertex slot that a new vertex may take:
            // an entry's corners then name another triangle, bad or not.
            if self.slots_reused && self.is_bad(bad.triangle)?.is_none() {
                continue;
            }
            if let Some(step) = self.fix_triangle(bad, corners)? {
                return Ok(Some(step));
            }
        }
    }

    /// Whether the closing sweep runs once the queues are empty.
    fn sweeps(&self) -> bool {
        self.options.relocate
            && self.encroached.is_empty()
            && self.options.min_angle.is_some_and(|q| q < SWEEP_BELOW)
    }

    /// Queues every bad triangle and every encroached subsegment.
    fn queue_everything(&mut self) -> Result<(), RefineError> {
        let triangles: Vec<TriangleId> = self.mesh.domain_triangles().collect();
        for t in triangles {
            self.consider_with_subsegments(t)?;
        }
        Ok(())
    }

    /// Queues `t` if it is bad, and its constrained sides if encroached.
    fn consider_with_subsegments(&mut self, t: TriangleId) -> Result<(), RefineError> {
        let view = self.mesh.triangle_view(t)?;
        self.consider_view(t, &view);
        for k in 0..3 {
            if view.constrained[k] {
                self.consider_side(t, &view, k)?;
            }
        }
        Ok(())
    }

    /// The size bounds, borrowing only the fields they read (so that they
    /// can be used while the mesh is borrowed mutably).
    fn sizes(&self) -> SizeBounds<'_> {
        SizeBounds::of(&self.options, &self.region_area, &self.unsuitable)
    }

    /// Whether a triangle of this shape in `region` breaks its area bound
    /// or the user's test: a size criterion, which small input angles do
    /// not excuse.
    fn too_big(&self, region: u32, points: [DVec2; 3], s: &Shape) -> bool {
        self.sizes().too_big(region, points, s.area2)
    }

    /// Whether a triangle of the domain breaks a bound; if so, its place
    /// in the queue.
    pub(crate) fn is_bad(&self, t: TriangleId) -> Result<Option<Rank>, RefineError> {
        Ok(self.rank(&self.mesh.triangle_view(t)?))
    }

    /// [`Refiner::is_bad`] of a triangle read already.
    fn rank(&self, view: &TriangleView) -> Option<Rank> {
        if view.region == Mesh::OUTSIDE_REGION {
            return None;
        }
        let s = shape(view.points);
        let too_big = self.too_big(view.region, view.points, &s);
        let thin = !self.angles.admit(view.points, &s);
        (too_big || thin).then(|| Rank::new(s.shortest2, thin))
    }

    /// Queues the triangle `t`, read as `view`, if it is bad.
    fn consider_view(&mut self, t: TriangleId, view: &TriangleView) {
        if let Some(rank) = self.rank(view) {
            self.bad.push(Bad {
                rank,
                triangle: t,
                corners: slots(view.corners),
            });
            if self.bad.sweep_due() {
                let mesh = &self.mesh;
                self.bad
                    .sweep(|t, corners| current_corners(mesh, t, corners).is_some());
            }
        }
    }

    fn role(&self, v: VertexId) -> Role {
        self.roles.get(v.index())
    }

    fn set_role(&mut self, v: VertexId, role: Role) {
        self.roles.set(v.index(), role);
    }

    /// After an insertion: the new star's bad triangles and its encroached
    /// subsegments go on the queues.
    /// (after a split, `new_triangles` also lists what its flips changed).
    fn queue_star(&mut self) -> Result<(), RefineError> {
        let star = std::mem::take(&mut self.scratch.new_triangles);
        for &t in &star {
            self.consider_with_subsegments(t)?;
        }
        self.scratch.new_triangles = star;
        Ok(())
    }
}

impl Refiner {
    /// Whether the subsegment `ends` may not be split.
    pub(crate) fn is_protected(&self, ends: [VertexId; 2]) -> bool {
        is_protected(self.options.split_segments, &self.boundary, ends)
    }

    /// Puts a bad triangle back in the queue after an insertion that did
    /// not remove it; one that has waited too often is reported instead.
    fn wait(&mut self, bad: Bad, corners: [VertexId; 3]) {
        // Each wait follows an insertion near the triangle; a triangle
        // still there after this many stands where insertions do not reach.
        const MAX_WAITS: u16 = 64;
        let waits = self.waits.entry(bad.corners).or_insert(0);
        *waits += 1;
        if *waits <= MAX_WAITS {
            self.bad.push(bad);
        } else {
            self.report.unfixable.push(Unfixable::Precision(corners));
        }
    }
}

fn is_protected(
    splits: SegmentSplits,
    boundary: &FastSet<[VertexId; 2]>,
    ends: [VertexId; 2],
) -> bool {
    match splits {
        SegmentSplits::All => false,
        SegmentSplits::InteriorOnly => boundary.contains(&sorted_pair(ends)),
        SegmentSplits::Never => true,
    }
}

/// The constrained edges with a domain triangle on one side only.
fn boundary_subsegments(mesh: &Mesh) -> Result<FastSet<[VertexId; 2]>, MeshError> {
    let inside = |t: TriangleId| {
        mesh.triangle_region(t)
            .is_ok_and(|r| r != Mesh::OUTSIDE_REGION)
    };
    let mut out = FastSet::default();
    for t in mesh.domain_triangles() {
        for corner in 0..3 {
            let e = mesh.edge_of(t, corner)?;
            if !mesh.is_constrained(e)? {
                continue;
            }
            let other_inside = mesh.twin(e)?.is_some_and(|twin| inside(twin.triangle()));
            if !other_inside {
                out.insert(sorted_pair(mesh.edge_vertices(e)?));
            }
        }
    }
    Ok(out)
}
