//! Curves in a plane made of polynomial pieces, from points as POV-Ray's splines make them:
//! what `prism` sweeps and `lathe` turns. A piece is `(x(s), z(s))` for `s` in [0, 1], each a
//! polynomial of degree up to three (for a lathe, x is the radius and z the height).

use glam::DVec2;

use super::poly::{each_root_in, roots_in};

/// How the points make the curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spline {
    /// Straight lines between the points.
    Linear,
    /// Each piece a quadratic through two points, its slope at the first set by the points
    /// before and after it (half the chord from one to the other, as in a Catmull-Rom curve;
    /// measured from POV-Ray's images).
    Quadratic,
    /// Each piece a cubic through two points with the slopes at both set by their neighbours
    /// (Catmull-Rom).
    Cubic,
    /// Four points a piece: ends and two control points.
    Bezier,
}

impl Spline {
    /// The fewest points a prism of this spline takes.
    pub fn min_points(self) -> usize {
        match self {
            Spline::Linear => 3,
            Spline::Quadratic => 5,
            Spline::Cubic => 6,
            Spline::Bezier => 4,
        }
    }
}

/// One piece of the curve: `x(s)` and `z(s)`, ascending coefficients, for `s` in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Piece {
    pub(super) x: [f64; 4],
    pub(super) z: [f64; 4],
    /// Degree of the polynomials (1 for a straight line).
    pub(super) degree: usize,
    pub(super) min: DVec2,
    pub(super) max: DVec2,
    /// Whether the outside is to the right of the direction of travel (else to the left): set
    /// once the whole curve is known, from its middle.
    pub(super) outside_right: bool,
}

pub(super) fn eval(c: &[f64; 4], s: f64) -> f64 {
    ((c[3] * s + c[2]) * s + c[1]) * s + c[0]
}

pub(super) fn slope(c: &[f64; 4], s: f64) -> f64 {
    (3.0 * c[3] * s + 2.0 * c[2]) * s + c[1]
}

impl Piece {
    pub(super) fn new(x: [f64; 4], z: [f64; 4]) -> Piece {
        let degree = if x[3] != 0.0 || z[3] != 0.0 {
            3
        } else if x[2] != 0.0 || z[2] != 0.0 {
            2
        } else {
            1
        };
        let mut p = Piece {
            x,
            z,
            degree,
            min: DVec2::INFINITY,
            max: DVec2::NEG_INFINITY,
            outside_right: false,
        };
        // Exact bounds: the ends and where either coordinate turns.
        let mut ss = vec![0.0, 1.0];
        for c in [&x, &z] {
            roots_in(&[c[1], 2.0 * c[2], 3.0 * c[3]], 0.0, 1.0, &mut ss);
        }
        for s in ss {
            let q = p.at(s);
            p.min = p.min.min(q);
            p.max = p.max.max(q);
        }
        p
    }

    pub(super) fn line(a: DVec2, b: DVec2) -> Piece {
        Piece::new([a.x, b.x - a.x, 0.0, 0.0], [a.y, b.y - a.y, 0.0, 0.0])
    }

    /// From `b` to `c`, its slope at `b` half the chord from `a` to `c` (POV-Ray's quadratic
    /// spline, measured from its images).
    pub(super) fn quadratic(a: DVec2, b: DVec2, c: DVec2) -> Piece {
        let (k1, k2) = (0.5 * (c - a), 0.5 * (a + c) - b);
        Piece::new([b.x, k1.x, k2.x, 0.0], [b.y, k1.y, k2.y, 0.0])
    }

