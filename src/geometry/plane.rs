//! The plane: `plane { normal, distance }`, an infinite half-space (inside is opposite the normal).

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray, any_perpendicular};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// Unit normal.
    pub normal: DVec3,
    /// The plane is `normal . p = distance`.
    pub distance: f64,
}

impl Plane {
    /// POV-Ray normalises the normal and keeps the distance as written: `plane { <0,2,0>, 1 }`
    /// is the plane y = 1.
    pub fn new(normal: DVec3, distance: f64) -> Option<Plane> {
        let len = normal.length();
        (len > 0.0 && len.is_finite()).then(|| Plane {
            normal: normal / len,
            distance,
        })
    }

    pub fn crossing(&self, ray: &Ray) -> Option<f64> {
        let denom = self.normal.dot(ray.dir);
        if denom == 0.0 {
            return None;
        }
        let t = (self.distance - self.normal.dot(ray.origin)) / denom;
        t.is_finite().then_some(t)
    }

    fn hit_at(&self, ray: &Ray, t: f64) -> LocalHit {
        let p = ray.at(t);
        // Snap onto the plane: removes the error of o + t d along the normal.
        let point = p - self.normal * (self.normal.dot(p) - self.distance);
        let e1 = any_perpendicular(self.normal);
        let e2 = self.normal.cross(e1);
        LocalHit::new(
            t,
            point,
            self.normal,
            DVec2::new(point.dot(e1), point.dot(e2)),
            0,
        )
    }
}

impl Primitive for Plane {
    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let t = self.crossing(ray)?;
        (t > tmin && t < tmax).then(|| self.hit_at(ray, t))
    }

    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        if let Some(t) = self.crossing(ray) {
            out.push(self.hit_at(ray, t));
        }
        out
    }

    /// The side opposite the normal, the plane itself included (within 1e-10, as POV-Ray).
    fn inside(&self, p: DVec3) -> bool {
        self.normal.dot(p) - self.distance < 1e-10
    }

    fn bounds(&self) -> Aabb {
        Aabb::EVERYTHING
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_is_kept_when_the_normal_is_not_unit() {
        let p = Plane::new(DVec3::new(0.0, 2.0, 0.0), 1.0).unwrap();
        assert!((p.distance - 1.0).abs() < 1e-15);
        assert_eq!(p.normal, DVec3::Y);
    }

    #[test]
    fn hit_from_above_and_below() {
        let p = Plane::new(DVec3::Y, 1.0).unwrap();
        let down = Ray::new(DVec3::new(0.0, 3.0, 0.0), -DVec3::Y);
        assert!((p.intersect(&down, 0.0, f64::INFINITY).unwrap().t - 2.0).abs() < 1e-15);
        let up = Ray::new(DVec3::new(0.0, -3.0, 0.0), DVec3::Y);
        assert!((p.intersect(&up, 0.0, f64::INFINITY).unwrap().t - 4.0).abs() < 1e-15);
    }

    #[test]
    fn ray_parallel_to_the_plane_misses() {
        let p = Plane::new(DVec3::Y, 0.0).unwrap();
        let r = Ray::new(DVec3::new(0.0, 1.0, 0.0), DVec3::X);
        assert!(p.intersect(&r, 0.0, f64::INFINITY).is_none());
        // Even when lying in the plane.
        let r = Ray::new(DVec3::ZERO, DVec3::X);
        assert!(p.intersect(&r, 0.0, f64::INFINITY).is_none());
    }

    #[test]
    fn zero_normal_is_refused() {
        assert!(Plane::new(DVec3::ZERO, 1.0).is_none());
    }

    #[test]
    fn inside_is_below_the_normal() {
        let p = Plane::new(DVec3::Y, 0.0).unwrap();
        assert!(p.inside(DVec3::new(0.0, -1.0, 0.0)));
        assert!(!p.inside(DVec3::new(0.0, 1.0, 0.0)));
    }
}
