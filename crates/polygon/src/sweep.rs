//! The sweep line's ordered set of edges for [`check_simple`]
//! (crate::check_simple) and the monotone decomposition on it: a treap in one arena whose nodes are also linked
//! in order (predecessor and successor), with the node of each edge found
//! by its number. An insertion descends once, comparing exactly, and
//! learns its two neighbours on the way down; a removal compares nothing
//! (it finds the node by edge number, reads its neighbours from the links
//! and rotates it down to a leaf by priority). A `BTreeSet` needed three
//! descents for each of these, plus an allocation per node.

use std::cmp::Ordering;

use crate::simple::Active;

const NIL: u32 = u32::MAX;

/// One cache line each: a large `Vec` starts 16 bytes past a line (the
/// allocator's header), so unaligned 64-byte nodes would straddle two lines
/// and a descent would wait on two misses per level instead of one.
#[derive(Clone, Copy)]
#[repr(align(64))]
struct Node {
    item: Active,
    left: u32,
    right: u32,
    parent: u32,
    prev: u32,
    next: u32,
    priority: u32,
}

/// The edges the sweep line cuts, bottom to top (see [`Active`]'s order).
pub(crate) struct SweepSet {
    nodes: Vec<Node>,
    /// Per edge number: its node, or `NIL` while it is not in the set.
    node_of_edge: Vec<u32>,
    free: Vec<u32>,
    root: u32,
    rng: u64,
}

impl SweepSet {
    /// An empty set for edges numbered below `edges`.
    pub(crate) fn new(edges: usize) -> SweepSet {
        SweepSet {
            nodes: Vec::new(),
            node_of_edge: vec![NIL; edges],
            free: Vec::new(),
            root: NIL,
            rng: 0x9E37_79B9_7F4A_7C15,
        }
    }

    fn priority(&mut self) -> u32 {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 7;
        self.rng ^= self.rng << 17;
        (self.rng >> 32) as u32
    }

    fn edge_at(&self, node: u32) -> Option<usize> {
        (node != NIL).then(|| self.nodes[node as usize].item.edge)
    }

    /// Inserts `item` (whose edge is not in the set) and returns the edges
    /// just below and just above it.
    pub(crate) fn insert(&mut self, item: Active) -> (Option<usize>, Option<usize>) {
        let (mut parent, mut went_left) = (NIL, false);
        let (mut prev, mut next) = (NIL, NIL);
        let mut at = self.root;
        while at != NIL {
            parent = at;
            let node = &self.nodes[at as usize];
            if item.cmp(&node.item) == Ordering::Less {
                next = at;
                went_left = true;
                at = node.left;
            } else {
                prev = at;
                went_left = false;
                at = node.right;
            }
        }
        self.link(item, parent, went_left, prev, next);
        (self.edge_at(prev), self.edge_at(next))
    }

    /// Hangs a new node for `item` under `parent` (on its left when
    /// `went_left`), between `prev` and `next` in the order, and lifts it by
    /// priority: a heap on priorities keeps the expected depth logarithmic
    /// whatever the order of insertions.
    fn link(&mut self, item: Active, parent: u32, went_left: bool, prev: u32, next: u32) {
        let node = Node {
            item,
            left: NIL,
            right: NIL,
            parent,
            prev,
            next,
            priority: self.priority(),
        };
        let id = match self.free.pop() {
            Some(id) => {
                self.nodes[id as usize] = node;
                id
            }
            None => {
                self.nodes.push(node);
                (self.nodes.len() - 1) as u32
            }
        };
        self.node_of_edge[item.edge] = id;
        if parent == NIL {
            self.root = id;
        } else if went_left {
            self.nodes[parent as usize].left = id;
        } else {
            self.nodes[parent as usize].right = id;
        }
        if prev != NIL {
            self.nodes[prev as usize].next = id;
        }
        if next != NIL {
            self.nodes[next as usize].prev = id;
        }
        loop {
            let p = self.nodes[id as usize].parent;
            if p == NIL || self.nodes[p as usize].priority >= self.nodes[id as usize].priority {
                break;
            }
            if self.nodes[p as usize].left == id {
                self.rotate_right(p);
            } else {
                self.rotate_left(p);
            }
        }
    }

