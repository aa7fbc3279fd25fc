//! The surface of revolution: `sor { n, <r, h>, ... [open] }`, a radius given as a function of
//! the height and turned about the y axis.
//!
//! Between the points `P1 … P(n-2)` the squared radius is a cubic in the height, one per
//! stretch (POV-Ray's rule, measured against its images): it meets the squared radii at both
//! ends, and its slope at a point is that of the radius along the chord through the point's two
//! neighbours, so the first and last points only set the end slopes. Unless `open`, a disc caps
//! the bottom and the top. A crossing is a root of a cubic in the stretch's parameter (the
//! shared turned-surface algebra in `revolution.rs`).

use glam::{DVec2, DVec3};

use super::curve;
use super::revolution::AxisRay;
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// One stretch: heights `h0 + s dh` for `s` in [0, 1], squared radius `rr(s)`.
#[derive(Clone, Debug, PartialEq)]
struct Stretch {
    h0: f64,
    dh: f64,
    /// Ascending coefficients in `s`.
    rr: [f64; 4],
    /// The smallest and largest radii along it.
    rmin: f64,
    rmax: f64,
}

/// What is wrong with a sor's points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SorError {
    /// Fewer than four points.
    TooFew,
    /// The heights of points `i` and `i + 1` (0-based) of the curve's points do not rise.
    NotRising(usize),
    /// The neighbours of point `i` are at one height: its slope is undefined.
    NoSlope(usize),
}

/// The part numbers of the caps; a stretch's part is its index.
const BASE: u32 = u32::MAX - 1;
const CAP: u32 = u32::MAX;

#[derive(Clone, Debug, PartialEq)]
pub struct Sor {
    stretches: Vec<Stretch>,
    /// Squared radii of the bottom and top caps; 0 when open (or when the curve meets the axis).
    base: f64,
    cap: f64,
    aabb: Aabb,
    pub open: bool,
}

impl Sor {
    pub fn new(points: &[DVec2]) -> Result<Sor, SorError> {
        let n = points.len();
        if n < 4 {
            return Err(SorError::TooFew);
        }
        for i in 1..n - 2 {
            if points[i + 1].y <= points[i].y {
                return Err(SorError::NotRising(i));
            }
        }
        // The slope of the radius at each curve point, along its neighbours' chord.
        let slope = |i: usize| -> Result<f64, SorError> {
            let (a, b) = (points[i - 1], points[i + 1]);
            let dh = b.y - a.y;
            if dh.abs() <= 1e-10 * (a.y.abs() + b.y.abs()).max(f64::MIN_POSITIVE) {
                return Err(SorError::NoSlope(i));
            }
            Ok((b.x - a.x) / dh)
        };
        let mut stretches = Vec::with_capacity(n - 3);
        for i in 1..n - 2 {
            let (p, q) = (points[i], points[i + 1]);
            let dh = q.y - p.y;
            // Hermite ends: values r², slopes d(r²)/ds = 2 r dr/dh dh.
            let (f0, f1) = (p.x * p.x, q.x * q.x);
            let m0 = 2.0 * p.x * slope(i)? * dh;
            let m1 = 2.0 * q.x * slope(i + 1)? * dh;
            let rr = [
                f0,
                m0,
                3.0 * (f1 - f0) - 2.0 * m0 - m1,
                2.0 * (f0 - f1) + m0 + m1,
            ];
            // The widest and narrowest points: ends, or where the squared radius turns.
            let (mut widest, mut narrowest) = (f0.max(f1), f0.min(f1));
            let (a, b, c) = (3.0 * rr[3], 2.0 * rr[2], rr[1]);
            if let Some((s0, s1)) = crate::math::solve_quadratic(a, b, c) {
                for s in [s0, s1] {
                    if (0.0..=1.0).contains(&s) {
                        widest = widest.max(curve::eval(&rr, s));
                        narrowest = narrowest.min(curve::eval(&rr, s));
                    }
                }
            }
            stretches.push(Stretch {
                h0: p.y,
                dh,
                rr,
                rmin: narrowest.max(0.0).sqrt(),
                rmax: widest.max(0.0).sqrt(),
            });
        }
        let r = stretches.iter().map(|s| s.rmax).fold(0.0, f64::max);
        let (y0, y1) = (points[1].y, points[n - 2].y);
        let aabb = Aabb::new(DVec3::new(-r, y0, -r), DVec3::new(r, y1, r));
        Ok(Sor {
            base: (points[1].x * points[1].x).max(0.0),
            cap: (points[n - 2].x * points[n - 2].x).max(0.0),
            stretches,
            aabb,
            open: false,
        })
    }

