//! A grid of recent vertices, so that inserting points in any order walks
//! a short way: each insertion starts from the vertex last inserted in the
//! point's cell (or the walk hint, if that is nearer). The grid is rebuilt
//! each time the vertex count doubles, at about one vertex per cell, so
//! its upkeep is O(1) amortised per insertion. It is a cache: it takes no
//! part in the mesh's equality, and a stale entry is only a worse start.

use petal_predicates::DVec2;

use crate::caches::{fill_empty_cells, HintGrid};
use crate::handles::NONE;
use crate::mesh::Mesh;

/// Below this many vertices the walk from the last insertion is short
/// enough.
const MIN_VERTICES: usize = 512;

impl Mesh {
    /// Where a walk towards `p` should start: the walk hint if the caller
    /// set one ([`Mesh::set_walk_hint`]), else the triangle of the grid's
    /// vertex for `p`'s cell (or the last walk's end when there is no grid).
    pub(crate) fn start_for(&mut self, p: DVec2) -> u32 {
        let hint = self.walk_hint.get();
        if std::mem::take(&mut self.hint_grid.explicit) {
            return hint;
        }
        self.refresh_hint_grid();
        let grid = &self.hint_grid;
        if grid.cells.is_empty() {
            return hint;
        }
        let v = grid.cells[grid.cell(p)];
        let Some(slot) = self.verts.get(v as usize) else {
            return hint;
        };
        if slot.generation & 1 == 1 || slot.tri == NONE {
            return hint;
        }
        slot.tri
    }

    /// Records vertex `v` as the latest in its cell.
    pub(crate) fn note_hint(&mut self, v: u32) {
        if !self.hint_grid.cells.is_empty() {
            let c = self.hint_grid.cell(self.pos(v));
            self.hint_grid.cells[c] = v;
        }
    }

    pub(crate) fn refresh_hint_grid(&mut self) {
        let n = self.live_verts;
        let grid = &self.hint_grid;
        if n < MIN_VERTICES || (!grid.cells.is_empty() && n < 2 * grid.built_at) {
            return;
        }
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for v in self.verts.iter().filter(|v| v.generation & 1 == 0) {
            lo = lo.min(v.pos);
            hi = hi.max(v.pos);
        }
        let side = ((n as f64).sqrt().ceil() as usize).max(1);
        let extent = (hi - lo).max_element();
        let scale = if extent > 0.0 && extent.is_finite() {
            side as f64 / extent
        } else {
            0.0
        };
        let mut grid = HintGrid {
            lo,
            scale,
            side,
            cells: vec![NONE; side * side],
            built_at: n,
            explicit: false,
        };
        for (i, v) in self.verts.iter().enumerate() {
            if v.generation & 1 == 0 && v.tri != NONE {
                let c = grid.cell(v.pos);
                grid.cells[c] = i as u32;
            }
        }
        // Empty cells take a neighbour's vertex, so that every cell gives a
        // start nearby.
        fill_empty_cells(&mut grid.cells, side, side, NONE);
        self.hint_grid = grid;
    }
}
