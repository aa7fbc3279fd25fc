//! A 4-wide BVH collapsed from the binary one (`TriBvh`): each 128-byte node holds the boxes of
//! up to four children side by side, so one pass of 4-lane arithmetic tests them all. Half as
//! many levels as the binary tree means half as many dependent loads and unpredictable branches
//! per ray, which is where incoherent rays spend their time (Wald et al., "Getting rid of
//! packets", 2008; Embree's BVH4). Boxes are the binary tree's f32 boxes, rounded outward, and
//! the slab test widens its exit by its rounding, as the binary traversal does.

use glam::{BVec4A, DVec3, Vec4};

use super::tri_bvh::{self, LocalRay, Node, TriBvh, to_local};

/// A child slot: an inner node's index, or a leaf's first triangle and count.
const LEAF: u32 = 1 << 31;
const COUNT_SHIFT: u32 = 28;
const FIRST_MASK: u32 = (1 << COUNT_SHIFT) - 1;
/// Most entries on the traversal stack: three per level of a tree no deeper than the binary
/// one.
const STACK: usize = 3 * tri_bvh::STACK;

/// Four children's boxes in lanes, then their slots (`EMPTY` where there is no child).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct Node4 {
    lo: [Vec4; 3],
    hi: [Vec4; 3],
    slot: [u32; 4],
    /// Lanes holding a child, as a bit mask.
    valid: u32,
}

const EMPTY: u32 = u32::MAX;

impl Node4 {
    fn empty() -> Node4 {
        Node4 {
            lo: [Vec4::ZERO; 3],
            hi: [Vec4::ZERO; 3],
            slot: [EMPTY; 4],
            valid: 0,
        }
    }

    fn set(&mut self, lane: usize, n: &Node, slot: u32) {
        let (lo, hi) = (n.min(), n.max());
        for k in 0..3 {
            // Exactly the binary node's f32 bounds (they came from f32).
            self.lo[k][lane] = lo[k] as f32;
            self.hi[k][lane] = hi[k] as f32;
        }
        self.slot[lane] = slot;
        self.valid |= 1 << lane;
    }
}

#[derive(Clone, Debug, Default)]
pub struct WideBvh {
    pub nodes: Vec<Node4>,
}

fn leaf_slot(n: &Node) -> u32 {
    // The builder's own invariant: leaves of at most MAX_LEAF (4) triangles, and meshes far
    // below 2^28 triangles (Prism's limit is 50 million).
    assert!(
        n.offset() <= FIRST_MASK && n.count() < 8,
        "a leaf the slot cannot hold"
    );
    LEAF | (n.count() as u32) << COUNT_SHIFT | n.offset()
}

fn half_area(n: &Node) -> f64 {
    let d = (n.max() - n.min()).max(DVec3::ZERO);
    d.x * d.y + d.y * d.z + d.z * d.x
}

impl WideBvh {
    /// Collapses a binary tree: each wide node takes a binary node's children and opens the
    /// largest inner ones among them until it has four.
    pub fn collapse(bin: &TriBvh) -> WideBvh {
        let mut out = WideBvh::default();
        let Some(root) = bin.nodes.first() else {
            return out;
        };
        if root.count() > 0 {
            let mut n = Node4::empty();
            n.set(0, root, leaf_slot(root));
            out.nodes.push(n);
        } else {
            out.build(&bin.nodes, 0);
        }
        out
    }

    /// Appends the wide node for binary inner node `i` (and its subtree); returns its index.
    fn build(&mut self, bin: &[Node], i: usize) -> u32 {
        let mut kids = vec![i + 1, bin[i].offset() as usize];
        while kids.len() < 4 {
            let open = kids
                .iter()
                .enumerate()
                .filter(|&(_, &k)| bin[k].count() == 0)
                .max_by(|a, b| half_area(&bin[*a.1]).total_cmp(&half_area(&bin[*b.1])))
                .map(|(j, _)| j);
            let Some(j) = open else { break };
            let k = kids.remove(j);
            kids.push(k + 1);
            kids.push(bin[k].offset() as usize);
        }
        let index = self.nodes.len();
        self.nodes.push(Node4::empty());
        for (lane, &k) in kids.iter().enumerate() {
            let slot = if bin[k].count() > 0 {
                leaf_slot(&bin[k])
            } else {
                self.build(bin, k)
            };
            let n = bin[k];
            self.nodes[index].set(lane, &n, slot);
        }
        index as u32
    }

