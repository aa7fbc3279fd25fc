//! The height field: `height_field { png "file" [smooth] [water_level L] }`, a grid of heights
//! over the unit square, two triangles to a cell, as POV-Ray 3.7 makes it (measured with its
//! `trace()` and `inside()` on small fields):
//!
//! - Grid point `(i, j)` of a `W × H` grid is at `x = i / (W − 1)`, `z = j / (H − 1)`, at height
//!   `R / 65536` for its 16-bit height `R` (so the top is 65535/65536, not 1). Row `j = 0` is
//!   the image's bottom row.
//! - A cell is cut along the diagonal from `(i + 1, j)` to `(i, j + 1)`.
//! - Only the triangles can be hit: no walls, no bottom. `water_level` cuts the surface where it
//!   passes below the water, point by point (the bounds start there).
//! - Inside is below the surface (or the water), however deep, over the unit square.
//! - `smooth`: each grid point's normal is the mean of its four quadrant triangles' in the
//!   grid's own units (a cell 1 wide, heights 0 to 65535), kept to 16-bit integers as POV-Ray
//!   keeps them (the rounding shows); a hit blends its cell's four corners bilinearly.
//!
//! Rays walk the grid in their order, cell by cell within blocks of `BLOCK` × `BLOCK` cells
//! whose lowest and highest points let a ray pass over or under a block at once; no triangle
//! is stored.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// Cells on a side of a block.
const BLOCK: usize = 8;
/// Height units to one unit of the field's space.
const UNITS: f64 = 65536.0;

#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    /// Grid points along x and z (both at least 2).
    w: usize,
    h: usize,
    /// Heights, `j * w + i`.
    heights: Vec<u16>,
    /// With `smooth`: each grid point's normal in grid units, times 32767.
    normals: Option<Vec<[i16; 3]>>,
    /// The heights the surface keeps, in height units: from the water (or the lowest point)
    /// to the highest point, each 0.001 beyond, as POV-Ray bounds them.
    lo: f64,
    hi: f64,
    /// Blocks along x and z, and each one's lowest and highest height.
    bw: usize,
    bh: usize,
    blocks: Vec<(u16, u16)>,
    aabb: Aabb,
}

/// A ray in grid units: x across the columns, y in height units, z across the rows.
#[derive(Clone, Copy)]
struct GridRay {
    o: DVec3,
    d: DVec3,
    inv: DVec3,
}

impl GridRay {
    fn at(&self, t: f64) -> DVec3 {
        self.o + self.d * t
    }
}

/// One cell's corner heights: `(i, j)`, `(i + 1, j)`, `(i, j + 1)`, `(i + 1, j + 1)`.
#[derive(Clone, Copy)]
struct Cell {
    i: usize,
    j: usize,
    r00: f64,
    r10: f64,
    r01: f64,
    r11: f64,
}

impl HeightField {
    /// A field of `w × h` heights (`j * w + i`, row 0 at z = 0), cut below `water_level` (0 to
    /// 1 of the full height); `None` unless both sides have 2 points or more.
    pub fn new(
        w: usize,
        h: usize,
        heights: Vec<u16>,
        water_level: f64,
        smooth: bool,
    ) -> Option<HeightField> {
        if w < 2 || h < 2 || heights.len() != w * h {
            return None;
        }
        let lowest = f64::from(*heights.iter().min()?);
        let highest = f64::from(*heights.iter().max()?);
        let lo = lowest.max(water_level * UNITS) - 0.001;
        let hi = highest + 0.001;
        let (bw, bh) = ((w - 1).div_ceil(BLOCK), (h - 1).div_ceil(BLOCK));
        let mut blocks = Vec::with_capacity(bw * bh);
        for bj in 0..bh {
            for bi in 0..bw {
                let (mut a, mut b) = (u16::MAX, 0u16);
                for j in bj * BLOCK..=((bj + 1) * BLOCK).min(h - 1) {
                    for i in bi * BLOCK..=((bi + 1) * BLOCK).min(w - 1) {
                        let r = heights[j * w + i];
                        a = a.min(r);
                        b = b.max(r);
                    }
                }
                blocks.push((a, b));
            }
        }
        let aabb = Aabb::new(
            DVec3::new(0.0, lo / UNITS, 0.0),
            DVec3::new(1.0, hi / UNITS, 1.0),
        );
        let mut field = HeightField {
            w,
            h,
            heights,
            normals: None,
            lo,
            hi,
            bw,
            bh,
            blocks,
            aabb,
        };
        if smooth {
            field.normals = Some(field.vertex_normals());
        }
        Some(field)
    }

