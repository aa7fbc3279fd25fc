//! The disc: `disc { centre, normal, radius [, hole radius] }`, infinitely thin.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray, any_perpendicular};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    pub centre: DVec3,
    /// Unit.
    pub normal: DVec3,
    pub radius: f64,
    pub hole: f64,
}

impl Disc {
    pub fn new(centre: DVec3, normal: DVec3, radius: f64, hole: f64) -> Option<Disc> {
        let l = normal.length();
        (l > 0.0 && l.is_finite()).then(|| Disc {
            centre,
            normal: normal / l,
            radius,
            hole,
        })
    }
}

impl Primitive for Disc {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        let denom = self.normal.dot(ray.dir);
        if denom == 0.0 {
            return out;
        }
        let t = (self.centre - ray.origin).dot(self.normal) / denom;
        let p = ray.at(t);
        let off = (p - self.centre) - self.normal * (p - self.centre).dot(self.normal);
        let d2 = off.length_squared();
        if d2 <= self.radius * self.radius && d2 >= self.hole * self.hole {
            let e1 = any_perpendicular(self.normal);
            let e2 = self.normal.cross(e1);
            let uv = DVec2::new(off.dot(e1), off.dot(e2));
            out.push(LocalHit::new(t, self.centre + off, self.normal, uv, 0));
        }
        out
    }

    /// POV-Ray treats a disc's inside as the half-space behind its normal, like a plane's, the
    /// disc's own plane excluded; the hole does not count.
    fn inside(&self, p: DVec3) -> bool {
        (p - self.centre).dot(self.normal) < 0.0
    }

    fn bounds(&self) -> Aabb {
        let ext = (DVec3::ONE - self.normal * self.normal)
            .max(DVec3::ZERO)
            .sqrt()
            * self.radius.abs();
        Aabb::new(self.centre - ext, self.centre + ext)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_inside_the_ring_only() {
        let d = Disc::new(DVec3::ZERO, DVec3::Y, 2.0, 1.0).unwrap();
        let down = |x: f64| Ray::new(DVec3::new(x, 3.0, 0.0), -DVec3::Y);
        assert_eq!(d.crossings(&down(1.5)).len(), 1);
        assert_eq!(d.crossings(&down(0.5)).len(), 0);
        assert_eq!(d.crossings(&down(2.5)).len(), 0);
        assert!((d.crossings(&down(1.5)).get(0).t - 3.0).abs() < 1e-15);
    }

    #[test]
    fn parallel_ray_misses() {
        let d = Disc::new(DVec3::ZERO, DVec3::Y, 2.0, 0.0).unwrap();
        assert_eq!(
            d.crossings(&Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X))
                .len(),
            0
        );
    }

    #[test]
    fn the_inside_is_the_half_space_behind_the_normal() {
        let d = Disc::new(DVec3::ZERO, DVec3::Y, 1.0, 0.0).unwrap();
        assert!(d.inside(DVec3::new(5.0, -0.1, 0.0)));
        assert!(!d.inside(DVec3::new(0.0, 0.0, 0.0)));
        assert!(!d.inside(DVec3::new(0.0, 0.1, 0.0)));
    }
}
