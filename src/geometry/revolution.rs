//! A ray against a surface turned about the y axis (a lathe, a sor): the ray as the axis sees
//! it, its squared distance from the axis a quadratic in t and its height linear in t.
//!
//! A piece of the turned curve is given by its height `h(s)` and its squared radius `rr(s)`, two
//! polynomials in the piece's parameter `s` in [0, 1]. With `t` taken from the height, a
//! crossing is a root in `s` of `a (h - oy)² + b (h - oy) dy + (c - rr) dy² = 0`; a level ray
//! takes its `s` from the height alone and its `t` from the distance to the axis.

use super::poly::each_root_in;
use crate::math::{Ray, solve_quadratic};

/// Coefficients a polynomial of a piece may have (a cubic's four; a lathe's squared radius, of
/// degree six, seven).
const MAX: usize = 7;

/// A ray seen from the y axis.
#[derive(Clone, Copy, Debug)]
pub struct AxisRay {
    /// Squared distance from the axis: `a t² + b t + c`.
    pub a: f64,
    pub b: f64,
    pub c: f64,
    /// Height: `oy + t dy`.
    pub oy: f64,
    pub dy: f64,
    /// So near level that its height picks the curve's parameter.
    level: bool,
}

/// Ascending coefficients of the product of two polynomials (of at most `MAX` together).
pub(super) fn mul(a: &[f64], b: &[f64]) -> [f64; MAX] {
    let mut out = [0.0; MAX];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

fn eval(c: &[f64], s: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * s + k)
}

impl AxisRay {
    pub fn new(ray: &Ray) -> AxisRay {
        let (o, d) = (ray.origin, ray.dir);
        let a = d.x * d.x + d.z * d.z;
        AxisRay {
            a,
            b: 2.0 * (o.x * d.x + o.z * d.z),
            c: o.x * o.x + o.z * o.z,
            oy: o.y,
            dy: d.y,
            level: d.y * d.y <= 1e-18 * a,
        }
    }

    /// The squared distance from the axis at `t`.
    pub fn dist2(&self, t: f64) -> f64 {
        (self.a * t + self.b) * t + self.c
    }

    /// The ray's nearest squared distance from the axis for `t` in `[ta, tb]`.
    pub fn nearest2(&self, ta: f64, tb: f64) -> f64 {
        let closest = if self.a > 0.0 {
            (-self.b / (2.0 * self.a)).clamp(ta, tb)
        } else {
            ta
        };
        self.dist2(closest).max(0.0)
    }

    /// Calls `f(s, t)` for each crossing of the piece whose height is `h(s)` and squared radius
    /// `rr(s)` (ascending coefficients), for `s` in [0, 1).
    pub fn crossings(&self, h: &[f64], rr: &[f64], mut f: impl FnMut(f64, f64)) {
        let (a, b, c, dy) = (self.a, self.b, self.c, self.dy);
        let mut hc = [0.0; MAX];
        hc[..h.len()].copy_from_slice(h);
        hc[0] -= self.oy;
        let hc = &hc[..h.len()];
        if self.level {
            // Level: the height picks s, the distance from the axis picks t.
            each_root_in(hc, 0.0, 1.0, |s| {
                if s >= 1.0 {
                    return;
                }
                if let Some((t0, t1)) = solve_quadratic(a, b, c - eval(rr, s)) {
                    f(s, t0);
                    f(s, t1);
                }
            });
            return;
        }
        let hh = mul(hc, hc);
        let deg = (2 * (h.len() - 1)).max(rr.len() - 1);
        let mut poly = [0.0; MAX];
        for (k, p) in poly.iter_mut().enumerate().take(deg + 1) {
            let hk = hc.get(k).copied().unwrap_or(0.0);
            let rk = rr.get(k).copied().unwrap_or(0.0);
            *p = a * hh[k] + b * dy * hk - dy * dy * rk;
        }
        poly[0] += c * dy * dy;
        each_root_in(&poly[..=deg], 0.0, 1.0, |s| {
            if s >= 1.0 {
                return;
            }
            let ty = eval(hc, s) / dy;
            // Nearly level rays: the distance from the axis gives t more precisely.
            let t = if dy * dy < a {
                match solve_quadratic(a, b, c - eval(rr, s)) {
                    Some((t0, t1)) if (t0 - ty).abs() < (t1 - ty).abs() => t0,
                    Some((_, t1)) => t1,
                    None => ty,
                }
            } else {
                ty
            };
            f(s, t);
        });
    }
}
