//! Finish and interior: how a surface reflects light and what is inside it. POV-Ray's defaults.

use glam::DVec3;

/// `reflection { min, max [fresnel] [falloff F] [exponent E] [metallic M] }`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reflection {
    pub min: DVec3,
    pub max: DVec3,
    pub fresnel: bool,
    pub falloff: f64,
    pub exponent: f64,
    pub metallic: f64,
}

impl Default for Reflection {
    fn default() -> Self {
        Reflection {
            min: DVec3::ZERO,
            max: DVec3::ZERO,
            fresnel: false,
            falloff: 1.0,
            exponent: 1.0,
            metallic: 0.0,
        }
    }
}

impl Reflection {
    pub fn is_none(&self) -> bool {
        self.min == DVec3::ZERO && self.max == DVec3::ZERO
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Finish {
    pub ambient: DVec3,
    pub emission: DVec3,
    pub diffuse: f64,
    pub brilliance: f64,
    pub phong: f64,
    pub phong_size: f64,
    pub specular: f64,
    /// As written; the highlight exponent is `1 / roughness`.
    pub roughness: f64,
    pub metallic: f64,
    pub reflection: Reflection,
    pub conserve_energy: bool,
    /// `irid { }`: a thin film's interference colours on the lit parts.
    pub irid: Option<Irid>,
}

/// `irid { amount thickness T turbulence V }`: each light's diffuse and highlights are scaled
/// per channel by `1 + amount cos(2 pi d (|N.L| + |N.E|) / wavelength)`, with the film's
/// thickness `d` varied by turbulence over the surface (POV-Ray's, at the world point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Irid {
    pub amount: f64,
    pub thickness: f64,
    pub turbulence: f64,
}

impl Default for Finish {
    /// POV-Ray 3.7's default finish.
    fn default() -> Self {
        Finish {
            ambient: DVec3::splat(0.1),
            emission: DVec3::ZERO,
            diffuse: 0.6,
            brilliance: 1.0,
            phong: 0.0,
            phong_size: 40.0,
            specular: 0.0,
            roughness: 0.05,
            metallic: 0.0,
            reflection: Reflection::default(),
            conserve_energy: false,
            irid: None,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interior {
    pub ior: f64,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub fade_colour: DVec3,
    /// `caustics c`, kept as POV-Ray keeps it (45 c): the exponent of the fake caustics that
    /// brighten the shadow of a see-through surface where it faces the light; 0 for none.
    pub caustics: f64,
    /// The object is `hollow`: fog and other atmosphere reach the rays inside it (POV-Ray
    /// keeps the flag with the interior).
    pub hollow: bool,
}

impl Default for Interior {
    fn default() -> Self {
        Interior {
            ior: 1.0,
            fade_distance: 0.0,
            fade_power: 0.0,
            fade_colour: DVec3::ZERO,
            caustics: 0.0,
            hollow: false,
        }
    }
}

impl Interior {
    /// POV-Ray's interior fade over a distance `d` travelled inside.
    pub fn fade(&self, d: f64) -> DVec3 {
        if self.fade_distance == 0.0 {
            return DVec3::ONE;
        }
        let c = self.fade_colour;
        if self.fade_power >= 1000.0 {
            let k = d / self.fade_distance;
            DVec3::new(
                (-(1.0 - c.x) * k).exp(),
                (-(1.0 - c.y) * k).exp(),
                (-(1.0 - c.z) * k).exp(),
            )
        } else {
            c + (DVec3::ONE - c) / (1.0 + (d / self.fade_distance).powf(self.fade_power))
        }
    }
}
