//! The torus: `torus { major, minor }`, around the y axis in the x-z plane.
//!
//! The ray's quartic is solved after moving the ray's origin to where it enters the torus's
//! bounding sphere, so the coefficients stay well conditioned however far away the ray starts;
//! the roots are isolated by the derivative's roots (`poly::roots_in`), so none is missed, and a
//! grazing ray's double root is found where the quartic touches zero.

use glam::{DVec2, DVec3};

use super::poly::roots_in;
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torus {
    pub major: f64,
    pub minor: f64,
}

impl Torus {
    pub fn new(major: f64, minor: f64) -> Torus {
        Torus {
            major: major.abs(),
            minor: minor.abs(),
        }
    }

    /// POV-Ray's uv at surface point `p` with normal `n`: u around the y axis from -x toward
    /// +z, v around the tube, 0.5 on the outer equator and 0.75 on top.
    pub fn uv(&self, p: DVec3, n: DVec3) -> DVec2 {
        // From the point of the ring the tube is around, not the surface point: on a spindle
        // torus (minor > major) the surface point's side of the y axis can differ.
        let c = p - n * self.minor;
        let u = (c.z.atan2(-c.x) / std::f64::consts::TAU).rem_euclid(1.0);
        let ring = DVec3::new(c.x, 0.0, c.z);
        let rl = ring.length();
        let out = if rl > 0.0 { ring / rl } else { DVec3::X };
        let v = (n.y.atan2(n.dot(out)) / std::f64::consts::TAU + 0.5).rem_euclid(1.0);
        DVec2::new(u, v)
    }
}

