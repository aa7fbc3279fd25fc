//! The sphere sweep: `sphere_sweep { linear_spline | b_spline | cubic_spline n, <c1>, r1, ...
//! [tolerance T] }`, the solid a sphere makes moving along a curve while its radius changes.
//!
//! The spheres given are joined by segments: straight ones between neighbours for
//! `linear_spline` (n − 1 of them), and for the two cubic splines one segment per four
//! neighbours (n − 3): a uniform B-spline, which passes through none of the spheres, or a
//! Catmull-Rom curve, which passes through all but the first and the last (they only steer its
//! ends). A segment's centre and radius are polynomials in its parameter u ∈ [0, 1], the
//! radius interpolated as a fourth coordinate.
//!
//! Found as POV-Ray 3.7 finds it, since its images show how: every candidate crossing is
//! gathered, along the whole line of the ray, from
//! - the spheres at the segments' ends (the joints);
//! - the segments' envelopes: a point of the ray on the sphere S(u) that is also stationary in
//!   u. Taking t out of the two conditions leaves one polynomial in u (degree 2 for a straight
//!   segment, solved in closed form with POV-Ray's rule that a discriminant within 1e-10 of
//!   zero is a double root; 10 for a cubic one, found by the shared solver in `poly.rs` after a
//!   Bernstein test that its coefficients on [0, 1] do not all share a sign); for each root in
//!   [0, 1] a straight segment gives its one point (or, when the ray is almost square to the
//!   segment, both crossings of the sphere S(u)), a cubic one always both crossings of S(u);
//! - a cap at each end of each segment: the plane of the circle where the end sphere touches
//!   the envelope, inside that sphere.
//!
//! Sorted along the ray, the candidates go through a count of entries and exits (the first and
//! the last always kept) that drops the ones buried inside the solid; the rest, nearer than the
//! ray's start by more than the `tolerance` (a world length), are the crossings: solid geometry
//! gets them all. The normals are the spheres' (divided by the radius, so a negative radius
//! turns them inward) and the caps' planes'. POV-Ray's quirks are kept, so the images match:
//! a ray that misses the box of the given spheres (twice their radii for `cubic_spline`; a
//! negative radius turns its sphere's box inside out) sees nothing, though a Catmull-Rom curve
//! may overshoot it; the count can let a phantom point inside the solid through, and the
//! quadratic's double-root rule the odd speck in the air beside a straight segment; and a
//! point is inside only where it lies on some sphere S(u) of a segment, so the middle of a fat
//! tube is outside (POV-Ray's inside test, which difference, intersection and merge with a
//! sweep show as holes and phantom faces).
//!
//! What POV-Ray does not do, and changes nothing it finds: a cubic segment is solved only where
//! the line can meet its spheres, by the Bernstein coefficients of the squared distance of the
//! curve from the line less the squared radius on eighths of [0, 1] (every point a cubic
//! segment gives lies on a sphere S(u)); a segment the line meets nowhere is skipped whole.

use glam::{DMat3, DVec3};

use super::poly;
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// How the spheres are joined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepSpline {
    Linear,
    BSpline,
    Cubic,
}

impl SweepSpline {
    /// The fewest spheres the spline takes (POV-Ray's).
    pub fn min_spheres(self) -> usize {
        match self {
            SweepSpline::Linear => 2,
            SweepSpline::BSpline | SweepSpline::Cubic => 4,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            SweepSpline::Linear => "linear_spline",
            SweepSpline::BSpline => "b_spline",
            SweepSpline::Cubic => "cubic_spline",
        }
    }
}

/// POV-Ray's small numbers: a sphere's discriminant, a cap plane seen edge on.
const EPSILON: f64 = 1e-10;
/// Crossings this far along the ray, either way, are dropped.
const MAX_DISTANCE: f64 = 1e7;
/// Leading coefficients below this (absolute) are dropped before solving, as POV-Ray drops them.
const SMALL_ENOUGH: f64 = 1e-10;
/// A straight segment seen more square than this (|2 D · Δc|) takes the sphere path.
const SQUARE_ON: f64 = 1e-4;

/// One segment: centre `c[0] + c[1] u + c[2] u² + c[3] u³`, radius likewise.
#[derive(Clone, Debug, PartialEq)]
struct Segment {
    c: [DVec3; 4],
    r: [f64; 4],
    /// Holds every sphere S(u), u ∈ [0, 1] (from the convex hull of the curve's Bernstein
    /// points, grown by the largest radius): a line that misses it crosses nothing of the
    /// segment, its joint or its caps.
    hull: Aabb,
}

impl Segment {
    fn centre(&self, u: f64) -> DVec3 {
        ((self.c[3] * u + self.c[2]) * u + self.c[1]) * u + self.c[0]
    }

    fn radius(&self, u: f64) -> f64 {
        ((self.r[3] * u + self.r[2]) * u + self.r[1]) * u + self.r[0]
    }

    fn centre_slope(&self, u: f64) -> DVec3 {
        (self.c[3] * (3.0 * u) + self.c[2] * 2.0) * u + self.c[1]
    }

    fn radius_slope(&self, u: f64) -> f64 {
        (self.r[3] * (3.0 * u) + self.r[2] * 2.0) * u + self.r[1]
    }
}

/// A candidate crossing, before the count.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    t: f64,
    normal: DVec3,
    segment: u32,
}

