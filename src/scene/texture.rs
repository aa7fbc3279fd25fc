//! Pigments and textures: what colour a surface has at a point. A pigment's transform maps its
//! pattern space to world space; it includes every transform applied to the object after the
//! pigment was attached, so the pattern follows the object.

use glam::{DVec2, DVec3};

use super::colour::Rgbft;
use super::image::ImageMap;
use super::material::Finish;
use super::pattern::{BlockPattern, Mapped, Turbulence};
use crate::geometry::transform::Transform;

#[derive(Clone, Debug, PartialEq)]
pub enum PigmentKind {
    Solid(Rgbft),
    /// A block pattern choosing one of its pigments.
    Block {
        pattern: BlockPattern,
        entries: Vec<Pigment>,
        turbulence: Option<Turbulence>,
    },
    /// A value pattern through a colour map.
    Mapped(Mapped),
    Image(ImageMap),
}

/// `warp { repeat V offset O flip F }`: pattern space cut into copies along one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Repeat {
    pub axis: usize,
    /// The signed width of a copy along the axis.
    pub width: f64,
    pub offset: DVec3,
    pub flip: DVec3,
}

impl Repeat {
    fn apply(&self, mut p: DVec3) -> DVec3 {
        let a = self.axis;
        let n = (p[a] / self.width).floor();
        p[a] -= n * self.width;
        p += n * self.offset;
        if n.rem_euclid(2.0) != 0.0 {
            for k in 0..3 {
                if self.flip[k] != 0.0 {
                    p[k] = if k == a { self.width - p[k] } else { -p[k] };
                }
            }
        }
        p
    }
}

/// A step from a pattern's space out toward the world, in written order.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    Transform(Transform),
    Repeat(Repeat),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Pigment {
    pub kind: PigmentKind,
    /// Transforms and warps in written order; a point is taken through them last to first
    /// (transforms inverted) into pattern space.
    pub steps: Vec<Step>,
    /// `uv_mapping`: the pattern is read at (u, v, 0) of the surface, and the object's
    /// transforms do not reach it.
    pub uv: bool,
}

impl Default for Pigment {
    /// POV-Ray's default pigment is black.
    fn default() -> Self {
        Pigment::solid(Rgbft::BLACK)
    }
}

impl Pigment {
    pub fn solid(c: Rgbft) -> Pigment {
        Pigment {
            kind: PigmentKind::Solid(c),
            steps: Vec::new(),
            uv: false,
        }
    }

    /// A transform written in the pigment (or its texture): acts in pattern space, uv space
    /// included.
    pub fn transform(&mut self, t: &Transform) {
        match self.steps.last_mut() {
            Some(Step::Transform(old)) => *old = old.then(t),
            _ => self.steps.push(Step::Transform(*t)),
        }
    }

    /// A transform of the object the pigment is on: the pattern follows it, unless it is read
    /// in the surface's uv coordinates.
    pub fn follow(&mut self, t: &Transform) {
        if !self.uv {
            self.transform(t);
        }
    }

    /// Whether reading this pigment needs surface coordinates (`uv_mapping` on it or on a
    /// pigment inside it).
    pub fn uses_uv(&self) -> bool {
        self.uv
            || match &self.kind {
                PigmentKind::Block { entries, .. } => entries.iter().any(Pigment::uses_uv),
                _ => false,
            }
    }

    pub fn warp(&mut self, r: Repeat) {
        self.steps.push(Step::Repeat(r));
    }

    /// The colour at world point `p`, whose surface coordinates are `uv`.
    pub fn colour_at(&self, p: DVec3, uv: DVec2) -> Rgbft {
        if self.uv {
            self.eval(DVec3::new(uv.x, uv.y, 0.0))
        } else {
            self.eval(p)
        }
    }

    /// The colour at `q` in the space around this pigment.
    fn eval(&self, q: DVec3) -> Rgbft {
        let mut local = q;
        for step in self.steps.iter().rev() {
            local = match step {
                Step::Transform(t) => t.inv_point(local),
                Step::Repeat(r) => r.apply(local),
            };
        }
        match &self.kind {
            PigmentKind::Solid(c) => *c,
            // Entries carry their own steps relative to this pigment's space.
            PigmentKind::Block {
                pattern,
                entries,
                turbulence,
            } => {
                let at = match turbulence {
                    Some(t) if !t.is_none() => t.displace(local),
                    _ => local,
                };
                entries[pattern.select(at)].eval(local)
            }
            PigmentKind::Mapped(m) => m.colour(local),
            PigmentKind::Image(im) => im.colour(local),
        }
    }

