//! Patterns: the functions of pattern space that pick or blend a pigment's colours (and, with
//! the textures issue, normals and textures), as POV-Ray 3.7 computes them.
//!
//! A pattern is read at a point that has come in from the world through its transforms and
//! warps (`warp.rs`). Its raw value goes through `frequency`, `phase`, POV-Ray's wrap and a
//! wave shape (`wave.rs`) and then a map (`blend.rs`). The patterns whose value is an entry's
//! index (`checker`, `brick`, ...: `block.rs`) have frequency 0, so their value is the index
//! itself. Noise is POV-Ray's own (`noise.rs`), numerically.
//!
//! One file per family: `block.rs`, `geometric.rs` (gradient, radial, onion, boxed, ...),
//! `noisy.rs` (bozo, granite, agate, marble, wood, ...), `cells.rs` (cells, crackle),
//! `sources.rs` (ripples, waves), `fractal.rs` (mandel, julia, magnet), `pigmented.rs`
//! (pigment_pattern), `image_pattern.rs` (image_pattern, bump_map).

use std::sync::Arc;

use glam::DVec3;

use super::colour::Rgbft;
use super::function::Function;
use super::texture::Pigment;
use image_pattern::ImagePattern;

pub mod blend;
pub mod block;
pub mod cells;
pub mod fractal;
pub mod geometric;
pub mod image_pattern;
pub mod noise;
mod noise_table;
pub mod noisy;
pub mod pigmented;
pub mod sources;
pub mod warp;
pub mod wave;

pub use blend::{ColourMap, MAX_MAP_ENTRIES, Pick};
pub use block::Block;
pub use cells::Crackle;
pub use fractal::Fractal;
pub use noise::Generator;
pub use warp::{Repeat, Turbulence, Warp, Warps};
pub use wave::{Shaping, Wave};

/// Which pattern, with the parameters it is written with.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    Block(Block),
    /// `gradient V`, V a unit vector.
    Gradient(DVec3),
    Radial,
    Onion,
    Boxed,
    Spherical,
    Cylindrical,
    Planar,
    Leopard,
    Quilted {
        control0: f64,
        control1: f64,
    },
    Bozo,
    Spotted,
    Bumps,
    Dents,
    Granite,
    Wrinkles,
    Agate {
        amount: f64,
    },
    Marble,
    Wood,
    Spiral {
        arms: f64,
        second: bool,
    },
    Ripples,
    Waves,
    Cells,
    Crackle(Crackle),
    /// `mandel`, `julia`, `magnet`.
    Fractal(Fractal),
    /// `average`: no value of its own; the map's entries are averaged, weighted by their
    /// values.
    Average,
    /// `function { }`: a user function of the point.
    Function(Arc<Function>),
    /// `pigment_pattern { }`: a pigment's grey value.
    PigmentPattern(Arc<Pigment>),
    /// `image_pattern { }`: an image's index or grey value.
    ImagePattern(Arc<ImagePattern>),
    /// A normal's `bump_map { }`: tilts by the image's heights; as a value, the image's.
    BumpMap(Arc<ImagePattern>),
    /// A texture's `material_map { }`: the number of the texture the image picks, of `count`.
    MaterialMap {
        image: Arc<ImagePattern>,
        count: usize,
    },
}

impl Kind {
    /// The wave a pattern has unless told otherwise.
    pub fn default_wave(&self) -> Wave {
        match self {
            Kind::Marble | Kind::Wood | Kind::Spiral { .. } => Wave::Triangle,
            _ => Wave::Ramp,
        }
    }

    /// Whether the pattern's turbulence goes into its value rather than moving the point.
    fn turbulence_in_value(&self) -> bool {
        matches!(self, Kind::Marble | Kind::Wood)
    }

    /// Whether the pattern reads noise (so its generator matters).
    pub fn uses_noise(&self) -> bool {
        matches!(
            self,
            Kind::Bozo
                | Kind::Spotted
                | Kind::Bumps
                | Kind::Dents
                | Kind::Granite
                | Kind::Wrinkles
                | Kind::Agate { .. }
                | Kind::Crackle(Crackle { solid: true, .. })
        )
    }

