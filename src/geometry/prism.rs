//! The prism: closed curves in the x-z plane swept along y, `prism { [spline] [sweep] h1, h2,
//! n, <points> }`.
//!
//! The curves are pieces of polynomials of degree up to three in a parameter `s` from 0 to 1,
//! made from the points as POV-Ray reads them for each spline type. Where sub-curves overlap,
//! the even-odd rule makes holes. A linear sweep keeps the curve's size; a conic sweep scales it
//! by the height (the surface is `y * (x(s), 1, z(s))`, its apex at the origin). Either way a
//! ray meets a wall where the curve crosses a line in the plane (the ray's shadow for a linear
//! sweep; for a conic one, where the plane through the origin and the ray cuts the plane
//! y = 1), so every wall crossing is a root of a polynomial of the curve's own degree.

use glam::{DVec2, DVec3};

pub use super::curve::Spline;
use super::curve::{self, Piece};
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sweep {
    Linear,
    Conic,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Prism {
    pieces: Vec<Piece>,
    sweep: Sweep,
    /// The heights, `y0 <= y1`.
    y0: f64,
    y1: f64,
    /// `open`: no caps.
    pub open: bool,
    min: DVec2,
    max: DVec2,
    aabb: Aabb,
}

/// Which surface a crossing is on: walls count up from `WALL`.
const CAP_LOW: u32 = 0;
const CAP_HIGH: u32 = 1;
const WALL: u32 = 2;

impl Prism {
    /// A prism of the given points (the 2D vectors' x and y are the curve's x and z). `None`
    /// when they make no curve.
    pub fn new(spline: Spline, sweep: Sweep, h1: f64, h2: f64, points: &[DVec2]) -> Option<Prism> {
        let pieces = curve::closed_pieces(spline, points);
        if pieces.is_empty() {
            return None;
        }
        let min = pieces.iter().fold(DVec2::INFINITY, |m, p| m.min(p.min));
        let max = pieces.iter().fold(DVec2::NEG_INFINITY, |m, p| m.max(p.max));
        let mut prism = Prism {
            pieces,
            sweep,
            y0: h1.min(h2),
            y1: h1.max(h2),
            open: false,
            min,
            max,
            aabb: Aabb::EMPTY,
        };
        prism.aabb = prism.extent();
        // Which side of each piece is outside, by the even-odd rule just off its middle.
        let size = (max - min).max_element().max(f64::MIN_POSITIVE);
        for i in 0..prism.pieces.len() {
            let (q, d) = (prism.pieces[i].at(0.5), prism.pieces[i].tangent(0.5));
            let right = DVec2::new(d.y, -d.x).normalize_or_zero();
            prism.pieces[i].outside_right = !prism.encloses(q + right * (1e-7 * size));
        }
        Some(prism)
    }

    fn extent(&self) -> Aabb {
        let flat = |y: f64| {
            let (a, b) = match self.sweep {
                Sweep::Linear => (self.min, self.max),
                Sweep::Conic => (
                    (self.min * y).min(self.max * y),
                    (self.min * y).max(self.max * y),
                ),
            };
            Aabb::new(DVec3::new(a.x, y, a.y), DVec3::new(b.x, y, b.y))
        };
        flat(self.y0).union(flat(self.y1))
    }

    /// Whether the curve encloses `q` (even-odd).
    fn encloses(&self, q: DVec2) -> bool {
        if q.cmplt(self.min).any() || q.cmpgt(self.max).any() {
            return false;
        }
        curve::encloses(&self.pieces, q)
    }

    /// The point of the curve a point at height `y` maps to.
    fn section(&self, p: DVec3) -> Option<DVec2> {
        match self.sweep {
            Sweep::Linear => Some(DVec2::new(p.x, p.z)),
            Sweep::Conic => (p.y != 0.0).then(|| DVec2::new(p.x, p.z) / p.y),
        }
    }

    /// The wall's outward normal where piece `i` is hit at `s` (at height `y`).
    fn wall_normal(&self, i: usize, s: f64, y: f64) -> Option<DVec3> {
        let piece = &self.pieces[i];
        let (q, d) = (piece.at(s), piece.tangent(s));
        let left = DVec2::new(-d.y, d.x).try_normalize()?;
        let side = if piece.outside_right { -left } else { left };
        let n = match self.sweep {
            Sweep::Linear => DVec3::new(side.x, 0.0, side.y),
            Sweep::Conic => {
                // Perpendicular to the tangent along the curve and to the line to the apex.
                let w = DVec3::new(side.x, -(side.x * q.x + side.y * q.y), side.y);
                if y < 0.0 { -w } else { w }
            }
        };
        n.try_normalize()
    }

    /// How far `p` is from the surface, about (for tests of the intersection): from a cap's
    /// plane, or from the nearest point of the curve at `p`'s height (for a conic sweep, that
    /// distance in the section, scaled back by the height).
    pub fn residual(&self, p: DVec3) -> f64 {
        let caps = if self.open {
            f64::INFINITY
        } else {
            (p.y - self.y0).abs().min((p.y - self.y1).abs())
        };
        let Some(q) = self.section(p) else {
            return caps;
        };
        let scale = match self.sweep {
            Sweep::Linear => 1.0,
            Sweep::Conic => p.y.abs(),
        };
        let best = self
            .pieces
            .iter()
            .map(|piece| piece.distance_to(q))
            .fold(f64::INFINITY, f64::min);
        caps.min(best * scale)
    }

    /// Calls `f` on every place the ray's line meets a wall (within the heights) or a cap's
    /// plane; whether a cap's crossing is on the cap is left to `hit`, which also makes the
    /// normal, so that only the crossings wanted pay for them.
    fn candidates(&self, ray: &Ray, f: &mut impl FnMut(Candidate)) {
        let (o, d) = (ray.origin, ray.dir);
        let inf = f64::INFINITY;
        let Some((t0, t1)) = self.aabb.ray_range(o, d.recip(), -inf, inf) else {
            return;
        };
        // The stretch of the line inside the bounds, in the curve's plane: a piece whose bounds
        // it misses is not met (a segment, for a conic sweep too, while y keeps one sign).
        let size = (self.max - self.min).max_element();
        let pad = 1e-9 * size.max(self.min.abs().max(self.max.abs()).max_element());
        let stretch = match (self.section(ray.at(t0)), self.section(ray.at(t1))) {
            (Some(a), Some(b)) if self.sweep == Sweep::Linear || self.y0 * self.y1 > 0.0 => {
                Some((a, b))
            }
            _ => None,
        };
        let missed = |p: &Piece| stretch.is_some_and(|(a, b)| p.missed_by(a, b, pad));
        match self.sweep {
            Sweep::Linear => {
                let flat = DVec2::new(d.x, d.z);
                let len2 = flat.length_squared();
                if len2 > 0.0 {
                    let n = DVec2::new(d.z, -d.x) / len2.sqrt();
                    let c = -(n.x * o.x + n.y * o.z);
                    for (i, piece) in self.pieces.iter().enumerate() {
                        if missed(piece) {
                            continue;
                        }
                        piece.meets(n.x, n.y, c, &mut |s| {
                            let q = piece.at(s);
                            let t = ((q.x - o.x) * d.x + (q.y - o.z) * d.z) / len2;
                            let y = o.y + t * d.y;
                            if y >= self.y0 && y <= self.y1 {
                                f(Candidate {
                                    t,
                                    part: WALL + i as u32,
                                    s,
                                    y,
                                });
                            }
                        });
                    }
                }
            }
            Sweep::Conic => {
                // The plane through the apex and the ray meets y = 1 in a line of (x, z).
                let m = o.cross(d);
                let (a, b, c) = (m.x, m.z, m.y);
                if a != 0.0 || b != 0.0 {
                    for (i, piece) in self.pieces.iter().enumerate() {
                        if missed(piece) {
                            continue;
                        }
                        piece.meets(a, b, c, &mut |s| {
                            let q = piece.at(s);
                            let w = DVec3::new(q.x, 1.0, q.y);
                            // o + t d = y w, by least squares.
                            let (dd, dw, ww) = (d.dot(d), d.dot(w), w.dot(w));
                            let det = dd * ww - dw * dw;
                            if det != 0.0 {
                                let (od, ow) = (o.dot(d), o.dot(w));
                                let t = (-od * ww + dw * ow) / det;
                                let y = (dd * ow - dw * od) / det;
                                if y >= self.y0 && y <= self.y1 {
                                    f(Candidate {
                                        t,
                                        part: WALL + i as u32,
                                        s,
                                        y,
                                    });
                                }
                            }
                        });
                    }
                }
            }
        }
        if !self.open && d.y != 0.0 {
            for (h, part) in [(self.y0, CAP_LOW), (self.y1, CAP_HIGH)] {
                let t = (h - o.y) / d.y;
                f(Candidate {
                    t,
                    part,
                    s: 0.0,
                    y: h,
                });
            }
        }
    }

    /// The crossing `c` as a hit: `None` for a cap's plane outside the curve.
    fn hit(&self, ray: &Ray, c: Candidate) -> Option<LocalHit> {
        if c.part < WALL {
            let mut p = ray.at(c.t);
            p.y = c.y;
            let q = self.section(p)?;
            if !self.encloses(q) {
                return None;
            }
            let ny = if c.part == CAP_LOW { -1.0 } else { 1.0 };
            return Some(LocalHit::new(
                c.t,
                p,
                DVec3::new(0.0, ny, 0.0),
                DVec2::ZERO,
                c.part,
            ));
        }
        let i = (c.part - WALL) as usize;
        let n = self.wall_normal(i, c.s, c.y)?;
        let q = self.pieces[i].at(c.s);
        let point = match self.sweep {
            Sweep::Linear => DVec3::new(q.x, c.y, q.y),
            Sweep::Conic => DVec3::new(q.x, 1.0, q.y) * c.y,
        };
        Some(LocalHit::new(c.t, point, n, DVec2::ZERO, c.part))
    }

    /// Calls `f` on every crossing along the ray's line.
    fn each(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.candidates(ray, &mut |c| {
            if let Some(h) = self.hit(ray, c) {
                f(h);
            }
        });
    }
}

/// Where a ray's line meets a wall or a cap's plane, before it is made a hit.
#[derive(Clone, Copy)]
struct Candidate {
    t: f64,
    part: u32,
    /// The curve's parameter, on a wall.
    s: f64,
    y: f64,
}

impl Primitive for Prism {
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        // The walls come first and are cheap to make hits of; a cap's crossing, which needs
        // the even-odd test, is tested only if it is nearer than the nearest wall.
        let mut best: Option<LocalHit> = None;
        let mut nearest = tmax;
        self.candidates(ray, &mut |c| {
            if c.t > tmin
                && c.t < nearest
                && let Some(h) = self.hit(ray, c)
            {
                nearest = c.t;
                best = Some(h);
            }
        });
        best
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.each(ray, f);
    }

    fn inside(&self, p: DVec3) -> bool {
        p.y >= self.y0 && p.y <= self.y1 && self.section(p).is_some_and(|q| self.encloses(q))
    }

    fn bounds(&self) -> Aabb {
        self.aabb
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<DVec2> {
        [
            (-1.0, -1.0),
            (1.0, -1.0),
            (1.0, 1.0),
            (-1.0, 1.0),
            (-1.0, -1.0),
        ]
        .map(|(x, z)| DVec2::new(x, z))
        .to_vec()
    }

    fn frame() -> Prism {
        // A 6 x 8 frame with a 4 x 6 hole, the manual's example.
        let p = [
            (0.0, 0.0),
            (6.0, 0.0),
            (6.0, 8.0),
            (0.0, 8.0),
            (0.0, 0.0),
            (1.0, 1.0),
            (5.0, 1.0),
            (5.0, 7.0),
            (1.0, 7.0),
            (1.0, 1.0),
        ]
        .map(|(x, z)| DVec2::new(x, z));
        Prism::new(Spline::Linear, Sweep::Linear, 0.0, 1.0, &p).unwrap()
    }

    #[test]
    fn a_frame_has_a_hole_by_the_even_odd_rule() {
        let f = frame();
        assert!(f.inside(DVec3::new(0.5, 0.5, 4.0)));
        assert!(!f.inside(DVec3::new(3.0, 0.5, 4.0)));
        assert!(!f.inside(DVec3::new(0.5, 1.5, 4.0)));
        // Along x through the middle: in at 0, out at 1, in at 5, out at 6.
        let r = Ray::new(DVec3::new(-1.0, 0.5, 4.0), DVec3::X);
        let c = f.crossings(&r);
        let ts: Vec<f64> = c.iter().map(|h| h.t).collect();
        assert_eq!(ts, [1.0, 2.0, 6.0, 7.0]);
        let nx: Vec<f64> = c.iter().map(|h| h.normal.x).collect();
        assert_eq!(nx, [-1.0, 1.0, -1.0, 1.0]);
    }

    #[test]
    fn the_caps_cover_the_curve_only() {
        let f = frame();
        let down =
            |x: f64, z: f64| f.intersect(&Ray::new(DVec3::new(x, 5.0, z), -DVec3::Y), 0.0, 1e9);
        let h = down(0.5, 4.0).unwrap();
        assert_eq!((h.t, h.normal), (4.0, DVec3::Y));
        assert!(down(3.0, 4.0).is_none());
    }

    #[test]
    fn an_unclosed_linear_curve_is_closed() {
        let mut p = square();
        p.pop();
        let a = Prism::new(Spline::Linear, Sweep::Linear, 0.0, 1.0, &p).unwrap();
        let b = Prism::new(Spline::Linear, Sweep::Linear, 0.0, 1.0, &square()).unwrap();
        assert_eq!(a.pieces, b.pieces);
    }

    #[test]
    fn a_conic_sweep_scales_the_curve_by_the_height() {
        let c = Prism::new(Spline::Linear, Sweep::Conic, 0.0, 1.0, &square()).unwrap();
        assert!(c.inside(DVec3::new(0.4, 0.5, 0.4)));
        assert!(!c.inside(DVec3::new(0.6, 0.5, 0.0)));
        // A horizontal ray at y = 0.5 meets the walls at x = -0.5 and 0.5.
        let r = Ray::new(DVec3::new(-3.0, 0.5, 0.1), DVec3::X);
        let ts: Vec<f64> = c.crossings(&r).iter().map(|h| h.t).collect();
        assert_eq!(ts.len(), 2);
        assert!(
            (ts[0] - 2.5).abs() < 1e-12 && (ts[1] - 3.5).abs() < 1e-12,
            "{ts:?}"
        );
        let h = c.intersect(&r, 0.0, 1e9).unwrap();
        // The wall leans out as it rises: its normal points out and down.
        let want = DVec3::new(-1.0, -1.0, 0.0).normalize();
        assert!((h.normal - want).length() < 1e-9, "{:?}", h.normal);
        assert_eq!(
            c.bounds(),
            Aabb::new(DVec3::new(-1.0, 0.0, -1.0), DVec3::ONE)
        );
    }

    #[test]
    fn the_splines_pass_through_their_points() {
        let pts = |v: &[(f64, f64)]| v.iter().map(|&(x, z)| DVec2::new(x, z)).collect::<Vec<_>>();
        // Quadratic: control point, then a closed curve.
        let q = curve::closed_pieces(
            Spline::Quadratic,
            &pts(&[
                (1.0, -1.0),
                (0.0, 0.0),
                (6.0, 0.0),
                (6.0, 8.0),
                (0.0, 8.0),
                (0.0, 0.0),
            ]),
        );
        assert_eq!(q.len(), 4);
        assert_eq!(q[0].at(0.0), DVec2::ZERO);
        assert_eq!(q[0].at(1.0), DVec2::new(6.0, 0.0));
        assert_eq!(q[0].tangent(0.0), DVec2::new(2.5, 0.5));
        // Cubic: a control point at each end.
        let c = curve::closed_pieces(
            Spline::Cubic,
            &pts(&[
                (1.0, -1.0),
                (0.0, 0.0),
                (6.0, 0.0),
                (6.0, 8.0),
                (0.0, 8.0),
                (0.0, 0.0),
                (-1.0, 1.0),
            ]),
        );
        assert_eq!(c.len(), 4);
        assert_eq!(c[1].at(0.0), DVec2::new(6.0, 0.0));
        assert_eq!(c[1].at(1.0), DVec2::new(6.0, 8.0));
        assert_eq!(c[1].tangent(0.0), DVec2::new(3.0, 4.0));
        // Bézier: ends and controls.
        let b = curve::closed_pieces(
            Spline::Bezier,
            &pts(&[(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0)]),
        );
        assert_eq!(b[0].at(1.0), DVec2::new(4.0, 0.0));
        assert_eq!(b[0].tangent(0.0), DVec2::new(3.0, 6.0));
        assert_eq!(b[0].max.y, 1.5);
    }

    #[test]
    fn scaled_a_million_times_it_is_hit_in_the_same_places() {
        let big: Vec<DVec2> = square().iter().map(|&p| p * 1e5).collect();
        let small: Vec<DVec2> = square().iter().map(|&p| p * 1e-4).collect();
        let a = Prism::new(Spline::Linear, Sweep::Linear, 0.0, 1e5, &big).unwrap();
        let b = Prism::new(Spline::Linear, Sweep::Linear, 0.0, 1e-4, &small).unwrap();
        let dir = DVec3::new(1.0, 0.1, 0.3).normalize();
        let ha = a
            .intersect(&Ray::new(DVec3::new(-3e5, 0.2e5, 0.1e5), dir), 0.0, 1e30)
            .unwrap();
        let hb = b
            .intersect(&Ray::new(DVec3::new(-3e-4, 0.2e-4, 0.1e-4), dir), 0.0, 1e30)
            .unwrap();
        assert!((ha.t / 1e5 - hb.t / 1e-4).abs() < 1e-12);
        assert_eq!(ha.normal, hb.normal);
    }
}
