//! A bounding volume hierarchy over boxes: binned SAH build (Wald 2007, "On fast Construction of
//! SAH-based Bounding Volume Hierarchies"), flattened depth-first so a node's first child follows
//! it, traversed near child first with a fixed stack. Used over a scene's objects; the leaf test
//! is the caller's.

use glam::DVec3;

use crate::math::Aabb;

const BINS: usize = 12;
const MAX_LEAF: usize = 4;
/// Deep enough for any tree built from 2^32 items (the build keeps it balanced enough).
const STACK: usize = 64;

#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: first item index. Interior: index of the second child (the first is next).
    offset: u32,
    /// Items in a leaf; 0 for interior nodes.
    count: u16,
    axis: u8,
}

#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Item indices in leaf order.
    items: Vec<u32>,
}

struct BuildItem {
    bounds: Aabb,
    centre: DVec3,
    index: u32,
}

impl Bvh {
    /// Builds over the given boxes (all finite).
    pub fn build(bounds: &[Aabb]) -> Bvh {
        let mut items: Vec<BuildItem> = bounds
            .iter()
            .enumerate()
            .map(|(i, b)| BuildItem {
                bounds: *b,
                centre: b.centre(),
                index: i as u32,
            })
            .collect();
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * items.len().max(1)),
            items: Vec::with_capacity(items.len()),
        };
        if !items.is_empty() {
            bvh.build_node(&mut items, 0);
        }
        bvh
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn bounds(&self) -> Aabb {
        self.nodes.first().map_or(Aabb::EMPTY, |n| n.bounds)
    }

    fn build_node(&mut self, items: &mut [BuildItem], depth: usize) {
        let bounds = items.iter().fold(Aabb::EMPTY, |b, i| b.union(i.bounds));
        let node_index = self.nodes.len();
        self.nodes.push(Node {
            bounds,
            offset: 0,
            count: 0,
            axis: 0,
        });
        let make_leaf = |bvh: &mut Bvh, items: &mut [BuildItem]| {
            bvh.nodes[node_index].offset = bvh.items.len() as u32;
            bvh.nodes[node_index].count = items.len() as u16;
            bvh.items.extend(items.iter().map(|i| i.index));
        };
        if items.len() <= MAX_LEAF || depth >= STACK - 2 {
            make_leaf(self, items);
            return;
        }
        let centroids = items
            .iter()
            .fold(Aabb::EMPTY, |b, i| b.union(Aabb::new(i.centre, i.centre)));
        let extent = centroids.extent();
        let axis = if extent.x >= extent.y && extent.x >= extent.z {
            0
        } else if extent.y >= extent.z {
            1
        } else {
            2
        };
        let lo = centroids.min[axis];
        let span = extent[axis];
        let mid = if span <= 0.0 || !span.is_finite() {
            // All centres coincide: split in the middle of the list.
            items.len() / 2
        } else {
            let mut counts = [0usize; BINS];
            let mut boxes = [Aabb::EMPTY; BINS];
            let bin_of = |c: f64| (((c - lo) / span * BINS as f64) as usize).min(BINS - 1);
            for it in items.iter() {
                let b = bin_of(it.centre[axis]);
                counts[b] += 1;
                boxes[b] = boxes[b].union(it.bounds);
            }
            // Sweep: cost of splitting after bin i.
            let mut right_area = [0.0; BINS];
            let mut right_count = [0usize; BINS];
            let mut acc = Aabb::EMPTY;
            let mut n = 0;
            for i in (1..BINS).rev() {
                acc = acc.union(boxes[i]);
                n += counts[i];
                right_area[i] = acc.surface_area();
                right_count[i] = n;
            }
            let mut best = (f64::INFINITY, 0);
            let mut acc = Aabb::EMPTY;
            let mut n = 0;
            for i in 0..BINS - 1 {
                acc = acc.union(boxes[i]);
                n += counts[i];
                if n == 0 || right_count[i + 1] == 0 {
                    continue;
                }
                let cost =
                    acc.surface_area() * n as f64 + right_area[i + 1] * right_count[i + 1] as f64;
                if cost < best.0 {
                    best = (cost, i);
                }
            }
            let leaf_cost = bounds.surface_area() * items.len() as f64;
            if best.0.is_infinite() {
                items.len() / 2
            } else if best.0 >= leaf_cost && items.len() <= 16 {
                make_leaf(self, items);
                return;
            } else {
                let split = best.1;
                let mut l = 0;
                for i in 0..items.len() {
                    if bin_of(items[i].centre[axis]) <= split {
                        items.swap(i, l);
                        l += 1;
                    }
                }
                if l == 0 || l == items.len() {
                    items.len() / 2
                } else {
                    l
                }
            }
        };
        if mid == items.len() / 2 {
            items.select_nth_unstable_by(mid, |a, b| a.centre[axis].total_cmp(&b.centre[axis]));
        }
        let (left, right) = items.split_at_mut(mid);
        self.nodes[node_index].axis = axis as u8;
        self.build_node(left, depth + 1);
        self.nodes[node_index].offset = self.nodes.len() as u32;
        self.build_node(right, depth + 1);
    }

    /// Visits the items whose boxes the ray may hit before `tmax`, nearest subtrees first.
    /// `visit(item, tmax)` returns a new, closer `tmax` when it finds a hit; returning `Some`
    /// with `stop` set ends the traversal (any-hit queries).
    pub fn traverse(
        &self,
        origin: DVec3,
        dir: DVec3,
        tmin: f64,
        mut tmax: f64,
        mut visit: impl FnMut(u32, f64) -> Visit,
    ) {
        if self.nodes.is_empty() {
            return;
        }
        let inv = dir.recip();
        let neg = [dir.x < 0.0, dir.y < 0.0, dir.z < 0.0];
        let mut stack = [0u32; STACK];
        let mut sp = 0;
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            if n.bounds.ray_range(origin, inv, tmin, tmax).is_some() {
                if n.count > 0 {
                    let start = n.offset as usize;
                    for &item in &self.items[start..start + n.count as usize] {
                        match visit(item, tmax) {
                            Visit::Continue => {}
                            Visit::Closer(t) => tmax = t,
                            Visit::Stop => return,
                        }
                    }
                } else {
                    let (near, far) = if neg[n.axis as usize] {
                        (n.offset as usize, node + 1)
                    } else {
                        (node + 1, n.offset as usize)
                    };
                    stack[sp] = far as u32;
                    sp += 1;
                    node = near;
                    continue;
                }
            }
            if sp == 0 {
                return;
            }
            sp -= 1;
            node = stack[sp] as usize;
        }
    }
}

