//! `fog { }`: light lost and fog colour gained along a ray, by the distance it travels, as
//! POV-Ray 3.7 computes it. A constant fog (`fog_type 1`) thins light by e^(-d/distance); a
//! ground fog (`fog_type 2`) is dense (1) below `fog_offset` along `up` and thins above it as
//! 1 / (1 + h²), h the height over the offset in units of `fog_alt`, and the ray is thinned by
//! the mean density it crosses. Turbulence shortens the distance the fog acts over, less the
//! longer the ray. Several fogs each thin the light and add their colour, independently.

use glam::DVec3;

use super::colour::Rgbft;
use super::pattern::Generator;
use super::pattern::noise::Octaves;

/// How far a ray that meets nothing travels through fog (POV-Ray's `BOUND_HUGE`).
pub const MISS_DEPTH: f64 = 2.0e10;

/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1e-10;

#[derive(Clone, Debug, PartialEq)]
pub struct Fog {
    /// Ground fog (`fog_type 2`) rather than constant.
    pub ground: bool,
    pub distance: f64,
    /// Its filter tints the light through it, its transmit is the least light let through.
    pub colour: Rgbft,
    /// `turbulence <v>` with its octaves, omega and lambda; None without turbulence.
    pub turbulence: Option<(DVec3, Octaves)>,
    pub turb_depth: f64,
    pub offset: f64,
    pub alt: f64,
    /// The direction height is measured along (unit).
    pub up: DVec3,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            ground: false,
            distance: 0.0,
            colour: Rgbft::BLACK,
            turbulence: None,
            turb_depth: 0.5,
            offset: 0.0,
            alt: 1.0,
            up: DVec3::Y,
        }
    }
}

impl Fog {
    /// The share of light that crosses `width` of this fog along the unit ray from `origin`.
    fn attenuation(&self, origin: DVec3, dir: DVec3, width: f64, g: Generator) -> f64 {
        let mut width = width;
        let density = if self.ground {
            let (p1, p2) = (origin, origin + dir * width);
            let start = (p1.dot(self.up) - self.offset) / self.alt;
            let end = (p2.dot(self.up) - self.offset) / self.alt;
            if let Some((turb, octaves)) = &self.turbulence {
                width = self.turbulent_width(width, (p1 + p2) * 0.5 * *turb, octaves, g);
            }
            if start <= 0.0 {
                if end <= 0.0 {
                    1.0
                } else {
                    (end.atan() - start) / (end - start)
                }
            } else if end <= 0.0 {
                (start.atan() - end) / (start - end)
            } else {
                let delta = start - end;
                if delta.abs() > EPSILON {
                    (start.atan() - end.atan()) / delta
                } else {
                    1.0 / (start * start + 1.0)
                }
            }
        } else {
            if let Some((turb, octaves)) = &self.turbulence {
                let mid = (origin + dir * (width / 2.0)) * *turb;
                width = self.turbulent_width(width, mid, octaves, g);
            }
            1.0
        };
        (-width * density / self.distance).exp()
    }

    /// The distance the fog acts over, shortened by its turbulence at `p`.
    fn turbulent_width(&self, width: f64, p: DVec3, octaves: &Octaves, g: Generator) -> f64 {
        // The further away the less influence turbulence has.
        let k = (-width / self.distance).exp();
        if k == 0.0 || !p.is_finite() {
            return width;
        }
        width * (1.0 - k * (octaves.scalar(p, g) * self.turb_depth).min(1.0))
    }
}

/// `colour`, seen along the unit ray from `origin` at `depth`, through every fog. A shadow ray
/// (`shadow`) only loses light; others also gain the fogs' colour.
pub fn through(
    fogs: &[Fog],
    origin: DVec3,
    dir: DVec3,
    depth: f64,
    colour: DVec3,
    shadow: bool,
    g: Generator,
) -> DVec3 {
    let mut kept = DVec3::ONE;
    let mut gained = DVec3::ZERO;
    for fog in fogs {
        if fog.distance.abs() <= EPSILON {
            continue;
        }
        let c = fog.colour;
        let att = fog.attenuation(origin, dir, depth, g).max(c.transmit);
        kept *= att * (DVec3::splat(1.0 - c.filter) + c.filter * c.rgb);
        if !shadow {
            gained += (1.0 - att) * c.rgb;
        }
    }
    gained + kept * colour
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_fog_blends_by_distance() {
        let fog = Fog {
            distance: 10.0,
            colour: Rgbft::rgb(DVec3::ONE),
            ..Fog::default()
        };
        let g = Generator::RangeCorrected;
        let c = through(
            std::slice::from_ref(&fog),
            DVec3::ZERO,
            DVec3::Z,
            10.0,
            DVec3::ZERO,
            false,
            g,
        );
        let want = 1.0 - (-1.0f64).exp();
        assert!((c - DVec3::splat(want)).length() < 1e-12, "{c}");
        // What meets nothing is all fog.
        let c = through(
            &[fog],
            DVec3::ZERO,
            DVec3::Z,
            MISS_DEPTH,
            DVec3::X,
            false,
            g,
        );
        assert!((c - DVec3::ONE).length() < 1e-12);
    }

    #[test]
    fn ground_fog_thins_with_height_and_a_level_ray_stays_finite() {
        let fog = Fog {
            ground: true,
            distance: 5.0,
            colour: Rgbft::rgb(DVec3::ONE),
            ..Fog::default()
        };
        let g = Generator::RangeCorrected;
        let low = through(
            std::slice::from_ref(&fog),
            DVec3::ZERO,
            DVec3::X,
            5.0,
            DVec3::ZERO,
            false,
            g,
        );
        let high = through(
            std::slice::from_ref(&fog),
            DVec3::new(0.0, 3.0, 0.0),
            DVec3::X,
            5.0,
            DVec3::ZERO,
            false,
            g,
        );
        assert!(low.x > high.x && high.x > 0.0, "{low} {high}");
        // Along the layer's top, out to the far distance: no NaN.
        let c = through(
            &[fog],
            DVec3::ZERO,
            DVec3::X,
            MISS_DEPTH,
            DVec3::ZERO,
            false,
            g,
        );
        assert!(c.is_finite() && (c - DVec3::ONE).length() < 1e-9, "{c}");
    }
}
