//! Patterns read from an image, as POV-Ray reads them: `image_pattern { }`, a value, a
//! normal's `bump_map { }`, a tilt, and a texture's `material_map { }`, a pick. Both look the image up as `image_map` does (its map types,
//! `once` and interpolations); a bump map reads a palette image's indices when told
//! `use_index`, a material map always does.

use glam::DVec3;

use crate::scene::colour::grey;
use crate::scene::image::ImageMap;

/// What an image pattern reads from a texel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageUse {
    /// `use_index`: a palette image's index (a bump map's); other images' grey.
    Index,
    /// `use_color` (the default): the grey of the colour, palette or not.
    Colour,
    /// `use_alpha`: the transparency where the image has any, else the red channel.
    Alpha,
}

/// An image read as a pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct ImagePattern {
    pub map: ImageMap,
    pub use_: ImageUse,
}

/// POV-Ray's `EPSILON`, below which a bump map's frame is taken as degenerate.
const EPSILON: f64 = 1e-10;

impl ImagePattern {
    /// Whether a bump map reads a texel's palette index rather than its colour.
    fn reads_index(&self) -> bool {
        self.use_ == ImageUse::Index && self.map.image.is_indexed()
    }

    /// `image_pattern`'s value at the inner point `q`, in 0..1; 0 off a `once` image. It reads
    /// the grey of the colour whatever the image (POV-Ray 3.7 takes `use_index` and ignores
    /// it); with `use_alpha`, the transparency of an image that has an alpha channel or a
    /// palette, the red of one that has neither.
    pub fn value(&self, q: DVec3) -> f64 {
        let Some((u, v)) = self.map.on_image(q) else {
            return 0.0;
        };
        let (t, _) = self.map.sample(u, v);
        let image = &self.map.image;
        let value = if self.use_ != ImageUse::Alpha {
            grey(DVec3::new(t[0], t[1], t[2]))
        } else if image.has_transparency || image.is_indexed() {
            t[3]
        } else {
            t[0]
        };
        value.clamp(0.0, 1.0)
    }

    /// `material_map`'s pick at the inner point `q`, of `count` textures: a palette image's
    /// index, or else the texel's red times 255, wrapped to the textures there are (a number
    /// equal to the count picks the last); off a `once` image, the first.
    pub fn material(&self, q: DVec3, count: usize) -> f64 {
        let Some((u, v)) = self.map.on_image(q) else {
            return 0.0;
        };
        let (t, index) = self.map.sample(u, v);
        let number = if self.map.image.is_indexed() {
            index
        } else {
            (t[0] * 255.0).trunc()
        };
        // POV-Ray 3.7.0 wraps a number past the count, and gives a number equal to it the last
        // texture (measured).
        let count = count.max(1);
        let number = number.max(0.0) as usize;
        let pick = if number > count {
            number % count
        } else {
            number.min(count - 1)
        };
        pick as f64
    }

    /// The height a texel gives a bump map: its index, or the grey of its colour, times the
    /// bump size.
    fn height(&self, u: f64, v: f64, amount: f64) -> f64 {
        let (t, index) = self.map.sample(u, v);
        if self.reads_index() {
            amount * index
        } else {
            amount * grey(DVec3::new(t[0], t[1], t[2]))
        }
    }

    /// `bump_map`: the normal `m` (pattern space, unit) at the inner point `q` replaced by the
    /// slope of the triangle through three texels' heights (the one at `q`, and the two one
    /// texel to either side and one row down), set in a frame around `m`; off a `once` image,
    /// `m` unchanged.
    pub fn bump(&self, q: DVec3, m: DVec3, amount: f64) -> DVec3 {
        let Some((u, v)) = self.map.on_image(q) else {
            return m;
        };
        let (du, dv) = (
            1.0 / f64::from(self.map.image.width),
            1.0 / f64::from(self.map.image.height),
        );
        let p1 = DVec3::new(0.0, self.height(u, v, amount), 0.0);
        let p2 = DVec3::new(-1.0, self.height(u - du, v - dv, amount), 1.0);
        let p3 = DVec3::new(1.0, self.height(u + du, v - dv, amount), 1.0);
        let b = (p3 - p2).cross(p1 - p2).normalize_or_zero();
        // A frame with y along the normal and x across the world's y.
        let (mut x, mut y) = (m.cross(DVec3::Y), m);
        let mut len = x.length();
        if len < EPSILON {
            y = if (m.y - 1.0).abs() < EPSILON {
                DVec3::Y
            } else {
                -DVec3::Y
            };
            x = DVec3::X;
            len = 1.0;
        }
        x /= len;
        let z = x.cross(y).normalize_or_zero();
        x * b.x + y * b.y - z * b.z
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::image::{Image, Interpolation, MapType};
    use std::sync::Arc;

    /// A flat grey image: a bump map of it leaves the normal as it is.
    fn flat() -> ImagePattern {
        let dir = std::env::temp_dir().join(format!("prism-bump-{}.ppm", std::process::id()));
        let mut bytes = b"P6 4 4 255\n".to_vec();
        bytes.extend(std::iter::repeat_n(128u8, 48));
        std::fs::write(&dir, bytes).unwrap();
        let image = Image::load(
            &dir,
            crate::scene::image::ImageFormat::Ppm,
            None,
            1.0,
            false,
        )
        .unwrap();
        let _ = std::fs::remove_file(&dir);
        ImagePattern {
            map: ImageMap {
                image: Arc::new(image),
                map_type: MapType::Planar,
                interpolation: Interpolation::Nearest,
                once: false,
                filter_all: 0.0,
                transmit_all: 0.0,
            },
            use_: ImageUse::Colour,
        }
    }

    #[test]
    fn a_flat_bump_map_keeps_the_normal_and_its_value_is_the_grey() {
        let p = flat();
        for m in [DVec3::Z, -DVec3::Z, DVec3::new(0.6, 0.0, 0.8), DVec3::Y] {
            let out = p.bump(DVec3::new(0.3, 0.6, 0.0), m, 5.0);
            assert!((out - m).length() < 1e-9, "{m} -> {out}");
        }
        let want = 128.0 / 255.0;
        assert!((p.value(DVec3::new(0.3, 0.6, 0.0)) - want).abs() < 1e-6);
    }
}
