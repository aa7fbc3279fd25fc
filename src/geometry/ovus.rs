//! The ovus: `ovus { bottom_radius, top_radius }`, an egg about the y axis, as POV-Ray 3.7 makes
//! it: a bottom sphere of radius `Rb` at the origin, a top sphere of radius `Rt` centred on the
//! bottom one's north pole `(0, Rb, 0)`, and between them a band of a spindle torus, the inner
//! sheet of a circle of radius `Rc` (twice the larger radius) turned about the axis, its centre
//! across the axis from the band, tangent to both spheres. The band's height and the circle's
//! centre follow from the tangency (`Ovus::new`).
//!
//! Each part shows only where it is the surface: the bottom sphere below the band, the top one
//! above it. POV-Ray tells the band's inner sheet from the torus's outer one by an absolute test
//! (within 1e-4 of the inner circle), which misreads ovuses a thousandth of a unit across; Prism
//! takes the sheet the point is nearer, which is the same at any size. POV-Ray makes an ovus
//! whose top radius is twice its bottom one or more a sphere (radius `Rt` at `(0, Rb, 0)`), with
//! a warning: so does the reader.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive, Torus};
use crate::math::{Aabb, Ray};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ovus {
    pub bottom: f64,
    pub top: f64,
    /// The band's circle: its radius, its centre's height, and how far across the axis it is.
    circle: f64,
    centre_y: f64,
    across: f64,
    /// The band's bottom and top heights.
    band: (f64, f64),
}

/// The parts a hit can be on.
const BOTTOM: u32 = 0;
const TOP: u32 = 1;
const BAND: u32 = 2;

impl Ovus {
    /// The ovus of these radii, both positive and the top less than twice the bottom (the
    /// reader makes the others a sphere, as POV-Ray does).
    pub fn new(bottom: f64, top: f64) -> Ovus {
        let (rb, rt) = (bottom, top);
        let (circle, centre_y, across, band) = if rb > rt {
            // The usual egg, pointed end up.
            let rc = 2.0 * rb;
            let v = 2.0 * rt - rb - rt * rt / (2.0 * rb);
            let h = (rb * rb - v * v).max(0.0).sqrt();
            (rc, v, h, (-v, rb + rt * (rb - v) / (2.0 * rb - rt)))
        } else {
            let rc = 2.0 * rt;
            let v = rb - 2.0 * rt + 3.0 * rt * rt / (2.0 * rb);
            let h = (rt * rt - (v - rb) * (v - rb)).max(0.0).sqrt();
            (rc, v, h, (-v * rb / (2.0 * rt - rb), 2.0 * rb - v))
        };
        Ovus {
            bottom: rb,
            top: rt,
            circle,
            centre_y,
            across,
            band,
        }
    }

    /// Which side of the band's circle `p` is on: its squared distance from the circle's centre
    /// less the radius squared (below zero inside).
    fn band_value(&self, p: DVec3) -> f64 {
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let dy = p.y - self.centre_y;
        (rho + self.across).powi(2) + dy * dy - self.circle * self.circle
    }

    /// The band's bottom and top heights.
    pub fn band(&self) -> (f64, f64) {
        self.band
    }

    /// How far `p` is from the band's circle, turned about the axis.
    pub fn band_distance(&self, p: DVec3) -> f64 {
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        (DVec2::new(rho + self.across, p.y - self.centre_y).length() - self.circle).abs()
    }

    fn on_inner_sheet(&self, p: DVec3) -> bool {
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let dy = p.y - self.centre_y;
        let r2 = self.circle * self.circle;
        let inner = ((rho + self.across).powi(2) + dy * dy - r2).abs();
        let outer = ((rho - self.across).powi(2) + dy * dy - r2).abs();
        inner <= outer
    }

    /// The sphere crossings of the ray with the sphere at height `cy` of radius `r`, kept where
    /// `keep` says the point belongs to the surface.
    fn sphere_hits(
        ray: &Ray,
        cy: f64,
        r: f64,
        part: u32,
        keep: impl Fn(f64) -> bool,
        out: &mut Crossings,
    ) {
        let c = DVec3::new(0.0, cy, 0.0);
        let f = ray.origin - c;
        let b = f.dot(ray.dir);
        let closest = f - ray.dir * b;
        let disc = r * r - closest.length_squared();
        if disc < 0.0 || r <= 0.0 {
            return;
        }
        let q = disc.sqrt();
        for t in [-b - q, -b + q] {
            let p = ray.at(t);
            if keep(p.y) {
                let n = (p - c) / r;
                // On the surface to a few ulps: projected back onto the sphere.
                let p = c + n * r;
                out.push(LocalHit::new(t, p, n, DVec2::ZERO, part));
            }
        }
    }

    /// POV-Ray's uv: a spherical projection about `(0, Rt / 2, 0)`.
    fn uv(&self, p: DVec3) -> DVec2 {
        let n = (p - DVec3::new(0.0, self.top / 2.0, 0.0)).normalize_or_zero();
        let u = (n.z.atan2(n.x) / std::f64::consts::TAU).rem_euclid(1.0);
        DVec2::new(u, 0.5 + n.y.clamp(-1.0, 1.0).asin() / std::f64::consts::PI)
    }
}