    /// Puts `item` in the node of edge `old` (which is in the set), in
    /// `old`'s place in the order, when the order allows it: `item` above
    /// `old`'s lower neighbour and below its upper one. Returns those
    /// neighbours, or `None` (and changes nothing) when the order does not
    /// allow it.
    ///
    /// At a vertex where one edge ends and the next begins, the new edge
    /// takes the old one's place as long as nothing crosses: this costs two
    /// comparisons where a removal and an insertion cost a descent.
    pub(crate) fn replace(
        &mut self,
        old: usize,
        item: Active,
    ) -> Option<(Option<usize>, Option<usize>)> {
        let id = self.node_of_edge[old];
        debug_assert!(id != NIL, "replacing an edge not in the sweep");
        let Node { prev, next, .. } = self.nodes[id as usize];
        if !self.fits_between(prev, &item, next) {
            return None;
        }
        self.node_of_edge[old] = NIL;
        self.node_of_edge[item.edge] = id;
        self.nodes[id as usize].item = item;
        Some((self.edge_at(prev), self.edge_at(next)))
    }

    /// Inserts `item` directly above the node of edge `beside` (which is in
    /// the set) when the order allows it, and returns the edges just below
    /// (`beside`) and just above it; `None`, changing nothing, when `item`
    /// does not come right after `beside`. For the second edge at a vertex
    /// where two begin: it goes next to the first without a descent.
    pub(crate) fn insert_above(
        &mut self,
        beside: usize,
        item: Active,
    ) -> Option<(Option<usize>, Option<usize>)> {
        let below = self.node_of_edge[beside];
        debug_assert!(below != NIL, "inserting beside an edge not in the sweep");
        let above = self.nodes[below as usize].next;
        if !self.fits_between(below, &item, above) {
            return None;
        }
        self.attach(item, below, above);
        Some((Some(beside), self.edge_at(above)))
    }

    /// Inserts `item` by walking the order from the node of edge `finger`
    /// (in the set) instead of descending from the root, when its place is
    /// at most `steps` nodes away; returns the edges just below and just
    /// above it, or `None` (changing nothing) when the place is further.
    /// Edges that begin near each other on a polygon mostly land near each
    /// other in the sweep, and a walk reads nodes a descent would miss in
    /// the cache.
    pub(crate) fn insert_near(
        &mut self,
        finger: usize,
        item: Active,
        steps: usize,
    ) -> Option<(Option<usize>, Option<usize>)> {
        let at = self.node_of_edge[finger];
        debug_assert!(at != NIL, "walking from an edge not in the sweep");
        let (mut low, mut high);
        let mut walked = 0;
        if item.cmp(&self.nodes[at as usize].item) == Ordering::Less {
            // Down the order until a node below `item`.
            high = at;
            low = self.nodes[at as usize].prev;
            while low != NIL && item.cmp(&self.nodes[low as usize].item) == Ordering::Less {
                walked += 1;
                if walked > steps {
                    return None;
                }
                high = low;
                low = self.nodes[low as usize].prev;
            }
        } else {
            // Up the order until a node above it.
            low = at;
            high = self.nodes[at as usize].next;
            while high != NIL && item.cmp(&self.nodes[high as usize].item) != Ordering::Less {
                walked += 1;
                if walked > steps {
                    return None;
                }
                low = high;
                high = self.nodes[high as usize].next;
            }
        }
        self.attach(item, low, high);
        Some((self.edge_at(low), self.edge_at(high)))
    }

    /// Links a new node for `item` between the neighbours `low` and `high`
    /// (either `NIL` at an end of the order). One of the two has a free link
    /// on the side facing the other: `low`'s right when it has no right
    /// subtree, else `high`'s left, `high` being the leftmost node of that
    /// subtree.
    fn attach(&mut self, item: Active, low: u32, high: u32) {
        if low != NIL && self.nodes[low as usize].right == NIL {
            self.link(item, low, false, low, high);
        } else {
            self.link(item, high, true, low, high);
        }
    }

    /// Whether `item` comes strictly between the nodes `low` and `high`
    /// (either may be `NIL`, the end of the order).
    fn fits_between(&self, low: u32, item: &Active, high: u32) -> bool {
        (low == NIL || self.nodes[low as usize].item.cmp(item) == Ordering::Less)
            && (high == NIL || item.cmp(&self.nodes[high as usize].item) == Ordering::Less)
    }

    /// Whether edge `edge` is in the set.
    pub(crate) fn contains(&self, edge: usize) -> bool {
        self.node_of_edge[edge] != NIL
    }

