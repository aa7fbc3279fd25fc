//! The fractal patterns: `mandel`, `julia` and `magnet`, iterated on the point's x and y as a
//! complex number, as POV-Ray 3.7 iterates them. A point that escapes gets its exterior value
//! (by default how many steps it took, as a fraction of the most allowed), one that does not its
//! interior value (by default 1).

use std::sync::OnceLock;

use glam::{DVec2, DVec3};

/// Which set, and for `julia` its constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Set {
    Mandel,
    Julia(DVec2),
    /// `magnet 1|2 mandel` or `magnet 1|2 julia <c>`: the magnetism formula of that type.
    Magnet {
        second: bool,
        julia: Option<DVec2>,
    },
}

/// What a point's value is made of, and the factor it is scaled by: `exterior T, F`,
/// `interior T, F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Colouring {
    pub kind: u8,
    pub factor: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fractal {
    pub set: Set,
    pub iterations: u32,
    /// 2 to 33 for `mandel` and `julia`; `magnet` has its own formula.
    pub exponent: u32,
    pub exterior: Colouring,
    pub interior: Colouring,
}

/// The largest exponent POV-Ray iterates.
pub const MAX_EXPONENT: u32 = 33;
/// The largest exterior and interior types.
pub const MAX_EXTERIOR: u8 = 8;
pub const MAX_INTERIOR: u8 = 6;

/// Beyond this squared distance a point of `mandel` or `julia` has escaped.
const ESCAPE: f64 = 4.0;
/// `magnet` escapes beyond this squared distance, or when it comes this close (squared) to 1.
const MAGNET_ESCAPE: f64 = 10000.0;
const MAGNET_NEAR_ONE: f64 = 1.0 / 10000.0;

impl Fractal {
    pub fn new(set: Set, iterations: u32) -> Fractal {
        Fractal {
            set,
            iterations,
            exponent: 2,
            exterior: Colouring {
                kind: 1,
                factor: 1.0,
            },
            interior: Colouring {
                kind: 0,
                factor: 1.0,
            },
        }
    }

    /// The pattern's value at `p` (its z is not read).
    pub fn value(&self, p: DVec3) -> f64 {
        let z = DVec2::new(p.x, p.y);
        match self.set {
            Set::Mandel => self.power(z, z),
            Set::Julia(c) => self.power(z, c),
            Set::Magnet { second, julia } => self.magnet(z, second, julia),
        }
    }

    /// z -> z^e + c from `z0`: `mandel` starts at c, `julia` at the point.
    fn power(&self, z0: DVec2, c: DVec2) -> f64 {
        let (mut a, mut b) = (z0.x, z0.y);
        let (mut a2, mut b2) = (a * a, b * b);
        let mut nearest = a2 + b2;
        for step in 0..self.iterations {
            match self.exponent {
                3 => {
                    let nb = 3.0 * a2 * b - b2 * b + c.y;
                    a = a2 * a - 3.0 * a * b2 + c.x;
                    b = nb;
                }
                4 => {
                    let nb = 4.0 * (a2 * a * b - a * b2 * b) + c.y;
                    a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + c.x;
                    b = nb;
                }
                e if e > 4 => {
                    let (re, im) = power_sum(a, b, e, signed_binomials(e));
                    a = re + c.x;
                    b = im + c.y;
                }
                _ => {
                    b = 2.0 * a * b + c.y;
                    a = a2 - b2 + c.x;
                }
            }
            a2 = a * a;
            b2 = b * b;
            let d = a2 + b2;
            nearest = nearest.min(d);
            if d > ESCAPE {
                return self.exterior_value(step, a, b);
            }
        }
        self.interior_value(a, b, nearest)
    }

    fn magnet(&self, p: DVec2, second: bool, julia: Option<DVec2>) -> f64 {
        let (mut z, c, mut nearest) = match julia {
            Some(c) => (p, c, p.length_squared()),
            None => (DVec2::ZERO, p, MAGNET_ESCAPE),
        };
        let one = DVec2::new(1.0, 0.0);
        let two = DVec2::new(2.0, 0.0);
        for step in 0..self.iterations {
            let w = if second {
                let c1 = c - one;
                let c2 = c - two;
                let c12 = mul(c1, c2);
                let top = mul(mul(z, z), z) + 3.0 * mul(c1, z) + c12;
                let bottom = 3.0 * mul(z, z) + 3.0 * mul(c2, z) + c12 + one;
                div(top, bottom)
            } else {
                div(mul(z, z) + c - one, 2.0 * z + c - two)
            };
            z = mul(w, w);
            let d = z.length_squared();
            nearest = nearest.min(d);
            if d > MAGNET_ESCAPE || (z - one).length_squared() < MAGNET_NEAR_ONE {
                return self.exterior_value(step, z.x, z.y);
            }
        }
        self.interior_value(z.x, z.y, nearest)
    }

