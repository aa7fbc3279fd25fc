//! The camera as POV-Ray defines it: a location and the direction, right and up vectors, already
//! turned by `look_at` and `sky` and scaled by `angle`. Left-handed: +x right, +y up, +z ahead.
//! `CameraSpec` is a camera as a scene writes it, and `resolve` is what those words mean; the
//! language layer only fills the spec in.

use glam::DVec3;

use crate::geometry::transform::Transform;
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

/// A camera as written: POV-Ray applies its modifiers in a fixed order once the block ends, and a
/// declared camera can be modified again (`camera { Cam rotate y*30 }`).
#[derive(Clone, Debug, PartialEq)]
pub struct CameraSpec {
    pub projection: Projection,
    pub location: DVec3,
    pub direction: DVec3,
    pub up: DVec3,
    pub right: DVec3,
    pub sky: DVec3,
    pub look_at: Option<DVec3>,
    pub angle: Option<f64>,
    /// `up` or `right` was written (an orthographic camera without them is sized by its
    /// distance to `look_at`).
    pub frame_given: bool,
    pub transform: Option<Transform>,
    /// A projection Prism does not have was named (and reported).
    pub other_projection: bool,
}

impl Default for CameraSpec {
    fn default() -> Self {
        let c = Camera::default();
        CameraSpec {
            projection: Projection::Perspective,
            location: c.location,
            direction: c.direction,
            up: c.up,
            right: c.right,
            sky: DVec3::Y,
            look_at: None,
            angle: None,
            frame_given: false,
            transform: None,
            other_projection: false,
        }
    }
}