/// A segment along a ray: `F(t, u) = |O + t D - c(u)|² - r(u)² = t² + B(u) t + A(u)`.
struct Along {
    /// Ascending coefficients in u, the first `2 n + 1` and `n + 1` used (n the degree).
    a: [f64; 7],
    b: [f64; 4],
    n: usize,
}

impl Along {
    fn new(s: &Segment, o: DVec3, d: DVec3, n: usize) -> Along {
        // O - c(u) = Σ e_k u^k.
        let e = [o - s.c[0], -s.c[1], -s.c[2], -s.c[3]];
        let mut a = [0.0; 7];
        let mut b = [0.0; 4];
        for j in 0..=n {
            b[j] = 2.0 * d.dot(e[j]);
            for k in 0..=n {
                a[j + k] += e[j].dot(e[k]) - s.r[j] * s.r[k];
            }
        }
        Along { a, b, n }
    }

    /// Where along the segment the line can meet its spheres S(u): outside this range of u,
    /// `A - B² / 4` (the squared distance of c(u) from the line less r(u)²) is above zero by
    /// its Bernstein coefficients on eighths of [0, 1]. `None`: the line misses every sphere.
    fn reach(&self) -> Option<(f64, f64)> {
        let m = 2 * self.n;
        let mut q = self.a;
        mul_add(&self.b[..=self.n], &self.b[..=self.n], -0.25, &mut q);
        let mut whole = [0.0; 7];
        for (w, b) in whole.iter_mut().zip(bernstein(&q[..=m])) {
            *w = b;
        }
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        reach_in(&whole[..=m], 0.0, 1.0, 3, &mut lo, &mut hi);
        (lo <= hi).then_some((lo, hi))
    }

