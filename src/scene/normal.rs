//! `normal { }`: a pattern that tilts the shading normal, as POV-Ray perturbs it. The perturbed
//! normal drives diffuse, highlights, reflection and refraction; the geometry (and so where
//! rays start) keeps the true one.
//!
//! `bumps`, `dents`, `wrinkles`, `ripples`, `waves` and `quilted` have normals of their own,
//! made from the vector noise or their waves. Every other pattern tilts the normal by its
//! slope: POV-Ray samples it at the four corners of a tetrahedron `accuracy` across around the
//! point (no sample at the point itself) and adds each corner's direction weighted by its value,
//! which is `-(2/15) bump_size ∇v` in pattern space.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::pattern::geometric::{cube_offset, quilt_cubic};
use super::pattern::{Kind, Pattern, Pick, Warps, blend, noise, sources};
use crate::geometry::transform::Transform;

/// POV-Ray's default `bump_size` and `accuracy`.
pub const DEFAULT_BUMP_SIZE: f64 = 0.5;
pub const DEFAULT_ACCURACY: f64 = 0.02;

/// The corners of the tetrahedron the slope is sampled on.
const PYRAMID: [DVec3; 4] = [
    DVec3::new(0.942809041, -0.333333333, 0.0),
    DVec3::new(-0.471404521, -0.333333333, 0.816496581),
    DVec3::new(-0.471404521, -0.333333333, -0.816496581),
    DVec3::new(0.0, 1.0, 0.0),
];

#[derive(Clone, Debug, PartialEq)]
pub struct Normal {
    pub pattern: Pattern,
    pub warps: Warps,
    /// How far the normal tilts (single precision, as POV-Ray keeps it). A normal with a map
    /// of normals does not use its own: each entry tilts by its own.
    pub bump_size: f64,
    /// The size of the tetrahedron a slope is sampled on.
    pub accuracy: f64,
    /// `uv_mapping`: read at (u, v, 0).
    pub uv: bool,
    pub map: Option<NormalMap>,
}

/// What a normal's pattern value picks.
#[derive(Clone, Debug, PartialEq)]
pub enum NormalMap {
    /// `normal_map { [v normal] ... }`, or the list after an index pattern (entries at 0, 1,
    /// 2, ...): the entries' tilts, blended between the two the value falls between; for
    /// `average` all of them, weighted by their values. An entry reads the point and the normal
    /// as they are in this normal's space. None: an entry that tilts nothing.
    Normals(Arc<Vec<(f64, Option<Normal>)>>),
    /// `slope_map { [v <height, slope>] ... }`: the value goes through the heights and slopes
    /// before the slope is sampled.
    Slopes(Arc<Vec<(f64, DVec2)>>),
}

impl Normal {
    pub fn new(pattern: Pattern) -> Normal {
        Normal {
            pattern,
            warps: Warps::default(),
            bump_size: DEFAULT_BUMP_SIZE,
            accuracy: DEFAULT_ACCURACY,
            uv: false,
            map: None,
        }
    }

    /// A transform written in the normal (or its texture).
    pub fn transform(&mut self, t: &Transform) {
        self.warps.transform(t);
    }

    /// A transform of the object it is on.
    pub fn follow(&mut self, t: &Transform) {
        if !self.uv {
            self.transform(t);
        }
    }

    /// The unit normal `n` (world space, facing the viewer) tilted at world point `p`.
    pub fn perturb(&self, n: DVec3, p: DVec3, uv: DVec2) -> DVec3 {
        let at = if self.uv {
            DVec3::new(uv.x, uv.y, 0.0)
        } else {
            p
        };
        let m = self.warps.normal_in(n).normalize_or(n);
        let q = self.pattern.inner(self.warps.apply(at));
        let m = match &self.map {
            Some(NormalMap::Normals(e)) => {
                let by = (self.pattern.kind != Kind::Average).then(|| self.pattern.value_inner(q));
                let mut sum = DVec3::ZERO;
                blend::for_each_share(e, by, |w, e| {
                    sum += w * e.as_ref().map_or(m, |e| e.perturb(m, q, uv));
                });
                sum
            }
            Some(NormalMap::Slopes(s)) => self.sampled(m, q, |v| slope_height(s, v)),
            None => self.own(m, q),
        };
        let out = self.warps.normal_out(m.normalize_or(n));
        out.normalize_or(n)
    }

