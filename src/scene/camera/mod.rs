//! The camera as POV-Ray defines it: a location and the direction, right and up vectors, already
//! turned by `look_at` and `sky` and scaled by `angle`. Left-handed: +x right, +y up, +z ahead.
//! `CameraSpec` is a camera as a scene writes it, and `resolve` is what those words mean; the
//! language layer only fills the spec in. Each projection maps screen points to rays in its own
//! file.

mod cylinder;
mod fisheye;
mod omnimax;
mod orthographic;
mod panoramic;
mod perspective;
mod spherical;
mod ultra_wide_angle;

use glam::DVec3;

use crate::geometry::transform::Transform;
use crate::math::Ray;

/// POV-Ray 3.7's projections (its `mesh_camera` and 3.8's `user_defined` are not here).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Projection {
    #[default]
    Perspective,
    Orthographic,
    Fisheye,
    UltraWideAngle,
    Omnimax,
    Panoramic,
    /// `cylinder 1` to `cylinder 4`.
    Cylinder(u8),
    Spherical,
}

impl Projection {
    /// The keyword that names it (the cylinder's with its type after it).
    pub fn name(self) -> &'static str {
        match self {
            Projection::Perspective => "perspective",
            Projection::Orthographic => "orthographic",
            Projection::Fisheye => "fisheye",
            Projection::UltraWideAngle => "ultra_wide_angle",
            Projection::Omnimax => "omnimax",
            Projection::Panoramic => "panoramic",
            Projection::Cylinder(_) => "cylinder",
            Projection::Spherical => "spherical",
        }
    }

    /// Whether `angle` sizes the screen through the direction's length (the others read it as
    /// an angle of their own, or not at all).
    fn angle_sets_direction(self) -> bool {
        matches!(self, Projection::Perspective | Projection::Orthographic)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub projection: Projection,
    pub location: DVec3,
    pub direction: DVec3,
    pub right: DVec3,
    pub up: DVec3,
    /// The fisheye, ultra wide angle and cylinder cameras' angle, the spherical camera's
    /// horizontal one, in degrees (unused by the others).
    pub angle: f64,
    /// The spherical camera's vertical angle in degrees.
    pub v_angle: f64,
}

/// A camera's `right`, `up` and `direction` of unit length: the projections that read angles
/// from them (all but perspective, orthographic, panoramic and spherical) ignore their lengths.
struct Frame {
    right: DVec3,
    up: DVec3,
    direction: DVec3,
}

impl Frame {
    fn unit(c: &Camera) -> Frame {
        Frame {
            right: c.right.normalize_or_zero(),
            up: c.up.normalize_or_zero(),
            direction: c.direction.normalize_or_zero(),
        }
    }

    /// The direction `theta` radians away from `direction`, towards `phi` radians round from
    /// `right` towards `up`.
    fn polar(&self, phi: f64, theta: f64) -> DVec3 {
        let (sp, cp) = phi.sin_cos();
        let (st, ct) = theta.sin_cos();
        (self.right * (cp * st) + self.up * (sp * st) + self.direction * ct).normalize()
    }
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
            angle: 90.0,
            v_angle: 180.0,
        }
    }
}

