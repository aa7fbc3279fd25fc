//! The quadric: `quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }`, the surface
//! A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0; inside where the sum is
//! at most POV-Ray's tolerance (1e-6). Unbounded unless clipped or cut.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// POV-Ray's inside tolerance for a quadric.
const INSIDE_TOLERANCE: f64 = 1e-6;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quadric {
    /// A, B, C: the squares.
    pub square: DVec3,
    /// D, E, F: xy, xz, yz.
    pub mixed: DVec3,
    /// G, H, I: x, y, z.
    pub linear: DVec3,
    /// J.
    pub constant: f64,
}

impl Quadric {
    /// The sum at `p`.
    pub fn value(&self, p: DVec3) -> f64 {
        let (s, m) = (self.square, self.mixed);
        s.x * p.x * p.x
            + s.y * p.y * p.y
            + s.z * p.z * p.z
            + m.x * p.x * p.y
            + m.y * p.x * p.z
            + m.z * p.y * p.z
            + self.linear.dot(p)
            + self.constant
    }

    /// The sum's gradient at `p`: the outward normal, not normalised.
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let (s, m) = (self.square, self.mixed);
        DVec3::new(
            2.0 * s.x * p.x + m.x * p.y + m.y * p.z,
            2.0 * s.y * p.y + m.x * p.x + m.z * p.z,
            2.0 * s.z * p.z + m.y * p.x + m.z * p.y,
        ) + self.linear
    }

    /// The ray's parameters where the sum is 0: the roots of a t² + b t + c, taken the stable
    /// way (no cancellation between b and the root of the discriminant); one root where the
    /// quadratic term vanishes along the ray.
    fn roots(&self, ray: &Ray) -> Option<(f64, f64)> {
        let (s, m) = (self.square, self.mixed);
        let (o, d) = (ray.origin, ray.dir);
        let a = s.x * d.x * d.x
            + s.y * d.y * d.y
            + s.z * d.z * d.z
            + m.x * d.x * d.y
            + m.y * d.x * d.z
            + m.z * d.y * d.z;
        let b = 2.0 * (s.x * o.x * d.x + s.y * o.y * d.y + s.z * o.z * d.z)
            + m.x * (o.x * d.y + o.y * d.x)
            + m.y * (o.x * d.z + o.z * d.x)
            + m.z * (o.y * d.z + o.z * d.y)
            + self.linear.dot(d);
        let c = self.value(o);
        // No quadratic term along the ray, or one negligible where the linear root lies: the
        // ray meets a plane of the quadric once. (Judged at that root, not against a fixed
        // epsilon, so that the test holds at every scale.)
        let linear_root = if b != 0.0 { -c / b } else { f64::INFINITY };
        if a == 0.0 || (a * linear_root * linear_root).abs() <= 1e-12 * c.abs() {
            if b == 0.0 {
                return None;
            }
            let t = -c / b;
            return t.is_finite().then_some((t, t));
        }
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 || !disc.is_finite() {
            return None;
        }
        let q = -0.5 * (b + b.signum() * disc.sqrt());
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
        Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
    }

    fn hit_at(&self, ray: &Ray, t: f64) -> LocalHit {
        let point = ray.at(t);
        let normal = self.gradient(point).normalize_or(DVec3::X);
        LocalHit::new(t, point, normal, DVec2::ZERO, 0)
    }
}

