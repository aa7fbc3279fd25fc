//! Cylinders and cones: `cylinder { a, b, r [open] }`, `cone { a, ra, b, rb [open] }`. One shape:
//! a cylinder is a cone with equal radii. Capped at both ends unless `open`.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray, solve_quadratic};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cone {
    pub base: DVec3,
    pub base_radius: f64,
    pub cap: DVec3,
    pub cap_radius: f64,
    pub open: bool,
    axis: DVec3,
    length: f64,
}

impl Cone {
    /// `None` when the two ends coincide.
    pub fn new(
        base: DVec3,
        base_radius: f64,
        cap: DVec3,
        cap_radius: f64,
        open: bool,
    ) -> Option<Cone> {
        let d = cap - base;
        let length = d.length();
        (length > 0.0 && length.is_finite()).then(|| Cone {
            base,
            base_radius,
            cap,
            cap_radius,
            open,
            axis: d / length,
            length,
        })
    }

    pub fn cylinder(a: DVec3, b: DVec3, r: f64, open: bool) -> Option<Cone> {
        Cone::new(a, r, b, r, open)
    }

    /// The radius at distance `s` along the axis from the base.
    fn radius_at(&self, s: f64) -> f64 {
        self.base_radius + (self.cap_radius - self.base_radius) * (s / self.length)
    }

    /// Two unit vectors perpendicular to the axis.
    fn frame(&self) -> (DVec3, DVec3) {
        let e1 = crate::math::any_perpendicular(self.axis);
        (e1, self.axis.cross(e1))
    }
}

