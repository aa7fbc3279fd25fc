//! Patterns made of noise: `bozo`/`spotted`/`bumps`, `dents`, `granite`, `wrinkles`, `agate`,
//! and the turbulent ones, `marble`, `wood`, `spiral1` and `spiral2`, which add their pattern's
//! turbulence to their value (src/scene/pattern/warp.rs says when a pattern's turbulence moves
//! the point instead).

use std::f64::consts::{PI, TAU};

use glam::DVec3;

use super::noise::{self, Generator};
use super::warp::Turbulence;
use super::wave::{cycloidal, triangle};

pub fn dents(p: DVec3, g: Generator) -> f64 {
    noise::noise(p, g).powi(3)
}

pub fn granite(p: DVec3, g: Generator) -> f64 {
    let q = p * 4.0;
    let mut sum = 0.0;
    let mut f = 1.0;
    for _ in 0..6 {
        let u = noise::noise(q * f, g);
        let t = if g == Generator::Original {
            (0.5 - u).abs()
        } else {
            (1.0 - 2.0 * u).abs().min(0.5)
        };
        sum += t / f;
        f *= 2.0;
    }
    sum
}

pub fn wrinkles(p: DVec3, g: Generator) -> f64 {
    let m = |u: f64| {
        if g == Generator::Original {
            u
        } else {
            (2.0 * u - 0.5).clamp(0.0, 1.0)
        }
    };
    let mut v = m(noise::noise(p, g));
    let mut scale = 1.0;
    for _ in 1..10 {
        scale *= 2.0;
        v += m(noise::noise(p * scale, g)) / scale;
    }
    v / 2.0
}

/// `agate` with `agate_turb` `amount`; `turb` is the pattern's turbulence (agate always has
/// one: its octaves, omega and lambda, POV-Ray's defaults if none were written).
pub fn agate(p: DVec3, amount: f64, turb: &Turbulence, g: Generator) -> f64 {
    let t = amount * turb.octaves.scalar(p, g);
    let n = 0.5 * (cycloidal(1.3 * t + 1.1 * p.z) + 1.0);
    if n < 0.0 { 0.0 } else { n.min(1.0).powf(0.77) }
}

pub fn marble(p: DVec3, turb: Option<&Turbulence>, g: Generator) -> f64 {
    p.x + turb.map_or(0.0, |t| t.amount.x * t.octaves.scalar(p, g))
}

pub fn wood(p: DVec3, turb: Option<&Turbulence>) -> f64 {
    let (px, py) = match turb {
        Some(t) => {
            let d = t.octaves.vector(p);
            (
                cycloidal((p.x + d.x) * t.amount.x),
                cycloidal((p.y + d.y) * t.amount.y),
            )
        }
        None => (0.0, 0.0),
    };
    ((p.x + px).powi(2) + (p.y + py).powi(2)).sqrt()
}

/// `spiral1 N` and `spiral2 N` (`second` for spiral2): N arms around the z axis.
pub fn spiral(p: DVec3, arms: f64, second: bool, turb: Option<&Turbulence>, g: Generator) -> f64 {
    let tv = turb.map_or(0.0, |t| t.amount.x * t.octaves.scalar(p, g));
    let r = (p.x * p.x + p.y * p.y).sqrt();
    let phi = if r == 0.0 {
        0.0
    } else if p.x < 0.0 {
        1.5 * PI - (p.y / r).asin()
    } else {
        0.5 * PI + (p.y / r).asin()
    };
    let v = p.z + r + arms * phi / TAU + tv;
    if second { triangle(r) + triangle(v) } else { v }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_turbulence_marble_is_x_and_wood_the_distance_from_z() {
        let g = Generator::default();
        assert_eq!(marble(DVec3::new(0.3, 5.0, 1.0), None, g), 0.3);
        assert!((wood(DVec3::new(0.3, 0.4, 9.0), None) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn noise_patterns_stay_in_range() {
        let g = Generator::default();
        for i in 0..500 {
            let p = DVec3::new(i as f64 * 0.13, i as f64 * 0.07 - 9.0, 3.1);
            for v in [
                dents(p, g),
                wrinkles(p, g),
                agate(p, 1.0, &Turbulence::default(), g),
            ] {
                assert!((0.0..=1.0).contains(&v), "{v}");
            }
            assert!((0.0..=2.0).contains(&granite(p, g)));
        }
    }
}
