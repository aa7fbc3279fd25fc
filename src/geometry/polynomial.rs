//! The polynomial surfaces `poly { order, <coefficients> }`, `cubic { <20> }` and
//! `quartic { <35> }`: the points where a polynomial in x, y and z of that order is 0, inside
//! where it is below POV-Ray's tolerance (1e-4). The coefficients come in POV-Ray's order: the
//! powers of x from the highest down, within each the powers of y from the highest left down,
//! within each the powers of z, so that a quartic's are x⁴, x³y, x³z, x³, x²y², ... z, 1.
//!
//! Along a ray the polynomial is one in t, of at most the same order, whose real roots are found
//! by `poly::roots_in` (roots of the derivatives bracket them, so none is missed, double roots
//! where a ray grazes included) over an interval that holds every root (Cauchy's bound). POV-Ray's
//! `sturm` asks for the same care and is taken as given.

use glam::{DVec2, DVec3};

use super::poly::roots_in;
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// POV-Ray's inside tolerance for a polynomial surface.
const INSIDE_TOLERANCE: f64 = 1e-4;

/// The highest order Prism takes.
pub const MAX_ORDER: u32 = 15;

/// Room for the powers 0..=MAX_ORDER.
const N: usize = MAX_ORDER as usize + 1;

/// Binomial coefficients C(i, h) for i, h up to MAX_ORDER.
const BINOMIAL: [[f64; N]; N] = {
    let mut b = [[0.0; N]; N];
    let mut i = 0;
    while i < N {
        b[i][0] = 1.0;
        let mut h = 1;
        while h <= i {
            b[i][h] = b[i - 1][h - 1] + if h < i { b[i - 1][h] } else { 0.0 };
            h += 1;
        }
        i += 1;
    }
    b
};

/// One term: its coefficient and the powers of x, y and z.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Term {
    c: f64,
    powers: [usize; 3],
}

#[derive(Clone, Debug, PartialEq)]
pub struct Poly {
    order: usize,
    /// The nonzero terms.
    terms: Vec<Term>,
}

impl Poly {
    /// How many coefficients a polynomial of `order` has: (n+1)(n+2)(n+3)/6.
    pub fn coefficient_count(order: u32) -> usize {
        let n = order as usize;
        (n + 1) * (n + 2) * (n + 3) / 6
    }

    /// The polynomial of `order` (2 to 15) from its coefficients in POV-Ray's order; `None`
    /// where their number is wrong.
    pub fn new(order: u32, coefficients: &[f64]) -> Option<Poly> {
        if !(1..=MAX_ORDER).contains(&order) || coefficients.len() != Self::coefficient_count(order)
        {
            return None;
        }
        let n = order as usize;
        let mut terms = Vec::new();
        let mut next = coefficients.iter();
        for i in (0..=n).rev() {
            for j in (0..=n - i).rev() {
                for k in (0..=n - i - j).rev() {
                    let c = *next.next().expect("counted above");
                    if c != 0.0 {
                        terms.push(Term {
                            c,
                            powers: [i, j, k],
                        });
                    }
                }
            }
        }
        Some(Poly { order: n, terms })
    }

    /// The powers 0..=order of each coordinate of `p`.
    fn powers(&self, p: DVec3) -> [[f64; MAX_ORDER as usize + 1]; 3] {
        let mut out = [[1.0; MAX_ORDER as usize + 1]; 3];
        for (a, row) in out.iter_mut().enumerate() {
            for i in 1..=self.order {
                row[i] = row[i - 1] * p[a];
            }
        }
        out
    }

    /// The polynomial at `p`.
    pub fn value(&self, p: DVec3) -> f64 {
        let pw = self.powers(p);
        self.terms
            .iter()
            .map(|t| t.c * pw[0][t.powers[0]] * pw[1][t.powers[1]] * pw[2][t.powers[2]])
            .sum()
    }

