//! Where a pixel's rays go, as POV-Ray 3.7 antialiases:
//!
//! - no antialiasing: one ray through each pixel's centre;
//! - method 1 (`+AM1`): every pixel's centre is traced; a pixel whose colour differs from its
//!   left or top neighbour's by at least the threshold is supersampled, and so is that
//!   neighbour, once each: an `n` x `n` grid of sub-cell centres averaged with the centre sample
//!   (which so counts twice for odd `n`). `--aa N` is this with threshold 0: every pixel;
//! - method 2 (`+AM2`): the pixels' corners are traced (shared between neighbours); a pixel whose
//!   corners differ is split into four, recursively to the depth, and each part is the mean of
//!   its corners.
//!
//! Colours are compared as POV-Ray does: the sum of the channel differences after encoding each
//! channel with the antialiasing gamma 2.5. Work is done in 32x32 tiles, as POV-Ray's render
//! blocks: method 1 looks at the row above and the column left of a tile but supersamples only
//! inside it, so the image does not depend on the order tiles are rendered in.
//!
//! Jitter, when asked for, moves each sample by a hash of its position and the seed: the same
//! render gives the same image, and a sample shared by two pixels moves the same way for both.

use glam::DVec3;

use super::tracer::Tracer;
use crate::scene::Camera;

/// POV-Ray's `Antialias_Gamma`.
const AA_GAMMA: f64 = 2.5;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AaMethod {
    /// One ray per pixel.
    Off,
    /// POV-Ray's `+AM1`.
    NonAdaptive,
    /// POV-Ray's `+AM2`.
    Adaptive,
}

/// How to antialias: POV-Ray's `+AM`, `+A` (threshold), `+R` (depth) and `+J` (jitter).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Antialias {
    pub method: AaMethod,
    /// Colours at least this far apart are supersampled (POV-Ray's default 0.3).
    pub threshold: f64,
    /// Method 1: samples per side of the grid; method 2: levels of subdivision (1..=9).
    pub depth: u32,
    /// Jitter as a fraction of the sample spacing (0: none).
    pub jitter: f64,
    pub seed: u64,
}

impl Default for Antialias {
    fn default() -> Self {
        Antialias::off()
    }
}

impl Antialias {
    pub fn off() -> Antialias {
        Antialias {
            method: AaMethod::Off,
            threshold: 0.3,
            depth: 3,
            jitter: 0.0,
            seed: 0,
        }
    }

    /// Every pixel supersampled on an `n` x `n` grid (`n <= 1`: off): POV-Ray's
    /// `+AM1 +A0.0 +Rn -J`.
    pub fn grid(n: u32) -> Antialias {
        if n <= 1 {
            return Antialias::off();
        }
        Antialias {
            method: AaMethod::NonAdaptive,
            threshold: 0.0,
            depth: n,
            ..Antialias::off()
        }
    }

    pub fn is_on(&self) -> bool {
        self.method != AaMethod::Off
    }

    /// In words, for `--explain`.
    pub fn describe(&self) -> String {
        match self.method {
            AaMethod::Off => "one ray per pixel".to_string(),
            AaMethod::NonAdaptive if self.threshold <= 0.0 => format!(
                "every pixel on a {0}×{0} grid besides its centre (method 1, threshold 0)",
                self.depth
            ),
            AaMethod::NonAdaptive => format!(
                "a {0}×{0} grid where neighbours differ by {1} or more (method 1)",
                self.depth, self.threshold
            ),
            AaMethod::Adaptive => format!(
                "corners, split up to {} times where they differ by {} or more (method 2)",
                self.depth.saturating_sub(1),
                self.threshold
            ),
        }
    }
}

/// POV-Ray's colour distance for antialiasing.
fn distance(a: DVec3, b: DVec3) -> f64 {
    let enc = |c: DVec3| {
        let c = c.clamp(DVec3::ZERO, DVec3::ONE);
        DVec3::new(
            c.x.powf(1.0 / AA_GAMMA),
            c.y.powf(1.0 / AA_GAMMA),
            c.z.powf(1.0 / AA_GAMMA),
        )
    };
    let d = (enc(a) - enc(b)).abs();
    d.x + d.y + d.z
}

