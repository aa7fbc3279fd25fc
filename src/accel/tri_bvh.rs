//! The BVH over a mesh's triangles: binned SAH build (16 bins on each axis, leaves of at most 4
//! triangles; Wald 2007), built in parallel for large meshes, flattened depth-first into 32-byte
//! nodes (the first child follows its parent), traversed nearest child first with a fixed stack.
//! Boxes are stored in f32, rounded outward, and tested in f64, so no ray slips past a box.
//!
//! The builder only orders triangles: it returns the permutation, and the mesh stores its
//! triangles in leaf order so a leaf's triangles are contiguous.

use glam::{DVec3, Vec3A, Vec4};

use super::simd;
use super::wide::WideBvh;
use crate::math::Aabb;

const BINS: usize = 16;
pub const MAX_LEAF: usize = 4;
/// The traversal stack; the build keeps the depth below it.
pub const STACK: usize = 64;
/// The wide tree rays traverse: `WIDE` groups of four children a node.
pub const WIDE: usize = 2;
/// Below this depth nodes split at the object median instead of by the SAH: a skewed SAH (a
/// mesh of nested triangles peels one off per level) could otherwise reach the depth cap with a
/// leaf of any size. Halving from here reaches leaves of `MAX_LEAF` within 26 levels for any
/// mesh under 2^28 triangles, inside `STACK - 4`.
const MEDIAN_DEPTH: usize = STACK - 4 - 28;
/// Subtrees at least this large are built on another thread.
const PARALLEL: usize = 4096;

/// 32 bytes, 16-aligned: an f32 box as two 4-lane vectors (each loads in one instruction), the
/// fourth lanes holding, as bits, the first triangle and the count of a leaf, or the second
/// child's index of an inner node (`count == 0`), and the split axis.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Node {
    lo: Vec4,
    hi: Vec4,
}

const _: () = assert!(std::mem::size_of::<Node>() == 32);

impl Node {
    fn new(min: [f32; 3], max: [f32; 3], offset: u32, count: u16, axis: u16) -> Node {
        Node {
            lo: Vec4::new(min[0], min[1], min[2], f32::from_bits(offset)),
            hi: Vec4::new(
                max[0],
                max[1],
                max[2],
                f32::from_bits(count as u32 | (axis as u32) << 16),
            ),
        }
    }

    /// A leaf's first triangle, or an inner node's second child.
    #[inline(always)]
    pub fn offset(&self) -> u32 {
        self.lo.w.to_bits()
    }

    fn set_offset(&mut self, offset: u32) {
        self.lo.w = f32::from_bits(offset);
    }

    /// A leaf's triangle count; 0 for an inner node.
    #[inline(always)]
    pub fn count(&self) -> u16 {
        (self.hi.w.to_bits() & 0xFFFF) as u16
    }

    pub fn axis(&self) -> u16 {
        (self.hi.w.to_bits() >> 16) as u16
    }

    #[inline]
    pub fn min(&self) -> DVec3 {
        DVec3::new(self.lo.x as f64, self.lo.y as f64, self.lo.z as f64)
    }

    #[inline]
    pub fn max(&self) -> DVec3 {
        DVec3::new(self.hi.x as f64, self.hi.y as f64, self.hi.z as f64)
    }

    /// The ray's entry distance into the box, if it enters before `tmax` (f64, for tests).
    #[inline]
    pub fn entry(&self, origin: DVec3, inv_dir: DVec3, tmax: f64) -> Option<f64> {
        let t0 = (self.min() - origin) * inv_dir;
        let t1 = (self.max() - origin) * inv_dir;
        let near = t0.min(t1).max_element().max(0.0);
        // Widened by the rounding of the slab products (Ize, "Robust BVH Ray Traversal", 2013).
        let far = t0.max(t1).min_element().min(tmax) * (1.0 + 4.0 * f64::EPSILON);
        (near <= far).then_some(near)
    }
}

#[derive(Clone, Debug, Default)]
pub struct TriBvh {
    pub nodes: Vec<Node>,
    /// The same tree collapsed to four children a node: what rays traverse.
    pub wide: WideBvh<WIDE>,
}