impl Primitive for Cone {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        let u = self.axis;
        let w = ray.origin - self.base;
        let ws = w.dot(u);
        let ds = ray.dir.dot(u);
        let wp = w - u * ws;
        let dp = ray.dir - u * ds;
        let k = (self.cap_radius - self.base_radius) / self.length;
        let q = self.base_radius + k * ws;
        // |wp + t dp|^2 = (q + k ds t)^2
        let a = dp.dot(dp) - k * k * ds * ds;
        let b = 2.0 * (wp.dot(dp) - q * k * ds);
        let c = wp.dot(wp) - q * q;
        if let Some((t0, t1)) = solve_quadratic(a, b, c) {
            for t in if t0 == t1 { vec![t0] } else { vec![t0, t1] } {
                let s = ws + t * ds;
                if !(0.0..=self.length).contains(&s) || self.radius_at(s) < 0.0 {
                    continue;
                }
                let radial = wp + dp * t;
                let rl = radial.length();
                if rl == 0.0 {
                    continue;
                }
                let e = radial / rl;
                let normal = (e - u * k).normalize();
                // Snap onto the surface at this height.
                let point = self.base + u * s + e * self.radius_at(s);
                let angle = (e.dot(self.frame().1)).atan2(e.dot(self.frame().0));
                let uv = DVec2::new(
                    (angle / std::f64::consts::TAU).rem_euclid(1.0),
                    s / self.length,
                );
                out.push(LocalHit::new(t, point, normal, uv, 0));
            }
        }
        if !self.open && ds != 0.0 {
            for (centre, radius, s, n, part) in [
                (self.base, self.base_radius, 0.0, -u, 1),
                (self.cap, self.cap_radius, self.length, u, 2),
            ] {
                let t = (s - ws) / ds;
                let p = ray.at(t);
                let off = (p - centre) - u * (p - centre).dot(u);
                if off.length_squared() <= radius * radius {
                    let point = centre + off;
                    let uv = DVec2::new(off.length() / radius.abs().max(f64::MIN_POSITIVE), s);
                    out.push(LocalHit::new(t, point, n, uv, part));
                }
            }
        }
        out.sort();
        out
    }

    /// POV-Ray's solid even when `open`: a closed one shrunk by 1e-10 of its size (the surface
    /// is outside), an open one grown by as much.
    fn inside(&self, p: DVec3) -> bool {
        let eps = if self.open { 1e-10 } else { -1e-10 };
        let w = p - self.base;
        let s = w.dot(self.axis) / self.length;
        if s < -eps || s > 1.0 + eps {
            return false;
        }
        let r = self.radius_at(s * self.length);
        let scale = self
            .base_radius
            .abs()
            .max(self.cap_radius.abs())
            .max(f64::MIN_POSITIVE);
        let radial = (w - self.axis * (s * self.length)).length() / scale;
        radial <= r / scale + eps
    }

    fn bounds(&self) -> Aabb {
        // Each end is a disc: its box is the centre plus the radius times sqrt(1 - axis^2).
        let ext = |r: f64| (DVec3::ONE - self.axis * self.axis).max(DVec3::ZERO).sqrt() * r.abs();
        let a = Aabb::new(
            self.base - ext(self.base_radius),
            self.base + ext(self.base_radius),
        );
        let b = Aabb::new(
            self.cap - ext(self.cap_radius),
            self.cap + ext(self.cap_radius),
        );
        a.union(b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(o: DVec3, d: DVec3) -> Ray {
        Ray::new(o, d.normalize())
    }

    #[test]
    fn cylinder_side_hit_and_normal() {
        let c = Cone::cylinder(DVec3::ZERO, DVec3::Y * 2.0, 1.0, false).unwrap();
        let h = c.crossings(&ray(DVec3::new(-5.0, 1.0, 0.0), DVec3::X));
        assert_eq!(h.len(), 2);
        assert!((h.get(0).t - 4.0).abs() < 1e-12);
        assert!((h.get(0).normal - -DVec3::X).length() < 1e-12);
        assert!((h.get(1).t - 6.0).abs() < 1e-12);
    }

    #[test]
    fn ray_along_the_axis_hits_both_caps() {
        let c = Cone::cylinder(DVec3::ZERO, DVec3::Y * 2.0, 1.0, false).unwrap();
        let h = c.crossings(&ray(DVec3::new(0.0, -3.0, 0.0), DVec3::Y));
        assert_eq!(h.len(), 2);
        assert!((h.get(0).t - 3.0).abs() < 1e-12);
        assert_eq!(h.get(0).normal, -DVec3::Y);
        assert!((h.get(1).t - 5.0).abs() < 1e-12);
        // Open: the axis ray passes straight through.
        let o = Cone::cylinder(DVec3::ZERO, DVec3::Y * 2.0, 1.0, true).unwrap();
        assert_eq!(
            o.crossings(&ray(DVec3::new(0.0, -3.0, 0.0), DVec3::Y))
                .len(),
            0
        );
    }

    #[test]
    fn ray_from_inside_a_cylinder() {
        let c = Cone::cylinder(DVec3::ZERO, DVec3::Z * 4.0, 2.0, false).unwrap();
        let h = c.crossings(&ray(DVec3::new(0.0, 0.0, 1.0), DVec3::X));
        let ts: Vec<f64> = (0..h.len()).map(|i| h.get(i).t).collect();
        assert!(ts.iter().any(|&t| (t - 2.0).abs() < 1e-12), "{ts:?}");
        assert!(c.inside(DVec3::new(0.0, 0.0, 1.0)));
    }

    #[test]
    fn cone_side_has_the_slanted_normal() {
        // Base radius 1 at y = 0, apex at y = 1: the side is at 45 degrees.
        let c = Cone::new(DVec3::ZERO, 1.0, DVec3::Y, 0.0, false).unwrap();
        let h = c.crossings(&ray(DVec3::new(-5.0, 0.5, 0.0), DVec3::X));
        let first = h.get(0);
        assert!((first.t - 4.5).abs() < 1e-12, "{}", first.t);
        let want = DVec3::new(-1.0, 1.0, 0.0).normalize();
        assert!((first.normal - want).length() < 1e-12);
        assert!(c.inside(DVec3::new(0.2, 0.5, 0.0)));
        assert!(!c.inside(DVec3::new(0.6, 0.5, 0.0)));
    }

    #[test]
    fn tangent_ray_to_a_cylinder() {
        let c = Cone::cylinder(DVec3::ZERO, DVec3::Y * 2.0, 1.0, true).unwrap();
        let h = c.crossings(&ray(DVec3::new(-5.0, 1.0, 1.0), DVec3::X));
        assert_eq!(h.len(), 1);
        assert!((h.get(0).t - 5.0).abs() < 1e-6);
    }

    #[test]
    fn bounds_of_a_tilted_cylinder_hold_it() {
        let c = Cone::cylinder(DVec3::ZERO, DVec3::new(1.0, 1.0, 0.0), 0.5, false).unwrap();
        let b = c.bounds();
        for p in [
            DVec3::ZERO,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 0.0, 0.5),
        ] {
            assert!(p.cmpge(b.min - 1e-12).all() && p.cmple(b.max + 1e-12).all());
        }
    }

    #[test]
    fn a_closed_cylinder_leaves_its_surface_outside_an_open_one_keeps_it() {
        let c = Cone::cylinder(DVec3::ZERO, DVec3::Y, 1.0, false).unwrap();
        assert!(!c.inside(DVec3::new(1.0, 0.5, 0.0)));
        assert!(!c.inside(DVec3::new(0.0, 1.0, 0.0)));
        assert!(c.inside(DVec3::new(0.999, 0.5, 0.0)));
        let o = Cone::cylinder(DVec3::ZERO, DVec3::Y, 1.0, true).unwrap();
        // Open, it is still solid: only the caps' surfaces are gone.
        assert!(o.inside(DVec3::new(1.0, 0.5, 0.0)));
        assert!(o.inside(DVec3::new(0.0, 0.5, 0.0)));
    }
}
