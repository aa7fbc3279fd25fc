//! The report's octree over a mesh's triangles, kept as the baseline the BVH is measured
//! against: the bounding cube is split into eight while a cell holds more than 8 triangles (to
//! depth 10); a triangle is listed in every cell its bounding box overlaps. Cells are visited
//! front to back, and a per-ray mailbox skips a triangle already tested in another cell.

use glam::DVec3;

use crate::math::Aabb;

const MAX_PER_CELL: usize = 8;
const MAX_DEPTH: usize = 10;
/// Direct-mapped mailbox slots per ray.
const MAILBOX: usize = 64;

#[derive(Clone, Debug)]
enum Cell {
    Leaf(Vec<u32>),
    Inner(Box<[Cell; 8]>),
}

#[derive(Clone, Debug)]
pub struct Octree {
    root: Cell,
    bounds: Aabb,
}

fn child_box(b: &Aabb, k: usize) -> Aabb {
    let c = b.centre();
    let pick = |bit: usize, axis: usize| {
        if k & bit == 0 {
            (b.min[axis], c[axis])
        } else {
            (c[axis], b.max[axis])
        }
    };
    let (x0, x1) = pick(1, 0);
    let (y0, y1) = pick(2, 1);
    let (z0, z1) = pick(4, 2);
    Aabb::new(DVec3::new(x0, y0, z0), DVec3::new(x1, y1, z1))
}

fn overlaps(a: &Aabb, b: &Aabb) -> bool {
    a.min.cmple(b.max).all() && b.min.cmple(a.max).all()
}

fn build(boxes: &[Aabb], ids: Vec<u32>, b: &Aabb, depth: usize) -> Cell {
    if ids.len() <= MAX_PER_CELL || depth >= MAX_DEPTH {
        return Cell::Leaf(ids);
    }
    let children: Vec<Cell> = (0..8)
        .map(|k| {
            let cb = child_box(b, k);
            let sub: Vec<u32> = ids
                .iter()
                .copied()
                .filter(|&i| overlaps(&boxes[i as usize], &cb))
                .collect();
            build(boxes, sub, &cb, depth + 1)
        })
        .collect();
    let arr: [Cell; 8] = children.try_into().expect("eight children");
    Cell::Inner(Box::new(arr))
}

impl Octree {
    pub fn build(tris: &[[DVec3; 3]]) -> Octree {
        let boxes: Vec<Aabb> = tris.iter().map(|t| Aabb::from_points(*t)).collect();
        let b = boxes.iter().fold(Aabb::EMPTY, |a, b| a.union(*b));
        // A cube around the mesh, a little larger so no triangle touches its faces.
        let c = b.centre();
        let h = b.extent().max_element().max(f64::MIN_POSITIVE) * 0.5 * (1.0 + 1e-6);
        let cube = Aabb::new(c - DVec3::splat(h), c + DVec3::splat(h));
        let root = if tris.is_empty() {
            Cell::Leaf(Vec::new())
        } else {
            build(&boxes, (0..tris.len() as u32).collect(), &cube, 0)
        };
        Octree { root, bounds: cube }
    }

    /// Visits triangles in the cells the ray crosses, front to back; `test(tri, tmax)` returns
    /// the new `tmax`. Stops once a hit lies before the next cell.
    pub fn traverse(
        &self,
        origin: DVec3,
        dir: DVec3,
        tmax: f64,
        mut test: impl FnMut(usize, f64) -> f64,
    ) {
        let inv = dir.recip();
        let mut mailbox = [u32::MAX; MAILBOX];
        let mut tmax = tmax;
        if let Some((t0, t1)) = self.bounds.ray_range(origin, inv, 0.0, tmax) {
            visit(
                &self.root,
                &self.bounds,
                origin,
                inv,
                t0,
                t1,
                &mut tmax,
                &mut mailbox,
                &mut test,
            );
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn visit(
    cell: &Cell,
    b: &Aabb,
    origin: DVec3,
    inv: DVec3,
    t0: f64,
    t1: f64,
    tmax: &mut f64,
    mailbox: &mut [u32; MAILBOX],
    test: &mut impl FnMut(usize, f64) -> f64,
) {
    if t0 > *tmax {
        return;
    }
    match cell {
        Cell::Leaf(ids) => {
            for &i in ids {
                let slot = &mut mailbox[i as usize % MAILBOX];
                if *slot == i {
                    continue;
                }
                *slot = i;
                *tmax = test(i as usize, *tmax);
            }
        }
        Cell::Inner(children) => {
            let mut order: [(f64, f64, usize); 8] = [(f64::INFINITY, 0.0, 0); 8];
            let mut n = 0;
            for k in 0..8 {
                let cb = child_box(b, k);
                if let Some((c0, c1)) = cb.ray_range(origin, inv, t0, t1.min(*tmax)) {
                    order[n] = (c0, c1, k);
                    n += 1;
                }
            }
            order[..n].sort_by(|a, b| a.0.total_cmp(&b.0));
            for &(c0, c1, k) in &order[..n] {
                if c0 > *tmax {
                    break;
                }
                visit(
                    &children[k],
                    &child_box(b, k),
                    origin,
                    inv,
                    c0,
                    c1,
                    tmax,
                    mailbox,
                    test,
                );
            }
        }
    }
}