    fn exterior_value(&self, step: u32, a: f64, b: f64) -> f64 {
        let f = self.exterior.factor;
        match self.exterior.kind {
            0 => f,
            1 => step as f64 / self.iterations as f64,
            2 => a * f,
            3 => b * f,
            4 => a * a * f,
            5 => b * b * f,
            6 => (a * a + b * b).sqrt() * f,
            7 => modulo_fraction(step, f as u32, f),
            _ => modulo_fraction(step, (1.0 + f) as u32, f),
        }
    }

    fn interior_value(&self, a: f64, b: f64, nearest: f64) -> f64 {
        let f = self.interior.factor;
        match self.interior.kind {
            0 => f,
            1 => nearest.sqrt() * f,
            2 => a * f,
            3 => b * f,
            4 => a * a * f,
            5 => b * b * f,
            // As POV-Ray has it: only the second term is scaled.
            _ => a * a + b * b * f,
        }
    }
}

/// `(step mod m) / f`, 0 where the modulus is 0.
fn modulo_fraction(step: u32, m: u32, f: f64) -> f64 {
    if m == 0 {
        return 0.0;
    }
    (step % m) as f64 / f
}

fn mul(x: DVec2, y: DVec2) -> DVec2 {
    DVec2::new(x.x * y.x - x.y * y.y, x.x * y.y + x.y * y.x)
}

/// x / y as x times y's conjugate over |y|^2 (infinite or NaN where y is 0, as in POV-Ray).
fn div(x: DVec2, y: DVec2) -> DVec2 {
    let conj = DVec2::new(y.x, -y.y);
    mul(x, conj) / y.length_squared()
}

/// The binomial coefficients of `(a + ib)^e` with the sign of `i^k`'s real or imaginary part:
/// entry k is C(e, k) times -1 for k = 2, 3 (mod 4). Made once for every exponent.
fn signed_binomials(e: u32) -> &'static [f64] {
    const ROWS: usize = MAX_EXPONENT as usize + 1;
    static TABLE: OnceLock<Vec<Vec<f64>>> = OnceLock::new();
    let table = TABLE.get_or_init(|| {
        (0..ROWS)
            .map(|e| {
                let mut k = vec![1.0f64; e + 1];
                for i in 1..=e {
                    k[i] = k[i - 1] * (e + 1 - i) as f64 / i as f64;
                }
                for (i, v) in k.iter_mut().enumerate() {
                    if (i / 2) % 2 == 1 {
                        *v = -*v;
                    }
                }
                k
            })
            .collect()
    });
    table.get(e as usize).map_or(&[], |row| row.as_slice())
}

/// `(a + ib)^e` from its binomial expansion.
fn power_sum(a: f64, b: f64, e: u32, k: &[f64]) -> (f64, f64) {
    let mut re = a.powi(e as i32);
    let mut im = 0.0;
    for (i, c) in k.iter().enumerate().skip(1) {
        let term = c * a.powi((e as usize - i) as i32) * b.powi(i as i32);
        if i % 2 == 0 {
            re += term;
        } else {
            im += term;
        }
    }
    (re, im)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_binomial_form_agrees_with_complex_powers() {
        let (a, b) = (0.3, -0.7);
        for e in 5..=9u32 {
            let (re, im) = power_sum(a, b, e, signed_binomials(e));
            let mut z = DVec2::new(1.0, 0.0);
            for _ in 0..e {
                z = mul(z, DVec2::new(a, b));
            }
            assert!((re - z.x).abs() < 1e-12 && (im - z.y).abs() < 1e-12, "{e}");
        }
    }

    #[test]
    fn a_point_in_the_set_is_interior_and_one_far_out_escapes_at_once() {
        let m = Fractal::new(Set::Mandel, 30);
        assert_eq!(m.value(DVec3::new(-0.1, 0.1, 5.0)), 1.0);
        assert_eq!(m.value(DVec3::new(3.0, 0.0, 0.0)), 0.0);
        // c = 1: 1, 2, 5 escapes at the second step (index 1).
        assert!((m.value(DVec3::new(1.0, 0.0, 0.0)) - 1.0 / 30.0).abs() < 1e-15);
    }
}