    /// As `TriBvh::traverse`: visits the leaves whose boxes the ray enters before `tmax`,
    /// nearest first; `leaf(first, count, tmax)` returns the new `tmax`, or `None` to stop.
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
        let widen = Vec4::splat(1.0 + 8.0 * f32::EPSILON);
        let mut tmax64 = tmax;
        let mut tmax32 = to_local(tmax64, shift);
        let mut stack = [(0u32, 0.0f32); STACK];
        let mut sp = 0usize;
        let mut current = 0u32;
        loop {
            if current & LEAF != 0 {
                let first = (current & FIRST_MASK) as usize;
                let count = ((current & !LEAF) >> COUNT_SHIFT) as usize;
                match leaf(first, count, tmax64) {
                    Some(t) => {
                        tmax64 = t;
                        tmax32 = to_local(t, shift);
                    }
                    None => return,
                }
            } else {
                let n = &nodes[current as usize];
                let (x0, x1) = ((n.lo[0] - ox) * ix, (n.hi[0] - ox) * ix);
                let (y0, y1) = ((n.lo[1] - oy) * iy, (n.hi[1] - oy) * iy);
                let (z0, z1) = ((n.lo[2] - oz) * iz, (n.hi[2] - oz) * iz);
                let near = x0.min(x1).max(y0.min(y1)).max(z0.min(z1)).max(Vec4::ZERO);
                let far = x0
                    .max(x1)
                    .min(y0.max(y1))
                    .min(z0.max(z1))
                    .min(Vec4::splat(tmax32))
                    * widen;
                let hit: BVec4A = near.cmple(far);
                let mut mask = hit.bitmask() & n.valid;
                if mask != 0 {
                    let nears = near.to_array();
                    let l0 = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    if mask == 0 {
                        current = n.slot[l0];
                        continue;
                    }
                    let l1 = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    let (mut a, mut b) = ((n.slot[l0], nears[l0]), (n.slot[l1], nears[l1]));
                    if b.1 < a.1 {
                        std::mem::swap(&mut a, &mut b);
                    }
                    if mask == 0 {
                        stack[sp] = b;
                        sp += 1;
                        current = a.0;
                        continue;
                    }
                    // Three or four: sorted nearest last, the others pushed far to near.
                    let mut order = [b, a, (0, 0.0), (0, 0.0)];
                    let mut k = 2;
                    while mask != 0 {
                        let lane = mask.trailing_zeros() as usize;
                        mask &= mask - 1;
                        let entry = (n.slot[lane], nears[lane]);
                        let mut j = k;
                        while j > 0 && order[j - 1].1 < entry.1 {
                            order[j] = order[j - 1];
                            j -= 1;
                        }
                        order[j] = entry;
                        k += 1;
                    }
                    stack[sp..sp + k - 1].copy_from_slice(&order[..k - 1]);
                    sp += k - 1;
                    current = order[k - 1].0;
                    continue;
                }
            }
            // Pop the next subtree that can still hold something closer.
            loop {
                if sp == 0 {
                    return;
                }
                sp -= 1;
                let (c, t) = stack[sp];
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
    #[test]
    fn the_wide_tree_holds_every_leaf_once() {
        for n in [1, 2, 3, 40] {
            let tris = grid(n);
            let (bin, _) = TriBvh::build(&tris);
            let wide = WideBvh::collapse(&bin);
            let mut seen = vec![0; tris.len()];
            for node in &wide.nodes {
                for lane in 0..4 {
                    let s = node.slot[lane];
                    assert_eq!(s != EMPTY, node.valid & (1 << lane) != 0);
                    if s != EMPTY && s & LEAF != 0 {
                        let first = (s & FIRST_MASK) as usize;
                        let count = ((s & !LEAF) >> COUNT_SHIFT) as usize;
                        for t in &mut seen[first..first + count] {
                            *t += 1;
                        }
                    }
                }
            }
            assert!(seen.iter().all(|&c| c == 1), "{n}");
        }
    }
}
