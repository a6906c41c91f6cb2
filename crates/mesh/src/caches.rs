//! The caches a mesh owns: where the last walk ended, the grid of recent
//! vertices, and the buffers constraint insertion reuses. None of them takes
//! part in the mesh's equality or survives a clone as anything but a worse
//! start; plain data here, kept up by `locate.rs`, `hints.rs` and
//! `segment.rs`.

use std::sync::atomic::{AtomicU32, Ordering as AtomicOrdering};

use petal_predicates::DVec2;

use crate::handles::EdgeRef;

/// The last triangle a walk ended in. Atomic so that `&Mesh` stays `Sync`
/// (queries from many threads); ignored by equality and cloning semantics.
#[derive(Debug, Default)]
pub(crate) struct Hint(AtomicU32);

impl Hint {
    pub fn new(t: u32) -> Hint {
        Hint(AtomicU32::new(t))
    }
    #[inline]
    pub fn get(&self) -> u32 {
        self.0.load(AtomicOrdering::Relaxed)
    }
    #[inline]
    pub fn set(&self, t: u32) {
        self.0.store(t, AtomicOrdering::Relaxed)
    }
}

impl Clone for Hint {
    fn clone(&self) -> Self {
        Hint::new(self.get())
    }
}

impl PartialEq for Hint {
    fn eq(&self, _: &Hint) -> bool {
        true
    }
}

/// Recent vertices by grid cell, for insertions in any order (kept up by
/// `hints.rs`).
#[derive(Clone, Debug, Default)]
pub(crate) struct HintGrid {
    pub(crate) lo: DVec2,
    /// Cells per unit of length.
    pub(crate) scale: f64,
    pub(crate) side: usize,
    pub(crate) cells: Vec<u32>,
    pub(crate) built_at: usize,
    /// The caller set the walk hint: the next start uses it.
    pub(crate) explicit: bool,
}

impl PartialEq for HintGrid {
    fn eq(&self, _: &HintGrid) -> bool {
        true
    }
}

impl HintGrid {
    #[inline]
    pub(crate) fn cell(&self, p: DVec2) -> usize {
        let max = (self.side - 1) as f64;
        let x = ((p.x - self.lo.x) * self.scale).clamp(0.0, max) as usize;
        let y = ((p.y - self.lo.y) * self.scale).clamp(0.0, max) as usize;
        y * self.side + x
    }
}

/// Fills the empty cells of an `nx` by `ny` grid (row-major) with a
/// neighbour's entry: along each row both ways, then along each column
/// both ways, so that every cell names something nearby when any cell
/// does. Shared by the mesh's hint grid and [`PointLocator`](crate::PointLocator).
pub(crate) fn fill_empty_cells<T: Copy + PartialEq>(
    cells: &mut [T],
    nx: usize,
    ny: usize,
    empty: T,
) {
    debug_assert_eq!(cells.len(), nx * ny);
    for row in 0..ny {
        sweep(cells, |k| row * nx + k, nx, empty);
    }
    for col in 0..nx {
        sweep(cells, |k| k * nx + col, ny, empty);
    }
}

/// One line of [`fill_empty_cells`]: forwards, carrying the last entry
/// into empty cells, then backwards for the cells before the first entry.
fn sweep<T: Copy + PartialEq>(cells: &mut [T], at: impl Fn(usize) -> usize, len: usize, empty: T) {
    let mut last = empty;
    for k in 0..len {
        let i = at(k);
        if cells[i] == empty {
            cells[i] = last;
        } else {
            last = cells[i];
        }
    }
    last = empty;
    for k in (0..len).rev() {
        let i = at(k);
        if cells[i] == empty {
            cells[i] = last;
        } else {
            last = cells[i];
        }
    }
}

/// How an edge of a planned triangle links: to another planned triangle
/// (by its index in the plan), to the boundary of the crossed region, or
/// across the inserted segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Link {
    Planned(u32),
    Boundary,
    Segment,
}

/// A triangle of the re-triangulated region, before it has a slot.
#[derive(Debug)]
pub(crate) struct Planned {
    pub(crate) v: [u32; 3],
    pub(crate) links: [Link; 3],
}

/// One stretch of the segment between vertices on it.
#[derive(Debug, Default)]
pub(crate) struct Piece {
    pub(crate) start: u32,
    pub(crate) end: u32,
    pub(crate) crossed: Vec<u32>,
    pub(crate) left: Vec<u32>,
    pub(crate) right: Vec<u32>,
}

/// Buffers that constraint insertion reuses from one segment to the next,
/// so that inserting many constraints does not allocate per segment: a
/// cache, outside the mesh's equality, never cloned.
#[derive(Debug, Default)]
pub(crate) struct SegmentScratch {
    /// A pool of pieces; a walk uses a prefix of it, `pieces_used` long.
    pub(crate) pieces: Vec<Piece>,
    pub(crate) pieces_used: usize,
    pub(crate) chain: Vec<u32>,
    /// Every crossing piece's plan, one after the other.
    pub(crate) plan: Vec<Planned>,
    /// Per crossing piece: where its plan ends in `plan`, and where its
    /// right side starts (relative to the plan's start).
    pub(crate) plan_ends: Vec<(usize, usize)>,
    pub(crate) from: Vec<u32>,
    /// An open-addressing index of `from`, for long boundaries.
    pub(crate) from_index: Vec<u32>,
    pub(crate) rest: Vec<(u32, EdgeRef, u8)>,
    pub(crate) open: Vec<(u32, u32, EdgeRef)>,
}

impl Clone for SegmentScratch {
    fn clone(&self) -> Self {
        SegmentScratch::default()
    }
}

impl PartialEq for SegmentScratch {
    fn eq(&self, _: &SegmentScratch) -> bool {
        true
    }
}

/// The diagonals Lawson flips made while recording was on
/// ([`Mesh::record_flips`](crate::Mesh::record_flips)), for a caller that
/// shows them (the interactive page): a cache, outside the mesh's
/// equality.
#[derive(Clone, Debug, Default)]
pub(crate) struct FlipLog {
    pub(crate) on: bool,
    pub(crate) diagonals: Vec<(u32, u32)>,
}

impl PartialEq for FlipLog {
    fn eq(&self, _: &FlipLog) -> bool {
        true
    }
}
