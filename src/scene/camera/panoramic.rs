//! The panoramic camera (Graphic Gems III): 180 degrees across, from `-right` on the left edge
//! through `direction` to `right`, and a cylindrical projection up and down, reaching the
//! poles at the top and bottom edges. `angle` has no effect. `right`, `up` and `direction` keep
//! their lengths.

use super::Camera;
use crate::math::Ray;

pub(super) fn ray(c: &Camera, sx: f64, sy: f64) -> Option<Ray> {
    let across = (0.5 - sx) * std::f64::consts::PI;
    let height = sy * std::f64::consts::PI;
    // At the poles the tangent is infinite: the ray is straight up (or down).
    let up = if (std::f64::consts::FRAC_PI_2 - height.abs()).abs() < 1e-10 {
        return Some(Ray::new(c.location, (c.up * height.signum()).normalize()));
    } else {
        height.tan()
    };
    let dir = c.right * across.cos() + c.up * up + c.direction * across.sin();
    Some(Ray::new(c.location, dir.normalize()))
}