/// A value in -0.5..0.5 from a sample position and the seed (SplitMix64's finaliser).
fn hash(x: f64, y: f64, seed: u64, axis: u64) -> f64 {
    let mut z = (x.to_bits().rotate_left(17) ^ y.to_bits())
        .wrapping_add(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15))
        .wrapping_add(axis.wrapping_mul(0xD1B5_4A32_D192_ED03));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

struct Sampler<'t, 'p> {
    tracer: &'t mut Tracer<'p>,
    w: u32,
    h: u32,
    aa: Antialias,
}

impl Sampler<'_, '_> {
    /// The colour at image point (`px`, `py`) (pixel `x` spans `x..x+1`), moved by up to
    /// `jitter` pixels if jitter is on.
    fn sample(&mut self, px: f64, py: f64, jitter: f64) -> DVec3 {
        let (mut px, mut py) = (px, py);
        if jitter > 0.0 {
            px += jitter * hash(px, py, self.aa.seed, 0);
            py += jitter * hash(px, py, self.aa.seed, 1);
        }
        let (sx, sy) = Camera::screen(px, py, self.w, self.h);
        self.tracer.camera_ray(sx, sy)
    }

    fn centre(&mut self, x: u32, y: u32) -> DVec3 {
        self.sample(x as f64 + 0.5, y as f64 + 0.5, 0.0)
    }

    /// Method 1's supersampling of pixel (`x`, `y`) whose centre sample is `centre`.
    fn grid(&mut self, x: u32, y: u32, centre: DVec3) -> DVec3 {
        let n = self.aa.depth.max(1);
        let step = 1.0 / n as f64;
        let jitter = self.aa.jitter * step;
        let mut sum = centre;
        for j in 0..n {
            for i in 0..n {
                let px = x as f64 + (i as f64 + 0.5) * step;
                let py = y as f64 + (j as f64 + 0.5) * step;
                sum += self.sample(px, py, jitter);
            }
        }
        self.tracer.stats.supersamples += (n * n) as u64;
        sum / (n * n + 1) as f64
    }

    /// Method 2: the square of half-size `half` around (`cx`, `cy`) with corner colours `c`
    /// (top-left, top-right, bottom-left, bottom-right), split `level` more times at most.
    fn subdivide(&mut self, cx: f64, cy: f64, half: f64, level: u32, c: [DVec3; 4]) -> DVec3 {
        let differ = level > 0
            && (0..4).any(|i| (i + 1..4).any(|j| distance(c[i], c[j]) >= self.aa.threshold));
        if !differ {
            return (c[0] + c[1] + c[2] + c[3]) / 4.0;
        }
        let jitter = self.aa.jitter / ((1u32 << self.aa.depth.min(9)) + 1) as f64;
        let top = self.sample(cx, cy - half, jitter);
        let left = self.sample(cx - half, cy, jitter);
        let mid = self.sample(cx, cy, jitter);
        let right = self.sample(cx + half, cy, jitter);
        let bottom = self.sample(cx, cy + half, jitter);
        self.tracer.stats.supersamples += 5;
        let q = half / 2.0;
        let l = level - 1;
        let a = self.subdivide(cx - q, cy - q, q, l, [c[0], top, left, mid]);
        let b = self.subdivide(cx + q, cy - q, q, l, [top, c[1], mid, right]);
        let d = self.subdivide(cx - q, cy + q, q, l, [left, mid, c[2], bottom]);
        let e = self.subdivide(cx + q, cy + q, q, l, [mid, right, bottom, c[3]]);
        (a + b + d + e) / 4.0
    }
}

/// The colours of the pixels `x0..x1` x `y0..y1` of a `w` x `h` image, row by row.
pub fn tile(
    tracer: &mut Tracer<'_>,
    (x0, y0, x1, y1): (u32, u32, u32, u32),
    w: u32,
    h: u32,
    aa: &Antialias,
) -> Vec<DVec3> {
    let mut s = Sampler {
        tracer,
        w,
        h,
        aa: *aa,
    };
    let (tw, th) = ((x1 - x0) as usize, (y1 - y0) as usize);
    match aa.method {
        AaMethod::Off => {
            let mut out = Vec::with_capacity(tw * th);
            for y in y0..y1 {
                for x in x0..x1 {
                    out.push(s.centre(x, y));
                }
            }
            out
        }
        AaMethod::NonAdaptive => method1(&mut s, (x0, y0, x1, y1)),
        AaMethod::Adaptive => {
            // The corners of every pixel of the tile, shared.
            let cw = tw + 1;
            let mut corners = Vec::with_capacity(cw * (th + 1));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    corners.push(s.sample(x as f64, y as f64, 0.0));
                }
            }
            let mut out = Vec::with_capacity(tw * th);
            for j in 0..th {
                for i in 0..tw {
                    let c = [
                        corners[j * cw + i],
                        corners[j * cw + i + 1],
                        corners[(j + 1) * cw + i],
                        corners[(j + 1) * cw + i + 1],
                    ];
                    let (cx, cy) = (
                        (x0 as usize + i) as f64 + 0.5,
                        (y0 as usize + j) as f64 + 0.5,
                    );
                    out.push(s.subdivide(cx, cy, 0.5, aa.depth.clamp(1, 9) - 1, c));
                }
            }
            out
        }
    }
}

