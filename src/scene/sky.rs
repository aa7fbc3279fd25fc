//! `sky_sphere { }`: what a ray that meets nothing sees, from its direction alone. The pigments
//! are layers on a sphere at infinity, read at the ray's direction (through the sky's
//! transforms), the last written on top; the background shows through what they let through.
//! POV-Ray 3.7 composites the layers as it would a layered texture on a real sphere; before
//! 3.7 (and without `#version`) it used an older rule, kept here for the older scenes.

use glam::DVec3;

use super::colour::Rgbft;
use super::texture::Pigment;
use crate::geometry::transform::Transform;

#[derive(Clone, Debug, PartialEq)]
pub struct SkySphere {
    /// In written order: the last is the top layer.
    pub pigments: Vec<Pigment>,
    /// Sky space to world space (`rotate`, `scale`, ... written in the sky_sphere).
    pub transform: Transform,
    /// `emission` (3.7): scales the layers' light.
    pub emission: DVec3,
}

impl Default for SkySphere {
    fn default() -> Self {
        SkySphere {
            pigments: Vec::new(),
            transform: Transform::IDENTITY,
            emission: DVec3::ONE,
        }
    }
}

impl SkySphere {
    pub fn transform(&mut self, t: &Transform) {
        self.transform = self.transform.then(t);
    }
}

/// The colour a ray that meets nothing sees of the background alone: from 3.7 its transmit
/// shows black, before 3.7 (and without `#version`) the colour is taken whole (measured).
pub fn background_seen(bg: Rgbft, legacy: bool) -> DVec3 {
    if legacy {
        bg.rgb
    } else {
        bg.rgb * (1.0 - bg.transmit)
    }
}

/// The sky a prepared scene shows: its sky sphere over its background.
#[derive(Clone, Debug)]
pub struct Sky {
    pub sphere: SkySphere,
    pub background: Rgbft,
    /// The compositing rule of POV-Ray before 3.7.
    pub legacy: bool,
}

impl Sky {
    /// The colour seen along the unit direction `dir`.
    pub fn colour(&self, dir: DVec3) -> DVec3 {
        // POV-Ray takes the direction through the sky's transforms as it would a point.
        let dir = dir.normalize_or_zero();
        let p = if self.sphere.transform.is_identity() {
            dir
        } else {
            self.sphere.transform.inv_point(dir)
        };
        if self.legacy {
            self.legacy_colour(p)
        } else {
            self.layered_colour(p)
        }
    }

    /// 3.7: each layer adds its colour by its opacity, through what the layers above it let
    /// through (their colour times filter, plus transmit); the background, as it is seen
    /// alone, is the bottom layer.
    fn layered_colour(&self, p: DVec3) -> DVec3 {
        let mut col = DVec3::ZERO;
        let mut through = DVec3::ONE;
        for pigment in self.sphere.pigments.iter().rev() {
            let c = pigment.eval(p);
            let opacity = 1.0 - c.filter - c.transmit;
            col += c.rgb * opacity * through * self.sphere.emission;
            through *= c.rgb * c.filter + DVec3::splat(c.transmit);
        }
        col + background_seen(self.background, false) * through
    }

    /// Before 3.7: the layers' filter and transmit multiply down the stack, each layer adding
    /// its colour by what is left; the emission scales the sum; the background shows through
    /// the stack's filter and transmit.
    fn legacy_colour(&self, p: DVec3) -> DVec3 {
        let mut col = DVec3::ZERO;
        let mut filter = Rgbft {
            rgb: DVec3::ONE,
            filter: 1.0,
            transmit: 1.0,
        };
        let mut left = 1.0;
        for pigment in self.sphere.pigments.iter().rev() {
            let c = pigment.eval(p);
            col += c.rgb * left * (1.0 - c.filter - c.transmit);
            filter = Rgbft {
                rgb: filter.rgb * c.rgb,
                filter: filter.filter * c.filter,
                transmit: filter.transmit * c.transmit,
            };
            left = filter.filter.abs() + filter.transmit.abs();
        }
        col *= self.sphere.emission;
        col + self.background.rgb * (filter.rgb * filter.filter + DVec3::splat(filter.transmit))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sky(pigments: Vec<Pigment>, legacy: bool) -> Sky {
        Sky {
            sphere: SkySphere {
                pigments,
                ..SkySphere::default()
            },
            background: Rgbft::rgb(DVec3::new(0.0, 0.0, 1.0)),
            legacy,
        }
    }

    /// The figures POV-Ray 3.7.0 gives for a background `rgbft <1, 0.5, 0.2, 0.2, 0.3>` under
    /// the sky written (measured with a 16-bit render, decoded to linear).
    #[test]
    fn layers_composite_as_pov_ray_composites_them() {
        let bg = Rgbft::from_array([1.0, 0.5, 0.2, 0.2, 0.3]);
        let p = |c: [f64; 5]| Pigment::solid(Rgbft::from_array(c));
        let cases = [
            (
                vec![p([0.0, 1.0, 0.0, 0.0, 0.5])],
                1.0,
                false,
                [0.35, 0.675, 0.07],
            ),
            (
                vec![p([0.0, 1.0, 0.0, 0.5, 0.0]), p([0.0, 0.0, 1.0, 0.0, 0.3])],
                1.0,
                false,
                [0.0, 0.2025, 0.7],
            ),
            (
                vec![p([0.0, 1.0, 0.0, 0.0, 0.5])],
                0.5,
                false,
                [0.35, 0.425, 0.07],
            ),
            (
                vec![p([0.0, 1.0, 0.0, 0.0, 0.5])],
                1.0,
                true,
                [0.5, 0.75, 0.1],
            ),
            (
                vec![p([0.0, 1.0, 0.0, 0.5, 0.0]), p([0.0, 0.0, 1.0, 0.0, 0.3])],
                1.0,
                true,
                [0.0, 0.15, 0.7],
            ),
            (
                vec![p([0.0, 1.0, 0.0, 0.0, 0.5])],
                0.5,
                true,
                [0.5, 0.5, 0.1],
            ),
        ];
        for (pigments, emission, legacy, want) in cases {
            let sky = Sky {
                sphere: SkySphere {
                    pigments,
                    emission: DVec3::splat(emission),
                    ..SkySphere::default()
                },
                background: bg,
                legacy,
            };
            let got = sky.colour(DVec3::Z);
            assert!(
                (got - DVec3::from_array(want)).length() < 1e-3,
                "{legacy} {got} {want:?}"
            );
        }
        assert!((background_seen(bg, false) - DVec3::new(0.7, 0.35, 0.14)).length() < 1e-12);
        assert_eq!(background_seen(bg, true), DVec3::new(1.0, 0.5, 0.2));
    }

    #[test]
    fn an_opaque_top_layer_hides_what_is_under_it() {
        let red = Pigment::solid(Rgbft::rgb(DVec3::X));
        let green = Pigment::solid(Rgbft::rgb(DVec3::Y));
        for legacy in [false, true] {
            let c = sky(vec![green.clone(), red.clone()], legacy).colour(DVec3::Z);
            assert!((c - DVec3::X).length() < 1e-12, "{c}");
        }
    }

    #[test]
    fn a_clear_layer_shows_the_background() {
        let clear = Pigment::solid(Rgbft {
            rgb: DVec3::ONE,
            filter: 0.0,
            transmit: 1.0,
        });
        for legacy in [false, true] {
            let c = sky(vec![clear.clone()], legacy).colour(DVec3::Y);
            assert!((c - DVec3::Z).length() < 1e-12, "{c}");
        }
    }
}