    /// The stretch holding height `y`, if any.
    fn stretch_at(&self, y: f64) -> Option<&Stretch> {
        let i = self.stretches.partition_point(|s| s.h0 + s.dh < y);
        self.stretches.get(i).filter(|s| y >= s.h0)
    }

    /// Calls `f` with every crossing (any `t`).
    fn each(&self, ray: &Ray, f: &mut impl FnMut(LocalHit)) {
        let inf = f64::INFINITY;
        let Some((ta, tb)) = self.aabb.ray_range(ray.origin, ray.dir.recip(), -inf, inf) else {
            return;
        };
        let axis = AxisRay::new(ray);
        if !self.open && ray.dir.y != 0.0 {
            for (y, rr, part, ny) in [
                (self.aabb.min.y, self.base, BASE, -1.0),
                (self.aabb.max.y, self.cap, CAP, 1.0),
            ] {
                let t = (y - ray.origin.y) / ray.dir.y;
                let p = ray.at(t);
                if rr > 0.0 && p.x * p.x + p.z * p.z <= rr {
                    let point = DVec3::new(p.x, y, p.z);
                    f(LocalHit::new(t, point, DVec3::Y * ny, DVec2::ZERO, part));
                }
            }
        }
        let pad = 1e-9 * self.aabb.extent().max_element();
        let (oy, dy) = (ray.origin.y, ray.dir.y);
        for (i, st) in self.stretches.iter().enumerate() {
            // Where the ray is within the stretch's heights (and the bounds): it must come
            // between the stretch's narrowest and widest radii there.
            let (lo, hi) = if dy == 0.0 {
                if oy < st.h0 - pad || oy > st.h0 + st.dh + pad {
                    continue;
                }
                (ta, tb)
            } else {
                let (t0, t1) = ((st.h0 - pad - oy) / dy, (st.h0 + st.dh + pad - oy) / dy);
                (t0.min(t1).max(ta), t0.max(t1).min(tb))
            };
            if lo > hi {
                continue;
            }
            let far = axis.dist2(lo).max(axis.dist2(hi)).sqrt();
            if axis.nearest2(lo, hi).sqrt() > st.rmax + pad || far < st.rmin - pad {
                continue;
            }
            axis.crossings(&[st.h0, st.dh], &st.rr, |s, t| {
                if let Some(h) = self.curve_hit(ray, i, s, t) {
                    f(h);
                }
            });
        }
    }

    fn curve_hit(&self, ray: &Ray, i: usize, s: f64, t: f64) -> Option<LocalHit> {
        let st = &self.stretches[i];
        let rr = curve::eval(&st.rr, s);
        if rr < 0.0 {
            return None;
        }
        let r = rr.sqrt();
        let p = ray.at(t);
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let e = if rho > 0.0 {
            DVec3::new(p.x / rho, 0.0, p.z / rho)
        } else {
            DVec3::X
        };
        // The gradient of x² + z² - rr(h): (2 r e, -d(rr)/dh).
        let drr = curve::slope(&st.rr, s) / st.dh;
        let normal = (e * (2.0 * r) - DVec3::Y * drr).try_normalize()?;
        let point = DVec3::new(e.x * r, st.h0 + s * st.dh, e.z * r);
        Some(LocalHit::new(t, point, normal, DVec2::ZERO, i as u32))
    }

    /// How far `p` is from the curved surface, about (for tests of the intersection): the
    /// difference of the radii at its height, or its distance from the ends' heights.
    pub fn residual(&self, p: DVec3) -> f64 {
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let on_caps = |y: f64, rr: f64| {
            if rho * rho <= rr {
                (p.y - y).abs()
            } else {
                f64::INFINITY
            }
        };
        let curve = match self.stretch_at(p.y) {
            Some(st) => {
                let s = (p.y - st.h0) / st.dh;
                (rho - curve::eval(&st.rr, s).max(0.0).sqrt()).abs()
            }
            None => f64::INFINITY,
        };
        curve
            .min(on_caps(self.aabb.min.y, self.base))
            .min(on_caps(self.aabb.max.y, self.cap))
    }
}

