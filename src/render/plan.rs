//! The render plan: which effects this scene calls for, decided once before rendering. The
//! tracer asks the plan; it never rediscovers effects per ray. What nothing asks for (shadow rays,
//! reflection, refraction, supersampling) is never computed.

use std::fmt::Write as _;

use super::sampling::Antialias;

/// Effects and their reasons.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Per light: whether it casts shadow rays (not `shadowless`, and some object casts shadows).
    pub shadow_lights: Vec<bool>,
    /// Some object casts shadows and may be transparent: shadow rays must look for every
    /// crossing, not just the first.
    pub transparent_shadows: bool,
    /// Some material reflects.
    pub reflection: bool,
    /// Some material shows what is under its top layer (filter or transmit): its lower layers
    /// or what is behind it.
    pub transmission: bool,
    /// Some transparent material has an index of refraction other than 1.
    pub refraction: bool,
    /// Some finish has a highlight (phong or specular).
    pub highlights: bool,
    /// The scene has fog: rays lose light and gain the fog's colour along their length.
    pub fog: bool,
    /// The scene has a sky_sphere: a ray that meets nothing reads its pigments.
    pub sky: bool,
    /// Samples per pixel side (1: one ray through each pixel centre).
    pub aa: Antialias,
    /// Per shadow-casting area light: its samples per point at most, and its `adaptive` level.
    pub area_lights: Vec<(u32, Option<u32>)>,
    /// Recursion limits: `max_trace_level` and `adc_bailout`.
    pub max_trace_level: u32,
    pub adc_bailout: f64,
    /// Facts for the explanation.
    pub light_count: usize,
    pub shadowless_lights: usize,
    pub object_count: usize,
    pub no_shadow_objects: usize,
}

impl Plan {
    /// Nothing beyond ambient, diffuse and opaque shadows from point lights: the tracer then
    /// runs a kernel with every other effect compiled out.
    pub fn direct_only(&self) -> bool {
        !self.reflection
            && !self.transmission
            && !self.highlights
            && !self.transparent_shadows
            && self.area_lights.is_empty()
            && !self.fog
    }

    pub fn shadows(&self) -> bool {
        self.shadow_lights.iter().any(|&s| s)
    }

    /// The plan in words, one line per effect: `prism render --explain`.
    pub fn explain(&self) -> String {
        let mut s = String::new();
        let on_off = |b: bool| if b { "on " } else { "off" };
        let shadow_reason = if self.light_count == 0 {
            "no light sources".to_string()
        } else if self.shadowless_lights == self.light_count {
            "every light is shadowless".to_string()
        } else if self.no_shadow_objects == self.object_count {
            "every object is no_shadow".to_string()
        } else {
            let n = self.shadow_lights.iter().filter(|&&b| b).count();
            format!("{n} of {} lights cast shadows", self.light_count)
        };
        let _ = writeln!(
            s,
            "shadow rays:      {} — {shadow_reason}",
            on_off(self.shadows())
        );
        if self.shadows() {
            let _ = writeln!(
                s,
                "  transparent:    {} — {}",
                on_off(self.transparent_shadows),
                if self.transparent_shadows {
                    "a shadow-casting object lets light through: shadow rays collect every crossing"
                } else {
                    "every shadow-casting object is opaque: a shadow ray stops at its first hit"
                }
            );
        }
        if !self.area_lights.is_empty() {
            let parts: Vec<String> = self
                .area_lights
                .iter()
                .map(|(n, adaptive)| match adaptive {
                    Some(a) => format!("up to {n} samples, adaptive {a}"),
                    None => format!("{n} samples"),
                })
                .collect();
            let _ = writeln!(
                s,
                "  soft shadows:   on  — {} area light{} ({}); adaptive ones trace more samples only where their corners differ",
                self.area_lights.len(),
                if self.area_lights.len() == 1 { "" } else { "s" },
                parts.join("; ")
            );
        }
        let _ = writeln!(
            s,
            "reflection:       {} — {}",
            on_off(self.reflection),
            if self.reflection {
                "a finish has reflection"
            } else {
                "no finish has reflection"
            }
        );
        let _ = writeln!(
            s,
            "transmission:     {} — {}",
            on_off(self.transmission),
            if self.transmission {
                "a pigment has filter or transmit"
            } else {
                "no pigment has filter or transmit"
            }
        );
        let _ = writeln!(
            s,
            "refraction:       {} — {}",
            on_off(self.refraction),
            if self.refraction {
                "a transparent material has ior ≠ 1"
            } else {
                "no material has ior ≠ 1 with filter/transmit"
            }
        );
        let _ = writeln!(
            s,
            "highlights:       {} — {}",
            on_off(self.highlights),
            if self.highlights {
                "a finish has phong or specular"
            } else {
                "no finish has phong or specular"
            }
        );
        let _ = writeln!(
            s,
            "fog:              {} — {}",
            on_off(self.fog),
            if self.fog {
                "the scene has fog: every ray outside solid objects is fogged by its length"
            } else {
                "no fog"
            }
        );
        let _ = writeln!(
            s,
            "sky:              {} — {}",
            on_off(self.sky),
            if self.sky {
                "a sky_sphere: rays that meet nothing read its pigments"
            } else {
                "rays that meet nothing see the background colour"
            }
        );
        let _ = writeln!(
            s,
            "recursion:        max_trace_level {}, rays weighing less than adc_bailout {:.4} are not traced",
            self.max_trace_level, self.adc_bailout
        );
        let _ = writeln!(
            s,
            "supersampling:    {} — {}",
            on_off(self.aa.is_on()),
            self.aa.describe()
        );
        let _ = writeln!(
            s,
            "kernel:           {}",
            if self.direct_only() {
                "direct light only — every other effect is compiled out"
            } else {
                "general"
            }
        );
        s
    }
}