impl Primitive for Torus {
    fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
        Some(self.uv(h.point, h.normal))
    }

    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        let (big, small) = (self.major, self.minor);
        // Clip to the bounding sphere first.
        let bound = big + small;
        let g = ray.origin.dot(ray.dir);
        let closest = ray.origin - ray.dir * g;
        let disc = bound * bound - closest.length_squared();
        if disc < 0.0 {
            return out;
        }
        let h = disc.sqrt();
        let (t_in, t_out) = (-g - h, -g + h);
        // Solve in a parameter s = t - shift from a point near the torus.
        let shift = t_in;
        let o = ray.origin + ray.dir * shift;
        let d = ray.dir;
        let g = o.dot(d);
        let e = o.dot(o) + big * big - small * small;
        let a = d.x * d.x + d.z * d.z;
        let b = 2.0 * (o.x * d.x + o.z * d.z);
        let c = o.x * o.x + o.z * o.z;
        let r2 = 4.0 * big * big;
        let coeffs = [
            e * e - r2 * c,
            4.0 * g * e - r2 * b,
            4.0 * g * g + 2.0 * e - r2 * a,
            4.0 * g,
            1.0,
        ];
        let mut roots = Vec::with_capacity(4);
        // A little beyond the sphere on both sides, so roots on it are not lost to rounding.
        let pad = 1e-9 * bound.max(1e-300);
        roots_in(&coeffs, -pad, t_out - t_in + pad, &mut roots);
        for s in roots {
            let t = s + shift;
            let p = ray.at(t);
            // Snap onto the surface: the nearest point of the tube around the ring, about the
            // ring's point on the near side of the axis, or (on a spindle torus's inner sheet,
            // minor > major) the far one.
            let ring = DVec3::new(p.x, 0.0, p.z);
            let rl = ring.length();
            let near = if rl > 0.0 {
                ring * (big / rl)
            } else {
                DVec3::new(big, 0.0, 0.0)
            };
            let off_by = |c: DVec3| ((p - c).length() - small).abs();
            let centre = if off_by(-near) < off_by(near) {
                -near
            } else {
                near
            };
            let off = p - centre;
            let ol = off.length();
            let normal = if ol > 0.0 { off / ol } else { DVec3::Y };
            let point = centre + normal * small;
            out.push(LocalHit::new(t, point, normal, DVec2::ZERO, 0));
        }
        out
    }

    /// The surface counts as inside (POV-Ray's rule), to within rounding.
    fn inside(&self, p: DVec3) -> bool {
        let q = (p.x * p.x + p.z * p.z).sqrt() - self.major;
        let r = self.minor * (1.0 + 1e-12);
        q * q + p.y * p.y <= r * r
    }

    fn bounds(&self) -> Aabb {
        let r = self.major + self.minor;
        Aabb::new(
            DVec3::new(-r, -self.minor, -r),
            DVec3::new(r, self.minor, r),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(o: DVec3, d: DVec3) -> Ray {
        Ray::new(o, d.normalize())
    }

    #[test]
    fn four_crossings_through_the_middle() {
        let t = Torus::new(2.0, 0.5);
        let c = t.crossings(&ray(DVec3::new(-5.0, 0.0, 0.0), DVec3::X));
        let ts: Vec<f64> = (0..c.len()).map(|i| c.get(i).t).collect();
        assert_eq!(ts.len(), 4, "{ts:?}");
        for (a, b) in ts.iter().zip([2.5, 3.5, 6.5, 7.5]) {
            assert!((a - b).abs() < 1e-9, "{ts:?}");
        }
        assert!((c.get(0).normal - -DVec3::X).length() < 1e-9);
        assert!((c.get(1).normal - DVec3::X).length() < 1e-9);
    }

    #[test]
    fn ray_along_the_axis_of_symmetry_misses_through_the_hole() {
        let t = Torus::new(2.0, 0.5);
        assert_eq!(
            t.crossings(&ray(DVec3::new(0.0, 5.0, 0.0), -DVec3::Y))
                .len(),
            0
        );
    }

    #[test]
    fn seen_edge_on_from_far_away() {
        let t = Torus::new(1.0, 0.25);
        let c = t.crossings(&ray(DVec3::new(-1e6, 0.1, 0.0), DVec3::X));
        assert_eq!(c.len(), 4);
        let want = 1e6 - (1.25f64 * 1.25 - 0.0).sqrt().min(1.25);
        let first = c.get(0).t;
        // The outer surface at height 0.1: x = -(1 + sqrt(0.25^2 - 0.1^2)).
        let x = 1.0 + (0.0625f64 - 0.01).sqrt();
        assert!((first - (1e6 - x)).abs() < 1e-6, "{first} vs {}", 1e6 - x);
        let _ = want;
    }

    #[test]
    fn grazing_the_top_of_the_tube_is_a_hit() {
        let t = Torus::new(2.0, 0.5);
        // Along the top of the tube at x = 2: touches at y = 0.5.
        let c = t.crossings(&ray(DVec3::new(2.0, 0.5, -5.0), DVec3::Z));
        assert!(!c.is_empty(), "missed the tangent");
        assert!((c.get(0).point.y - 0.5).abs() < 1e-6);
        // A hair above misses.
        let c = t.crossings(&ray(DVec3::new(2.0, 0.5 + 1e-6, -5.0), DVec3::Z));
        assert_eq!(c.len(), 0);
    }

    #[test]
    fn from_inside_the_tube() {
        let t = Torus::new(2.0, 0.5);
        assert!(t.inside(DVec3::new(2.0, 0.0, 0.0)));
        let c = t.crossings(&ray(DVec3::new(2.0, 0.0, 0.0), DVec3::Y));
        let first = (0..c.len()).map(|i| c.get(i).t).find(|&t| t > 0.0).unwrap();
        assert!((first - 0.5).abs() < 1e-9);
        assert!(!t.inside(DVec3::ZERO));
    }

    #[test]
    fn the_surface_counts_as_inside() {
        let t = Torus::new(2.0, 0.5);
        assert!(t.inside(DVec3::new(2.5, 0.0, 0.0)));
        assert!(t.inside(DVec3::new(2.0, 0.5, 0.0)));
        assert!(!t.inside(DVec3::new(2.6, 0.0, 0.0)));
    }

    #[test]
    fn uv_starts_at_minus_x_and_runs_around_the_tube_from_the_inside() {
        let t = Torus::new(1.0, 0.25);
        let hit = |o: DVec3, d: DVec3| {
            let h = t.crossings(&ray(o, d)).nearest(0.0, f64::INFINITY).unwrap();
            t.uv(h.point, h.normal)
        };
        // The outer equator at -x: u 0, v 0.5; at +z: u 0.25.
        let uv = hit(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        assert!(uv.x.abs() < 1e-9 || (uv.x - 1.0).abs() < 1e-9, "{uv}");
        assert!((uv.y - 0.5).abs() < 1e-9, "{uv}");
        let uv = hit(DVec3::new(0.0, 0.0, 5.0), -DVec3::Z);
        assert!(
            (uv.x - 0.25).abs() < 1e-9 && (uv.y - 0.5).abs() < 1e-9,
            "{uv}"
        );
        // The top of the tube at +x: u 0.5, v 0.75.
        let uv = hit(DVec3::new(1.0, 5.0, 0.0), -DVec3::Y);
        assert!(
            (uv.x - 0.5).abs() < 1e-9 && (uv.y - 0.75).abs() < 1e-9,
            "{uv}"
        );
    }
}
