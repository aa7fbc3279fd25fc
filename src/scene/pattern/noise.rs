//! POV-Ray's noise, numerically: the value noise of its `noise_generator` 1 and 2, the Perlin
//! gradient noise of `noise_generator 3`, the vector noise turbulence warps with, and the
//! fractal sums (`turbulence`, `octaves`, `omega`, `lambda`) built on them.
//!
//! How POV-Ray computes these is not in its manual; the rules below were found by studying its
//! behaviour and its sources, and this is our own code for them.
//!
//! **Generators 1 and 2** work on an integer lattice of 4096³ cells. Each lattice corner is given
//! a row `k` of a table of 267 numbers `v` by hashing its three coordinates through a shuffled
//! permutation of 0..4096. At a corner, the noise is a linear function of the offset `d` from it:
//! `v[k]/2 + v[k+1] d.x + v[k+2] d.y + v[k+3] d.z`. Inside a cell the eight corners are blended
//! with the weights of the cubic `3t² - 2t³` along each axis. The vector noise blends three such
//! functions per corner, at rows `k`, `k+4` and `k+8`. Generator 1 then adds 0.5, generator 2 maps
//! the sum's range (-1.05242..0.988997) onto 0..1; both clamp to 0..1.
//!
//! The permutation is a Fisher-Yates shuffle driven by the C library's classic linear
//! congruential generator; the table `v` was measured from POV-Ray (see `noise_table.rs`).
//!
//! **Generator 3** is Perlin's 1985 gradient noise over 2048 unit gradients and a permutation of
//! 0..2048, both drawn from the same generator, rescaled by `0.5 (1.59 n + 0.985)`.

use std::sync::OnceLock;

use glam::DVec3;

use super::noise_table::VALUES;

/// The number of entries in the value table.
pub const TABLE_LEN: usize = 267;

/// `noise_generator` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Generator {
    /// `noise_generator 1`: POV-Ray's noise before 3.5.
    Original,
    /// `noise_generator 2`, the default: the same, range-corrected.
    #[default]
    RangeCorrected,
    /// `noise_generator 3`: Perlin's gradient noise.
    Perlin,
}

impl Generator {
    /// The generator a `noise_generator N` names; None if N is not 1, 2 or 3.
    pub fn from_number(n: f64) -> Option<Generator> {
        match n as i64 {
            1 => Some(Generator::Original),
            2 => Some(Generator::RangeCorrected),
            3 => Some(Generator::Perlin),
            _ => None,
        }
    }

    /// Whether the generator is one of the two whose turbulence uses the noise as it is
    /// (generator 1) rather than stretched (`2 n - 0.5`, the others).
    fn stretches_turbulence(self) -> bool {
        self != Generator::Original
    }
}

/// The C library's linear congruential generator as POV-Ray drives it: a 32-bit state, 15 bits
/// out.
struct Lcg(i32);

impl Lcg {
    fn next(&mut self) -> i32 {
        self.0 = self.0.wrapping_mul(1_812_433_253).wrapping_add(12_345);
        (self.0 >> 16) & 0x7FFF
    }
}

/// The shuffled permutation of 0..4096, twice over so that a sum of two entries indexes it.
pub(super) fn hash() -> &'static [u16; 8192] {
    static H: OnceLock<Box<[u16; 8192]>> = OnceLock::new();
    H.get_or_init(|| {
        let mut h = Box::new([0u16; 8192]);
        for (i, e) in h.iter_mut().take(4096).enumerate() {
            *e = i as u16;
        }
        let mut rng = Lcg(0);
        for i in (0..4096).rev() {
            let j = (rng.next() % 4096) as usize;
            h.swap(i, j);
        }
        let (low, high) = h.split_at_mut(4096);
        high.copy_from_slice(low);
        h
    })
}

/// The lattice cell of one coordinate: its index (0..4096) and the offset in it (0..1).
/// POV-Ray rounds a negative coordinate down unless it lies within 1e-10 below an integer.
#[inline]
fn cell(x: f64) -> (usize, f64) {
    let base = if x >= 0.0 {
        x as i32
    } else {
        (x - (1.0 - 1e-10)) as i32
    };
    (
        (base.wrapping_add(10_000) & 0xFFF) as usize,
        x - base as f64,
    )
}

/// The blending weight `3t² - 2t³`.
#[inline]
fn s_curve(t: f64) -> f64 {
    t * t * (3.0 - 2.0 * t)
}

/// The eight corners of the cell around `p`: each corner's table row and blending weight, and
/// the offsets of `p` from the low corner (`d0`) and from the high one (`d1 = d0 - 1`).
struct Corners {
    rows: [usize; 8],
    weights: [f64; 8],
    d0: DVec3,
}