    /// Its gradient at `p`: the outward normal, not normalised.
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let pw = self.powers(p);
        let mut g = DVec3::ZERO;
        for t in &self.terms {
            let [i, j, k] = t.powers;
            if i > 0 {
                g.x += t.c * i as f64 * pw[0][i - 1] * pw[1][j] * pw[2][k];
            }
            if j > 0 {
                g.y += t.c * j as f64 * pw[0][i] * pw[1][j - 1] * pw[2][k];
            }
            if k > 0 {
                g.z += t.c * k as f64 * pw[0][i] * pw[1][j] * pw[2][k - 1];
            }
        }
        g
    }

    /// The polynomial along the ray, as coefficients of 1, t, t², ... (the first `order + 1`
    /// of the array).
    fn along(&self, ray: &Ray) -> [f64; N] {
        let n = self.order;
        // Powers of the origin's and the direction's coordinates.
        let mut op = [[1.0; N]; 3];
        let mut dp = [[1.0; N]; 3];
        for a in 0..3 {
            for i in 1..=n {
                op[a][i] = op[a][i - 1] * ray.origin[a];
                dp[a][i] = dp[a][i - 1] * ray.dir[a];
            }
        }
        // (o + d t)^i = sum over h of C(i, h) o^(i-h) d^h t^h.
        let line = |a: usize, i: usize, out: &mut [f64; N]| {
            for h in 0..=i {
                out[h] = BINOMIAL[i][h] * op[a][i - h] * dp[a][h];
            }
        };
        let mut c = [0.0; N];
        let (mut lx, mut ly, mut lz) = ([0.0; N], [0.0; N], [0.0; N]);
        let mut xy = [0.0; N];
        for t in &self.terms {
            let [i, j, k] = t.powers;
            line(0, i, &mut lx);
            line(1, j, &mut ly);
            line(2, k, &mut lz);
            xy[..=i + j].fill(0.0);
            for a in 0..=i {
                for b in 0..=j {
                    xy[a + b] += lx[a] * ly[b];
                }
            }
            for (ab, &v) in xy[..=i + j].iter().enumerate() {
                for (e, &w) in lz[..=k].iter().enumerate() {
                    c[ab + e] += t.c * v * w;
                }
            }
        }
        c
    }

    /// Every root of the polynomial along the ray's line, ascending.
    ///
    /// The expansion in t is taken about the ray's point nearest the origin of the polynomial's
    /// space, where its terms are of the surface's own size (from far away they are huge, and
    /// cancel), and each root is then polished by Newton steps on the polynomial itself.
    fn roots(&self, ray: &Ray, lo: f64, hi: f64, out: &mut Vec<f64>) {
        let shift = -ray.origin.dot(ray.dir) / ray.dir.length_squared();
        let near = Ray::new(ray.at(shift), ray.dir);
        let start = out.len();
        self.roots_about(&near, lo - shift, hi - shift, out);
        for t in &mut out[start..] {
            *t += shift;
        }
    }

    /// Newton steps on the polynomial along the ray from `t`, while they bring it nearer 0.
    fn polish(&self, ray: &Ray, mut t: f64) -> f64 {
        let mut f = self.value(ray.at(t));
        for _ in 0..2 {
            let slope = self.gradient(ray.at(t)).dot(ray.dir);
            if slope == 0.0 || f == 0.0 {
                break;
            }
            let next = t - f / slope;
            let fnext = self.value(ray.at(next));
            if fnext.is_nan() || fnext.abs() >= f.abs() {
                break;
            }
            (t, f) = (next, fnext);
        }
        t
    }

    fn roots_about(&self, ray: &Ray, lo: f64, hi: f64, out: &mut Vec<f64>) {
        let c = self.along(ray);
        let Some(top) = c[..=self.order].iter().rposition(|&k| k != 0.0) else {
            return;
        };
        let c = &c[..=top];
        if !c.iter().all(|k| k.is_finite()) {
            return;
        }
        // Fujiwara: every root lies within 2 max |c_(n-i) / c_n|^(1/i) of 0.
        let bound = 2.0
            * (1..=top)
                .map(|i| {
                    let r = (c[top - i] / c[top]).abs();
                    match i {
                        1 => r,
                        2 => r.sqrt(),
                        3 => r.cbrt(),
                        4 => r.sqrt().sqrt(),
                        _ => r.powf(1.0 / i as f64),
                    }
                })
                .fold(0.0, f64::max);
        let (lo, hi) = (lo.max(-bound), hi.min(bound));
        if lo <= hi && bound.is_finite() {
            roots_in(c, lo, hi, out);
        }
    }

    fn hit_at(&self, ray: &Ray, t: f64) -> Option<LocalHit> {
        let point = ray.at(t);
        let normal = self.gradient(point).try_normalize()?;
        Some(LocalHit::new(t, point, normal, DVec2::ZERO, 0))
    }
}