/// What a leaf test tells the traversal.
pub enum Visit {
    Continue,
    Closer(f64),
    Stop,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn boxes(n: usize) -> Vec<Aabb> {
        (0..n)
            .map(|i| {
                let c = DVec3::new(
                    (i % 10) as f64 * 3.0,
                    (i / 10 % 10) as f64 * 3.0,
                    (i / 100) as f64 * 3.0,
                );
                Aabb::new(c - DVec3::ONE, c + DVec3::ONE)
            })
            .collect()
    }

    #[test]
    fn traversal_finds_every_box_a_ray_crosses() {
        let b = boxes(1000);
        let bvh = Bvh::build(&b);
        let o = DVec3::new(-5.0, 3.2, 6.1);
        let d = DVec3::new(1.0, 0.05, 0.02).normalize();
        let mut seen = Vec::new();
        bvh.traverse(o, d, 0.0, f64::INFINITY, |i, _| {
            seen.push(i);
            Visit::Continue
        });
        let inv = d.recip();
        for (i, bx) in b.iter().enumerate() {
            if bx.ray_range(o, inv, 0.0, f64::INFINITY).is_some() {
                assert!(seen.contains(&(i as u32)), "box {i} missed");
            }
        }
        // And it pruned: far fewer than all.
        assert!(seen.len() < 200, "{}", seen.len());
    }

    #[test]
    fn every_item_is_in_exactly_one_leaf() {
        let bvh = Bvh::build(&boxes(537));
        let mut items = bvh.items.clone();
        items.sort();
        assert_eq!(items, (0..537).collect::<Vec<u32>>());
    }

    #[test]
    fn coincident_boxes_build_a_tree() {
        let b = vec![Aabb::new(DVec3::ZERO, DVec3::ONE); 100];
        let bvh = Bvh::build(&b);
        let mut n = 0;
        bvh.traverse(
            DVec3::new(0.5, 0.5, -1.0),
            DVec3::Z,
            0.0,
            f64::INFINITY,
            |_, _| {
                n += 1;
                Visit::Continue
            },
        );
        assert_eq!(n, 100);
    }
}