impl Primitive for Sor {
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        Crossings::nearest_of(|f| self.each(ray, &mut |h| f(h)), tmin, tmax)
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.each(ray, &mut |h| f(h));
    }

    /// Within the heights and the radius at its height (as POV-Ray has it, open or not).
    fn inside(&self, p: DVec3) -> bool {
        let Some(st) = self.stretch_at(p.y) else {
            return false;
        };
        p.x * p.x + p.z * p.z <= curve::eval(&st.rr, (p.y - st.h0) / st.dh)
    }

    fn bounds(&self) -> Aabb {
        self.aabb
    }

    /// u the angle about y from +x towards +z, over a turn; v the stretch and how far up it,
    /// over the stretches; on the caps v runs from the edge inwards (below 0 on the base, above
    /// 1 on the top), as POV-Ray has them.
    fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
        let p = h.point;
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let tau = std::f64::consts::TAU;
        let u = if rho > 0.0 {
            p.z.atan2(p.x).rem_euclid(tau) / tau
        } else {
            0.0
        };
        let v = match h.part {
            BASE => rho / self.base.sqrt() - 1.0,
            CAP => 2.0 - rho / self.cap.sqrt(),
            i => {
                let st = &self.stretches[i as usize];
                (i as f64 + (p.y - st.h0) / st.dh) / self.stretches.len() as f64
            }
        };
        Some(DVec2::new(u, v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cylinder of radius 1 from height 0 to 2: every radius 1.
    fn cylinder() -> Sor {
        let p = [(1.0, -1.0), (1.0, 0.0), (1.0, 1.0), (1.0, 2.0), (1.0, 3.0)]
            .map(|(r, y)| DVec2::new(r, y));
        Sor::new(&p).unwrap()
    }

    #[test]
    fn equal_radii_make_a_capped_cylinder() {
        let s = cylinder();
        let c = s.crossings(&Ray::new(DVec3::new(-5.0, 0.5, 0.0), DVec3::X));
        let ts: Vec<f64> = c.iter().map(|h| h.t).collect();
        assert!(
            (ts[0] - 4.0).abs() < 1e-12 && (ts[1] - 6.0).abs() < 1e-12,
            "{ts:?}"
        );
        assert!((c.get(0).normal + DVec3::X).length() < 1e-12);
        let down = s.intersect(&Ray::new(DVec3::new(0.5, 5.0, 0.0), -DVec3::Y), 0.0, 1e9);
        let down = down.unwrap();
        assert!((down.t - 3.0).abs() < 1e-12 && down.normal == DVec3::Y);
        assert!(s.inside(DVec3::new(0.0, 1.0, 0.9)));
        assert!(!s.inside(DVec3::new(0.0, 1.0, 1.1)));
        assert!(!s.inside(DVec3::new(0.0, 2.5, 0.0)));
    }

    #[test]
    fn the_curve_passes_through_the_points_and_open_drops_the_caps() {
        let p = [(0.5, -0.5), (0.2, 0.0), (0.6, 0.5), (0.3, 1.0), (0.4, 1.4)]
            .map(|(r, y)| DVec2::new(r, y));
        let mut s = Sor::new(&p).unwrap();
        let h = s
            .intersect(&Ray::new(DVec3::new(0.0, 0.5, -5.0), DVec3::Z), 0.0, 1e9)
            .unwrap();
        assert!((h.t - 4.4).abs() < 1e-9, "{}", h.t);
        s.open = true;
        assert!(
            s.intersect(&Ray::new(DVec3::new(0.0, 5.0, 0.0), -DVec3::Y), 0.0, 1e9)
                .is_none()
        );
    }

    #[test]
    fn heights_must_rise_and_slopes_exist() {
        let pts = |v: &[(f64, f64)]| v.iter().map(|&(r, y)| DVec2::new(r, y)).collect::<Vec<_>>();
        assert_eq!(
            Sor::new(&pts(&[(0.0, 0.0), (0.5, 0.2), (0.3, 0.2), (0.6, 0.5)])),
            Err(SorError::NotRising(1))
        );
        assert_eq!(
            Sor::new(&pts(&[(0.0, 0.5), (0.5, 0.2), (0.3, 0.5), (0.6, 0.9)])),
            Err(SorError::NoSlope(1))
        );
        assert_eq!(Sor::new(&pts(&[(0.0, 0.0); 3])), Err(SorError::TooFew));
    }
}