/// f32 bounds that contain the f64 ones.
fn round_out(b: &Aabb) -> ([f32; 3], [f32; 3]) {
    let down = |x: f64| {
        let f = x as f32;
        if f as f64 > x { f.next_down() } else { f }
    };
    let up = |x: f64| {
        let f = x as f32;
        if (f as f64) < x { f.next_up() } else { f }
    };
    (
        [down(b.min.x), down(b.min.y), down(b.min.z)],
        [up(b.max.x), up(b.max.y), up(b.max.z)],
    )
}

/// A triangle's box in f32, rounded outward, with the triangle's index: 32 bytes, so the build
/// streams through a contiguous array, partitioning it in place.
#[derive(Clone, Copy)]
#[repr(C)]
struct Item {
    lo: [f32; 3],
    index: u32,
    hi: [f32; 3],
    _pad: u32,
}

impl Item {
    #[inline]
    fn lo(&self) -> Vec3A {
        Vec3A::from_array(self.lo)
    }
    #[inline]
    fn hi(&self) -> Vec3A {
        Vec3A::from_array(self.hi)
    }
    /// Twice the centre (the build only compares and bins centres).
    #[inline]
    fn centre2(&self) -> Vec3A {
        self.lo() + self.hi()
    }
}

/// An f32 box under construction.
#[derive(Clone, Copy)]
struct Box3 {
    lo: Vec3A,
    hi: Vec3A,
}

impl Box3 {
    const EMPTY: Box3 = Box3 {
        lo: Vec3A::splat(f32::INFINITY),
        hi: Vec3A::splat(f32::NEG_INFINITY),
    };
    #[inline]
    fn grow(&mut self, lo: Vec3A, hi: Vec3A) {
        self.lo = self.lo.min(lo);
        self.hi = self.hi.max(hi);
    }
    #[inline]
    fn union(self, o: Box3) -> Box3 {
        Box3 {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
    /// Half the surface area (the SAH only compares).
    #[inline]
    fn half_area(&self) -> f32 {
        let d = (self.hi - self.lo).max(Vec3A::ZERO);
        d.x * d.y + d.y * d.z + d.z * d.x
    }
}

/// A node's items' boxes and centres.
#[derive(Clone, Copy)]
struct Extent {
    bounds: Box3,
    centres: Box3,
}

fn extent_of(items: &[Item]) -> Extent {
    let mut e = Extent {
        bounds: Box3::EMPTY,
        centres: Box3::EMPTY,
    };
    for it in items {
        e.bounds.grow(it.lo(), it.hi());
        let c = it.centre2();
        e.centres.grow(c, c);
    }
    e
}

enum Tree {
    Leaf {
        bounds: Box3,
        first: usize,
        count: usize,
    },
    Inner {
        bounds: Box3,
        axis: usize,
        left: Box<Tree>,
        right: Box<Tree>,
    },
}

impl TriBvh {
    /// Builds over triangles given by their corners; returns the tree and the order in which
    /// the triangles must be stored (`order[i]` is the original index of stored triangle `i`).
    pub fn build(tris: &[[DVec3; 3]]) -> (TriBvh, Vec<u32>) {
        let mut items: Vec<Item> = tris
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let (lo, hi) = round_out(&Aabb::from_points(*t));
                Item {
                    lo,
                    index: i as u32,
                    hi,
                    _pad: 0,
                }
            })
            .collect();
        if tris.is_empty() {
            return (TriBvh::default(), Vec::new());
        }
        let extent = extent_of(&items);
        let tree = build_tree(&mut items, extent, 0, 0);
        let order = items.iter().map(|it| it.index).collect();
        let mut nodes = Vec::with_capacity(2 * tris.len() / MAX_LEAF + 1);
        flatten(&tree, &mut nodes);
        let mut bvh = TriBvh {
            nodes,
            wide: WideBvh::default(),
        };
        bvh.wide = WideBvh::collapse(&bvh);
        (bvh, order)
    }

    pub fn bounds(&self) -> Aabb {
        self.nodes
            .first()
            .map_or(Aabb::EMPTY, |n| Aabb::new(n.min(), n.max()))
    }