    /// True if the pigment can never be transparent (no filter or transmit anywhere).
    pub fn is_opaque(&self) -> bool {
        match &self.kind {
            PigmentKind::Solid(c) => !c.is_transparent(),
            PigmentKind::Block { entries, .. } => entries.iter().all(Pigment::is_opaque),
            PigmentKind::Mapped(m) => m.map.entries.iter().all(|(_, c)| !c.is_transparent()),
            PigmentKind::Image(im) => {
                !im.once
                    && im.filter_all == 0.0
                    && im.transmit_all == 0.0
                    && !im.image.has_transparency
            }
        }
    }
}

#[derive(Clone, Debug, PartialEq, Default)]
pub struct Texture {
    pub pigment: Pigment,
    pub finish: Finish,
}

impl Texture {
    /// A transform written in the texture.
    pub fn transform(&mut self, t: &Transform) {
        self.pigment.transform(t);
    }

    /// A transform of the object the texture is on.
    pub fn follow(&mut self, t: &Transform) {
        self.pigment.follow(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::pattern::ValuePattern;

    fn checker() -> Pigment {
        Pigment {
            kind: PigmentKind::Block {
                pattern: BlockPattern::Checker,
                entries: vec![
                    Pigment::solid(Rgbft::rgb(DVec3::ONE)),
                    Pigment::solid(Rgbft::BLACK),
                ],
                turbulence: None,
            },
            steps: Vec::new(),
            uv: false,
        }
    }

    #[test]
    fn pattern_follows_its_transform() {
        let mut p = checker();
        p.transform(&Transform::scale(DVec3::splat(0.5)));
        // Cells are now half as big: x = 0.75 is in the second cell.
        let at = |p: &Pigment, x| p.colour_at(DVec3::new(x, 0.1, 0.1), DVec2::ZERO).rgb;
        assert_eq!(at(&p, 0.75), DVec3::ZERO);
        assert_eq!(at(&p, 0.25), DVec3::ONE);
    }

    #[test]
    fn transforms_apply_in_written_order() {
        // gradient x scale 2 translate 0.5x reads frac((x - 0.5) / 2).
        let mut p = Pigment {
            kind: PigmentKind::Mapped(Mapped::new(ValuePattern::Gradient(DVec3::X))),
            steps: Vec::new(),
            uv: false,
        };
        p.transform(&Transform::scale(DVec3::splat(2.0)));
        p.transform(&Transform::translate(DVec3::new(0.5, 0.0, 0.0)));
        let v = p.colour_at(DVec3::new(1.3, 0.0, 0.0), DVec2::ZERO).rgb.x;
        assert!((v - 0.4).abs() < 1e-12, "{v}");
    }

    #[test]
    fn uv_mapped_pigments_ignore_object_transforms() {
        let mut p = checker();
        p.uv = true;
        p.transform(&Transform::scale(DVec3::splat(0.5))); // in uv space
        p.follow(&Transform::translate(DVec3::new(0.5, 0.0, 0.0))); // the object's: ignored
        let at = |u, v| p.colour_at(DVec3::new(9.0, 9.0, 9.0), DVec2::new(u, v)).rgb;
        assert_eq!(at(0.25, 0.25), DVec3::ONE);
        assert_eq!(at(0.75, 0.25), DVec3::ZERO);
    }

    #[test]
    fn repeat_warps_copy_pattern_space() {
        let r = Repeat {
            axis: 0,
            width: 2.0,
            offset: DVec3::new(0.0, 1.0, 0.0),
            flip: DVec3::ZERO,
        };
        assert_eq!(
            r.apply(DVec3::new(5.0, 0.0, 0.0)),
            DVec3::new(1.0, 2.0, 0.0)
        );
        assert_eq!(
            r.apply(DVec3::new(-0.5, 0.0, 0.0)),
            DVec3::new(1.5, -1.0, 0.0)
        );
        let f = Repeat {
            flip: DVec3::new(1.0, 0.0, 1.0),
            offset: DVec3::ZERO,
            ..r
        };
        // Odd copies mirror: along the axis within the copy, and z negated.
        assert_eq!(
            f.apply(DVec3::new(2.5, 1.0, 3.0)),
            DVec3::new(1.5, 1.0, -3.0)
        );
        assert_eq!(
            f.apply(DVec3::new(4.5, 1.0, 3.0)),
            DVec3::new(0.5, 1.0, 3.0)
        );
    }
}
