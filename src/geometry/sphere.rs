//! The sphere: `sphere { centre, radius }`.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    pub centre: DVec3,
    pub radius: f64,
}

impl Sphere {
    pub fn new(centre: DVec3, radius: f64) -> Sphere {
        Sphere { centre, radius }
    }

    /// Both crossings of the ray (unit direction) with the sphere, nearest first.
    ///
    /// The discriminant is formed from the ray's closest approach to the centre rather than from
    /// b^2 - 4ac (Haines et al., "Precision Improvements for Ray/Sphere Intersection", Ray Tracing
    /// Gems, 2019): a small sphere far from the ray origin keeps its digits.
    pub fn roots(&self, ray: &Ray) -> Option<(f64, f64)> {
        let f = ray.origin - self.centre;
        let b = f.dot(ray.dir);
        let r2 = self.radius * self.radius;
        let closest = f - ray.dir * b;
        let disc = r2 - closest.length_squared();
        if disc < 0.0 {
            return None;
        }
        let c = f.length_squared() - r2;
        let q = -b - b.signum() * disc.sqrt();
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (c / q, q) };
        Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
    }

    pub fn hit_at(&self, ray: &Ray, t: f64) -> LocalHit {
        let raw = ray.at(t) - self.centre;
        let len = raw.length();
        // Re-project onto the surface: the point is then exact to a few ulps of its magnitude.
        let normal = if len > 0.0 { raw / len } else { DVec3::Y };
        LocalHit::new(
            t,
            self.centre + normal * self.radius,
            normal,
            DVec2::ZERO,
            0,
        )
    }

    /// POV-Ray's uv on a sphere, from the direction `n` out of its centre: u around the y axis
    /// from +x toward +z, v from the -y pole (0) to the +y pole (1).
    pub fn uv(&self, n: DVec3) -> DVec2 {
        let phi = n.z.atan2(n.x);
        let u = (phi / std::f64::consts::TAU).rem_euclid(1.0);
        let v = 0.5 + n.y.clamp(-1.0, 1.0).asin() / std::f64::consts::PI;
        DVec2::new(u, v)
    }
}

impl Primitive for Sphere {
    fn inside(&self, p: DVec3) -> bool {
        self.inside_as(p, false)
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let (t0, t1) = self.roots(ray)?;
        let t = if t0 > tmin { t0 } else { t1 };
        (t > tmin && t < tmax).then(|| self.hit_at(ray, t))
    }

    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        if let Some((t0, t1)) = self.roots(ray) {
            out.push(self.hit_at(ray, t0));
            out.push(self.hit_at(ray, t1));
        }
        out
    }

    /// Strictly inside (or, inverted, strictly outside): the surface belongs to neither.
    fn inside_as(&self, p: DVec3, inverse: bool) -> bool {
        let d2 = (p - self.centre).length_squared();
        let r2 = self.radius * self.radius;
        if inverse { d2 > r2 } else { d2 < r2 }
    }

    fn bounds(&self) -> Aabb {
        let r = DVec3::splat(self.radius.abs());
        Aabb::new(self.centre - r, self.centre + r)
    }

    fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
        Some(self.uv(h.normal))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(o: DVec3, d: DVec3) -> Ray {
        Ray::new(o, d.normalize())
    }

    #[test]
    fn hit_distance_and_normal_from_outside() {
        let s = Sphere::new(DVec3::new(0.0, 0.0, 5.0), 1.0);
        let h = s
            .intersect(&ray(DVec3::ZERO, DVec3::Z), 0.0, f64::INFINITY)
            .unwrap();
        assert!((h.t - 4.0).abs() < 1e-12);
        assert!((h.normal - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-12);
    }

    #[test]
    fn ray_from_inside_hits_the_far_side() {
        let s = Sphere::new(DVec3::ZERO, 2.0);
        let h = s
            .intersect(&ray(DVec3::ZERO, DVec3::X), 0.0, f64::INFINITY)
            .unwrap();
        assert!((h.t - 2.0).abs() < 1e-12);
        // The geometric normal points outward even when the ray leaves.
        assert!((h.normal - DVec3::X).length() < 1e-12);
    }

    #[test]
    fn tangent_ray_touches_once_and_a_near_miss_misses() {
        let s = Sphere::new(DVec3::ZERO, 1.0);
        let h = s
            .intersect(
                &ray(DVec3::new(-5.0, 1.0, 0.0), DVec3::X),
                0.0,
                f64::INFINITY,
            )
            .unwrap();
        assert!((h.t - 5.0).abs() < 1e-6);
        assert!(
            s.intersect(
                &ray(DVec3::new(-5.0, 1.0 + 1e-9, 0.0), DVec3::X),
                0.0,
                f64::INFINITY
            )
            .is_none()
        );
    }

    #[test]
    fn small_sphere_far_away_keeps_precision() {
        let s = Sphere::new(DVec3::new(0.0, 0.0, 1e6), 1e-3);
        let h = s
            .intersect(&ray(DVec3::ZERO, DVec3::Z), 0.0, f64::INFINITY)
            .unwrap();
        assert!((h.t - (1e6 - 1e-3)).abs() < 1e-9, "{}", h.t);
        // On the surface to a few ulps of the point's magnitude (an ulp of 1e6 is 1.2e-10).
        assert!(((h.point - s.centre).length() - 1e-3).abs() < 5e-10);
    }

    #[test]
    fn behind_the_origin_is_no_hit() {
        let s = Sphere::new(DVec3::new(0.0, 0.0, -5.0), 1.0);
        assert!(
            s.intersect(&ray(DVec3::ZERO, DVec3::Z), 0.0, f64::INFINITY)
                .is_none()
        );
    }

    #[test]
    fn the_surface_is_outside_the_sphere_and_its_inverse() {
        let s = Sphere::new(DVec3::ZERO, 1.0);
        let on = DVec3::new(1.0, 0.0, 0.0);
        assert!(!s.inside_as(on, false));
        assert!(!s.inside_as(on, true));
        assert!(s.inside_as(DVec3::new(0.5, 0.0, 0.0), false));
        assert!(s.inside_as(DVec3::new(1.5, 0.0, 0.0), true));
    }

    #[test]
    fn ray_along_a_diameter_hits_both_poles() {
        let s = Sphere::new(DVec3::ZERO, 1.0);
        let (t0, t1) = s.roots(&ray(DVec3::new(0.0, -3.0, 0.0), DVec3::Y)).unwrap();
        assert!((t0 - 2.0).abs() < 1e-15 && (t1 - 4.0).abs() < 1e-15);
    }

    #[test]
    fn uv_runs_from_x_toward_z_and_from_the_south_pole() {
        let s = Sphere::new(DVec3::new(5.0, 1.0, 0.0), 2.0);
        let uv = |dir: DVec3| {
            let o = s.centre + dir * 10.0;
            let h = s.intersect(&ray(o, -dir), 0.0, f64::INFINITY).unwrap();
            s.uv(h.normal)
        };
        let close = |a: DVec2, b: DVec2| (a - b).length() < 1e-12;
        assert!(close(uv(DVec3::X), DVec2::new(0.0, 0.5)));
        assert!(close(uv(DVec3::Z), DVec2::new(0.25, 0.5)));
        assert!(close(uv(-DVec3::X), DVec2::new(0.5, 0.5)));
        assert!(close(uv(-DVec3::Z), DVec2::new(0.75, 0.5)));
        assert!((uv(DVec3::Y).y - 1.0).abs() < 1e-12);
        assert!(uv(-DVec3::Y).y.abs() < 1e-12);
    }
}