    /// Depth of the deepest leaf (for tests and statistics).
    pub fn depth(&self) -> usize {
        fn go(nodes: &[Node], i: usize) -> usize {
            let n = &nodes[i];
            if n.count() > 0 {
                1
            } else {
                1 + go(nodes, i + 1).max(go(nodes, n.offset() as usize))
            }
        }
        if self.nodes.is_empty() {
            0
        } else {
            go(&self.nodes, 0)
        }
    }

    /// Visits the leaves whose boxes the ray enters before `tmax`, nearest first.
    /// `leaf(block, count, tmax)` tests the leaf's `count` triangles, from block `block` on
    /// (`wide.leaves` has them in order), and returns the new `tmax` (the same value if
    /// nothing closer was hit), or `None` to stop (any-hit queries). Through the wide tree.
    #[inline]
    pub fn traverse(
        &self,
        origin: DVec3,
        dir: DVec3,
        tmax: f64,
        leaf: impl FnMut(usize, usize, f64) -> Option<f64>,
    ) {
        if let Some(root) = self.nodes.first() {
            self.wide.traverse(root, origin, dir, tmax, leaf);
        }
    }

    /// As `traverse`, through the binary tree, both children of a node tested in one pass.
    ///
    /// Boxes are tested in f32 from a point moved along the ray to where it enters the root box
    /// (so the origin's rounding is relative to the mesh, however far away the ray starts); the
    /// leaf tests see the caller's f64 ray and distances.
    #[inline]
    pub fn traverse_binary(
        &self,
        origin: DVec3,
        dir: DVec3,
        tmax: f64,
        mut leaf: impl FnMut(usize, usize, f64) -> Option<f64>,
    ) {
        let nodes = &self.nodes[..];
        let Some(root) = nodes.first() else {
            return;
        };
        let Some(LocalRay {
            origin: o,
            inv,
            shift,
        }) = LocalRay::new(root, origin, dir, tmax)
        else {
            return;
        };
        let pray = simd::PairRay::new(o, inv);
        let mut tmax64 = tmax;
        let mut tmax32 = to_local(tmax64, shift);
        let mut stack = [(0u32, 0.0f32); STACK];
        let mut sp = 0usize;
        let mut index = 0usize;
        loop {
            let n = &nodes[index];
            if n.count() > 0 {
                match leaf(n.offset() as usize, n.count() as usize, tmax64) {
                    Some(t) => {
                        tmax64 = t;
                        tmax32 = to_local(t, shift);
                    }
                    None => return,
                }
            } else {
                let (a, b) = (index + 1, n.offset() as usize);
                let (na, nb) = (&nodes[a], &nodes[b]);
                let (ta, tb) = simd::entry_pair(na.lo, na.hi, nb.lo, nb.hi, &pray, tmax32);
                let (ha, hb) = (ta < f32::INFINITY, tb < f32::INFINITY);
                if ha && hb {
                    let (near, far, tfar) = if ta <= tb { (a, b, tb) } else { (b, a, ta) };
                    stack[sp] = (far as u32, tfar);
                    sp += 1;
                    index = near;
                    continue;
                } else if ha {
                    index = a;
                    continue;
                } else if hb {
                    index = b;
                    continue;
                }
            }
            // Pop the next subtree that can still hold something closer.
            loop {
                if sp == 0 {
                    return;
                }
                sp -= 1;
                let (i, t) = stack[sp];
                if t <= tmax32 {
                    index = i as usize;
                    break;
                }
            }
        }
    }
}

/// A ray as the f32 box tests see it: its origin moved along it to just before where it enters
/// the root box (so the origin's rounding is relative to the mesh, however far away the ray
/// starts), and finite reciprocals of its direction.
pub(super) struct LocalRay {
    pub origin: [f32; 3],
    pub inv: [f32; 3],
    /// How far along the ray the origin moved.
    pub shift: f64,
}