    /// Calls `f(t, normal)` on the crossings of the segment's envelope.
    fn envelope(
        &self,
        s: &Segment,
        reach: (f64, f64),
        o: DVec3,
        d: DVec3,
        mut f: impl FnMut(f64, DVec3),
    ) {
        let n = self.n;
        let (a, b) = (&self.a[..=2 * n], &self.b[..=n]);
        let mut da = [0.0; 6];
        for m in 0..2 * n {
            da[m] = (m + 1) as f64 * a[m + 1];
        }
        let mut db = [0.0; 3];
        for k in 0..n {
            db[k] = (k + 1) as f64 * b[k + 1];
        }
        let (da, db) = (&da[..2 * n], &db[..n]);
        // G = A'² - A'B'B + B'²A: zero where F and ∂F/∂u are (t = -A'/B').
        let mut g = [0.0; 11];
        let mut dadb = [0.0; 8];
        let mut dbdb = [0.0; 5];
        mul_add(da, da, 1.0, &mut g);
        mul_add(da, db, 1.0, &mut dadb);
        mul_add(&dadb[..3 * n - 1], b, -1.0, &mut g);
        mul_add(db, db, 1.0, &mut dbdb);
        mul_add(&dbdb[..2 * n - 1], a, 1.0, &mut g);
        let g = &g[..4 * n - 1];
        let direct = n == 1 && db[0].abs() > SQUARE_ON;
        roots_in_unit(g, n == 3, reach, |u| {
            if direct {
                let t = -eval(da, u) / db[0];
                if t.abs() < MAX_DISTANCE {
                    let x = o + d * t;
                    if let Some(normal) = (x - s.centre(u)).try_normalize() {
                        f(t, normal);
                    }
                }
            } else {
                sphere_crossings(o, d, s.centre(u), s.radius(u), &mut f);
            }
        });
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct SphereSweep {
    spline: SweepSpline,
    segments: Vec<Segment>,
    /// The spheres at the segments' starts and at the last one's end.
    joints: Vec<(DVec3, f64)>,
    /// POV-Ray's box of the given spheres; inside out along an axis where radii are negative.
    clip: Aabb,
    /// The least distance a crossing is reported at, in world units.
    pub tolerance: f64,
    /// The linear part of the object-to-world transform, where the tolerance is measured.
    to_world: DMat3,
}

impl SphereSweep {
    /// The sweep through `spheres` (centre, radius); `None` when there are fewer than the
    /// spline takes.
    pub fn new(spline: SweepSpline, spheres: &[(DVec3, f64)], tolerance: f64) -> Option<Self> {
        if spheres.len() < spline.min_spheres() {
            return None;
        }
        let segments: Vec<Segment> = match spline {
            SweepSpline::Linear => spheres
                .windows(2)
                .map(|w| {
                    let ((p0, r0), (p1, r1)) = (w[0], w[1]);
                    segment(
                        [p0, p1 - p0, DVec3::ZERO, DVec3::ZERO],
                        [r0, r1 - r0, 0.0, 0.0],
                    )
                })
                .collect(),
            SweepSpline::BSpline | SweepSpline::Cubic => spheres
                .windows(4)
                .map(|w| {
                    let p = [w[0].0, w[1].0, w[2].0, w[3].0];
                    let q = [w[0].1, w[1].1, w[2].1, w[3].1];
                    if spline == SweepSpline::Cubic {
                        segment(catmull_rom(p), catmull_rom(q))
                    } else {
                        segment(b_spline(p), b_spline(q))
                    }
                })
                .collect(),
        };
        let mut joints: Vec<(DVec3, f64)> = segments.iter().map(|s| (s.c[0], s.r[0])).collect();
        let last = segments.last().expect("at least one segment");
        joints.push((last.centre(1.0), last.radius(1.0)));
        let s = if spline == SweepSpline::Cubic {
            2.0
        } else {
            1.0
        };
        let mut clip = Aabb::EMPTY;
        for &(p, r) in spheres {
            clip.min = clip.min.min(p - DVec3::splat(s * r));
            clip.max = clip.max.max(p + DVec3::splat(s * r));
        }
        Some(SphereSweep {
            spline,
            segments,
            joints,
            clip,
            tolerance,
            to_world: DMat3::IDENTITY,
        })
    }

    /// The sweep as drawn through `to_world`, which its tolerance is measured in; `None` if
    /// it is already.
    pub fn seen_through(&self, to_world: &super::transform::Transform) -> Option<SphereSweep> {
        let m = to_world.fwd.matrix3;
        (m != self.to_world).then(|| SphereSweep {
            to_world: m,
            ..self.clone()
        })
    }

    /// The spheres the sweep passes through at its joints: for a linear spline the ones given.
    pub fn joints(&self) -> &[(DVec3, f64)] {
        &self.joints
    }

    /// The polynomial degree of the segments' curves.
    fn degree(&self) -> usize {
        match self.spline {
            SweepSpline::Linear => 1,
            _ => 3,
        }
    }

    /// Whether the ray meets POV-Ray's box (ahead of its start, or from inside it).
    fn meets_box(&self, ray: &Ray) -> bool {
        let (mut near, mut far) = (0.0f64, f64::INFINITY);
        for a in 0..3 {
            let (lo, hi, o, d) = (
                self.clip.min[a],
                self.clip.max[a],
                ray.origin[a],
                ray.dir[a],
            );
            if lo > hi {
                return false;
            }
            if d == 0.0 {
                if o < lo || o > hi {
                    return false;
                }
                continue;
            }
            let (t0, t1) = ((lo - o) / d, (hi - o) / d);
            near = near.max(t0.min(t1));
            far = far.min(t0.max(t1));
            if near > far {
                return false;
            }
        }
        true
    }

    /// Every crossing the count keeps, nearer than the tolerance or not, ascending.
    fn candidates(&self, ray: &Ray, out: &mut Vec<Candidate>) {
        out.clear();
        if !self.meets_box(ray) {
            return;
        }
        let (o, d) = (ray.origin, ray.dir);
        let last = self.segments.len() - 1;
        let capacity = 2 * (self.joints.len() + last + 1) + 64;
        let cubic = self.spline != SweepSpline::Linear;
        for (i, s) in self.segments.iter().enumerate() {
            // A line that misses every sphere S(u) of a cubic segment crosses nothing of it:
            // not its envelope (every point found is on a sphere S(u)), not its joint, not its
            // caps (they lie inside its end spheres). A straight segment is cheap and always
            // solved: a root POV-Ray's quadratic rule makes of a discriminant just below zero
            // gives a point off the spheres, a speck in the air that POV-Ray's images show.
            if cubic && !line_meets(&s.hull, o, d) {
                continue;
            }
            let along = Along::new(s, o, d, self.degree());
            let reach = if cubic {
                along.reach()
            } else {
                Some((0.0, 1.0))
            };
            let Some(reach) = reach else {
                continue;
            };
            let segment = i as u32;
            // The joint that starts the segment, and the one that ends the last.
            for j in if i == last { i..i + 2 } else { i..i + 1 } {
                let (c, r) = self.joints[j];
                sphere_crossings(o, d, c, r, |t, normal| {
                    out.push(Candidate { t, normal, segment })
                });
            }
            // The caps.
            for (u, side) in [(0.0, -1.0), (1.0, 1.0)] {
                let (c, r) = (s.centre(u), s.radius(u));
                let (dc, dr) = (s.centre_slope(u), s.radius_slope(u));
                let facing = d.dot(dc);
                if facing.abs() <= EPSILON {
                    continue;
                }
                let t = -((o - c).dot(dc) + r * dr) / facing;
                if t.abs() >= MAX_DISTANCE {
                    continue;
                }
                let x = o + d * t;
                if (x - c).length_squared() < r * r {
                    let normal = dc.normalize() * side;
                    out.push(Candidate { t, normal, segment });
                }
            }
            // The envelope.
            let start = out.len();
            along.envelope(s, reach, o, d, |t, normal| {
                out.push(Candidate { t, normal, segment })
            });
            if out.len() > capacity {
                // POV-Ray drops the segment's batch where it would overflow its list.
                out.truncate(start);
            }
        }
        out.sort_by(|a, b| a.t.total_cmp(&b.t));
        // The count: the first and the last always stay; between them an entry stays only
        // from outside (k == 0), an exit only to outside (k == 1).
        let len = out.len();
        if len > 2 {
            let (mut k, mut w) = (1i32, 1);
            for r in 1..len - 1 {
                let c = out[r];
                let keep = if c.normal.dot(d) < 0.0 {
                    k += 1;
                    k == 1
                } else {
                    k -= 1;
                    k == 0
                };
                if keep {
                    out[w] = c;
                    w += 1;
                }
            }
            out[w] = out[len - 1];
            out.truncate(w + 1);
        }
    }

    fn each(&self, ray: &Ray, f: &mut impl FnMut(LocalHit)) {
        let mut found = Vec::new();
        self.candidates(ray, &mut found);
        // The tolerance is a world length: t in world units is t times the length of the
        // direction taken to the world.
        let per_unit = (self.to_world * ray.dir).length();
        for c in found {
            if c.t * per_unit > self.tolerance {
                // POV-Ray's normal, made unit (`(X - c) / r` is, to the rounding of X).
                let normal = c.normal.normalize_or(c.normal);
                f(LocalHit::new(
                    c.t,
                    ray.at(c.t),
                    normal,
                    glam::DVec2::ZERO,
                    c.segment,
                ));
            }
        }
    }

    /// How far `p` is from the surface of the union of the swept balls, about (for tests of
    /// the intersection): the least over every sphere S(u) of the signed distance from its
    /// surface (negative inside, so a buried point is off too), made positive.
    pub fn residual(&self, p: DVec3) -> f64 {
        let mut best = f64::INFINITY;
        for s in &self.segments {
            let h = |u: f64| (p - s.centre(u)).length() - s.radius(u);
            const STEPS: usize = 64;
            let (mut lo_u, mut lo_h) = (0.0, h(0.0));
            for i in 1..=STEPS {
                let u = i as f64 / STEPS as f64;
                if h(u) < lo_h {
                    (lo_u, lo_h) = (u, h(u));
                }
            }
            // Golden-section search about the best sample.
            let (mut a, mut b) = (
                (lo_u - 1.0 / STEPS as f64).max(0.0),
                (lo_u + 1.0 / STEPS as f64).min(1.0),
            );
            let phi = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..80 {
                let (x1, x2) = (b - phi * (b - a), a + phi * (b - a));
                if h(x1) < h(x2) {
                    b = x2;
                } else {
                    a = x1;
                }
            }
            best = best.min(lo_h).min(h(0.5 * (a + b)));
        }
        best.abs()
    }
}

/// A segment from its coefficients, with the box that holds it.
fn segment(c: [DVec3; 4], r: [f64; 4]) -> Segment {
    // The Bernstein points of a cubic (a straight segment's are its ends and two between).
    let bern = |k: [f64; 4]| {
        [
            k[0],
            k[0] + k[1] / 3.0,
            k[0] + (2.0 * k[1] + k[2]) / 3.0,
            k[0] + k[1] + k[2] + k[3],
        ]
    };
    let widest = bern(r).iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let [x, y, z] = [0, 1, 2].map(|a| bern(c.map(|k| k[a])));
    let mut hull = Aabb::from_points((0..4).map(|i| DVec3::new(x[i], y[i], z[i])));
    let pad = widest + 1e-9 * (hull.extent().max_element() + widest) + 1e-300;
    hull.min -= DVec3::splat(pad);
    hull.max += DVec3::splat(pad);
    Segment { c, r, hull }
}

/// The Catmull-Rom piece from `p[1]` to `p[2]`, as coefficients of 1, u, u², u³.
fn catmull_rom<T>(p: [T; 4]) -> [T; 4]
where
    T: Copy
        + std::ops::Add<Output = T>
        + std::ops::Sub<Output = T>
        + std::ops::Mul<f64, Output = T>,
{
    [
        p[1],
        (p[2] - p[0]) * 0.5,
        (p[0] * 2.0 - p[1] * 5.0 + p[2] * 4.0 - p[3]) * 0.5,
        (p[1] * 3.0 - p[0] - p[2] * 3.0 + p[3]) * 0.5,
    ]
}

/// The uniform cubic B-spline piece over `p`, as coefficients of 1, u, u², u³.
fn b_spline<T>(p: [T; 4]) -> [T; 4]
where
    T: Copy
        + std::ops::Add<Output = T>
        + std::ops::Sub<Output = T>
        + std::ops::Mul<f64, Output = T>,
{
    [
        (p[0] + p[1] * 4.0 + p[2]) * (1.0 / 6.0),
        (p[2] - p[0]) * 0.5,
        (p[0] - p[1] * 2.0 + p[2]) * 0.5,
        (p[1] * 3.0 - p[0] - p[2] * 3.0 + p[3]) * (1.0 / 6.0),
    ]
}

/// `out += sign * a * b` (ascending coefficients).
fn mul_add(a: &[f64], b: &[f64], sign: f64, out: &mut [f64]) {
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] += sign * x * y;
        }
    }
}

