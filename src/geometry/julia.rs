//! The julia fractal: `julia_fractal { <c> [quaternion | hypercomplex] [function]
//! [max_iteration N] [precision P] [slice <s>, d] }`, a 3-D slice of the 4-D set of points whose
//! iteration `z ← f(z) + c` stays bounded, found as POV-Ray 3.7 finds it (its images matched
//! point for point by a reference built from its rules):
//!
//! - A point `p` is the 4-D `(p, w)` on the slice's hyperplane `s · z = d` (`s` made unit).
//! - The escape test comes before each step: `N` steps, each after checking `|z|² ≤ E`;
//!   quaternions escape beyond `R = min(2, 1 + |c|)`, hypercomplex numbers beyond 4.
//! - Rays march through the sphere of radius `R` in steps of at least `1 / precision`,
//!   longer where a distance estimate allows, and a change between inside and outside is
//!   bisected to 1e-7; the hit is on the inside side. A ray on its own meets only its first
//!   crossing (and none if that is nearer than 1e-4, as POV-Ray drops it), so a shadow ray from
//!   a hit passes out through the surface it starts on; in solid geometry every crossing
//!   counts.
//! - The normal is the gradient of `|z_N|²` through the iteration, noisy by nature: it is what
//!   gives these surfaces their look.
//!
//! POV-Ray's quirks are kept where they change images: a hypercomplex `cube` iterates as `sqr`
//! (only its step and normal differ), and the transcendental functions test a point with its z
//! replaced by its y everywhere but in the march's steps.