    /// POV-Ray's colour map for the pattern when it is given none.
    pub fn default_map(&self) -> ColourMap {
        let rgb = |r, g, b| Rgbft::rgb(DVec3::new(r, g, b));
        let entries = match self {
            Kind::Radial => vec![
                (0.0, rgb(0.0, 1.0, 1.0)),
                (0.333, rgb(1.0, 1.0, 0.0)),
                (0.666, rgb(1.0, 0.0, 1.0)),
                (1.0, rgb(0.0, 1.0, 1.0)),
            ],
            Kind::Marble => vec![
                (0.0, rgb(0.9, 0.8, 0.8)),
                (0.9, rgb(0.9, 0.08, 0.08)),
                (0.9, rgb(0.0, 0.0, 0.0)),
            ],
            Kind::Wood => vec![
                (0.6, rgb(0.666, 0.312, 0.2)),
                (0.6, rgb(0.4, 0.1333, 0.066)),
            ],
            Kind::Agate { .. } => vec![
                (0.0, rgb(1.0, 1.0, 1.0)),
                (0.5, rgb(0.95, 0.75, 0.5)),
                (0.5, rgb(0.9, 0.7, 0.5)),
                (0.6, rgb(0.9, 0.7, 0.4)),
                (0.6, rgb(1.0, 0.7, 0.4)),
                (1.0, rgb(0.6, 0.3, 0.0)),
            ],
            Kind::Fractal(f) if f.set == fractal::Set::Mandel && f.exponent == 2 => vec![
                (0.001, rgb(0.0, 0.0, 0.0)),
                (0.001, rgb(0.0, 1.0, 1.0)),
                (0.012, rgb(1.0, 1.0, 0.0)),
                (0.015, rgb(1.0, 0.0, 1.0)),
                (0.1, rgb(0.0, 1.0, 1.0)),
            ],
            Kind::Bozo => vec![
                (0.4, rgb(1.0, 1.0, 1.0)),
                (0.4, rgb(0.0, 1.0, 0.0)),
                (0.6, rgb(0.0, 1.0, 0.0)),
                (0.6, rgb(0.0, 0.0, 1.0)),
                (0.8, rgb(0.0, 0.0, 1.0)),
                (0.8, rgb(1.0, 0.0, 0.0)),
            ],
            _ => return ColourMap::gray(),
        };
        ColourMap {
            entries: entries
                .into_iter()
                .map(|(v, c): (f64, Rgbft)| (v as f32 as f64, c))
                .collect(),
        }
    }
}

/// A pattern with its modifiers.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    pub kind: Kind,
    pub shaping: Shaping,
    /// The pattern's own turbulence (`turbulence`, `octaves`, `omega`, `lambda` written in it):
    /// after its warps, or in its value for marble and wood.
    pub turbulence: Option<Turbulence>,
    pub generator: Generator,
}

impl Pattern {
    pub fn new(kind: Kind) -> Pattern {
        let mut shaping = Shaping::with_wave(kind.default_wave());
        if matches!(
            kind,
            Kind::Block(_) | Kind::Quilted { .. } | Kind::MaterialMap { .. }
        ) {
            shaping.frequency = 0.0;
        }
        // Agate always has a turbulence: its octaves drive its value.
        let turbulence = matches!(kind, Kind::Agate { .. }).then(Turbulence::default);
        Pattern {
            kind,
            shaping,
            turbulence,
            generator: Generator::default(),
        }
    }

    /// The entries a pattern of indices has; None for a pattern of values.
    pub fn entries(&self) -> Option<usize> {
        match self.kind {
            Kind::Block(b) => Some(b.entries()),
            Kind::MaterialMap { count, .. } => Some(count),
            _ => None,
        }
    }

    /// The point the pattern reads, and its entries' patterns read, for a point `p` that has
    /// come through the warps: moved by the pattern's turbulence, unless its value takes it.
    pub fn inner(&self, p: DVec3) -> DVec3 {
        match &self.turbulence {
            Some(t) if !self.kind.turbulence_in_value() && t.amount != DVec3::ZERO => t.displace(p),
            _ => p,
        }
    }