    fn r(&self, i: usize, j: usize) -> f64 {
        f64::from(self.heights[j * self.w + i])
    }

    fn cell(&self, i: usize, j: usize) -> Cell {
        Cell {
            i,
            j,
            r00: self.r(i, j),
            r10: self.r(i + 1, j),
            r01: self.r(i, j + 1),
            r11: self.r(i + 1, j + 1),
        }
    }

    /// Each grid point's normal: the mean of its four quadrant triangles' unit normals in grid
    /// units (those inside the grid), pointing up, kept as POV-Ray keeps it (× 32767, cut to an
    /// integer).
    fn vertex_normals(&self) -> Vec<[i16; 3]> {
        let (w, h) = (self.w as i64, self.h as i64);
        let p = |a: i64, b: i64| -> Option<DVec3> {
            (a >= 0 && a < w && b >= 0 && b < h)
                .then(|| DVec3::new(a as f64, self.r(a as usize, b as usize), b as f64))
        };
        let mut out = Vec::with_capacity(self.heights.len());
        for j in 0..h {
            for i in 0..w {
                let c = p(i, j).expect("a grid point");
                let mut sum = DVec3::ZERO;
                for ((a1, b1), (a2, b2)) in [
                    ((i + 1, j), (i, j + 1)),
                    ((i, j + 1), (i - 1, j)),
                    ((i - 1, j), (i, j - 1)),
                    ((i, j - 1), (i + 1, j)),
                ] {
                    let (Some(p1), Some(p2)) = (p(a1, b1), p(a2, b2)) else {
                        continue;
                    };
                    let n = (p2 - c).cross(p1 - c);
                    let l = n.length();
                    let n = if l <= 1e-10 { DVec3::Y } else { n / l };
                    sum += if n.y < 0.0 { -n } else { n };
                }
                let n = sum.normalize_or(DVec3::Y);
                out.push([0, 1, 2].map(|k| (32767.0 * n[k]) as i16));
            }
        }
        out
    }

    fn grid_ray(&self, ray: &Ray) -> GridRay {
        let s = DVec3::new((self.w - 1) as f64, UNITS, (self.h - 1) as f64);
        let d = ray.dir * s;
        GridRay {
            o: ray.origin * s,
            d,
            inv: d.recip(),
        }
    }

    /// Walks the cells the ray crosses between `t0` and `t1` in its order, calling `f` with
    /// each cell that it may hit (its heights within reach of the ray's there); stops when `f`
    /// says so.
    fn walk(&self, g: &GridRay, t0: f64, t1: f64, f: &mut impl FnMut(Cell) -> bool) {
        let pad = 1e-7 * (self.hi - self.lo + 1.0);
        let reaches = |a: f64, b: f64, lo: f64, hi: f64| {
            let (ya, yb) = (g.o.y + a * g.d.y, g.o.y + b * g.d.y);
            ya.max(yb) >= lo - pad && ya.min(yb) <= hi + pad
        };
        let size = BLOCK as f64;
        dda(g, t0, t1, size, self.bw, self.bh, &mut |bi, bj, a, b| {
            let (lo, hi) = self.blocks[bj * self.bw + bi];
            if !reaches(a, b, f64::from(lo).max(self.lo), f64::from(hi)) {
                return false;
            }
            dda(g, a, b, 1.0, self.w - 1, self.h - 1, &mut |i, j, ca, cb| {
                let c = self.cell(i, j);
                let lo = c.r00.min(c.r10).min(c.r01).min(c.r11).max(self.lo);
                let hi = c.r00.max(c.r10).max(c.r01).max(c.r11);
                reaches(ca, cb, lo, hi) && f(c)
            })
        });
    }

