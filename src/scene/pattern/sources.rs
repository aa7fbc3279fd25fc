//! `ripples` and `waves`: concentric waves from ten sources near the origin (POV-Ray's default
//! `number_of_waves`), placed by the vector noise; `waves` gives each source its own frequency,
//! drawn from the C library's generator as POV-Ray draws it.

use std::sync::OnceLock;

use glam::DVec3;

use super::noise;
use super::wave::cycloidal;

/// POV-Ray's default `global_settings { number_of_waves }`.
pub const WAVES: usize = 10;

struct Sources {
    centres: Vec<DVec3>,
    frequencies: Vec<f64>,
}

fn sources() -> &'static Sources {
    static S: OnceLock<Sources> = OnceLock::new();
    S.get_or_init(|| {
        let mut state: i32 = -560_851_967;
        let mut centres = Vec::with_capacity(WAVES);
        let mut frequencies = Vec::with_capacity(WAVES);
        for i in 0..WAVES {
            centres.push(noise::vector(DVec3::new(i as f64, 0.0, 0.0)).normalize_or_zero());
            state = state.wrapping_mul(1_812_433_253).wrapping_add(12_345);
            frequencies.push(((state >> 16) & 0x7FFF) as f64 * 0.000030518509476 + 0.01);
        }
        Sources {
            centres,
            frequencies,
        }
    })
}

/// The offset from each source and its distance (1 at the source itself).
fn offsets(p: DVec3) -> impl Iterator<Item = (usize, DVec3, f64)> {
    sources().centres.iter().enumerate().map(move |(i, c)| {
        let d = p - *c;
        let l = d.length();
        (i, d, if l == 0.0 { 1.0 } else { l })
    })
}

pub fn ripples(p: DVec3, frequency: f64, phase: f64) -> f64 {
    let sum: f64 = offsets(p)
        .map(|(_, _, l)| cycloidal(l * frequency + phase))
        .sum();
    0.5 * (1.0 + sum / WAVES as f64)
}

pub fn waves(p: DVec3, frequency: f64, phase: f64) -> f64 {
    let f = &sources().frequencies;
    let sum: f64 = offsets(p)
        .map(|(i, _, l)| cycloidal(l * frequency * f[i] + phase) / f[i])
        .sum();
    0.2 * (2.5 + sum / WAVES as f64)
}

/// How `ripples` as a normal moves a normal at `p`, for a bump size `amount`.
pub fn ripples_normal(p: DVec3, frequency: f64, phase: f64, amount: f64) -> DVec3 {
    offsets(p)
        .map(|(_, d, l)| d * (cycloidal(l * frequency + phase) * amount / (l * WAVES as f64)))
        .sum()
}

/// How `waves` as a normal moves a normal at `p`.
pub fn waves_normal(p: DVec3, frequency: f64, phase: f64, amount: f64) -> DVec3 {
    let f = &sources().frequencies;
    offsets(p)
        .map(|(i, d, l)| {
            d * (cycloidal(l * frequency * f[i] + phase) * amount / f[i] / (l * WAVES as f64))
        })
        .sum()
}