impl Camera {
    /// The ray through screen position (`sx`, `sy`), each in -0.5..0.5 with +y up: POV-Ray maps
    /// pixel (i, j) of a W x H image to `((i + 0.5)/W - 0.5, 0.5 - (j + 0.5)/H)`. None where
    /// the projection traces no ray (outside a fisheye's circle): the pixel is black.
    pub fn ray(&self, sx: f64, sy: f64) -> Option<Ray> {
        match self.projection {
            Projection::Perspective => perspective::ray(self, sx, sy),
            Projection::Orthographic => orthographic::ray(self, sx, sy),
            Projection::Fisheye => fisheye::ray(self, sx, sy),
            Projection::UltraWideAngle => ultra_wide_angle::ray(self, sx, sy),
            Projection::Omnimax => omnimax::ray(self, sx, sy),
            Projection::Panoramic => panoramic::ray(self, sx, sy),
            Projection::Cylinder(kind) => cylinder::ray(self, kind, sx, sy),
            Projection::Spherical => spherical::ray(self, sx, sy),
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
    /// The spherical camera's vertical angle (`angle H, V`).
    pub v_angle: Option<f64>,
    /// `up` or `right` was written (an orthographic camera without them is sized by its
    /// distance to `look_at`).
    pub frame_given: bool,
    pub transform: Option<Transform>,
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
            v_angle: None,
            frame_given: false,
            transform: None,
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
        if let Some(angle) = [self.angle, self.v_angle]
            .into_iter()
            .flatten()
            .find(|a| *a < 0.0)
        {
            return Err(format!(
                "a camera's angle cannot be negative, found {angle}"
            ));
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
        // The other projections read their angle as it is (POV-Ray's defaults: 90 degrees;
        // the spherical camera 360 across and half its across up).
        let (angle, v_angle) = match self.projection {
            Projection::Spherical => {
                let h = self.angle.unwrap_or(360.0);
                (h, self.v_angle.unwrap_or(h / 2.0))
            }
            p if p.angle_sets_direction() => (90.0, 180.0),
            _ => (self.angle.unwrap_or(90.0), 180.0),
        };
        let mut cam = Camera {
            projection: self.projection,
            location: self.location,
            direction: d,
            right: r,
            up: u,
            angle,
            v_angle,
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
        let r = c.ray(sx, sy).unwrap();
        assert!((r.dir - DVec3::Z).length() < 1e-15);
    }

    #[test]
    fn top_left_pixel_is_up_and_left() {
        let c = Camera::default();
        let (sx, sy) = Camera::screen(0.5, 0.5, 4, 4);
        assert_eq!((sx, sy), (-0.375, 0.375));
        let r = c.ray(sx, sy).unwrap();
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

    fn camera(projection: Projection, angle: f64) -> Camera {
        Camera {
            projection,
            angle,
            ..Camera::default()
        }
    }

    const ALL: [Projection; 11] = [
        Projection::Perspective,
        Projection::Orthographic,
        Projection::Fisheye,
        Projection::UltraWideAngle,
        Projection::Omnimax,
        Projection::Panoramic,
        Projection::Cylinder(1),
        Projection::Cylinder(2),
        Projection::Cylinder(3),
        Projection::Cylinder(4),
        Projection::Spherical,
    ];

    /// Every projection, over the screen's edges and corners as well as its inside and at
    /// angles up to 360: each ray is finite with a unit direction, or there is none.
    #[test]
    fn every_projection_gives_finite_unit_rays_over_the_whole_screen() {
        for p in ALL {
            for angle in [1.0, 90.0, 180.0, 270.0, 360.0] {
                let c = Camera {
                    v_angle: angle / 2.0,
                    ..camera(p, angle)
                };
                for i in 0..=40 {
                    for j in 0..=40 {
                        let (sx, sy) = (i as f64 / 40.0 - 0.5, 0.5 - j as f64 / 40.0);
                        if let Some(r) = c.ray(sx, sy) {
                            assert!(r.origin.is_finite(), "{p:?} {angle} at {sx}, {sy}");
                            assert!(
                                (r.dir.length() - 1.0).abs() < 1e-12,
                                "{p:?} {angle} at {sx}, {sy}: {}",
                                r.dir
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_fisheye_traces_nothing_outside_its_circle() {
        let c = camera(Projection::Fisheye, 180.0);
        // The circle spans the height; with right 1.33 its rim is at sx = 0.5 / 1.33.
        assert!(c.ray(0.0, 0.5).is_some());
        assert!(c.ray(0.37, 0.0).is_some());
        assert!(c.ray(0.38, 0.0).is_none());
        assert!(c.ray(0.5, 0.5).is_none());
        // At 180 degrees the rim looks sideways, along right.
        let rim = c.ray(0.5 / 1.33, 0.0).unwrap().dir;
        assert!(close(rim, DVec3::X), "{rim}");
        assert!(close(c.ray(0.0, 0.0).unwrap().dir, DVec3::Z));
    }

    #[test]
    fn a_panoramic_camera_looks_straight_up_and_down_at_its_poles() {
        let c = camera(Projection::Panoramic, 90.0);
        assert!(close(c.ray(0.1, 0.5).unwrap().dir, DVec3::Y));
        assert!(close(c.ray(-0.3, -0.5).unwrap().dir, -DVec3::Y));
        // Its left edge looks left, its middle ahead.
        assert!(close(c.ray(-0.5, 0.0).unwrap().dir, -DVec3::X));
        assert!(close(c.ray(0.0, 0.0).unwrap().dir, DVec3::Z));
    }

    #[test]
    fn a_spherical_camera_covers_its_angles() {
        let c = Camera {
            v_angle: 180.0,
            ..camera(Projection::Spherical, 360.0)
        };
        assert!(close(c.ray(0.25, 0.0).unwrap().dir, DVec3::X));
        assert!(close(c.ray(-0.5, 0.0).unwrap().dir, -DVec3::Z));
        assert!(close(c.ray(0.0, 0.5).unwrap().dir, DVec3::Y));
    }

    #[test]
    fn cylinder_cameras_three_and_four_move_the_origin_along_the_axis() {
        let c3 = camera(Projection::Cylinder(3), 90.0);
        let r = c3.ray(0.0, 0.25).unwrap();
        assert!(close(r.origin, DVec3::new(0.0, 0.25, 0.0)) && close(r.dir, DVec3::Z));
        let c4 = camera(Projection::Cylinder(4), 90.0);
        let r = c4.ray(0.25, 0.0).unwrap();
        assert!(close(r.origin, DVec3::new(0.25 * 1.33, 0.0, 0.0)) && close(r.dir, DVec3::Z));
    }

    #[test]
    fn a_negative_angle_is_refused() {
        let spec = CameraSpec {
            projection: Projection::Fisheye,
            angle: Some(-10.0),
            ..CameraSpec::default()
        };
        assert!(spec.resolve().is_err());
    }
}