fn eval(c: &[f64], u: f64) -> f64 {
    c.iter().rev().fold(0.0, |v, &k| v * u + k)
}

/// Whether the line through `o` along `d` (either way, within POV-Ray's distance) meets `b`.
fn line_meets(b: &Aabb, o: DVec3, d: DVec3) -> bool {
    let (mut near, mut far) = (-MAX_DISTANCE, MAX_DISTANCE);
    for a in 0..3 {
        if d[a] == 0.0 {
            if o[a] < b.min[a] || o[a] > b.max[a] {
                return false;
            }
            continue;
        }
        let (t0, t1) = ((b.min[a] - o[a]) / d[a], (b.max[a] - o[a]) / d[a]);
        near = near.max(t0.min(t1));
        far = far.min(t0.max(t1));
        if near > far {
            return false;
        }
    }
    true
}

/// The ray's crossings of the sphere at `c` of radius `r` by POV-Ray's rules: none of a sphere
/// behind a start outside it, none within 1e-10 of grazing it, both otherwise (behind the start
/// too when it is inside), the normal `(X - c) / r`.
fn sphere_crossings(o: DVec3, d: DVec3, c: DVec3, r: f64, mut f: impl FnMut(f64, DVec3)) {
    let to = c - o;
    let along = to.dot(d);
    let (dd, rr) = (to.length_squared(), r * r);
    if dd >= rr && along < EPSILON {
        return;
    }
    let h2 = rr - dd + along * along;
    if h2 > EPSILON {
        let h = h2.sqrt();
        for t in [along - h, along + h] {
            if t.abs() < MAX_DISTANCE {
                f(t, (o + d * t - c) / r);
            }
        }
    }
}

