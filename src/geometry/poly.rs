//! Real roots of polynomials of degree up to four inside an interval, found robustly: the roots
//! of the derivative split the interval into pieces where the polynomial is monotone, and each
//! piece holds at most one root, found by safeguarded Newton iteration. No root inside the
//! interval is missed, including a double root where a ray grazes a surface (detected where the
//! polynomial touches zero at a critical point).

/// Horner evaluation of `c[0] + c[1] t + ... + c[n] t^n`, and a bound on its rounding error.
fn eval(c: &[f64], t: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut mag = 0.0;
    for &k in c.iter().rev() {
        v = v * t + k;
        mag = mag * t.abs() + k.abs();
    }
    (v, mag * 8.0 * f64::EPSILON * c.len() as f64)
}

/// The most coefficients a polynomial here has (order 15, `poly`'s limit).
const MAX_COEFFS: usize = 16;

/// A few numbers on the stack: the solver runs per ray, and allocates nothing.
struct Buf {
    v: [f64; MAX_COEFFS + 2],
    n: usize,
}

impl Buf {
    fn new() -> Buf {
        Buf {
            v: [0.0; MAX_COEFFS + 2],
            n: 0,
        }
    }

    fn push(&mut self, t: f64) {
        self.v[self.n] = t;
        self.n += 1;
    }

    fn as_slice(&self) -> &[f64] {
        &self.v[..self.n]
    }

    fn last(&self) -> Option<f64> {
        self.as_slice().last().copied()
    }
}

fn derivative(c: &[f64]) -> Buf {
    let mut d = Buf::new();
    for (i, &k) in c.iter().enumerate().skip(1) {
        d.push(k * i as f64);
    }
    d
}

/// Drops leading zero coefficients (of the highest powers).
fn trim(c: &[f64]) -> &[f64] {
    let mut n = c.len();
    while n > 1 && c[n - 1] == 0.0 {
        n -= 1;
    }
    &c[..n]
}

/// The root of a polynomial monotone on `[a, b]` with `f(a)` and `f(b)` of opposite signs.
fn refine(c: &[f64], dc: &[f64], mut a: f64, mut b: f64, mut fa: f64) -> f64 {
    let mut t = 0.5 * (a + b);
    for _ in 0..100 {
        let (f, err) = eval(c, t);
        if f.abs() <= err {
            return t;
        }
        // Keep the bracket.
        if (f < 0.0) == (fa < 0.0) {
            a = t;
            fa = f;
        } else {
            b = t;
        }
        let (df, _) = eval(dc, t);
        let newton = t - f / df;
        let next = if df != 0.0 && newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        if (next - t).abs() <= 1e-16 * t.abs().max(1e-300) || b - a <= 1e-15 * a.abs().max(b.abs())
        {
            return next;
        }
        t = next;
    }
    t
}

/// Appends the real roots of `c` (ascending coefficients, at most 16) in `[lo, hi]`, ascending.
pub fn roots_in(c: &[f64], lo: f64, hi: f64, out: &mut Vec<f64>) {
    each_root_in(c, lo, hi, |t| out.push(t));
}

/// Calls `f` on each real root of `c` (at most 16 coefficients) in `[lo, hi]`, ascending,
/// without allocating.
pub fn each_root_in(c: &[f64], lo: f64, hi: f64, mut f: impl FnMut(f64)) {
    assert!(
        c.len() <= MAX_COEFFS,
        "a polynomial of order {}",
        c.len() - 1
    );
    let mut roots = Buf::new();
    roots_into(c, lo, hi, &mut roots);
    for &t in roots.as_slice() {
        f(t);
    }
}

fn roots_into(c: &[f64], lo: f64, hi: f64, out: &mut Buf) {
    let c = trim(c);
    match c.len() {
        0 | 1 => {}
        2 => {
            let t = -c[0] / c[1];
            if t >= lo && t <= hi {
                out.push(t);
            }
        }
        3 => {
            if let Some((a, b)) = crate::math::solve_quadratic(c[2], c[1], c[0]) {
                for t in [a, b] {
                    if t >= lo && t <= hi && out.last() != Some(t) {
                        out.push(t);
                    }
                }
            }
        }
        _ => {
            let dc = derivative(c);
            let dc = dc.as_slice();
            let mut crit = Buf::new();
            roots_into(dc, lo, hi, &mut crit);
            let mut points = Buf::new();
            points.push(lo);
            for &t in crit.as_slice() {
                if t > lo && t < hi {
                    points.push(t);
                }
            }
            points.push(hi);
            let points = points.as_slice();
            let start = out.n;
            let push = |t: f64, out: &mut Buf| {
                if out.n == start || (t - out.v[out.n - 1]).abs() > 1e-12 * t.abs().max(1.0) {
                    out.push(t);
                }
            };
            let (mut fa, mut ea) = eval(c, points[0]);
            if fa.abs() <= ea {
                push(points[0], out);
            }
            for w in points.windows(2) {
                let (a, b) = (w[0], w[1]);
                let (fb, eb) = eval(c, b);
                if fa.abs() > ea && fb.abs() > eb && (fa < 0.0) != (fb < 0.0) {
                    push(refine(c, dc, a, b, fa), out);
                } else if fb.abs() <= eb {
                    // A root at the piece's end: a crossing there, or a tangency at a
                    // critical point.
                    push(b, out);
                }
                fa = fb;
                ea = eb;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly_from_roots(r: &[f64]) -> Vec<f64> {
        let mut c = vec![1.0];
        for &x in r {
            let mut next = vec![0.0; c.len() + 1];
            for (i, &k) in c.iter().enumerate() {
                next[i + 1] += k;
                next[i] -= k * x;
            }
            c = next;
        }
        c
    }

    #[test]
    fn finds_four_distinct_roots() {
        let c = poly_from_roots(&[-2.0, 0.5, 1.0, 3.0]);
        let mut out = Vec::new();
        roots_in(&c, -10.0, 10.0, &mut out);
        assert_eq!(out.len(), 4, "{out:?}");
        for (a, b) in out.iter().zip([-2.0, 0.5, 1.0, 3.0]) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn only_roots_inside_the_interval() {
        let c = poly_from_roots(&[-2.0, 0.5, 1.0, 3.0]);
        let mut out = Vec::new();
        roots_in(&c, 0.0, 2.0, &mut out);
        assert_eq!(out.len(), 2);
    }

    #[test]
    fn a_double_root_is_found_once() {
        // (t - 1)^2 (t - 4)(t + 3): a tangent ray touches at t = 1.
        let c = poly_from_roots(&[1.0, 1.0, 4.0, -3.0]);
        let mut out = Vec::new();
        roots_in(&c, -5.0, 5.0, &mut out);
        assert_eq!(out.len(), 3, "{out:?}");
        assert!((out[1] - 1.0).abs() < 1e-7, "{out:?}");
    }

    #[test]
    fn close_roots_are_separated() {
        let c = poly_from_roots(&[1.0, 1.0 + 1e-6, 2.0, 3.0]);
        let mut out = Vec::new();
        roots_in(&c, 0.0, 5.0, &mut out);
        assert_eq!(out.len(), 4, "{out:?}");
    }

    #[test]
    fn no_real_roots() {
        // (t^2 + 1)(t^2 + 4)
        let c = [4.0, 0.0, 5.0, 0.0, 1.0];
        let mut out = Vec::new();
        roots_in(&c, -100.0, 100.0, &mut out);
        assert!(out.is_empty(), "{out:?}");
    }
}
