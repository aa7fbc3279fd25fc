//! A wide BVH collapsed from the binary one (`TriBvh`): each node holds the boxes of up to
//! eight children (`4 * G`; four-wide is one constant away, `tri_bvh::WIDE`) side by side, so
//! passes of 4-lane arithmetic test them all. A third as many levels as the binary tree means
//! a third as many dependent loads and unpredictable branches per ray, which is where
//! incoherent rays spend their time (Wald et al., "Getting rid of packets", 2008; Embree's
//! BVH4/BVH8). A binary subtree of at most `WIDE_LEAF` triangles becomes one leaf, tested
//! block by block without its inner boxes. Boxes are the binary tree's f32 boxes, rounded
//! outward, and the slab test widens its exit by its rounding, as the binary traversal does.
//! Each ray picks, once, which of a box's two planes on each axis it meets first (by the sign
//! of its direction), so a node's test needs no min/max to order the slabs.

use glam::{BVec4A, DVec3, Vec4};

use super::simd::Stack;
use super::tri_bvh::{self, LocalRay, Node, TriBvh, to_local};

/// A child slot: an inner node's index, or a leaf's first block (of four triangles; see
/// `WideBvh::leaves`) and its triangle count less one.
const LEAF: u32 = 1 << 31;
const COUNT_SHIFT: u32 = 27;
const FIRST_MASK: u32 = (1 << COUNT_SHIFT) - 1;
/// The most triangles a leaf of the wide tree holds (three blocks of four): binary subtrees
/// that small are tested whole, without their box tests. Measured in `bench-rays` against 4
/// (the binary leaves), 8 and 16: docs/performance.md.
pub const WIDE_LEAF: usize = 12;
/// Most entries on the traversal stack: seven per level (an eight-wide node pushes all but
/// one child) of a tree no deeper than the binary one.
const STACK: usize = 7 * tri_bvh::STACK;

/// `4 * G` children's boxes in lanes, four to a vector (`planes[k][g]` the low planes on axis
/// k of children `4g..4g + 4`, `planes[3 + k][g]` the high ones), then their slots (`EMPTY`
/// where there is no child).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct WideNode<const G: usize> {
    planes: [[Vec4; G]; 6],
    slot: [[u32; 4]; G],
    /// Lanes holding a child, as a bit mask.
    valid: u32,
}

const EMPTY: u32 = u32::MAX;

impl<const G: usize> WideNode<G> {
    fn empty() -> Self {
        WideNode {
            planes: [[Vec4::ZERO; G]; 6],
            slot: [[EMPTY; 4]; G],
            valid: 0,
        }
    }

    fn set(&mut self, lane: usize, n: &Node, slot: u32) {
        let (lo, hi) = (n.min(), n.max());
        let (g, l) = (lane / 4, lane % 4);
        for k in 0..3 {
            // Exactly the binary node's f32 bounds (they came from f32).
            self.planes[k][g][l] = lo[k] as f32;
            self.planes[3 + k][g][l] = hi[k] as f32;
        }
        self.slot[g][l] = slot;
        self.valid |= 1 << lane;
    }

    #[inline(always)]
    fn slot(&self, lane: usize) -> u32 {
        self.slot[lane / 4][lane % 4]
    }
}

/// A leaf: its triangles are `first..first + count` in the mesh's (leaf) order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leaf {
    pub first: u32,
    pub count: u32,
}

#[derive(Clone, Debug, Default)]
pub struct WideBvh<const G: usize> {
    pub nodes: Vec<WideNode<G>>,
    /// The leaves, in the order the traversal meets them depth first; leaf `i` has the next
    /// `count.div_ceil(4)` blocks after those of leaves `..i` (the slots name blocks).
    pub leaves: Vec<Leaf>,
    /// Blocks the leaves take in all.
    pub blocks: u32,
}

/// Each binary node's triangles: (first, count). A subtree's triangles are contiguous (the
/// build partitions in place), and children follow their parent in the flattened order.
fn spans(bin: &[Node]) -> Vec<(u32, u32)> {
    let mut out = vec![(0, 0); bin.len()];
    for i in (0..bin.len()).rev() {
        let n = &bin[i];
        out[i] = if n.count() > 0 {
            (n.offset(), n.count() as u32)
        } else {
            let (a, b) = (out[i + 1], out[n.offset() as usize]);
            (a.0, a.1 + b.1)
        };
    }
    out
}

fn half_area(n: &Node) -> f64 {
    let d = (n.max() - n.min()).max(DVec3::ZERO);
    d.x * d.y + d.y * d.z + d.z * d.x
}

