//! The storage the mesh is made of: read-only arenas, the edge-marker
//! table, and the journal's undo log. Plain data, with no knowledge of the
//! mesh; the transactions that write through them are in `journal.rs`.

use std::ops::{Deref, Index};

use crate::fasthash::FastMap;
use crate::records::{Tri, Vertex};

/// A record arena: reads like a slice; writes only through [`Mesh`]'s
/// journaled methods (or, for a mesh under construction that no
/// transaction can see, [`Arena::unjournaled`]).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Arena<T>(Vec<T>);

impl<T> Default for Arena<T> {
    fn default() -> Self {
        Arena(Vec::new())
    }
}

impl<T> Deref for Arena<T> {
    type Target = [T];
    #[inline]
    fn deref(&self) -> &[T] {
        &self.0
    }
}

impl<T> Index<usize> for Arena<T> {
    type Output = T;
    #[inline]
    fn index(&self, i: usize) -> &T {
        &self.0[i]
    }
}

impl<T> From<Vec<T>> for Arena<T> {
    fn from(v: Vec<T>) -> Self {
        Arena(v)
    }
}

impl<T> Arena<T> {
    /// The vector itself, bypassing the journal: for building a new mesh,
    /// and for whole-arena rewrites that log a full copy first.
    #[inline]
    pub(crate) fn unjournaled(&mut self) -> &mut Vec<T> {
        &mut self.0
    }

    pub(crate) fn into_vec(self) -> Vec<T> {
        self.0
    }

    pub(crate) fn reserve(&mut self, additional: usize) {
        self.0.reserve(additional);
    }
}

/// The edge boundary markers, keyed by sorted vertex pair: read-only
/// outside the journaled setters.
///
/// Most markers are on constraints (a PSLG's segments and their pieces),
/// and the edges an insertion or a flip removes never are: `loose` records
/// that some marker may be on an edge that is not a constraint (one set by
/// hand, or a constraint's whose mark was cleared; `Mesh::put_marker` and
/// `Mesh::set_edge_flags` keep it), and until then those removals skip the
/// map (a tenth of a Steiner insertion's instructions
/// was the lookup of markers that were not there). It only ever turns on
/// (but for an empty map): a rolled-back change leaves it on, which is
/// safe. Equality ignores it.
#[derive(Clone, Debug, Default)]
pub(crate) struct Markers {
    map: FastMap<(u32, u32), i32>,
    loose: bool,
}

impl PartialEq for Markers {
    fn eq(&self, other: &Markers) -> bool {
        self.map == other.map
    }
}

impl Deref for Markers {
    type Target = FastMap<(u32, u32), i32>;
    #[inline]
    fn deref(&self) -> &Self::Target {
        &self.map
    }
}

impl IntoIterator for Markers {
    type Item = ((u32, u32), i32);
    type IntoIter = std::collections::hash_map::IntoIter<(u32, u32), i32>;
    fn into_iter(self) -> Self::IntoIter {
        self.map.into_iter()
    }
}

impl Markers {
    pub(crate) fn unjournaled(&mut self) -> &mut FastMap<(u32, u32), i32> {
        &mut self.map
    }

    /// Whether an edge that is not a constraint may have a marker.
    #[inline]
    pub(crate) fn may_be_loose(&self) -> bool {
        self.loose && !self.map.is_empty()
    }

    /// The edge `key()` is (or is not) a constraint now: if it is not and
    /// has a marker, some marker may be off the constraints from now on.
    /// Called wherever a marker is set or an edge's flags are written; the
    /// key is only made when the answer can change.
    #[inline]
    pub(crate) fn note_edge(&mut self, constrained: bool, key: impl FnOnce() -> (u32, u32)) {
        if !constrained && !self.loose && !self.map.is_empty() && self.map.contains_key(&key()) {
            self.loose = true;
        }
    }

    /// The same markers on renamed vertices (compaction), `loose` kept.
    pub(crate) fn renamed(self, rename: impl Fn(u32) -> u32) -> Markers {
        Markers {
            map: self
                .map
                .into_iter()
                .map(|((a, b), m)| (crate::records::edge_key(rename(a), rename(b)), m))
                .collect(),
            loose: self.loose,
        }
    }
}

/// The mesh's scalar state, saved whole at the start of each transaction.
#[derive(Clone, Debug)]
pub(crate) struct Scalars {
    pub(crate) ghost_tri: u32,
    pub(crate) live_tris: usize,
    pub(crate) live_verts: usize,
    pub(crate) hull_len: usize,
    pub(crate) delaunay: bool,
    pub(crate) fresh_generation: u32,
    pub(crate) chain: Vec<u32>,
}

/// Everything but the caches: what a whole-arena rewrite logs.
#[derive(Clone, Debug)]
pub(crate) struct Whole {
    pub(crate) tris: Vec<Tri>,
    pub(crate) verts: Vec<Vertex>,
    pub(crate) free_tris: Vec<u32>,
    pub(crate) free_verts: Vec<u32>,
    pub(crate) markers: FastMap<(u32, u32), i32>,
}

#[derive(Clone, Debug)]
pub(crate) enum Undo {
    Tri(u32, Tri),
    TriPush,
    Vert(u32, Vertex),
    VertPush,
    FreeTriPop(u32),
    FreeTriPush,
    FreeVertPop(u32),
    FreeVertPush,
    Marker((u32, u32), Option<i32>),
    Whole(Box<Whole>),
}

/// One open transaction level.
#[derive(Clone, Debug)]
pub(crate) struct Savepoint {
    pub(crate) log_len: usize,
    pub(crate) tris_len: usize,
    pub(crate) verts_len: usize,
    pub(crate) scalars: Scalars,
}

/// The undo log of the open transactions (empty and inactive between
/// them): a cache-like part of the mesh, outside its equality.
#[derive(Debug, Default)]
pub(crate) struct Journal {
    /// Whether a transaction is open: the one field the write methods read
    /// outside transactions (the logging itself is out of line, so the hot
    /// loops stay small).
    pub(crate) recording: bool,
    pub(crate) log: Vec<Undo>,
    pub(crate) levels: Vec<Savepoint>,
    /// Slots at or above these were appended in the innermost open
    /// transaction: their writes need no log.
    pub(crate) tris_floor: usize,
    pub(crate) verts_floor: usize,
}

impl Clone for Journal {
    fn clone(&self) -> Self {
        Journal::default()
    }
}

impl PartialEq for Journal {
    fn eq(&self, _: &Journal) -> bool {
        true
    }
}

/// Entries of undo log a mesh keeps room for between transactions: enough
/// for the updates of refinement and an editor (a few dozen records each)
/// without a reallocation, so that one large transaction (a PSLG build's
/// long segment) does not hold its log's memory for the mesh's lifetime.
const KEPT_LOG: usize = 64;

impl Journal {
    /// Ends the outermost transaction: nothing is recorded until the next.
    pub(crate) fn end_outermost(&mut self) {
        self.log.clear();
        self.log.shrink_to(KEPT_LOG);
        self.recording = false;
    }

    #[inline]
    pub(crate) fn active(&self) -> bool {
        self.recording
    }
}