impl Corners {
    /// Corner `c` has bit 0 set for the high x, bit 1 for the high y, bit 2 for the high z.
    #[inline]
    fn at(p: DVec3) -> Corners {
        let h = hash();
        let (ix, fx) = cell(p.x);
        let (iy, fy) = cell(p.y);
        let (iz, fz) = cell(p.z);
        let (sx, sy, sz) = (s_curve(fx), s_curve(fy), s_curve(fz));
        let wx = [1.0 - sx, sx];
        let wy = [1.0 - sy, sy];
        let wz = [1.0 - sz, sz];
        let mut rows = [0; 8];
        let mut weights = [0.0; 8];
        for c in 0..8 {
            let (bx, by, bz) = (c & 1, (c >> 1) & 1, c >> 2);
            let xy = h[h[ix + bx] as usize ^ (iy + by)] as usize;
            rows[c] = (h[xy ^ (iz + bz)] & 0xFF) as usize;
            weights[c] = wx[bx] * wy[by] * wz[bz];
        }
        Corners {
            rows,
            weights,
            d0: DVec3::new(fx, fy, fz),
        }
    }

    /// The offset of the point from corner `c`.
    #[inline]
    fn offset(&self, c: usize) -> DVec3 {
        DVec3::new(
            self.d0.x - (c & 1) as f64,
            self.d0.y - ((c >> 1) & 1) as f64,
            self.d0.z - (c >> 2) as f64,
        )
    }
}

/// The linear function of table row `k` at offset `d`.
#[inline]
fn ramp(v: &[f64; TABLE_LEN], k: usize, d: DVec3) -> f64 {
    v[k] * 0.5 + v[k + 1] * d.x + v[k + 2] * d.y + v[k + 3] * d.z
}

/// The unclamped value noise at `p` over table `v`, centred on 0: generators 1 and 2 before
/// their final mapping. Linear in `v`, which is how `examples/noise_table.rs` measures it.
pub fn lattice_with(v: &[f64; TABLE_LEN], p: DVec3) -> f64 {
    let c = Corners::at(p);
    (0..8)
        .map(|i| c.weights[i] * ramp(v, c.rows[i], c.offset(i)))
        .sum()
}

/// The vector noise at `p` over table `v` (POV-Ray's `DNoise`), unclamped.
pub fn vector_with(v: &[f64; TABLE_LEN], p: DVec3) -> DVec3 {
    let c = Corners::at(p);
    let mut sum = DVec3::ZERO;
    for i in 0..8 {
        let (k, d, w) = (c.rows[i], c.offset(i), c.weights[i]);
        sum += w * DVec3::new(ramp(v, k, d), ramp(v, k + 4, d), ramp(v, k + 8, d));
    }
    sum
}

/// The noise POV-Ray's patterns read, in 0..1.
pub fn noise(p: DVec3, g: Generator) -> f64 {
    let n = match g {
        Generator::Original => lattice_with(&VALUES, p) + 0.5,
        Generator::RangeCorrected => (lattice_with(&VALUES, p) + 1.05242) * 0.48985582,
        Generator::Perlin => 0.5 * (1.59 * perlin(p) + 0.985),
    };
    n.clamp(0.0, 1.0)
}

/// The vector noise (every generator uses the lattice one), each component about -1..1.
pub fn vector(p: DVec3) -> DVec3 {
    vector_with(&VALUES, p)
}

/// `turbulence`'s parameters: how many octaves, and how each scales the amplitude (`omega`)
/// and the frequency (`lambda`) of the one before.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Octaves {
    pub octaves: u32,
    pub omega: f64,
    pub lambda: f64,
}

impl Default for Octaves {
    /// POV-Ray's defaults.
    fn default() -> Self {
        Octaves {
            octaves: 6,
            omega: 0.5,
            lambda: 2.0,
        }
    }
}

impl Octaves {
    /// `octaves`, `omega` and `lambda` as POV-Ray 3.7 keeps them: omega and lambda in single
    /// precision (which moves the higher octaves by about 1e-8), octaves as an integer.
    pub fn new(octaves: f64, omega: f64, lambda: f64) -> Octaves {
        Octaves {
            octaves: octaves.clamp(1.0, 1e4) as u32,
            omega: omega as f32 as f64,
            lambda: lambda as f32 as f64,
        }
    }

    /// The scalar fractal sum (POV-Ray's `Turbulence`): the first octave is the noise (for
    /// generators 2 and 3 stretched to `2n - 0.5` and clamped), each further octave adds the
    /// noise at `lambda` times the frequency and `omega` times the weight (stretched but not
    /// clamped).
    pub fn scalar(&self, p: DVec3, g: Generator) -> f64 {
        let term = |q: DVec3| {
            let n = noise(q, g);
            if g.stretches_turbulence() {
                2.0 * n - 0.5
            } else {
                n
            }
        };
        let mut value = term(p);
        if g.stretches_turbulence() {
            value = value.clamp(0.0, 1.0);
        }
        let (mut l, mut o) = (self.lambda, self.omega);
        for _ in 1..self.octaves.max(1) {
            value += o * term(p * l);
            l *= self.lambda;
            o *= self.omega;
        }
        value
    }