impl LocalRay {
    /// `None` when the ray misses the root box before `tmax`.
    #[inline(always)]
    pub fn new(root: &Node, origin: DVec3, dir: DVec3, tmax: f64) -> Option<LocalRay> {
        let recip = dir.recip();
        let t_root = root.entry(origin, recip, tmax)?;
        let extent = (root.max() - root.min()).max_element();
        let shift = (t_root - extent * 1e-3).max(0.0);
        let o = origin + dir * shift;
        Some(LocalRay {
            origin: [o.x as f32, o.y as f32, o.z as f32],
            // A zero component would make 0 * inf = NaN in the slab test: a huge finite one.
            inv: [
                finite_f32(recip.x, dir.x),
                finite_f32(recip.y, dir.y),
                finite_f32(recip.z, dir.z),
            ],
            shift,
        })
    }
}

/// `recip` (`1 / x`) in f32, finite: an infinity (x zero or tiny) becomes a huge value of
/// `x`'s sign.
#[inline(always)]
fn finite_f32(recip: f64, x: f64) -> f32 {
    let r = recip as f32;
    if r.is_finite() {
        r
    } else {
        1e30f32.copysign(x as f32)
    }
}

/// A distance along the ray, from the shifted f32 origin, rounded up so no box is cut short.
#[inline]
pub(super) fn to_local(t: f64, shift: f64) -> f32 {
    if t.is_infinite() {
        return f32::INFINITY;
    }
    let l = (t - shift) as f32;
    l.next_up().max(0.0) * (1.0 + 4.0 * f32::EPSILON)
}

/// The bin of a (doubled) centre coordinate.
#[inline]
fn bin(c: f32, lo: f32, scale: f32) -> usize {
    // `as` saturates: NaN and negatives go to bin 0.
    (((c - lo) * scale) as usize).min(BINS - 1)
}

/// Builds the subtree over `items` (whose boxes and centres `ext` holds), which start at stored
/// position `first`: one binning pass over the items for all three axes, then one partitioning
/// pass that also measures the two children.
fn build_tree(items: &mut [Item], ext: Extent, first: usize, depth: usize) -> Tree {
    let n = items.len();
    if n <= MAX_LEAF || depth >= STACK - 4 {
        return Tree::Leaf {
            bounds: ext.bounds,
            first,
            count: n,
        };
    }
    let lo = ext.centres.lo;
    let size = ext.centres.hi - lo;
    let scale = Vec3A::select(
        size.cmpgt(Vec3A::ZERO),
        Vec3A::splat(BINS as f32) / size,
        Vec3A::ZERO,
    );
    let mut counts = [[0u32; BINS]; 3];
    let mut boxes = [[Box3::EMPTY; BINS]; 3];
    for it in items.iter() {
        let (l, h) = (it.lo(), it.hi());
        let c = l + h;
        for axis in 0..3 {
            let b = bin(c[axis], lo[axis], scale[axis]);
            counts[axis][b] += 1;
            boxes[axis][b].grow(l, h);
        }
    }
    // The best split over all three axes: (cost, axis, bin).
    let mut best = (f32::INFINITY, 0usize, 0usize);
    for axis in 0..3 {
        if size[axis].is_nan() || size[axis] <= 0.0 {
            continue;
        }
        let mut right_area = [0.0f32; BINS];
        let mut right_count = [0u32; BINS];
        let (mut acc, mut cnt) = (Box3::EMPTY, 0);
        for b in (1..BINS).rev() {
            acc = acc.union(boxes[axis][b]);
            cnt += counts[axis][b];
            right_area[b] = acc.half_area();
            right_count[b] = cnt;
        }
        let (mut acc, mut cnt) = (Box3::EMPTY, 0);
        for b in 0..BINS - 1 {
            acc = acc.union(boxes[axis][b]);
            cnt += counts[axis][b];
            if cnt == 0 || right_count[b + 1] == 0 {
                continue;
            }
            let cost = acc.half_area() * cnt as f32 + right_area[b + 1] * right_count[b + 1] as f32;
            if cost < best.0 {
                best = (cost, axis, b);
            }
        }
    }
    let (mid, axis, left_ext, right_ext) = if best.0.is_finite() && depth < MEDIAN_DEPTH {
        let (_, axis, split) = best;
        let (a_lo, a_scale) = (lo[axis], scale[axis]);
        let mut le = Extent {
            bounds: Box3::EMPTY,
            centres: Box3::EMPTY,
        };
        let mut re = le;
        let mut l = 0;
        for i in 0..n {
            let it = items[i];
            let c = it.centre2();
            if bin(c[axis], a_lo, a_scale) <= split {
                le.bounds.grow(it.lo(), it.hi());
                le.centres.grow(c, c);
                items.swap(i, l);
                l += 1;
            } else {
                re.bounds.grow(it.lo(), it.hi());
                re.centres.grow(c, c);
            }
        }
        (l, axis, le, re)
    } else {
        // Coincident centres, or deep in the tree: halve the list along the widest axis.
        let axis = if size.x >= size.y && size.x >= size.z {
            0
        } else if size.y >= size.z {
            1
        } else {
            2
        };
        items.select_nth_unstable_by(n / 2, |a, b| {
            a.centre2()[axis].total_cmp(&b.centre2()[axis])
        });
        let (li, ri) = items.split_at(n / 2);
        (n / 2, axis, extent_of(li), extent_of(ri))
    };
    let (li, ri) = items.split_at_mut(mid);
    let (left, right) = if n >= PARALLEL {
        rayon::join(
            || build_tree(li, left_ext, first, depth + 1),
            || build_tree(ri, right_ext, first + mid, depth + 1),
        )
    } else {
        (
            build_tree(li, left_ext, first, depth + 1),
            build_tree(ri, right_ext, first + mid, depth + 1),
        )
    };
    Tree::Inner {
        bounds: ext.bounds,
        axis,
        left: Box::new(left),
        right: Box::new(right),
    }
}

