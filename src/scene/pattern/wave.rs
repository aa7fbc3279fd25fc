//! What happens to a pattern's raw value before a map reads it: `frequency` and `phase`, the
//! wrap into 0..1, and the wave shape (`ramp_wave`, `sine_wave`, ...), in POV-Ray's order.

use std::f64::consts::TAU;

/// The shape applied to a pattern's value after wrapping it into 0..1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wave {
    Ramp,
    Triangle,
    Sine,
    Scallop,
    Cubic,
    /// `poly_wave E`: `v^E`.
    Poly(f64),
}

impl Wave {
    pub fn apply(self, t: f64) -> f64 {
        match self {
            Wave::Ramp => t,
            Wave::Triangle => triangle(t),
            Wave::Sine => (1.0 + cycloidal(t)) / 2.0,
            Wave::Scallop => cycloidal(t * 0.5).abs(),
            Wave::Cubic => t * t * (-2.0 * t + 3.0),
            Wave::Poly(e) => t.powf(e),
        }
    }
}

/// A pattern's value shaping: `frequency F phase P` and a wave.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shaping {
    /// 0 for the patterns whose value is an entry's index (checker, brick, ...): the value is
    /// then not wrapped at all.
    pub frequency: f64,
    pub phase: f64,
    pub wave: Wave,
}

impl Shaping {
    /// The defaults of a pattern with this wave.
    pub fn with_wave(wave: Wave) -> Shaping {
        Shaping {
            frequency: 1.0,
            phase: 0.0,
            wave,
        }
    }

    /// The value a map reads for raw value `v`: scaled and shifted, wrapped with C's
    /// `fmod(v, 1.00001)` (POV-Ray's divisor: a value just at or above 1 stays 1, larger ones
    /// drift by 1e-5 a unit), a negative value lifted into 0..1, then shaped.
    pub fn apply(&self, mut v: f64) -> f64 {
        if self.frequency != 0.0 {
            v = (v * self.frequency + self.phase) % 1.00001;
        }
        if v < 0.0 {
            v -= v.floor();
        }
        self.wave.apply(v)
    }
}

/// `sin(2π v)`, as POV-Ray computes it (from the fraction of `v`, rounded to 1/50000 steps of
/// nothing: the steps cancel; kept for the same rounding).
pub fn cycloidal(v: f64) -> f64 {
    if v >= 0.0 {
        ((v - v.floor()) * 50000.0 / 50000.0 * TAU).sin()
    } else {
        -((-(v + (-v).floor())) * 50000.0 / 50000.0 * TAU).sin()
    }
}

/// The triangle wave: 0 at integers, 1 at halves.
pub fn triangle(v: f64) -> f64 {
    let o = if v >= 0.0 {
        v - v.floor()
    } else {
        v + 1.0 + v.abs().floor()
    };
    if o >= 0.5 { 2.0 * (1.0 - o) } else { 2.0 * o }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn waves() {
        assert_eq!(Wave::Triangle.apply(0.25), 0.5);
        assert_eq!(Wave::Triangle.apply(0.75), 0.5);
        assert!((Wave::Sine.apply(0.25) - 1.0).abs() < 1e-12);
        assert!((Wave::Scallop.apply(0.5) - 1.0).abs() < 1e-12);
        assert_eq!(Wave::Cubic.apply(0.5), 0.5);
        assert_eq!(Wave::Poly(2.0).apply(0.5), 0.25);
    }

    #[test]
    fn wrapping_is_povray_s_fmod() {
        let s = Shaping::with_wave(Wave::Ramp);
        assert_eq!(s.apply(1.0), 1.0);
        assert!((s.apply(10.3) - (10.3f64 % 1.00001)).abs() < 1e-15);
        assert!((s.apply(-0.25) - 0.75).abs() < 1e-12);
        let index = Shaping {
            frequency: 0.0,
            ..s
        };
        assert_eq!(index.apply(2.0), 2.0);
    }

    #[test]
    fn cycloidal_is_a_sine() {
        for i in -20..20 {
            let v = i as f64 * 0.137;
            assert!((cycloidal(v) - (TAU * v).sin()).abs() < 1e-9, "{v}");
            assert!((triangle(v) - triangle(v + 3.0)).abs() < 1e-9);
        }
    }
}
