//! The spherical camera: an equirectangular map, `angle H, V` degrees across and up (360 and 180
//! by default; `V` defaults to half of `H`). The direction is turned about `right` by the
//! vertical angle, then about `up` by the horizontal one.

use glam::DVec3;

use super::Camera;
use crate::math::Ray;

pub(super) fn ray(c: &Camera, sx: f64, sy: f64) -> Option<Ray> {
    let latitude = turn(c.direction, c.right, -(sy * c.v_angle).to_radians());
    let dir = turn(latitude, c.up, (sx * c.angle).to_radians());
    Some(Ray::new(c.location, dir.normalize()))
}

/// `v` turned by `angle` radians about `axis`, as POV-Ray's `rotate` turns (left-handed: a
/// positive turn about y takes +z towards +x).
fn turn(v: DVec3, axis: DVec3, angle: f64) -> DVec3 {
    let k = axis.normalize_or_zero();
    let (s, co) = angle.sin_cos();
    v * co + k.cross(v) * s + k * k.dot(v) * (1.0 - co)
}