    /// The ray's crossings of a cell's two triangles above the water: `(t, triangle B)`.
    fn cell_hits(&self, g: &GridRay, c: &Cell, out: &mut impl FnMut(f64, bool)) {
        let (i, j) = (c.i as f64, c.j as f64);
        let (uo, vo) = (g.o.x - i, g.o.z - j);
        let eps = 1e-9;
        // Triangle A: y = r00 + (r10 − r00) u + (r01 − r00) v, for u + v ≤ 1.
        // Triangle B: y = r11 + (r01 − r11)(1 − u) + (r10 − r11)(1 − v), for u + v ≥ 1.
        for b in [false, true] {
            let (base, a, bb, u0, v0) = if b {
                (c.r11, c.r11 - c.r01, c.r11 - c.r10, uo - 1.0, vo - 1.0)
            } else {
                (c.r00, c.r10 - c.r00, c.r01 - c.r00, uo, vo)
            };
            // In both, y = base + a u' + bb v' with (u', v') from the triangle's right angle.
            let f0 = g.o.y - base - a * u0 - bb * v0;
            let f1 = g.d.y - a * g.d.x - bb * g.d.z;
            if f1 == 0.0 {
                continue;
            }
            let t = -f0 / f1;
            let (u, v) = (uo + t * g.d.x, vo + t * g.d.z);
            let inside = if b {
                u <= 1.0 + eps && v <= 1.0 + eps && u + v >= 1.0 - eps
            } else {
                u >= -eps && v >= -eps && u + v <= 1.0 + eps
            };
            if inside && g.o.y + t * g.d.y >= self.lo {
                out(t, b);
            }
        }
    }

    fn hit(&self, ray: &Ray, g: &GridRay, c: &Cell, t: f64, b: bool) -> LocalHit {
        let (wm, hm) = ((self.w - 1) as f64, (self.h - 1) as f64);
        let normal = if b {
            DVec3::new(wm * (c.r01 - c.r11), UNITS, hm * (c.r10 - c.r11))
        } else {
            DVec3::new(wm * (c.r00 - c.r10), UNITS, hm * (c.r00 - c.r01))
        }
        .normalize();
        let p = ray.at(t);
        let part = ((c.j * (self.w - 1) + c.i) * 2 + b as usize) as u32;
        let mut hit = LocalHit::new(t, p, normal, DVec2::new(p.x, p.y), part);
        if self.normals.is_some() {
            let q = g.at(t);
            let (u, v) = (q.x - c.i as f64, q.z - c.j as f64);
            hit.shading = self.blend(c.i, c.j, u, v, &|n| n).unwrap_or(normal);
        }
        hit
    }

    /// A smooth field's normal at `(u, v)` in cell `(i, j)`: its corners' normals, each taken
    /// across by `to` and made unit there, blended bilinearly.
    fn blend(
        &self,
        i: usize,
        j: usize,
        u: f64,
        v: f64,
        to: &dyn Fn(DVec3) -> DVec3,
    ) -> Option<DVec3> {
        let normals = self.normals.as_ref()?;
        let (wm, hm) = ((self.w - 1) as f64, (self.h - 1) as f64);
        let (u, v) = (u.clamp(0.0, 1.0), v.clamp(0.0, 1.0));
        let corner = |i: usize, j: usize| {
            let n = normals[j * self.w + i];
            // Grid units to the field's own: the normal scales by the grid's size.
            let n = DVec3::new(
                f64::from(n[0]) * wm,
                f64::from(n[1]) * UNITS,
                f64::from(n[2]) * hm,
            );
            to(n).normalize_or(DVec3::Y)
        };
        let n = (1.0 - v) * ((1.0 - u) * corner(i, j) + u * corner(i + 1, j))
            + v * ((1.0 - u) * corner(i, j + 1) + u * corner(i + 1, j + 1));
        n.try_normalize()
    }

    /// How far `p` is from the surface, in height (for tests of the intersection).
    pub fn residual(&self, p: DVec3) -> f64 {
        let (wm, hm) = ((self.w - 1) as f64, (self.h - 1) as f64);
        let (x, z) = (p.x * wm, p.z * hm);
        let i = (x.floor().max(0.0) as usize).min(self.w - 2);
        let j = (z.floor().max(0.0) as usize).min(self.h - 2);
        let c = self.cell(i, j);
        ((p.y * UNITS - surface(&c, x - i as f64, z - j as f64)) / UNITS).abs()
    }
}

