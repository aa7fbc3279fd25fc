//! The orthographic camera: parallel rays along `direction`, from the screen spanned by `right`
//! and `up` around the location.

use super::Camera;
use crate::math::Ray;

pub(super) fn ray(c: &Camera, sx: f64, sy: f64) -> Option<Ray> {
    Some(Ray::new(
        c.location + c.right * sx + c.up * sy,
        c.direction.normalize(),
    ))
}