/// The weights taking powers to Bernstein coefficients on [0, 1]: the k-th coefficient of a
/// polynomial of degree n is the sum over i ≤ k of C(k, i) / C(n, i) times its i-th power's.
const TO_BERNSTEIN: [[[f64; 11]; 11]; 11] = {
    let mut binomial = [[0.0; 11]; 11];
    let mut n = 0;
    while n < 11 {
        binomial[n][0] = 1.0;
        let mut k = 1;
        while k <= n {
            binomial[n][k] = binomial[n - 1][k - 1] + if k < n { binomial[n - 1][k] } else { 0.0 };
            k += 1;
        }
        n += 1;
    }
    let mut w = [[[0.0; 11]; 11]; 11];
    let mut n = 0;
    while n < 11 {
        let mut k = 0;
        while k <= n {
            let mut i = 0;
            while i <= k {
                w[n][k][i] = binomial[k][i] / binomial[n][i];
                i += 1;
            }
            k += 1;
        }
        n += 1;
    }
    w
};

/// The Bernstein coefficients on [0, 1] of `c` (ascending powers, at most degree 10).
fn bernstein(c: &[f64]) -> impl Iterator<Item = f64> + '_ {
    let w = &TO_BERNSTEIN[c.len() - 1];
    w[..c.len()]
        .iter()
        .enumerate()
        .map(move |(k, row)| row[..=k].iter().zip(c).map(|(w, c)| w * c).sum())
}

/// Widens `[lo, hi]` over the pieces of `[a, b]`, halved `depth` times, where the polynomial
/// of Bernstein coefficients `c` on `[a, b]` may be at or below zero.
fn reach_in(c: &[f64], a: f64, b: f64, depth: u32, lo: &mut f64, hi: &mut f64) {
    if c.iter().all(|&v| v > 0.0) || (a >= *lo && b <= *hi) {
        return;
    }
    if depth == 0 {
        *lo = lo.min(a);
        *hi = hi.max(b);
        return;
    }
    // de Casteljau at the middle: the left half's coefficients down one side of the
    // triangle, the right half's up the other.
    let m = c.len();
    let (mut left, mut right, mut row) = ([0.0; 7], [0.0; 7], [0.0; 7]);
    row[..m].copy_from_slice(c);
    for k in 0..m {
        left[k] = row[0];
        right[m - 1 - k] = row[m - 1 - k];
        for i in 0..m - 1 - k {
            row[i] = 0.5 * (row[i] + row[i + 1]);
        }
    }
    let mid = 0.5 * (a + b);
    reach_in(&left[..m], a, mid, depth - 1, lo, hi);
    reach_in(&right[..m], mid, b, depth - 1, lo, hi);
}

/// Whether the Bernstein coefficients of `c` on [0, 1] all share a sign, zero counting as
/// either: then it has no root inside.
fn one_signed_on_unit(c: &[f64]) -> bool {
    let (mut pos, mut neg) = (false, false);
    for b in bernstein(c) {
        pos |= b > 0.0;
        neg |= b < 0.0;
        if pos && neg {
            return false;
        }
    }
    true
}

/// Calls `f` on the roots of `c` (ascending coefficients) in [0, 1], as POV-Ray's solver finds
/// them: after the Bernstein test where `bernstein`, leading coefficients below 1e-10 dropped,
/// a line or a quadratic in closed form (a discriminant within 1e-10 of zero one double root),
/// anything higher by the shared solver.
fn roots_in_unit(c: &[f64], bernstein: bool, within: (f64, f64), mut f: impl FnMut(f64)) {
    if bernstein && one_signed_on_unit(c) {
        return;
    }
    let mut len = c.len();
    while len > 0 && c[len - 1].abs() < SMALL_ENOUGH {
        len -= 1;
    }
    let c = &c[..len];
    let mut keep = |u: f64| {
        if (0.0..=1.0).contains(&u) {
            f(u);
        }
    };
    match len {
        0 | 1 => {}
        2 => keep(-c[0] / c[1]),
        3 => {
            let (b, k) = (c[1] / c[2], c[0] / c[2]);
            let disc = b * b - 4.0 * k;
            if disc.abs() < EPSILON {
                keep(-0.5 * b);
            } else if disc > 0.0 {
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                let (u0, u1) = (q, k / q);
                keep(u0.min(u1));
                keep(u0.max(u1));
            }
        }
        _ => poly::each_root_in(c, within.0, within.1, keep),
    }
}

