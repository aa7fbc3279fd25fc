//! The superellipsoid: `superellipsoid { <e, n> }`, the surface
//! `(|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1` inside the unit cube.
//!
//! No closed form: along the ray's stretch in the cube the function is cut where the ray
//! crosses the planes of the shape's symmetry (x = 0, y = 0, z = 0, x = ±y), each piece is
//! sampled for a change of sign and, where none shows, searched for a dip below zero between
//! the samples (a ray grazing the surface), and each change is closed in on by bisection
//! with secant steps to the last bits.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Superellipsoid {
    /// 2/e and e/n and 2/n: the powers of the equation.
    pe: f64,
    en: f64,
    pn: f64,
}

/// Samples per piece of the ray between symmetry planes.
const SAMPLES: usize = 8;

impl Superellipsoid {
    /// `None` for exponents that are not positive.
    pub fn new(e: f64, n: f64) -> Option<Superellipsoid> {
        (e > 0.0 && n > 0.0 && e.is_finite() && n.is_finite()).then(|| Superellipsoid {
            pe: 2.0 / e,
            en: e / n,
            pn: 2.0 / n,
        })
    }

    /// The equation's value minus one: negative inside.
    pub fn value(&self, p: DVec3) -> f64 {
        let a = p.abs();
        (a.x.powf(self.pe) + a.y.powf(self.pe)).powf(self.en) + a.z.powf(self.pn) - 1.0
    }

    /// `value` and its gradient together, sharing the powers (x^(k-1) as x^k / x).
    pub fn value_and_gradient(&self, p: DVec3) -> (f64, DVec3) {
        let a = p.abs();
        let (px, py, pz) = (a.x.powf(self.pe), a.y.powf(self.pe), a.z.powf(self.pn));
        let s = px + py;
        let sb = s.powf(self.en);
        let value = sb + pz - 1.0;
        let outer = if s > 0.0 {
            self.en * sb / s * self.pe
        } else {
            0.0
        };
        let d = |pk: f64, v: f64| if v > 0.0 { pk / v } else { 0.0 };
        let g = DVec3::new(
            outer * d(px, a.x) * p.x.signum(),
            outer * d(py, a.y) * p.y.signum(),
            self.pn * d(pz, a.z) * p.z.signum(),
        );
        (value, g)
    }

