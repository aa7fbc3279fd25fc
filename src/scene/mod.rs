//! What a scene is, independent of how it was written: camera, lights, objects with their shape,
//! transform and material, and the global settings. The evaluator builds it; `render::prepare`
//! reads it. Holds no syntax nodes; `SourceRef`s only where a later stage must point at the text.

pub mod camera;
pub mod colour;
pub mod fog;
pub mod font;
pub mod function;
pub mod heights;
pub mod image;
pub mod light;
pub mod material;
pub mod normal;
pub mod object;
pub mod pattern;
pub mod sky;
pub mod texture;

pub use camera::Camera;
pub use colour::Rgbft;
pub use light::Light;
pub use material::{Finish, Interior, Reflection};
pub use object::{CsgOp, Geometry, Object, ObjectFlags};
pub use texture::{Pigment, PigmentKind, Texture};

use glam::DVec3;

/// `global_settings { ... }` and what POV-Ray derives from `#version`.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// `assumed_gamma`; `None` when the scene gives none.
    pub assumed_gamma: Option<f64>,
    pub ambient_light: DVec3,
    pub max_trace_level: u32,
    pub adc_bailout: f64,
    /// The `#version` in force at the end of the scene; `None` if it never says.
    pub language_version: Option<f64>,
    /// `irid_wavelength`: the film's wavelengths for red, green and blue.
    pub irid_wavelength: DVec3,
    /// The noise generator of `global_settings`, for what reads noise outside a pattern (an
    /// iridescent film's turbulence).
    pub noise_generator: pattern::Generator,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            assumed_gamma: None,
            ambient_light: DVec3::ONE,
            max_trace_level: 5,
            adc_bailout: 1.0 / 255.0,
            language_version: None,
            // POV-Ray 3.7's (its manual's table gives other numbers).
            irid_wavelength: DVec3::new(0.70, 0.52, 0.48),
            noise_generator: pattern::Generator::RangeCorrected,
        }
    }
}

impl Settings {
    /// POV-Ray 3.7: a scene that declares `#version 3.7` (or later) or sets `assumed_gamma`
    /// gets gamma handling; a legacy scene with neither is written without any encoding.
    pub fn output_gamma(&self) -> OutputEncoding {
        match (self.assumed_gamma, self.language_version) {
            (Some(g), _) => OutputEncoding::Srgb { assumed_gamma: g },
            (None, Some(v)) if v >= 3.7 => OutputEncoding::Srgb { assumed_gamma: 1.0 },
            _ => OutputEncoding::Linear,
        }
    }

    /// Scenes before 3.7 (or without `#version`) attenuate diffuse light through a filtering
    /// pigment by `1 - (filter * max(colour) + transmit)` instead of `1 - filter - transmit`.
    pub fn legacy_opacity(&self) -> bool {
        self.language_version.is_none_or(|v| v < 3.7)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OutputEncoding {
    /// `floor(255 * srgb(clamp(c)^assumed_gamma) + 0.5)`
    Srgb { assumed_gamma: f64 },
    /// `floor(255 * clamp(c) + 0.5)`
    Linear,
}

/// A whole scene, ready to be prepared for rendering.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    pub camera: Camera,
    pub lights: Vec<Light>,
    pub objects: Vec<Object>,
    pub background: Rgbft,
    /// `sky_sphere { }`: None for the background alone.
    pub sky_sphere: Option<sky::SkySphere>,
    /// `fog { }`s, in written order.
    pub fogs: Vec<fog::Fog>,
    pub settings: Settings,
}