impl Primitive for Ovus {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        let (lo, hi) = self.band;
        Ovus::sphere_hits(ray, 0.0, self.bottom, BOTTOM, |y| y < lo, &mut out);
        Ovus::sphere_hits(ray, self.bottom, self.top, TOP, |y| y > hi, &mut out);
        if self.across > 0.0 && hi > lo {
            let shift = DVec3::new(0.0, self.centre_y, 0.0);
            let local = Ray::new(ray.origin - shift, ray.dir);
            let torus = Torus::new(self.across, self.circle);
            for h in torus.crossings(&local).iter() {
                let p = h.point + shift;
                if p.y > lo && p.y < hi && self.on_inner_sheet(p) {
                    let w = h.point;
                    let rho = (w.x * w.x + w.z * w.z).sqrt();
                    let k = if rho > 0.0 {
                        1.0 + self.across / rho
                    } else {
                        1.0
                    };
                    let n = DVec3::new(w.x * k, w.y, w.z * k).normalize_or(DVec3::Y);
                    out.push(LocalHit::new(h.t, p, n, DVec2::ZERO, BAND));
                }
            }
        }
        out
    }

    fn inside(&self, p: DVec3) -> bool {
        let (lo, hi) = self.band;
        p.length_squared() < self.bottom * self.bottom
            || (p - DVec3::new(0.0, self.bottom, 0.0)).length_squared() < self.top * self.top
            || (p.y > lo && p.y < hi && self.band_value(p) < 0.0)
    }

    fn bounds(&self) -> Aabb {
        let w = (self.circle - self.across).max(self.bottom).max(self.top);
        Aabb::new(
            DVec3::new(-w, -self.bottom, -w),
            DVec3::new(w, self.bottom + self.top, w),
        )
    }

    fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
        Some(self.uv(h.point))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn first(o: &Ovus, origin: DVec3, dir: DVec3) -> Option<LocalHit> {
        o.intersect(&Ray::new(origin, dir.normalize()), 1e-9, f64::INFINITY)
    }

    /// POV-Ray's `trace()` of each part, and the parts' heights.
    #[test]
    fn hits_are_povray_s() {
        let o = Ovus::new(1.0, 0.5);
        assert!((o.band.0 - 0.125).abs() < 1e-12 && (o.band.1 - 1.375).abs() < 1e-12);
        let cases = [
            (
                DVec3::new(5.0, 0.2, 0.0),
                DVec3::new(-1.0, 0.0, 0.0),
                DVec3::new(0.981260345537, 0.2, 0.0),
                DVec3::new(0.986708543593, 0.1625, 0.0),
            ),
            (
                DVec3::new(5.0, -0.5, 0.0),
                DVec3::new(-1.0, 0.0, 0.0),
                DVec3::new(0.866025403784, -0.5, 0.0),
                DVec3::new(0.866025403784, -0.5, 0.0),
            ),
            (
                DVec3::new(0.2, 5.0, 0.1),
                DVec3::new(0.0, -1.0, 0.0),
                DVec3::new(0.2, 1.447213595500, 0.1),
                DVec3::new(0.4, 0.894427191, 0.2),
            ),
            (
                DVec3::new(3.0, 3.0, 3.0),
                DVec3::new(-3.0, -2.5, -3.0),
                DVec3::new(0.504186080333, 0.920155066944, 0.504186080333),
                DVec3::new(0.602873420176, 0.522577533472, 0.602873420176),
            ),
            (
                DVec3::new(0.0, 0.5, 0.0),
                DVec3::new(1.0, 0.3, 0.2),
                DVec3::new(0.795933258995, 0.738779977698, 0.159186651799),
                DVec3::new(0.884411493556, 0.431889988849, 0.176882298711),
            ),
        ];
        for (origin, dir, p, n) in cases {
            let h = first(&o, origin, dir).unwrap_or_else(|| panic!("no hit from {origin}"));
            assert!(
                (h.point - p).length() < 1e-9,
                "{origin}: {} vs {p}",
                h.point
            );
            assert!(
                (h.normal - n).length() < 1e-9,
                "{origin}: {} vs {n}",
                h.normal
            );
        }
        let b = Ovus::new(1.0, 1.5);
        let h = first(&b, DVec3::new(5.0, -0.5, 0.0), -DVec3::X).expect("a hit");
        assert!((h.point - DVec3::new(0.889505494572, -0.5, 0.0)).length() < 1e-9);
        assert!((h.normal - DVec3::new(0.780624749800, -0.625, 0.0)).length() < 1e-9);
        let h = first(&b, DVec3::new(0.0, 0.5, 0.0), DVec3::new(1.0, 0.3, 0.2)).expect("a hit");
        assert!(
            (h.point - DVec3::new(1.469729639800, 0.940918891940, 0.293945927960)).length() < 1e-9
        );
    }

    #[test]
    fn inside_is_exact() {
        let o = Ovus::new(1.0, 0.5);
        assert!(o.inside(DVec3::new(0.0, 1.4, 0.0)));
        assert!(!o.inside(DVec3::new(0.0, 1.6, 0.0)));
        assert!(o.inside(DVec3::new(0.95, 0.3, 0.0)));
        assert!(!o.inside(DVec3::new(0.99, 0.3, 0.0)));
        assert!(o.inside(DVec3::new(0.0, -0.99, 0.0)));
    }

    #[test]
    fn a_tiny_ovus_is_the_same_egg() {
        let k = 1e-4;
        let (o, t) = (Ovus::new(1.0, 0.5), Ovus::new(k, 0.5 * k));
        let d = DVec3::new(-3.0, -2.5, -3.0).normalize();
        let a = first(&o, DVec3::splat(3.0), d).expect("a hit");
        let b = first(&t, DVec3::splat(3.0 * k), d).expect("a hit");
        assert!((a.point * k - b.point).length() < 1e-12 * 1e4 * k);
        assert!((a.normal - b.normal).length() < 1e-9);
    }
}