fn flatten(tree: &Tree, out: &mut Vec<Node>) {
    let index = out.len();
    match tree {
        Tree::Leaf {
            bounds,
            first,
            count,
        } => {
            out.push(Node::new(
                bounds.lo.into(),
                bounds.hi.into(),
                *first as u32,
                *count as u16,
                0,
            ));
        }
        Tree::Inner {
            bounds,
            axis,
            left,
            right,
        } => {
            out.push(Node::new(
                bounds.lo.into(),
                bounds.hi.into(),
                0,
                0,
                *axis as u16,
            ));
            flatten(left, out);
            let next = out.len() as u32;
            out[index].set_offset(next);
            flatten(right, out);
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// An n×n grid of right triangles at a few heights (the wide tree's tests use it too).
    pub(in crate::accel) fn grid(n: usize) -> Vec<[DVec3; 3]> {
        let mut v = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let o = DVec3::new(i as f64, j as f64, ((i * 7 + j * 3) % 5) as f64 * 0.1);
                v.push([o, o + DVec3::X, o + DVec3::Y]);
            }
        }
        v
    }

    #[test]
    fn every_triangle_is_in_one_leaf_and_leaves_are_small() {
        let tris = grid(40);
        let (bvh, order) = TriBvh::build(&tris);
        let mut sorted = order.clone();
        sorted.sort();
        assert_eq!(sorted, (0..1600).collect::<Vec<u32>>());
        let mut covered = vec![false; 1600];
        for n in &bvh.nodes {
            if n.count() > 0 {
                assert!(n.count() as usize <= MAX_LEAF);
                for k in n.offset()..n.offset() + n.count() as u32 {
                    assert!(!covered[k as usize]);
                    covered[k as usize] = true;
                }
            }
        }
        assert!(covered.iter().all(|&c| c));
        assert!(bvh.depth() < 30, "{}", bvh.depth());
    }

    #[test]
    fn boxes_hold_their_triangles_after_rounding_to_f32() {
        let tris: Vec<[DVec3; 3]> = (0..100)
            .map(|i| {
                let o = DVec3::splat(0.1 + i as f64 * 1e-3);
                [
                    o,
                    o + DVec3::new(1e-7, 0.0, 0.0),
                    o + DVec3::new(0.0, 1e-7, 0.3),
                ]
            })
            .collect();
        let (bvh, order) = TriBvh::build(&tris);
        for n in bvh.nodes.iter().filter(|n| n.count() > 0) {
            for k in n.offset()..n.offset() + n.count() as u32 {
                for p in tris[order[k as usize] as usize] {
                    assert!(p.cmpge(n.min()).all() && p.cmple(n.max()).all());
                }
            }
        }
    }
}