    /// Removes edge `edge` (in the set) and returns the edges that were
    /// just below and just above it, now neighbours.
    pub(crate) fn remove(&mut self, edge: usize) -> (Option<usize>, Option<usize>) {
        let id = self.node_of_edge[edge];
        debug_assert!(id != NIL, "removing an edge not in the sweep");
        self.node_of_edge[edge] = NIL;
        let Node { prev, next, .. } = self.nodes[id as usize];
        if prev != NIL {
            self.nodes[prev as usize].next = next;
        }
        if next != NIL {
            self.nodes[next as usize].prev = prev;
        }
        // Down by priority until a leaf, then cut off.
        loop {
            let Node { left, right, .. } = self.nodes[id as usize];
            let child = match (left, right) {
                (NIL, NIL) => break,
                (l, NIL) => l,
                (NIL, r) => r,
                (l, r) => {
                    if self.nodes[l as usize].priority > self.nodes[r as usize].priority {
                        l
                    } else {
                        r
                    }
                }
            };
            if child == left {
                self.rotate_right(id);
            } else {
                self.rotate_left(id);
            }
        }
        let parent = self.nodes[id as usize].parent;
        if parent == NIL {
            self.root = NIL;
        } else if self.nodes[parent as usize].left == id {
            self.nodes[parent as usize].left = NIL;
        } else {
            self.nodes[parent as usize].right = NIL;
        }
        self.free.push(id);
        (self.edge_at(prev), self.edge_at(next))
    }

    /// Makes `child` take `old`'s place under `old`'s parent.
    fn replace_child(&mut self, old: u32, child: u32) {
        let parent = self.nodes[old as usize].parent;
        self.nodes[child as usize].parent = parent;
        if parent == NIL {
            self.root = child;
        } else if self.nodes[parent as usize].left == old {
            self.nodes[parent as usize].left = child;
        } else {
            self.nodes[parent as usize].right = child;
        }
    }

    /// `x`'s left child takes its place; `x` becomes its right child.
    fn rotate_right(&mut self, x: u32) {
        let y = self.nodes[x as usize].left;
        let inner = self.nodes[y as usize].right;
        self.nodes[x as usize].left = inner;
        if inner != NIL {
            self.nodes[inner as usize].parent = x;
        }
        self.replace_child(x, y);
        self.nodes[y as usize].right = x;
        self.nodes[x as usize].parent = y;
    }

    /// `x`'s right child takes its place; `x` becomes its left child.
    fn rotate_left(&mut self, x: u32) {
        let y = self.nodes[x as usize].right;
        let inner = self.nodes[y as usize].left;
        self.nodes[x as usize].right = inner;
        if inner != NIL {
            self.nodes[inner as usize].parent = x;
        }
        self.replace_child(x, y);
        self.nodes[y as usize].left = x;
        self.nodes[x as usize].parent = y;
    }