/// The surface's height over a cell at `(u, v)` in it.
fn surface(c: &Cell, u: f64, v: f64) -> f64 {
    if u + v <= 1.0 {
        c.r00 + (c.r10 - c.r00) * u + (c.r01 - c.r00) * v
    } else {
        c.r11 + (c.r01 - c.r11) * (1.0 - u) + (c.r10 - c.r11) * (1.0 - v)
    }
}

/// Walks the `nx × nz` squares of side `size` (from the origin of x and z) that the ray crosses
/// between `t0` and `t1`, in its order, calling `f(ix, iz, entry, exit)`; stops when `f` says
/// so, and says whether it did.
fn dda(
    g: &GridRay,
    t0: f64,
    t1: f64,
    size: f64,
    nx: usize,
    nz: usize,
    f: &mut impl FnMut(usize, usize, f64, f64) -> bool,
) -> bool {
    if t0 > t1 {
        return false;
    }
    let p = g.at(t0);
    let start = |v: f64, n: usize| ((v / size).floor().max(0.0) as usize).min(n - 1);
    let (mut ix, mut iz) = (start(p.x, nx), start(p.z, nz));
    // The t at which the ray leaves square `i` along an axis.
    let exit = |i: usize, o: f64, d: f64, inv: f64| {
        if d > 0.0 {
            ((i + 1) as f64 * size - o) * inv
        } else if d < 0.0 {
            (i as f64 * size - o) * inv
        } else {
            f64::INFINITY
        }
    };
    let mut t = t0;
    loop {
        let tx = exit(ix, g.o.x, g.d.x, g.inv.x);
        let tz = exit(iz, g.o.z, g.d.z, g.inv.z);
        let next = tx.min(tz).min(t1);
        if f(ix, iz, t, next) {
            return true;
        }
        if next >= t1 {
            return false;
        }
        let stepped = if tx <= tz {
            step(&mut ix, g.d.x, nx)
        } else {
            step(&mut iz, g.d.z, nz)
        };
        if !stepped {
            return false;
        }
        t = next;
    }
}

/// Moves square index `i` one along a ray of direction `d` on its axis; false where that
/// leaves the `n` squares.
fn step(i: &mut usize, d: f64, n: usize) -> bool {
    if d > 0.0 {
        *i += 1;
        *i < n
    } else if *i == 0 {
        false
    } else {
        *i -= 1;
        true
    }
}

