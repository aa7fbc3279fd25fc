//! Pigments and textures: what colour a surface has at a point. A pigment's transform maps its
//! pattern space to world space; it includes every transform applied to the object after the
//! pigment was attached, so the pattern follows the object.

use glam::DVec3;

use super::colour::Rgbft;
use super::material::Finish;
use crate::geometry::transform::Transform;

/// Patterns that choose one of a list of pigments.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pattern {
    /// `checker`: parity of floor(x) + floor(y) + floor(z); even picks the first entry.
    Checker,
}

impl Pattern {
    /// Which entry of the list applies at `p` (pattern space).
    pub fn select(self, p: DVec3) -> usize {
        match self {
            Pattern::Checker => {
                // POV-Ray 3.7 nudges coordinates by 1e-10 so a surface at an integer (a floor at
                // y = 0) does not flicker between cells from rounding.
                const NUDGE: f64 = 1e-10;
                let s = (p.x + NUDGE).floor() + (p.y + NUDGE).floor() + (p.z + NUDGE).floor();
                (s.rem_euclid(2.0) != 0.0) as usize
            }
        }
    }

    pub fn entries(self) -> usize {
        match self {
            Pattern::Checker => 2,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum PigmentKind {
    Solid(Rgbft),
    List(Pattern, Vec<Pigment>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Pigment {
    pub kind: PigmentKind,
    /// Pattern space to world space; `None` is the identity.
    pub transform: Option<Transform>,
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
            transform: None,
        }
    }

    pub fn transform(&mut self, t: &Transform) {
        self.transform = Some(match &self.transform {
            Some(old) => old.then(t),
            None => *t,
        });
    }

    /// The colour at world point `p`.
    pub fn colour_at(&self, p: DVec3) -> Rgbft {
        let local = match &self.transform {
            Some(t) => t.inv_point(p),
            None => p,
        };
        match &self.kind {
            PigmentKind::Solid(c) => *c,
            PigmentKind::List(pattern, entries) => {
                // Entries carry their own transforms relative to this pigment's space.
                entries[pattern.select(local)].colour_at(local)
            }
        }
    }

    /// True if the pigment can never be transparent (no filter or transmit anywhere).
    pub fn is_opaque(&self) -> bool {
        match &self.kind {
            PigmentKind::Solid(c) => !c.is_transparent(),
            PigmentKind::List(_, entries) => entries.iter().all(Pigment::is_opaque),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Default)]
pub struct Texture {
    pub pigment: Pigment,
    pub finish: Finish,
}

impl Texture {
    pub fn transform(&mut self, t: &Transform) {
        self.pigment.transform(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checker_cell_at_origin_is_the_first_colour() {
        assert_eq!(Pattern::Checker.select(DVec3::new(0.5, 0.0, 0.5)), 0);
        assert_eq!(Pattern::Checker.select(DVec3::new(1.5, 0.0, 0.5)), 1);
        assert_eq!(Pattern::Checker.select(DVec3::new(-0.5, 0.0, 0.5)), 1);
    }

    #[test]
    fn checker_ignores_rounding_below_a_floor_at_zero() {
        // A hit on plane y = 0 computed as y = -1e-17 stays in the cell above.
        assert_eq!(Pattern::Checker.select(DVec3::new(0.5, -1e-17, 0.5)), 0);
        assert_eq!(Pattern::Checker.select(DVec3::new(0.5, -1e-9, 0.5)), 1);
    }

    #[test]
    fn pattern_follows_its_transform() {
        let mut p = Pigment {
            kind: PigmentKind::List(
                Pattern::Checker,
                vec![
                    Pigment::solid(Rgbft::rgb(DVec3::ONE)),
                    Pigment::solid(Rgbft::BLACK),
                ],
            ),
            transform: None,
        };
        p.transform(&Transform::scale(DVec3::splat(0.5)));
        // Cells are now half as big: x = 0.75 is in the second cell.
        assert_eq!(p.colour_at(DVec3::new(0.75, 0.1, 0.1)).rgb, DVec3::ZERO);
        assert_eq!(p.colour_at(DVec3::new(0.25, 0.1, 0.1)).rgb, DVec3::ONE);
    }
}