impl<const G: usize> WideBvh<G> {
    /// Children a node holds.
    pub const WIDTH: usize = {
        assert!(G == 1 || G == 2, "four- or eight-wide");
        4 * G
    };

    /// Collapses a binary tree: each wide node takes a binary node's children and opens the
    /// largest inner ones among them until it has `WIDTH`.
    pub fn collapse(bin: &TriBvh) -> Self {
        let mut out = WideBvh {
            nodes: Vec::new(),
            leaves: Vec::new(),
            blocks: 0,
        };
        let Some(root) = bin.nodes.first() else {
            return out;
        };
        let spans = spans(&bin.nodes);
        if spans[0].1 as usize <= WIDE_LEAF {
            let mut n = WideNode::empty();
            let slot = out.leaf_slot(spans[0]);
            n.set(0, root, slot);
            out.nodes.push(n);
        } else {
            out.build(&bin.nodes, &spans, 0);
        }
        out
    }

    fn leaf_slot(&mut self, (first, count): (u32, u32)) -> u32 {
        let block = self.blocks;
        // The builder's own invariant: leaves of one to WIDE_LEAF (12) triangles, and meshes
        // far below 2^27 triangles (Prism's limit is 50 million).
        assert!(
            block <= FIRST_MASK && (1..=16).contains(&count),
            "a leaf the slot cannot hold"
        );
        self.leaves.push(Leaf { first, count });
        self.blocks += count.div_ceil(4);
        LEAF | (count - 1) << COUNT_SHIFT | block
    }

    /// Each block's first triangle.
    #[cfg(test)]
    fn block_firsts(&self) -> Vec<u32> {
        let mut out = Vec::with_capacity(self.blocks as usize);
        for l in &self.leaves {
            out.extend((0..l.count.div_ceil(4)).map(|j| l.first + 4 * j));
        }
        out
    }

    /// Appends the wide node for binary inner node `i` (and its subtree); returns its index.
    /// A binary subtree of at most `WIDE_LEAF` triangles becomes one leaf.
    fn build(&mut self, bin: &[Node], spans: &[(u32, u32)], i: usize) -> u32 {
        let is_leaf = |k: usize| spans[k].1 as usize <= WIDE_LEAF;
        let mut kids = vec![i + 1, bin[i].offset() as usize];
        while kids.len() < Self::WIDTH {
            let open = kids
                .iter()
                .enumerate()
                .filter(|&(_, &k)| !is_leaf(k))
                .max_by(|a, b| half_area(&bin[*a.1]).total_cmp(&half_area(&bin[*b.1])))
                .map(|(j, _)| j);
            let Some(j) = open else { break };
            let k = kids.remove(j);
            kids.push(k + 1);
            kids.push(bin[k].offset() as usize);
        }
        let index = self.nodes.len();
        self.nodes.push(WideNode::empty());
        for (lane, &k) in kids.iter().enumerate() {
            let slot = if is_leaf(k) {
                self.leaf_slot(spans[k])
            } else {
                self.build(bin, spans, k)
            };
            let n = bin[k];
            self.nodes[index].set(lane, &n, slot);
        }
        index as u32
    }