    /// The vector fractal sum (POV-Ray's `DTurbulence`), as the turbulence warp moves points.
    pub fn vector(&self, p: DVec3) -> DVec3 {
        let mut value = vector(p);
        let (mut l, mut o) = (self.lambda, self.omega);
        for _ in 1..self.octaves.max(1) {
            value += o * vector(p * l);
            l *= self.lambda;
            o *= self.omega;
        }
        value
    }
}

// ---------------------------------------------------------------------------------------------
// Generator 3: gradient noise.
// ---------------------------------------------------------------------------------------------

const GRADIENTS: usize = 2048;

struct Gradients {
    perm: Vec<usize>,
    grad: Vec<DVec3>,
}

fn gradients() -> &'static Gradients {
    static G: OnceLock<Gradients> = OnceLock::new();
    G.get_or_init(|| {
        let n = GRADIENTS;
        let mut rng = Lcg(1);
        let mut grad = vec![DVec3::ZERO; 2 * (n + 1)];
        for g in grad.iter_mut().take(n) {
            // Uniform on the unit sphere: points of the cube kept when inside the ball.
            let v = loop {
                let mut c = [0.0; 3];
                for x in &mut c {
                    *x = ((rng.next() % (2 * n as i32)) - n as i32) as f64 / n as f64;
                }
                let v = DVec3::from_array(c);
                let s = v.length_squared();
                if (1.0e-5..=1.0).contains(&s) {
                    break v / s.sqrt();
                }
            };
            *g = v;
        }
        let mut perm: Vec<usize> = (0..2 * (n + 1))
            .map(|i| if i < n { i } else { 0 })
            .collect();
        // Every other entry, from the top, is swapped with a random one.
        let mut i = n;
        while i > 0 {
            let j = (rng.next() % n as i32) as usize;
            perm.swap(i, j);
            i -= 2;
        }
        for i in 0..n + 2 {
            perm[n + i] = perm[i];
            grad[n + i] = grad[i];
        }
        Gradients { perm, grad }
    })
}

/// Gradient noise in about -1..1.
fn perlin(p: DVec3) -> f64 {
    let g = gradients();
    let setup = |x: f64| {
        let t = x + 10_000_000.023_157_213;
        let it = t.floor();
        let b0 = (it as i64 & (GRADIENTS as i64 - 1)) as usize;
        (b0, (b0 + 1) & (GRADIENTS - 1), t - it)
    };
    let (bx0, bx1, rx) = setup(p.x);
    let (by0, by1, ry) = setup(p.y);
    let (bz0, bz1, rz) = setup(p.z);
    let (i, j) = (g.perm[bx0], g.perm[bx1]);
    let b = [
        [g.perm[i + by0], g.perm[i + by1]],
        [g.perm[j + by0], g.perm[j + by1]],
    ];
    let at = |cx: usize, cy: usize, cz: usize| {
        let bz = if cz == 0 { bz0 } else { bz1 };
        let d = DVec3::new(rx - cx as f64, ry - cy as f64, rz - cz as f64);
        g.grad[b[cx][cy] + bz].dot(d)
    };
    let lerp = |t: f64, a: f64, b: f64| a + t * (b - a);
    let (sx, sy, sz) = (s_curve(rx), s_curve(ry), s_curve(rz));
    let plane = |cz| {
        lerp(
            sy,
            lerp(sx, at(0, 0, cz), at(1, 0, cz)),
            lerp(sx, at(0, 1, cz), at(1, 1, cz)),
        )
    };
    lerp(sz, plane(0), plane(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_permutation_holds_every_index_once() {
        let h = hash();
        let mut seen = [false; 4096];
        for &e in &h[..4096] {
            assert!(!seen[e as usize]);
            seen[e as usize] = true;
        }
        assert_eq!(h[..4096], h[4096..]);
    }

    #[test]
    fn value_noise_is_continuous_across_cells() {
        for g in [
            Generator::Original,
            Generator::RangeCorrected,
            Generator::Perlin,
        ] {
            for &x in &[-3.0, -1.0, 0.0, 2.0, 517.0] {
                let a = noise(DVec3::new(x - 1e-9, 0.3, -0.7), g);
                let b = noise(DVec3::new(x + 1e-9, 0.3, -0.7), g);
                assert!((a - b).abs() < 1e-6, "{g:?} at {x}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn noise_is_in_range() {
        let mut lo = f64::MAX;
        let mut hi = f64::MIN;
        for i in 0..20_000 {
            let t = i as f64 * 0.173;
            let n = noise(
                DVec3::new(t, t * 0.37 - 50.0, t * 1.91),
                Generator::RangeCorrected,
            );
            lo = lo.min(n);
            hi = hi.max(n);
        }
        assert!(
            (0.0..0.2).contains(&lo) && (0.8..=1.0).contains(&hi),
            "{lo}..{hi}"
        );
    }
}
