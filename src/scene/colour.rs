//! Colours as POV-Ray has them: linear rgb with filter and transmit.

use glam::DVec3;

/// A colour with POV-Ray's two transparencies: `filter` (light through, tinted by the colour)
/// and `transmit` (light through, untinted).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rgbft {
    pub rgb: DVec3,
    pub filter: f64,
    pub transmit: f64,
}

impl Rgbft {
    pub const BLACK: Rgbft = Rgbft {
        rgb: DVec3::ZERO,
        filter: 0.0,
        transmit: 0.0,
    };

    pub const WHITE: Rgbft = Rgbft {
        rgb: DVec3::ONE,
        filter: 0.0,
        transmit: 0.0,
    };

    pub fn rgb(rgb: DVec3) -> Rgbft {
        Rgbft {
            rgb,
            filter: 0.0,
            transmit: 0.0,
        }
    }

    pub fn from_array(c: [f64; 5]) -> Rgbft {
        Rgbft {
            rgb: DVec3::new(c[0], c[1], c[2]),
            filter: c[3],
            transmit: c[4],
        }
    }

    pub fn to_array(self) -> [f64; 5] {
        [
            self.rgb.x,
            self.rgb.y,
            self.rgb.z,
            self.filter,
            self.transmit,
        ]
    }

    /// Whether light passes through at all.
    pub fn is_transparent(&self) -> bool {
        self.filter != 0.0 || self.transmit != 0.0
    }

    /// The colour light takes on passing through this surface: `rgb * filter + transmit`.
    pub fn transmitted(&self) -> DVec3 {
        self.rgb * self.filter + DVec3::splat(self.transmit)
    }

    /// Every channel times `k`.
    pub fn scale(self, k: f64) -> Rgbft {
        Rgbft {
            rgb: self.rgb * k,
            filter: self.filter * k,
            transmit: self.transmit * k,
        }
    }

    pub fn lerp(self, other: Rgbft, t: f64) -> Rgbft {
        Rgbft {
            rgb: self.rgb.lerp(other.rgb, t),
            filter: self.filter + (other.filter - self.filter) * t,
            transmit: self.transmit + (other.transmit - self.transmit) * t,
        }
    }
}

impl std::ops::Add for Rgbft {
    type Output = Rgbft;

    /// Channel by channel.
    fn add(self, o: Rgbft) -> Rgbft {
        Rgbft {
            rgb: self.rgb + o.rgb,
            filter: self.filter + o.filter,
            transmit: self.transmit + o.transmit,
        }
    }
}

/// POV-Ray's luminance weights (`.gray`).
pub fn grey(c: DVec3) -> f64 {
    0.297 * c.x + 0.589 * c.y + 0.114 * c.z
}

/// The sRGB transfer function, linear to encoded.
pub fn srgb_encode(x: f64) -> f64 {
    if x <= 0.0031308 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

/// The sRGB transfer function, encoded to linear.
pub fn srgb_decode(x: f64) -> f64 {
    if x <= 0.04045 {
        x / 12.92
    } else {
        ((x + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_matches_pov_ray_spot_values() {
        // Measured on POV-Ray 3.7 output: 0.5 -> 188, 0.2 -> 124, 0.01 -> 25, 0.9 -> 243.
        for (v, q) in [
            (0.5, 188.0),
            (0.2, 124.0),
            (0.01, 25.0),
            (0.9, 243.0),
            (0.002, 7.0),
        ] {
            assert_eq!((srgb_encode(v) * 255.0 + 0.5).floor(), q, "{v}");
        }
    }

    #[test]
    fn srgb_round_trips() {
        for i in 0..=100 {
            let x = i as f64 / 100.0;
            assert!((srgb_decode(srgb_encode(x)) - x).abs() < 1e-12);
        }
    }

    #[test]
    fn transmitted_light_is_filtered_by_colour_plus_transmit() {
        let c = Rgbft {
            rgb: DVec3::new(1.0, 0.5, 0.0),
            filter: 0.5,
            transmit: 0.25,
        };
        assert_eq!(c.transmitted(), DVec3::new(0.75, 0.5, 0.25));
    }
}
