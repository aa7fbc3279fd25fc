//! Triangles: `triangle { a, b, c }` and `smooth_triangle { a, na, b, nb, c, nc }`, and the
//! watertight ray/triangle test meshes use too (Woop, Benthin and Wald, "Watertight Ray/Triangle
//! Intersection", JCGT 2013): the ray is sheared so it runs along an axis and the edge tests
//! become exact sign tests, so a ray through an edge or vertex shared by two triangles hits at
//! least one of them.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// The ray's shear, computed once per ray and reused for every triangle it meets.
#[derive(Clone, Copy, Debug)]
pub struct Shear {
    pub(super) kx: usize,
    pub(super) ky: usize,
    pub(super) kz: usize,
    pub(super) sx: f64,
    pub(super) sy: f64,
    pub(super) sz: f64,
}

impl Shear {
    pub fn new(dir: DVec3) -> Shear {
        let a = dir.abs();
        let kz = if a.x >= a.y && a.x >= a.z {
            0
        } else if a.y >= a.z {
            1
        } else {
            2
        };
        let mut kx = (kz + 1) % 3;
        let mut ky = (kx + 1) % 3;
        // Keep the winding: swap when the dominant component is negative.
        if dir[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        Shear {
            kx,
            ky,
            kz,
            sx: dir[kx] / dir[kz],
            sy: dir[ky] / dir[kz],
            sz: 1.0 / dir[kz],
        }
    }
}

/// The parameter and barycentric weights (of a, b, c) where the ray crosses triangle a b c,
/// within `(tmin, tmax)`; both windings count.
#[inline]
pub fn intersect(
    origin: DVec3,
    shear: &Shear,
    a: DVec3,
    b: DVec3,
    c: DVec3,
    tmin: f64,
    tmax: f64,
) -> Option<(f64, DVec3)> {
    let s = shear;
    // Arrays, not vectors: indexing an array by a run-time axis is one load, a vector's is a
    // branch on the axis.
    let (pa, pb, pc) = (
        (a - origin).to_array(),
        (b - origin).to_array(),
        (c - origin).to_array(),
    );
    let ax = pa[s.kx] - s.sx * pa[s.kz];
    let ay = pa[s.ky] - s.sy * pa[s.kz];
    let bx = pb[s.kx] - s.sx * pb[s.kz];
    let by = pb[s.ky] - s.sy * pb[s.kz];
    let cx = pc[s.kx] - s.sx * pc[s.kz];
    let cy = pc[s.ky] - s.sy * pc[s.kz];
    let u = cx * by - cy * bx;
    let v = ax * cy - ay * cx;
    let w = bx * ay - by * ax;
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let az = s.sz * pa[s.kz];
    let bz = s.sz * pb[s.kz];
    let cz = s.sz * pc[s.kz];
    let t = (u * az + v * bz + w * cz) / det;
    if !(t > tmin && t < tmax) {
        return None;
    }
    Some((t, DVec3::new(u, v, w) / det))
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    pub a: DVec3,
    pub b: DVec3,
    pub c: DVec3,
    /// Vertex normals of a smooth triangle.
    pub normals: Option<[DVec3; 3]>,
    /// Unit geometric normal, POV-Ray's `(c - a) x (b - a)`.
    pub normal: DVec3,
}

impl Triangle {
    /// `None` for a degenerate (zero-area) triangle. Vertex normals are normalised, as POV-Ray
    /// does before interpolating them.
    pub fn new(a: DVec3, b: DVec3, c: DVec3, normals: Option<[DVec3; 3]>) -> Option<Triangle> {
        let n = (c - a).cross(b - a);
        let l = n.length();
        let normals = normals.map(|ns| ns.map(|v| v.normalize_or(DVec3::X)));
        (l > 0.0 && l.is_finite()).then(|| Triangle {
            a,
            b,
            c,
            normals,
            normal: n / l,
        })
    }

    /// POV-Ray draws a lone smooth triangle only if its vertex normals all lie strictly on one
    /// side of the triangle.
    pub fn normals_consistent(&self) -> bool {
        match self.normals {
            None => true,
            Some(ns) => {
                let d = ns.map(|v| v.dot(self.normal));
                d.iter().all(|&x| x > 0.0) || d.iter().all(|&x| x < 0.0)
            }
        }
    }
}

impl Primitive for Triangle {
    /// Flat: no inside, inverted or not.
    fn inside(&self, _: DVec3) -> bool {
        false
    }