    /// From `b` to `c`, Catmull-Rom: the slopes half the chords from `a` to `c` and `b` to `d`.
    pub(super) fn cubic(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Piece {
        let k1 = 0.5 * (c - a);
        let k2 = a - 2.5 * b + 2.0 * c - 0.5 * d;
        let k3 = -0.5 * a + 1.5 * b - 1.5 * c + 0.5 * d;
        Piece::new([b.x, k1.x, k2.x, k3.x], [b.y, k1.y, k2.y, k3.y])
    }

    /// The Bézier cubic from `a` to `d` with control points `b` and `c`.
    pub(super) fn bezier(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Piece {
        let k1 = 3.0 * (b - a);
        let k2 = 3.0 * (a - 2.0 * b + c);
        let k3 = -a + 3.0 * b - 3.0 * c + d;
        Piece::new([a.x, k1.x, k2.x, k3.x], [a.y, k1.y, k2.y, k3.y])
    }

    /// How far `q` is from the piece: the nearest of 256 samples, then Newton's method on
    /// (C(s) - q) . C'(s). For tests of the shapes made from pieces, not for rays.
    pub(super) fn distance_to(&self, q: DVec2) -> f64 {
        let mut s = (0..=256)
            .map(|i| f64::from(i) / 256.0)
            .min_by(|&a, &b| {
                (self.at(a) - q)
                    .length_squared()
                    .total_cmp(&(self.at(b) - q).length_squared())
            })
            .unwrap_or(0.0);
        for _ in 0..20 {
            let (c, d, dd) = (self.at(s) - q, self.tangent(s), self.curvature(s));
            let h = d.dot(d) + c.dot(dd);
            if h == 0.0 {
                break;
            }
            s = (s - c.dot(d) / h).clamp(0.0, 1.0);
        }
        (self.at(s) - q).length()
    }

    /// The second derivative.
    pub(super) fn curvature(&self, s: f64) -> DVec2 {
        DVec2::new(
            6.0 * self.x[3] * s + 2.0 * self.x[2],
            6.0 * self.z[3] * s + 2.0 * self.z[2],
        )
    }

    pub(super) fn at(&self, s: f64) -> DVec2 {
        DVec2::new(eval(&self.x, s), eval(&self.z, s))
    }

    pub(super) fn tangent(&self, s: f64) -> DVec2 {
        DVec2::new(slope(&self.x, s), slope(&self.z, s))
    }

    /// Whether the segment from `a` to `b` misses the piece's bounds (padded by `pad`).
    pub(super) fn missed_by(&self, a: DVec2, b: DVec2, pad: f64) -> bool {
        let (lo, hi) = (self.min - pad, self.max + pad);
        let d = b - a;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for k in 0..2 {
            if d[k] == 0.0 {
                if a[k] < lo[k] || a[k] > hi[k] {
                    return true;
                }
            } else {
                let (u, v) = ((lo[k] - a[k]) / d[k], (hi[k] - a[k]) / d[k]);
                t0 = t0.max(u.min(v));
                t1 = t1.min(u.max(v));
            }
        }
        t0 > t1
    }

    /// Calls `f` on the parameters in [0, 1) where the piece meets the line `a x + b z + c = 0`.
    pub(super) fn meets(&self, a: f64, b: f64, c: f64, f: &mut impl FnMut(f64)) {
        let k: [f64; 4] = std::array::from_fn(|i| a * self.x[i] + b * self.z[i]);
        let coeffs = [k[0] + c, k[1], k[2], k[3]];
        // A root at s = 1 is the next piece's at s = 0: count it once.
        each_root_in(&coeffs[..=self.degree], 0.0, 1.0, |s| {
            if s < 1.0 {
                f(s);
            }
        });
    }

    /// How many times the half-line from `q` toward +x crosses the piece (half-open at the
    /// joints, so a crossing at a shared point counts once).
    pub(super) fn crossings_right_of(&self, q: DVec2) -> usize {
        if q.y < self.min.y || q.y > self.max.y || q.x > self.max.x {
            return 0;
        }
        if self.degree == 1 {
            let (a, b) = (self.at(0.0), self.at(1.0));
            if (a.y <= q.y) == (b.y <= q.y) {
                return 0;
            }
            let s = (q.y - a.y) / (b.y - a.y);
            return usize::from(a.x + s * (b.x - a.x) > q.x);
        }
        let c = [self.z[0] - q.y, self.z[1], self.z[2], self.z[3]];
        let mut n = 0;
        each_root_in(&c[..=self.degree], 0.0, 1.0, |s| {
            if s < 1.0 && eval(&self.x, s) > q.x {
                n += 1;
            }
        });
        n
    }
}

/// The pieces of an open curve through the points, as a lathe takes them: a linear spline's
/// n - 1 lines, a quadratic's n - 2 pieces (the first point only sets a slope), a cubic's n - 3
/// (the first and last only set slopes), a Bézier's n / 4.
pub(super) fn open_pieces(spline: Spline, p: &[DVec2]) -> Vec<Piece> {
    match spline {
        Spline::Linear => p.windows(2).map(|w| Piece::line(w[0], w[1])).collect(),
        Spline::Quadratic => p
            .windows(3)
            .map(|w| Piece::quadratic(w[0], w[1], w[2]))
            .collect(),
        Spline::Cubic => p
            .windows(4)
            .map(|w| Piece::cubic(w[0], w[1], w[2], w[3]))
            .collect(),
        Spline::Bezier => p
            .chunks_exact(4)
            .map(|w| Piece::bezier(w[0], w[1], w[2], w[3]))
            .collect(),
    }
}

/// Whether the pieces enclose `q`, by the even-odd rule along +x.
pub(super) fn encloses(pieces: &[Piece], q: DVec2) -> bool {
    pieces
        .iter()
        .map(|p| p.crossings_right_of(q))
        .sum::<usize>()
        % 2
        == 1
}

/// Makes the pieces of the curve from the points, as POV-Ray reads them: a sub-curve ends
/// where its first point comes again (a linear spline's last one is closed if it is not); a
/// quadratic sub-curve has a control point before its first, a cubic one also one after its
/// last; Bézier points come four to a piece.
pub(super) fn closed_pieces(spline: Spline, p: &[DVec2]) -> Vec<Piece> {
    let mut out = Vec::new();
    match spline {
        Spline::Linear => {
            let mut start = 0;
            let mut j = 0;
            while j + 1 < p.len() {
                out.push(Piece::line(p[j], p[j + 1]));
                if p[j + 1] == p[start] {
                    start = j + 2;
                    j += 2;
                } else {
                    j += 1;
                }
            }
            if start < p.len() && p[p.len() - 1] != p[start] {
                out.push(Piece::line(p[p.len() - 1], p[start]));
            }
        }
        Spline::Quadratic => {
            let mut first = 1;
            let mut j = 1;
            while j + 1 < p.len() {
                out.push(Piece::quadratic(p[j - 1], p[j], p[j + 1]));
                if p[j + 1] == p[first] {
                    first = j + 3;
                    j += 3;
                } else {
                    j += 1;
                }
            }
        }
        Spline::Cubic => {
            let mut first = 1;
            let mut j = 1;
            while j + 2 < p.len() {
                out.push(Piece::cubic(p[j - 1], p[j], p[j + 1], p[j + 2]));
                if p[j + 1] == p[first] {
                    first = j + 4;
                    j += 4;
                } else {
                    j += 1;
                }
            }
        }
        Spline::Bezier => {
            for q in p.chunks_exact(4) {
                out.push(Piece::bezier(q[0], q[1], q[2], q[3]));
            }
        }
    }
    out
}