    /// The gradient of `value`, where it is finite.
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let a = p.abs();
        let s = a.x.powf(self.pe) + a.y.powf(self.pe);
        let outer = if s > 0.0 {
            self.en * s.powf(self.en - 1.0) * self.pe
        } else {
            0.0
        };
        let d = |v: f64, k: f64| if v > 0.0 { v.powf(k - 1.0) } else { 0.0 };
        DVec3::new(
            outer * d(a.x, self.pe) * p.x.signum(),
            outer * d(a.y, self.pe) * p.y.signum(),
            self.pn * d(a.z, self.pn) * p.z.signum(),
        )
    }

    fn hit_at(&self, ray: &Ray, t: f64) -> Option<LocalHit> {
        let p = ray.at(t);
        let mut n = self.gradient(p);
        if !n.is_finite() || n == DVec3::ZERO {
            // On an edge where the power's slope is infinite: the largest component wins.
            let a = p.abs();
            n = if a.x >= a.y && a.x >= a.z {
                DVec3::X * p.x.signum()
            } else if a.y >= a.z {
                DVec3::Y * p.y.signum()
            } else {
                DVec3::Z * p.z.signum()
            };
        }
        Some(LocalHit::new(t, p, n.try_normalize()?, DVec2::ZERO, 0))
    }

    /// The crossing of zero between `a` and `b`, where `fa` and `fb` have opposite signs: the
    /// Illinois method (regula falsi that halves the weight of an end kept twice), bisecting
    /// when it stalls, to the last bits of `t`.
    fn refine(&self, ray: &Ray, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
        let mut side = 0;
        for _ in 0..100 {
            let width = b - a;
            if width <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) {
                break;
            }
            let mut m = (a * fb - b * fa) / (fb - fa);
            if !(m > a && m < b) {
                m = 0.5 * (a + b);
            }
            let fm = self.value(ray.at(m));
            if fm == 0.0 {
                return m;
            }
            if (fm < 0.0) == (fa < 0.0) {
                a = m;
                fa = fm;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            } else {
                b = m;
                fb = fm;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
        }
        0.5 * (a + b)
    }

    /// Calls `f` on each crossing's `t`, ascending, within the cube.
    fn each(&self, ray: &Ray, f: &mut dyn FnMut(f64)) {
        let cube = Aabb::new(DVec3::splat(-1.0), DVec3::ONE);
        let inf = f64::INFINITY;
        let Some((t0, t1)) = cube.ray_range(ray.origin, ray.dir.recip(), -inf, inf) else {
            return;
        };
        // Slightly past the cube, so a surface on its faces (e and n near 0) is found.
        let pad = 1e-9 * (t1 - t0).max(1.0);
        let (t0, t1) = (t0 - pad, t1 + pad);
        if self.pe >= 1.0 && self.pn >= 1.0 && self.convex(ray, t0, t1, f) {
            return;
        }
        let (o, d) = (ray.origin, ray.dir);
        let mut cuts = [0.0; 7];
        let mut n = 0;
        for (num, den) in [
            (-o.x, d.x),
            (-o.y, d.y),
            (-o.z, d.z),
            (o.y - o.x, d.x - d.y),
            (-(o.x + o.y), d.x + d.y),
        ] {
            if den != 0.0 {
                let t = num / den;
                if t > t0 && t < t1 {
                    cuts[n] = t;
                    n += 1;
                }
            }
        }
        cuts[n] = t0;
        cuts[n + 1] = t1;
        let cuts = &mut cuts[..n + 2];
        cuts.sort_by(f64::total_cmp);
        let mut last = f64::NEG_INFINITY;
        let mut emit = |t: f64, f: &mut dyn FnMut(f64)| {
            if t > last {
                last = t;
                f(t);
            }
        };
        for w in cuts.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a {
                continue;
            }
            let step = (b - a) / SAMPLES as f64;
            let ts: [f64; SAMPLES + 1] =
                std::array::from_fn(|k| if k == SAMPLES { b } else { a + step * k as f64 });
            let fs: [f64; SAMPLES + 1] = std::array::from_fn(|k| self.value(ray.at(ts[k])));
            for k in 0..SAMPLES {
                let (fa, fb) = (fs[k], fs[k + 1]);
                if (fa < 0.0) != (fb < 0.0) {
                    emit(self.refine(ray, ts[k], ts[k + 1], fa, fb), f);
                } else if fa > 0.0 && k > 0 && fs[k - 1] > fa && fb > fa {
                    // A sampled low point outside: the value may dip below zero near it.
                    if let Some((m, fm)) = self.dip(ray, ts[k - 1], ts[k + 1]) {
                        let (lo, hi) = (ts[k - 1], ts[k + 1]);
                        emit(self.refine(ray, lo, m, fs[k - 1], fm), f);
                        emit(self.refine(ray, m, hi, fm, fs[k + 1]), f);
                    }
                }
            }
        }
    }

    /// With `e` and `n` at most 2 the equation is a convex function (a norm raised to a power
    /// of at least 1, plus a convex power), so along the ray it is convex: Newton's method from
    /// either end of the stretch, outside, walks to the nearer crossing without passing it, or
    /// shows there is none where the value stops falling. False (nothing called) where an end
    /// is not outside.
    fn convex(&self, ray: &Ray, t0: f64, t1: f64, f: &mut dyn FnMut(f64)) -> bool {
        let at = |t: f64| {
            let (v, g) = self.value_and_gradient(ray.at(t));
            (v, g.dot(ray.dir))
        };
        let (v0, v1) = (self.value(ray.at(t0)), self.value(ray.at(t1)));
        if !(v0 > 0.0 && v1 > 0.0) {
            return false;
        }
        let newton = |mut t: f64, dir: f64| -> Option<f64> {
            for _ in 0..100 {
                let (v, slope) = at(t);
                if v <= 0.0 {
                    return Some(t);
                }
                // Toward the far end the value must fall, or no crossing is ahead.
                if slope * dir >= 0.0 || slope.is_nan() {
                    return None;
                }
                let next = t - v / slope;
                let step = (next - t) * dir;
                if step.is_nan() || next <= t0 || next >= t1 {
                    return None;
                }
                if step <= 0.0 {
                    // No step forward left: converged.
                    return Some(t);
                }
                if (next - t).abs() <= 4.0 * f64::EPSILON * t.abs().max(t1 - t0) {
                    return Some(next);
                }
                t = next;
            }
            Some(t)
        };
        if let Some(a) = newton(t0, 1.0) {
            f(a);
            if let Some(b) = newton(t1, -1.0)
                && b > a
            {
                f(b);
            }
        }
        true
    }

    /// Where the value falls below zero between `a` and `b` (both above, lower between), if it
    /// does: the lowest point by golden-section search, stopped at the first value below zero.
    fn dip(&self, ray: &Ray, a: f64, b: f64) -> Option<(f64, f64)> {
        let r = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = (a, b);
        let mut x1 = hi - r * (hi - lo);
        let mut x2 = lo + r * (hi - lo);
        let (mut f1, mut f2) = (self.value(ray.at(x1)), self.value(ray.at(x2)));
        for _ in 0..40 {
            if f1 < 0.0 {
                return Some((x1, f1));
            }
            if f2 < 0.0 {
                return Some((x2, f2));
            }
            if f1 < f2 {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - r * (hi - lo);
                f1 = self.value(ray.at(x1));
            } else {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + r * (hi - lo);
                f2 = self.value(ray.at(x2));
            }
        }
        None
    }
}