    fn inside_as(&self, _: DVec3, _: bool) -> bool {
        false
    }

    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        let shear = Shear::new(ray.dir);
        if let Some((t, bary)) = intersect(
            ray.origin,
            &shear,
            self.a,
            self.b,
            self.c,
            f64::NEG_INFINITY,
            f64::INFINITY,
        ) {
            let point = self.a * bary.x + self.b * bary.y + self.c * bary.z;
            let mut h = LocalHit::new(t, point, self.normal, DVec2::new(bary.y, bary.z), 0);
            if let Some([na, nb, nc]) = self.normals {
                h.shading = smooth_normal(na, nb, nc, bary, self.normal);
            }
            out.push(h);
        }
        out
    }

    fn bounds(&self) -> Aabb {
        Aabb::from_points([self.a, self.b, self.c])
    }
}

/// The interpolated vertex normal (the geometric one `geo` where the interpolation vanishes).
pub fn smooth_normal(na: DVec3, nb: DVec3, nc: DVec3, bary: DVec3, geo: DVec3) -> DVec3 {
    let n = na * bary.x + nb * bary.y + nc * bary.z;
    let l = n.length();
    if l == 0.0 || !l.is_finite() {
        return geo;
    }
    n / l
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri() -> Triangle {
        Triangle::new(DVec3::ZERO, DVec3::X, DVec3::Y, None).unwrap()
    }

    #[test]
    fn hit_distance_normal_and_barycentrics() {
        let r = Ray::new(DVec3::new(0.25, 0.25, -2.0), DVec3::Z);
        let c = tri().crossings(&r);
        assert_eq!(c.len(), 1);
        let h = c.get(0);
        assert!((h.t - 2.0).abs() < 1e-15);
        // POV-Ray's winding: a, b, c counter-clockwise seen from +z has the normal -z.
        assert_eq!(h.normal, -DVec3::Z);
        assert!((h.uv - DVec2::new(0.25, 0.25)).length() < 1e-15);
    }

    #[test]
    fn both_sides_are_hit() {
        let r = Ray::new(DVec3::new(0.25, 0.25, 2.0), -DVec3::Z);
        assert_eq!(tri().crossings(&r).len(), 1);
    }

    #[test]
    fn a_ray_through_a_shared_edge_hits_one_of_the_two_triangles() {
        // Two triangles sharing the diagonal from (1,0) to (0,1).
        let a = Triangle::new(DVec3::ZERO, DVec3::X, DVec3::Y, None).unwrap();
        let b = Triangle::new(DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y, None).unwrap();
        let d = DVec3::new(0.01, 0.02, 1.0).normalize();
        for i in 0..=100 {
            let f = i as f64 / 100.0;
            // Aimed at a point of the shared edge (rounding lands it just beside, either way).
            let q = DVec3::new(f, 1.0 - f, 0.0);
            let r = Ray::new(q - d * (1.0 / d.z), d);
            let n = a.crossings(&r).len() + b.crossings(&r).len();
            assert!(n >= 1, "slipped through at {f}");
        }
    }

    #[test]
    fn parallel_and_degenerate_miss() {
        let r = Ray::new(DVec3::new(-1.0, 0.25, 0.0), DVec3::X);
        assert_eq!(tri().crossings(&r).len(), 0);
        assert!(Triangle::new(DVec3::ZERO, DVec3::X, DVec3::X * 2.0, None).is_none());
    }

    #[test]
    fn smooth_normals_interpolate() {
        let t = Triangle::new(
            DVec3::ZERO,
            DVec3::X,
            DVec3::Y,
            Some([DVec3::Z, DVec3::X, DVec3::Y]),
        )
        .unwrap();
        let r = Ray::new(DVec3::new(0.5, 0.0, -1.0), DVec3::Z);
        let h = t.crossings(&r).get(0);
        let want = (DVec3::Z * 0.5 + DVec3::X * 0.5).normalize();
        assert!((h.shading - want).length() < 1e-12);
        assert_eq!(h.normal, -DVec3::Z);
    }
}
