//! The camera as POV-Ray defines it: a location and the direction, right and up vectors, already
//! turned by `look_at` and `sky` and scaled by `angle`. Left-handed: +x right, +y up, +z ahead.

use glam::DVec3;

use crate::math::Ray;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Projection {
    #[default]
    Perspective,
    Orthographic,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub projection: Projection,
    pub location: DVec3,
    pub direction: DVec3,
    pub right: DVec3,
    pub up: DVec3,
}

impl Default for Camera {
    /// POV-Ray's default camera: at the origin looking along +z, right 1.33 (not 4/3).
    fn default() -> Self {
        Camera {
            projection: Projection::Perspective,
            location: DVec3::ZERO,
            direction: DVec3::Z,
            right: DVec3::new(1.33, 0.0, 0.0),
            up: DVec3::Y,
        }
    }
}

impl Camera {
    /// The ray through screen position (`sx`, `sy`), each in -0.5..0.5 with +y up: POV-Ray maps
    /// pixel (i, j) of a W x H image to `((i + 0.5)/W - 0.5, 0.5 - (j + 0.5)/H)`.
    pub fn ray(&self, sx: f64, sy: f64) -> Ray {
        match self.projection {
            Projection::Perspective => Ray::new(
                self.location,
                (self.direction + self.right * sx + self.up * sy).normalize(),
            ),
            Projection::Orthographic => Ray::new(
                self.location + self.right * sx + self.up * sy,
                self.direction.normalize(),
            ),
        }
    }

    /// The screen position of pixel centre (or sub-pixel point) `(px, py)` in a `w` x `h` image,
    /// where `px = i + 0.5` is the centre of column `i`.
    pub fn screen(px: f64, py: f64, w: u32, h: u32) -> (f64, f64) {
        (px / w as f64 - 0.5, 0.5 - py / h as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_pixel_ray_looks_ahead() {
        let c = Camera::default();
        let (sx, sy) = Camera::screen(2.0, 2.0, 4, 4);
        let r = c.ray(sx, sy);
        assert!((r.dir - DVec3::Z).length() < 1e-15);
    }

    #[test]
    fn top_left_pixel_is_up_and_left() {
        let c = Camera::default();
        let (sx, sy) = Camera::screen(0.5, 0.5, 4, 4);
        assert_eq!((sx, sy), (-0.375, 0.375));
        let r = c.ray(sx, sy);
        assert!(r.dir.x < 0.0 && r.dir.y > 0.0);
    }
}
