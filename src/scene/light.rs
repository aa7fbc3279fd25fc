//! Light sources: point lights (and the spot and area variants POV-Ray has).

use std::sync::Arc;

use glam::DVec3;

use super::object::Object;

#[derive(Clone, Debug)]
pub struct Light {
    pub position: DVec3,
    /// Linear colour; POV-Ray's default for a light without one is black.
    pub colour: DVec3,
    pub shadowless: bool,
    /// `fade_distance`, `fade_power`: none by default (no falloff with distance).
    pub fade_distance: f64,
    pub fade_power: f64,
    pub kind: LightKind,
    /// `area_light`: soft shadows from a grid of samples.
    pub area: Option<AreaLight>,
    /// `looks_like { }`: the object that shows where the light is, moved with it; it joins the
    /// scene's objects (casting no shadow) when the light is placed, and the light keeps none.
    pub looks_like: Option<Arc<Object>>,
}

/// Two lights are equal when they light the same way and look like the same object (the same
/// one, not an equal copy: objects have no equality of their own).
impl PartialEq for Light {
    fn eq(&self, o: &Self) -> bool {
        let same_look = match (&self.looks_like, &o.looks_like) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        };
        self.position == o.position
            && self.colour == o.colour
            && self.shadowless == o.shadowless
            && self.fade_distance == o.fade_distance
            && self.fade_power == o.fade_power
            && self.kind == o.kind
            && self.area == o.area
            && same_look
    }
}

/// `area_light <a>, <b>, n1, n2 [adaptive N] [jitter] [circular] [orient]`: a rectangle of
/// `n1` x `n2` samples spanning `a` and `b` edge to edge around the light's position. Only the
/// shadow test uses the samples; the lighting comes from the centre (POV-Ray's default,
/// `area_illumination off`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaLight {
    pub a: DVec3,
    pub b: DVec3,
    pub n1: u32,
    pub n2: u32,
    /// `adaptive N`: subdivide the grid past level N only where corners differ; `None`
    /// subdivides everywhere (every sample traced).
    pub adaptive: Option<u32>,
    pub jitter: bool,
    pub circular: bool,
    pub orient: bool,
}

/// POV-Ray's largest area-light grid side.
pub const MAX_AREA_SAMPLES: u32 = 256;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    Point,
    Spot(Spot),
    Parallel { point_at: DVec3 },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spot {
    pub point_at: DVec3,
    /// Degrees: full intensity inside `radius`, none beyond `falloff`.
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
}

impl Default for Light {
    fn default() -> Self {
        Light {
            position: DVec3::ZERO,
            colour: DVec3::ZERO,
            shadowless: false,
            fade_distance: 0.0,
            fade_power: 0.0,
            kind: LightKind::Point,
            area: None,
            looks_like: None,
        }
    }
}

impl Light {
    /// Moves the light (its position and the point it aims at) by `t`.
    pub fn transform(&mut self, t: &crate::geometry::transform::Transform) {
        self.position = t.point(self.position);
        match &mut self.kind {
            LightKind::Spot(s) => s.point_at = t.point(s.point_at),
            LightKind::Parallel { point_at } => *point_at = t.point(*point_at),
            LightKind::Point => {}
        }
        if let Some(a) = &mut self.area {
            a.a = t.vector(a.a);
            a.b = t.vector(a.b);
        }
        if let Some(o) = &mut self.looks_like {
            Arc::make_mut(o).transform(t);
        }
    }

    /// POV-Ray's distance attenuation: with `fade_power` set, `2 / (1 + (d / fade_distance)^p)`.
    pub fn fade(&self, distance: f64) -> f64 {
        if self.fade_power <= 0.0 {
            1.0
        } else if self.fade_distance != 0.0 {
            2.0 / (1.0 + (distance / self.fade_distance).powf(self.fade_power))
        } else {
            distance.powf(-self.fade_power)
        }
    }
}