    /// The pattern's own tilt of `m` (in pattern space) at the inner point `q`.
    fn own(&self, mut m: DVec3, q: DVec3) -> DVec3 {
        let a = self.bump_size;
        let shaping = &self.pattern.shaping;
        let g = self.pattern.generator;
        match self.pattern.kind {
            Kind::Bumps => m += a * noise::vector(q),
            Kind::Dents => m += noise::noise(q, g).powi(3) * a * noise::vector(q),
            Kind::Wrinkles => {
                let mut r = DVec3::ZERO;
                let mut scale = 1.0;
                for _ in 0..10 {
                    r += noise::vector(q * scale).abs() / scale;
                    scale *= 2.0;
                }
                m += a * r;
            }
            Kind::Ripples => {
                m += sources::ripples_normal(q, shaping.frequency, shaping.phase, a);
            }
            Kind::Waves => m += sources::waves_normal(q, shaping.frequency, shaping.phase, a),
            Kind::Quilted { control0, control1 } => {
                let v = cube_offset(q);
                m += a * quilt_cubic(v.length(), control0, control1) * v;
            }
            Kind::BumpMap(ref image) => return image.bump(q, m, a),
            _ => return self.sampled(m, q, |v| v),
        }
        m
    }

    /// `m` tilted by the slope of the pattern's value through `height`, sampled around `q`.
    fn sampled(&self, mut m: DVec3, q: DVec3, height: impl Fn(f64) -> f64) -> DVec3 {
        let k = self.bump_size * -5.0 * (0.02 / self.accuracy);
        for c in PYRAMID {
            m += height(self.pattern.value_inner(q + self.accuracy * c)) * k * c;
        }
        m
    }
}

/// A value through a slope map: between two entries the cubic with their heights and slopes
/// (the slopes per unit of the stretch between them, as POV-Ray has it); outside the map, or
/// at an entry, that entry's height.
fn slope_height(map: &[(f64, DVec2)], v: f64) -> f64 {
    match blend::pick(map.iter().map(|x| x.0), v) {
        Pick::One(i) => map.get(i).map_or(v, |x| x.1.x),
        Pick::Between { lo, hi, t } => {
            let (h1, s1) = (map[lo].1.x, map[lo].1.y);
            let (h2, s2) = (map[hi].1.x, map[hi].1.y);
            let t2 = t * t;
            t2 * t * (s1 + s2 + 2.0 * (h1 - h2)) - t2 * (2.0 * s1 + s2 + 3.0 * (h1 - h2))
                + t * s1
                + h1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slope_tilts_the_normal_down_the_gradient_only() {
        // gradient y changes along y alone: a normal along x tilts toward -y, not along z.
        let n = Normal::new(Pattern::new(Kind::Gradient(DVec3::Y)));
        let out = n.perturb(DVec3::X, DVec3::new(0.3, 0.2, 0.1), DVec2::ZERO);
        assert!(out.z.abs() < 1e-9 && out.y < 0.0, "{out}");
    }

    #[test]
    fn bumps_tilt_by_the_vector_noise_and_stay_unit() {
        let n = Normal::new(Pattern::new(Kind::Bumps));
        for i in 0..50 {
            let p = DVec3::new(i as f64 * 0.37, 0.5, -1.0);
            let out = n.perturb(DVec3::Y, p, DVec2::ZERO);
            assert!((out.length() - 1.0).abs() < 1e-12);
            let want = (DVec3::Y + 0.5 * noise::vector(p)).normalize();
            assert!((out - want).length() < 1e-12);
        }
    }
}