/// Method 1 over one tile; the row above it and the column left of it are traced for the
/// comparisons but never supersampled.
fn method1(s: &mut Sampler<'_, '_>, (x0, y0, x1, y1): (u32, u32, u32, u32)) -> Vec<DVec3> {
    // A grid with one extra row and column before the tile: index (x - x0 + 1, y - y0 + 1).
    let gw = (x1 - x0 + 1) as usize;
    let gh = (y1 - y0 + 1) as usize;
    let at = |x: u32, y: u32| (y + 1 - y0) as usize * gw + (x + 1 - x0) as usize;
    let mut colour = vec![DVec3::ZERO; gw * gh];
    // Done: supersampled already, or outside the tile.
    let mut done = vec![false; gw * gh];
    if y0 > 0 {
        for x in x0..x1 {
            colour[at(x, y0 - 1)] = s.centre(x, y0 - 1);
            done[at(x, y0 - 1)] = true;
        }
    }
    if x0 > 0 {
        for y in y0..y1 {
            colour[at(x0 - 1, y)] = s.centre(x0 - 1, y);
            done[at(x0 - 1, y)] = true;
        }
    }
    let thr = s.aa.threshold;
    for y in y0..y1 {
        for x in x0..x1 {
            let p = at(x, y);
            colour[p] = s.centre(x, y);
            let left = (x > 0).then(|| at(x - 1, y));
            let top = (y > 0).then(|| at(x, y - 1));
            let left_diff = left.is_some_and(|l| distance(colour[l], colour[p]) >= thr);
            let top_diff = top.is_some_and(|t| distance(colour[t], colour[p]) >= thr);
            for (n, nx, ny, diff) in [
                (left, x.wrapping_sub(1), y, left_diff),
                (top, x, y.wrapping_sub(1), top_diff),
            ] {
                if let Some(n) = n
                    && diff
                    && !done[n]
                {
                    colour[n] = s.grid(nx, ny, colour[n]);
                    done[n] = true;
                }
            }
            if (left_diff || top_diff) && !done[p] {
                colour[p] = s.grid(x, y, colour[p]);
                done[p] = true;
            }
        }
    }
    let mut out = Vec::with_capacity(((x1 - x0) * (y1 - y0)) as usize);
    for y in y0..y1 {
        for x in x0..x1 {
            out.push(colour[at(x, y)]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_is_the_sum_of_gamma_encoded_differences() {
        // POV-Ray: black against grey c triggers +A0.3 from c = 0.00316 (3 c^0.4 = 0.3).
        assert!(distance(DVec3::ZERO, DVec3::splat(0.003)) < 0.3);
        assert!(distance(DVec3::ZERO, DVec3::splat(0.0033)) >= 0.3);
        assert_eq!(distance(DVec3::ONE, DVec3::ONE), 0.0);
        // Colours beyond 0..1 compare as clipped.
        assert_eq!(distance(DVec3::splat(2.0), DVec3::ONE), 0.0);
    }

    #[test]
    fn jitter_is_a_function_of_position_and_seed() {
        let a = hash(1.25, 3.5, 7, 0);
        assert_eq!(a, hash(1.25, 3.5, 7, 0));
        assert_ne!(a, hash(1.25, 3.5, 8, 0));
        assert_ne!(a, hash(1.25, 3.5, 7, 1));
        for i in 0..1000 {
            let v = hash(i as f64 * 0.37, 1.0, 3, 0);
            assert!((-0.5..0.5).contains(&v));
        }
    }
}