use glam::DVec3;

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// The march's and bisection's tolerance.
const FT: f64 = 1e-7;
/// The hypercomplex step test's tolerance.
const HT: f64 = 1e-8;
/// The bounding sphere test's tolerance.
const EPS: f64 = 1e-10;
/// Crossings nearer the ray's start than this are dropped, as POV-Ray's tracer drops them.
const MIN_DEPTH: f64 = 1e-4;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algebra {
    Quaternion,
    Hypercomplex,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JuliaFn {
    Sqr,
    Cube,
    Reciprocal,
    Exp,
    Ln,
    Sin,
    Asin,
    Cos,
    Acos,
    Tan,
    Atan,
    Sinh,
    Asinh,
    Cosh,
    Acosh,
    Tanh,
    Atanh,
    /// `pwr(a, b)`: the power `a + i b`.
    Pwr(f64, f64),
}

impl JuliaFn {
    pub fn from_keyword(k: &str) -> Option<JuliaFn> {
        FUNCTIONS
            .iter()
            .find(|(name, _)| *name == k)
            .map(|&(_, f)| f)
    }

    /// The functions of a complex variable, applied to the hypercomplex number's two halves.
    fn transcendental(self) -> bool {
        !matches!(self, JuliaFn::Sqr | JuliaFn::Cube | JuliaFn::Reciprocal)
    }
}

/// The functions by keyword (`pwr` takes its exponent, and is read apart).
pub const FUNCTIONS: [(&str, JuliaFn); 17] = {
    use JuliaFn::*;
    [
        ("sqr", Sqr),
        ("cube", Cube),
        ("reciprocal", Reciprocal),
        ("exp", Exp),
        ("ln", Ln),
        ("sin", Sin),
        ("asin", Asin),
        ("cos", Cos),
        ("acos", Acos),
        ("tan", Tan),
        ("atan", Atan),
        ("sinh", Sinh),
        ("asinh", Asinh),
        ("cosh", Cosh),
        ("acosh", Acosh),
        ("tanh", Tanh),
        ("atanh", Atanh),
    ]
};

type Q = [f64; 4];

fn norm2(q: &Q) -> f64 {
    q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
}

fn dot4(a: &Q, b: &Q) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// The hypercomplex product (commutative: ij = k, jk = −i, ik = −j, i² = j² = −1, k² = 1).
fn hmul(a: &Q, b: &Q) -> Q {
    let [x, y, z, w] = *a;
    let [e, f, g, h] = *b;
    [
        x * e - y * f - z * g + w * h,
        x * f + y * e - z * h - w * g,
        x * g - y * h + z * e - w * f,
        x * h + y * g + z * f + w * e,
    ]
}

/// The hypercomplex reciprocal (0 where there is none).
fn hrecip(q: &Q) -> Q {
    let [x, y, z, w] = *q;
    let a = (x - w) * (x - w) + (y + z) * (y + z);
    let b = (x + w) * (x + w) + (y - z) * (y - z);
    let del = a * b;
    if del == 0.0 {
        return [0.0; 4];
    }
    let m = norm2(q);
    let k = x * w - y * z;
    [
        (x * m - 2.0 * w * k) / del,
        (-y * m - 2.0 * z * k) / del,
        (-z * m - 2.0 * y * k) / del,
        (w * m - 2.0 * x * k) / del,
    ]
}

/// Complex numbers for the transcendental functions: `(re, im)`.
type C = (f64, f64);

fn cmul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn cdiv(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    if d == 0.0 {
        return (0.0, 0.0);
    }
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

fn cln(a: C) -> C {
    ((a.0 * a.0 + a.1 * a.1).sqrt().ln(), a.1.atan2(a.0))
}

fn csqrt(a: C) -> C {
    if a == (0.0, 0.0) {
        return a;
    }
    let r = (a.0 * a.0 + a.1 * a.1).sqrt().sqrt();
    let th = a.1.atan2(a.0) / 2.0;
    (r * th.cos(), r * th.sin())
}

fn cexp(a: C) -> C {
    let e = a.0.exp();
    (e * a.1.cos(), e * a.1.sin())
}

/// `−i · a`.
fn neg_i(a: C) -> C {
    (a.1, -a.0)
}

fn catanh(a: C) -> C {
    let (x, y) = a;
    if x == 0.0 {
        return (0.0, y.atan());
    }
    if y == 0.0 {
        if x.abs() == 1.0 {
            return (0.0, 0.0);
        }
        if x.abs() < 1.0 {
            return (0.5 * ((1.0 + x) / (1.0 - x)).ln(), 0.0);
        }
    }
    let l = cln(cdiv((1.0 + x, y), (1.0 - x, -y)));
    (0.5 * l.0, 0.5 * l.1)
}

fn capply(f: JuliaFn, a: C) -> C {
    use JuliaFn::*;
    let (x, y) = a;
    match f {
        Exp => cexp(a),
        Ln => cln(a),
        Sin => (x.sin() * y.cosh(), x.cos() * y.sinh()),
        Cos => (x.cos() * y.cosh(), -x.sin() * y.sinh()),
        Sinh => (x.sinh() * y.cos(), x.cosh() * y.sin()),
        Cosh => (x.cosh() * y.cos(), x.sinh() * y.sin()),
        Tan => {
            let d = (2.0 * x).cos() + (2.0 * y).cosh();
            if d == 0.0 {
                (0.0, 0.0)
            } else {
                ((2.0 * x).sin() / d, (2.0 * y).sinh() / d)
            }
        }
        Tanh => {
            let d = (2.0 * x).cosh() + (2.0 * y).cos();
            if d == 0.0 {
                (0.0, 0.0)
            } else {
                ((2.0 * x).sinh() / d, (2.0 * y).sin() / d)
            }
        }
        Asin => {
            // −i ln(i a + √(1 − a²))
            let a2 = cmul(a, a);
            let s = csqrt((1.0 - a2.0, -a2.1));
            neg_i(cln((s.0 - y, s.1 + x)))
        }
        Acos => {
            let a2 = cmul(a, a);
            let s = csqrt((a2.0 - 1.0, a2.1));
            neg_i(cln((x + s.0, y + s.1)))
        }
        Asinh => {
            let a2 = cmul(a, a);
            let s = csqrt((a2.0 + 1.0, a2.1));
            cln((x + s.0, y + s.1))
        }
        Acosh => {
            let a2 = cmul(a, a);
            let s = csqrt((a2.0 - 1.0, a2.1));
            cln((x + s.0, y + s.1))
        }
        Atanh => catanh(a),
        Atan => {
            if a == (0.0, 0.0) {
                (0.0, 0.0)
            } else if y == 0.0 {
                (x.atan(), 0.0)
            } else if x == 0.0 {
                // i atanh(y), through the real atanh.
                let t = catanh((y, 0.0));
                (-t.1, t.0)
            } else {
                // (i / 2) ln((1 − i a) / (1 + i a))
                let l = cln(cdiv((1.0 + y, -x), (1.0 - y, x)));
                (-0.5 * l.1, 0.5 * l.0)
            }
        }
        Pwr(ex, ey) => {
            if a == (0.0, 0.0) {
                return (0.0, 0.0);
            }
            let t = cmul((ex, ey), cln(a));
            let e = if t.0 < -690.0 { 0.0 } else { t.0.exp() };
            (e * t.1.cos(), e * t.1.sin())
        }
        Sqr | Cube | Reciprocal => unreachable!("not a function of a complex variable"),
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Julia {
    c: Q,
    algebra: Algebra,
    func: JuliaFn,
    iterations: usize,
    /// The march's shortest step, `1 / precision`.
    step: f64,
    /// The slice's unit normal and distance.
    slice: Q,
    distance: f64,
    /// The bounding sphere's radius and the escape test's bound on `|z|²`.
    radius: f64,
    escape: f64,
}

/// The iterates of one point, `z_0 … z_(len − 1)`, in room for all the steps.
struct Orbit {
    z: Vec<Q>,
    len: usize,
    /// Whether the point stayed bounded for all the steps.
    inside: bool,
}

impl Orbit {
    fn for_steps(n: usize) -> Orbit {
        Orbit {
            z: vec![[0.0; 4]; n + 1],
            len: 0,
            inside: false,
        }
    }

    fn iterates(&self) -> &[Q] {
        &self.z[..self.len]
    }
}

fn quaternion_size(q: &Q) -> f64 {
    let [x, y, z, w] = *q;
    (y * y + z * z + w * w) + x * x
}

fn hyper_sqr_size(q: &Q) -> f64 {
    let [x, y, z, w] = *q;
    (x * x + w * w) + (y * y + z * z)
}

impl Julia {
    /// `None` where the algebra does not have the function (quaternions have `sqr` and
    /// `cube` only).
    pub fn new(
        c: Q,
        algebra: Algebra,
        func: JuliaFn,
        iterations: usize,
        precision: f64,
        slice: Q,
        distance: f64,
    ) -> Option<Julia> {
        if algebra == Algebra::Quaternion && !matches!(func, JuliaFn::Sqr | JuliaFn::Cube) {
            return None;
        }
        let l = norm2(&slice).sqrt();
        let slice = slice.map(|v| v / l);
        let (radius, escape) = match algebra {
            Algebra::Quaternion => {
                let r = (1.0 + norm2(&c).sqrt() + FT).min(2.0);
                (r, r * r + FT)
            }
            Algebra::Hypercomplex => (4.0, 16.0),
        };
        Some(Julia {
            c,
            algebra,
            func,
            iterations: iterations.max(1),
            step: 1.0 / precision.max(1.0),
            slice,
            distance,
            radius,
            escape,
        })
    }

    /// The 4-D point of `p` on the slice; `plain` for the tests other than the march's steps,
    /// where POV-Ray's transcendental functions take y for z.
    fn start(&self, p: DVec3, plain: bool) -> Q {
        let z = if plain && self.algebra == Algebra::Hypercomplex && self.func.transcendental() {
            p.y
        } else {
            p.z
        };
        let s = &self.slice;
        let w = (self.distance - s[0] * p.x - s[1] * p.y - s[2] * z) / s[3];
        [p.x, p.y, z, w]
    }

    /// `|z|²` as the escape test sums it (the order matters only at the last bit, in dust).
    fn size(&self, q: &Q) -> f64 {
        match (self.algebra, self.func) {
            (Algebra::Quaternion, _) => quaternion_size(q),
            (Algebra::Hypercomplex, JuliaFn::Sqr) => hyper_sqr_size(q),
            _ => norm2(q),
        }
    }

    /// `f(z)` for the functions of a complex variable, on the hypercomplex number's halves.
    fn transcendental(&self, q: &Q) -> Q {
        let [x, y, z, w] = *q;
        let a = capply(self.func, (x - w, y + z));
        let b = capply(self.func, (x + w, y - z));
        [
            (a.0 + b.0) / 2.0,
            (a.1 + b.1) / 2.0,
            (a.1 - b.1) / 2.0,
            (b.0 - a.0) / 2.0,
        ]
    }

    /// The iterates from `z0`, stopping where one escapes (tested before each step); the map
    /// chosen once, outside the loop.
    fn orbit(&self, z0: Q, out: &mut Orbit) {
        match (self.algebra, self.func) {
            (Algebra::Quaternion, JuliaFn::Sqr) => self.run(z0, out, quaternion_size, |q| {
                let [x, y, z, w] = *q;
                [
                    x * x - (y * y + z * z + w * w),
                    2.0 * x * y,
                    2.0 * x * z,
                    2.0 * x * w,
                ]
            }),
            (Algebra::Quaternion, _) => self.run(z0, out, quaternion_size, |q| {
                let [x, y, z, w] = *q;
                let u2 = y * y + z * z + w * w;
                let k = 3.0 * x * x - u2;
                [x * (x * x - 3.0 * u2), k * y, k * z, k * w]
            }),
            (Algebra::Hypercomplex, JuliaFn::Sqr) => {
                self.run(z0, out, hyper_sqr_size, |q| hmul(q, q))
            }
            // POV-Ray's hypercomplex cube squares.
            (Algebra::Hypercomplex, JuliaFn::Cube) => self.run(z0, out, norm2, |q| hmul(q, q)),
            (Algebra::Hypercomplex, JuliaFn::Reciprocal) => self.run(z0, out, norm2, hrecip),
            (Algebra::Hypercomplex, _) => self.run(z0, out, norm2, |q| self.transcendental(q)),
        }
    }

    #[inline(always)]
    fn run(&self, z0: Q, out: &mut Orbit, size: impl Fn(&Q) -> f64, f: impl Fn(&Q) -> Q) {
        let c = self.c;
        let (first, rest) = out.z[..=self.iterations].split_at_mut(1);
        first[0] = z0;
        let mut last = z0;
        for (k, slot) in rest.iter_mut().enumerate() {
            if size(&last) > self.escape {
                out.len = k + 1;
                out.inside = false;
                return;
            }
            let q = f(&last);
            last = [q[0] + c[0], q[1] + c[1], q[2] + c[2], q[3] + c[3]];
            *slot = last;
        }
        out.len = self.iterations + 1;
        out.inside = true;
    }

    /// Whether the point is inside, by the plain test.
    fn plain(&self, p: DVec3, orbit: &mut Orbit) -> bool {
        self.orbit(self.start(p, true), orbit);
        orbit.inside
    }

    /// The march's test at `p`: inside or not, and how far the ray may step, by a distance
    /// estimate where the point escaped (`dir` the ray's direction).
    fn probe(&self, p: DVec3, dir: DVec3, orbit: &mut Orbit) -> (bool, f64) {
        self.orbit(self.start(p, false), orbit);
        if orbit.inside {
            return (true, self.step);
        }
        // It escaped at step i, |z_(i−1)|² beyond the bound.
        let z = orbit.iterates();
        let i = z.len();
        let last = z[i - 1];
        let ne = self.size(&last);
        let sigma = match self.algebra {
            Algebra::Quaternion => {
                let b: f64 = if self.func == JuliaFn::Sqr { 2.0 } else { 3.0 };
                let prod: f64 = z[..i - 1].iter().map(|q| norm2(q).sqrt()).product();
                b.powi(-(i as i32)) * ne.ln() / prod
            }
            Algebra::Hypercomplex => {
                let n = self.hyper_normal(z, i - 1);
                let s = n.dot(dir);
                if s < -HT {
                    let big = -2.0 * s;
                    if self.step * big < ne && ne < 30.0 * self.step * big {
                        ne / big
                    } else {
                        self.step
                    }
                } else {
                    self.step
                }
            }
        };
        (false, sigma)
    }

    /// The gradient of `|z_m|²` through a hypercomplex orbit (up to a constant), in x, y, z.
    fn hyper_normal(&self, z: &[Q], m: usize) -> DVec3 {
        let mut p = z[0];
        for zi in z.iter().take(m).skip(1) {
            let g = match self.func {
                JuliaFn::Sqr | JuliaFn::Cube => *zi,
                JuliaFn::Reciprocal => {
                    let r = hrecip(zi);
                    let r2 = hmul(&r, &r);
                    r2.map(|v| -v)
                }
                // POV-Ray multiplies by the function's value, not its derivative.
                _ => self.transcendental(zi),
            };
            p = hmul(&p, &g);
        }
        let k = if self.func == JuliaFn::Sqr {
            2f64.powi(m.max(1) as i32)
        } else {
            1.0
        };
        let last = z.get(m).copied().unwrap_or([0.0; 4]);
        let n = last.map(|v| v * k);
        DVec3::new(
            p[0] * n[0] + p[1] * n[1] + p[2] * n[2] + p[3] * n[3],
            -p[1] * n[0] + p[0] * n[1] - p[3] * n[2] + p[2] * n[3],
            -p[2] * n[0] - p[3] * n[1] + p[0] * n[2] + p[1] * n[3],
        )
    }

    /// The gradient of `|z_m|²` through a quaternion orbit (up to a constant).
    fn quaternion_normal(&self, z: &[Q], m: usize) -> DVec3 {
        let mut v: [Q; 3] = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        for zi in z.iter().take(m) {
            let [x, uy, uz, uw] = *zi;
            let u2 = uy * uy + uz * uz + uw * uw;
            for t in &mut v {
                let ud = uy * t[1] + uz * t[2] + uw * t[3];
                *t = if self.func == JuliaFn::Sqr {
                    [
                        x * t[0] - ud,
                        t[0] * uy + x * t[1],
                        t[0] * uz + x * t[2],
                        t[0] * uw + x * t[3],
                    ]
                } else {
                    let a = 3.0 * x * x - u2;
                    let b = 6.0 * x * t[0] - 2.0 * ud;
                    [
                        3.0 * ((x * x - u2) * t[0] - 2.0 * x * ud),
                        a * t[1] + b * uy,
                        a * t[2] + b * uz,
                        a * t[3] + b * uw,
                    ]
                };
            }
        }
        let last = z.get(m).copied().unwrap_or([0.0; 4]);
        DVec3::new(dot4(&v[0], &last), dot4(&v[1], &last), dot4(&v[2], &last))
    }

    fn normal(&self, z: &[Q]) -> DVec3 {
        let m = self.iterations;
        match self.algebra {
            Algebra::Quaternion => self.quaternion_normal(z, m),
            Algebra::Hypercomplex => self.hyper_normal(z, m),
        }
    }

    /// Marches the ray through the bounding sphere, calling `f(t, point, normal)` with each
    /// crossing in order until it says stop.
    fn march(&self, ray: &Ray, f: &mut impl FnMut(f64, DVec3, DVec3) -> bool) {
        let (o, d) = (ray.origin, ray.dir);
        let r2 = self.radius * self.radius;
        let tca = -o.dot(d);
        let oo = o.length_squared();
        if oo >= r2 && tca < EPS {
            return;
        }
        let hc2 = r2 - oo + tca * tca;
        if hc2 <= EPS {
            return;
        }
        let (t0, t1) = (tca - hc2.sqrt(), tca + hc2.sqrt());
        if t1 < FT {
            return;
        }
        let mut orbit = Orbit::for_steps(self.iterations);
        let mut t = t0.max(FT);
        let mut q = o + d * t;
        let (mut state, mut sigma) = self.probe(q, d, &mut orbit);
        if state {
            // Starting inside: step off the start first.
            q += d * (2.0 * FT);
            t += 2.0 * FT;
            if t > t1 {
                return;
            }
            (state, sigma) = self.probe(q, d, &mut orbit);
        }
        while t < t1 {
            let delta = sigma.max(self.step);
            if t + delta > t1 {
                // A crossing within the last part step is not seen, as in POV-Ray.
                return;
            }
            let a = q;
            q += d * delta;
            let (next, next_sigma) = self.probe(q, d, &mut orbit);
            if next == state {
                t += delta;
                sigma = next_sigma;
                continue;
            }
            // Bisect the step to the crossing, keeping `a` on the side the ray came from.
            let (mut a, mut ta, mut step) = (a, t, delta);
            while step > FT {
                step /= 2.0;
                let m = a + d * step;
                if self.plain(m, &mut orbit) == state {
                    a = m;
                    ta += step;
                    if ta > t1 {
                        return;
                    }
                }
            }
            // The hit is on the inside side, within FT of the surface.
            let (p, tp) = if state {
                (a, ta)
            } else {
                (a + d * step, ta + step)
            };
            self.plain(p, &mut orbit);
            if !orbit.inside {
                // A point of dust the bisection lost: POV-Ray's normal here is from the
                // iterates it has, as this one is.
                self.orbit(self.start(p, false), &mut orbit);
            }
            let n = self.normal(orbit.iterates());
            if !f(tp, p, n) {
                return;
            }
            // On through the rest of the sphere, from the sample after the crossing.
            t += delta;
            state = next;
            sigma = next_sigma;
        }
    }

    /// Whether `p` (in the fractal's space) is inside, by POV-Ray's plain test.
    fn contains(&self, p: DVec3) -> bool {
        let mut orbit = Orbit::for_steps(self.iterations);
        self.plain(p, &mut orbit)
    }

    /// About how far `p` is from the surface (for tests of the intersection): the least of
    /// 1e-8, 1e-7, ... 1 at which a point that far along an axis is on the other side.
    pub fn residual(&self, p: DVec3) -> f64 {
        let here = self.contains(p);
        let mut e = 1e-8;
        while e <= 1.0 {
            let other = [DVec3::X, DVec3::Y, DVec3::Z]
                .iter()
                .any(|&a| self.contains(p + a * e) != here || self.contains(p - a * e) != here);
            if other {
                return e;
            }
            e *= 10.0;
        }
        f64::INFINITY
    }

    fn local_hit(t: f64, p: DVec3, n: DVec3) -> LocalHit {
        let n = n.try_normalize().unwrap_or(DVec3::Y);
        LocalHit::new(t, p, n, glam::DVec2::new(p.x, p.y), 0)
    }
}

impl Primitive for Julia {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        self.all(ray, &mut |h| out.push(h));
        out
    }

    /// The ray's first crossing only, as POV-Ray gives a fractal on its own; none if it is
    /// nearer the start than 1e-4.
    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let mut first = None;
        self.march(ray, &mut |t, p, n| {
            first = Some((t, p, n));
            false
        });
        let (t, p, n) = first?;
        (t >= MIN_DEPTH && t > tmin && t < tmax).then(|| Julia::local_hit(t, p, n))
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.march(ray, &mut |t, p, n| {
            f(Julia::local_hit(t, p, n));
            true
        });
    }

    fn inside(&self, p: DVec3) -> bool {
        self.contains(p)
    }

    fn bounds(&self) -> Aabb {
        Aabb::new(DVec3::splat(-self.radius), DVec3::splat(self.radius))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quaternion(func: JuliaFn) -> Julia {
        Julia::new(
            [-0.083, 0.0, -0.83, -0.025],
            Algebra::Quaternion,
            func,
            8,
            15.0,
            [0.0, 0.0, 0.0, 1.0],
            0.0,
        )
        .unwrap()
    }

    #[test]
    fn every_hypercomplex_function_marches_without_nan() {
        let every = FUNCTIONS.iter().map(|&(_, f)| f);
        for f in every.chain([JuliaFn::Pwr(2.0, 0.5)]) {
            let j = Julia::new(
                [0.4, 0.3, -0.2, 0.1],
                Algebra::Hypercomplex,
                f,
                6,
                30.0,
                [0.0, 0.0, 0.0, 1.0],
                0.0,
            )
            .unwrap();
            for k in 0..50 {
                let a = k as f64 * 0.7;
                let d = DVec3::new(a.cos(), 0.3 * a.sin(), a.sin()).normalize();
                j.all(&Ray::new(-d * 6.0, d), &mut |h| {
                    assert!(h.t.is_finite() && h.point.is_finite(), "{f:?}");
                    assert!((h.normal.length() - 1.0).abs() < 1e-12, "{f:?}");
                });
            }
        }
    }

    #[test]
    fn quaternions_take_only_sqr_and_cube() {
        let j = |f| {
            Julia::new(
                [0.0; 4],
                Algebra::Quaternion,
                f,
                8,
                20.0,
                [0.0, 0.0, 0.0, 1.0],
                0.0,
            )
        };
        assert!(j(JuliaFn::Cube).is_some());
        assert!(j(JuliaFn::Exp).is_none());
    }

    #[test]
    fn the_escape_radius_is_one_plus_c_capped_at_two() {
        let j = quaternion(JuliaFn::Sqr);
        let c = (0.083f64 * 0.083 + 0.83 * 0.83 + 0.025 * 0.025).sqrt();
        assert!((j.radius - (1.0 + c + FT)).abs() < 1e-15);
        assert!(j.bounds().max.x < 2.0);
    }

    #[test]
    fn a_ray_meets_the_set_from_outside_with_an_outward_normal() {
        let j = quaternion(JuliaFn::Sqr);
        assert!(j.inside(DVec3::ZERO));
        assert!(!j.inside(DVec3::new(1.9, 0.0, 0.0)));
        let ray = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let h = j.intersect(&ray, 0.0, 1e9).expect("the set is in the way");
        assert!(h.t > 3.0 && h.t < 5.0, "{}", h.t);
        assert!(j.inside(h.point), "the hit is on the inside side");
        assert!(!j.inside(h.point - DVec3::Z * 1e-3));
        assert!(h.normal.z < 0.0, "{:?}", h.normal);
        // A ray starting on the surface passes out through it: no hit nearer than 1e-4.
        let back = Ray::new(h.point, -DVec3::Z);
        assert!(j.intersect(&back, 0.0, 1e9).is_none());
    }
}