impl Primitive for Poly {
    /// Calls `f` on every crossing along the ray's line.
    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        let mut roots = Vec::new();
        self.roots(ray, f64::NEG_INFINITY, f64::INFINITY, &mut roots);
        for t in roots {
            if let Some(h) = self.hit_at(ray, self.polish(ray, t)) {
                f(h);
            }
        }
    }

    /// The nearest crossing with `tmin < t < tmax`.
    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let mut roots = Vec::new();
        self.roots(ray, tmin, tmax, &mut roots);
        roots
            .into_iter()
            .map(|t| self.polish(ray, t))
            .filter(|&t| t > tmin && t < tmax)
            .find_map(|t| self.hit_at(ray, t))
    }

    /// Every crossing along the ray's line, nearest four.
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        self.all(ray, &mut |h| out.push(h));
        out
    }

    fn inside(&self, p: DVec3) -> bool {
        self.value(p) < INSIDE_TOLERANCE
    }

    fn bounds(&self) -> Aabb {
        Aabb::EVERYTHING
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// POV-Ray's quartic torus of the sample scene objects/quartic/torus.pov: major radius
    /// √40, minor √12.
    fn torus() -> Poly {
        #[rustfmt::skip]
        let c = [
            1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 2.0, 0.0, -104.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            1.0, 0.0, 0.0, 2.0, 0.0, 56.0, 0.0, 0.0, 0.0, 0.0,
            1.0, 0.0, -104.0, 0.0, 784.0,
        ];
        Poly::new(4, &c).unwrap()
    }

    #[test]
    fn the_terms_come_in_povray_order() {
        assert_eq!(Poly::coefficient_count(2), 10);
        assert_eq!(Poly::coefficient_count(3), 20);
        assert_eq!(Poly::coefficient_count(4), 35);
        // A cubic's eighth coefficient (A8) is x z².
        let mut c = [0.0; 20];
        c[7] = 1.0;
        let p = Poly::new(3, &c).unwrap();
        assert_eq!(p.value(DVec3::new(2.0, 3.0, 5.0)), 50.0);
        assert!(Poly::new(4, &c).is_none());
    }

    #[test]
    fn a_ray_through_the_torus_crosses_it_four_times() {
        let t = torus();
        let (big, small) = (40f64.sqrt(), 12f64.sqrt());
        // Along x through the centre: at ±(R + r) and ±(R - r).
        let ray = Ray::new(DVec3::new(-20.0, 0.0, 0.0), DVec3::X);
        let mut hits = Vec::new();
        t.all(&ray, &mut |h| hits.push(h.t - 20.0));
        let want = [-(big + small), -(big - small), big - small, big + small];
        assert_eq!(hits.len(), 4, "{hits:?}");
        for (a, b) in hits.iter().zip(want) {
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
        let near = t.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        assert!(
            (near.normal + DVec3::X).length() < 1e-9,
            "{:?}",
            near.normal
        );
        assert!(t.inside(DVec3::new(big, 0.0, 0.0)));
        assert!(!t.inside(DVec3::ZERO));
    }

    #[test]
    fn a_grazing_ray_touches_the_top_of_the_tube() {
        // y = r over the ring's centre line: a double root.
        let t = torus();
        let (big, small) = (40f64.sqrt(), 12f64.sqrt());
        let ray = Ray::new(DVec3::new(big, small, -20.0), DVec3::Z);
        let h = t.intersect(&ray, 0.0, f64::INFINITY).expect("touches");
        assert!((h.t - 20.0).abs() < 1e-3, "{}", h.t);
    }
}