impl Primitive for Superellipsoid {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        self.each(ray, &mut |t| {
            if let Some(h) = self.hit_at(ray, t) {
                out.push(h);
            }
        });
        out
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let mut best = None;
        self.each(ray, &mut |t| {
            if best.is_none() && t > tmin && t < tmax {
                best = self.hit_at(ray, t);
            }
        });
        best
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.each(ray, &mut |t| {
            if let Some(h) = self.hit_at(ray, t) {
                f(h);
            }
        });
    }

    fn inside(&self, p: DVec3) -> bool {
        self.value(p) < 0.0
    }

    fn bounds(&self) -> Aabb {
        Aabb::new(DVec3::splat(-1.0), DVec3::ONE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn e_and_n_of_one_make_a_sphere() {
        let s = Superellipsoid::new(1.0, 1.0).unwrap();
        let h = s
            .intersect(&Ray::new(DVec3::new(0.3, 0.2, -5.0), DVec3::Z), 0.0, 1e9)
            .unwrap();
        let want = 5.0 - (1.0f64 - 0.09 - 0.04).sqrt();
        assert!((h.t - want).abs() < 1e-12, "{} {}", h.t, want);
        assert!((h.normal - h.point.normalize()).length() < 1e-9);
    }

    #[test]
    fn small_exponents_make_a_rounded_box() {
        let s = Superellipsoid::new(0.1, 0.1).unwrap();
        let h = s
            .intersect(&Ray::new(DVec3::new(0.5, 0.5, -5.0), DVec3::Z), 0.0, 1e9)
            .unwrap();
        assert!((h.t - 4.0).abs() < 1e-3 && h.normal.z < -0.99, "{h:?}");
        assert!(s.inside(DVec3::splat(0.9)) && !s.inside(DVec3::splat(0.999)));
    }

    #[test]
    fn large_exponents_make_a_star_and_rays_between_its_arms_miss() {
        let s = Superellipsoid::new(3.0, 3.0).unwrap();
        // Along the diagonal the arms are thin: |x|^(2/3) * 2 ... = 1 at x = y = z = 0.19.
        let r = Ray::new(DVec3::new(-5.0, -5.0, -5.0), DVec3::ONE.normalize());
        assert_eq!(s.crossings(&r).len(), 2);
        let miss = Ray::new(DVec3::new(0.6, 0.6, -5.0), DVec3::Z);
        assert!(s.intersect(&miss, 0.0, 1e9).is_none());
    }
}