    /// As `TriBvh::traverse`: visits the leaves whose boxes the ray enters before `tmax`,
    /// nearest first; `leaf(block, count, tmax)` (the leaf's first block and its triangle
    /// count) returns the new `tmax`, or `None` to stop.
    /// `root_box` is the binary tree's root, whose entry places the f32 origin.
    #[inline]
    pub fn traverse(
        &self,
        root_box: &Node,
        origin: DVec3,
        dir: DVec3,
        tmax: f64,
        mut leaf: impl FnMut(usize, usize, f64) -> Option<f64>,
    ) {
        let nodes = &self.nodes[..];
        if nodes.is_empty() {
            return;
        }
        let Some(LocalRay {
            origin: o,
            inv,
            shift,
        }) = LocalRay::new(root_box, origin, dir, tmax)
        else {
            return;
        };
        let (ox, oy, oz) = (Vec4::splat(o[0]), Vec4::splat(o[1]), Vec4::splat(o[2]));
        let (ix, iy, iz) = (
            Vec4::splat(inv[0]),
            Vec4::splat(inv[1]),
            Vec4::splat(inv[2]),
        );
        // The plane the ray meets first on each axis: the low one when it runs towards +axis.
        // (The reciprocals are finite and carry the direction's sign, zero components too.)
        let first = |k: usize| if inv[k].is_sign_negative() { 3 + k } else { k };
        let (nx, ny, nz) = (first(0), first(1), first(2));
        let (fx, fy, fz) = ((nx + 3) % 6, (ny + 3) % 6, (nz + 3) % 6);
        let widen = Vec4::splat(1.0 + 8.0 * f32::EPSILON);
        let mut tmax64 = tmax;
        let mut tmax32 = to_local(tmax64, shift);
        let mut stack: Stack<(u32, f32), STACK> = Stack::new();
        let mut current = 0u32;
        loop {
            if current & LEAF != 0 {
                let block = (current & FIRST_MASK) as usize;
                let count = ((current & !LEAF) >> COUNT_SHIFT) as usize + 1;
                match leaf(block, count, tmax64) {
                    Some(t) => {
                        tmax64 = t;
                        tmax32 = to_local(t, shift);
                    }
                    None => return,
                }
            } else {
                let n = &nodes[current as usize];
                let p = &n.planes;
                let far_limit = Vec4::splat(tmax32);
                let mut nears = [[0.0f32; 4]; G];
                let mut mask = 0u32;
                for g in 0..G {
                    let near = ((p[nx][g] - ox) * ix)
                        .max((p[ny][g] - oy) * iy)
                        .max((p[nz][g] - oz) * iz)
                        .max(Vec4::ZERO);
                    let far = ((p[fx][g] - ox) * ix)
                        .min((p[fy][g] - oy) * iy)
                        .min((p[fz][g] - oz) * iz)
                        .min(far_limit)
                        * widen;
                    let hit: BVec4A = near.cmple(far);
                    mask |= hit.bitmask() << (4 * g);
                    nears[g] = near.to_array();
                }
                mask &= n.valid;
                if mask != 0 {
                    let near_of = |lane: usize| nears[lane / 4][lane % 4];
                    let l0 = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    if mask == 0 {
                        current = n.slot(l0);
                        continue;
                    }
                    let l1 = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    let (mut a, mut b) = ((n.slot(l0), near_of(l0)), (n.slot(l1), near_of(l1)));
                    if b.1 < a.1 {
                        std::mem::swap(&mut a, &mut b);
                    }
                    if mask == 0 {
                        stack.push(b);
                        current = a.0;
                        continue;
                    }
                    // More: sorted nearest last, the others pushed far to near.
                    let mut order = [(0u32, 0.0f32); 8];
                    order[0] = b;
                    order[1] = a;
                    let mut k = 2;
                    while mask != 0 {
                        let lane = mask.trailing_zeros() as usize;
                        mask &= mask - 1;
                        let entry = (n.slot(lane), near_of(lane));
                        let mut j = k;
                        while j > 0 && order[j - 1].1 < entry.1 {
                            order[j] = order[j - 1];
                            j -= 1;
                        }
                        order[j] = entry;
                        k += 1;
                    }
                    for &e in &order[..k - 1] {
                        stack.push(e);
                    }
                    current = order[k - 1].0;
                    continue;
                }
            }
            // Pop the next subtree that can still hold something closer.
            loop {
                let Some((c, t)) = stack.pop() else {
                    return;
                };
                if t <= tmax32 {
                    current = c;
                    break;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tri_bvh::tests::grid;
    use super::*;

    /// Every leaf of the binary tree appears in exactly one slot of the wide one.
    fn holds_every_leaf_once<const G: usize>() {
        for n in [1, 2, 3, 40] {
            let tris = grid(n);
            let (bin, _) = TriBvh::build(&tris);
            let wide = WideBvh::<G>::collapse(&bin);
            let block_first = wide.block_firsts();
            assert_eq!(block_first.len(), wide.blocks as usize);
            let mut seen = vec![0; tris.len()];
            for node in &wide.nodes {
                for lane in 0..WideBvh::<G>::WIDTH {
                    let s = node.slot(lane);
                    assert_eq!(s != EMPTY, node.valid & (1 << lane) != 0);
                    if s != EMPTY && s & LEAF != 0 {
                        let count = ((s & !LEAF) >> COUNT_SHIFT) as usize + 1;
                        let block = (s & FIRST_MASK) as usize;
                        let first = block_first[block] as usize;
                        for t in &mut seen[first..first + count] {
                            *t += 1;
                        }
                    }
                }
            }
            assert!(seen.iter().all(|&c| c == 1), "{n}");
        }
    }

    #[test]
    fn the_wide_trees_hold_every_leaf_once() {
        holds_every_leaf_once::<1>();
        holds_every_leaf_once::<2>();
    }
}