    /// The raw value at the inner point `q`, before the shaping.
    pub fn raw(&self, q: DVec3) -> f64 {
        let g = self.generator;
        let turb = self.turbulence.as_ref();
        match self.kind {
            Kind::Block(b) => b.select(q) as f64,
            Kind::Gradient(axis) => geometric::gradient(q, axis),
            Kind::Radial => geometric::radial(q),
            Kind::Onion => geometric::onion(q),
            Kind::Boxed => geometric::boxed(q),
            Kind::Spherical => geometric::spherical(q),
            Kind::Cylindrical => geometric::cylindrical(q),
            Kind::Planar => geometric::planar(q),
            Kind::Leopard => geometric::leopard(q),
            Kind::Quilted { control0, control1 } => geometric::quilted(q, control0, control1),
            Kind::Bozo | Kind::Spotted | Kind::Bumps => noise::noise(q, g),
            Kind::Dents => noisy::dents(q, g),
            Kind::Granite => noisy::granite(q, g),
            Kind::Wrinkles => noisy::wrinkles(q, g),
            Kind::Agate { amount } => {
                noisy::agate(q, amount, turb.unwrap_or(&Turbulence::default()), g)
            }
            Kind::Marble => noisy::marble(q, turb, g),
            Kind::Wood => noisy::wood(q, turb),
            Kind::Spiral { arms, second } => noisy::spiral(q, arms, second, turb, g),
            Kind::Ripples => sources::ripples(q, self.shaping.frequency, self.shaping.phase),
            Kind::Waves => sources::waves(q, self.shaping.frequency, self.shaping.phase),
            Kind::Cells => cells::cells(q),
            Kind::Crackle(c) => c.value(q, g),
            Kind::Fractal(f) => f.value(q),
            Kind::Average => 0.0,
            Kind::Function(ref f) => {
                // Wrapped above 1 as a gradient is (so 1 stays 1); below 0 by the shaping.
                let v = f.at(q);
                if v > 1.0 { v % 1.0 } else { v }
            }
            Kind::PigmentPattern(ref p) => pigmented::pigment_pattern(p, q),
            Kind::ImagePattern(ref p) | Kind::BumpMap(ref p) => p.value(q),
            Kind::MaterialMap { ref image, count } => image.material(q, count),
        }
    }

    /// The value a map reads, at the inner point `q`.
    pub fn value_inner(&self, q: DVec3) -> f64 {
        self.shaping.apply(self.raw(q))
    }

    /// The value a map reads at `p` (a point through the warps).
    pub fn value(&self, p: DVec3) -> f64 {
        self.value_inner(self.inner(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradient_wraps_as_pov_ray_does() {
        let g = Pattern::new(Kind::Gradient(DVec3::X));
        let v = |x: f64| g.value(DVec3::new(x, 0.0, 0.0));
        assert_eq!(v(0.25), 0.25);
        assert_eq!(v(1.0), 1.0);
        assert!((v(1.25) - 0.25).abs() < 1e-15);
        // Negative values go through fmod(t, 1.00001) and are lifted by one.
        assert!((v(-1.25) - 0.75001).abs() < 1e-12);
        assert!((v(-2.0) - 0.00001).abs() < 1e-12);
    }

    #[test]
    fn marble_and_wood_use_a_triangle_wave() {
        let m = Pattern::new(Kind::Marble);
        assert!((m.value(DVec3::new(0.25, 0.0, 0.0)) - 0.5).abs() < 1e-12);
        assert!((m.value(DVec3::new(0.5, 0.0, 0.0)) - 1.0).abs() < 1e-12);
        let w = Pattern::new(Kind::Wood);
        assert!((w.value(DVec3::new(0.3, 0.4, 9.0)) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn zero_turbulence_leaves_a_pattern_unchanged() {
        let mut m = Pattern::new(Kind::Marble);
        let p = DVec3::new(0.3, 1.7, -2.2);
        let before = m.value(p);
        m.turbulence = Some(Turbulence::default());
        assert_eq!(m.value(p), before);
        m.turbulence = Some(Turbulence {
            amount: DVec3::splat(0.5),
            ..Turbulence::default()
        });
        assert_ne!(m.value(p), before);
    }

    #[test]
    fn index_patterns_give_their_index() {
        let c = Pattern::new(Kind::Block(Block::Checker));
        assert_eq!(c.value(DVec3::new(1.5, 0.5, 0.5)), 1.0);
        assert_eq!(c.value(DVec3::new(0.5, 0.5, 0.5)), 0.0);
    }
}