impl Primitive for Quadric {
    /// Every crossing along the ray's line (one where the ray runs along a plane of it).
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        if let Some((t0, t1)) = self.roots(ray) {
            out.push(self.hit_at(ray, t0));
            if t1 != t0 {
                out.push(self.hit_at(ray, t1));
            }
        }
        out
    }

    fn inside(&self, p: DVec3) -> bool {
        self.value(p) <= INSIDE_TOLERANCE
    }

    /// POV-Ray's box for a quadric in normal form (no mixed terms): after completing the
    /// squares, an ellipsoid is bounded on every axis and a cylinder on the two axes across
    /// it; every other form (and any with mixed terms) is unbounded here. With the object's
    /// `clipped_by` boxes intersected in, this is what culls rays, as in POV-Ray: a quadric
    /// clipped by a height field shows nothing where the ray misses the field's box.
    fn bounds(&self) -> Aabb {
        let eps = 1e-10;
        let z = |v: f64| if v.abs() < eps { 0.0 } else { v };
        let (a, e, h) = (z(self.square.x), z(self.square.y), z(self.square.z));
        let (b, c, f) = (z(self.mixed.x), z(self.mixed.y), z(self.mixed.z));
        let (d, g, i) = (
            z(self.linear.x / 2.0),
            z(self.linear.y / 2.0),
            z(self.linear.z / 2.0),
        );
        let mut j = z(self.constant);
        if b != 0.0 || c != 0.0 || f != 0.0 {
            return Aabb::EVERYTHING;
        }
        // The centre: where a square term is missing its linear term stays (and then the
        // forms below, which need the linear terms gone, do not apply).
        let centre = |sq: f64, lin: f64| if sq != 0.0 { -lin / sq } else { 0.0 };
        let t = DVec3::new(centre(a, d), centre(e, g), centre(h, i));
        let rest = |sq: f64, lin: f64| if sq != 0.0 { 0.0 } else { lin };
        let (d, g, i) = (rest(a, d), rest(e, g), rest(h, i));
        if d != 0.0 || g != 0.0 || i != 0.0 {
            return Aabb::EVERYTHING;
        }
        j -= a * t.x * t.x + e * t.y * t.y + h * t.z * t.z;
        let (mut a, mut e, mut h) = (a, e, h);
        if a < 0.0 {
            (a, e, h, j) = (-a, -e, -h, -j);
        }
        if j >= 0.0 {
            return Aabb::EVERYTHING;
        }
        let half = |sq: f64| {
            if sq > 0.0 {
                (-j / sq).sqrt()
            } else {
                f64::INFINITY
            }
        };
        let positive = [a, e, h].iter().filter(|&&v| v > 0.0).count();
        let zero = [a, e, h].iter().filter(|&&v| v == 0.0).count();
        // An ellipsoid (all three positive) or a cylinder (two positive, one missing).
        if positive == 3 || (positive == 2 && zero == 1) {
            let r = DVec3::new(half(a), half(e), half(h));
            return Aabb::new(t - r, t + r);
        }
        Aabb::EVERYTHING
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x² + y² + z² - 1: the unit sphere.
    fn unit_sphere() -> Quadric {
        Quadric {
            square: DVec3::ONE,
            mixed: DVec3::ZERO,
            linear: DVec3::ZERO,
            constant: -1.0,
        }
    }

    #[test]
    fn the_unit_sphere_as_a_quadric() {
        let q = unit_sphere();
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let c = q.crossings(&r);
        let ts: Vec<f64> = c.iter().map(|h| h.t).collect();
        assert_eq!(ts.len(), 2);
        assert!(
            (ts[0] - 4.0).abs() < 1e-12 && (ts[1] - 6.0).abs() < 1e-12,
            "{ts:?}"
        );
        let first = c.iter().next().unwrap();
        assert!((first.normal - -DVec3::Z).length() < 1e-12);
        assert!(q.inside(DVec3::ZERO) && !q.inside(DVec3::new(0.0, 2.0, 0.0)));
    }

    #[test]
    fn spheres_at_1e_minus_4_and_1e5_and_a_plane_with_one_crossing() {
        for r in [1e-4, 1e5] {
            let q = Quadric {
                constant: -r * r,
                ..unit_sphere()
            };
            let ray = Ray::new(DVec3::new(0.0, 0.0, -5.0 * r), DVec3::Z);
            let c = q.crossings(&ray);
            let t = c.iter().map(|h| h.t).fold(f64::INFINITY, f64::min);
            assert!((t - 4.0 * r).abs() < 1e-12 * r, "{r}: {t}");
        }
        // y = 0 as a quadric: one crossing.
        let plane = Quadric {
            square: DVec3::ZERO,
            mixed: DVec3::ZERO,
            linear: DVec3::Y,
            constant: 0.0,
        };
        let ray = Ray::new(DVec3::new(0.0, 2.0, 0.0), -DVec3::Y);
        let c = plane.crossings(&ray);
        assert_eq!(c.iter().count(), 1);
        assert!((c.iter().next().unwrap().t - 2.0).abs() < 1e-12);
    }
}