impl CameraSpec {
    /// POV-Ray's order: right and direction as given, then `angle` (only the direction's
    /// length; for an orthographic camera, the size of the view), then `look_at` (turning all
    /// three, keeping their lengths and the handedness), then the transforms.
    pub fn resolve(&self) -> Result<Camera, String> {
        let mut d = self.direction;
        let mut r = self.right;
        let mut u = self.up;
        if d.length_squared() == 0.0 {
            return Err("the camera's direction is <0, 0, 0>".into());
        }
        if let Some(angle) = self.angle
            && self.projection == Projection::Perspective
        {
            if !(angle > 0.0 && angle < 180.0) {
                return Err(format!(
                    "a perspective camera's angle must be between 0 and 180, found {angle}"
                ));
            }
            d = d.normalize() * (r.length() / (2.0 * (angle.to_radians() / 2.0).tan()));
        }
        if let Some(target) = self.look_at {
            let (dl, ul, rl) = (d.length(), u.length(), r.length());
            let handed = u.cross(d).dot(r);
            let dir = target - self.location;
            if dir.length_squared() < 1e-10 {
                return Err("the camera's location and look_at are the same point".into());
            }
            let dn = dir.normalize();
            let cross = self.sky.cross(dn);
            let rn = if cross.abs().max_element() < 1e-10 {
                r.normalize_or_zero()
            } else {
                cross.normalize()
            };
            let un = dn.cross(rn);
            d = dn * dl;
            r = rn * if handed > 0.0 { rl } else { -rl };
            u = un * ul;
        }
        // POV-Ray 3.7: an orthographic camera's `angle` sets the view's width to what a
        // perspective camera of that angle sees at the look_at point (default <0, 0, 1>),
        // keeping the up/right aspect.
        if let Some(angle) = self.angle
            && self.projection == Projection::Orthographic
        {
            if !(angle > 0.0 && angle < 180.0) {
                return Err(format!(
                    "an orthographic camera's angle must be between 0 and 180, found {angle}"
                ));
            }
            let dist = (self.look_at.unwrap_or(DVec3::Z) - self.location).length();
            let width = 2.0 * dist * (angle.to_radians() / 2.0).tan();
            if dist > 0.0 && r.length() > 0.0 {
                let k = width / r.length();
                r *= k;
                u *= k;
            }
        }
        // POV-Ray 3.7, measured: an orthographic camera with a look_at and neither an angle nor
        // its own up or right sees what the perspective camera of the same vectors sees at the
        // look_at point (up and right grow by the distance over the direction's length).
        if let Some(target) = self.look_at
            && self.projection == Projection::Orthographic
            && self.angle.is_none()
            && !self.frame_given
        {
            let k = (target - self.location).length() / d.length();
            r *= k;
            u *= k;
        }
        let mut cam = Camera {
            projection: self.projection,
            location: self.location,
            direction: d,
            right: r,
            up: u,
        };
        if let Some(t) = &self.transform {
            cam.location = t.point(cam.location);
            cam.direction = t.vector(cam.direction);
            cam.right = t.vector(cam.right);
            cam.up = t.vector(cam.up);
        }
        Ok(cam)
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

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn the_default_camera_looks_along_z_with_right_1_33() {
        let c = CameraSpec::default().resolve().unwrap();
        assert!(close(c.direction, DVec3::Z));
        assert!(close(c.right, DVec3::new(1.33, 0.0, 0.0)));
        assert!(close(c.up, DVec3::Y));
    }

    #[test]
    fn angle_sets_the_direction_length_from_the_right_vector() {
        // 90 degrees horizontally: |d| = |r| / (2 tan 45) = |r| / 2.
        let spec = CameraSpec {
            angle: Some(90.0),
            right: DVec3::new(4.0 / 3.0, 0.0, 0.0),
            ..CameraSpec::default()
        };
        let c = spec.resolve().unwrap();
        assert!((c.direction.length() - 2.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn look_at_turns_the_frame_keeping_lengths_and_handedness() {
        let spec = CameraSpec {
            location: DVec3::new(0.0, 0.0, 0.0),
            look_at: Some(DVec3::new(5.0, 0.0, 0.0)),
            ..CameraSpec::default()
        };
        let c = spec.resolve().unwrap();
        assert!(close(c.direction, DVec3::X));
        // Left-handed: looking along +x with y up, right is -z.
        assert!(close(c.right, DVec3::new(0.0, 0.0, -1.33)));
        assert!(close(c.up, DVec3::Y));
        // A right-handed camera (right -x) stays mirrored.
        let spec = CameraSpec {
            right: DVec3::new(-1.33, 0.0, 0.0),
            look_at: Some(DVec3::new(5.0, 0.0, 0.0)),
            ..CameraSpec::default()
        };
        assert!(close(
            spec.resolve().unwrap().right,
            DVec3::new(0.0, 0.0, 1.33)
        ));
    }

    #[test]
    fn sky_tilts_the_up_vector() {
        let spec = CameraSpec {
            location: DVec3::new(0.0, 0.0, -5.0),
            look_at: Some(DVec3::ZERO),
            sky: DVec3::X,
            ..CameraSpec::default()
        };
        let c = spec.resolve().unwrap();
        assert!(close(c.up, DVec3::X));
    }

    /// Measured with POV-Ray 3.7 (a gradient x plane seen from 6 units up, 320 pixels wide):
    /// 6 × 1.33 units across with the default vectors (a period of 40 pixels), half that with
    /// `direction 2*z`, and the 1.33 of `right` when up or right is written or there is no
    /// look_at.
    #[test]
    fn an_orthographic_camera_without_angle_is_sized_by_its_distance_to_look_at() {
        let ortho = |direction: DVec3, look_at: Option<DVec3>, frame_given: bool| {
            CameraSpec {
                projection: Projection::Orthographic,
                location: DVec3::new(0.0, 6.0, 0.0),
                direction,
                look_at,
                frame_given,
                ..CameraSpec::default()
            }
            .resolve()
            .unwrap()
            .right
            .length()
        };
        let at = Some(DVec3::ZERO);
        assert!((ortho(DVec3::Z, at, false) - 6.0 * 1.33).abs() < 1e-9);
        assert!((ortho(2.0 * DVec3::Z, at, false) - 3.0 * 1.33).abs() < 1e-9);
        assert!((ortho(DVec3::Z, at, true) - 1.33).abs() < 1e-9);
        assert!((ortho(-DVec3::Y, None, false) - 1.33).abs() < 1e-9);
    }

    #[test]
    fn look_at_the_location_is_refused() {
        let spec = CameraSpec {
            look_at: Some(DVec3::ZERO),
            ..CameraSpec::default()
        };
        assert!(spec.resolve().is_err());
    }
}