impl Primitive for SphereSweep {
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        Crossings::nearest_of(|f| self.each(ray, &mut |h| f(h)), tmin, tmax)
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.each(ray, &mut |h| f(h));
    }

    /// POV-Ray's test, kept: on some sphere S(u) of some segment, u ∈ [0, 1] (inside one of
    /// the segment's spheres and outside another), so a point inside every sphere of its
    /// segments (the middle of a fat tube) is outside.
    fn inside(&self, p: DVec3) -> bool {
        let n = self.degree();
        self.segments.iter().any(|s| {
            if p.cmplt(s.hull.min).any() || p.cmpgt(s.hull.max).any() {
                return false;
            }
            // |p - c(u)|² - r(u)², in powers of u.
            let e = [p - s.c[0], -s.c[1], -s.c[2], -s.c[3]];
            let mut g = [0.0; 7];
            for j in 0..=n {
                for k in 0..=n {
                    g[j + k] += e[j].dot(e[k]) - s.r[j] * s.r[k];
                }
            }
            let mut on = false;
            roots_in_unit(&g[..=2 * n], n == 3, (0.0, 1.0), |_| on = true);
            on
        })
    }

    /// POV-Ray's box of the given spheres; a point where it is inside out (the sweep is never
    /// seen).
    fn bounds(&self) -> Aabb {
        let b = self.clip;
        if b.is_empty() {
            let c = (b.min + b.max) * 0.5;
            Aabb::new(c, c)
        } else {
            b
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    fn l1() -> SphereSweep {
        let s = [
            (v(-2.0, 0.0, 0.0), 0.5),
            (v(0.0, 0.0, 0.0), 1.0),
            (v(2.0, 1.0, 0.0), 0.3),
        ];
        SphereSweep::new(SweepSpline::Linear, &s, 1e-6).unwrap()
    }

    fn five(spline: SweepSpline) -> SphereSweep {
        let s = [
            (v(-3.0, 0.0, 0.0), 0.5),
            (v(-1.0, 1.0, 0.0), 0.6),
            (v(1.0, -1.0, 0.0), 0.4),
            (v(3.0, 0.0, 0.0), 0.5),
            (v(4.0, 2.0, 0.0), 0.3),
        ];
        SphereSweep::new(spline, &s, 1e-6).unwrap()
    }

    /// POV-Ray's `trace()`: the nearest hit past its 1e-4, or none.
    fn trace(s: &SphereSweep, o: DVec3, d: DVec3) -> Option<(DVec3, DVec3)> {
        s.intersect(&Ray::new(o, d.normalize()), 1e-4, f64::INFINITY)
            .map(|h| (h.point, h.normal))
    }

    #[track_caller]
    fn check(s: &SphereSweep, o: DVec3, d: DVec3, want: Option<(DVec3, DVec3)>) {
        check_to(s, o, d, want, 1e-9);
    }

    /// POV-Ray's normal at a point it finds by the sphere path of a cubic segment is off by a
    /// few 1e-8: its solver stops short of the root u, to which the point is blind but the
    /// normal, `(X - c(u)) / r(u)`, is not. Prism's is the exact one (checked to 50 digits for
    /// the first case below).
    const POV_ROOT: f64 = 1e-7;

    #[track_caller]
    fn check_to(s: &SphereSweep, o: DVec3, d: DVec3, want: Option<(DVec3, DVec3)>, normal: f64) {
        let got = trace(s, o, d);
        match (got, want) {
            (None, None) => {}
            (Some((p, n)), Some((wp, wn))) => {
                assert!((p - wp).length() < 1e-9, "point {p} want {wp}");
                assert!((n - wn).length() < normal, "normal {n} want {wn}");
            }
            _ => panic!("got {got:?}, want {want:?}"),
        }
    }

    #[test]
    fn linear_matches_povray_trace() {
        let s = l1();
        let down = v(0.0, 0.0, -1.0);
        // A joint sphere.
        check(
            &s,
            v(-2.2, 0.1, 5.0),
            down,
            Some((v(-2.2, 0.1, 0.447213595500), v(-0.4, 0.2, 0.894427191000))),
        );
        // Square to a segment: the sphere path.
        check(
            &s,
            v(-1.0, 0.3, 5.0),
            down,
            Some((
                v(-1.0, 0.3, 0.714142842854),
                v(-0.25, 0.375, 0.892678553568),
            )),
        );
        check(
            &s,
            v(0.5, 0.2, 5.0),
            down,
            Some((
                v(0.5, 0.2, 0.874889920222),
                v(0.301682692308, 0.096634615385, 0.948498447163),
            )),
        );
        check(
            &s,
            v(1.5, 0.9, 5.0),
            down,
            Some((
                v(1.5, 0.9, 0.458813663514),
                v(0.160792951542, 0.378414096916, 0.911563710329),
            )),
        );
        check(
            &s,
            v(-10.0, 0.05, 0.01),
            v(1.0, 0.0, 0.0),
            Some((
                v(-2.497393204618, 0.05, 0.01),
                v(-0.994786409236, 0.1, 0.02),
            )),
        );
        // The direct path.
        check(
            &s,
            v(10.0, 0.3, 0.02),
            v(-1.0, 0.0, 0.0),
            Some((
                v(1.720450720365, 0.3, 0.02),
                v(0.704397291382, -0.708794582765, 0.037877372353),
            )),
        );
        check(
            &s,
            v(0.3, 5.0, 0.1),
            v(0.0, -1.0, 0.0),
            Some((
                v(0.3, 1.048575865958, 0.1),
                v(-0.141485223971, 0.982970447942, 0.117264785295),
            )),
        );
        check(
            &s,
            v(3.0, 4.0, 3.0),
            v(-0.6, -0.8, -0.5),
            Some((
                v(0.381192909359, 0.508257212479, 0.817660757799),
                v(0.140587993321, 0.418824013359, 0.897118421374),
            )),
        );
    }

    #[test]
    fn b_spline_matches_povray_trace() {
        let s = five(SweepSpline::BSpline);
        let down = v(0.0, 0.0, -1.0);
        assert!((s.joints()[0].0 - v(-1.0, 0.5, 0.0)).length() < 1e-12);
        assert!((s.joints()[0].1 - 0.55).abs() < 1e-12);
        check(&s, v(-2.2, 0.1, 5.0), down, None);
        check_to(
            &s,
            v(-1.0, 0.3, 5.0),
            down,
            Some((
                v(-1.0, 0.3, 0.513679445249),
                v(-0.068364577598, -0.346251087780, 0.935647619962),
            )),
            POV_ROOT,
        );
        check_to(
            &s,
            v(0.5, 0.2, 5.0),
            down,
            Some((
                v(0.5, 0.2, 0.216399169502),
                v(0.503861489710, 0.739183264630, 0.446913526846),
            )),
            POV_ROOT,
        );
        check(&s, v(1.5, 0.9, 5.0), down, None);
        check(
            &s,
            v(-10.0, 0.05, 0.01),
            v(1.0, 0.0, 0.0),
            Some((
                v(-1.316069612586, 0.05, 0.01),
                v(-0.574672022883, -0.818181818182, 0.018181818182),
            )),
        );
        check(
            &s,
            v(10.0, 0.3, 0.02),
            v(-1.0, 0.0, 0.0),
            Some((
                v(3.262660973047, 0.3, 0.02),
                v(0.954061421586, 0.296296296296, 0.044444444444),
            )),
        );
        check(
            &s,
            v(0.3, 5.0, 0.1),
            v(0.0, -1.0, 0.0),
            Some((
                v(0.3, 0.387942059761, 0.1),
                v(0.563337880229, 0.801535880512, 0.200476095710),
            )),
        );
        check(
            &s,
            v(3.0, 4.0, 3.0),
            v(-0.6, -0.8, -0.5),
            Some((
                v(0.000834536605, 0.001112715473, 0.500695447171),
                v(0.046399936720, -0.025737683289, 0.998591316571),
            )),
        );
    }

    #[test]
    fn cubic_spline_matches_povray_trace() {
        let s = five(SweepSpline::Cubic);
        let down = v(0.0, 0.0, -1.0);
        check(&s, v(-1.0, 0.3, 5.0), down, None);
        check(&s, v(0.5, 0.2, 5.0), down, None);
        check(
            &s,
            v(-10.0, 0.05, 0.01),
            v(1.0, 0.0, 0.0),
            Some((
                v(-0.709829093600, 0.05, 0.01),
                v(-0.733318005846, -0.679635249359, 0.018456167823),
            )),
        );
        check(
            &s,
            v(10.0, 0.3, 0.02),
            v(-1.0, 0.0, 0.0),
            Some((v(3.399499687109, 0.3, 0.02), v(0.798999374218, 0.6, 0.04))),
        );
        check(
            &s,
            v(0.3, 5.0, 0.1),
            v(0.0, -1.0, 0.0),
            Some((
                v(0.3, 0.448530491016, 0.1),
                v(0.834649710992, 0.515858007986, 0.193003563536),
            )),
        );
        check(
            &s,
            v(3.0, 4.0, 3.0),
            v(-0.6, -0.8, -0.5),
            Some((
                v(0.002056908463, 0.002742544617, 0.501714090385),
                v(0.052828064514, -0.061560656724, 0.996704309785),
            )),
        );
    }

    #[test]
    fn rays_from_inside_leave_through_the_far_side() {
        let l2 = [(v(0.0, 0.0, 0.0), 1.0), (v(1.0, 0.0, 0.0), 1.0)];
        let l2 = SphereSweep::new(SweepSpline::Linear, &l2, 1e-6).unwrap();
        check(
            &l2,
            v(0.5, 0.0, 0.0),
            v(0.0, 1.0, 0.0),
            Some((v(0.5, 1.0, 0.0), v(0.0, 1.0, 0.0))),
        );
        check(
            &l2,
            v(0.5, 0.3, 0.2),
            v(0.3, 0.4, -0.5),
            Some((
                v(0.922618375658, 0.863491167545, -0.504363959431),
                v(0.0, 0.863491167545, -0.504363959431),
            )),
        );
        // The inside test: only on some sphere of the segment.
        for (p, inside) in [
            (v(0.5, 0.0, 0.0), false),
            (v(0.5, 0.5, 0.0), false),
            (v(0.5, 0.0, 0.1), false),
            (v(0.5, 0.9, 0.0), true),
            (v(-0.5, 0.0, 0.0), true),
            (v(1.5, 0.0, 0.0), true),
            (v(0.5, 1.1, 0.0), false),
        ] {
            assert_eq!(l2.inside(p), inside, "{p}");
        }
        // A straight b-spline: its one segment from x = 1 to 2.
        let b3: Vec<_> = (0..4).map(|i| (v(f64::from(i), 0.0, 0.0), 1.0)).collect();
        let b3 = SphereSweep::new(SweepSpline::BSpline, &b3, 1e-6).unwrap();
        check(
            &b3,
            v(-5.0, 0.0, 0.1),
            v(1.0, 0.0, 0.0),
            Some((v(0.005012562893, 0.0, 0.1), v(-0.994987437107, 0.0, 0.1))),
        );
        check(
            &b3,
            v(-3.0, 2.0, 0.3),
            v(1.0, -0.7, 0.0),
            Some((
                v(0.056302859022, -0.139412001316, 0.3),
                v(-0.943697140978, -0.139412001316, 0.3),
            )),
        );
        assert!(!b3.inside(v(1.5, 0.0, 0.0)) && !b3.inside(v(1.5, 0.8, 0.0)));
    }

    #[test]
    fn a_point_and_a_sphere_inside_another() {
        let tip = [(v(0.0, 0.0, 0.0), 1.0), (v(2.0, 0.0, 0.0), 0.0)];
        let tip = SphereSweep::new(SweepSpline::Linear, &tip, 1e-6).unwrap();
        check(
            &tip,
            v(5.0, 0.05, 0.01),
            v(-1.0, 0.0, 0.0),
            Some((
                v(1.911682391337, 0.05, 0.01),
                v(0.5, 0.849207775608, 0.169841555122),
            )),
        );
        let big = [(v(0.0, 0.0, 0.0), 2.0), (v(1.0, 0.0, 0.0), 0.5)];
        let big = SphereSweep::new(SweepSpline::Linear, &big, 1e-6).unwrap();
        let (p, n) = trace(&big, v(3.0, 3.0, 3.0), v(-1.0, -1.0, -1.0)).unwrap();
        assert!((p - DVec3::splat(1.154700538379)).length() < 1e-9, "{p}");
        assert!((n - DVec3::splat(1.0 / 3f64.sqrt())).length() < 1e-9, "{n}");
    }

    #[test]
    fn the_box_of_the_spheres_clips_what_overshoots_it() {
        // A Catmull-Rom dip below its box (y ≥ -0.2) to y ≈ -1.25.
        let c2 = [
            (v(0.0, 10.0, 0.0), 0.1),
            (v(0.0, 0.0, 0.0), 0.1),
            (v(1.0, 0.0, 0.0), 0.1),
            (v(1.0, 10.0, 0.0), 0.1),
        ];
        let c2 = SphereSweep::new(SweepSpline::Cubic, &c2, 1e-6).unwrap();
        let (p, _) = trace(&c2, v(0.5, -5.0, 0.0), v(0.0, 1.0, 0.0)).expect("crosses the box");
        assert!((p.y + 1.35).abs() < 0.01, "{p}");
        assert!(trace(&c2, v(-5.0, -1.2, 0.0), v(1.0, 0.0, 0.0)).is_none());
        // A negative radius turns its sphere's box inside out: x from 1 to 3.
        let neg = [(v(0.0, 0.0, 0.0), -1.0), (v(2.0, 0.0, 0.0), 1.0)];
        let neg = SphereSweep::new(SweepSpline::Linear, &neg, 1e-6).unwrap();
        assert!(trace(&neg, v(0.0, 0.0, 5.0), v(0.0, 0.0, -1.0)).is_none());
        assert!(trace(&neg, v(0.5, 0.0, 5.0), v(0.0, 0.0, -1.0)).is_none());
    }

    #[test]
    fn the_tolerance_skips_near_crossings() {
        // Sample template 7C: a b-spline with tolerance 0.1, a ray starting 0.0497 before its
        // skin.
        let spheres = [
            (v(0.5, 1.0, 0.0), 0.35),
            (v(-0.5, 1.0, 0.0), 0.25),
            (v(-0.5, 0.0, 0.0), 0.15),
            (v(0.5, 0.0, 0.0), 0.25),
            (v(0.5, 1.0, 0.0), 0.15),
            (v(-0.5, 1.0, 0.0), 0.10),
        ];
        let tol = SphereSweep::new(SweepSpline::BSpline, &spheres, 0.1).unwrap();
        let plain = SphereSweep::new(SweepSpline::BSpline, &spheres, 1e-6).unwrap();
        let (o, d) = (v(0.0, 0.05, -0.25), DVec3::Z);
        let skin = v(-0.067590584409, 0.040662881255, -0.996884167287);
        let near = Some((v(0.0, 0.05, -0.200279035507), skin));
        check_to(&plain, o, d, near, POV_ROOT);
        let far = v(skin.x, skin.y, -skin.z);
        check_to(
            &tol,
            o,
            d,
            Some((v(0.0, 0.05, 0.200279035507), far)),
            POV_ROOT,
        );
        // Under a transform the tolerance is a world length: scaled by 3, the skin is 0.149
        // away in the world, past the tolerance.
        let big = tol
            .seen_through(&crate::geometry::transform::Transform::scale(DVec3::splat(
                3.0,
            )))
            .unwrap();
        check_to(&big, o, d, near, POV_ROOT);
    }
}
