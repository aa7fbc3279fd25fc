//! The lathe: a curve of points `<r, y>` turned about the y axis, `lathe { [spline] n, <points> }`.
//!
//! A point of the surface is at distance `r(s)` from the axis at height `h(s)`. Along a ray the
//! squared distance from the axis is a quadratic in t and the height is linear, so with `t`
//! taken from the height, a crossing is a root in `s` of a polynomial of twice the curve's
//! degree (six for a cubic piece); a level ray takes its `s` from the height alone (the algebra
//! of a ray against a turned surface, shared with the sor, is `revolution.rs`).

use glam::{DVec2, DVec3};

use super::curve::{self, Piece, Spline};
use super::revolution::{self, AxisRay};
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

#[derive(Clone, Debug, PartialEq)]
pub struct Lathe {
    /// `x` the radius, `z` the height.
    pieces: Vec<Piece>,
    aabb: Aabb,
}

impl Lathe {
    /// The surface the points' curve makes turned about y; `None` if they make no curve.
    pub fn new(spline: Spline, points: &[DVec2]) -> Option<Lathe> {
        let mut pieces = curve::open_pieces(spline, points);
        if pieces.is_empty() {
            return None;
        }
        let (mut r, mut y0, mut y1) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
        for p in &pieces {
            r = r.max(p.min.x.abs()).max(p.max.x.abs());
            y0 = y0.min(p.min.y);
            y1 = y1.max(p.max.y);
        }
        // Which side of each piece is outside, by the even-odd rule just off its middle.
        let size = (2.0 * r).max(y1 - y0).max(f64::MIN_POSITIVE);
        for i in 0..pieces.len() {
            let (q, d) = (pieces[i].at(0.5), pieces[i].tangent(0.5));
            let right = DVec2::new(d.y, -d.x).normalize_or_zero();
            let off = q + right * (1e-7 * size);
            pieces[i].outside_right = !curve::encloses(&pieces, DVec2::new(off.x.abs(), off.y));
        }
        let aabb = Aabb::new(DVec3::new(-r, y0, -r), DVec3::new(r, y1, r));
        Some(Lathe { pieces, aabb })
    }

    /// Calls `f` with the piece and the curve's parameter of every crossing, and its `t`.
    fn candidates(&self, ray: &Ray, f: &mut impl FnMut(usize, f64, f64)) {
        let inf = f64::INFINITY;
        let Some((ta, tb)) = self.aabb.ray_range(ray.origin, ray.dir.recip(), -inf, inf) else {
            return;
        };
        let axis = AxisRay::new(ray);
        // The stretch of heights and the nearest approach to the axis inside the bounds.
        let (ya, yb) = (ray.at(ta).y, ray.at(tb).y);
        let (ylo, yhi) = (ya.min(yb), ya.max(yb));
        let near = axis.nearest2(ta, tb).sqrt();
        let pad = 1e-9 * self.aabb.extent().max_element();
        for (i, p) in self.pieces.iter().enumerate() {
            let rmax = p.min.x.abs().max(p.max.x.abs());
            if p.max.y < ylo - pad || p.min.y > yhi + pad || near > rmax + pad {
                continue;
            }
            let deg = p.degree;
            let rr = revolution::mul(&p.x[..=deg], &p.x[..=deg]);
            axis.crossings(&p.z[..=deg], &rr[..=2 * deg], |s, t| f(i, s, t));
        }
    }

    fn hit(&self, ray: &Ray, i: usize, s: f64, t: f64) -> Option<LocalHit> {
        let piece = &self.pieces[i];
        let d = piece.tangent(s);
        let left = DVec2::new(-d.y, d.x).try_normalize()?;
        let side = if piece.outside_right { -left } else { left };
        let p = ray.at(t);
        let (r, y) = (curve::eval(&piece.x, s), curve::eval(&piece.z, s));
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let e = if rho > 0.0 {
            DVec3::new(p.x / rho, 0.0, p.z / rho)
        } else {
            DVec3::X
        };
        // A negative radius is the same surface, its outside the other way.
        let sign = if r < 0.0 { -1.0 } else { 1.0 };
        let normal = (e * side.x * sign + DVec3::Y * side.y).try_normalize()?;
        let point = DVec3::new(e.x * r.abs(), y, e.z * r.abs());
        Some(LocalHit::new(t, point, normal, DVec2::ZERO, i as u32))
    }