impl Primitive for HeightField {
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let (ta, tb) = self
            .aabb
            .ray_range(ray.origin, ray.dir.recip(), tmin, tmax)?;
        let g = self.grid_ray(ray);
        let mut best: Option<(f64, Cell, bool)> = None;
        self.walk(&g, ta, tb, &mut |c| {
            self.cell_hits(&g, &c, &mut |t, b| {
                if t > tmin && t < tmax && best.is_none_or(|(bt, ..)| t < bt) {
                    best = Some((t, c, b));
                }
            });
            // The cells come in the ray's order: the first with a hit has the nearest.
            best.is_some()
        });
        best.map(|(t, c, b)| self.hit(ray, &g, &c, t, b))
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        let inf = f64::INFINITY;
        let Some((ta, tb)) = self.aabb.ray_range(ray.origin, ray.dir.recip(), -inf, inf) else {
            return;
        };
        let g = self.grid_ray(ray);
        self.walk(&g, ta, tb, &mut |c| {
            self.cell_hits(&g, &c, &mut |t, b| f(self.hit(ray, &g, &c, t, b)));
            false
        });
    }

    /// Below the surface (or the water) over the unit square, however deep, as POV-Ray has it.
    fn inside(&self, p: DVec3) -> bool {
        let (wm, hm) = ((self.w - 1) as f64, (self.h - 1) as f64);
        let (x, y, z) = (p.x * wm, p.y * UNITS, p.z * hm);
        if !(0.0..wm).contains(&x) || !(0.0..hm).contains(&z) || y >= self.hi {
            return false;
        }
        if y < self.lo {
            return true;
        }
        let (i, j) = (x as usize, z as usize);
        let mut c = self.cell(i, j);
        for r in [&mut c.r00, &mut c.r10, &mut c.r01, &mut c.r11] {
            *r = r.max(self.lo);
        }
        y < surface(&c, x - i as f64, z - j as f64)
    }

    fn bounds(&self) -> Aabb {
        self.aabb
    }

    fn solid_bounds(&self) -> Aabb {
        let mut b = self.aabb;
        b.min.y = f64::NEG_INFINITY;
        b
    }

    /// POV-Ray blends a smooth field's corner normals where it shades, each made unit there:
    /// under a scale that is not the same each way, that is not the blend in the field's own
    /// space.
    fn shading_in(&self, hit: &LocalHit, to: &dyn Fn(DVec3) -> DVec3) -> Option<DVec3> {
        let cell = hit.part as usize / 2;
        let (i, j) = (cell % (self.w - 1), cell / (self.w - 1));
        let (u, v) = (
            hit.point.x * (self.w - 1) as f64 - i as f64,
            hit.point.z * (self.h - 1) as f64 - j as f64,
        );
        self.blend(i, j, u, v, to)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3 × 3 field: a peak in the middle, its heights in sixteenths of the full height.
    fn peak(smooth: bool) -> HeightField {
        let s = 4096;
        let heights = vec![0, s, 0, s, 4 * s, s, 0, s, 0];
        HeightField::new(3, 3, heights, 0.0, smooth).unwrap()
    }

    #[test]
    fn a_ray_down_meets_the_grid_heights_and_the_diagonal_split() {
        let f = peak(false);
        let down = |x: f64, z: f64| {
            f.intersect(&Ray::new(DVec3::new(x, 2.0, z), -DVec3::Y), 0.0, 1e9)
                .map(|h| 2.0 - h.t)
        };
        let top = down(0.5, 0.5).unwrap();
        assert!((top - 0.25).abs() < 1e-9, "{top}");
        // The cell from (0, 0) to (0.5, 0.5): cut from (0.5, 0) to (0, 0.5), so its centre is on
        // the diagonal between heights 1/16 and 1/16.
        let mid = down(0.25, 0.25).unwrap();
        assert!((mid - 0.0625).abs() < 1e-9, "{mid}");
        // Outside the square: nothing.
        assert!(down(1.2, 0.5).is_none());
    }

    #[test]
    fn inside_is_below_the_surface_however_deep_and_rays_from_the_side_pass_under() {
        let f = peak(false);
        assert!(f.inside(DVec3::new(0.5, 0.2, 0.5)));
        assert!(!f.inside(DVec3::new(0.5, 0.3, 0.5)));
        assert!(f.inside(DVec3::new(0.5, -10.0, 0.5)));
        assert!(!f.inside(DVec3::new(1.5, -1.0, 0.5)));
        // Below the lowest point no triangle is met: there are no walls.
        let r = Ray::new(DVec3::new(-1.0, -0.01, 0.5), DVec3::X);
        assert!(f.intersect(&r, 0.0, 1e9).is_none());
        // A level ray through the peak crosses four faces.
        let r = Ray::new(DVec3::new(-1.0, 0.1, 0.5), DVec3::X);
        assert_eq!(f.crossings(&r).len(), 2);
    }

    #[test]
    fn water_cuts_the_surface_below_it() {
        let s = 4096;
        let f = HeightField::new(3, 3, vec![0, s, 0, s, 4 * s, s, 0, s, 0], 0.125, false).unwrap();
        let down = |x: f64, z: f64| {
            f.intersect(&Ray::new(DVec3::new(x, 2.0, z), -DVec3::Y), 0.0, 1e9)
                .is_some()
        };
        assert!(down(0.5, 0.5));
        assert!(!down(0.05, 0.05));
    }

    #[test]
    fn smooth_normals_lean_with_the_slope_and_are_up_on_a_flat() {
        let f = peak(true);
        let h = f
            .intersect(&Ray::new(DVec3::new(0.3, 2.0, 0.5), -DVec3::Y), 0.0, 1e9)
            .unwrap();
        assert!(h.shading.x < 0.0 && h.shading.y > 0.0, "{:?}", h.shading);
        let flat = HeightField::new(2, 2, vec![100; 4], 0.0, true).unwrap();
        let h = flat
            .intersect(&Ray::new(DVec3::new(0.3, 2.0, 0.6), -DVec3::Y), 0.0, 1e9)
            .unwrap();
        assert!((h.shading - DVec3::Y).length() < 1e-9);
    }
}