    /// The edges in order, bottom to top (for tests).
    #[cfg(test)]
    fn in_order(&self) -> Vec<usize> {
        let mut out = Vec::new();
        let mut first = self.root;
        while first != NIL && self.nodes[first as usize].left != NIL {
            first = self.nodes[first as usize].left;
        }
        let mut at = first;
        while at != NIL {
            out.push(self.nodes[at as usize].item.edge);
            at = self.nodes[at as usize].next;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use petal_predicates::DVec2;
    use std::collections::BTreeSet;

    /// Horizontal edges at heights given by a scrambled sequence, inserted
    /// and removed in scrambled orders: the links, the neighbours reported
    /// and the tree's order agree with a `BTreeSet` at every step.
    #[test]
    fn agrees_with_an_ordered_set() {
        let n = 500;
        let height = |e: usize| ((e * 7919) % 1009) as f64;
        let item =
            |e: usize| Active::new(DVec2::new(0.0, height(e)), DVec2::new(1.0, height(e)), e);
        let mut set = SweepSet::new(n);
        let mut reference: BTreeSet<(u64, usize)> = BTreeSet::new();
        let key = |e: usize| (height(e) as u64, e);
        let neighbours = |r: &BTreeSet<(u64, usize)>, k: (u64, usize)| {
            (
                r.range(..k).next_back().map(|x| x.1),
                r.range((std::ops::Bound::Excluded(k), std::ops::Bound::Unbounded))
                    .next()
                    .map(|x| x.1),
            )
        };
        for step in 0..n {
            let e = (step * 263) % n;
            let got = set.insert(item(e));
            reference.insert(key(e));
            assert_eq!(got, neighbours(&reference, key(e)), "insert {e}");
            if step % 3 == 2 {
                let gone = ((step - 2) * 263) % n;
                let want = {
                    let k = key(gone);
                    let nb = neighbours(&reference, k);
                    reference.remove(&k);
                    nb
                };
                assert_eq!(set.remove(gone), want, "remove {gone}");
            }
            let order: Vec<usize> = reference.iter().map(|x| x.1).collect();
            assert_eq!(set.in_order(), order);
        }
    }

    /// The shortcuts (a replacement in place, an insertion beside a node, a
    /// walk from a finger) land where a descent would, and refuse, changing
    /// nothing, where the order does not allow them.
    #[test]
    fn shortcuts_agree_with_an_ordered_set() {
        let n = 400;
        let height = |e: usize| ((e * 7919) % 1009) as f64;
        let item =
            |e: usize| Active::new(DVec2::new(0.0, height(e)), DVec2::new(1.0, height(e)), e);
        let key = |e: usize| (height(e) as u64, e);
        let mut set = SweepSet::new(n);
        let mut reference: BTreeSet<(u64, usize)> = BTreeSet::new();
        let neighbours = |r: &BTreeSet<(u64, usize)>, k: (u64, usize)| {
            (
                r.range(..k).next_back().map(|x| x.1),
                r.range((std::ops::Bound::Excluded(k), std::ops::Bound::Unbounded))
                    .next()
                    .map(|x| x.1),
            )
        };
        let mut absent: Vec<usize> = (0..n).collect();
        let mut present: Vec<usize> = Vec::new();
        let mut rng = 12345u64;
        let mut next = |m: usize| {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((rng >> 33) as usize) % m
        };
        let (mut accepted, mut refused) = (0, 0);
        for step in 0..3000 {
            let choice = if present.is_empty() { 0 } else { next(4) };
            if absent.is_empty() && choice == 0 {
                continue;
            }
            match choice {
                0 => {
                    let e = absent.swap_remove(next(absent.len()));
                    let got = set.insert(item(e));
                    reference.insert(key(e));
                    assert_eq!(got, neighbours(&reference, key(e)), "insert {e}");
                    present.push(e);
                }
                1 if !absent.is_empty() => {
                    // Replace a present edge by an absent one.
                    let old = present[next(present.len())];
                    let slot = next(absent.len());
                    let new = absent[slot];
                    let mut without = reference.clone();
                    without.remove(&key(old));
                    let (low, high) = neighbours(&without, key(new));
                    let (old_low, old_high) = neighbours(&reference, key(old));
                    let fits = (low, high) == (old_low, old_high);
                    match set.replace(old, item(new)) {
                        Some(got) => {
                            assert!(fits, "step {step}: replaced {old} by {new} out of order");
                            assert_eq!(got, (low, high));
                            reference = without;
                            reference.insert(key(new));
                            absent[slot] = old;
                            present.retain(|&x| x != old);
                            present.push(new);
                            accepted += 1;
                        }
                        None => {
                            assert!(!fits, "step {step}: refused {old} -> {new}");
                            refused += 1;
                        }
                    }
                }
                2 if !absent.is_empty() => {
                    let finger = present[next(present.len())];
                    let slot = next(absent.len());
                    let new = absent[slot];
                    let want = neighbours(&reference, key(new));
                    let beside = set.insert_above(finger, item(new));
                    let walked = beside
                        .is_none()
                        .then(|| set.insert_near(finger, item(new), 3))
                        .flatten();
                    match beside.or(walked) {
                        Some(got) => {
                            assert_eq!(got, want, "step {step}: {new} beside {finger}");
                            reference.insert(key(new));
                            absent.swap_remove(slot);
                            present.push(new);
                            accepted += 1;
                        }
                        None => {
                            // Refused: more than three nodes away.
                            let between = if key(new) < key(finger) {
                                reference.range(key(new)..key(finger)).count()
                            } else {
                                reference.range(key(finger)..key(new)).count()
                            };
                            assert!(between > 3, "step {step}: refused {new} near {finger}");
                            refused += 1;
                        }
                    }
                }
                _ => {
                    let e = present.swap_remove(next(present.len()));
                    let want = {
                        let k = key(e);
                        let nb = neighbours(&reference, k);
                        reference.remove(&k);
                        nb
                    };
                    assert_eq!(set.remove(e), want, "remove {e}");
                    absent.push(e);
                }
            }
            let order: Vec<usize> = reference.iter().map(|x| x.1).collect();
            assert_eq!(set.in_order(), order, "step {step}");
        }
        assert!(
            accepted > 100 && refused > 100,
            "{accepted} accepted, {refused} refused"
        );
    }
}