    /// How far `p` is from the surface, about (for tests of the intersection): the distance
    /// in the half-plane through the axis from `(r, y)` to the nearest point of the curve (of
    /// its mirror image, for negative radii).
    pub fn residual(&self, p: DVec3) -> f64 {
        let q = DVec2::new((p.x * p.x + p.z * p.z).sqrt(), p.y);
        // A negative radius turns to the same surface: the mirrored point is as near.
        let mirrored = DVec2::new(-q.x, q.y);
        self.pieces
            .iter()
            .map(|piece| piece.distance_to(q).min(piece.distance_to(mirrored)))
            .fold(f64::INFINITY, f64::min)
    }
}

impl Primitive for Lathe {
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let mut best: Option<LocalHit> = None;
        let mut nearest = tmax;
        self.candidates(ray, &mut |i, s, t| {
            if t > tmin
                && t < nearest
                && let Some(h) = self.hit(ray, i, s, t)
            {
                nearest = t;
                best = Some(h);
            }
        });
        best
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.candidates(ray, &mut |i, s, t| {
            if let Some(h) = self.hit(ray, i, s, t) {
                f(h);
            }
        });
    }

    /// Inside the curve turned about the axis, by the even-odd rule.
    fn inside(&self, p: DVec3) -> bool {
        let q = DVec2::new((p.x * p.x + p.z * p.z).sqrt(), p.y);
        q.y >= self.aabb.min.y && q.y <= self.aabb.max.y && curve::encloses(&self.pieces, q)
    }

    fn bounds(&self) -> Aabb {
        self.aabb
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The manual's thick cylinder: radii 2 and 3, height 5.
    fn tube() -> Lathe {
        let p = [(2.0, 0.0), (3.0, 0.0), (3.0, 5.0), (2.0, 5.0), (2.0, 0.0)]
            .map(|(r, y)| DVec2::new(r, y));
        Lathe::new(Spline::Linear, &p).unwrap()
    }

    #[test]
    fn a_tube_is_hit_on_both_walls_with_outward_normals() {
        let l = tube();
        let r = Ray::new(DVec3::new(-10.0, 1.0, 0.0), DVec3::X);
        let c = l.crossings(&r);
        let ts: Vec<f64> = c.iter().map(|h| h.t).collect();
        assert_eq!(ts, [7.0, 8.0, 12.0, 13.0]);
        let nx: Vec<f64> = c.iter().map(|h| h.normal.x).collect();
        assert_eq!(nx, [-1.0, 1.0, -1.0, 1.0]);
        assert!(l.inside(DVec3::new(0.0, 1.0, 2.5)));
        assert!(!l.inside(DVec3::new(0.0, 1.0, 1.5)));
        assert!(!l.inside(DVec3::new(0.0, 6.0, 2.5)));
    }

    #[test]
    fn rays_down_and_slanted_meet_the_ends_and_walls() {
        let l = tube();
        let down = l
            .intersect(&Ray::new(DVec3::new(2.5, 9.0, 0.0), -DVec3::Y), 0.0, 1e9)
            .unwrap();
        assert!((down.t - 4.0).abs() < 1e-12 && (down.normal - DVec3::Y).length() < 1e-12);
        let dir = DVec3::new(1.0, 0.5, 0.0).normalize();
        let h = l
            .intersect(&Ray::new(DVec3::new(-10.0, -2.0, 0.0), dir), 0.0, 1e9)
            .unwrap();
        // The outer wall at x = -3: y = -2 + 0.5 * 7 = 1.5.
        assert!(
            (h.point - DVec3::new(-3.0, 1.5, 0.0)).length() < 1e-9,
            "{:?}",
            h.point
        );
    }

    #[test]
    fn a_cubic_profile_passes_through_its_points() {
        let p = [(0.0, -1.0), (1.0, 0.0), (1.5, 1.0), (1.0, 2.0), (0.0, 3.0)]
            .map(|(r, y)| DVec2::new(r, y));
        let l = Lathe::new(Spline::Cubic, &p).unwrap();
        assert_eq!(l.pieces.len(), 2);
        // A level ray at y = 1 meets the widest point, r = 1.5.
        let h = l
            .intersect(&Ray::new(DVec3::new(0.0, 1.0, -5.0), DVec3::Z), 0.0, 1e9)
            .unwrap();
        assert!((h.t - 3.5).abs() < 1e-9, "{}", h.t);
    }
}
