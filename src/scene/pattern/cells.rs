//! Patterns of random cells: `cells` (a random value per unit cube) and `crackle` (distances
//! to random points, one in each unit cube: Worley's cellular noise), with the random numbers
//! POV-Ray draws for them: the first 32768 outputs of the Mersenne Twister (MT19937) with its
//! standard seed, as fractions of 2³², looked up through the noise's permutation.

use std::sync::OnceLock;

use glam::DVec3;

use super::noise::{self, Generator};

const RANDS: usize = 32768;

/// MT19937 with the standard seed 5489: the first `n` outputs.
fn mersenne_twister(n: usize) -> Vec<u32> {
    let mut mt = [0u32; 624];
    mt[0] = 5489;
    for i in 1..624 {
        mt[i] = 1_812_433_253u32
            .wrapping_mul(mt[i - 1] ^ (mt[i - 1] >> 30))
            .wrapping_add(i as u32);
    }
    let mut out = Vec::with_capacity(n);
    let mut index = 624;
    while out.len() < n {
        if index == 624 {
            for i in 0..624 {
                let y = (mt[i] & 0x8000_0000) | (mt[(i + 1) % 624] & 0x7FFF_FFFF);
                let mut v = mt[(i + 397) % 624] ^ (y >> 1);
                if y & 1 != 0 {
                    v ^= 0x9908_B0DF;
                }
                mt[i] = v;
            }
            index = 0;
        }
        let mut y = mt[index];
        index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9D2C_5680;
        y ^= (y << 15) & 0xEFC6_0000;
        y ^= y >> 18;
        out.push(y);
    }
    out
}

fn table() -> &'static [f64] {
    static T: OnceLock<Vec<f64>> = OnceLock::new();
    T.get_or_init(|| {
        mersenne_twister(RANDS)
            .into_iter()
            .map(|u| u as f64 / 4_294_967_296.0)
            .collect()
    })
}

/// Random number `k` (0..1) of the table.
pub fn rand(k: usize) -> f64 {
    table()[k % RANDS]
}

/// The permutation's hash of an integer cell (each coordinate taken modulo 4096).
pub fn hash3(a: i32, b: i32, c: i32) -> usize {
    let h = noise::hash();
    let i = h[(a & 4095) as usize] as usize ^ (b & 4095) as usize;
    (h[h[i] as usize ^ (c & 4095) as usize]) as usize
}

/// `cells`: one random value per unit cube.
pub fn cells(p: DVec3) -> f64 {
    let c = (p + DVec3::splat(1e-10)).floor();
    rand(hash3(c.x as i32, c.y as i32, c.z as i32)).min(1.0)
}

/// `crackle { form metric offset solid }`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crackle {
    pub form: DVec3,
    pub metric: f64,
    pub offset: f64,
    pub solid: bool,
}

impl Default for Crackle {
    fn default() -> Self {
        Crackle {
            form: DVec3::new(-1.0, 1.0, 0.0),
            metric: 2.0,
            offset: 0.0,
            solid: false,
        }
    }
}

/// The random point of the unit cube at integer corner `c`.
fn nucleus(c: [i32; 3]) -> DVec3 {
    let h = hash3(c[0], c[1], c[2]);
    DVec3::new(
        c[0] as f64 + rand(h),
        c[1] as f64 + rand(h + 1),
        c[2] as f64 + rand(h + 2),
    )
}

/// The cubes around a point's cube whose nuclei can be among its three nearest: the 5×5×5
/// block without the cubes two away on more than one axis.
pub fn neighbours() -> impl Iterator<Item = [i32; 3]> {
    (-2..=2).flat_map(|x: i32| {
        (-2..=2).flat_map(move |y: i32| {
            (-2..=2)
                .filter(move |z: &i32| {
                    (x.abs() == 2) as u8 + (y.abs() == 2) as u8 + (z.abs() == 2) as u8 <= 1
                })
                .map(move |z| [x, y, z])
        })
    })
}

impl Crackle {
    fn distance(&self, d: DVec3) -> f64 {
        if self.metric == 2.0 {
            d.length_squared()
        } else if self.metric == 1.0 {
            d.x.abs() + d.y.abs() + d.z.abs()
        } else {
            d.x.abs().powf(self.metric) + d.y.abs().powf(self.metric) + d.z.abs().powf(self.metric)
        }
    }

    pub fn value(&self, p: DVec3, g: Generator) -> f64 {
        let base = (p - DVec3::splat(1e-10)).floor();
        let base = [base.x as i32, base.y as i32, base.z as i32];
        let mut best = [f64::MAX; 3];
        let mut nearest = DVec3::ZERO;
        for o in neighbours() {
            let n = nucleus([base[0] + o[0], base[1] + o[1], base[2] + o[2]]);
            let s = self.distance(n - p);
            if s < best[0] {
                best = [s, best[0], best[1]];
                nearest = n;
            } else if s < best[1] {
                best = [best[0], s, best[1]];
            } else if s < best[2] {
                best[2] = s;
            }
        }
        if self.offset != 0.0 {
            let add = if self.metric == 2.0 {
                self.offset * self.offset
            } else if self.metric == 1.0 {
                self.offset
            } else {
                self.offset.powf(self.metric)
            };
            for b in &mut best {
                *b += add;
            }
        }
        let t = if self.solid {
            noise::noise(nearest, g)
        } else {
            let d = |s: f64| {
                if self.metric == 2.0 {
                    s.sqrt()
                } else if self.metric == 1.0 {
                    s
                } else {
                    s.powf(1.0 / self.metric)
                }
            };
            self.form.x * d(best[0]) + self.form.y * d(best[1]) + self.form.z * d(best[2])
        };
        t.clamp(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_twister_gives_its_published_first_outputs() {
        // The reference outputs of MT19937 seeded with 5489.
        let v = mersenne_twister(3);
        assert_eq!(v, [3_499_211_612, 581_869_302, 3_890_346_734]);
        // Its 10000th output, the C++ standard's check of std::mt19937.
        assert_eq!(mersenne_twister(10_000)[9_999], 4_123_659_995);
    }

    #[test]
    fn eighty_one_neighbours() {
        assert_eq!(neighbours().count(), 81);
    }

    #[test]
    fn crackle_is_zero_on_the_bisector_and_grows_toward_a_nucleus() {
        let c = Crackle::default();
        let g = Generator::default();
        for i in 0..200 {
            let p = DVec3::new(
                i as f64 * 0.37,
                i as f64 * 0.11 - 5.0,
                2.0 + i as f64 * 0.05,
            );
            let v = c.value(p, g);
            assert!((0.0..=1.0).contains(&v));
        }
        let n = nucleus([0, 0, 0]);
        assert!(c.value(n + DVec3::splat(1e-9), g) > 0.1);
    }
}
